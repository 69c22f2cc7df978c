"""Success against terrain difficulty: sweep one terrain parameter for trained policies and hand-tuned gaits.

    python benchmarks/terrain_sweep.py --terrain gaps --parameter gap_width \
        --values 0.05 0.10 0.15 0.20 0.25 0.30 0.35 0.40 --episodes 10 \
        --policy models/gaps models/flat --preset trot --out results/terrain_sweep/gaps

For each policy and value, ``--episodes`` seeded 10 s episodes from the env's standard
start states: run folders through the evaluation code of ``load_sb3.py``
(:mod:`evaluation.replay`, the run's replay settings with the swept parameter set),
hand-tuned presets through the CPG path of ``run_cpg.py`` (:mod:`evaluation.rollouts`, same
world, controller and fall test). Success is the env's one definition: the trunk passes
the finish line without a fall. Evaluation seeds start at ``--seed`` (default 50000),
disjoint from training seeds (``run_sb3.py`` trains on seeds below 10000 + 1000 per
restart and evaluates periodically on 10000 + k). Velocity-task policies walk at
``--command`` m/s. Writes ``sweep.csv``, ``success.png`` and ``sweep.json`` into
``--out`` and prints the table.
"""

from __future__ import annotations

import utils.reproducibility  # noqa: F401  (first: numpy's SIMD capped before numpy loads)

# isort: split

import argparse
import csv
import json
from pathlib import Path

import numpy as np

from analysis import plots
from cpg.heading import HeadingCorrection
from cpg.presets import PRESET_NAMES, get_preset
from env.terrain import TERRAIN_NAMES, TerrainConfig, difficulty_options
from evaluation.replay import LoadedPolicy, evaluate_episodes, replay_config
from evaluation.rollouts import RolloutConfig, rollout_metrics, run_cpg_rollout
from utils.config import RunFolderError, check_run_folders, parse_key_values
from utils.workers import worker_map

COLUMNS = ("policy", "terrain", "parameter", "value", "episodes", "successes", "falls", "success_rate",
           "distance_mean_m", "speed_mean_m_s")


def policy_rows(run: str, terrain: str, parameter: str, values, options: dict, seeds, command: float,
                episode_seconds: float | None = None, start_noise: str = "training",
                success_rule: str = "rear_foot") -> list[dict]:
    policy = LoadedPolicy(Path(run))
    commands = [command] if policy.config["env"].get("task") == "velocity" else None
    rows = []
    for value in values:
        config = replay_config(policy.config, terrain, sweep_options(options, parameter, value),
                               episode_seconds=episode_seconds, start_noise=start_noise, success_rule=success_rule)
        episodes, _ = evaluate_episodes(policy, config, seeds, commands)
        rows.append(_row(run, terrain, parameter, value, [(e["success"], e["fell"], e["distance_m"],
                                                           e["forward_speed_m_s"]) for e in episodes]))
    return rows


def sweep_options(options: dict, parameter: str, value: float) -> dict:
    """The terrain options of one sweep point: ``difficulty`` sets the fields of
    :data:`env.terrain.DIFFICULTY_RANGES` together, any other parameter is one terrain field."""
    if parameter == "difficulty":
        return {**options, **difficulty_options(value)}
    return {**options, parameter: value}


def _preset_episode(job):
    name, terrain, options, seed, duration = job
    preset = get_preset(name)
    config = RolloutConfig(duration_s=duration, seed=seed, heading=HeadingCorrection(enabled=preset.heading_correction),
                           terrain=TerrainConfig(name=terrain, **options))
    m = rollout_metrics(preset.params, config, run_cpg_rollout(preset.params, config))
    return m["reached_finish"], m["fell"], m["distance_m"], m["forward_speed_m_s"]


def preset_rows(name: str, terrain: str, parameter: str, values, options: dict, seeds, map_jobs,
                duration: float = 10.0) -> list[dict]:
    rows = []
    for value in values:
        jobs = [(name, terrain, sweep_options(options, parameter, value), seed, duration) for seed in seeds]
        rows.append(_row(f"preset:{name}", terrain, parameter, value, map_jobs(_preset_episode, jobs)))
    return rows


def _row(policy, terrain, parameter, value, outcomes) -> dict:
    success, fell, distance, speed = (np.array(v, dtype=float) for v in zip(*outcomes))
    return {"policy": policy, "terrain": terrain, "parameter": parameter, "value": float(value),
            "episodes": len(success), "successes": int(success.sum()), "falls": int(fell.sum()),
            "success_rate": float(success.mean()), "distance_mean_m": float(distance.mean()),
            "speed_mean_m_s": float(np.nanmean(speed)) if np.isfinite(speed).any() else float("nan")}


