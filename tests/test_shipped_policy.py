"""The shipped flat-ground CPG policy replays and tracks commanded speeds."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
MODEL = ROOT / "models" / "flat"


def test_shipped_run_folder_is_complete_and_small():
    for name in ("model.zip", "vecnormalize.pkl", "config.yaml", "eval.json"):
        path = MODEL / name
        assert path.is_file(), f"{path} is missing"
        assert path.stat().st_size < 10 * 1024 * 1024


@pytest.mark.slow
def test_shipped_policy_tracks_the_command(tmp_path):
    """Seeded episodes at three commanded speeds: no fall, each within ±0.15 m/s."""
    commands = [0.5, 1.25, 2.0]
    result = subprocess.run(
        [sys.executable, "load_sb3.py", str(MODEL), "--episodes", "2", "--seed", "123", "--command",
         *map(str, commands), "--out", str(tmp_path)],
        cwd=ROOT, capture_output=True, text=True, timeout=600,
    )
    assert result.returncode == 0, result.stderr
    summary = json.loads((tmp_path / "eval.json").read_text())
    assert summary["falls"] == 0
    assert sorted(float(c) for c in summary["per_command"]) == commands
    episodes = summary["per_episode"]
    assert len(episodes) == 6
    for episode in episodes:
        assert episode["length"] == 1000
        assert abs(episode["forward_speed_m_s"] - episode["command"]) <= 0.15
