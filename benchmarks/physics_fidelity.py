"""What a coarser physics step, or the other engine, does to the gaits and to a shipped policy.

Every setting (``ENGINE:STEP_MSxREPEAT``, e.g. ``pybullet:1x10``, the reference, ``pybullet:2x5``,
``mujoco:5x2``, ``mujoco_pd:5x2``: MuJoCo with the joint PD in its actuators, ``pd_in_engine``;
the control period stays 10 ms for the policy, the presets run their CPG at every physics step)
is set beside the 1 ms PyBullet reference:

- every CPG preset (``cpg/presets.py``), ``--seeds`` 10 s rollouts of ``run_cpg.py``: forward
  speed, mean duty factor and cost of transport, and each as a ratio to the reference;
- a shipped flat policy (``--run``, default ``models/flat``) replayed on the selection seeds
  45000 + k at ``--commands``: falls and the mean |speed − command|.

The PD law runs at every physics step in every setting. Run::

    python benchmarks/physics_fidelity.py --settings pybullet:1x10 pybullet:2x5 pybullet:5x2 \\
        mujoco:1x10 mujoco:2x5 --seeds 3 --out results/physics_fidelity.json
"""

from __future__ import annotations

import utils.reproducibility  # noqa: F401  (first: numpy's SIMD capped before numpy loads)

# isort: split

import argparse
import json
from pathlib import Path

import numpy as np

from cpg.heading import HeadingCorrection
from cpg.presets import PRESET_NAMES, get_preset
from env import a1
from evaluation.replay import LoadedPolicy, evaluate_episodes, replay_config
from evaluation.rollouts import RolloutConfig, rollout_metrics, run_cpg_rollout

REFERENCE = "pybullet:1x10"
ENGINES = {"pybullet": ("pybullet", False), "mujoco": ("mujoco", False), "mujoco_pd": ("mujoco", True)}
"""A setting's engine: (simulator, the joint PD in the engine's actuators)."""
SELECTION_SEED = 45000


def parse_setting(text: str) -> tuple[str, float, int]:
    """``ENGINE:MSxREPEAT`` -> (engine, physics step s, physics steps per 10 ms control step)."""
    try:
        engine, rest = text.split(":")
        ms, repeat = rest.lower().split("x")
        step_s, repeat = float(ms) / 1000.0, int(repeat)
    except ValueError:
        raise ValueError(f"a setting is ENGINE:MSxREPEAT (e.g. pybullet:2x5), got {text!r}") from None
    if engine not in ENGINES:
        raise ValueError(f"unknown engine {engine!r} in {text!r}; known: {', '.join(ENGINES)}")
    if abs(step_s * repeat - 0.01) > 1e-9:
        raise ValueError(f"{text}: the physics step times the repeat must be the 10 ms control period")
    return engine, step_s, repeat


def preset_rows(setting: str, seeds: int) -> dict:
    engine, step_s, _ = parse_setting(setting)
    simulator, in_engine = ENGINES[engine]
    out = {}
    for name in PRESET_NAMES:
        preset = get_preset(name)
        params = preset.params
        speeds, duties, cots, falls = [], [], [], 0
        for seed in range(seeds):
            config = RolloutConfig(duration_s=10.0, seed=seed, simulator=simulator,
                                   heading=HeadingCorrection(enabled=preset.heading_correction),
                                   robot=a1.RobotConfig(time_step_s=step_s, allow_unvalidated_time_step=True,
                                                        pd_in_engine=in_engine))
            metrics = rollout_metrics(params, config, run_cpg_rollout(params, config))
            speeds.append(metrics["forward_speed_m_s"])
            duties.append(float(np.mean(metrics["duty_factor"])))
            cots.append(metrics["cost_of_transport"])
            falls += bool(metrics["fell"])
        out[name] = {"speed_m_s": float(np.mean(speeds)), "duty_factor": float(np.mean(duties)),
                     "cost_of_transport": float(np.mean(cots)), "falls": falls, "episodes": seeds}
    return out


def policy_row(setting: str, run: Path, commands: list[float], seeds: int) -> dict:
    engine, step_s, repeat = parse_setting(setting)
    simulator, in_engine = ENGINES[engine]
    policy = LoadedPolicy(run)
    config = replay_config(policy.config, start_noise="mild", success_rule=None)
    config["env"].update(time_step=step_s, action_repeat=repeat, simulator=simulator)
    options = config["env"].setdefault("robot_options", {})
    options["allow_unvalidated_time_step"] = True  # the table shows 5 ms breaking
    if in_engine:
        options["pd_in_engine"] = True
    rows, _ = evaluate_episodes(policy, config, [SELECTION_SEED + k for k in range(seeds)], commands)
    errors = [abs(r["forward_speed_m_s"] - r["command"]) for r in rows]
    return {"falls": int(sum(r["fell"] for r in rows)), "episodes": len(rows),
            "mean_speed_error_m_s": float(np.mean(errors)), "max_speed_error_m_s": float(np.max(errors))}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--settings", nargs="+", default=[REFERENCE, "pybullet:2x5", "pybullet:5x2"])
    parser.add_argument("--seeds", type=int, default=3, help="rollouts per preset and episodes per command")
    parser.add_argument("--run", type=Path, default=Path("models/flat"), help="the policy replayed at each setting")
    parser.add_argument("--commands", type=float, nargs="+", default=[0.5, 1.0, 1.5])
    parser.add_argument("--out", type=Path, help="write the table as JSON here")
    args = parser.parse_args(argv)
    try:
        for setting in args.settings:
            parse_setting(setting)
    except ValueError as err:
        parser.error(str(err))
    settings = [REFERENCE] + [s for s in args.settings if s != REFERENCE]
    table = {s: {"presets": preset_rows(s, args.seeds), "policy": policy_row(s, args.run, args.commands, args.seeds)}
             for s in settings}
    reference = table[REFERENCE]["presets"]
    print(f"{'setting':<15}{'preset':<14}{'speed m/s':>10}{'ratio':>7}{'duty':>7}{'ratio':>7}{'CoT':>7}{'ratio':>7}"
          f"{'falls':>7}")
    for setting, row in table.items():
        for name, p in row["presets"].items():
            ref = reference[name]
            p["ratios"] = {k: p[k] / ref[k] for k in ("speed_m_s", "duty_factor", "cost_of_transport")}
            print(f"{setting:<15}{name:<14}{p['speed_m_s']:>10.3f}{p['ratios']['speed_m_s']:>7.2f}"
                  f"{p['duty_factor']:>7.2f}{p['ratios']['duty_factor']:>7.2f}{p['cost_of_transport']:>7.2f}"
                  f"{p['ratios']['cost_of_transport']:>7.2f}{p['falls']:>5}/{p['episodes']}")
    print(f"\n{args.run} on selection seeds {SELECTION_SEED}+, commands {args.commands}:")
    for setting, row in table.items():
        p = row["policy"]
        print(f"{setting:<15}falls {p['falls']}/{p['episodes']}, mean |speed error| {p['mean_speed_error_m_s']:.3f} m/s "
              f"(max {p['max_speed_error_m_s']:.3f})")
    if args.out is not None:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        args.out.write_text(json.dumps(table, indent=2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
