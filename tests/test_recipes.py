"""Config inheritance, recipes (one command per shipped policy, resumable) and checkpoint selection."""

import json
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

from conftest import run_main
from training import recipes
from utils.config import ALGOS, checkpoints, load_config, load_yaml, newest_checkpoint, resolve_config_file

ROOT = Path(__file__).resolve().parent.parent
SHIPPED = {"flat_nominal": "flat_nominal", "flat": "flat", "slopes": "slopes", "stairs": "stairs", "gaps": "gaps",
           "terrain": "terrain", "slopes_sac": "slopes_sac", "omni": "omni", "a1": "a1"}
# Keys the algorithm defaults gained after a policy was trained, at values that change nothing.
ADDED_SINCE = {"training.eval_env": {}, "training.eval_metric": "return"}


def run(script: str, *args):
    """``python SCRIPT ARGS`` from the project root, in this process (:func:`conftest.run_main`)."""
    return run_main(script, *args)


def flat(d: dict, prefix: str = "") -> dict:
    out = {}
    for k, v in d.items():
        if isinstance(v, dict) and v:
            out.update(flat(v, f"{prefix}{k}."))
        else:
            out[f"{prefix}{k}"] = v
    return out


def write(path: Path, data) -> Path:
    path.write_text(yaml.safe_dump(data) if not isinstance(data, str) else data)
    return path


def test_extends_merges_deeply_replaces_lists_and_follows_chains(tmp_path):
    write(tmp_path / "a.yaml", {"env": {"terrain": "gaps", "terrain_options": {"gap_width": 0.1, "num_gaps": 2},
                                        "task_options": {"weights": {"alive": 1.0, "energy": 0.1}}},
                                "hyperparams": {"policy_kwargs": {"net_arch": [64, 64]}}})
    write(tmp_path / "b.yaml", {"extends": "a.yaml", "env": {"task_options": {"weights": {"energy": 0.5}}},
                                "hyperparams": {"policy_kwargs": {"net_arch": [32]}}})
    write(tmp_path / "c.yaml", "extends: b.yaml\nenv:\n  terrain: stairs\n  terrain_options: !replace {stair_height: 0.1}\n")
    c = load_config(tmp_path / "c.yaml")
    assert c["env"]["task_options"]["weights"] == {"alive": 1.0, "energy": 0.5}   # merged two levels down
    assert c["hyperparams"]["policy_kwargs"]["net_arch"] == [32]                    # lists replace
    assert c["env"]["terrain_options"] == {"stair_height": 0.1}                     # !replace drops the parent's keys
    assert "extends" not in c
    resolved = resolve_config_file(tmp_path / "c.yaml")
    assert resolved["algo"] == "ppo" and resolved["hyperparams"]["n_steps"] == 512  # over configs/ppo.yaml
    assert type(resolved["env"]["terrain_options"]) is dict


def test_extends_refuses_cycles_and_missing_parents(tmp_path):
    write(tmp_path / "x.yaml", {"extends": "y.yaml"})
    write(tmp_path / "y.yaml", {"extends": "z.yaml"})
    write(tmp_path / "z.yaml", {"extends": "x.yaml"})
    with pytest.raises(ValueError, match="cycle"):
        load_config(tmp_path / "x.yaml")
    write(tmp_path / "m.yaml", {"extends": "nowhere.yaml"})
    with pytest.raises(ValueError, match="nowhere.yaml, which does not exist"):
        load_config(tmp_path / "m.yaml")
    result = run("run_sb3.py", "--config", tmp_path / "x.yaml", "--timesteps", 10)
    assert result.returncode == 2 and "cycle" in result.stderr


@pytest.mark.parametrize("path", sorted(p.name for p in (ROOT / "configs").glob("*.yaml") if p.name != "space_flat.yaml"))
def test_every_config_resolves_and_builds_its_env(path):
    from utils.config import make_env_fn

    config = resolve_config_file(ROOT / "configs" / path)
    make_env_fn(config, 0, 0, None, curriculum=True)().close()


@pytest.mark.parametrize("name", sorted(SHIPPED))
def test_each_shipped_policy_is_what_its_recipe_resolves_to_today(name):
    """A shipped run folder's config.yaml is the stage that made it (its recipe's last, or the one
    naming the folder as its ``shipped``) resolved now, but for where the run started (init_from)
    and how many steps it was asked for (timesteps): the config rewrite changed nothing silently."""
    recipe = recipes.load_recipe(ROOT / "recipes" / f"{name}.yaml")
    assert recipe.shipped == f"models/{SHIPPED[name]}"
    made = max(k for k, s in enumerate(recipe.stages) if s.shipped == recipe.shipped)
    folder = ROOT / "models" / SHIPPED[name]
    saved = flat(load_yaml(folder / "config.yaml"))
    # A stage whose selection kept the model it started from ships the stage before it.
    selection = folder / "selection.json"
    kept_start = selection.is_file() and json.loads(selection.read_text())["chosen_steps"] == 0
    now = flat(recipes.stage_configs(recipe.stages)[made - 1 if kept_start else made])
    for d in (saved, now):
        for key in [k for k in d if k.startswith("training.init_from") or k == "training.timesteps"]:
            del d[key]
    for key, value in ADDED_SINCE.items():
        if key not in saved and now.get(key) == value:
            del now[key]
    assert now == saved
    assert f"recipes/{name}.yaml" in (ROOT / "models" / SHIPPED[name] / "README.md").read_text()


def test_prefix_recipes_are_the_first_stages_of_the_ones_after_them():
    """stairs is the start of gaps and flat_nominal the start of flat (so running gaps and flat end to
    end runs every stage of stairs and flat_nominal too)."""
    for before, after in (("stairs", "gaps"), ("flat_nominal", "flat")):
        a = recipes.load_recipe(ROOT / "recipes" / f"{before}.yaml")
        b = recipes.load_recipe(ROOT / "recipes" / f"{after}.yaml")
        assert recipes.stage_configs(a.stages) == recipes.stage_configs(b.stages)[:len(a.stages)]
        assert b.stages[len(a.stages) - 1].shipped == a.shipped


