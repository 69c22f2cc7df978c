"""The world and performance benchmarks run at a tiny size and write what they print."""

import json
import sys
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "benchmarks"))

import physics_fidelity  # noqa: E402
import training_profile  # noqa: E402
import world_throughput  # noqa: E402


def test_world_throughput_rows_hold_both_engines_ratios(tmp_path):
    out = tmp_path / "world.json"
    assert world_throughput.main(["--steps", "20", "--rounds", "1", "--resets", "2", "--out", str(out)]) == 0
    rows = json.loads(out.read_text())["rows"]
    assert {(r["simulator"], r["terrain"]) for r in rows} >= {("pybullet", "grid"), ("mujoco", "grid")}
    reference = [r for r in rows if (r["simulator"], r["terrain"]) == ("pybullet", "mixed")][0]
    assert reference["ratio_to_pybullet_mixed"] == pytest.approx(1.0)
    assert all(r["steps_per_s"] > 0 and r["reset_ms"] > 0 and r["build_s"] > 0 for r in rows)


def test_training_profile_shares_cover_the_measured_time(tmp_path):
    from training.recipes import stage_config_of

    config = stage_config_of("recipes/a1.yaml:a1_grid")
    config["training"].update(n_envs=1, vec="dummy", workers=0)
    config["hyperparams"].update(n_steps=64, batch_size=64, n_epochs=1)
    config["env"]["terrain_options"] = {"rows": 2, "kinds": ["flat", "rough"]}
    path = tmp_path / "config.yaml"
    path.write_text(yaml.safe_dump(config))
    out = tmp_path / "profile.json"
    assert training_profile.main(["--run", str(path), "--iterations", "1", "--out", str(out)]) == 0
    shares = json.loads(out.read_text())["shares"]
    assert set(shares) == set(training_profile.PIECES)
    assert all(v >= 0 for v in shares.values()) and 0.9 < sum(shares.values()) < 1.1
    assert shares["physics"] > 0.05 and shares["heightmap_rays"] > 0 and shares["ppo_update"] > 0


@pytest.mark.parametrize("text, message", [("pybullet:3x3", "10 ms"), ("isaac:1x10", "unknown engine"),
                                           ("pybullet-1x10", "ENGINE:MSxREPEAT")])
def test_physics_fidelity_refuses_settings_it_cannot_run(text, message):
    with pytest.raises(ValueError, match=message):
        physics_fidelity.parse_setting(text)
    assert physics_fidelity.parse_setting("mujoco:2x5") == ("mujoco", 0.002, 5)


def test_training_speed_measures_both_layouts_side_by_side(tmp_path):
    import training_speed

    base = {"env": {"motor_control_mode": "CPG", "task": "velocity"},
            "training": {"n_envs": 3, "vec": "dummy"},
            "hyperparams": {"n_steps": 32, "batch_size": 64, "n_epochs": 1, "policy_kwargs": {"net_arch": [16]}}}
    path = tmp_path / "base.yaml"
    path.write_text(yaml.safe_dump(base))
    out = tmp_path / "speed.json"
    assert training_speed.main([str(path), str(path), "--set", "env.time_step=0.002", "--set", "env.action_repeat=5",
                                "--set", "training.vec=subproc", "--set", "training.workers=2",
                                "--set", "training.update_threads=2", "--rounds", "1", "--out", str(out)]) == 0
    result = json.loads(out.read_text())
    assert result["layouts"] == {
        "reference": {"n_envs": 3, "vec": "DummyVecEnv", "torch_threads": 1, "update_threads": 1, "processes": 1},
        "candidate": {"n_envs": 3, "vec": "WorkerVecEnv", "torch_threads": 1, "update_threads": 2, "processes": 2}}
    assert result["ratio"] > 0 and len(result["rates"]["candidate"]) == 1
    with pytest.raises(SystemExit):
        training_speed.main([str(path), str(path), "--set", "env.time_step=0.005"])  # a 50 ms control step
