"""The grid targets table: a planar-command policy driven by random commands on each hard tile.

    python benchmarks/grid_targets.py --policy wip/a1_grid_ramp --episodes 20 --seed 46100 --workers 2

Cases (:data:`CASES`; by default :data:`HARDEST_ROW`, the hardest row of ``models/a1``'s
targets): a fill of each tile kind at its hardest setting (pyramid stairs 15 cm up and inverted,
stepping stones, rough 8 cm, obstacles 10 cm, 25° pyramid slopes), and the training grid with a
1.0 m/s push every 5 s; the sim-to-sim cases (flat, rough 3 cm, 10° pyramid slopes) run in
MuJoCo with ``--simulator mujoco --band 0.2``::

    python benchmarks/grid_targets.py --policy wip/a1_grid_ramp --cases flat rough_3cm pyramid_slopes_10deg \
        --simulator mujoco --band 0.2 --episodes 20 --seed 46100

Each
episode lasts ``--episode-seconds`` (20 s), starts as noisy as the policy's training did, and is
driven by the commands the policy's task draws (its ranges, resampled every
``command_resample_s``). It succeeds when the robot does not fall and the trunk's velocity in
the yaw frame is within 0.25 m/s (``--band``; vx, vy) and 0.3 rad/s (yaw rate) of the command on average,
each command counted after its first second. Writes ``grid_targets.json`` (per case: successes,
falls, the mean errors and a 95 % Wilson interval) to ``--out`` and prints the table. Keep
held-out seeds for a final table; select on seeds the held-out protocol never plays.
"""

from __future__ import annotations

import utils.reproducibility  # noqa: F401  (first: numpy's SIMD capped before numpy loads)

# isort: split

import argparse
import json
import sys
from pathlib import Path

import numpy as np

from analysis.stats import wilson_interval
from evaluation.replay import LoadedPolicy, episode_outcomes, fall_summary, planar_policy, replay_config
from utils.config import RunFolderError, check_run_folders, deep_merge
from utils.workers import worker_map

PUSH = {"enabled": True, "friction_range": None, "added_mass_kg_range": (0.0, 0.0), "payload_offset_m_range": (0.0, 0.0),
        "motor_strength_range": (1.0, 1.0), "push_interval_s": 5.0, "push_velocity_m_s": (1.0, 1.0)}
"""A 1.0 m/s horizontal push every 5 s and nothing else randomised."""
CASES = {
    "pyramid_stairs_15cm_up": ("pyramid_stairs", {"stair_height": 0.15}, None),
    "pyramid_stairs_15cm_down": ("pyramid_stairs", {"stair_height": 0.15, "inverted": True}, None),
    "stepping_stones": ("stepping_stones", {"difficulty": 1.0}, None),
    "rough_8cm": ("rough", {"height_range_m": 0.08}, None),
    "obstacles_10cm": ("discrete_obstacles", {"obstacle_height_m": 0.10}, None),
    "pyramid_slopes_25deg": ("pyramid_slopes", {"slope_deg": 25.0}, None),
    "grid_push_1m_s": (None, {}, PUSH),
    "flat": ("flat", {}, None),
    "rough_3cm": ("rough", {"height_range_m": 0.03}, None),
    "pyramid_slopes_10deg": ("pyramid_slopes", {"slope_deg": 10.0}, None),
}
HARDEST_ROW = ("pyramid_stairs_15cm_up", "pyramid_stairs_15cm_down", "stepping_stones", "rough_8cm", "obstacles_10cm",
               "pyramid_slopes_25deg", "grid_push_1m_s")
"""The default cases: the hardest row and the pushes. ``flat``, ``rough_3cm`` and
``pyramid_slopes_10deg`` are the sim-to-sim cases (``--simulator mujoco --band 0.2``)."""
VELOCITY_BAND_M_S = 0.25
YAW_BAND_RAD_S = 0.3


def tracked(row: dict, band_m_s: float = VELOCITY_BAND_M_S) -> bool:
    """No fall, and the mean errors within the bands."""
    if row["fell"] or "planar_error" not in row:
        return False
    vx, vy, wz = row["planar_error"]
    return bool(vx <= band_m_s and vy <= band_m_s and wz <= YAW_BAND_RAD_S)


