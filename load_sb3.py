"""Replay a trained policy headless with its saved VecNormalize statistics; write eval.json and plots.

    python load_sb3.py models/flat --episodes 5 --command 1.5
    python load_sb3.py models/flat --episodes 3 --command 0.5 1.0 1.5 2.0
    python load_sb3.py --latest --terrain gaps --terrain-option gap_width=0.2 --video
    python load_sb3.py models/omni --command 1.0,0.0,0.5 --command 0,0.3,0     # planar (vx,vy,yaw rate)
    python load_sb3.py models/omni --command-schedule docs/figure_eight.txt   # a scripted drive
    python load_sb3.py models/omni --gui --teleop                             # drive it with the keys

Observations are normalised with the run's statistics (training=False,
norm_reward=False); actions are deterministic unless --stochastic.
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
from analysis.gait_analysis import yaw_from_quaternion
from env.quadruped_gym_env import SIMULATORS, RandomizationConfig
from env.tasks import TaskConfig
from evaluation.replay import (
    LoadedPolicy,
    evaluate_episodes,
    falls_text,
    jsonable,
    parse_command,
    planar_policy,
    replay_config,
    summarise,
)
from evaluation.rollouts import CommandSchedule
from utils.config import (
    CommandArgumentParser,
    RunFolderError,
    check_run_folder,
    latest_run,
    make_env_fn,
    parse_key_values,
    read_monitor_curves,
)
from utils.teleop import GamepadTeleop, KeyboardTeleop, TeleopDriver
from utils.video import Both, FollowCamera, Snapshot

MODELS_DIR = Path(__file__).resolve().parent / "models"
"""The shipped policies: replay reads them and writes elsewhere."""


def inside(path: Path, folder: Path) -> bool:
    return path.resolve() == folder or folder in path.resolve().parents


def default_out(run: Path) -> Path:
    """RUN/eval, or results/eval/NAME for a shipped policy (nothing is written into models/)."""
    return Path("results") / "eval" / run.resolve().name if inside(run, MODELS_DIR) else run / "eval"


def build_parser() -> argparse.ArgumentParser:
    p = CommandArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("run_dir", nargs="?", type=Path, help="run folder (or --latest)")
    p.add_argument("--latest", action="store_true", help="the newest complete run under runs/")
    p.add_argument("--best", action="store_true", help="replay best/best_model.zip instead of model.zip")
    p.add_argument("--episodes", type=int, default=5)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--terrain", help="terrain name (default: the training terrain)")
    p.add_argument("--success-rule", choices=["rear_foot", "trunk"], default="rear_foot",
                   help="on a course: rear_foot (default: the rear-most foot 5 cm past the last obstacle, then "
                        "0.5 s on the platform without a fall) or trunk (the lenient rule of the older tables: the "
                        "trunk 0.2 m onto the finish platform)")
    p.add_argument("--start-noise", choices=["training", "mild"], default="training",
                   help="start states: training (default: as noisy as the policy's training) or mild (the env's "
                        "standard 0.02 rad joint / 0.1 rad phase noise, as the older tables were measured)")
    p.add_argument("--simulator", choices=SIMULATORS, default=None,
                   help="physics engine (default: the training one; mujoco needs the mujoco extra, no window or "
                        "video)")
    p.add_argument("--terrain-option", action="append", default=[], metavar="KEY=VALUE",
                   help="terrain config field, repeatable, e.g. gap_width=0.2")
    p.add_argument("--command", nargs="+", metavar="V",
                   help="commanded forward speed(s) (m/s) for velocity-tracking policies, or VX,VY,WZ (m/s, m/s, "
                        "rad/s) for planar-command ones (a single number V there is V,0,0); with several, "
                        "--episodes runs per command and eval.json adds per_command")
    p.add_argument("--command-schedule", type=Path, metavar="FILE",
                   help="planar-command policies: drive every episode by FILE's rows 't vx vy wz' (each held "
                        "until the next row's t; the episode ends one row-gap after the last) and write the "
                        "per-segment tracking errors to eval.json and the path to path.png")
    p.add_argument("--teleop", action="store_true",
                   help="with --gui, planar-command policies: arrow keys / WASD change vx and vy, Q / E the yaw "
                        "rate, space stops; the command and the measured velocity are shown in the window")
    p.add_argument("--gamepad", action="store_true",
                   help="with --teleop: drive with a gamepad's sticks instead (needs pygame, the teleop extra)")
    p.add_argument("--video-size", type=int, nargs=2, default=(1280, 720), metavar=("W", "H"),
                   help="video frame size in pixels (default 1280 720)")
    p.add_argument("--snapshot", type=float, metavar="S",
                   help="write snapshot.png: one frame (--video-size) of the first episode at S seconds")
    p.add_argument("--primitive-visuals", action="store_true",
                   help="draw the robot's collision boxes and cylinders instead of the A1 meshes")
    p.add_argument("--stochastic", action="store_true", help="sample actions instead of the mean")
    p.add_argument("--out", type=Path, help="output folder (default RUN_DIR/eval; results/eval/NAME for a "
                                            "shipped policy: nothing is written into models/)")
    p.add_argument("--video", action="store_true", help="write video.mp4 of the first episode")
    p.add_argument("--gui", action="store_true",
                   help="watch live in the PyBullet window (camera follows the trunk, real time)")
    p.add_argument("--as-trained", action="store_true",
                   help="replay in the training env settings, ignoring the config's replay section "
                        "(e.g. randomisation switched off for replay, or a replay course)")
    p.add_argument("--randomization", action="append", default=[], metavar="KEY=VALUE",
                   help="RandomizationConfig field, repeatable; a number fixes it (added_mass_kg_range=6 is "
                        "exactly 6 kg), a,b is a range; every field not named stays nominal (terrain friction, "
                        "no payload, motor strength 1, no pushes)")
    p.add_argument("--episode-seconds", type=float, metavar="S",
                   help="time limit of each episode (default: the policy's own, e.g. 10 s); a mixed course "
                        "needs longer (recipes/terrain.yaml:distill and the stages after it: 23 s)")
    p.add_argument("--settle", type=float, default=1.0, help="seconds ignored before measuring speed (default 1)")
    return p


def resolve(args, parser):
    """(policy, replay config, output folder) or exit 2 with a clear message."""
    if args.episodes <= 0:
        parser.error("--episodes must be positive")
    if args.latest == (args.run_dir is not None):
        parser.error("give a run folder or --latest (one of them)")
    try:
        run = latest_run() if args.latest else check_run_folder(args.run_dir)
        policy = LoadedPolicy(run, best=args.best, deterministic=not args.stochastic)
    except RunFolderError as err:
        parser.error(str(err))
    try:
        options = parse_key_values(args.terrain_option, "--terrain-option")
    except ValueError as err:
        parser.error(str(err))
    planar = planar_policy(policy.config)
    if args.command is not None:
        if policy.config["env"].get("task") != "velocity":
            parser.error("--command applies to policies trained on the velocity task")
        if planar and len(args.command) == 3 and not any("," in c for c in args.command):
            vx, vy, wz = args.command
            parser.error(f"--command {vx} {vy} {wz}: one planar command is VX,VY,WZ with commas "
                         f"(--command {vx},{vy},{wz}); three forward speeds are {vx},0,0 {vy},0,0 {wz},0,0")
        try:
            args.command = [parse_command(c, planar) for c in args.command]
        except ValueError as err:
            parser.error(f"--command: {err}")
    args.schedule = None
    if args.command_schedule is not None:
        if not planar:
            parser.error("--command-schedule needs a planar-command policy (its task sets command_vx_m_s, "
                         "command_vy_m_s or command_yaw_rad_s)")
        if args.command is not None or args.teleop:
            parser.error("--command-schedule drives the command itself: drop --command / --teleop")
        try:
            args.schedule = CommandSchedule.from_text(args.command_schedule.read_text(),
                                                      name=str(args.command_schedule))
        except OSError as err:
            parser.error(f"--command-schedule: cannot read {args.command_schedule}: {err}")
        except ValueError as err:
            parser.error(f"--command-schedule: {err}")
        if args.episode_seconds is None:
            args.episode_seconds = args.schedule.end_s
    if args.teleop and not (args.gui and planar):
        parser.error("--teleop needs --gui and a planar-command policy")
    if args.gamepad and not args.teleop:
        parser.error("--gamepad goes with --teleop")
    if min(args.video_size) < 16 or max(args.video_size) > 4096:
        parser.error(f"--video-size must lie in 16 ... 4096 pixels, got {args.video_size}")
    # The config's replay section holds env settings for replay that differ from training,
    # e.g. the env's standard start-state noise where training randomised it more widely.
    if args.episode_seconds is not None and not args.episode_seconds > 0:
        parser.error("--episode-seconds must be positive")
    config = replay_config(policy.config, args.terrain, options, args.as_trained, args.episode_seconds,
                           start_noise=args.start_noise, success_rule=args.success_rule)
    if args.simulator is not None:
        if args.simulator == "mujoco" and (args.gui or args.video or args.snapshot is not None):
            parser.error("--simulator mujoco has no window and renders no frames (drop --gui / --video / --snapshot)")
        config["env"]["simulator"] = args.simulator
    if args.randomization:
        try:
            fixed = RandomizationConfig.nominal(**parse_key_values(args.randomization, "--randomization"))
        except (ValueError, TypeError) as err:
            parser.error(f"invalid --randomization: {err}")
        config["env"]["randomization"] = {k: v for k, v in dataclasses.asdict(fixed).items() if k != "enabled"}
    if args.snapshot is not None and not (np.isfinite(args.snapshot) and args.snapshot >= 0):
        parser.error(f"--snapshot must be a time >= 0 s, got {args.snapshot}")
    if (args.video or args.gui or args.snapshot is not None) and not args.primitive_visuals:  # the meshes are visual only: same physics
        config["env"].setdefault("robot_options", {})["visual_meshes"] = True
    try:
        probe = make_env_fn(config, 0, 0, None)()
        policy.check_spaces(probe)
        probe.close()
    except RunFolderError as err:
        parser.error(str(err))
    except (ValueError, TypeError) as err:
        parser.error(f"invalid env settings: {err}")
    out = args.out or default_out(run)
    if inside(out, MODELS_DIR):
        parser.error(f"--out {out} is inside {MODELS_DIR}: replay never writes into a shipped policy's folder "
                     "(write under results/)")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        parser.error(f"--out {out} is not writable: {err}")
    return policy, config, out


def main(argv=None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    policy, config, out = resolve(args, parser)

    run = policy.run
    planar = planar_policy(policy.config)
    camera = None
    if args.video:
        camera = FollowCamera(out / "video.mp4", width=args.video_size[0], height=args.video_size[1])
    if args.snapshot is not None:
        camera = Both(camera, Snapshot(out / "snapshot.png", args.snapshot, *args.video_size))
    seeds = [args.seed + k for k in range(args.episodes)]
    driver = _teleop_driver(args, config, parser) if args.teleop else None
    episodes, first = evaluate_episodes(policy, config, seeds, args.command, args.settle, camera, args.gui,
                                        schedule=args.schedule, step_callback=driver)
    summary = summarise(episodes, config, run, policy.model_path, policy.deterministic)
    summary["replay_env"] = {} if args.as_trained else config.get("replay", {}).get("env", {})
    summary["randomization"] = config["env"].get("randomization", False)
    if args.command and len(args.command) > 1:
        summary["per_command"] = {
            _command_key(c): {k: v for k, v in summarise([e for e in episodes if e["command"] == c], config, run,
                                                          policy.model_path, policy.deterministic).items()
                              if k not in ("per_episode", "run", "model")}
            for c in args.command
        }
    if args.schedule is not None:
        summary["schedule"] = schedule_summary(episodes, args.command_schedule)
    if driver is not None:
        summary["teleop_commands"] = driver.changes
    (out / "eval.json").write_text(json.dumps(summary, indent=2, default=jsonable))
    dt = first["dt"]
    steps, returns, lengths = read_monitor_curves(run / "monitor")
    plots.training_curves(steps, returns, lengths, out / "training_curves.png")
    command = first["command"] if not isinstance(first["command"], list) and np.isfinite(first["command"]) else None
    plots.base_velocity(first["t"], first["base_velocity"], out / "base_velocity.png", command=command)
    if planar:
        reference = None
        if args.schedule is not None:
            yaw = float(yaw_from_quaternion(first["base_orientation"][:1])[0])
            reference = args.schedule.path(first["dt"], (*first["base_position"][0][:2], yaw))
        plots.planar_path(first["base_position"], out / "path.png", reference=reference,
                          title=f"{run.name}: trunk path" + (f" ({args.command_schedule.name})" if args.schedule else ""))
    plots.foot_trajectories(first, out / "foot_trajectories.png")
    plots.footfall(first["foot_contact"], dt, out / "footfall.png", start_s=min(args.settle, first["t"][-1] / 2),
                   title="policy footfall diagram (black: stance)")
    if camera is not None:
        camera.save()
    if args.snapshot is not None and not (out / "snapshot.png").is_file():
        print(f"no snapshot.png: the first episode ended at {first['t'][-1]:.2f} s, before --snapshot "
              f"{args.snapshot:g} s", file=sys.stderr)
    command_text = f" (schedule {args.command_schedule})" if args.schedule is not None else "" if summary["command"] is None else (
        f" (command {summary['command']})" if isinstance(summary["command"], float) or
        (planar and not isinstance(summary["command"][0], list)) else " (several commands)")
    print(f"{run}: {summary['episodes']} episodes, return {summary['return_mean']:.1f} ± {summary['return_std']:.1f}, "
          f"speed {summary['forward_speed_mean']:.3f} m/s{command_text}, {falls_text(summary['falls'], summary['falls_by'])}, "
          f"success {summary['success_rate']:.2f}, CoT {summary['cost_of_transport_mean']:.2f}")
    if planar:
        print("  " + _planar_text(summary))
    for c, part in summary.get("per_command", {}).items():
        if planar:
            print(f"  command {c}: {_planar_text(part)}, falls {part['falls']}/{part['episodes']}")
            continue
        print(f"  command {float(c):.2f} m/s: speed {part['forward_speed_mean']:.3f} ± {part['forward_speed_std']:.3f}, "
              f"max error {part['tracking_error_max_m_s']:.3f}, falls {part['falls']}/{part['episodes']}")
    for seg in summary.get("schedule", {}).get("segments", []):
        print(f"  {seg['t_start_s']:5.1f}-{seg['t_stop_s']:5.1f} s command {seg['command']}: mean error "
              f"vx {seg['error_mean'][0]:.3f} vy {seg['error_mean'][1]:.3f} m/s, yaw {seg['error_mean'][2]:.3f} rad/s")
    print(f"wrote {out}/eval.json")
    return 0


def _command_key(command) -> str:
    return ",".join(f"{c:g}" for c in command) if isinstance(command, list) else str(command)


def _planar_text(part: dict) -> str:
    return (f"mean |error| vx {part['tracking_error_mean_vx_m_s']:.3f} vy {part['tracking_error_mean_vy_m_s']:.3f} "
            f"m/s, yaw {part['tracking_error_mean_yaw_rate_rad_s']:.3f} rad/s (max {part['tracking_error_max_vx_m_s']:.3f}"
            f" / {part['tracking_error_max_vy_m_s']:.3f} / {part['tracking_error_max_yaw_rate_rad_s']:.3f})")


def schedule_summary(episodes: list[dict], path: Path) -> dict:
    """Per schedule segment, its command and the mean and max error per axis over the episodes."""
    rows = [e["segments"] for e in episodes]
    segments = []
    for k, seg in enumerate(rows[0]):
        errors = np.array([r[k]["error"] for r in rows], dtype=float)
        segments.append({"segment": k, "t_start_s": seg["t_start_s"], "t_stop_s": seg["t_stop_s"],
                         "command": seg["command"], "error_mean": np.nanmean(errors, axis=0).tolist(),
                         "error_max": np.nanmax(errors, axis=0).tolist()})
    return {"file": str(path), "segments": segments}


def _teleop_driver(args, config: dict, parser):
    ranges = TaskConfig(name="velocity", **{k: v for k, v in (config["env"].get("task_options") or {}).items()
                                            if k != "weights"}).planar_ranges()
    try:
        source = GamepadTeleop(ranges) if args.gamepad else KeyboardTeleop(ranges)
    except RuntimeError as err:
        parser.error(str(err))
    return TeleopDriver(source)


if __name__ == "__main__":
    sys.exit(main())
