"""The seed protocol: which seeds train, which select, which are held out, named once for every run.

- **training**: a run's ``--seed`` and what derives from it (its envs' seeds ``seed + rank``, its
  periodic evaluations at ``seed + 10000``): anything outside the two ranges below;
- **selection** (:data:`SELECTION`: 6000-6999, the flat policies', and 40000-49999, the terrain
  policies' 45000-45079 and probes 46000-46059): checkpoint selection, stage decisions,
  hyperparameter sweeps;
- **held out** (:data:`HELD_OUT`: 7000-7999, the flat policies' tables, and 50000-59999): the
  final tables only. Every selection path refuses them (:func:`check_selection_seeds`).
"""

from __future__ import annotations

SELECTION = (range(6_000, 7_000), range(40_000, 50_000))
"""Seeds for choosing: checkpoints, stages, stops, hyperparameters."""
HELD_OUT = (range(7_000, 8_000), range(50_000, 60_000))
"""Seeds for the final tables only."""


def held_out(seed: int) -> bool:
    return any(int(seed) in r for r in HELD_OUT)


def check_selection_seeds(seeds, what: str) -> None:
    """Raise ValueError (one line) if any of ``seeds`` is a held-out seed: ``what`` names the path."""
    bad = sorted({int(s) for s in seeds if held_out(s)})
    if bad:
        shown = ", ".join(map(str, bad[:3])) + (" ..." if len(bad) > 3 else "")
        ranges = ", ".join(f"{r.start}-{r.stop - 1}" for r in HELD_OUT)
        choose = ", ".join(f"{r.start}-{r.stop - 1}" for r in SELECTION)
        raise ValueError(f"{what}: seeds {shown} are held out ({ranges}: final tables only); select on {choose}")


EVALUATION_OFFSET = 10_000
"""A training run's periodic evaluation (the "best" checkpoint) plays seeds ``training.seed + 10000`` on."""


def check_training_seed(training: dict) -> None:
    """Refuse a training seed whose periodic evaluation, a selection path, would play held-out seeds."""
    start = int(training["seed"]) + EVALUATION_OFFSET
    check_selection_seeds(range(start, start + int(training.get("eval_episodes", 8))),
                          f"training.seed {training['seed']} (its periodic evaluation plays seed + {EVALUATION_OFFSET} on)")
