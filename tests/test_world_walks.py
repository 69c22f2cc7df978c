"""A hand-tuned trot walks off a tile of every kind, easiest row, in both engines; the scripts take
the new terrains and refuse impossible ones with one line."""

import subprocess
import sys
from pathlib import Path

import pytest

from cpg.presets import get_preset
from env.terrain import TILE_KINDS, terrain_config
from evaluation.rollouts import RolloutConfig, run_cpg_rollout

ROOT = Path(__file__).resolve().parent.parent
KINDS = [k for k in TILE_KINDS if k != "flat"]


@pytest.mark.slow
@pytest.mark.parametrize("simulator", ["pybullet", "mujoco"])
@pytest.mark.parametrize("kind", KINDS)
def test_trot_walks_off_the_start_tile_without_a_fall(kind, simulator):
    """``trot-fast`` from the centre of a difficulty-0 tile: 6 s without a fall, more than half a
    tile (4 m) from where it started, in the world the engine built itself; out of a pit, where
    the open-loop trot stalls at the risers of 2 cm steps as it does on a stairs course, at least
    4 cm up from the floor it settled on."""
    if simulator == "mujoco":
        pytest.importorskip("mujoco", reason='needs the mujoco extra: pip install -e ".[mujoco]"')
    config = RolloutConfig(duration_s=6.0, seed=0, simulator=simulator,
                           terrain=terrain_config(kind, {"difficulty": 0.0, "tiles_per_side": 3}))
    log = run_cpg_rollout(get_preset("trot-fast").params, config)
    assert not (log["fell_at"] == log["fell_at"]), f"fell at {log['fell_at']} s"
    position = log["base_position"]
    if kind.endswith("_pit"):
        settled = position[: len(position) // 6, 2].min()  # the trunk's lowest in the first second
        assert position[:, 2].max() - settled > 0.04
        return
    start, end = position[0], position[-1]
    assert ((end[:2] - start[:2]) ** 2).sum() ** 0.5 > 4.0


@pytest.mark.parametrize("options", [["--terrain", "grid", "--terrain-option", "proportions=0,0,0,0,0,0,0,0"],
                                     ["--terrain", "pyramid_stairs", "--terrain-option", "stair_height=-0.1"],
                                     ["--terrain", "grid", "--terrain-option", "tile_size_m=-8"],
                                     ["--terrain", "grid", "--terrain-option", "rows=40", "--terrain-option",
                                      "columns=30"],
                                     ["--terrain", "volcano"]])
def test_run_cpg_refuses_impossible_worlds_with_one_line(tmp_path, options):
    result = subprocess.run([sys.executable, "run_cpg.py", *options, "--duration", "0.1", "--out", str(tmp_path)],
                            cwd=ROOT, capture_output=True, text=True)
    assert result.returncode == 2
    assert len([line for line in result.stderr.splitlines() if "error" in line]) == 1, result.stderr
