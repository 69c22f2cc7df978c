"""utils/reproducibility.py: numpy's SIMD kernels capped at AVX2, so episodes replay as recorded."""

import json
import os
import platform
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from utils.reproducibility import AVX512_FEATURES, X86_64_MACHINES, cap_numpy_simd

ROOT = Path(__file__).resolve().parents[1]
X86 = platform.machine().lower() in X86_64_MACHINES

_DIGEST = """
import hashlib, os, sys
{prelude}
import numpy as np
x = np.random.default_rng(0).uniform(-10.0, 10.0, 200_000)
values = np.concatenate([np.sin(x), np.cos(x), np.exp(x / 5), np.arctan2(x, 1.3), np.tanh(x), np.log1p(np.abs(x))])
print(os.environ.get("NPY_DISABLE_CPU_FEATURES", "<unset>") + "|" + hashlib.sha256(values.tobytes()).hexdigest())
"""


def _digest(prelude: str, **env) -> tuple[str, str]:
    """(NPY_DISABLE_CPU_FEATURES as numpy saw it, a digest of numpy's transcendental kernels) in a fresh interpreter."""
    environ = {k: v for k, v in os.environ.items() if k != "NPY_DISABLE_CPU_FEATURES"} | env
    out = subprocess.run([sys.executable, "-c", _DIGEST.format(prelude=prelude)], cwd=ROOT, env=environ,
                         capture_output=True, text=True, check=True).stdout.splitlines()[-1]
    features, digest = out.rsplit("|", 1)
    return features, digest


@pytest.mark.skipif(not X86, reason="the cap applies on x86-64")
def test_importing_the_module_first_gives_the_avx2_kernels_bit_for_bit():
    """The module, imported before numpy, sets the cap, and numpy's results are those of a process
    started with the AVX-512 targets disabled by hand (on an AVX-512 CPU they differ from the
    uncapped ones; on an AVX2 one all three agree)."""
    capped = _digest("import utils.reproducibility")
    by_hand = _digest("", NPY_DISABLE_CPU_FEATURES=AVX512_FEATURES)
    assert capped[0] == AVX512_FEATURES
    assert capped[1] == by_hand[1]


@pytest.mark.skipif(not X86, reason="x86-64 only")
def test_a_users_own_setting_wins_and_a_loaded_numpy_is_left_alone():
    """An empty NPY_DISABLE_CPU_FEATURES keeps every kernel (the user's choice stands); with numpy
    already loaded the module changes nothing and says so."""
    assert _digest("import utils.reproducibility", NPY_DISABLE_CPU_FEATURES="")[0] == ""
    assert _digest("import numpy\nimport utils.reproducibility")[0] == "<unset>"
    assert cap_numpy_simd() is False  # numpy is loaded in this process


def _avx2() -> bool:
    try:
        return bool(np._core._multiarray_umath.__cpu_features__.get("X86_V3"))
    except AttributeError:
        return False


@pytest.mark.slow
@pytest.mark.skipif(not (X86 and _avx2()), reason="the recorded episodes used numpy's AVX2 kernels")
def test_shipped_terrain_policy_replays_its_recorded_held_out_episodes_to_the_last_digit(tmp_path):
    """load_sb3.py (a fresh process) on the first two held-out seeds of models/terrain's eval.json:
    the same return and length as recorded, to the last printed digit (an uncapped AVX-512
    machine replayed none of the first 40 so)."""
    out = tmp_path / "eval"
    shipped = json.loads((ROOT / "models/terrain/eval.json").read_text())
    subprocess.run([sys.executable, "load_sb3.py", "models/terrain", "--episodes", "2", "--seed", str(shipped["seeds"][0]),
                    "--out", str(out)], cwd=ROOT, check=True, capture_output=True,
                   env={k: v for k, v in os.environ.items() if k != "NPY_DISABLE_CPU_FEATURES"} | {"MPLBACKEND": "Agg"})
    replay = json.loads((out / "eval.json").read_text())["per_episode"]
    recorded = {e["seed"]: e for e in shipped["per_episode"]}
    for episode in replay:
        assert episode["length"] == recorded[episode["seed"]]["length"]
        assert episode["return"] == pytest.approx(recorded[episode["seed"]]["return"], rel=1e-9, abs=1e-9)
