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
from evaluation.rollouts import RolloutConfig, rollout_metrics, run_cpg_rollout
from analysis import gait_analysis as ga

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
    """Start yawed by 0.2 rad: open loop keeps the wrong heading and walks off the start line;
    the correction turns the trunk back and returns to the line (yaw read from PyBullet's base
    orientation, the lateral offset from its base position)."""
    import pybullet as pb

    params = get_preset("trot").params
    closed = HeadingCorrection(enabled=True).step_scale(0.0, 0.2)
    # Yawed left: left legs (FL, RL) take longer strides than right legs to turn right.
    assert closed[1] > 1 > closed[0] and closed[3] > 1 > closed[2]
    ends = {}
    for enabled in (False, True):
        config = RolloutConfig(duration_s=4.0, seed=0, initial_yaw_rad=0.2, heading=HeadingCorrection(enabled=enabled))
        log = run_cpg_rollout(params, config)
        assert np.isnan(log["fell_at"])
        yaw = np.array([pb.getEulerFromQuaternion(q)[2] for q in log["base_orientation"]])
        assert yaw[0] == pytest.approx(0.2, abs=0.01)
        ends[enabled] = (abs(yaw[-1]), abs(log["base_position"][-1, 1]), log["base_position"][-1, 0])
    (yaw_open, y_open, x_open), (yaw_closed, y_closed, x_closed) = ends[False], ends[True]
    assert yaw_open > 0.12 and y_open > 0.1, "open loop should keep walking at the start yaw"
    assert yaw_closed < yaw_open / 2.5, f"heading not corrected: |yaw| {yaw_closed:.3f} vs open loop {yaw_open:.3f}"
    assert y_closed < y_open / 10, f"not back on the start line: |y| {y_closed:.3f} vs open loop {y_open:.3f} m"
    assert x_closed > 0.8 * x_open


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
    from conftest import run_main

    proc = run_main("run_cpg.py", *args)
    assert proc.returncode == 2
    assert message in proc.stderr


def test_hand_tuned_gait_runs_on_the_env_terrain(tmp_path):
    """run_cpg.py --terrain: the trot crosses a 5 cm gap to the finish; a 50 cm gap makes it fall, and
    the rollout stops there (the env's fall test, the same as for a policy)."""
    small, wide = tmp_path / "small", tmp_path / "wide"
    common = ["--preset", "trot-fast", "--terrain", "gaps", "--terrain-option", "num_gaps=1", "--duration", "4",
              "--seed", "1"]
    assert run_cpg.main([*common, "--terrain-option", "gap_width=0.05", "--out", str(small)]) == 0
    assert run_cpg.main([*common, "--terrain-option", "gap_width=0.5", "--out", str(wide)]) == 0
    m = json.loads((small / "metrics.json").read_text())
    assert m["terrain"] == "gaps" and m["terrain_options"]["gap_width"] == 0.05
    assert m["reached_finish"] and not m["fell"] and m["distance_m"] > 3.0
    log = np.load(small / "log.npz")
    assert len(log["t"]) == 4000 and all(k in log.files for k in REQUIRED_LOG_KEYS)
    w = json.loads((wide / "metrics.json").read_text())
    assert w["fell"] and not w["reached_finish"] and w["distance_m"] < 2.5
    assert len(np.load(wide / "log.npz")["t"]) == int(round(w["fell_at_s"] * 1000))


def test_bad_terrain_option_exits_2():
    proc = subprocess.run([sys.executable, "run_cpg.py", "--terrain", "gaps", "--terrain-option", "gap_width=-1"],
                          cwd=ROOT, capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2 and "gap_width" in proc.stderr


@pytest.mark.slow
def test_terrain_sweep_writes_the_table_for_policies_and_presets(tmp_path, run_script):
    import csv

    out = run_script("benchmarks/terrain_sweep.py", "--terrain", "gaps", "--parameter", "gap_width", "--values", 0.0,
                     0.3, "--episodes", 1, "--terrain-option", "num_gaps=2", "--episode-seconds", 6, "--policy",
                     "models/flat", "--preset", "trot-fast", "--workers", 1,
                     "--out", tmp_path)
    rows = list(csv.DictReader((tmp_path / "sweep.csv").open()))
    assert list(rows[0]) == ["policy", "terrain", "parameter", "value", "episodes", "successes", "falls",
                             "success_rate", "distance_mean_m", "speed_mean_m_s"]
    by = {(r["policy"], float(r["value"])): r for r in rows}
    # Zero-width gaps are flat ground: the flat policy reaches the finish; 30 cm gaps stop both.
    assert float(by[("models/flat", 0.0)]["success_rate"]) == 1.0
    assert float(by[("models/flat", 0.3)]["success_rate"]) == 0.0
    assert float(by[("preset:trot-fast", 0.3)]["success_rate"]) == 0.0
    assert (tmp_path / "success.png").stat().st_size > 10_000
    assert "| models/flat | 0 |" in out


@pytest.mark.slow
def test_robustness_benchmark_rows_for_a_policy_and_a_preset(tmp_path, run_script):
    import csv

    run_script("benchmarks/robustness.py", "--factors", "payload_kg", "--values", 0, 9, "--commands", 1.0,
               "--episodes", 1, "--duration", 4, "--workers", 1, "--out", tmp_path)
    rows = list(csv.DictReader((tmp_path / "robustness.csv").open()))
    assert {r["policy"] for r in rows} == {"models/flat", "preset:trot"}
    assert len(rows) == 2 * 2 and (tmp_path / "robustness.png").stat().st_size > 10_000
    nominal = [r for r in rows if float(r["value"]) == 0.0]
    assert all(int(r["falls"]) == 0 for r in nominal)
    # A heavier payload slows the hand-tuned trot down (the physics, not a table).
    trot = {float(r["value"]): float(r["speed_mean_m_s"]) for r in rows if r["policy"] == "preset:trot"}
    assert trot[9.0] < trot[0.0]
    with pytest.raises(SystemExit):
        run_script("benchmarks/robustness.py", "--factors", "payload_kg", "friction", "--values", 0, 9)


def _gait_table_speeds() -> dict:
    """preset -> mean speed (m/s) of the measured gait table in docs/robot_and_cpg.md."""
    rows = {}
    for line in (ROOT / "docs" / "robot_and_cpg.md").read_text().splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 10 and cells[1] in ("on", "off"):
            rows[cells[0]] = float(cells[2].split()[0])
    return rows


@pytest.mark.parametrize("name", sorted(__import__("cpg.presets", fromlist=["PRESETS"]).PRESETS))
def test_every_preset_walks_at_its_table_speed(name):
    """Each preset, 3 s on flat ground (seed 0): no fall, and the speed after the 1 s settle within
    30 % of its row in the documented gait table (10 s, seeds 0-4), heading correction as the preset says."""
    table = _gait_table_speeds()
    assert name in table, f"preset {name} has no row in the gait table of docs/robot_and_cpg.md"
    preset = get_preset(name)
    config = RolloutConfig(duration_s=3.0, seed=0, heading=HeadingCorrection(enabled=preset.heading_correction))
    log = run_cpg_rollout(preset.params, config)
    m = rollout_metrics(preset.params, config, log)
    assert m["fell"] is False
    assert m["forward_speed_m_s"] == pytest.approx(table[name], rel=0.3)
