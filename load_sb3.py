"""Replay a trained policy headless with its saved VecNormalize statistics; write eval.json and plots.

    python load_sb3.py models/flat --episodes 5 --command 1.5
    python load_sb3.py models/flat --episodes 3 --command 0.5 1.0 1.5 2.0
    python load_sb3.py --latest --terrain gaps --terrain-option gap_width=0.2 --video

Observations are normalised with the run's statistics (training=False,
norm_reward=False); actions are deterministic unless --stochastic.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

from utils.training import (
    RunFolderError,
    check_run_folder,
    deep_merge,
    latest_run,
    load_yaml,
    make_env_fn,
    parse_key_values,
)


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
    p.add_argument("--as-trained", action="store_true",
                   help="replay in the training env settings, ignoring the config's replay section "
                        "(e.g. its wider start-state randomisation)")
    p.add_argument("--settle", type=float, default=1.0, help="seconds ignored before measuring speed (default 1)")
    return p


def resolve(args, parser):
    if args.episodes <= 0:
        parser.error("--episodes must be positive")
    if args.latest == (args.run_dir is not None):
        parser.error("give a run folder or --latest (one of them)")
    try:
        run = latest_run() if args.latest else check_run_folder(args.run_dir)
    except RunFolderError as err:
        parser.error(str(err))
    model_path = run / ("best/best_model.zip" if args.best else "model.zip")
    stats_path = run / ("best/vecnormalize.pkl" if args.best else "vecnormalize.pkl")
    for path in (model_path, stats_path):
        if not path.is_file():
            parser.error(f"{path} is missing")
    config = load_yaml(run / "config.yaml")
    # The config's replay section holds env settings for replay that differ from training,
    # e.g. the env's standard start-state noise where training randomised it more widely.
    replay_env = {} if args.as_trained else dict(config.get("replay", {}).get("env", {}))
    overrides = deep_merge({}, replay_env)
    if args.terrain:
        overrides["terrain"] = args.terrain
        overrides["terrain_options"] = {}
    if args.terrain_option:
        try:
            options = parse_key_values(args.terrain_option, "--terrain-option")
        except ValueError as err:
            parser.error(str(err))
        overrides.setdefault("terrain_options", {}).update(options)
    if args.command is not None:
        if config["env"].get("task") != "velocity":
            parser.error("--command applies to policies trained on the velocity task")
        if not all(np.isfinite(c) for c in args.command):
            parser.error("--command values must be finite")
    # Every evaluation episode depends only on its seed, not on the episodes before it.
    overrides["exact_reset"] = True
    config = deep_merge(config, {"env": overrides})
    if args.terrain:
        config["env"]["terrain_options"] = overrides.get("terrain_options", {})
    try:
        make_env_fn(config, 0, 0, None)().close()
    except (ValueError, TypeError) as err:
        parser.error(f"invalid env settings: {err}")
    out = args.out or run / "eval"
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        parser.error(f"--out {out} is not writable: {err}")
    return run, model_path, stats_path, config, out


FOOT_ROWS = [4, 8, 12, 16]
"""Rows of the feet in :func:`env.kinematics.link_centres_of_mass`."""


def run_episode(env, model, vecnorm, seed: int, deterministic: bool, camera=None, command: float | None = None) -> dict:
    """One episode (at ``command`` m/s if given); the log holds control-rate arrays for the gait analysis."""
    import pybullet as pb

    from env import kinematics

    base = env.unwrapped
    obs, _ = env.reset(seed=seed, options=None if command is None else {"command": command})
    keys = ("t", "base_position", "base_orientation", "base_velocity", "joint_position", "joint_velocity",
            "joint_torque", "foot_contact", "foot_position", "foot_position_world", "link_com_position", "energy_j")
    log = {k: [] for k in keys}
    total, steps, info = 0.0, 0, {}
    dt = base.config.control_dt
    while True:
        action, _ = model.predict(vecnorm.normalize_obs(obs[None, :])[0], deterministic=deterministic)
        obs, reward, terminated, truncated, info = env.step(action)
        total += reward
        steps += 1
        s = base._state
        robot = base.robot
        # From the kinematic chain, not from PyBullet: extra link-state queries would
        # perturb the simulation and the replay would differ from the env's own dynamics.
        rot = np.array(pb.getMatrixFromQuaternion(s.base_orientation)).reshape(3, 3)
        coms = kinematics.link_centres_of_mass(s.joint_position, s.base_position, rot)
        log["t"].append(steps * dt)
        log["base_position"].append(s.base_position)
        log["base_orientation"].append(s.base_orientation)
        log["base_velocity"].append(s.base_linear_velocity)
        log["joint_position"].append(s.joint_position)
        log["joint_velocity"].append(s.joint_velocity)
        log["joint_torque"].append(s.joint_torque)
        log["foot_contact"].append(s.foot_contact)
        log["foot_position"].append(kinematics.forward_kinematics(s.joint_position.reshape(4, 3), kinematics.LEGS))
        log["foot_position_world"].append(coms[FOOT_ROWS])
        log["link_com_position"].append(coms)
        log["energy_j"].append(info["energy_j"])
        if camera is not None:
            camera(robot.client_id, robot, steps * dt)
        if terminated or truncated:
            break
    out = {k: np.asarray(v) for k, v in log.items()}
    out["link_mass"] = np.array([pb.getDynamicsInfo(base.robot.uid, j, physicsClientId=base.robot.client_id)[0]
                                 for j in [-1] + list(range(pb.getNumJoints(base.robot.uid,
                                                                            physicsClientId=base.robot.client_id)))])
    out["return"] = total
    out["length"] = steps
    out["fell"] = bool(info.get("fell", False))
    out["is_success"] = bool(info.get("is_success", False))
    out["command"] = float(info.get("command", np.nan))
    return out


def main(argv=None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    run, model_path, stats_path, config, out = resolve(args, parser)

    from stable_baselines3 import PPO, SAC
    from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

    from cpg.gaits import gait_phases
    from utils import plots
    from utils.gait_analysis import locomotion_metrics
    from utils.training import read_monitor_curves

    factory = make_env_fn(config, 0, args.seed, None)
    vecnorm = VecNormalize.load(str(stats_path), DummyVecEnv([factory]))
    vecnorm.training = False
    vecnorm.norm_reward = False
    algo_cls = {"ppo": PPO, "sac": SAC}[config["algo"]]
    model = algo_cls.load(str(model_path), device="cpu")
    env = factory()
    if model.observation_space.shape != env.observation_space.shape or model.action_space.shape != env.action_space.shape:
        print(f"error: {model_path} expects observations {model.observation_space.shape} and actions "
              f"{model.action_space.shape}, the env gives {env.observation_space.shape} / {env.action_space.shape}",
              file=sys.stderr)
        return 2
    camera = None
    if args.video:
        from utils.video import FollowCamera

        camera = FollowCamera(out / "video.mp4")
    dt = env.unwrapped.config.control_dt
    episodes = []
    commands = args.command or [None]
    jobs = [(command, k) for command in commands for k in range(args.episodes)]
    for k, (command, episode_index) in enumerate(jobs):
        log = run_episode(env, model, vecnorm, args.seed + episode_index, not args.stochastic,
                          camera if k == 0 else None, command)
        metrics = locomotion_metrics(log, dt, settle_s=args.settle, table_phases=gait_phases("trot"))
        row = {"episode": k, "seed": args.seed + episode_index, "return": float(log["return"]), "length": int(log["length"]),
               "fell": log["fell"], "success": log["is_success"], "command": log["command"],
               "distance_m": float(log["base_position"][-1, 0] - log["base_position"][0, 0]), **metrics}
        episodes.append(row)
        if k == 0:
            first = log
    summary = summarise(episodes, config, run, model_path, args)
    summary["replay_env"] = {} if args.as_trained else config.get("replay", {}).get("env", {})
    if args.command and len(args.command) > 1:
        summary["per_command"] = {
            str(c): {k: v for k, v in summarise([e for e in episodes if e["command"] == c], config, run, model_path,
                                                 args).items() if k not in ("per_episode", "run", "model")}
            for c in args.command
        }
    (out / "eval.json").write_text(json.dumps(summary, indent=2, default=_jsonable))
    steps, returns, lengths = read_monitor_curves(run / "monitor")
    plots.training_curves(steps, returns, lengths, out / "training_curves.png")
    command = first["command"] if np.isfinite(first["command"]) else None
    plots.base_velocity(first["t"], first["base_velocity"], out / "base_velocity.png", command=command)
    plots.foot_trajectories(first, out / "foot_trajectories.png")
    plots.footfall(first["foot_contact"], dt, out / "footfall.png", start_s=min(args.settle, first["t"][-1] / 2),
                   title="policy footfall diagram (black: stance)")
    if camera is not None:
        camera.save()
    env.close()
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


def summarise(episodes: list[dict], config: dict, run: Path, model_path: Path, args) -> dict:
    def mean(key):
        values = np.array([e[key] for e in episodes], dtype=float)
        return float(np.nanmean(values)) if np.any(np.isfinite(values)) else float("nan")

    speeds = np.array([e["forward_speed_m_s"] for e in episodes])
    commands = np.array([e["command"] for e in episodes])
    summary = {
        "run": str(run),
        "model": str(model_path),
        "episodes": len(episodes),
        "deterministic": not args.stochastic,
        "terrain": config["env"].get("terrain"),
        "terrain_options": config["env"].get("terrain_options", {}),
        "command": float(commands[0]) if np.all(commands == commands[0]) and np.isfinite(commands[0]) else (
            commands.tolist() if np.any(np.isfinite(commands)) else None),
        "return_mean": mean("return"),
        "return_std": float(np.std([e["return"] for e in episodes])),
        "episode_length_mean": mean("length"),
        "forward_speed_mean": float(np.mean(speeds)),
        "forward_speed_std": float(np.std(speeds)),
        "distance_mean": mean("distance_m"),
        "falls": int(sum(e["fell"] for e in episodes)),
        "success_rate": float(np.mean([e["success"] for e in episodes])),
        "cost_of_transport_mean": mean("cost_of_transport"),
        "lateral_drift_ratio_mean": mean("lateral_drift_ratio"),
        "yaw_drift_rad_mean": mean("yaw_drift_rad"),
        "duty_factor_mean": _column_means([e["duty_factor"] for e in episodes]),
        "stance_duration_mean_s": mean("stance_duration_mean_s"),
        "swing_duration_mean_s": mean("swing_duration_mean_s"),
        "touchdown_phase_offsets_mean": _column_means([e["touchdown_phase_offsets"] for e in episodes]),
        "zmp_margin_mean_m": mean("zmp_margin_mean_m"),
        "com_margin_mean_m": mean("com_margin_mean_m"),
        "per_episode": episodes,
    }
    if np.all(np.isfinite(commands)):
        summary["tracking_error_mean_m_s"] = float(np.mean(np.abs(speeds - commands)))
        summary["tracking_error_max_m_s"] = float(np.max(np.abs(speeds - commands)))
    return summary


def _column_means(rows) -> list:
    """Per-leg means over episodes, ignoring NaN (None where a leg has no value at all)."""
    arr = np.array(rows, dtype=float)
    return [float(np.mean(col[np.isfinite(col)])) if np.any(np.isfinite(col)) else None for col in arr.T]


def _jsonable(value):
    if isinstance(value, (np.floating, np.integer)):
        return value.item()
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.bool_):
        return bool(value)
    raise TypeError(f"not JSON serialisable: {type(value)}")


if __name__ == "__main__":
    sys.exit(main())
