"""Every shipped policy replays one seeded episode exactly as before the terrain and physics
refactors: ``tests/data/replay_baseline.json`` holds what the code before them produced (same
seed, same settings), recorded on an AVX2 machine with ``utils/reproducibility.py``'s cap, under
the replay protocol of the time (mild start noise, the trunk success rule); a policy shipped after
them (``models/a1``, on its training grid) holds the episode it replayed when it shipped."""

import json
from pathlib import Path

import pytest

import load_sb3

ROOT = Path(__file__).resolve().parent.parent
BASELINE = json.loads((ROOT / "tests" / "data" / "replay_baseline.json").read_text())


def test_every_shipped_policy_has_a_baseline():
    assert sorted(BASELINE) == sorted(p.parent.name for p in (ROOT / "models").glob("*/model.zip"))


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(BASELINE))
def test_shipped_policy_replays_its_baseline_episode(tmp_path, name):
    recorded = BASELINE[name]
    assert load_sb3.main([str(ROOT / "models" / name), *recorded["args"], "--start-noise", "mild",
                          "--success-rule", "trunk", "--out", str(tmp_path)]) == 0
    replay = json.loads((tmp_path / "eval.json").read_text())["per_episode"][0]
    assert (replay["length"], replay["fell"], replay["success"]) == (recorded["length"], recorded["fell"],
                                                                     recorded["success"])
    assert replay["return"] == pytest.approx(recorded["return"], rel=1e-9)
    assert replay["distance_m"] == pytest.approx(recorded["distance_m"], rel=1e-9, abs=1e-9)
