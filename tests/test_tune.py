"""tune_sb3.py: Optuna seed studies and searches of ordinary run folders, reports, and a dead worker's retry."""

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import yaml
from conftest import run_main

from training import tuning
from utils.config import checkpoints as complete_checkpoints

ROOT = Path(__file__).resolve().parent.parent
TINY = {"env": {"max_episode_steps": 60},
        "training": {"n_envs": 2, "checkpoint_freq": 128, "eval_freq": 128, "eval_episodes": 1},
        "hyperparams": {"n_steps": 64, "batch_size": 64, "n_epochs": 1, "policy_kwargs": {"net_arch": [16]}}}


def run(script, *args):
    """``python SCRIPT ARGS`` from the project root, in this process (:func:`conftest.run_main`)."""
    return run_main(script, *args)


def zoo(module, *args):
    """``python -m MODULE ARGS``: rl-baselines3-zoo's own entry points, in a process of their own."""
    return subprocess.run([sys.executable, "-m", module, *map(str, args)], cwd=ROOT, capture_output=True, text=True,
                          timeout=600)


def test_space_parsing_and_parameter_paths(tmp_path):
    space = tmp_path / "space.yaml"
    space.write_text(yaml.safe_dump({"hyperparams.learning_rate": {"type": "float", "low": 1e-4, "high": 1e-3,
                                                                   "log": True},
                                     "env.action_options.cpg.coupling_strength": {"type": "int", "low": 0,
                                                                                  "high": 8}}))
    assert set(tuning.load_space(space)) == {"hyperparams.learning_rate", "env.action_options.cpg.coupling_strength"}
    config = tuning.apply_params({"env": {}, "training": {"seed": 0}}, {"env.action_options.cpg.coupling_strength": 3,
                                                                        "seed": 7})
    assert config["env"]["action_options"]["cpg"]["coupling_strength"] == 3 and config["training"]["seed"] == 7
    for bad in ({"lr": {"type": "float", "low": 1, "high": 2}}, {"hyperparams.lr": {"type": "float", "low": 2, "high": 1}},
                {"hyperparams.lr": {"type": "normal"}}):
        space.write_text(yaml.safe_dump(bad))
        with pytest.raises(ValueError, match="search space"):
            tuning.load_space(space)
    assert tuning.default_objective({"env": {"terrain": "gaps"}}) == "success"
    assert tuning.default_objective({"env": {"terrain": "flat"}}) == "return"
    mean, half = tuning.mean_ci95([1.0, 2.0, 3.0])
    assert mean == pytest.approx(2.0) and half == pytest.approx(4.303 * 1.0 / np.sqrt(3), rel=1e-3)


@pytest.mark.slow
def test_seed_study_and_search_are_ordinary_run_folders(tmp_path):
    cfg = tmp_path / "tiny.yaml"
    cfg.write_text(yaml.safe_dump(TINY))
    space = tmp_path / "space.yaml"
    space.write_text(yaml.safe_dump({"hyperparams.learning_rate": {"type": "float", "low": 1e-4, "high": 1e-3}}))
    out = tmp_path / "out"
    seeds = run("tune_sb3.py", "--config", cfg, "--seeds", 0, 1, 2, "--study", "s", "--timesteps", 384, "--out", out)
    assert seeds.returncode == 0, seeds.stderr
    search = run("tune_sb3.py", "--config", cfg, "--space", space, "--study", "h", "--n-trials", 2, "--timesteps", 384,
                 "--out", out)
    assert search.returncode == 0, search.stderr
    report = run("tune_sb3.py", "--report", "--study", "s", "--out", out)
    assert report.returncode == 0, report.stderr
    assert "| 0 | COMPLETE |" in report.stdout and "| 1 | COMPLETE |" in report.stdout
    assert "95 % confidence intervals" in report.stdout
    values = [float(line.split("|")[3]) for line in report.stdout.splitlines() if "| COMPLETE |" in line]
    assert len(values) == 3
    half = 4.303 * np.std(values, ddof=1) / np.sqrt(3)  # t(0.975, 2 dof) by hand, from the table's values
    printed = report.stdout.split("objective ")[-1].split(",")[0]
    mean_printed, half_printed = (float(x) for x in printed.split(" ± "))
    assert mean_printed == pytest.approx(np.mean(values), abs=2e-3) and half_printed == pytest.approx(half, abs=5e-3)
    for n in (0, 1):
        trial = out / "s" / f"trial-{n}"
        assert yaml.safe_load((trial / "config.yaml").read_text())["training"]["seed"] == n
        assert run("load_sb3.py", trial, "--episodes", 1).returncode == 0
    report = run("tune_sb3.py", "--report", "--study", "h", "--out", out)
    assert report.returncode == 0 and (out / "h" / "objective.png").stat().st_size > 5000
    best = yaml.safe_load((out / "h" / "best_config.yaml").read_text())
    lr = best["hyperparams"]["learning_rate"]
    assert 1e-4 <= lr <= 1e-3 and f"learning_rate={lr:.4g}" in report.stdout
    trained = run("run_sb3.py", "--config", out / "h" / "best_config.yaml", "--timesteps", 128, "--out",
                  tmp_path / "again", "--no-progress")
    assert trained.returncode == 0, trained.stderr


