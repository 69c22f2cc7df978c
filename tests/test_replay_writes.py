"""Replay never writes into models/: a shipped policy's eval.json cannot be overwritten by accident."""

import hashlib
import subprocess
import sys
from pathlib import Path

import pytest

from load_sb3 import default_out

ROOT = Path(__file__).resolve().parent.parent


@pytest.mark.parametrize("out", ["models/flat", "models/flat/eval", "models"])
def test_an_out_folder_inside_models_is_refused_and_nothing_changes(out):
    shipped = ROOT / "models" / "flat" / "eval.json"
    before = hashlib.sha256(shipped.read_bytes()).hexdigest()
    result = subprocess.run([sys.executable, "load_sb3.py", "models/flat", "--episodes", "1", "--out", out],
                            cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert result.returncode == 2
    errors = [line for line in result.stderr.splitlines() if "error" in line]
    assert len(errors) == 1 and "never writes into" in errors[0], result.stderr
    assert hashlib.sha256(shipped.read_bytes()).hexdigest() == before
    assert not (ROOT / "models" / "flat" / "eval").exists()


def test_a_shipped_policy_replays_into_results_by_default(tmp_path):
    assert default_out(ROOT / "models" / "terrain") == Path("results/eval/terrain")
    assert default_out(tmp_path / "run") == tmp_path / "run" / "eval"


def test_eval_json_records_what_it_was_measured_on(tmp_path):
    """``seeds`` (integers), ``commands``, ``terrain_options``, ``start_noise``, ``git_commit`` and
    ``success_rule``, under those names."""
    import json

    import load_sb3

    assert load_sb3.main([str(ROOT / "models" / "flat"), "--episodes", "2", "--seed", "6000", "--command", "0.5", "1.0",
                          "--episode-seconds", "1", "--out", str(tmp_path)]) == 0
    summary = json.loads((tmp_path / "eval.json").read_text())
    assert summary["seeds"] == [6000, 6001] and summary["commands"] == [0.5, 1.0]
    # models/flat trained at 0.05 rad joint and 0.3 rad phase noise: replay starts as noisy by default.
    assert summary["start_noise"] == {"initial_joint_noise_rad": 0.05, "initial_phase_noise_rad": 0.3,
                                      "setting": "training"}
    assert summary["terrain_options"] == {} and summary["success_rule"] == "rear_foot"
    assert "rear-most foot" in summary["success_definition"]
    assert load_sb3.main([str(ROOT / "models" / "flat"), "--episodes", "1", "--seed", "6000", "--start-noise", "mild",
                          "--success-rule", "trunk", "--episode-seconds", "1", "--out", str(tmp_path / "mild")]) == 0
    mild = json.loads((tmp_path / "mild" / "eval.json").read_text())
    assert mild["start_noise"] == {"initial_joint_noise_rad": 0.02, "initial_phase_noise_rad": 0.1, "setting": "mild"}
    assert mild["success_rule"] == "trunk"
    assert summary["git_commit"] is None or len(summary["git_commit"]) == 40
