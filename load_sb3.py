"""Replay a trained policy headless with its saved VecNormalize statistics; write eval.json and plots.

    python load_sb3.py models/flat --episodes 5 --command 1.5
    python load_sb3.py models/flat --episodes 3 --command 0.5 1.0 1.5 2.0
    python load_sb3.py --latest --terrain gaps --terrain-option gap_width=0.2 --video

Observations are normalised with the run's statistics (training=False,
norm_reward=False); actions are deterministic unless --stochastic.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
from pathlib import Path

import numpy as np

from env.quadruped_gym_env import RandomizationConfig
from utils.evaluation import LoadedPolicy, evaluate_episodes, jsonable, replay_config, summarise
from utils.training import RunFolderError, check_run_folder, latest_run, make_env_fn, parse_key_values


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("run_dir", nargs="?", type=Path, help="run folder (or --latest)")
    p.add_argument("--latest", action="store_true", help="the newest complete run under runs/")
    p.add_argument("--best", action="store_true", help="replay best/best_model.zip instead of model.zip")
    p.add_argument("--episodes", type=int, default=5)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--terrain", help="terrain name (default: the training terrain)")
    p.add_argument("--terrain-option", action="append", default=[], metavar="KEY=VALUE",
                   help="terrain config field, repeatable, e.g. gap_width=0.2")
    p.add_argument("--command", type=float, nargs="+", metavar="V",
                   help="commanded forward speed(s) (m/s) for velocity-tracking policies; "
                        "with several, --episodes runs per command and eval.json adds per_command")
    p.add_argument("--stochastic", action="store_true", help="sample actions instead of the mean")
    p.add_argument("--out", type=Path, help="output folder (default RUN_DIR/eval)")
    p.add_argument("--video", action="store_true", help="write video.mp4 of the first episode")
    p.add_argument("--gui", action="store_true",
                   help="watch live in the PyBullet window (camera follows the trunk, real time)")
    p.add_argument("--as-trained", action="store_true",
                   help="replay in the training env settings, ignoring the config's replay section "
                        "(e.g. its wider start-state randomisation)")
    p.add_argument("--randomization", action="append", default=[], metavar="KEY=VALUE",
                   help="RandomizationConfig field, repeatable; a number fixes it (added_mass_kg_range=6 is "
                        "exactly 6 kg), a,b is a range; every field not named stays nominal (terrain friction, "
                        "no payload, motor strength 1, no pushes)")
    p.add_argument("--episode-seconds", type=float, metavar="S",
                   help="time limit of each episode (default: the policy's own, e.g. 10 s); a mixed course "
                        "needs longer (configs/terrain_mixed.yaml: 23 s)")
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
    if args.command is not None:
        if policy.config["env"].get("task") != "velocity":
            parser.error("--command applies to policies trained on the velocity task")
        if not all(np.isfinite(c) for c in args.command):
            parser.error("--command values must be finite")
    # The config's replay section holds env settings for replay that differ from training,
    # e.g. the env's standard start-state noise where training randomised it more widely.
    if args.episode_seconds is not None and not args.episode_seconds > 0:
        parser.error("--episode-seconds must be positive")
    config = replay_config(policy.config, args.terrain, options, args.as_trained, args.episode_seconds)
    if args.randomization:
        try:
            fixed = RandomizationConfig.nominal(**parse_key_values(args.randomization, "--randomization"))
        except (ValueError, TypeError) as err:
            parser.error(f"invalid --randomization: {err}")
        config["env"]["randomization"] = {k: v for k, v in dataclasses.asdict(fixed).items() if k != "enabled"}
    try:
        probe = make_env_fn(config, 0, 0, None)()
        policy.check_spaces(probe)
        probe.close()
    except RunFolderError as err:
        parser.error(str(err))
    except (ValueError, TypeError) as err:
        parser.error(f"invalid env settings: {err}")
    out = args.out or run / "eval"
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        parser.error(f"--out {out} is not writable: {err}")
    return policy, config, out


def main(argv=None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    policy, config, out = resolve(args, parser)

    from utils import plots
    from utils.training import read_monitor_curves

    run = policy.run
    camera = None
    if args.video:
        from utils.video import FollowCamera

        camera = FollowCamera(out / "video.mp4")
    seeds = [args.seed + k for k in range(args.episodes)]
    episodes, first = evaluate_episodes(policy, config, seeds, args.command, args.settle, camera, args.gui)
    summary = summarise(episodes, config, run, policy.model_path, policy.deterministic)
    summary["replay_env"] = {} if args.as_trained else config.get("replay", {}).get("env", {})
    summary["randomization"] = config["env"].get("randomization", False)
    if args.command and len(args.command) > 1:
        summary["per_command"] = {
            str(c): {k: v for k, v in summarise([e for e in episodes if e["command"] == c], config, run,
                                                 policy.model_path, policy.deterministic).items()
                     if k not in ("per_episode", "run", "model")}
            for c in args.command
        }
    (out / "eval.json").write_text(json.dumps(summary, indent=2, default=jsonable))
    dt = first["dt"]
    steps, returns, lengths = read_monitor_curves(run / "monitor")
    plots.training_curves(steps, returns, lengths, out / "training_curves.png")
    command = first["command"] if np.isfinite(first["command"]) else None
    plots.base_velocity(first["t"], first["base_velocity"], out / "base_velocity.png", command=command)
    plots.foot_trajectories(first, out / "foot_trajectories.png")
    plots.footfall(first["foot_contact"], dt, out / "footfall.png", start_s=min(args.settle, first["t"][-1] / 2),
                   title="policy footfall diagram (black: stance)")
    if camera is not None:
        camera.save()
    command_text = "" if summary["command"] is None else (
        f" (command {summary['command']})" if isinstance(summary["command"], float) else " (several commands)")
    print(f"{run}: {summary['episodes']} episodes, return {summary['return_mean']:.1f} ± {summary['return_std']:.1f}, "
          f"speed {summary['forward_speed_mean']:.3f} m/s{command_text}, falls {summary['falls']}, "
          f"success {summary['success_rate']:.2f}, CoT {summary['cost_of_transport_mean']:.2f}")
    for c, part in summary.get("per_command", {}).items():
        print(f"  command {float(c):.2f} m/s: speed {part['forward_speed_mean']:.3f} ± {part['forward_speed_std']:.3f}, "
              f"max error {part['tracking_error_max_m_s']:.3f}, falls {part['falls']}/{part['episodes']}")
    print(f"wrote {out}/eval.json")
    return 0


if __name__ == "__main__":
    sys.exit(main())
