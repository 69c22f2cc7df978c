"""Run a hand-tuned Hopf-CPG gait on the simulated A1 and write metrics, logs, plots and video.

CPG → foot targets → analytic IK → joint PD (plus Cartesian PD with --cartesian-pd), in the
Gymnasium env's world (same robot, terrain builder, controller and fall test as a policy),
headless unless --gui. Examples::

    python run_cpg.py --gait trot --duration 10 --seed 0 --out results/trot --video
    python run_cpg.py --preset trot --terrain gaps --terrain-option gap_width=0.1
    python run_cpg.py --preset trot --turn-rate 0.5 --lateral 0.1   # steered through the step directions
"""

from __future__ import annotations

import utils.reproducibility  # noqa: F401  (first: numpy's SIMD capped before numpy loads)

# isort: split

import argparse
import dataclasses
import json
import sys
from pathlib import Path

import numpy as np

from analysis import plots
from cpg.gaits import GAIT_NAMES
from cpg.heading import HeadingCorrection
from cpg.hopf import MODELS
from cpg.presets import PRESET_NAMES, get_preset
from env import a1
from env.terrain import TERRAIN_NAMES, terrain_config
from evaluation.rollouts import (
    SIMULATORS,
    RolloutConfig,
    rollout_metrics,
    run_cpg_rollout,
)
from utils.config import parse_key_values
from utils.video import FollowCamera

#: CLI flag -> CPGParams field, for overriding a preset.
PARAM_FLAGS = {
    "mu": "mu",
    "alpha": "alpha",
    "omega_swing": "omega_swing_rad_s",
    "omega_stance": "omega_stance_rad_s",
    "coupling": "coupling_strength",
    "d_step": "d_step_m",
    "height": "h_m",
    "clearance": "g_c_m",
    "penetration": "g_p_m",
    "x_offset": "x_offset_m",
    "y_offset": "y_offset_m",
}


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--gait", choices=GAIT_NAMES, help="gait; also picks the preset of that name (default trot)")
    parser.add_argument("--preset", choices=PRESET_NAMES, help="parameter preset (default: the gait's name)")
    parser.add_argument("--duration", type=float, default=10.0, help="simulated seconds (default 10)")
    parser.add_argument("--seed", type=int, default=0, help="perturbs initial phases and ground friction")
    parser.add_argument("--out", type=Path, default=None, help="output folder (default results/<preset>)")
    parser.add_argument("--cartesian-pd", action="store_true", help="add Cartesian PD to the joint PD")
    parser.add_argument(
        "--compare-controllers", action="store_true",
        help="also run the other controller (with/without Cartesian PD) and overlay both in the tracking plot",
    )
    heading = parser.add_mutually_exclusive_group()
    heading.add_argument("--heading-correction", dest="heading", action="store_true", default=None,
                         help="steer back to the start line (closed loop)")
    heading.add_argument("--no-heading-correction", dest="heading", action="store_false",
                         help="run open-loop even if the preset corrects its heading")
    parser.add_argument("--turn-rate", type=float, default=0.0, metavar="RAD_S",
                        help="turn while walking at this yaw rate (rad/s, + = left) through the CPG's step directions")
    parser.add_argument("--lateral", type=float, default=0.0, metavar="M_S",
                        help="side-step at this speed (m/s, + = left) on top of the gait's forward walk")
    parser.add_argument("--model", choices=MODELS, help="oscillator model (default polar)")
    parser.add_argument("--terrain", choices=TERRAIN_NAMES, default="flat", help="terrain (default flat)")
    parser.add_argument("--terrain-option", action="append", default=[], metavar="KEY=VALUE",
                        help="terrain config field, repeatable, e.g. gap_width=0.1 (a,b for a range)")
    parser.add_argument("--simulator", choices=SIMULATORS, default="pybullet",
                        help="physics engine (default pybullet; mujoco needs the mujoco extra, no window or video)")
    parser.add_argument("--gui", action="store_true",
                        help="open the PyBullet window (camera follows the trunk, real time)")
    parser.add_argument("--video", action="store_true", help="record video.mp4 headless")
    parser.add_argument("--video-size", type=int, nargs=2, default=(1280, 720), metavar=("W", "H"),
                        help="video frame size in pixels (default 1280 720)")
    parser.add_argument("--primitive-visuals", action="store_true",
                        help="draw the robot's collision boxes and cylinders instead of the A1 meshes")
    group = parser.add_argument_group("CPG parameters (override the preset)")
    for flag, name in PARAM_FLAGS.items():
        group.add_argument(f"--{flag.replace('_', '-')}", type=float, dest=flag, help=f"CPGParams.{name}")
    return parser