@pytest.mark.parametrize("name", sorted(p.stem for p in (ROOT / "recipes").glob("*.yaml")))
def test_every_recipe_plans_with_its_spaces_checked(name, tmp_path):
    """What ``--dry-run`` does, in this process (a subprocess per recipe cost 15 s of imports):
    every stage's config resolves and its spaces fit its start's."""
    plan = recipes.plan(recipes.load_recipe(ROOT / "recipes" / f"{name}.yaml"), tmp_path / name)
    text = plan.describe()
    assert "final:" in text and all(stage.name in text for stage in plan.recipe.stages)


@pytest.mark.parametrize("name", sorted(p.stem for p in (ROOT / "recipes").glob("*.yaml")))
def test_every_recipe_resolves_to_its_committed_stages(name, tmp_path):
    """Each recipe's stages, fully resolved, are what ``tests/data/recipe_stages/`` holds: a change
    to a config or a recipe that moves any stage's training shows up here and is made on purpose
    (regenerate one with ``python run_sb3.py --recipe recipes/NAME.yaml --resolved >
    tests/data/recipe_stages/NAME.yaml``)."""
    plan = recipes.plan(recipes.load_recipe(ROOT / "recipes" / f"{name}.yaml"), tmp_path / name, check_spaces=False)
    reference = yaml.safe_load((ROOT / "tests" / "data" / "recipe_stages" / f"{name}.yaml").read_text())
    now = yaml.safe_load(yaml.safe_dump(plan.resolved(), sort_keys=True))
    assert [s["name"] for s in now] == [s["name"] for s in reference], "the recipe's stages differ from the reference's"
    for stage, expected in zip(now, reference):
        assert flat(stage) == flat(expected), f"stage {stage['name']} resolves differently"


def test_the_resolved_stages_print_from_the_command_line():
    result = run("run_sb3.py", "--recipe", "recipes/a1.yaml", "--resolved", "a1_grid_robust")
    assert result.returncode == 0, result.stderr
    printed = yaml.safe_load(result.stdout)
    assert [stage["name"] for stage in printed] == ["a1_grid_robust"]
    assert printed[0]["config"]["env"]["randomization"]["latency_s_range"] == [0.0, 0.01]
    assert printed[0]["config"]["training"]["seed"] == 302
    bad = run("run_sb3.py", "--recipe", "recipes/a1.yaml", "--resolved", "no_such_stage")
    assert bad.returncode == 2 and "not a planned stage" in bad.stderr


def test_recipe_dry_run_from_the_command_line():
    result = run("run_sb3.py", "--recipe", "recipes/terrain.yaml", "--dry-run")
    assert result.returncode == 0, result.stderr
    assert "final:" in result.stdout and "distill" in result.stdout


def _recipe(tmp_path, stages, **top):
    return write(tmp_path / "r.yaml", {"name": "r", **top, "stages": stages})


def _tiny_stage(**kw):
    return {"name": "a", "config": "configs/ppo.yaml", "seed": 0, "steps": 1024,
            "overrides": {"env": {"max_episode_steps": 100}}, **kw}


@pytest.mark.parametrize("stages, extra, message", [
    ([_tiny_stage(colour="red")], [], "unknown stage keys ['colour']"),
    ([_tiny_stage(config="configs/nosuch.yaml")], [], "config configs/nosuch.yaml does not exist"),
    ([_tiny_stage(start="models/nosuch")], [], "run folder"),
    ([_tiny_stage(), _tiny_stage(name="b", overrides={"env": {"motor_control_mode": "PD"}})], [], "actions"),
    ([_tiny_stage(overrides={"env": {"observation": "heightmap"}}), _tiny_stage(name="b")], [], "observations"),
    ([_tiny_stage(hp={"nosuch_param": 3})], [], "nosuch_param"),
    ([_tiny_stage()], ["--budget-scale", "0"], "--budget-scale must be positive"),
    ([_tiny_stage(), _tiny_stage(name="b")], ["--from-stage", "b"], "no shipped model"),
    ([_tiny_stage(), _tiny_stage(name="b")], ["--from-stage", "c"], "is not a stage"),
    ([_tiny_stage(), _tiny_stage(name="a")], [], "unique"),
    ([_tiny_stage(resume=True)], [], "start: previous"),
    ([_tiny_stage(start="stage:a")], [], "no earlier stage"),
    ([_tiny_stage(), _tiny_stage(name="b", start="stage:c"), _tiny_stage(name="c")], [], "not an earlier stage"),
    ([_tiny_stage(), _tiny_stage(name="b"), _tiny_stage(name="c", start="stage:a")], ["--from-stage", "c"],
     "which is skipped and has no shipped model"),
    ([_tiny_stage(), _tiny_stage(name="b"), _tiny_stage(name="c", start="stage:a", resume=True)], [],
     "start: previous"),
    ([{k: v for k, v in _tiny_stage().items() if k != "config"}], [], "names its config"),
    ([_tiny_stage(overrides={"training": {"n_env": 4}})], [], "unknown training keys ['n_env']"),
    ([_tiny_stage(), _tiny_stage(name="b", config="stage:c")], [], "not an earlier stage"),
    ([_tiny_stage(config=["stage:a", "configs/ppo.yaml"])], [], "stands alone"),
    ([_tiny_stage(config=["configs/ppo.yaml", "configs/sac.yaml"])], [], "different algorithms"),
    ([_tiny_stage(), _tiny_stage(name="b", reset_log_std={"omega": "wide"})], [], "reset_log_std must be true"),
    ([_tiny_stage(), _tiny_stage(name="b", reset_log_std={})], [], "reset_log_std must be true"),
])
def test_bad_recipes_exit_2_before_training(tmp_path, stages, extra, message, capsys):
    """run_sb3.py's own main, in this process (the exit code and message are argparse's)."""
    import run_sb3

    with pytest.raises(SystemExit) as exit_info:
        run_sb3.main(["--recipe", str(_recipe(tmp_path, stages)), "--out", str(tmp_path / "out"), *extra])
    err = capsys.readouterr().err
    assert exit_info.value.code == 2, err
    assert message in err
    assert not (tmp_path / "out").exists()


