"""``models/a1``'s target table in one command: every row of its issue, measured and checked.

    python benchmarks/a1_targets.py --policy runs/a1_grid_hard --episodes 20 --seed 46400 --workers 2 \\
        --out results/a1_targets

Rows (:data:`ROWS`), each with its target:

- ``flat``: the 15 commands of ``models/omni``'s table (:data:`FLAT_COMMANDS`), ``--flat-episodes``
  10 s episodes each on flat ground; a command passes when no episode falls and every episode's
  mean error after the first second is within 0.15 m/s (vx, vy) and 0.2 rad/s (yaw rate); the
  row passes when all 15 do;
- the courses of ``benchmarks/terrain_targets.py`` driven at (0.8, 0) m/s with the heading held
  by the policy: the mixed course (>= 90 %), 30 cm gaps and 15 cm stairs up and down (>= 70 %
  each), 30° ramps (>= 95 %), and the reach rows 20 cm stairs and 40 cm gaps (>= 50 %, an aim);
- the grid tiles of ``benchmarks/grid_targets.py``, driven 20 s by random commands: its hardest
  row (>= 80 % each) and 1.0 m/s pushes on the training grid (no fall);
- the same policy in MuJoCo on flat ground, rough 3 cm and 10° pyramid slopes (no fall, within
  0.2 m/s).

Every episode starts as noisy as the policy's training did. ``--seed`` is the first seed of
every row: select on selection seeds (40000-49999), and play the held-out ones (50000-59999)
for the final table only. Writes ``a1_targets.json`` (per row: target, successes, episodes,
falls, whether it is met, and the row's own measurement) to ``--out`` and prints the table.
"""

from __future__ import annotations

import utils.reproducibility  # noqa: F401  (first: numpy's SIMD capped before numpy loads)

# isort: split

import argparse
import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))  # the sibling tables this one reuses

import numpy as np
from grid_targets import case_row
from terrain_targets import course_row

from evaluation.replay import (
    LoadedPolicy,
    evaluate_episodes,
    fall_summary,
    falls_text,
    planar_policy,
    replay_config,
)
from utils.config import RunFolderError, check_run_folder
from utils.workers import worker_map

FLAT_COMMANDS = ((1.5, 0, 0), (1.0, 0, 0), (0.5, 0, 0), (0.5, 0.3, 0), (0.5, -0.3, 0), (0.8, 0, 0.6), (0.8, 0, -0.6),
                 (1.0, -0.3, 0.5), (1.0, 0.3, -0.5), (-0.5, 0, 0), (0, 0.5, 0), (0, -0.5, 0), (0, 0, 1), (0, 0, -1),
                 (-0.3, 0.2, -0.5))
"""``models/omni``'s table: (vx m/s, vy m/s, yaw rate rad/s)."""
FLAT_BANDS = (0.15, 0.15, 0.2)
"""A flat command's tracking band: vx, vy (m/s) and yaw rate (rad/s)."""
FLAT_SECONDS = 10.0
ROWS = (
    ("flat", "flat", None, "15/15 commands within 0.15 m/s / 0.2 rad/s, 0 falls"),
    ("mixed course", "course", ("mixed", 0.90), ">= 90 %"),
    ("30 cm gaps", "course", ("gaps_30cm", 0.70), ">= 70 %"),
    ("15 cm stairs, up and down", "course", ("stairs_15cm", 0.70), ">= 70 %"),
    ("30° ramps", "course", ("slopes_30deg", 0.95), ">= 95 %"),
    ("tile: pyramid stairs 15 cm up", "tile", ("pyramid_stairs_15cm_up", 0.80), ">= 80 %"),
    ("tile: pyramid stairs 15 cm, inverted", "tile", ("pyramid_stairs_15cm_down", 0.80), ">= 80 %"),
    ("tile: stepping stones", "tile", ("stepping_stones", 0.80), ">= 80 %"),
    ("tile: rough 8 cm", "tile", ("rough_8cm", 0.80), ">= 80 %"),
    ("tile: obstacles 10 cm", "tile", ("obstacles_10cm", 0.80), ">= 80 %"),
    ("tile: 25° pyramid slopes", "tile", ("pyramid_slopes_25deg", 0.80), ">= 80 %"),
    ("1.0 m/s pushes on the grid", "pushes", ("grid_push_1m_s", None), "0 falls"),
    ("MuJoCo: flat", "mujoco", ("flat", None), "0 falls, within 0.2 m/s"),
    ("MuJoCo: rough 3 cm", "mujoco", ("rough_3cm", None), "0 falls, within 0.2 m/s"),
    ("MuJoCo: 10° pyramid slopes", "mujoco", ("pyramid_slopes_10deg", None), "0 falls, within 0.2 m/s"),
    ("reach: 20 cm stairs", "course", ("stairs_20cm", 0.50), ">= 50 % (aim)"),
    ("reach: 40 cm gaps", "course", ("gaps_40cm", 0.50), ">= 50 % (aim)"),
)
"""(row, how it is measured, (case, least success rate) or None, the target as the issue states it)."""


