"""The seed protocol: held-out seeds are refused by every selection path, with one line."""

import subprocess
import sys
from pathlib import Path

import pytest

from training.recipes import RecipeError, Stage, stage_configs
from utils.seeds import HELD_OUT, SELECTION, check_selection_seeds, check_training_seed, held_out
from training.selection import SelectionConfig

ROOT = Path(__file__).resolve().parent.parent


def test_the_ranges_are_disjoint_and_name_the_shipped_tables_seeds():
    for selection in SELECTION:
        for final in HELD_OUT:
            assert not set(selection) & set(final)
    assert held_out(7000) and held_out(50000) and held_out(59999)  # the flat and the terrain tables' seeds
    assert not held_out(6000) and not held_out(45000) and not held_out(46059) and not held_out(0)


@pytest.mark.parametrize("seeds", [[50000], range(49990, 50010), [7005]])
def test_held_out_seeds_are_refused(seeds):
    with pytest.raises(ValueError, match="held out") as err:
        check_selection_seeds(seeds, "selection")
    assert "\n" not in str(err.value)
    with pytest.raises(ValueError, match="held out"):
        SelectionConfig(seed=min(seeds), episodes=len(seeds))


def test_a_training_seed_whose_evaluation_plays_held_out_seeds_is_refused():
    check_training_seed({"seed": 127, "eval_episodes": 8})
    with pytest.raises(ValueError, match="periodic evaluation"):
        check_training_seed({"seed": 40000, "eval_episodes": 8})


def test_a_recipe_stage_whose_training_evaluation_plays_held_out_seeds_is_refused():
    stage = Stage("s", ("configs/ppo.yaml",), 41000, 1000, "scratch")
    with pytest.raises(RecipeError, match="held out"):
        stage_configs((stage,))


@pytest.mark.parametrize("args", [["benchmarks/select_checkpoint.py", "models/flat", "--seeds", "50000"],
                                  ["benchmarks/select_checkpoint.py", "models/flat", "--seeds", "7000",
                                   "--episodes", "10"],
                                  ["run_sb3.py", "--seed", "40000", "--timesteps", "1000", "--out", "{tmp}/run"],
                                  ["tune_sb3.py", "--seeds", "0", "40000", "--study", "s", "--timesteps", "100000",
                                   "--out", "{tmp}/tune"]])
def test_the_command_lines_exit_2_on_held_out_seeds(tmp_path, args):
    args = [a.replace("{tmp}", str(tmp_path)) for a in args]
    result = subprocess.run([sys.executable, *args], cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert result.returncode == 2
    errors = [line for line in result.stderr.splitlines() if "error" in line]
    assert len(errors) == 1 and "held out" in errors[0], result.stderr
