"""A run folder's policy as one ONNX graph plus the description a controller outside this repo needs.

The graph takes raw observations (float32, ``[batch, n_obs]``) and returns the deterministic
action (``[batch, n_act]``): VecNormalize's ``clip((obs − mean) / sqrt(var + eps), ±clip_obs)``
folded in, then the actor (PPO: the Gaussian mean; SAC/TQC/CrossQ: tanh of the squashed
Gaussian's mean, rescaled to the action bounds), then a clip to the action bounds — what
``model.predict(normalize(obs), deterministic=True)`` returns. ``policy.json`` writes down the
observation groups (slices, bounds), every action channel with its physical meaning and range,
the control rate, PD gains, torque limit, joint order and, in CPG mode, the oscillator
parameters: what the env does with an action between the policy and the motors.
"""

from __future__ import annotations

import hashlib
import json
import warnings
from dataclasses import asdict
from pathlib import Path

import numpy as np
import torch

from env import a1
from env.actions import NOMINAL_FEET_M, MotorControlMode
from env.symmetry import env_mirrors
from evaluation.actor import actor_module
from evaluation.replay import LoadedPolicy
from utils.config import env_kwargs, make_env_fn

FORMAT = "quadruped-cpg-rl policy export 1"
OPSET = 17


def deployed_module(model, vecnorm):
    """The torch module the ONNX graph is traced from (see the module docstring)."""
    actor, squashed = actor_module(model)
    low = torch.as_tensor(model.action_space.low, dtype=torch.float32)
    high = torch.as_tensor(model.action_space.high, dtype=torch.float32)
    rms = vecnorm.obs_rms
    norm = bool(vecnorm.norm_obs)
    mean = torch.as_tensor(rms.mean if norm else np.zeros_like(rms.mean), dtype=torch.float32)
    scale = torch.as_tensor(1.0 / np.sqrt(rms.var + vecnorm.epsilon) if norm else np.ones_like(rms.var),
                            dtype=torch.float32)
    clip = float(vecnorm.clip_obs) if norm else float("inf")

    class Deployed(torch.nn.Module):
        def __init__(self):
            super().__init__()
            self.actor = actor
            self.register_buffer("mean", mean)
            self.register_buffer("scale", scale)
            self.register_buffer("low", low)
            self.register_buffer("high", high)
            self.clip = clip
            self.squashed = squashed

        def forward(self, observation):
            x = (observation - self.mean) * self.scale
            if self.clip != float("inf"):
                x = torch.clamp(x, -self.clip, self.clip)
            a = self.actor(x)
            if self.squashed:
                a = self.low + 0.5 * (a + 1.0) * (self.high - self.low)
            return torch.maximum(torch.minimum(a, self.high), self.low)

    module = Deployed()
    module.eval()
    return module


def action_channels(env) -> list[dict]:
    """One row per action entry: index, leg or joint, the quantity it sets, its unit, the
    physical value at a = −1 and a = +1 (linear in between) and how the env uses it."""
    base = env.unwrapped
    mode, cfg = base.config.motor_control_mode, base.config.action
    rows = []
    if mode is MotorControlMode.PD:
        for j, name in enumerate(a1.JOINT_NAMES):
            r = cfg.joint_range_rad[j % 3]
            q0 = float(a1.NOMINAL_Q_RAD[j])
            rows.append({"index": j, "name": f"{name}_target", "unit": "rad", "at_minus_1": q0 - r, "at_plus_1": q0 + r,
                         "use": "joint PD target, clipped to the joint limits"})
        return rows
    if mode is MotorControlMode.CARTESIAN_PD:
        for leg, leg_name in enumerate(a1.LEG_NAMES):
            for axis, axis_name in enumerate("xyz"):
                p0, box = float(NOMINAL_FEET_M[leg, axis]), cfg.foot_box_m[axis]
                rows.append({"index": 3 * leg + axis, "name": f"{leg_name}_foot_{axis_name}", "unit": "m",
                             "at_minus_1": p0 - box, "at_plus_1": p0 + box,
                             "use": "foot target in the leg frame: Cartesian PD on it plus joint PD on its IK"})
        return rows
    ranges = {"mu": (cfg.mu_range, "", "oscillator target amplitude squared (r -> sqrt(mu))"),
              "omega": (cfg.omega_range_rad_s, "rad/s", "oscillator phase speed, swing and stance"),
              "stride_scale": ((0.0, 2.0), "", "scale on the gait's stride length d_step"),
              "foot_x_offset": ((-cfg.cpg_foot_x_offset_m, cfg.cpg_foot_x_offset_m), "m", "stride centre shift along x"),
              "clearance": (cfg.cpg_clearance_range_m, "m", "swing foot clearance g_c"),
              "foot_z_offset": ((-cfg.cpg_foot_z_offset_m, cfg.cpg_foot_z_offset_m), "m",
                                "whole foot path shift up (+) / down (-)"),
              "frequency": ((1.0 - cfg.cpg_frequency_scale_max, 1.0 + cfg.cpg_frequency_scale_max), "",
                            "scale on the gait's swing and stance frequencies"),
              "step_direction": ((-cfg.cpg_steering_max_rad, cfg.cpg_steering_max_rad), "rad",
                                 "step direction psi of the stride about the vertical (0 = straight ahead)" + (
                                     ", added to the steering prior's psi_c of the command (cpg/steering.py)"
                                     if cfg.cpg_steering_prior else ""))}
    for g, channel in enumerate(cfg.cpg_channels()):
        (lo, hi), unit, use = ranges[channel]
        for leg, leg_name in enumerate(a1.LEG_NAMES):
            rows.append({"index": 4 * g + leg, "name": f"{leg_name}_{channel}", "unit": unit, "at_minus_1": float(lo),
                         "at_plus_1": float(hi), "use": use})
    return rows