def resolve(args: argparse.Namespace, parser: argparse.ArgumentParser):
    """Turn the arguments into (preset name, CPG params, rollout config, out dir) or exit 2."""
    if not np.isfinite(args.duration) or args.duration <= 0:
        parser.error(f"--duration must be a positive number of seconds, got {args.duration}")
    name = args.preset or args.gait or "trot"
    preset = get_preset(name)
    overrides = {field: getattr(args, flag) for flag, field in PARAM_FLAGS.items() if getattr(args, flag) is not None}
    if args.gait and args.gait != preset.params.gait:
        overrides["gait"] = args.gait
    if args.model:
        overrides["model"] = args.model
    try:
        params = dataclasses.replace(preset.params, **overrides)
    except ValueError as err:
        parser.error(str(err))
    heading = preset.heading_correction if args.heading is None else args.heading
    try:
        terrain = terrain_config(args.terrain, parse_key_values(args.terrain_option, "--terrain-option"))
    except (ValueError, TypeError) as err:
        parser.error(f"invalid terrain: {err}")
    if args.simulator == "mujoco" and (args.gui or args.video):
        parser.error("--simulator mujoco has no window and records no video (drop --gui / --video)")
    if min(args.video_size) < 16 or max(args.video_size) > 4096:
        parser.error(f"--video-size must lie in 16 ... 4096 pixels, got {args.video_size}")
    try:
        config = RolloutConfig(
            duration_s=args.duration, seed=args.seed, cartesian_pd=args.cartesian_pd,
            heading=HeadingCorrection(enabled=heading), terrain=terrain,
            lateral_m_s=args.lateral, turn_rate_rad_s=args.turn_rate, simulator=args.simulator,
            robot=a1.RobotConfig(visual_meshes=(args.video or args.gui) and not args.primitive_visuals),
        )
    except ValueError as err:
        parser.error(str(err))
    out = args.out if args.out is not None else Path("results") / name
    try:
        out.mkdir(parents=True, exist_ok=True)
        probe = out / ".write-test"
        probe.write_text("")
        probe.unlink()
    except OSError as err:
        parser.error(f"--out {out} is not writable: {err}")
    return name, params, config, out


def main(argv=None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    name, params, config, out = resolve(args, parser)

    camera = None
    if args.video:
        camera = FollowCamera(out / "video.mp4", width=args.video_size[0], height=args.video_size[1])
    log = run_cpg_rollout(params, config, gui=args.gui, frame_callback=camera)
    metrics = rollout_metrics(params, config, log)
    metrics["preset"] = name
    logs = {_controller_label(config): log}
    if args.compare_controllers:
        other = dataclasses.replace(config, cartesian_pd=not config.cartesian_pd)
        other_log = run_cpg_rollout(params, other)
        logs[_controller_label(other)] = other_log
        metrics["comparison"] = {_controller_label(other): rollout_metrics(params, other, other_log)}

    (out / "metrics.json").write_text(json.dumps(metrics, indent=2, default=float))
    np.savez_compressed(out / "log.npz", **log)
    dt = config.robot.time_step_s
    plots.cpg_states(log, out / "cpg_states.png", cycles=2, frequency_hz=params.frequency_hz)
    plots.foot_tracking(logs, out / "foot_tracking.png", leg=0)
    plots.footfall(log["foot_contact"], dt, out / "footfall.png", title=f"{name}: footfall diagram (black: stance)")
    if camera is not None:
        camera.save()
    print(_summary(name, metrics, out))
    return 0


def _controller_label(config: RolloutConfig) -> str:
    return "joint + Cartesian PD" if config.cartesian_pd else "joint PD"


def _summary(name: str, m: dict, out: Path) -> str:
    duty = ", ".join(f"{d:.2f}" for d in m["duty_factor"])
    return (
        f"{name}: {m['forward_speed_m_s']:.3f} m/s, lateral drift {m['lateral_drift_ratio'] * 100:.1f} % of distance, "
        f"yaw drift {m['yaw_drift_rad']:.3f} rad, fell={m['fell']}, duty factors [{duty}] "
        f"(commanded {m['commanded_duty_factor']:.2f}), phase error max {m['phase_error_max_rad']:.2f} rad, "
        f"CoT {m['cost_of_transport']:.2f}, distance {m['distance_m']:.2f} m on {m['terrain']}"
        + (f"\nsteered: lateral {m['body_lateral_speed_m_s']:.3f} m/s (commanded {m['commanded_lateral_m_s']:.3f}), "
           f"turn rate {m['turn_rate_rad_s']:.3f} rad/s (commanded {m['commanded_turn_rate_rad_s']:.3f})"
           if m["commanded_lateral_m_s"] or m["commanded_turn_rate_rad_s"] else "")
        + (f" (reached the finish: {m['reached_finish']})" if m["terrain"] != "flat" else "")
        + f"\nwrote {out}/metrics.json, log.npz, *.png"
        + (", video.mp4" if (out / "video.mp4").exists() else "")
    )


if __name__ == "__main__":
    sys.exit(main())