def case_row(job) -> dict:
    """One policy on one case: the episodes' outcomes summarised."""
    run, case, seeds, seconds, simulator, band = job
    terrain, options, randomization = CASES[case]
    policy = LoadedPolicy(Path(run))
    config = replay_config(policy.config, terrain, dict(options), episode_seconds=seconds)
    if randomization is not None:
        config = deep_merge(config, {"env": {"randomization": dict(randomization)}})
    config["env"]["simulator"] = simulator
    rows = episode_outcomes(policy, config, seeds)
    successes = sum(tracked(r, band) for r in rows)
    lo, hi = wilson_interval(successes, len(rows))
    errors = np.array([r.get("planar_error", [np.nan] * 3) for r in rows], dtype=float)
    return {"policy": run, "case": case, "episodes": len(rows), "successes": int(successes),
            "success_rate": successes / len(rows), "ci95_low": lo, "ci95_high": hi,
            "falls": int(sum(r["fell"] for r in rows)), "falls_by": fall_summary(rows),
            "error_mean": [float(v) for v in np.nanmean(errors, axis=0)] if np.isfinite(errors).any() else None,
            "seeds": [seeds[0], seeds[-1]], "episode_seconds": seconds, "simulator": simulator, "band_m_s": band}


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--policy", nargs="+", required=True, help="run folders of planar-command policies")
    p.add_argument("--cases", nargs="+", default=list(HARDEST_ROW), choices=list(CASES))
    p.add_argument("--simulator", choices=["pybullet", "mujoco"], default="pybullet")
    p.add_argument("--band", type=float, default=VELOCITY_BAND_M_S,
                   help="the vx and vy band of a success (m/s; the yaw band stays 0.3 rad/s)")
    p.add_argument("--episodes", type=int, default=20)
    p.add_argument("--seed", type=int, required=True, help="the first seed (selection or held out: say which)")
    p.add_argument("--episode-seconds", type=float, default=20.0)
    p.add_argument("--workers", type=int, default=2, help="processes (one policy and case each)")
    p.add_argument("--out", type=Path, default=Path("results/grid_targets"))
    args = p.parse_args(argv)
    if args.episodes < 1 or args.workers < 1 or not args.episode_seconds > 0 or not args.band > 0:
        p.error("--episodes, --workers, --episode-seconds and --band must be positive")
    try:
        check_run_folders(args.policy)
    except RunFolderError as err:
        p.error(f"--policy: {err}")
    for run in args.policy:
        if not planar_policy(LoadedPolicy(Path(run)).config):
            p.error(f"--policy {run} takes no planar command (vx, vy, yaw rate): the grid targets drive one")
    seeds = list(range(args.seed, args.seed + args.episodes))
    jobs = [(run, case, seeds, args.episode_seconds, args.simulator, args.band)
            for run in args.policy for case in args.cases]
    with worker_map(args.workers, "spawn") as map_jobs:
        rows = map_jobs(case_row, jobs)
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "grid_targets.json").write_text(json.dumps(
        {"cases": {k: {"terrain": v[0] or "the training grid", "options": v[1], "randomization": v[2]}
                   for k, v in CASES.items() if k in args.cases},
         "bands": {"velocity_m_s": args.band, "yaw_rad_s": YAW_BAND_RAD_S}, "simulator": args.simulator,
         "rows": rows}, indent=2))
    print("| policy | " + " | ".join(args.cases) + " |\n|---|" + "---|" * len(args.cases))
    for run in args.policy:
        cells = []
        for case in args.cases:
            r = next(r for r in rows if r["policy"] == run and r["case"] == case)
            cells.append(f"{r['successes']}/{r['episodes']} ({r['falls']} falls)")
        print(f"| {run} | " + " | ".join(cells) + " |")
    print(f"wrote {args.out}/grid_targets.json")
    return 0


if __name__ == "__main__":
    sys.exit(main())
