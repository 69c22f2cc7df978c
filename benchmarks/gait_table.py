"""Run every CPG preset over several seeds and print a table of what the physics did.

    python benchmarks/gait_table.py --seeds 5 --duration 10 --out results/gait_table

Columns: mean forward speed (min over seeds), worst lateral drift (% of distance),
worst yaw drift, falls, measured duty factor front/hind (commanded in brackets),
worst phase error against the gait table (rad), mean cost of transport, mean ZMP
stability margin. Writes table.md and rows.json into --out.
"""

from __future__ import annotations

import utils.reproducibility  # noqa: F401  (first: numpy's SIMD capped before numpy loads)

# isort: split

import argparse
import json
from pathlib import Path

import numpy as np

from cpg.presets import PRESET_NAMES, get_preset
from cpg.heading import HeadingCorrection
from evaluation.rollouts import RolloutConfig, rollout_metrics, run_cpg_rollout
from utils.workers import worker_map


def evaluate(job):
    name, seed, duration, heading = job
    preset = get_preset(name)
    use_heading = preset.heading_correction if heading is None else heading
    config = RolloutConfig(duration_s=duration, seed=seed, heading=HeadingCorrection(enabled=use_heading))
    metrics = rollout_metrics(preset.params, config, run_cpg_rollout(preset.params, config))
    keep = ("forward_speed_m_s", "lateral_drift_ratio", "yaw_drift_rad", "fell", "duty_factor", "phase_error_max_rad",
            "cost_of_transport", "zmp_margin_mean_m", "commanded_duty_factor", "heading_correction")
    return name, seed, {k: metrics[k] for k in keep}


def summarise(name: str, runs: list[dict]) -> dict:
    duty = np.array([r["duty_factor"] for r in runs])
    return {
        "preset": name,
        "gait": get_preset(name).params.gait,
        "heading_correction": runs[0]["heading_correction"],
        "speed_mean_m_s": float(np.mean([r["forward_speed_m_s"] for r in runs])),
        "speed_min_m_s": float(np.min([r["forward_speed_m_s"] for r in runs])),
        "lateral_drift_max_pct": float(100 * np.max([r["lateral_drift_ratio"] for r in runs])),
        "yaw_drift_max_rad": float(np.max([r["yaw_drift_rad"] for r in runs])),
        "falls": int(sum(r["fell"] for r in runs)),
        "seeds": len(runs),
        "duty_front": float(duty[:, :2].mean()),
        "duty_hind": float(duty[:, 2:].mean()),
        "duty_commanded": float(runs[0]["commanded_duty_factor"]),
        "phase_error_max_rad": float(np.max([r["phase_error_max_rad"] for r in runs])),
        "cost_of_transport": float(np.mean([r["cost_of_transport"] for r in runs])),
        "zmp_margin_mean_m": float(np.mean([r["zmp_margin_mean_m"] for r in runs])),
    }


def markdown(rows: list[dict]) -> str:
    head = ("| preset | heading corr. | speed m/s (min) | lat. drift max | yaw drift max | falls | duty F/H (cmd) "
            "| phase err max | CoT | ZMP margin |\n|---|---|---|---|---|---|---|---|---|---|\n")
    lines = [
        f"| {r['preset']} | {'on' if r['heading_correction'] else 'off'} | {r['speed_mean_m_s']:.2f} ({r['speed_min_m_s']:.2f}) "
        f"| {r['lateral_drift_max_pct']:.1f} % | {r['yaw_drift_max_rad']:.2f} rad | {r['falls']}/{r['seeds']} "
        f"| {r['duty_front']:.2f}/{r['duty_hind']:.2f} ({r['duty_commanded']:.2f}) | {r['phase_error_max_rad']:.2f} rad "
        f"| {r['cost_of_transport']:.2f} | {100 * r['zmp_margin_mean_m']:.1f} cm |"
        for r in rows
    ]
    return head + "\n".join(lines) + "\n"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument("--duration", type=float, default=10.0)
    parser.add_argument("--presets", nargs="+", default=list(PRESET_NAMES), choices=PRESET_NAMES)
    parser.add_argument("--open-loop", action="store_true", help="disable the heading correction everywhere")
    parser.add_argument("--workers", type=int, default=2, help="processes (1: this one)")
    parser.add_argument("--out", type=Path, default=Path("results/gait_table"))
    args = parser.parse_args()
    jobs = [(name, seed, args.duration, False if args.open_loop else None)
            for name in args.presets for seed in range(args.seeds)]
    if args.workers < 1:
        parser.error("--workers must be positive")
    with worker_map(args.workers) as map_jobs:
        results = map_jobs(evaluate, jobs)
    rows = [summarise(name, [m for n, _, m in results if n == name]) for name in args.presets]
    table = markdown(rows)
    print(table)
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "table.md").write_text(table)
    (args.out / "rows.json").write_text(json.dumps(rows, indent=2))


if __name__ == "__main__":
    main()
