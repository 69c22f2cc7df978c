"""Left-right mirror symmetry of observations and actions, as signed permutations. Pure numpy.

The A1 is symmetric about its sagittal (x-z) plane, and so are its gaits, its rewards and
(about the course's centre line) its terrains: reflect a state in that plane, act with the
reflected action, and the robot moves as the reflection of the original. A policy should do
the same, and a policy trained by RL need not: ours learned to turn left while walking but
over-turns to the right, with a symmetric gait under it (``docs/steering.md``). The symmetry
loss of :mod:`training.auxiliary_ppo` (Yu, Turk & Liu, "Learning Symmetric and Low-Energy
Locomotion", SIGGRAPH 2018; Mittal et al., ICRA 2024, for legged robots) asks π(M_o s) = M_a π(s).

The reflection swaps every right leg with its left twin (FR <-> FL, RR <-> RL) and negates
what points sideways or turns about x or z:

- joints (per leg hip abduction, thigh, knee): the abduction angle and velocity change sign;
- base roll and yaw, lateral velocity, roll and yaw rates, the commanded vy and yaw rate change sign;
- CPG states, contacts and per-foot edge distances only swap legs;
- CPG actions swap legs; the step direction ψ changes sign (the stride runs along (cos ψ, sin ψ));
  joint PD actions mirror as joints, Cartesian PD actions negate the foot's y;
- the heightmap samples at (x, y) and (x, −y) trade places (the grid must be symmetric in y);
  the height samples around each foot swap legs and trade (x, y) for (x, −y) within the pattern.

The oscillators' phase table must map onto itself under the swap up to a common phase shift
(trot, walk, pace, bound and pronk do; the transverse gallop, whose leads change side, does not).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cpg.gaits import gait_phases

MIRROR_LEG = np.array([1, 0, 3, 2])
"""The index of each leg's mirror twin in the order FR, FL, RR, RL."""

JOINT_SIGNS = np.array([-1.0, 1.0, 1.0])
"""Per leg (hip abduction, thigh, knee): the sign of a joint angle in the mirror image."""


def gait_is_symmetric(gait: str) -> bool:
    """Whether a gait's phase table, legs swapped, is the table shifted by one common phase."""
    phases = gait_phases(gait)
    shift = np.mod(phases[MIRROR_LEG] - phases, 1.0)
    return bool(np.all(np.abs(np.angle(np.exp(2j * np.pi * (shift - shift[0])))) < 1e-9))


@dataclass(frozen=True)
class SignedPermutation:
    """The linear map x -> sign * x[index] (entry i of the image is sign[i] times entry index[i])."""

    index: np.ndarray
    sign: np.ndarray

    def __post_init__(self) -> None:
        index, sign = np.asarray(self.index, dtype=int), np.asarray(self.sign, dtype=float)
        if index.shape != sign.shape or index.ndim != 1 or sorted(index.tolist()) != list(range(index.size)):
            raise ValueError("a signed permutation needs an index permutation and one sign per entry")
        object.__setattr__(self, "index", index)
        object.__setattr__(self, "sign", sign)

    @property
    def size(self) -> int:
        return int(self.index.size)

    def __call__(self, x: np.ndarray) -> np.ndarray:
        """The image of ``x`` (..., size)."""
        return np.asarray(x)[..., self.index] * self.sign

    def matrix(self) -> np.ndarray:
        """The (size, size) matrix M with M @ x = self(x)."""
        m = np.zeros((self.size, self.size))
        m[np.arange(self.size), self.index] = self.sign
        return m

    @classmethod
    def concatenate(cls, parts: list["SignedPermutation"]) -> "SignedPermutation":
        """One map acting on the concatenation of its parts' blocks, each in place."""
        offsets = np.cumsum([0] + [p.size for p in parts])[:-1]
        return cls(np.concatenate([p.index + o for p, o in zip(parts, offsets)]),
                   np.concatenate([p.sign for p in parts]))


def _identity(signs) -> SignedPermutation:
    signs = np.asarray(signs, dtype=float)
    return SignedPermutation(np.arange(signs.size), signs)


def per_leg(entry_signs=(1.0,)) -> SignedPermutation:
    """A leg-major block (4 legs x k entries, e.g. joints): legs swap, entry j times ``entry_signs[j]``."""
    signs = np.asarray(entry_signs, dtype=float)
    k = signs.size
    index = (MIRROR_LEG[:, None] * k + np.arange(k)[None, :]).ravel()
    return SignedPermutation(index, np.tile(signs, 4))


def per_channel(channel_signs) -> SignedPermutation:
    """A channel-major block (k groups of 4 legs, e.g. CPG actions): legs swap within each group,
    group j times ``channel_signs[j]``."""
    signs = np.asarray(channel_signs, dtype=float)
    index = (np.arange(signs.size)[:, None] * 4 + MIRROR_LEG[None, :]).ravel()
    return SignedPermutation(index, np.repeat(signs, 4))


CPG_CHANNEL_SIGNS = {"mu": 1.0, "omega": 1.0, "stride_scale": 1.0, "foot_x_offset": 1.0, "clearance": 1.0,
                     "foot_z_offset": 1.0, "step_direction": -1.0, "frequency": 1.0}


