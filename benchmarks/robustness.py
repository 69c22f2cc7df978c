"""Survival under payload, slippery ground, weak motors, pushes and action latency.

    python benchmarks/robustness.py --episodes 10 --out results/robustness
    python benchmarks/robustness.py --policy models/flat --preset trot --factors payload friction --episodes 3

For each factor a row per value, everything else nominal (``RandomizationConfig.nominal``:
the terrain's friction, no payload, motor strength 1, no pushes, no latency), on flat
ground, 10 s episodes (``--duration``) from the env's standard start states on evaluation seeds from
``--seed``. Trained policies run at every ``--commands`` speed through ``load_sb3.py``'s
evaluation code; hand-tuned presets through ``run_cpg.py``'s CPG path (their own speed;
latency counted in their 1 ms steps). Writes ``robustness.csv`` (``policy, factor, value,
command, episodes, falls, survival, speed_mean_m_s``), ``robustness.png`` (survival against
each factor) and prints the table.
"""

from __future__ import annotations

import utils.reproducibility  # noqa: F401  (first: numpy's SIMD capped before numpy loads)

# isort: split

import argparse
import csv
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure

from cpg.heading import HeadingCorrection
from cpg.presets import PRESET_NAMES, get_preset
from env.quadruped_gym_env import RandomizationConfig
from evaluation.replay import LoadedPolicy, evaluate_episodes, replay_config
from evaluation.rollouts import RolloutConfig, rollout_metrics, run_cpg_rollout
from utils.config import RunFolderError, check_run_folders
from utils.workers import worker_map

#: factor -> (the RandomizationConfig field or "latency_ms", its values)
FACTORS = {
    "payload_kg": ("added_mass_kg_range", [0.0, 3.0, 6.0, 9.0, 12.5]),
    "friction": ("friction_range", [0.3, 0.4, 0.6, 0.8, 1.0, 1.25]),
    "motor_strength": ("motor_strength_range", [0.8, 0.85, 0.9, 1.0, 1.1]),
    "push_m_s": ("push_velocity_m_s", [0.25, 0.5, 0.75, 1.0]),
    "latency_ms": ("latency_ms", [0.0, 10.0, 20.0]),
}
PUSH_INTERVAL_S = 2.0
COLUMNS = ("policy", "factor", "value", "command", "episodes", "falls", "survival", "speed_mean_m_s")


def env_settings(factor: str, value: float) -> tuple[dict, float]:
    """(randomization fields, latency in ms) of one row."""
    field, _ = FACTORS[factor]
    if field == "latency_ms":
        return {}, value
    fixed = {field: value}
    if field == "push_velocity_m_s":
        fixed["push_interval_s"] = PUSH_INTERVAL_S
    return fixed, 0.0


def _randomization(fixed: dict) -> dict:
    r = RandomizationConfig.nominal(**fixed)
    return {k: v for k, v in vars(r).items() if k != "enabled"}


def policy_rows(run: str, factors, commands, seeds, values=None, duration_s: float = 10.0) -> list[dict]:
    """A row per factor value and command for a trained policy (``values``: a factor's values
    instead of :data:`FACTORS`' own)."""
    policy = LoadedPolicy(Path(run))
    rows = []
    for factor in factors:
        for value in values or FACTORS[factor][1]:
            fixed, latency_ms = env_settings(factor, value)
            config = replay_config(policy.config, start_noise="mild", success_rule=None)
            config["env"]["randomization"] = _randomization(fixed)
            dt_ms = 1000 * config["env"].get("time_step", 0.001) * config["env"].get("action_repeat", 10)
            config["env"]["action_latency_steps"] = int(round(latency_ms / dt_ms))
            config["env"]["max_episode_steps"] = int(round(1000 * duration_s / dt_ms))
            for command in commands:
                episodes, _ = evaluate_episodes(policy, config, seeds, [command])
                rows.append(_row(run, factor, value, command, [(e["fell"], e["forward_speed_m_s"]) for e in episodes]))
    return rows


def _preset_episode(job):
    name, factor, value, seed, duration_s = job
    preset = get_preset(name)
    fixed, latency_ms = env_settings(factor, value)
    config = RolloutConfig(duration_s=duration_s, seed=seed, heading=HeadingCorrection(enabled=preset.heading_correction),
                           randomization=_randomization(fixed), action_latency_steps=int(round(latency_ms)))
    m = rollout_metrics(preset.params, config, run_cpg_rollout(preset.params, config))
    return m["fell"], m["forward_speed_m_s"]


