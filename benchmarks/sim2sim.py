"""Sim-to-sim: a policy (through its ONNX export) or a hand-tuned gait in PyBullet and in MuJoCo, side by side.

    python benchmarks/sim2sim.py models/flat --episodes 10 --commands 0.5 1.0 1.5 --out results/sim2sim
    python benchmarks/sim2sim.py --preset trot trot-fast --episodes 5 --duration 10 --out results/sim2sim_cpg

For a run folder the policy is exported (``export_policy.py``: normalisation folded in) and
onnxruntime acts in both simulators, from the same seeds and commands, in the run's replay
settings (flat ground; :mod:`env.mujoco_env` is the MuJoCo back end: the same env code, only
the physics differs). For presets the CPG rollout of ``run_cpg.py`` runs in both. Every row
is one simulator and one command (or preset): falls, forward speed after a 1 s settle,
lateral and yaw drift, cost of transport, duty factors and the feet's mean horizontal speed
while in contact (slip). Writes ``sim2sim.csv``, ``sim2sim.json`` and ``overlay.png`` (base
velocity and foot heights of the first episode, both simulators) to ``--out``.
Needs the extras: ``pip install -e ".[deploy,mujoco]"``.
"""

from __future__ import annotations

import utils.reproducibility  # noqa: F401  (first: numpy's SIMD capped before numpy loads)

# isort: split

import argparse
import csv
import json
import sys
from pathlib import Path

import gymnasium as gym
import numpy as np
from matplotlib.figure import Figure

from analysis.gait_analysis import locomotion_metrics
from cpg.heading import HeadingCorrection
from cpg.presets import PRESETS, get_preset
from env.quadruped_gym_env import QuadrupedGymEnv
from evaluation.export import export
from evaluation.replay import LoadedPolicy, replay_config
from evaluation.rollouts import (
    RolloutConfig,
    policy_episode,
    rollout_metrics,
    run_cpg_rollout,
)
from utils.config import RunFolderError, env_kwargs

SIMULATORS = ("pybullet", "mujoco")


def foot_slip_m_s(log: dict, dt: float, settle_s: float = 1.0) -> float:
    """Mean horizontal speed (m/s) of the feet in contact at two consecutive samples, after ``settle_s``."""
    feet = np.asarray(log["foot_position_world"])[:, :, :2]
    contact = np.asarray(log["foot_contact"], dtype=bool)
    start = int(round(settle_s / dt))
    moved = np.linalg.norm(np.diff(feet[start:], axis=0), axis=2) / dt
    both = contact[start:][1:] & contact[start:][:-1]
    return float(moved[both].mean()) if both.any() else float("nan")


def _row(simulator: str, label, metrics: list[dict], falls: int, slips: list[float]) -> dict:
    def mean(key):
        return float(np.nanmean([m[key] for m in metrics]))

    speeds = [m["forward_speed_m_s"] for m in metrics]
    duty = np.nanmean([m["duty_factor"] for m in metrics], axis=0)
    return {"simulator": simulator, "case": label, "episodes": len(metrics), "falls": falls,
            "speed_mean_m_s": float(np.mean(speeds)), "speed_std_m_s": float(np.std(speeds)),
            "lateral_drift_m": mean("lateral_drift_m"), "yaw_drift_rad": mean("yaw_drift_rad"),
            "cost_of_transport": mean("cost_of_transport"), "duty_factor_FR": float(duty[0]),
            "duty_factor_FL": float(duty[1]), "duty_factor_RR": float(duty[2]), "duty_factor_RL": float(duty[3]),
            "foot_slip_m_s": float(np.nanmean(slips))}