def test_a_stage_restarts_one_cpg_channels_noise(tmp_path):
    """``reset_log_std: {omega: -0.4}``: the second stage starts from the first's weights with
    omega's four actions at log std -0.4 and mu's as the first stage left them, and says so in
    its config."""
    import torch
    from stable_baselines3 import PPO

    tiny = {"env": {"max_episode_steps": 50}, "training": {"n_envs": 2, "eval_freq": 0}}
    stages = [_tiny_stage(steps=128, overrides=tiny, hp={"n_steps": 32, "batch_size": 64, "n_epochs": 1}),
              {"name": "b", "seed": 1, "steps": 128, "reset_log_std": {"omega": -0.4}, "hp": {"learning_rate": 0.0}}]
    out = tmp_path / "out"
    assert run("run_sb3.py", "--recipe", _recipe(tmp_path, stages), "--out", out, "--no-progress").returncode == 0
    first = PPO.load(out / "01-a" / "model.zip", device="cpu").policy.log_std.detach()
    second = PPO.load(out / "02-b" / "model.zip", device="cpu").policy.log_std.detach()
    assert torch.equal(second[:4], first[:4]) and torch.allclose(second[4:], torch.full((4,), -0.4))
    assert load_yaml(out / "02-b" / "config.yaml")["training"]["init_from"]["log_std_init"] == {"omega": -0.4}


def test_a_stage_writes_only_what_it_changes(tmp_path):
    """A stage without a config continues the config of the stage it starts from (its overrides and
    hp too, but not how that stage started: critic_warmup_steps, randomization_ramp_steps); ``stage:<name>`` takes an earlier
    stage's; a list of files composes them in order."""
    task = tmp_path / "task.yaml"
    write(task, {"env": {"task_options": {"command_m_s": 1.0}, "max_episode_steps": 100}})
    stages = [_tiny_stage(hp={"learning_rate": 1.0e-4},
                          overrides={"env": {"max_episode_steps": 200}, "training": {"critic_warmup_steps": 5000,
                                                                                 "randomization_ramp_steps": 9000}}),
              {"name": "b", "seed": 1, "steps": 1024, "overrides": {"env": {"initial_joint_noise_rad": 0.1}}},
              {"name": "c", "seed": 2, "steps": 1024, "config": "stage:a"},
              {"name": "d", "seed": 3, "steps": 1024, "start": "scratch", "config": ["configs/ppo.yaml", str(task)]}]
    a, b, c, d = recipes.stage_configs(recipes.load_recipe(_recipe(tmp_path, stages)).stages)
    assert a["training"]["critic_warmup_steps"] == 5000 and "critic_warmup_steps" not in b["training"]
    assert a["training"]["randomization_ramp_steps"] == 9000 and "randomization_ramp_steps" not in b["training"]
    assert b["hyperparams"]["learning_rate"] == 1.0e-4 and b["env"]["max_episode_steps"] == 200
    assert b["env"]["initial_joint_noise_rad"] == 0.1 and b["training"]["seed"] == 1
    assert c["env"] == a["env"] and c["hyperparams"] == a["hyperparams"] and c["training"]["seed"] == 2
    assert d["env"]["task_options"] == {"command_m_s": 1.0, "command_ramp_s": 1.0} and d["env"]["max_episode_steps"] == 100
    assert d["hyperparams"]["learning_rate"] == 3.0e-4


def test_a_stage_config_may_compose_another_recipes_stage(tmp_path):
    """A ``config`` part ``RECIPE:STAGE`` is that stage's config as it trained (less how it
    started); files after it compose over it; a recipe naming itself that way is refused."""
    grid = write(tmp_path / "grid.yaml", {"env": {"terrain": "grid"}})
    stages = [{"name": "a", "seed": 5, "steps": 1024, "start": "scratch",
               "config": ["recipes/omni.yaml:omni_track", str(grid)]}]
    (a,) = recipes.stage_configs(recipes.load_recipe(_recipe(tmp_path, stages)).stages)
    omni = recipes.stage_config_of("recipes/omni.yaml:omni_track")
    assert omni["training"]["critic_warmup_steps"] == 50000 and "critic_warmup_steps" not in a["training"]
    assert a["env"] == {**omni["env"], "terrain": "grid"} and a["hyperparams"] == omni["hyperparams"]
    assert a["training"]["seed"] == 5
    path = tmp_path / "r.yaml"
    write(path, {"name": "r", "stages": [_tiny_stage(), {**_tiny_stage(name="b"), "config": [f"{path}:a"]}]})
    with pytest.raises(recipes.RecipeError, match="names a recipe being resolved"):
        recipes.stage_config_of(f"{path}:b")
    with pytest.raises(recipes.RecipeError, match="does not exist"):
        recipes.load_recipe(_recipe(tmp_path, [_tiny_stage(config=["recipes/nosuch.yaml:x"])]))


def test_recipe_flags_that_conflict_exit_2(tmp_path):
    result = run("run_sb3.py", "--recipe", "recipes/gaps.yaml", "--out", tmp_path / "o", "--seed", 3)
    assert result.returncode == 2 and "--seed" in result.stderr
    result = run("run_sb3.py", "--dry-run")
    assert result.returncode == 2 and "go with --recipe" in result.stderr


def test_unknown_hyperparameter_exits_2_before_training(tmp_path):
    result = run("run_sb3.py", "--hp", "nosuch_param=3", "--timesteps", 10, "--out", tmp_path / "o")
    assert result.returncode == 2 and "nosuch_param" in result.stderr and "Traceback" not in result.stderr


def test_from_stage_starts_from_the_shipped_model_of_the_stage_before():
    result = run("run_sb3.py", "--recipe", "recipes/gaps.yaml", "--from-stage", "gaps_stairs", "--dry-run")
    assert result.returncode == 0, result.stderr
    assert "skipped (--from-stage)" in result.stdout
    assert ("gaps_stairs: configs/cpg/trot_stride.yaml + configs/task/traverse.yaml + configs/observation/feet_lines.yaml"
            " + configs/terrain/gaps.yaml, seed 71, 2,317,968 steps, init-from models/stairs") in result.stdout


def test_a_stage_after_the_shipped_one_follows_it(tmp_path):
    """A recipe whose second stage names the recipe's shipped folder: that stage made it and the
    third, trained after it, has no shipped folder; without that name the last stage made it."""
    stages = [_tiny_stage(), _tiny_stage(name="b", start="previous", shipped="models/x"),
              _tiny_stage(name="c", start="previous")]
    recipe = recipes.load_recipe(_recipe(tmp_path, stages, shipped="models/x"))
    assert [s.shipped for s in recipe.stages] == [None, "models/x", None] and recipe.shipped == "models/x"
    recipe = recipes.load_recipe(_recipe(tmp_path, stages, shipped="models/y"))
    assert [s.shipped for s in recipe.stages] == [None, "models/x", "models/y"]