@pytest.mark.slow
def test_a_dead_workers_trial_is_retried_and_continues_from_its_checkpoint(tmp_path):
    cfg = tmp_path / "tiny.yaml"
    cfg.write_text(yaml.safe_dump(TINY))
    out = tmp_path / "out"
    args = [sys.executable, "tune_sb3.py", "--config", str(cfg), "--seeds", "3", "--study", "k", "--timesteps", "100000",
            "--out", str(out), "--heartbeat", "1"]
    worker = subprocess.Popen(args, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    checkpoints = out / "k" / "trial-0" / "checkpoints"
    deadline = time.time() + 240
    while time.time() < deadline and not complete_checkpoints(checkpoints.parent):  # statistics, then model
        time.sleep(0.5)
    worker.send_signal(signal.SIGKILL)
    worker.wait()
    time.sleep(3.0)  # past the grace period: the heartbeat has gone stale
    again = run("tune_sb3.py", "--config", cfg, "--seeds", 3, "--study", "k", "--timesteps", 512, "--out", out,
                "--heartbeat", "1", "--n-trials", 1)
    assert again.returncode == 0, again.stderr
    report = run("tune_sb3.py", "--report", "--study", "k", "--out", out)
    assert "| 0 | FAIL |" in report.stdout and "| 1 | COMPLETE |" in report.stdout
    assert "k/trial-0 |" in report.stdout.split("| 1 | COMPLETE |")[1].splitlines()[0]
    trial = out / "k" / "trial-0"
    assert len((trial / "command.txt").read_text().splitlines()) == 2  # the same run folder, continued
    log = yaml.safe_load((trial / "training_log.yaml").read_text())
    assert log[-1]["total_steps"] >= 512


@pytest.mark.slow
def test_rl_zoo3_trains_and_replays_the_env_from_the_shipped_hyperparameter_file(tmp_path):
    """The other route: rl-baselines3-zoo with configs/zoo_ppo_cpg_flat.yml (sizes cut down here)."""
    logs = tmp_path / "logs"
    train = zoo("rl_zoo3.train", "--algo", "ppo", "--env", "QuadrupedA1-v0", "--gym-packages", "env", "-conf",
                ROOT / "configs" / "zoo_ppo_cpg_flat.yml", "-n", 256, "--log-folder", logs, "--seed", 0,
                "--eval-freq", -1, "--vec-env", "dummy", "-params", "n_envs:2", "n_steps:64", "batch_size:64",
                "n_epochs:1")
    assert train.returncode == 0, train.stderr[-2000:]
    model = logs / "ppo" / "QuadrupedA1-v0_1" / "QuadrupedA1-v0.zip"
    assert model.is_file()
    assert "motor_control_mode: CPG" in (logs / "ppo" / "QuadrupedA1-v0_1" / "QuadrupedA1-v0" / "config.yml").read_text()
    enjoy = zoo("rl_zoo3.enjoy", "--algo", "ppo", "--env", "QuadrupedA1-v0", "--gym-packages", "env", "-f", logs,
                "-n", 50, "--no-render")
    assert enjoy.returncode == 0, enjoy.stderr[-2000:]
    assert "Loading running average" in enjoy.stdout


POSTGRES = os.environ.get("TEST_POSTGRES_URL")


@pytest.mark.slow
@pytest.mark.parametrize("backend", ["sqlite", pytest.param("postgresql", marks=pytest.mark.skipif(
    not POSTGRES, reason="no PostgreSQL server: set TEST_POSTGRES_URL, or run .ci/run, which starts a throwaway one"))])
def test_two_workers_on_one_machine_share_a_study(tmp_path, backend):
    cfg = tmp_path / "tiny.yaml"
    cfg.write_text(yaml.safe_dump(TINY))
    space = tmp_path / "space.yaml"
    space.write_text(yaml.safe_dump({"hyperparams.learning_rate": {"type": "float", "low": 1e-4, "high": 1e-3}}))
    out = tmp_path / "out"
    study = f"two-{backend}-{os.getpid()}-{time.time_ns()}"
    storage = ["--storage", POSTGRES] if backend == "postgresql" else []
    args = [sys.executable, "tune_sb3.py", "--config", str(cfg), "--space", str(space), "--study", study, "--n-trials",
            "2", "--timesteps", "256", "--out", str(out), *storage]
    workers = [subprocess.Popen(args, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
               for _ in range(2)]
    for w in workers:
        _, err = w.communicate(timeout=600)
        assert w.returncode == 0, err[-2000:]
        assert "Warning" not in err
    report = run("tune_sb3.py", "--report", "--study", study, "--out", out, *storage)
    assert report.returncode == 0, report.stderr
    # Four trials between the two workers, each finished or stopped by the median pruner, none failed,
    # no trial number or run folder used twice.
    rows = [line.split("|") for line in report.stdout.splitlines() if line.startswith("| ") and "state" not in line]
    assert sorted(int(r[1]) for r in rows) == [0, 1, 2, 3]
    assert {r[2].strip() for r in rows} <= {"COMPLETE", "PRUNED"}
    assert len({r[7].strip() for r in rows}) == 4
    assert len({p.name for p in (out / study).glob("trial-*")}) == 4


@pytest.mark.parametrize("message, retried", [("relation \"studies\" already exists", True),
                                              ("permission denied for schema public", False)])
def test_a_storage_racing_another_worker_to_create_its_tables_retries(monkeypatch, tmp_path, message, retried):
    """PostgreSQL reports the loser of two workers creating a fresh study's tables as a programming error."""
    import optuna
    import sqlalchemy.exc

    real, calls = optuna.storages.RDBStorage, []

    def flaky(url, **kwargs):
        calls.append(url)
        if len(calls) == 1:
            raise sqlalchemy.exc.ProgrammingError("CREATE TABLE studies", {}, Exception(message))
        return real(url, **kwargs)

    monkeypatch.setattr(optuna.storages, "RDBStorage", flaky)
    monkeypatch.setattr(tuning.time, "sleep", lambda s: None)
    url = f"sqlite:///{tmp_path / 'race.db'}"
    if retried:
        assert isinstance(tuning.make_storage(url), real) and len(calls) == 2
    else:
        with pytest.raises(sqlalchemy.exc.ProgrammingError, match="permission denied"):
            tuning.make_storage(url)
        assert len(calls) == 1


@pytest.mark.parametrize("space, storage, message", [
    ({"hyperparams.learnin_rate": {"type": "float", "low": 1e-4, "high": 1e-3}}, None, "no hyperparameter"),
    ({"hyperparams.learning_rate": {"type": "float", "low": 1e-3, "high": 1e-3}}, None, "low < high"),
    ({"env.action_options.cpg.coupling_strength": {"type": "float", "low": -3.0, "high": 1.0}}, None,
     "coupling_strength"),
    ({"hyperparams.learning_rate": {"type": "float", "low": 1e-4, "high": 1e-3}},
     "postgresql+psycopg://nobody@127.0.0.1:1/none", "cannot open the storage"),
])
def test_bad_input_exits_2_before_training(tmp_path, space, storage, message):
    cfg = tmp_path / "tiny.yaml"
    cfg.write_text(yaml.safe_dump(TINY))
    path = tmp_path / "space.yaml"
    path.write_text(yaml.safe_dump(space))
    extra = ["--storage", storage] if storage else []
    result = run("tune_sb3.py", "--config", cfg, "--space", path, "--study", "bad", "--out", tmp_path / "out", *extra)
    assert result.returncode == 2 and message in result.stderr
    assert not list((tmp_path / "out").rglob("trial-*"))


def test_timesteps_below_the_evaluation_interval_exit_2(tmp_path):
    cfg = tmp_path / "tiny.yaml"
    cfg.write_text(yaml.safe_dump(TINY))
    result = run("tune_sb3.py", "--config", cfg, "--seeds", 0, "--study", "short", "--timesteps", 64,
                 "--out", tmp_path / "out")
    assert result.returncode == 2 and "below the evaluation interval" in result.stderr
    assert not list((tmp_path / "out").rglob("trial-*"))


@pytest.mark.slow
def test_a_study_whose_every_trial_failed_exits_non_zero(tmp_path):
    """Trials whose sampled evaluation interval lies beyond their budget fail; the study says so."""
    cfg = tmp_path / "tiny.yaml"
    cfg.write_text(yaml.safe_dump(TINY))
    space = tmp_path / "space.yaml"
    space.write_text(yaml.safe_dump({"training.eval_freq": {"type": "int", "low": 100000, "high": 200000}}))
    result = run("tune_sb3.py", "--config", cfg, "--space", space, "--study", "doomed", "--n-trials", 2,
                 "--timesteps", 256, "--out", tmp_path / "out")
    assert result.returncode == 1, result.stdout + result.stderr
    assert "every trial of study doomed failed" in result.stderr