def markdown(rows: list[dict]) -> str:
    head = ("| policy | " + rows[0]["parameter"] + " | success | falls | distance m | speed m/s |\n"
            "|---|---|---|---|---|---|\n")
    return head + "\n".join(
        f"| {r['policy']} | {r['value']:g} | {r['successes']}/{r['episodes']} ({r['success_rate']:.0%}) "
        f"| {r['falls']}/{r['episodes']} | {r['distance_mean_m']:.2f} | {r['speed_mean_m_s']:.2f} |" for r in rows) + "\n"


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--terrain", required=True, choices=[t for t in TERRAIN_NAMES if t != "flat"])
    parser.add_argument("--parameter", required=True,
                        help="terrain field to sweep, e.g. gap_width, or difficulty (gap width, step height and "
                             "ramp angle together, 0-1)")
    parser.add_argument("--values", type=float, nargs="+", required=True)
    parser.add_argument("--terrain-option", action="append", default=[], metavar="KEY=VALUE",
                        help="other terrain fields, fixed over the sweep (repeatable)")
    parser.add_argument("--policy", nargs="*", default=[], help="run folders (e.g. models/gaps models/flat)")
    parser.add_argument("--preset", nargs="*", default=[], choices=PRESET_NAMES, help="hand-tuned CPG presets")
    parser.add_argument("--episodes", type=int, default=10)
    parser.add_argument("--seed", type=int, default=50_000, help="first evaluation seed")
    parser.add_argument("--command", type=float, default=1.0, help="m/s, for velocity-task policies")
    parser.add_argument("--episode-seconds", type=float, default=None,
                        help="time limit per episode (default: each policy's own; presets 10 s); a mixed course "
                             "needs longer, e.g. 23")
    parser.add_argument("--workers", type=int, default=2, help="processes for the preset rollouts (1: this one)")
    parser.add_argument("--start-noise", choices=["training", "mild"], default="training",
                        help="policies' start states: as noisy as their training (default) or the env's standard ones")
    parser.add_argument("--success-rule", choices=["rear_foot", "trunk"], default="rear_foot",
                        help="policies' course success: the rear-most foot past the last obstacle (default) or the trunk "
                             "past the finish line")
    parser.add_argument("--out", type=Path, default=None, help="default results/terrain_sweep/<terrain>")
    args = parser.parse_args(argv)
    if len(args.values) < 2 or args.episodes < 1 or not (args.policy or args.preset):
        parser.error("need at least 2 --values, --episodes >= 1 and a --policy or --preset")
    if args.workers < 1:
        parser.error("--workers must be positive")
    try:
        options = parse_key_values(args.terrain_option, "--terrain-option")
        for value in args.values:
            TerrainConfig(name=args.terrain, **sweep_options(options, args.parameter, value))
        if args.episode_seconds is not None and not args.episode_seconds > 0:
            raise ValueError("--episode-seconds must be positive")
        check_run_folders(args.policy)
    except RunFolderError as err:
        parser.error(str(err))
    except (ValueError, TypeError) as err:
        parser.error(f"invalid terrain: {err}")
    out = args.out or Path("results") / "terrain_sweep" / args.terrain
    out.mkdir(parents=True, exist_ok=True)
    seeds = list(range(args.seed, args.seed + args.episodes))
    rows = []
    try:
        for run in args.policy:
            rows += policy_rows(run, args.terrain, args.parameter, args.values, options, seeds, args.command,
                                args.episode_seconds, args.start_noise, args.success_rule)
    except RunFolderError as err:
        parser.error(str(err))
    if args.preset:
        with worker_map(args.workers) as map_jobs:
            for name in args.preset:
                rows += preset_rows(name, args.terrain, args.parameter, args.values, options, seeds, map_jobs,
                                    args.episode_seconds or 10.0)
    with open(out / "sweep.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=COLUMNS)
        writer.writeheader()
        writer.writerows(rows)
    (out / "sweep.json").write_text(json.dumps({"terrain": args.terrain, "parameter": args.parameter,
                                                "terrain_options": options, "seeds": seeds, "command": args.command,
                                                "start_noise": args.start_noise, "success_rule": args.success_rule,
                                                "rows": rows}, indent=2))
    success = ("policies: rear-most foot past the last obstacle, no fall" if args.success_rule == "rear_foot"
               else "finish reached without a fall")
    plots.success_curves(rows, out / "success.png", args.parameter, args.terrain, success)
    print(markdown(rows))
    print(f"wrote {out}/sweep.csv, sweep.json, success.png")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