def _replays(folder: Path, tmp_path: Path):
    """The folder replays (one 3 s episode: the replay path, not the policy, is under test)."""
    replay = run("load_sb3.py", folder, "--episodes", 1, "--episode-seconds", 3, "--out", tmp_path / "replay")
    assert replay.returncode == 0, replay.stderr
    return json.loads((tmp_path / "replay" / "eval.json").read_text())


@pytest.mark.slow
@pytest.mark.parametrize("name, from_stage", [("flat", None), ("slopes", None), ("gaps", "gaps_stairs"),
                                              ("terrain", "distill"), ("flat_sac", None), ("omni", None)])
def test_recipes_run_end_to_end_at_a_tiny_budget_and_replay(tmp_path, name, from_stage):
    """flat runs flat_nominal's stages first (checked by the prefix test); gaps starts at its own
    stages from models/stairs (stairs' eight stages are the same code paths as flat's), terrain at
    the distillation from the shipped slopes teacher; omni grows models/flat_nominal's spaces."""
    out = tmp_path / name
    extra = ["--from-stage", from_stage] if from_stage else []
    result = run("run_sb3.py", "--recipe", f"recipes/{name}.yaml", "--out", out, "--budget-scale", 0.0002,
                 "--no-progress", *extra)
    assert result.returncode == 0, result.stdout[-3000:] + result.stderr[-3000:]
    lineage = json.loads((out / "lineage.json").read_text())
    recipe = recipes.load_recipe(ROOT / "recipes" / f"{name}.yaml")
    names = [s.name for s in recipe.stages]
    ran = recipe.stages[names.index(from_stage) if from_stage else 0:]
    assert [n for n in lineage["stages"] if lineage["stages"][n]["status"] == "done"] == [s.name for s in ran]
    for stage in ran:
        record = lineage["stages"][stage.name]
        # wall minutes are rounded to 0.01: a stage of a hundred steps may take "0.0"
        assert record["status"] == "done" and record["steps"] > 0 and record["wall_minutes"] >= 0
        assert len(record["config_hash"]) == 16 and record["git_commit"]
        if stage.select:
            assert record["selection"]["scores"] and record["selection"]["episodes"] >= 1
    summary = _replays(out / "final", tmp_path)
    assert summary["episodes"] == 1
    assert load_yaml(out / "final" / "config.yaml")["env"] == load_yaml(out / f"{len(recipe.stages):02d}-"
                                                                          f"{recipe.stages[-1].name}" / "config.yaml")["env"]
    again = run("run_sb3.py", "--recipe", f"recipes/{name}.yaml", "--out", out, "--budget-scale", 0.0002,
                "--no-progress", *extra)
    assert again.returncode == 0 and again.stdout.count("done earlier") == len(ran)


@pytest.mark.slow
def test_a_stage_can_start_from_an_earlier_stage_than_the_one_before(tmp_path):
    """``start: stage:a`` branches from stage a's model, not from the stage just before it: the
    lineage and the stage's config.yaml say so, and --from-stage takes a's shipped folder."""
    small = {"overrides": {"env": {"max_episode_steps": 100}, "training": {"n_envs": 2}},
             "hp": {"n_steps": 128, "batch_size": 128, "n_epochs": 1}, "steps": 256}
    stages = [_tiny_stage(**small), _tiny_stage(name="b", seed=1, **small),
              _tiny_stage(name="c", seed=2, start="stage:a", **small)]
    recipe = _recipe(tmp_path, stages)
    out = tmp_path / "out"
    dry = run("run_sb3.py", "--recipe", recipe, "--out", out, "--dry-run")
    assert dry.returncode == 0, dry.stderr
    assert "c: configs/ppo.yaml, seed 2, 256 steps, init-from stage:a" in dry.stdout
    result = run("run_sb3.py", "--recipe", recipe, "--out", out, "--no-progress")
    assert result.returncode == 0, result.stderr[-3000:]
    lineage = json.loads((out / "lineage.json").read_text())
    assert lineage["stages"]["b"]["start"] == str(out / "01-a")
    assert lineage["stages"]["c"]["start"] == str(out / "01-a")
    assert load_yaml(out / "03-c" / "config.yaml")["training"]["init_from"]["run"] == str(out / "01-a")
    stages[0]["shipped"] = str(out / "01-a")
    write(recipe, {"name": "r", "stages": stages})
    skipped = run("run_sb3.py", "--recipe", recipe, "--out", tmp_path / "out2", "--from-stage", "c", "--dry-run")
    assert skipped.returncode == 0, skipped.stderr
    assert f"init-from {out / '01-a'}" in skipped.stdout


