"""The CPG planner's inputs beside the action, as an ordered list of small named terms.

Each control step the env hands a :class:`PlanInputs` (the action that takes effect now) to its
action terms in order; each term fills in what it owns (a per-leg step factor, step-direction
offsets, stride shifts, swing lifts) and the planner
(:meth:`env.actions.ActionMapper.targets`) turns the result into targets. A term is built from
its options of :class:`env.actions.ActionConfig` (:func:`action_terms`), owns its checks (a CPG
option in PD mode is refused by :func:`env.actions.check_mode_options`), and resets with the episode. The order is the
one the env always used, so an episode replays bit for bit:

| term | option | what it sets |
|---|---|---|
| ``heading_assist`` | ``heading_assist_gain_per_rad`` | step factor steering back to the course line y = 0 |
| ``steering_prior`` | ``cpg_steering_prior`` | step directions and factors of the planar command |
| ``footholds`` | ``foothold_margin_m`` | stride shifts that keep touchdowns off edges and out of gaps |
| ``placement_feedback`` | ``cpg_velocity_feedback_s`` | x and y shifts from the velocity error |
| ``terrain_swing`` | ``swing_terrain_lift_max_m`` | swing lift over the ground ahead (ray casts) |

The heading assist, foothold adaptation and terrain swing read the true geometry (the course
line, its edges, ray casts): they are helpers
no robot has, and a policy meant for a robot trains without them.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cpg.heading import HeadingCorrection
from env.actions import ActionConfig, MotorControlMode
from env.footholds import FootholdGuard
from env.swing import TerrainSwingLift
from env.terrain import TileTerrainInstance


@dataclass
class PlanInputs:
    """What the CPG planner takes this control step: the action and what the terms add (None: nothing)."""

    action: np.ndarray
    step_factor: np.ndarray | None = None
    direction_offset_rad: np.ndarray | None = None
    x_shift_m: np.ndarray | None = None
    y_shift_m: np.ndarray | None = None
    lift_m: np.ndarray | None = None

    def add_lift(self, lift_m: np.ndarray) -> None:
        self.lift_m = lift_m if self.lift_m is None else self.lift_m + lift_m


class ActionTerm:
    """One named step of the planner's inputs; ``apply`` reads the env, writes ``plan``."""

    name = ""
    reads_true_geometry = False

    def reset(self) -> None:
        """A new episode (terms with memory forget it)."""

    def on_world(self, instance) -> None:
        """A new terrain was built (terms that precompute from it do so here)."""

    def apply(self, env, plan: PlanInputs) -> None:
        raise NotImplementedError


class HeadingAssist(ActionTerm):
    name, reads_true_geometry = "heading_assist", True

    def __init__(self, gain_per_rad: float):
        self.correction = HeadingCorrection(enabled=True, yaw_gain_per_rad=gain_per_rad)

    def apply(self, env, plan: PlanInputs) -> None:
        s = env.state
        plan.step_factor = self.correction.step_scale(s.base_position[1], s.base_rpy[2])


class SteeringPrior(ActionTerm):
    name = "steering_prior"

    def apply(self, env, plan: PlanInputs) -> None:
        psi, ratio = env.action_mapper.command_steering(env.command_now())
        plan.direction_offset_rad = psi
        plan.step_factor = ratio if plan.step_factor is None else plan.step_factor * ratio


class Footholds(ActionTerm):
    """On a course: touchdowns kept off its keep-out intervals along x. On a tile world: each foot's
    touchdown kept off the edges and pits along the trunk's heading through that foot."""

    name, reads_true_geometry = "footholds", True

    def __init__(self, margin_m: float, max_shift_m: float, min_step_m: float):
        self.margin_m = margin_m
        self.guard = FootholdGuard(max_shift_m, min_step_m)
        self.keep_out = np.zeros((0, 2))
        self.tiles = False

    def reset(self) -> None:
        self.guard.reset()

    def on_world(self, instance) -> None:
        self.tiles = isinstance(instance, TileTerrainInstance)
        self.keep_out = np.zeros((0, 2)) if self.tiles else instance.keep_out_x(self.margin_m)

    def apply(self, env, plan: PlanInputs) -> None:
        theta, yaw = env.cpg_network.theta, env.state.base_rpy[2]
        if not self.tiles:
            predicted = env.predicted_touchdown_x(plan.action, plan.step_factor, plan.direction_offset_rad)
            world = self.guard.update(theta, predicted, self.keep_out, env.feet_world()[:, 0])
            plan.x_shift_m = world / max(np.cos(yaw), 0.5)
            return
        feet = env.feet_world()[:, :2]
        heading = np.array([np.cos(yaw), np.sin(yaw)])
        predicted = env.predicted_touchdown_xy(plan.action, plan.step_factor, plan.direction_offset_rad)
        ahead = (predicted - feet) @ heading  # each touchdown along the heading from its foot
        instance, world = env.terrain.instance, env.terrain.world
        keep_out = [instance.keep_out_along(world, foot, yaw, self.margin_m) for foot in feet]
        plan.x_shift_m = self.guard.update(theta, ahead, keep_out, np.zeros(4))


class PlacementFeedback(ActionTerm):
    name = "placement_feedback"

    def apply(self, env, plan: PlanInputs) -> None:
        s = env.state
        feedback = env.action_mapper.placement_shift(s.base_linear_velocity_body[:2], s.base_angular_velocity_body[2],
                                                     env.command_now())
        plan.x_shift_m = feedback[:, 0] if plan.x_shift_m is None else plan.x_shift_m + feedback[:, 0]
        plan.y_shift_m = feedback[:, 1]


class TerrainSwing(ActionTerm):
    name, reads_true_geometry = "terrain_swing", True

    def __init__(self, max_lift_m: float):
        self.lift = TerrainSwingLift(max_lift_m)

    def reset(self) -> None:
        self.lift.reset()

    def apply(self, env, plan: PlanInputs) -> None:
        plan.add_lift(self.lift.update(env.cpg_network.theta, env.ground_rise_m))


def action_terms(mode: MotorControlMode, config: ActionConfig, planar: bool) -> list[ActionTerm]:
    """The terms ``config`` switches on, in the planner's order (none outside CPG mode, whose options
    :func:`env.actions.check_mode_options` refuses there); a planar-command term without a planar
    command is refused with one line."""
    if mode is not MotorControlMode.CPG:
        return []
    planar_hint = "a planar velocity command (task_options command_vx_m_s / command_vy_m_s / command_yaw_rad_s)"
    terms: list[ActionTerm] = []

    def need(condition: bool, message: str) -> None:
        if not condition:
            raise ValueError(message)

    if config.heading_assist_gain_per_rad > 0:
        terms.append(HeadingAssist(config.heading_assist_gain_per_rad))
    if config.cpg_steering_prior:
        need(planar, f"the steering prior (cpg_steering_prior) needs {planar_hint}")
        terms.append(SteeringPrior())
    if config.foothold_margin_m > 0:
        terms.append(Footholds(config.foothold_margin_m, config.foothold_max_shift_m, config.foothold_min_step_m))
    if config.cpg_velocity_feedback_s > 0:
        need(planar, f"foot-placement feedback (cpg_velocity_feedback_s > 0) needs {planar_hint}")
        terms.append(PlacementFeedback())
    if config.swing_terrain_lift_max_m > 0:
        terms.append(TerrainSwing(config.swing_terrain_lift_max_m))
    return terms