def preset_rows(name: str, factors, seeds, map_jobs, values=None, duration_s: float = 10.0) -> list[dict]:
    """A row per factor value for a hand-tuned preset, its episodes run through ``map_jobs``
    (:func:`utils.workers.worker_map`)."""
    rows = []
    for factor in factors:
        for value in values or FACTORS[factor][1]:
            outcomes = list(map_jobs(_preset_episode, [(name, factor, value, seed, duration_s) for seed in seeds]))
            rows.append(_row(f"preset:{name}", factor, value, float("nan"), outcomes))
    return rows


def _row(policy, factor, value, command, outcomes) -> dict:
    fell = np.array([o[0] for o in outcomes], dtype=bool)
    speed = np.array([o[1] for o in outcomes], dtype=float)
    return {"policy": policy, "factor": factor, "value": float(value), "command": float(command),
            "episodes": len(fell), "falls": int(fell.sum()), "survival": float(1 - fell.mean()),
            "speed_mean_m_s": float(np.nanmean(speed[~fell])) if (~fell).any() else float("nan")}


def _line_key(row: dict) -> tuple:
    """(policy, command or None): one line of the plot (NaN commands would never compare equal)."""
    return row["policy"], None if np.isnan(row["command"]) else row["command"]


def plot(rows: list[dict], path: Path, factors) -> None:
    fig = Figure(figsize=(4 * len(factors), 3.6))
    for k, factor in enumerate(factors):
        ax = fig.add_subplot(1, len(factors), k + 1)
        mine = [r for r in rows if r["factor"] == factor]
        for key in dict.fromkeys(map(_line_key, mine)):
            line = sorted((r for r in mine if _line_key(r) == key), key=lambda r: r["value"])
            label = key[0] if key[1] is None else f"{key[0]} @ {key[1]:g} m/s"
            ax.plot([r["value"] for r in line], [r["survival"] for r in line], marker="o", label=label)
        ax.set_xlabel(factor)
        ax.set_ylim(-0.03, 1.03)
        ax.grid(alpha=0.3)
        if k == 0:
            ax.set_ylabel("survival (no fall)")
            ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=100)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--policy", nargs="*", default=["models/flat"])
    parser.add_argument("--preset", nargs="*", default=["trot"], choices=PRESET_NAMES)
    parser.add_argument("--factors", nargs="+", default=list(FACTORS), choices=list(FACTORS))
    parser.add_argument("--commands", type=float, nargs="+", default=[0.5, 1.0, 1.5])
    parser.add_argument("--episodes", type=int, default=10)
    parser.add_argument("--seed", type=int, default=60_000)
    parser.add_argument("--values", type=float, nargs="+", default=None,
                        help="the one factor's values (default: the benchmark's own)")
    parser.add_argument("--duration", type=float, default=10.0, help="episode length (s)")
    parser.add_argument("--workers", type=int, default=2, help="processes for the presets' episodes (1: this one)")
    parser.add_argument("--out", type=Path, default=Path("results/robustness"))
    args = parser.parse_args(argv)
    if args.episodes < 1:
        parser.error("--episodes must be positive")
    if args.values is not None and len(args.factors) != 1:
        parser.error("--values sets one factor's values: give exactly one --factors")
    if not (np.isfinite(args.duration) and args.duration >= 1.5):
        parser.error(f"--duration must be at least 1.5 s (the speed is measured after a 1 s settle), got {args.duration}")
    if args.workers < 1:
        parser.error("--workers must be positive")
    try:
        check_run_folders(args.policy)
    except RunFolderError as err:
        parser.error(f"--policy: {err}")
    args.out.mkdir(parents=True, exist_ok=True)
    seeds = list(range(args.seed, args.seed + args.episodes))
    rows = []
    for run in args.policy:
        rows += policy_rows(run, args.factors, args.commands, seeds, args.values, args.duration)
    if args.preset:
        with worker_map(args.workers) as map_jobs:
            for name in args.preset:
                rows += preset_rows(name, args.factors, seeds, map_jobs, args.values, args.duration)
    with open(args.out / "robustness.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=COLUMNS)
        writer.writeheader()
        writer.writerows(rows)
    plot(rows, args.out / "robustness.png", args.factors)
    print("| policy | factor | value | command m/s | falls | speed m/s |\n|---|---|---|---|---|---|")
    for r in rows:
        command = "—" if np.isnan(r["command"]) else f"{r['command']:g}"
        print(f"| {r['policy']} | {r['factor']} | {r['value']:g} | {command} | {r['falls']}/{r['episodes']} "
              f"| {r['speed_mean_m_s']:.2f} |")
    print(f"wrote {args.out}/robustness.csv, robustness.png")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