def flat_command_row(job) -> dict:
    """One flat command's episodes: per-axis mean errors after the settle, the worst episode's, and falls."""
    run, command, seeds = job
    policy = LoadedPolicy(Path(run))
    config = replay_config(policy.config, "flat", {}, episode_seconds=FLAT_SECONDS)
    episodes, _ = evaluate_episodes(policy, config, seeds, [list(command)])
    errors = np.array([e.get("planar_error", [np.nan] * 3) for e in episodes], dtype=float)
    worst = np.nanmax(errors, axis=0) if np.isfinite(errors).any() else np.full(3, np.nan)
    falls = int(sum(e["fell"] for e in episodes))
    met = bool(falls == 0 and np.all(np.isfinite(worst)) and np.all(worst <= np.array(FLAT_BANDS)))
    return {"command": list(command), "episodes": len(episodes), "falls": falls, "falls_by": fall_summary(episodes),
            "worst_error": worst.tolist(),
            "mean_error": np.nanmean(errors, axis=0).tolist(), "met": met}


def target_row(job) -> dict:
    """One row of :data:`ROWS` (a course, a tile or the pushes, or a MuJoCo case) as its table measures it."""
    how, run, case, seeds = job
    if how == "course":
        return course_row((run, case, seeds, "training", "rear_foot", 0.8))
    if how == "mujoco":
        return case_row((run, case, seeds, 20.0, "mujoco", 0.2))
    return case_row((run, case, seeds, 20.0, "pybullet", 0.25))


def judged(label: str, how: str, spec, target: str, measured: dict) -> dict:
    """A row with its verdict: a least success rate, no fall (pushes), or no fall and every
    episode tracked (MuJoCo)."""
    least = spec[1]
    if how in ("pushes", "mujoco"):
        met = measured["falls"] == 0 and (how == "pushes" or measured["successes"] == measured["episodes"])
    else:
        met = measured["successes"] >= least * measured["episodes"]
    return {"row": label, "target": target, "successes": measured["successes"], "episodes": measured["episodes"],
            "falls": measured["falls"], "falls_by": measured["falls_by"], "met": bool(met), "measured": measured}


def _merged_falls(summaries: list[dict]) -> dict:
    """:func:`evaluation.replay.fall_summary` counts of several rows added up."""
    merged = {"causes": {}, "sections": {}}
    for summary in summaries:
        for key, counts in summary.items():
            for name, n in counts.items():
                merged[key][name] = merged[key].get(name, 0) + n
    return {key: dict(sorted(counts.items())) for key, counts in merged.items()}


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--policy", required=True, help="a planar-command policy's run folder")
    p.add_argument("--episodes", type=int, default=20, help="episodes per course, tile and MuJoCo row")
    p.add_argument("--flat-episodes", type=int, default=10, help="episodes per flat command")
    p.add_argument("--seed", type=int, required=True, help="the first seed of every row (selection or held out)")
    p.add_argument("--rows", nargs="+", choices=[r[0] for r in ROWS], metavar="ROW",
                   help="only these rows (their names as in the table; default all)")
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--out", type=Path, default=Path("results/a1_targets"))
    args = p.parse_args(argv)
    if args.episodes < 1 or args.flat_episodes < 1 or args.workers < 1:
        p.error("--episodes, --flat-episodes and --workers must be positive")
    try:
        check_run_folder(Path(args.policy))
    except RunFolderError as err:
        p.error(f"--policy: {err}")
    if not planar_policy(LoadedPolicy(Path(args.policy)).config):
        p.error(f"--policy {args.policy} takes no planar command (vx, vy, yaw rate): models/a1's targets drive one")
    rows = [r for r in ROWS if args.rows is None or r[0] in args.rows]
    seeds = list(range(args.seed, args.seed + args.episodes))
    flat_seeds = list(range(args.seed, args.seed + args.flat_episodes))
    measured = [r for r in rows if r[1] != "flat"]
    with worker_map(args.workers, "spawn") as map_jobs:
        flat = map_jobs(flat_command_row, [(args.policy, c, flat_seeds) for c in FLAT_COMMANDS]) \
            if any(r[1] == "flat" for r in rows) else []
        results = map_jobs(target_row, [(how, args.policy, spec[0], seeds) for _, how, spec, _ in measured])
    table = []
    for label, how, spec, target in rows:
        if how == "flat":
            passed = sum(c["met"] for c in flat)
            table.append({"row": label, "target": target, "successes": passed, "episodes": len(flat),
                          "falls": sum(c["falls"] for c in flat), "falls_by": _merged_falls([c["falls_by"] for c in flat]),
                          "met": passed == len(flat),
                          "measured": {"commands": flat, "bands": FLAT_BANDS, "episode_seconds": FLAT_SECONDS}})
        else:
            table.append(judged(label, how, spec, target, results[measured.index((label, how, spec, target))]))
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "a1_targets.json").write_text(json.dumps(
        {"policy": args.policy, "seed": args.seed, "episodes": args.episodes, "flat_episodes": args.flat_episodes,
         "rows": table}, indent=2))
    print("| row | target | measured | met |\n|---|---|---|---|")
    for r in table:
        unit = "commands" if r["row"] == "flat" else "episodes"
        print(f"| {r['row']} | {r['target']} | {r['successes']}/{r['episodes']} {unit}, {falls_text(r['falls'], r['falls_by'])} | "
              f"{'yes' if r['met'] else 'no'} |")
    print(f"wrote {args.out}/a1_targets.json")
    return 0


if __name__ == "__main__":
    sys.exit(main())
