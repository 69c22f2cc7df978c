"""run_cpg.py end to end: the trot walks in the physics, outputs are complete, bad input exits 2."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import run_cpg
from cpg.gaits import gait_phases
from cpg.presets import get_preset
from cpg.heading import HeadingCorrection
from utils.rollouts import RolloutConfig, rollout_metrics, run_cpg_rollout
from utils import gait_analysis as ga

ROOT = Path(__file__).resolve().parent.parent
REQUIRED_LOG_KEYS = (
    "t", "base_position", "base_orientation", "base_velocity", "joint_position", "joint_position_desired",
    "joint_velocity", "joint_torque", "foot_position", "foot_position_desired", "foot_contact",
    "cpg_r", "cpg_theta", "cpg_dr", "cpg_dtheta",
)


def test_trot_walks_forward_for_5_s(tmp_path):
    assert run_cpg.main(["--gait", "trot", "--duration", "5", "--seed", "3", "--out", str(tmp_path)]) == 0
    metrics = json.loads((tmp_path / "metrics.json").read_text())
    assert metrics["fell"] is False
    assert metrics["forward_speed_m_s"] >= 0.2
    assert metrics["lateral_drift_ratio"] <= 0.05
    assert metrics["yaw_drift_rad"] <= 0.3
    for png in ("cpg_states.png", "foot_tracking.png", "footfall.png"):
        assert (tmp_path / png).stat().st_size > 10_000
    log = np.load(tmp_path / "log.npz")
    n = len(log["t"])
    assert n == 5000
    shapes = {"base_position": (n, 3), "base_orientation": (n, 4), "joint_position": (n, 12),
              "foot_position": (n, 4, 3), "foot_position_desired": (n, 4, 3), "foot_contact": (n, 4), "cpg_r": (n, 4)}
    for key in REQUIRED_LOG_KEYS:
        assert key in log.files
    for key, shape in shapes.items():
        assert log[key].shape == shape
    assert log["foot_contact"].dtype == bool
    # The metrics file is recomputable from the log: numbers come from the physics.
    again = ga.locomotion_metrics(dict(log), 0.001, table_phases=gait_phases("trot"))
    assert again["forward_speed_m_s"] == pytest.approx(metrics["forward_speed_m_s"])
    # Diagonal pairs land together, the two diagonals half a cycle apart.
    assert metrics["phase_error_max_rad"] < 0.5


def test_trot_contacts_follow_the_diagonal_pattern():
    preset = get_preset("trot")
    config = RolloutConfig(duration_s=4.0, seed=1)
    log = run_cpg_rollout(preset.params, config)
    contact = ga.debounce_all(log["foot_contact"][1000:], 0.001, 0.01)
    same_diagonal = np.mean(contact[:, 0] == contact[:, 3]), np.mean(contact[:, 1] == contact[:, 2])
    opposite = np.mean(contact[:, 0] == contact[:, 1])
    assert min(same_diagonal) > 0.9
    assert opposite < 0.6


def test_heading_correction_steers_back():
    """Start yawed by 0.2 rad: open loop keeps the wrong heading, the correction removes it."""
    params = get_preset("trot").params
    open_loop = HeadingCorrection(enabled=False).step_scale(0.0, 0.2)
    closed = HeadingCorrection(enabled=True).step_scale(0.0, 0.2)
    np.testing.assert_allclose(open_loop, 1.0)
    # Yawed left: left legs (FL, RL) take longer strides than right legs to turn right.
    assert closed[1] > 1 > closed[0] and closed[3] > 1 > closed[2]
    log = run_cpg_rollout(params, RolloutConfig(duration_s=4.0, heading=HeadingCorrection(enabled=True)))
    m = rollout_metrics(params, RolloutConfig(duration_s=4.0, heading=HeadingCorrection(enabled=True)), log)
    assert m["heading_correction"] is True and m["fell"] is False


@pytest.mark.parametrize(
    "args, message",
    [
        (["--gait", "canter"], "invalid choice"),
        (["--preset", "trot-medium"], "invalid choice"),
        (["--duration", "-1"], "--duration must be a positive"),
        (["--duration", "nan"], "--duration must be a positive"),
        (["--out", "/proc/not-writable"], "not writable"),
        (["--mu", "-1"], "mu must be positive"),
    ],
)
def test_bad_input_exits_2_before_simulating(args, message):
    proc = subprocess.run([sys.executable, "run_cpg.py", *args], cwd=ROOT, capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2
    assert message in proc.stderr