@pytest.mark.slow
def test_a_recipe_killed_mid_stage_resumes_that_stage_with_the_same_command(tmp_path):
    stages = [_tiny_stage(steps=1024, overrides={"env": {"max_episode_steps": 100}, "training": {"n_envs": 2}},
                          hp={"n_steps": 128, "batch_size": 128, "n_epochs": 1}),
              _tiny_stage(name="b", steps=4096, start="previous",
                          overrides={"env": {"max_episode_steps": 100},
                                     "training": {"n_envs": 2, "checkpoint_freq": 1024, "eval_freq": 100000}},
                          hp={"n_steps": 128, "batch_size": 128, "n_epochs": 1},
                          select={"seed": 7, "episodes": 1, "from_steps": 3000})]
    recipe = _recipe(tmp_path, stages)
    out = tmp_path / "out"
    command = [sys.executable, "run_sb3.py", "--recipe", str(recipe), "--out", str(out), "--no-progress"]
    proc = subprocess.Popen(command, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 300
    # A checkpoint writes its statistics first and its model last: count the complete ones.
    while time.time() < deadline and len(checkpoints(out / "02-b")) < 2:
        time.sleep(0.3)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    assert not (out / "02-b" / "model.zip").exists(), "the stage finished before it was killed"
    killed_at = newest_checkpoint(out / "02-b")[2]
    result = run("run_sb3.py", "--recipe", recipe, "--out", out, "--no-progress")  # the same command, in-process
    assert result.returncode == 0, result.stderr[-3000:]
    assert "stage a: done earlier" in result.stdout
    lineage = json.loads((out / "lineage.json").read_text())
    starts = lineage["stages"]["b"]["starts"]
    assert [s["status"] for s in starts] == ["killed", "finished"]
    assert starts[1]["kind"].startswith("resumed from checkpoint") and starts[1]["at_stage_steps"] >= killed_at
    assert starts[1]["remaining"] == 4096 - starts[1]["at_stage_steps"]
    log = yaml.safe_load((out / "02-b" / "training_log.yaml").read_text())
    assert log[-1]["total_steps"] >= 4096 and len(log) == 1   # one logged start: the killed one never saved
    assert lineage["stages"]["b"]["selection"]["chosen_steps"] >= 3000
    # The resumed start's config.yaml still says where the stage began.
    assert load_yaml(out / "02-b" / "config.yaml")["training"]["init_from"]["run"] == str(out / "01-a")
    _replays(out / "final", tmp_path)
    # Raising a finished stage's steps: the same command trains it on from its model and selects again.
    stages[1]["steps"] = 5120
    write(recipe, {"name": "r", "stages": stages})
    raised = run("run_sb3.py", "--recipe", recipe, "--out", out, "--no-progress")
    assert raised.returncode == 0, raised.stderr[-3000:]
    assert "stage a: done earlier" in raised.stdout and "stage b: its steps were raised to 5,120" in raised.stdout
    record = json.loads((out / "lineage.json").read_text())["stages"]["b"]
    assert record["starts"][-1]["kind"].startswith("resumed from model.zip at 4,096") and record["status"] == "done"
    assert record["steps"] >= 5120 and max(s["steps"] for s in record["selection"]["scores"]) >= 5120


@pytest.mark.slow
def test_select_checkpoint_scores_each_candidate_and_writes_the_best_as_a_run_folder(tmp_path):
    from training.selection import SelectionConfig, candidates, select_checkpoint

    cfg = write(tmp_path / "c.yaml", {"env": {"max_episode_steps": 60},
                                      "training": {"n_envs": 2, "checkpoint_freq": 256, "eval_freq": 100000},
                                      "hyperparams": {"n_steps": 64, "batch_size": 64, "n_epochs": 1}})
    out = tmp_path / "run"
    trained = run("run_sb3.py", "--config", cfg, "--timesteps", 768, "--out", out, "--no-progress")
    assert trained.returncode == 0, trained.stderr
    assert [c[0] for c in candidates(out)] == [256, 512, 768]
    result = run("benchmarks/select_checkpoint.py", out, "--seeds", 900, "--episodes", 2, "--out", tmp_path / "best")
    assert result.returncode == 0, result.stderr
    table = json.loads((tmp_path / "best" / "selection.json").read_text())
    assert [r["steps"] for r in table["candidates"]] == [256, 512, 768]
    assert all(r["episodes"] == 2 for r in table["candidates"])
    _replays(tmp_path / "best", tmp_path)
    # A second selection with the same settings reuses the cached scores (no episode is run again).
    again = select_checkpoint(out, SelectionConfig(seed=900, episodes=2, metric="success"), tmp_path / "best2",
                              log=lambda *_: None)
    assert again["candidates"] == table["candidates"]
    refused = run("benchmarks/select_checkpoint.py", tmp_path / "nosuch", "--seeds", 900)
    assert refused.returncode == 2 and "does not exist" in refused.stderr
    # A fine-tuning's start is a candidate at 0 steps with include_start.
    tuned = tmp_path / "tuned"
    assert run("run_sb3.py", "--config", cfg, "--init-from", out, "--timesteps", 256, "--out", tuned,
               "--no-progress").returncode == 0
    table = select_checkpoint(tuned, SelectionConfig(seed=900, episodes=2, include_start=True), tmp_path / "best3",
                              log=lambda *_: None)
    assert [r["steps"] for r in table["candidates"]] == [0, 256]
    assert table["candidates"][0]["model"] == str((out / "model.zip").resolve())
    chosen_start = table["chosen_steps"] == 0
    copied = load_yaml(tmp_path / "best3" / "config.yaml")["training"]
    assert ("init_from" in copied) != chosen_start   # the start's own folder when the start won
    with pytest.raises(Exception, match="init_from"):
        select_checkpoint(out, SelectionConfig(seed=900, episodes=1, include_start=True), tmp_path / "b4",
                          log=lambda *_: None)


def test_tracking_rank_puts_a_candidate_that_never_tracked_last():
    """A candidate whose every episode fell within the settle has no tracking error: it ranks
    below every candidate that tracked, at the same success rate, instead of stopping the recipe."""
    from training.selection import rank_key

    rows = [{"steps": 100, "success_rate": 0.0, "tracking_error_mean_m_s": None},
            {"steps": 50, "success_rate": 0.0, "tracking_error_mean_m_s": 0.9},
            {"steps": 10, "success_rate": 0.5, "tracking_error_mean_m_s": 2.0}]
    assert [r["steps"] for r in sorted(rows, key=lambda r: rank_key(r, "tracking"))] == [100, 50, 10]


def test_tracking_max_ranks_by_the_worst_episode_then_the_mean():
    from training.selection import rank_key

    rows = [{"steps": 1, "success_rate": 1.0, "tracking_error_mean_m_s": 0.03, "tracking_error_max_m_s": 0.21},
            {"steps": 2, "success_rate": 1.0, "tracking_error_mean_m_s": 0.06, "tracking_error_max_m_s": 0.12},
            {"steps": 3, "success_rate": 1.0, "tracking_error_mean_m_s": 0.05, "tracking_error_max_m_s": 0.12},
            {"steps": 4, "success_rate": 0.9, "tracking_error_mean_m_s": 0.01, "tracking_error_max_m_s": 0.02}]
    assert max(rows, key=lambda r: rank_key(r, "tracking"))["steps"] == 1
    assert [r["steps"] for r in sorted(rows, key=lambda r: rank_key(r, "tracking_max"))] == [4, 1, 2, 3]


def test_selection_task_options_reach_the_scored_episodes_and_keep_old_cache_keys(monkeypatch):
    """Scoring with task_options runs the episodes on those task settings over the replay ones;
    without them the cache key is the one written before the field existed."""
    import training.selection as selection_module
    from training.selection import SelectionConfig, score

    seen = {}

    def fake_outcomes(policy, config, seeds, commands=None):
        seen["task"], seen["seeds"] = config["env"]["task_options"], list(seeds)
        return [{"success": True, "return": 1.0, "fell": False, "tracking_error_m_s": 0.1 * k} for k in (1, 2)]

    monkeypatch.setattr(selection_module, "episode_outcomes", fake_outcomes)  # what score() calls
    run = ROOT / "models" / "flat_sac"
    selection = SelectionConfig(seed=6000, episodes=2, metric="tracking_max", task_options={"command_m_s": [0.5, 2.0]})
    out = score(run, run / "model.zip", run / "vecnormalize.pkl", selection)
    assert seen["task"]["command_m_s"] == [0.5, 2.0] and seen["task"]["command_ramp_s"] == 1.0
    assert seen["seeds"] == [6000, 6001]
    assert out["tracking_error_max_m_s"] == pytest.approx(0.2) and out["tracking_error_mean_m_s"] == pytest.approx(0.15)
    old = json.dumps({"episodes": 80, "metric": "tracking", "seed": 6000, "terrain_options": {}}, sort_keys=True)
    assert SelectionConfig(seed=6000, metric="tracking").cache_key() == old
    assert "task_options" in selection.cache_key()
    with pytest.raises(ValueError, match="task_options"):
        SelectionConfig(seed=1, task_options=[1])


def test_selection_commands_cycle_over_the_episodes_and_join_the_cache_key(monkeypatch):
    """``commands``: episode k plays seed + k at command k mod N; the key names them only when
    set (older caches keep theirs); speeds and planar triples parse, anything else is refused
    before a candidate is scored; a run without a velocity task refuses them."""
    import training.selection as selection_module
    from training.selection import SelectionConfig, score

    seen = {}

    def fake_outcomes(policy, config, seeds, commands=None):
        seen["seeds"], seen["commands"] = list(seeds), commands
        return [{"success": True, "return": 1.0, "fell": False, "tracking_error_m_s": 0.1} for _ in seeds]

    monkeypatch.setattr(selection_module, "episode_outcomes", fake_outcomes)  # what score() calls
    run = ROOT / "models" / "flat_sac"
    selection = SelectionConfig.from_dict({"seed": 6000, "episodes": 3, "metric": "tracking", "commands": [0.5, 1.5]})
    score(run, run / "model.zip", run / "vecnormalize.pkl", selection)
    assert seen == {"seeds": [6000, 6001, 6002], "commands": [0.5, 1.5, 0.5]}
    grid = SelectionConfig(6000, 8, "tracking", commands=[[0, -0.45, 0], [0, 0, 0.9]])
    assert grid.commands == ((0.0, -0.45, 0.0), (0.0, 0.0, 0.9))
    assert "commands" not in SelectionConfig(6000, 8, "tracking").cache_key()
    assert '"commands": [[0.0, -0.45, 0.0], [0.0, 0.0, 0.9]]' in grid.cache_key()
    for bad in ([[0, 1]], [float("nan")], "fast", [["a", 0, 0]]):
        with pytest.raises(ValueError, match="selection command"):
            SelectionConfig(1, commands=bad)
    terrain = ROOT / "models" / "gaps"
    with pytest.raises(ValueError, match="velocity-task"):
        score(terrain, terrain / "model.zip", terrain / "vecnormalize.pkl", SelectionConfig(1, 1, commands=[0.5]))


def test_select_checkpoint_reads_commands_as_the_run_tracks_them():
    """``--command`` takes a negative planar value as a value and refuses a planar command for a
    forward-speed run, before anything is scored."""
    refused = run("benchmarks/select_checkpoint.py", ROOT / "models" / "flat_sac", "--seeds", 900, "--command",
                  "-0.4,0,0.5")
    assert refused.returncode == 2 and "forward speed only" in refused.stderr


def test_episode_outcomes_play_the_given_commands_in_pybullet():
    """Two 10 s episodes of models/flat_sac at fixed commands: each row carries its command and
    the error of the settled speed PyBullet measured against it."""
    from evaluation.replay import LoadedPolicy, episode_outcomes, replay_config

    policy = LoadedPolicy(ROOT / "models" / "flat_sac")
    rows = episode_outcomes(policy, replay_config(policy.config), [6000, 6001], [0.6, 1.6])
    assert [r["command"] for r in rows] == [0.6, 1.6]
    for r in rows:
        assert not r["fell"] and r["tracking_error_m_s"] < 0.2, r


def test_wilson_interval_brackets_the_rate():
    from analysis.stats import wilson_interval

    lo, hi = wilson_interval(8, 10)
    assert lo < 0.8 < hi and round(lo, 2) == 0.49 and round(hi, 2) == 0.94
    lo, hi = wilson_interval(80, 100)
    assert 0.71 < lo < 0.72 and 0.86 < hi < 0.87


@pytest.mark.slow
def test_a_distill_stage_labels_each_section_with_its_teacher_and_writes_a_run_folder(tmp_path):
    """DAgger from two shipped teachers into a student on a short mixed course: the data set
    grows every round, the student rounds are driven by the student, the output replays."""
    recipe = write(tmp_path / "d.yaml", """
name: d
stages:
  - name: student
    config: recipes/terrain.yaml:distill
    overrides: {env: {max_episode_steps: 80}}
    seed: 5
    steps: 100000
    start: models/stairs
    distill:
      teachers: {gaps: models/gaps, default: models/stairs}
      courses:
        - {terrain: mixed, terrain_options: {gap_width: 0.1, stair_height: 0.05, slope_deg: 10.0, start_length_m: 0.8}}
        - {terrain: gaps, terrain_options: !replace {gap_width: 0.1}}
      rounds: 3
      teacher_rounds: 1
      episodes_per_course: 2
      epochs: 2
""")
    out = tmp_path / "out"
    result = run("run_sb3.py", "--recipe", recipe, "--out", out, "--no-progress")
    assert result.returncode == 0, result.stdout[-2000:] + result.stderr[-2000:]
    log = yaml.safe_load((out / "01-student" / "distill_log.yaml").read_text())
    assert [r["driver"] for r in log] == ["teachers", "student", "student"]
    samples = [r["samples"] for r in log]
    assert samples[0] > 0 and samples[0] < samples[1] < samples[2] <= 3 * 2 * 2 * 80
    lineage = json.loads((out / "lineage.json").read_text())
    assert lineage["stages"]["student"]["distillation_samples"] == samples[-1]
    assert lineage["stages"]["student"]["how"] == "distill"
    _replays(out / "final", tmp_path)
    from training.distillation import DistillConfig

    d = DistillConfig(teachers={"gaps": "models/gaps", "stairs": "models/stairs"}, courses=[{}])
    assert d.teacher_for("gaps") == "gaps" and d.teacher_for("stairs") == "stairs"
    with pytest.raises(ValueError, match="no teacher for slopes"):
        d.teacher_for("slopes")
    bad = write(tmp_path / "bad.yaml", {"name": "b", "stages": [{
        "name": "s", "config": "recipes/terrain.yaml:distill", "seed": 0, "steps": 10, "start": "models/stairs",
        "distill": {"teachers": {"slopes": "models/slopes"}, "courses": [{}]}}]})
    refused = run("run_sb3.py", "--recipe", bad, "--out", tmp_path / "b", "--dry-run")
    assert refused.returncode == 2 and "distill teacher slopes" in refused.stderr   # mu/omega actions: 8, not 16


def test_terrain_targets_refuses_a_missing_policy_and_runs_a_small_table(tmp_path, run_script, capsys):
    with pytest.raises(SystemExit) as refused:
        run_script("benchmarks/terrain_targets.py", "--policy", "models/nosuch")
    assert refused.value.code == 2 and "does not exist" in capsys.readouterr().err
    run_script("benchmarks/terrain_targets.py", "--policy", "models/stairs", "--courses", "stairs_10cm", "flat",
               "--episodes", 1, "--flat-episodes", 1, "--workers", 1, "--out", tmp_path)
    rows = json.loads((tmp_path / "targets.json").read_text())["rows"]
    assert [(r["course"], r["episodes"]) for r in rows] == [("stairs_10cm", 1), ("flat", 1)]
    assert all(0 <= r["ci95_low"] <= r["success_rate"] <= r["ci95_high"] <= 1 for r in rows)


def test_grid_targets_drive_a_planar_policy_on_hard_tiles_and_refuse_other_policies(tmp_path, run_script, capsys):
    """A short grid table of models/omni (a flat-ground policy) on 8 cm rough ground and under
    1 m/s pushes: the counts are the episodes with no fall and mean errors inside the bands, and a
    forward-speed policy is refused."""
    from benchmarks.grid_targets import tracked

    with pytest.raises(SystemExit) as refused:
        run_script("benchmarks/grid_targets.py", "--policy", "models/flat", "--seed", 7000)
    assert refused.value.code == 2 and "takes no planar command" in capsys.readouterr().err
    run_script("benchmarks/grid_targets.py", "--policy", "models/omni", "--cases", "rough_8cm", "grid_push_1m_s",
               "--episodes", 2, "--episode-seconds", 6, "--seed", 7000, "--workers", 1, "--out", tmp_path)
    table = json.loads((tmp_path / "grid_targets.json").read_text())
    rows = table["rows"]
    assert [(r["case"], r["episodes"]) for r in rows] == [("rough_8cm", 2), ("grid_push_1m_s", 2)]
    assert all(0 <= r["ci95_low"] <= r["success_rate"] <= r["ci95_high"] <= 1 for r in rows)
    assert all(r["successes"] <= r["episodes"] - r["falls"] for r in rows)
    assert table["cases"]["rough_8cm"]["options"] == {"height_range_m": 0.08}
    assert not tracked({"fell": True, "planar_error": [0.0, 0.0, 0.0]})
    assert tracked({"fell": False, "planar_error": [0.2, 0.1, 0.29]})
    assert not tracked({"fell": False, "planar_error": [0.3, 0.1, 0.1]})
    assert not tracked({"fell": False, "planar_error": [0.22, 0.1, 0.1]}, band_m_s=0.2)
    mujoco = tmp_path / "mujoco"
    run_script("benchmarks/grid_targets.py", "--policy", "models/omni", "--cases", "rough_3cm", "--simulator", "mujoco",
               "--band", 0.2, "--episodes", 1, "--episode-seconds", 4, "--seed", 7000, "--workers", 1, "--out", mujoco)
    table = json.loads((mujoco / "grid_targets.json").read_text())
    assert table["simulator"] == "mujoco" and table["bands"]["velocity_m_s"] == 0.2
    assert [(r["case"], r["simulator"], r["episodes"]) for r in table["rows"]] == [("rough_3cm", "mujoco", 1)]
    assert table["cases"]["rough_3cm"]["options"] == {"height_range_m": 0.03}


def test_a1_targets_measures_and_judges_every_row_it_is_given(tmp_path, run_script, capsys):
    """models/a1's table on models/omni (a flat-ground planar policy): a course, the pushes and a
    flat command, each judged against its target; a forward-speed policy is refused."""
    from benchmarks.a1_targets import FLAT_BANDS, flat_command_row, judged
    from evaluation.replay import falls_text

    with pytest.raises(SystemExit) as refused:
        run_script("benchmarks/a1_targets.py", "--policy", "models/flat", "--seed", 7000)
    assert refused.value.code == 2 and "takes no planar command" in capsys.readouterr().err
    run_script("benchmarks/a1_targets.py", "--policy", "models/omni", "--rows", "reach: 40 cm gaps",
               "1.0 m/s pushes on the grid", "--episodes", 1, "--seed", 7000, "--workers", 1, "--out", tmp_path)
    table = json.loads((tmp_path / "a1_targets.json").read_text())
    assert [(r["row"], r["episodes"]) for r in table["rows"]] == [("1.0 m/s pushes on the grid", 1),
                                                                  ("reach: 40 cm gaps", 1)]
    gaps = table["rows"][1]
    assert gaps["measured"]["course"] == "gaps_40cm" and gaps["met"] == (gaps["successes"] >= 0.5)
    for r in table["rows"]:  # every fall is counted under its section, and under at least one cause
        assert sum(r["falls_by"]["sections"].values()) == r["falls"] <= sum(r["falls_by"]["causes"].values())
        assert r["falls"] == 0 or r["falls_by"]["causes"]
    command = flat_command_row(("models/omni", (0.5, 0.0, 0.0), [7000]))
    assert command["episodes"] == 1 and len(command["worst_error"]) == 3
    assert command["met"] == (command["falls"] == 0 and all(e <= b for e, b in zip(command["worst_error"], FLAT_BANDS)))
    row = {"successes": 4, "episodes": 5, "falls": 0, "falls_by": {"causes": {}, "sections": {}}}
    assert falls_text(0, row["falls_by"]) == "0 falls"
    assert falls_text(3, {"causes": {"roll": 1, "pitch": 3}, "sections": {"gaps": 3}}) == "3 falls (pitch 3, roll 1)"
    assert judged("r", "tile", ("c", 0.8), "", row)["met"] and not judged("r", "tile", ("c", 0.9), "", row)["met"]
    assert judged("r", "pushes", ("c", None), "", row)["met"] and not judged("r", "mujoco", ("c", None), "", row)["met"]
    assert not judged("r", "pushes", ("c", None), "", {**row, "falls": 1})["met"]


@pytest.mark.slow
def test_a_recipe_stopped_during_its_selection_says_so_and_the_same_command_finishes_it(tmp_path):
    """Started as ``nohup ... &`` starts it (SIGINT ignored), a recipe still stops on ``kill -INT``
    while it scores checkpoints, exits 130, and the same command finishes the selection."""
    stage = _tiny_stage(steps=1024, overrides={"env": {"max_episode_steps": 100},
                                               "training": {"n_envs": 2, "checkpoint_freq": 256}},
                        hp={"n_steps": 128, "batch_size": 128, "n_epochs": 1},
                        select={"seed": 7, "episodes": 20, "from_steps": 256})
    recipe = _recipe(tmp_path, [stage])
    out = tmp_path / "out"
    command = [sys.executable, "run_sb3.py", "--recipe", str(recipe), "--out", str(out), "--no-progress"]
    proc = subprocess.Popen(command, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_IGN))
    deadline = time.time() + 300
    lineage = out / "lineage.json"
    while time.time() < deadline and proc.poll() is None:
        if lineage.is_file() and '"status": "selecting"' in lineage.read_text():
            break
        time.sleep(0.2)
    assert proc.poll() is None, "the recipe ended before its selection could be interrupted"
    proc.send_signal(signal.SIGINT)
    _, stderr = proc.communicate(timeout=60)
    assert proc.returncode == 130 and "interrupted: recipe stopped by signal SIGINT" in stderr
    assert json.loads(lineage.read_text())["stages"]["a"]["status"] == "selecting"
    result = run("run_sb3.py", "--recipe", recipe, "--out", out, "--no-progress")
    assert result.returncode == 0, result.stderr[-3000:]
    record = json.loads(lineage.read_text())["stages"]["a"]
    assert record["status"] == "done" and len(record["selection"]["scores"]) >= 4


