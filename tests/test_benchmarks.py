"""Every benchmark runs end to end at a tiny size and writes or prints what its docstring says.

The numbers are not checked here (they are measurements, quoted from full-size runs); the
point is that the commands the docs show still run after a change.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
pytestmark = pytest.mark.slow


def test_gait_table(tmp_path, run_script):
    out = run_script("benchmarks/gait_table.py", "--seeds", 1, "--duration", 1.5, "--presets", "trot", "pace",
              "--workers", 1, "--out", tmp_path)
    rows = json.loads((tmp_path / "rows.json").read_text())
    assert [r["preset"] for r in rows] == ["trot", "pace"]
    for r in rows:  # what the simulated robot did: walked forward on its commanded duty factor, upright
        assert r["falls"] == 0 and r["speed_mean_m_s"] > 0.1 and r["cost_of_transport"] > 0
        assert abs(r["duty_front"] - r["duty_commanded"]) < 0.2 and abs(r["duty_hind"] - r["duty_commanded"]) < 0.2
    table = (tmp_path / "table.md").read_text()
    assert "| trot |" in table and "| pace |" in table and "| trot |" in out


def test_policy_inference(run_script):
    out = run_script("benchmarks/policy_inference.py", "--runs", "models/flat", "--observations", 20, "--rounds", 1)
    assert "| models/flat |" in out and "| yes |" in out


def _number_after(text: str, label: str) -> float:
    """The first number after ``label`` in ``text``."""
    import re

    match = re.search(re.escape(label) + r"[^0-9\-]*(-?[0-9.]+(?:e-?[0-9]+)?)", text)
    assert match, f"{label!r} not in the output"
    return float(match.group(1))


def test_robot_core(run_script):
    """The kinematics agree with PyBullet to float noise, and both PD laws stand the robot level at its height."""
    out = run_script("benchmarks/robot_core.py")
    assert _number_after(out, "FK vs PyBullet foot links (500 configs): max") < 1e-6
    assert _number_after(out, "Jacobian vs pybullet.calculateJacobian:") < 1e-6
    assert _number_after(out, "IK round trip over") > 1000
    assert _number_after(out, "workspace points: max") < 1e-9
    assert 0.26 < _number_after(out, "standing 5 s, joint PD: height") < 0.31
    assert 0.25 < _number_after(out, "standing 5 s, Cartesian PD: height") < 0.31
    assert _number_after(out, "RMS error") < 10.0  # mm, tracking a 3 cm circle


def test_env_throughput(run_script):
    out = run_script("benchmarks/env_throughput.py", "--steps", 60, "--rounds", 1, "--reset-every", 30)
    lines = [l.split() for l in out.splitlines() if l.split() and l.split()[0] in ("PD", "CPG", "CARTESIAN_PD")]
    assert [l[0] for l in lines] == ["PD", "CPG", "CARTESIAN_PD"]
    assert all(float(l[1]) > 0 and float(l[3]) > 0 for l in lines)


def test_soak(run_script):
    out = run_script("benchmarks/soak.py", "--steps", 600, "--episode-steps", 50)
    assert "resets" in out and "RSS" in out


def test_cpg_constant_baseline(tmp_path, run_script):
    out = run_script("benchmarks/cpg_constant_baseline.py", "--seeds", 1, "--duration", 0.3, "--commands", 0.5,
              "--out", tmp_path / "baseline.json")
    summary = json.loads((tmp_path / "baseline.json").read_text())
    assert len(summary["grid"]) == 45 and "constant actions never fell" in out


def test_steering_probe(tmp_path, run_script):
    out = run_script("benchmarks/steering_probe.py", "--config", "recipes/omni.yaml:omni_feedback", "--seeds", 1,
                     "--mu", 1.5, "--rate-hz", 2.0, "--duration", 0.3, "--settle", 0.1, "--out", tmp_path)
    table = json.loads((tmp_path / "probe.json").read_text())["recipes/omni.yaml:omni_feedback"]
    assert set(table) >= {"back", "left", "right", "turn_left", "turn_right"}
    assert all(row["cells"] == 1 for row in table.values()) and "of 7 cells stood" in out


@pytest.mark.filterwarnings("ignore:You have specified a mini-batch size:UserWarning")  # a 1,024-step budget
def test_training_cost_ppo_and_sac(tmp_path, run_script, monkeypatch):
    from stable_baselines3.common import utils as sb3_utils

    fallbacks, configure = [], sb3_utils.configure_logger  # SB3's own set-up: a new temp folder per model

    def spy(*args, **kwargs):
        fallbacks.append(args)
        return configure(*args, **kwargs)

    monkeypatch.setattr(sb3_utils, "configure_logger", spy)
    short = tmp_path / "short.yaml"
    short.write_text(yaml.safe_dump({"env": {"max_episode_steps": 100}, "hyperparams": {"n_steps": 128}}))
    run_script("benchmarks/training_cost.py", "--modes", "CPG", "PD", "--budget", 1024, "--eval-every", 512,
               "--eval-episodes", 1, "--n-envs", 2, "--config", short, "--out", tmp_path)
    cfg = tmp_path / "sac.yaml"
    cfg.write_text(yaml.safe_dump({"algo": "sac", "hyperparams": {"learning_starts": 100, "buffer_size": 2000},
                                   "env": {"max_episode_steps": 100}}))
    run_script("benchmarks/training_cost.py", "--algo", "sac", "--config", cfg, "--modes", "CPG", "--budget", 400,
        "--eval-every", 200, "--eval-episodes", 1, "--label", "sac", "--out", tmp_path)
    ppo, sac = json.loads((tmp_path / "CPG.json").read_text()), json.loads((tmp_path / "CPG-sac.json").read_text())
    assert ppo["algo"] == "ppo" and sac["algo"] == "sac"
    assert json.loads((tmp_path / "PD.json").read_text())["curve"]  # PD trains from the CPG defaults' config
    assert len(ppo["curve"]) >= 1 and len(sac["curve"]) >= 1
    assert all("tracking_error_m_s" in p for p in sac["curve"])
    assert (tmp_path / "learning_curves.png").stat().st_size > 1000
    assert ppo["layout"] == {"n_envs": 2, "vec": "DummyVecEnv", "workers": 0, "torch_threads": 1, "update_threads": 1}
    layout = tmp_path / "layout.yaml"  # models/a1's layout (configs/robot/fast_training.yaml), at a tiny size
    layout.write_text(yaml.safe_dump({"env": {"max_episode_steps": 100, "time_step": 0.002, "action_repeat": 5},
                                      "hyperparams": {"n_steps": 64, "batch_size": 64},
                                      "training": {"vec": "subproc", "workers": 1, "update_threads": 2}}))
    run_script("benchmarks/training_cost.py", "--modes", "CPG", "--budget", 256, "--eval-every", 128,
               "--eval-episodes", 1, "--n-envs", 2, "--config", layout, "--label", "fast", "--out", tmp_path)
    fast = json.loads((tmp_path / "CPG-fast.json").read_text())
    assert fast["layout"] == {"n_envs": 2, "vec": "WorkerVecEnv", "workers": 1, "torch_threads": 1, "update_threads": 2}
    assert fast["env"]["time_step"] == 0.002 and fast["curve"]
    assert fallbacks == []  # the benchmark's own logger, no SB3 log folder left behind


def test_offpolicy_throughput(tmp_path, run_script):
    out = run_script("benchmarks/offpolicy_throughput.py", "--steps", 40, "--learning-starts", 100, "--only",
              "sac-4env-utd0.25", "tqc-4env-utd0.25", "--out", tmp_path)
    rows = json.loads((tmp_path / "offpolicy_throughput.json").read_text())
    assert [r["variant"] for r in rows] == ["sac-4env-utd0.25", "tqc-4env-utd0.25"]
    assert all(r["gradient_steps"] > 0 and r["utd"] == pytest.approx(0.25, abs=0.1) for r in rows)
    assert "gradient steps/s" in out


def test_env_step_cost(tmp_path, run_script):
    """Two checkouts (this one and a copy of its code) step a recipe stage's env, each in its own
    process, and the table and JSON give both; a folder that is not the project, or this
    checkout again, is refused."""
    import shutil

    copy = tmp_path / "copy"
    shutil.copytree(ROOT, copy, ignore=shutil.ignore_patterns(".git", ".venv", "runs", "results", "models", "wip",
                                                              "docs", "tests", "*.pyc", "__pycache__"))
    (copy / "models").symlink_to(ROOT / "models")  # the recipes' starting policies
    out = run_script("benchmarks/env_step_cost.py", "recipes/a1.yaml:a1_grid_feet", "--checkout", copy,
                     "--steps", 30, "--warmup", 5, "--rounds", 1, "--out", tmp_path / "cost.json")
    record = json.loads((tmp_path / "cost.json").read_text())
    assert set(record["us_per_step"]) == {str(ROOT), str(copy.resolve())}
    assert all(len(v) == 1 and v[0] > 0 for v in record["us_per_step"].values())
    assert "1.00x this checkout's" in out and str(copy.resolve()) in out
    for bad in (tmp_path / "empty", ROOT):
        with pytest.raises(SystemExit) as refused:
            run_script("benchmarks/env_step_cost.py", "recipes/a1.yaml:a1_grid_feet", "--checkout", bad)
        assert refused.value.code == 2


def test_swing_heights(tmp_path, run_script):
    out = run_script("benchmarks/swing_heights.py", "--policy", "models/omni", "--course", "flat", "--seed", 40000,
                     "--episodes", 1, "--vx", 0.5, "--out", tmp_path)
    row = json.loads((tmp_path / "swing_heights.json").read_text())["episodes"][0]
    assert not row["fell"] and row["trunk_x_m"] > 2.0  # walked its 10 s
    assert all(0.01 < a < 0.2 for a in row["apex_m"]) and row["commanded_m"] is None  # omni has no swing channel
    assert "| 40000 |" in out