def policy_rows(run: Path, commands: list[float], episodes: int, seed: int, out: Path,
                duration_s: float | None = None):
    """Rows and first-episode logs of a run folder's ONNX export in both simulators (episodes of
    ``duration_s``, default the policy's own time limit)."""
    import onnxruntime as ort

    policy = LoadedPolicy(run)
    export(run, out / "onnx", policy)
    session = ort.InferenceSession(str(out / "onnx" / "policy.onnx"), providers=["CPUExecutionProvider"])

    def act(obs):
        return session.run(["action"], {"observation": np.asarray(obs, dtype=np.float32)[None]})[0][0]

    config = replay_config(policy.config, start_noise="mild", success_rule=None)
    kwargs = env_kwargs(config)
    if config["env"].get("terrain", "flat") != "flat":
        raise ValueError(f"{run} was trained on {config['env']['terrain']}: this table compares flat-ground policies")
    kwargs["randomization"] = False
    rows, firsts = [], {}
    for simulator in SIMULATORS:
        steps = config["env"]["max_episode_steps"] if duration_s is None else int(round(
            duration_s / (kwargs.get("time_step", 0.001) * kwargs.get("action_repeat", 10))))
        env = gym.wrappers.TimeLimit(QuadrupedGymEnv(simulator=simulator, **kwargs), steps)
        try:
            for command in commands:
                metrics, slips, falls = [], [], 0
                for k in range(episodes):
                    log = policy_episode(env, act, seed + k, command)
                    dt = log["dt"]
                    metrics.append(locomotion_metrics(log, dt))
                    slips.append(foot_slip_m_s(log, dt))
                    falls += int(log["fell"])
                    firsts.setdefault((simulator, command), (log, dt))
                rows.append({**_row(simulator, command, metrics, falls, slips), "command_m_s": command})
                print(f"{simulator:8s} command {command:.2f}: speed {rows[-1]['speed_mean_m_s']:.3f} m/s, "
                      f"falls {falls}/{episodes}, slip {rows[-1]['foot_slip_m_s']:.3f} m/s", flush=True)
        finally:
            env.close()
    return rows, firsts


def preset_rows(names: list[str], episodes: int, duration_s: float, seed: int):
    """Rows and first-episode logs of hand-tuned presets in both simulators."""
    rows, firsts = [], {}
    for name in names:
        preset = get_preset(name)
        for simulator in SIMULATORS:
            metrics, slips, falls = [], [], 0
            for k in range(episodes):
                config = RolloutConfig(duration_s=duration_s, seed=seed + k, simulator=simulator,
                                       heading=HeadingCorrection(enabled=preset.heading_correction))
                log = run_cpg_rollout(preset.params, config)
                dt = config.robot.time_step_s
                m = rollout_metrics(preset.params, config, log)
                metrics.append(m)
                slips.append(foot_slip_m_s({"foot_position_world": log["foot_position_world"][::10],
                                            "foot_contact": log["foot_contact"][::10]}, dt * 10))
                falls += int(m["fell"])
                firsts.setdefault((simulator, name), (log, dt))
            rows.append(_row(simulator, name, metrics, falls, slips))
            print(f"{simulator:8s} {name}: speed {rows[-1]['speed_mean_m_s']:.3f} m/s, falls {falls}/{episodes}, "
                  f"slip {rows[-1]['foot_slip_m_s']:.3f} m/s", flush=True)
    return rows, firsts


def compare(rows: list[dict]) -> list[dict]:
    """Per case: MuJoCo's speed minus PyBullet's (m/s) and as a fraction of PyBullet's."""
    by = {(r["simulator"], r["case"]): r for r in rows}
    out = []
    for (simulator, case), row in by.items():
        if simulator != "mujoco" or ("pybullet", case) not in by:
            continue
        ref = by[("pybullet", case)]["speed_mean_m_s"]
        diff = row["speed_mean_m_s"] - ref
        out.append({"case": case, "speed_pybullet_m_s": ref, "speed_mujoco_m_s": row["speed_mean_m_s"],
                    "speed_difference_m_s": diff, "speed_ratio": row["speed_mean_m_s"] / ref if ref else float("nan"),
                    "falls_pybullet": by[("pybullet", case)]["falls"], "falls_mujoco": row["falls"]})
    return out


