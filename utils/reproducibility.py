"""The same episode on every x86 CPU: numpy's SIMD kernels capped at AVX2 before numpy loads.

numpy picks its vectorised ``sin``, ``cos``, ``exp`` … at import from the CPU's features, and
its AVX-512 kernels (``X86_V4``) round some results differently in the last bit from the AVX2
ones (``X86_V3``). A legged robot's episode turns such a bit into a different episode within
seconds: on an AVX-512 machine ``models/terrain`` replayed none of its first 40 held-out
episodes as its ``eval.json`` recorded them (25 of 40 with the same outcome, 29 successes
against 32), and with the cap every one of them to the last digit. The shipped results were
recorded with the AVX2 kernels, so the cap makes them replay exactly on any x86 CPU with AVX2.

Importing this module (every script does, first; a program of your own that uses ``env``
should too, before numpy) sets ``NPY_DISABLE_CPU_FEATURES`` for this process and the processes
it starts, unless the user set it already (an empty value keeps every kernel) or numpy is loaded
already (then nothing can change). On other CPUs (ARM) it does nothing, and episodes agree with
the recorded ones in distribution, not one by one. The feature names are numpy ≥ 2.4's, the
project's floor (``pyproject.toml``).
"""

from __future__ import annotations

import os
import platform
import sys

AVX512_FEATURES = "X86_V4 AVX512_ICL AVX512_SPR"
"""numpy's (≥ 2.4) dispatch targets above AVX2 on x86-64."""
X86_64_MACHINES = ("x86_64", "amd64")
"""``platform.machine()`` (lower case) of an x86-64 CPU."""


def cap_numpy_simd() -> bool:
    """Set ``NPY_DISABLE_CPU_FEATURES`` to the AVX-512 targets unless the user set it; True if this
    process's numpy is still to load on an x86-64 CPU (so the variable takes effect), else False."""
    if platform.machine().lower() not in X86_64_MACHINES or "numpy" in sys.modules:
        return False
    os.environ.setdefault("NPY_DISABLE_CPU_FEATURES", AVX512_FEATURES)
    return True


cap_numpy_simd()
