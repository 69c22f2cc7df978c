"""The terrain targets table: policies on the mixed course, each specialist's own course, one
notch past every specialist, and flat ground, on held-out seeds.

    python benchmarks/terrain_targets.py --policy models/terrain models/gaps models/stairs models/slopes \
        --episodes 100 --seed 50000 --workers 2

Courses (:data:`COURSES`): the target mixed course (4 × 20 cm gaps on 0.6 m platforms, 4 × 10 cm
steps up and down on 0.30 m treads, a 20° ramp up and down, 1 m joins, random order, 23 s);
20 cm gaps, 10 cm stairs and 20° ramps on their own courses (10 s, as the specialists were
measured); 30 cm gaps, 15 cm steps and 30° ramps; the reach of `models/a1`, 20 cm steps and 40 cm
gaps; flat ground (10 s). Every episode starts as
noisy as the policy's training did (``--start-noise mild``: the env's standard start states) in a
freshly built world (``load_sb3.py``'s evaluation) and succeeds under ``--success-rule``: by
default the rear-most foot past the last obstacle, then 0.5 s on the finish platform, without a
fall (``trunk``: the trunk past the finish line; flat ground: no fall). A forward-speed policy
is commanded 1.0 m/s; a planar-command policy (``models/a1``) (``--vx``, 0) with the heading mode
holding the course's heading (its yaw-rate command from the heading error; the env does not
steer). Writes
``targets.csv`` and ``targets.json`` (successes, falls, speed, 95 % Wilson interval per policy
and course) to ``--out`` and prints the table.
"""

from __future__ import annotations

import utils.reproducibility  # noqa: F401  (first: numpy's SIMD capped before numpy loads)

# isort: split

import argparse
import csv
import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

import numpy as np

from analysis.stats import wilson_interval  # noqa: E402
from evaluation.replay import (LoadedPolicy, evaluate_episodes, fall_summary, heading_command, planar_policy,  # noqa: E402
                               replay_config)
from utils.config import RunFolderError, check_run_folders  # noqa: E402
from utils.workers import worker_map  # noqa: E402

MIXED = {"sections": ["gaps", "stairs", "slopes"], "section_order": "random", "num_gaps": 4, "gap_width": 0.2,
         "gap_spacing": 0.6, "num_stairs": 4, "stair_height": 0.1, "stair_depth": 0.3, "ramp_length_m": 2.0,
         "slope_deg": 20.0, "join_length_m": 1.0}
COURSES = {
    "mixed": ("mixed", MIXED, 23.0),
    "gaps_20cm": ("gaps", {"num_gaps": 4, "gap_width": 0.2, "gap_spacing": 0.6}, 10.0),
    "stairs_10cm": ("stairs", {"num_stairs": 4, "stair_height": 0.1, "stair_depth": 0.3}, 10.0),
    "slopes_20deg": ("slopes", {"slope_deg": 20.0, "ramp_length_m": 2.0}, 10.0),
    "gaps_30cm": ("gaps", {"num_gaps": 4, "gap_width": 0.3, "gap_spacing": 0.6}, 10.0),
    "stairs_15cm": ("stairs", {"num_stairs": 4, "stair_height": 0.15, "stair_depth": 0.3}, 10.0),
    "slopes_30deg": ("slopes", {"slope_deg": 30.0, "ramp_length_m": 2.0}, 10.0),
    "stairs_20cm": ("stairs", {"num_stairs": 4, "stair_height": 0.2, "stair_depth": 0.3}, 10.0),
    "gaps_40cm": ("gaps", {"num_gaps": 4, "gap_width": 0.4, "gap_spacing": 0.6}, 10.0),
    "flat": ("flat", {}, 10.0),
}
REACH = ("stairs_20cm", "gaps_40cm")
"""``models/a1``'s reach rows: played when named (``benchmarks/a1_targets.py``), not by default."""
COLUMNS = ("policy", "course", "episodes", "successes", "success_rate", "ci95_low", "ci95_high", "falls",
           "speed_mean_m_s")