def describe(run: Path, config: dict, model, vecnorm, env) -> dict:
    """The ``policy.json`` of an export (see the module docstring)."""
    base = env.unwrapped
    c = base.config
    layout = base.observation_layout
    low, high = env.observation_space.low, env.observation_space.high
    groups = [{"name": name, "start": s.start, "stop": s.stop, "low": low[s].tolist(), "high": high[s].tolist()}
              for name, s in sorted(layout.items(), key=lambda kv: kv[1].start)]
    robot = c.robot
    control = {
        "control_dt_s": c.control_dt, "physics_dt_s": robot.time_step_s, "action_repeat": c.action_repeat,
        "joint_order": list(a1.JOINT_NAMES), "nominal_joint_position_rad": a1.NOMINAL_Q_RAD.tolist(),
        "joint_lower_rad": np.tile(a1.JOINT_LOWER_RAD, 4).tolist(), "joint_upper_rad": np.tile(a1.JOINT_UPPER_RAD, 4).tolist(),
        "joint_pd": {"kp_nm_per_rad": robot.joint_gains.kp_nm_per_rad, "kd_nm_s_per_rad": robot.joint_gains.kd_nm_s_per_rad},
        "torque_limit_nm": robot.torque_limit_nm,
        "cartesian_pd": asdict(robot.cartesian_gains) if (
            c.motor_control_mode is MotorControlMode.CARTESIAN_PD or c.action.cpg_cartesian_pd) else None,
    }
    out = {
        "format": FORMAT,
        "source": {"run": str(run), "algo": config["algo"],
                   "model_sha256": hashlib.sha256((Path(run) / "model.zip").read_bytes()).hexdigest()
                   if (Path(run) / "model.zip").is_file() else None},
        "onnx": {"file": "policy.onnx", "input": "observation", "output": "action", "opset": OPSET,
                 "dtype": "float32", "normalisation_folded": True, "deterministic": True},
        "observation": {"size": int(env.observation_space.shape[0]), "groups": groups,
                        "normalisation": {"mean": vecnorm.obs_rms.mean.tolist(), "var": vecnorm.obs_rms.var.tolist(),
                                          "epsilon": float(vecnorm.epsilon), "clip": float(vecnorm.clip_obs),
                                          "enabled": bool(vecnorm.norm_obs)}},
        "action": {"size": int(env.action_space.shape[0]), "mode": c.motor_control_mode.value,
                   "low": env.action_space.low.tolist(), "high": env.action_space.high.tolist(),
                   "channels": action_channels(env)},
        "control": control,
        "task": {"name": c.task.name},
        "env": env_kwargs(config),
    }
    if c.mirror_right_commands:  # the graph acts in the mirror world of right-turning commands, as in the env
        m_obs, m_act = env_mirrors(base)
        out["mirror_right_commands"] = {
            "rule": "when the command turns right (yaw rate < 0, or yaw rate = 0 and vy < 0), feed the graph "
                    "observation[observation_index] * observation_sign and send action[action_index] * action_sign",
            "observation_index": m_obs.index.tolist(), "observation_sign": m_obs.sign.tolist(),
            "action_index": m_act.index.tolist(), "action_sign": m_act.sign.tolist()}
    if c.motor_control_mode is MotorControlMode.CPG:
        # What the env does to the CPG's targets beside the policy's action: a deployment has to do it too.
        env_side = {name: getattr(c.action, name) for name in ENV_SIDE_CPG_FEATURES if getattr(c.action, name)}
        out["cpg"] = {**asdict(c.action.cpg), "cpg_action": c.action.cpg_action,
                      "initial_phase_noise_rad": c.action.initial_phase_noise_rad, "env_side": env_side}
    return out


ENV_SIDE_CPG_FEATURES = ("heading_assist_gain_per_rad", "foothold_margin_m", "swing_terrain_lift_max_m",
                         "cpg_cadence_stride_exponent")
"""ActionConfig fields (0: off) of env-side CPG features with no action channel (docs/environment.md)."""


def export(run: Path, out: Path, policy=None) -> dict:
    """Write ``policy.onnx``, ``policy.json`` and ``policy.pt`` (TorchScript) of a run folder into
    ``out``; returns the description."""

    policy = policy or LoadedPolicy(run)
    config = policy.config
    model, vecnorm = policy.model, policy.vecnorm
    env = make_env_fn(config, 0, 0, None)()
    try:
        policy.check_spaces(env)
        description = describe(policy.run, config, model, vecnorm, env)
    finally:
        env.close()
    module = deployed_module(model, vecnorm)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    example = torch.zeros(1, model.observation_space.shape[0])

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the TorchScript-based exporter's deprecation notice
        torch.onnx.export(module, (example,), str(out / "policy.onnx"), input_names=["observation"],
                          output_names=["action"], dynamic_axes={"observation": {0: "batch"}, "action": {0: "batch"}},
                          opset_version=OPSET, dynamo=False)
        torch.jit.trace(module, example).save(str(out / "policy.pt"))
    (out / "policy.json").write_text(json.dumps(description, indent=2, default=float))
    return description