def test_distill_teacher_lag_keeps_a_section_s_teacher_until_the_hind_feet_are_past_it():
    """On a mixed course the teacher hands over as the trunk leaves a section (lag 0), or once the
    point teacher_lag_m behind the trunk has left it; joins belong to the section ahead."""
    import numpy as np

    from env.terrain import TerrainConfig
    from training.distillation import DistillConfig

    inst = TerrainConfig(name="mixed", sections=("gaps", "stairs"), section_order="fixed", gap_width=0.2,
                         num_gaps=2, join_length_m=1.0).sample(np.random.default_rng(0))
    (_, g0, g1), (_, s0, _) = inst.section_spans()
    teachers = {"gaps": "models/gaps", "stairs": "models/stairs"}
    now = DistillConfig(teachers=teachers, courses=[{}])
    lagged = DistillConfig(teachers=teachers, courses=[{}], teacher_lag_m=0.3)
    assert now.teacher_at(inst, g1 - 0.01) == "gaps" and now.teacher_at(inst, g1 + 0.01) == "stairs"
    assert lagged.teacher_at(inst, g1 + 0.29) == "gaps" and lagged.teacher_at(inst, g1 + 0.31) == "stairs"
    assert lagged.teacher_at(inst, s0 - 0.5) == "stairs" and lagged.teacher_at(inst, g0 - 0.2) == "gaps"
    for bad in (-0.1, 1.5, float("nan")):
        with pytest.raises(ValueError, match="teacher_lag_m"):
            DistillConfig(teachers=teachers, courses=[{}], teacher_lag_m=bad)