def action_mirror(mode: str, cpg_channels: tuple[str, ...] = (), gait: str = "trot") -> SignedPermutation:
    """The mirror of an action for a motor control mode (``PD``, ``CARTESIAN_PD``, ``CPG``) and,
    in CPG mode, its channel names (:meth:`env.actions.ActionConfig.cpg_channels`) and gait."""
    mode = str(getattr(mode, "value", mode)).upper()
    if mode == "PD":
        return per_leg(JOINT_SIGNS)
    if mode == "CARTESIAN_PD":
        return per_leg((1.0, -1.0, 1.0))
    if mode != "CPG":
        raise ValueError(f"unknown motor control mode {mode!r} for the mirror map")
    if not gait_is_symmetric(gait):
        raise ValueError(f"the {gait!r} gait's phase table is not left-right symmetric: no mirror map")
    unknown = [c for c in cpg_channels if c not in CPG_CHANNEL_SIGNS]
    if unknown or not cpg_channels:
        raise ValueError(f"no mirror rule for CPG action channels {unknown or list(cpg_channels)}")
    return per_channel([CPG_CHANNEL_SIGNS[c] for c in cpg_channels])


def heightmap_mirror(grid_points: np.ndarray, tol_m: float = 1e-9) -> SignedPermutation:
    """The heightmap sample at (x, y) takes the value sampled at (x, −y); the grid must hold both."""
    points = np.asarray(grid_points, dtype=float).reshape(-1, 2)
    mirrored = points * np.array([1.0, -1.0])
    d = np.abs(mirrored[:, None, :] - points[None, :, :]).max(axis=-1)
    index = d.argmin(axis=1)
    if np.any(d[np.arange(len(points)), index] > tol_m):
        raise ValueError("the heightmap grid is not symmetric in y (grid_y_m): it has no mirror image")
    return SignedPermutation(index, np.ones(len(points)))


def foot_heights_mirror(pattern: np.ndarray) -> SignedPermutation:
    """The samples around each foot (leg-major, ``pattern`` (P, 2) per foot): legs swap, and
    within the pattern the sample at (x, y) takes the one at (x, −y)."""
    within = heightmap_mirror(pattern).index
    size = len(within)
    index = np.concatenate([MIRROR_LEG[leg] * size + within for leg in range(4)])
    return SignedPermutation(index, np.ones(4 * size))


def observation_mirror(slices: dict[str, slice], action: SignedPermutation,
                       grid_points: np.ndarray | None = None, foot_pattern: np.ndarray | None = None,
                       landing_pattern: np.ndarray | None = None) -> SignedPermutation:
    """The mirror of an observation laid out as ``slices`` (group name -> slice, in order, as
    ``env.observation_layout``), with ``action`` the action mirror (for ``previous_action``)."""
    rules = {
        "joint_position": per_leg(JOINT_SIGNS),
        "joint_velocity": per_leg(JOINT_SIGNS),
        "base_rpy": _identity((-1.0, 1.0, -1.0)),
        "base_linear_velocity": _identity((1.0, -1.0, 1.0)),
        "base_angular_velocity": _identity((-1.0, 1.0, -1.0)),
        "foot_contact": per_leg(),
        "previous_action": action,
        "cpg_r": per_leg(),
        "cpg_theta": per_leg(),
        "cpg_dr": per_leg(),
        "cpg_dtheta": per_leg(),
        "foot_edges": per_channel((1.0, 1.0)),
        "landing_edges": per_channel((1.0, 1.0)),
    }
    parts, end = [], 0
    for name, s in slices.items():
        if s.start != end:
            raise ValueError("observation slices must be contiguous and in order")
        size = s.stop - s.start
        if name == "command":
            rule = _identity((1.0,) if size == 1 else (1.0, -1.0, -1.0))
        elif name == "heightmap":
            if grid_points is None:
                raise ValueError("the heightmap's mirror needs its grid points")
            rule = heightmap_mirror(grid_points)
        elif name == "foot_heights":
            if foot_pattern is None:
                raise ValueError("the foot heights' mirror needs their sample pattern")
            rule = foot_heights_mirror(foot_pattern)
        elif name == "landing_heights":
            if landing_pattern is None:
                raise ValueError("the landing heights' mirror needs their sample pattern")
            rule = foot_heights_mirror(landing_pattern)
        elif name in rules:
            rule = rules[name]
        else:
            raise ValueError(f"no mirror rule for observation group {name!r}")
        if rule.size != size:
            raise ValueError(f"observation group {name!r} has {size} entries, its mirror rule {rule.size}")
        parts.append(rule)
        end = s.stop
    return SignedPermutation.concatenate(parts)


def turns_right(command) -> bool:
    """Whether a planar command (vx, vy, ω) is on the right half of the command space: ω < 0,
    or ω = 0 and vy < 0 (the env's ``mirror_right_commands`` mirrors those)."""
    _, vy, wz = (float(v) for v in command)
    return wz < 0 or (wz == 0 and vy < 0)


def env_mirrors(env) -> tuple[SignedPermutation, SignedPermutation]:
    """(observation mirror, action mirror) of a :class:`env.quadruped_gym_env.QuadrupedGymEnv`."""
    env = env.unwrapped
    cfg = env.config
    mode = cfg.motor_control_mode
    channels = cfg.action.cpg_channels() if str(mode.value) == "CPG" else ()
    action = action_mirror(mode.value, channels, cfg.action.cpg.gait)
    return observation_mirror(env.observation_layout, action, cfg.observation.grid_points,
                              cfg.observation.foot_pattern, cfg.observation.landing_pattern), action
