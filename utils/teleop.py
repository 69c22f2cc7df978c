"""Driving a planar-command policy live (``load_sb3.py RUN --gui --teleop``).

:class:`KeyboardTeleop` turns key events into the command (vx, vy, ω_z): each press of
↑/W or ↓/S changes vx by ``vx_step_m_s``, ←/A or →/D vy by ``vy_step_m_s`` (left is +),
Q or E the yaw rate by ``yaw_step_rad_s`` (Q turns left, +), and space or X stops
(command 0); the command stays within the policy's training ranges. The mapping is pure:
it takes PyBullet's ``getKeyboardEvents()`` dict (key code → state flags), so tests feed
scripted events. :class:`GamepadTeleop` reads a gamepad's sticks through ``pygame`` when
that optional extra is installed. :class:`TeleopDriver` is the per-step hook that polls
the input, sets the env's command and writes the command and the measured velocity on
screen.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pybullet as pb

KEY_TRIGGERED = pb.KEY_WAS_TRIGGERED

#: key code → (axis, direction); axis 0 vx, 1 vy, 2 yaw rate.
KEYMAP = {
    pb.B3G_UP_ARROW: (0, 1), ord("w"): (0, 1),
    pb.B3G_DOWN_ARROW: (0, -1), ord("s"): (0, -1),
    pb.B3G_LEFT_ARROW: (1, 1), ord("a"): (1, 1),
    pb.B3G_RIGHT_ARROW: (1, -1), ord("d"): (1, -1),
    ord("q"): (2, 1), ord("e"): (2, -1),
}
STOP_KEYS = (ord(" "), ord("x"))


@dataclass
class KeyboardTeleop:
    """The live command from key presses (see the module docstring); ``ranges`` (3, 2) bound it."""

    ranges: np.ndarray
    vx_step_m_s: float = 0.1
    vy_step_m_s: float = 0.1
    yaw_step_rad_s: float = 0.2

    def __post_init__(self) -> None:
        self.ranges = np.asarray(self.ranges, dtype=float).reshape(3, 2)
        self.command = np.clip(np.zeros(3), self.ranges[:, 0], self.ranges[:, 1])

    def update(self, events: dict) -> np.ndarray:
        """Apply one poll's events (key code → flags); return the command."""
        steps = np.array([self.vx_step_m_s, self.vy_step_m_s, self.yaw_step_rad_s])
        for key, flags in events.items():
            if not flags & KEY_TRIGGERED:
                continue
            if key in STOP_KEYS:
                self.command = np.clip(np.zeros(3), self.ranges[:, 0], self.ranges[:, 1])
            elif key in KEYMAP:
                axis, sign = KEYMAP[key]
                self.command[axis] = np.clip(round(self.command[axis] + sign * steps[axis], 6),
                                             self.ranges[axis, 0], self.ranges[axis, 1])
        return self.command.copy()

    def poll(self, client: int) -> np.ndarray:
        return self.update(pb.getKeyboardEvents(physicsClientId=client))


class GamepadTeleop:
    """The command from a gamepad's sticks (left stick: vx up/down, vy left/right; right stick
    x: yaw rate), scaled onto ``ranges``; needs ``pygame`` (optional extra) and a gamepad."""

    def __init__(self, ranges: np.ndarray, dead_zone: float = 0.1):
        try:
            import pygame
        except ImportError:
            raise RuntimeError("a gamepad needs pygame: pip install 'quadruped-cpg-rl[teleop]'") from None
        pygame.init()
        pygame.joystick.init()
        if pygame.joystick.get_count() == 0:
            raise RuntimeError("no gamepad found (pygame sees none); the keyboard still works without --gamepad")
        self._pygame = pygame
        self._stick = pygame.joystick.Joystick(0)
        self.ranges = np.asarray(ranges, dtype=float).reshape(3, 2)
        self.dead_zone = dead_zone

    def poll(self, client: int) -> np.ndarray:
        self._pygame.event.pump()
        s = self._stick
        axes = (-s.get_axis(1), -s.get_axis(0), -s.get_axis(3 if s.get_numaxes() > 3 else 2))
        return stick_command(axes, self.ranges, self.dead_zone)


def stick_command(axes, ranges: np.ndarray, dead_zone: float = 0.1) -> np.ndarray:
    """Stick deflections in [−1, 1] (+ = forward, left, turn left) → the command: a full
    deflection reaches the range's end on that side, deflections within ``dead_zone`` are 0."""
    axes = np.asarray(axes, dtype=float)
    axes = np.where(np.abs(axes) < dead_zone, 0.0, np.clip(axes, -1.0, 1.0))
    ranges = np.asarray(ranges, dtype=float).reshape(3, 2)
    return np.where(axes >= 0, axes * np.maximum(ranges[:, 1], 0.0), -axes * np.minimum(ranges[:, 0], 0.0))


class TeleopDriver:
    """``step_callback`` for :func:`evaluation.rollouts.policy_episode`: polls ``source`` (a
    :class:`KeyboardTeleop` or :class:`GamepadTeleop`) at most every ``poll_s``, sets the
    env's command, shows it and the measured body velocity as on-screen text, and keeps a
    log of (t, command) changes."""

    def __init__(self, source, poll_s: float = 0.05, text: bool = True):
        self.source, self.poll_s, self.text = source, poll_s, text
        self._next = 0.0
        self._text_id = -1
        self.changes: list[tuple[float, list[float]]] = []

    def __call__(self, env, t: float) -> None:
        base = env.unwrapped
        if t + 1e-9 < self._next:
            return
        self._next = t + self.poll_s
        command = self.source.poll(base.client_id)
        if not np.array_equal(command, base.command):
            base.set_command(command)
            self.changes.append((float(t), [float(c) for c in command]))
        if self.text:
            self._show(base, command)

    def _show(self, base, command: np.ndarray) -> None:
        s = base.state
        measured = (s.base_linear_velocity_body[0], s.base_linear_velocity_body[1], s.base_angular_velocity_body[2])
        label = (f"command vx {command[0]:+.2f} vy {command[1]:+.2f} m/s, yaw {command[2]:+.2f} rad/s | "
                 f"measured vx {measured[0]:+.2f} vy {measured[1]:+.2f}, yaw {measured[2]:+.2f}")
        position = [float(s.base_position[0]), float(s.base_position[1]), float(s.base_position[2]) + 0.35]
        self._text_id = pb.addUserDebugText(label, position, textColorRGB=[0.1, 0.1, 0.1], textSize=1.2,
                                            replaceItemUniqueId=self._text_id, physicsClientId=base.client_id)