def course_row(job) -> dict:
    """One policy on one course: the episodes' outcomes summarised."""

    run, course, seeds, start_noise, success_rule, vx = job
    terrain, options, seconds = COURSES[course]
    policy = LoadedPolicy(Path(run))
    config = replay_config(policy.config, terrain, dict(options), episode_seconds=seconds, start_noise=start_noise,
                           success_rule=success_rule)
    commands = [1.0] if policy.config["env"].get("task") == "velocity" else None
    if planar_policy(policy.config):
        config, commands = heading_command(config, vx), None
    episodes, _ = evaluate_episodes(policy, config, seeds, commands)
    successes = int(sum(e["success"] for e in episodes))
    lo, hi = wilson_interval(successes, len(episodes))
    speeds = [e["forward_speed_m_s"] for e in episodes]
    return {"policy": run, "course": course, "episodes": len(episodes), "successes": successes,
            "success_rate": successes / len(episodes), "ci95_low": lo, "ci95_high": hi,
            "falls": int(sum(e["fell"] for e in episodes)), "falls_by": fall_summary(episodes),
            "speed_mean_m_s": float(np.nanmean(speeds)),
            "seeds": [seeds[0], seeds[-1]], "start_noise": start_noise, "success_rule": success_rule,
            **({"command": [vx, 0.0], "heading_rad": 0.0} if planar_policy(policy.config) else {})}


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--policy", nargs="+", required=True, help="run folders")
    p.add_argument("--courses", nargs="+", default=[c for c in COURSES if c not in REACH], choices=list(COURSES),
                   help="default: every course but the reach rows (stairs_20cm, gaps_40cm)")
    p.add_argument("--episodes", type=int, default=100)
    p.add_argument("--flat-episodes", type=int, default=20, help="episodes on flat ground")
    p.add_argument("--seed", type=int, default=50_000, help="first held-out seed")
    p.add_argument("--workers", type=int, default=2, help="processes (one policy and course each)")
    p.add_argument("--start-noise", choices=["training", "mild"], default="training")
    p.add_argument("--success-rule", choices=["rear_foot", "trunk"], default="rear_foot")
    p.add_argument("--vx", type=float, default=0.8,
                   help="a planar-command policy's forward command (m/s), its heading held at 0")
    p.add_argument("--out", type=Path, default=Path("results/terrain_targets"))
    args = p.parse_args(argv)
    if args.episodes < 1 or args.flat_episodes < 1 or args.workers < 1:
        p.error("--episodes, --flat-episodes and --workers must be positive")
    if not (np.isfinite(args.vx) and -5.0 <= args.vx <= 5.0):
        p.error(f"--vx must be a speed within ±5 m/s, got {args.vx}")
    try:
        check_run_folders(args.policy)
    except RunFolderError as err:
        p.error(f"--policy: {err}")
    args.out.mkdir(parents=True, exist_ok=True)
    jobs = [(run, course, list(range(args.seed, args.seed + (args.flat_episodes if course == "flat" else args.episodes))),
             args.start_noise, args.success_rule, args.vx) for run in args.policy for course in args.courses]
    with worker_map(args.workers, "spawn") as map_jobs:
        rows = map_jobs(course_row, jobs)
    with open(args.out / "targets.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=COLUMNS, extrasaction="ignore")
        writer.writeheader()
        writer.writerows(rows)
    (args.out / "targets.json").write_text(json.dumps({"courses": {k: {"terrain": v[0], "options": v[1],
                                                                         "episode_seconds": v[2]}
                                                                     for k, v in COURSES.items()},
                                                        "rows": rows}, indent=2))
    print("| policy | " + " | ".join(args.courses) + " |\n|---|" + "---|" * len(args.courses))
    for run in args.policy:
        cells = []
        for course in args.courses:
            r = next(r for r in rows if r["policy"] == run and r["course"] == course)
            cells.append(f"{r['successes']}/{r['episodes']} ({r['ci95_low']:.0%}–{r['ci95_high']:.0%})")
        print(f"| {run} | " + " | ".join(cells) + " |")
    print(f"wrote {args.out}/targets.csv, targets.json")
    return 0


if __name__ == "__main__":
    sys.exit(main())