def _config_parent(path: Path) -> Path | None:
    parent = load_yaml(path).get("extends")
    return None if parent is None else (path.parent / parent).resolve()


def test_configs_are_bases_and_variants_every_one_reached():
    """No config chain is deeper than base -> variant (the algorithm's defaults under them all), and
    every file in ``configs/`` is an algorithm's defaults, named by a recipe stage, extended by one
    that is, or used by a command in the docs."""
    configs = sorted(p.resolve() for p in (ROOT / "configs").rglob("*.y*ml"))
    for path in configs:
        parent = _config_parent(path)
        assert parent is None or _config_parent(parent) is None, f"{path.name} -> {parent.name} -> ... is too deep"
    reached = {(ROOT / "configs" / f"{algo}.yaml").resolve() for algo in ALGOS}  # --algo's defaults
    for recipe_path in (ROOT / "recipes").glob("*.yaml"):
        for stage in recipes.load_recipe(recipe_path).stages:
            reached |= {(ROOT / f).resolve() for f in stage.config
                        if not f.startswith("stage:") and not recipes.is_stage_spec(f)}
    documents = [*ROOT.glob("*.md"), *(ROOT / "docs").glob("*.md"), *(ROOT / "models").glob("*/README.md"),
                 *(ROOT / "benchmarks").glob("*.py"), ROOT / "Makefile"]
    commands = [line for doc in documents for line in doc.read_text().splitlines()
                if "python" in line or "run_sb3" in line or "tune_sb3" in line]
    reached |= {path for path in configs if any(str(path.relative_to(ROOT)) in line for line in commands)}
    reached |= {_config_parent(path) for path in reached if _config_parent(path)}
    assert not {str(p.relative_to(ROOT)) for p in set(configs) - reached}, "configs no recipe or documented command uses"


def test_config_takes_a_recipe_stage(tmp_path):
    """``--config RECIPE:STAGE`` trains with that stage's config; a stage the recipe lacks exits 2
    naming its stages."""
    config = recipes.stage_config_of("recipes/stairs.yaml:stairs_calm")
    assert config["env"]["task_options"]["weights"]["overspeed"] == 2.0
    assert config["env"]["action_options"]["heading_assist_gain_per_rad"] == 1.0
    assert config["hyperparams"]["learning_rate"] == 1.0e-4 and config["training"]["seed"] == 66
    bad = run("run_sb3.py", "--config", "recipes/stairs.yaml:stairs_nosuch", "--timesteps", 64, "--out", tmp_path / "r")
    assert bad.returncode == 2 and "has no stage 'stairs_nosuch'" in bad.stderr and "stairs_calm" in bad.stderr
    assert not (tmp_path / "r").exists()