def overlay(firsts: dict, case, path: Path) -> None:
    """Base forward velocity and foot heights of the first episode of ``case`` in both simulators."""
    fig = Figure(figsize=(9, 6))
    ax_v, ax_z = fig.add_subplot(2, 1, 1), fig.add_subplot(2, 1, 2, sharex=None)
    for simulator, style in zip(SIMULATORS, ("-", "--")):
        if (simulator, case) not in firsts:
            continue
        log, dt = firsts[(simulator, case)]
        t = np.asarray(log["t"])
        ax_v.plot(t, np.asarray(log["base_velocity"])[:, 0], style, label=simulator)
        feet = np.asarray(log["foot_position_world"])
        for leg, name in ((0, "FR"), (3, "RL")):
            ax_z.plot(t, feet[:, leg, 2], style, label=f"{simulator} {name}")
    ax_v.set_ylabel("base forward velocity (m/s)")
    ax_v.set_title(f"PyBullet (solid) vs MuJoCo (dashed): {case}")
    ax_v.legend()
    ax_z.set_ylabel("foot height (m)")
    ax_z.set_xlabel("time (s)")
    ax_z.set_xlim(0, min(3.0, float(t[-1])))
    ax_z.legend(ncol=2)
    for ax in (ax_v, ax_z):
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("run_dir", nargs="?", type=Path, help="run folder of a flat-ground policy")
    parser.add_argument("--preset", nargs="+", help="hand-tuned presets instead of a policy (e.g. trot trot-fast)")
    parser.add_argument("--commands", type=float, nargs="+", default=[0.5, 1.0, 1.5], help="m/s (policies)")
    parser.add_argument("--episodes", type=int, default=10, help="per command or preset and simulator")
    parser.add_argument("--duration", type=float, default=None,
                        help="rollout length (s; presets default 10, policies their own time limit)")
    parser.add_argument("--seed", type=int, default=7000)
    parser.add_argument("--out", type=Path, default=Path("results/sim2sim"))
    args = parser.parse_args(argv)
    if (args.run_dir is None) == (args.preset is None):
        parser.error("give a run folder or --preset NAMES (not both)")
    if args.episodes < 1 or not (args.duration is None or args.duration > 0):
        parser.error("--episodes must be at least 1 and --duration positive")
    try:
        import mujoco  # noqa: F401
        if args.run_dir is not None:
            import onnxruntime  # noqa: F401
    except ImportError as err:
        parser.error(f'{err.name} is not installed: pip install -e ".[deploy,mujoco]"')
    if args.preset:
        unknown = [p for p in args.preset if p not in PRESETS]
        if unknown:
            parser.error(f"unknown presets {unknown}; known: {', '.join(PRESETS)}")
    args.out.mkdir(parents=True, exist_ok=True)

    try:
        if args.run_dir is not None:
            rows, firsts = policy_rows(args.run_dir, args.commands, args.episodes, args.seed, args.out, args.duration)
            case = min(args.commands, key=lambda c: abs(c - 1.0))
        else:
            rows, firsts = preset_rows(args.preset, args.episodes, args.duration or 10.0, args.seed)
            case = args.preset[0]
    except (RunFolderError, ValueError) as err:
        parser.error(str(err))
    comparison = compare(rows)
    with open(args.out / "sim2sim.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    (args.out / "sim2sim.json").write_text(json.dumps({
        "source": str(args.run_dir) if args.run_dir else {"presets": args.preset, "duration_s": args.duration},
        "episodes": args.episodes, "seed": args.seed, "rows": rows, "comparison": comparison}, indent=2))
    overlay(firsts, case, args.out / "overlay.png")
    for c in comparison:
        print(f"{c['case']}: MuJoCo {c['speed_mujoco_m_s']:.3f} vs PyBullet {c['speed_pybullet_m_s']:.3f} m/s "
              f"({c['speed_difference_m_s']:+.3f}, ratio {c['speed_ratio']:.2f}); falls {c['falls_mujoco']} / "
              f"{c['falls_pybullet']}")
    print(f"wrote {args.out}/sim2sim.csv, sim2sim.json, overlay.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
