"""The training and normalize sections parse once into typed configs, and bad ones are refused
with the key named, before any env is built."""

import pytest

from training.run_config import NormalizeConfig, TrainingConfig
from utils.config import default_config


def test_every_shipped_default_parses():
    for algo in ("ppo", "sac"):
        t = TrainingConfig.from_dict(default_config(algo)["training"])
        assert t.n_envs >= 1 and t.symmetry is None and t.eval_env == {}
        assert NormalizeConfig.from_dict(default_config(algo)["normalize"]).clip_obs == 10.0


@pytest.mark.parametrize("section, message", [
    ({"n_env": 4}, "unknown training keys ['n_env']"),
    ({"n_envs": 0}, "training.n_envs must be an integer >= 1"),
    ({"eval_freq": -1}, "training.eval_freq must be an integer >= 0"),
    ({"n_envs": 2.5}, "training.n_envs must be an integer >= 1"),
    ({"timesteps": "many"}, "training.timesteps must be an integer"),
    ({"vec": "threads"}, "training.vec must be one of dummy, subproc"),
    ({"eval_metric": "speed"}, "training.eval_metric must be one of return, success"),
    ({"critic_warmup_steps": -5}, "training.critic_warmup_steps must be an integer >= 0"),
    ({"symmetry": {"weight": -1}}, "training.symmetry: symmetry weight"),
    ({"init_from": "models/flat"}, "training.init_from must be a mapping"),
    ({"eval_env": [1, 2]}, "training.eval_env must be a mapping"),
])
def test_bad_training_sections_name_the_key(section, message):
    with pytest.raises(ValueError, match=message.replace("[", r"\[").replace("]", r"\]")):
        TrainingConfig.from_dict(section)


def test_bad_normalize_sections_name_the_key():
    with pytest.raises(ValueError, match="unknown normalize keys"):
        NormalizeConfig.from_dict({"norm_obs": True, "clip": 5})
    with pytest.raises(ValueError, match="clip_obs must be > 0"):
        NormalizeConfig.from_dict({"clip_obs": 0})


def test_run_sb3_refuses_a_bad_training_section_before_building_anything(tmp_path, capsys):
    import yaml

    import run_sb3

    config = tmp_path / "c.yaml"
    config.write_text(yaml.safe_dump({"training": {"eval_every": 1000}}))
    with pytest.raises(SystemExit) as exit_info:
        run_sb3.main(["--config", str(config), "--timesteps", "64", "--out", str(tmp_path / "run")])
    assert exit_info.value.code == 2
    assert "unknown training keys ['eval_every']" in capsys.readouterr().err
    assert not (tmp_path / "run").exists()


def test_each_action_mode_owns_its_options():
    """A CPG option given to PD or Cartesian PD mode (where nothing would read it) is refused by
    the config check and by the env, naming what the mode takes; the CPG defaults of
    configs/ppo.yaml do not follow a run that switches to PD."""
    from env.actions import check_mode_options, mode_options
    from env.quadruped_gym_env import QuadrupedGymEnv
    from utils.config import for_its_mode

    assert mode_options("PD") == {"joint_range_rad"} and mode_options("CARTESIAN_PD") == {"foot_box_m"}
    assert "cpg_steering" in mode_options("CPG") and "joint_range_rad" not in mode_options("CPG")
    check_mode_options("CPG", {"cpg_steering": True, "cpg": {"coupling_strength": 4.0}})
    with pytest.raises(ValueError, match=r"\['cpg_steering'\] are not read in motor_control_mode PD; it takes: "
                                         "joint_range_rad"):
        check_mode_options("PD", {"cpg_steering": True})
    with pytest.raises(ValueError, match="not read in motor_control_mode CARTESIAN_PD"):
        QuadrupedGymEnv(motor_control_mode="CARTESIAN_PD", action_options={"joint_range_rad": (0.2, 0.5, 0.5)})
    config = default_config("ppo")
    config["env"]["motor_control_mode"] = "PD"
    pd = for_its_mode(config)
    assert pd["env"]["action_options"] == {} and not pd["replay"]["env"].get("action_options")
    config["env"]["action_options"]["cpg_steering"] = True  # set on purpose: refused, not dropped
    assert for_its_mode(config)["env"]["action_options"] == {"cpg_steering": True}


def test_run_sb3_refuses_a_cpg_option_in_pd_mode_and_trains_pd_from_the_defaults(tmp_path, capsys):
    import yaml

    import run_sb3

    config = tmp_path / "c.yaml"
    config.write_text(yaml.safe_dump({"env": {"action_options": {"cpg_duty_factor": 0.7}}}))
    with pytest.raises(SystemExit) as exit_info:
        run_sb3.main(["--config", str(config), "--mode", "PD", "--timesteps", "64", "--out", str(tmp_path / "a")])
    assert exit_info.value.code == 2 and "['cpg_duty_factor'] are not read in motor_control_mode PD" in \
        capsys.readouterr().err
    assert not (tmp_path / "a").exists()
    assert run_sb3.main(["--mode", "PD", "--timesteps", "64", "--n-envs", "1", "--hp", "n_steps=64",
                         "--hp", "batch_size=64", "--out", str(tmp_path / "b"), "--no-progress"]) == 0
    saved = yaml.safe_load((tmp_path / "b" / "config.yaml").read_text())
    assert saved["env"]["motor_control_mode"] == "PD" and saved["env"]["action_options"] == {}
