"""Coupled Hopf oscillators (one per leg) and their map to foot positions, pure numpy.

Polar model (course slides)::

    ṙ_i = α (μ − r_i²) r_i
    θ̇_i = ω_i + Σ_j r_j w_ij sin(θ_j − θ_i − φ_ij)

with ω_i = ω_swing while sin θ_i > 0 (swing) and ω_stance otherwise. The amplitude
has a closed-form solution (r² follows a logistic curve), used for exact steps of
any length; the phase is integrated with explicit Euler.

Cartesian model (seed note 001)::

    ż_i = α (μ − r_i²) z_i + ω_i J z_i + Σ_j w_ij (R(−φ_ij) z_j − z_i),  z_i = (x_i, y_i)

J rotates by +90°. The rotation R(−φ_ij) generalises the note's ±1 weights (which only
express in-phase and anti-phase pairs) to any phase offset, and the −z_i term makes
the coupling vanish once locked, so both models keep the limit-cycle radius √μ and
have the same phase dynamics near it.

Foot targets in the leg frame::

    x = −d_step r cos θ + x_offset,   y = ±(0.0838 m + y_offset),
    z = −h + g_c sin θ if sin θ > 0 else −h + g_p sin θ
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from cpg.gaits import coupling_phase_matrix, gait_phases

HIP_TO_THIGH_M = 0.0838
SIDE_SIGN = np.array([-1.0, 1.0, -1.0, 1.0])
MODELS = ("polar", "cartesian")


@dataclass(frozen=True)
class CPGParams:
    """Oscillator and foot-trajectory parameters.

    gait: phase table name (see :data:`cpg.gaits.GAIT_PHASES`).
    mu: target squared amplitude; r converges to √μ (dimensionless).
    alpha: amplitude convergence rate (1/s).
    omega_swing_rad_s / omega_stance_rad_s: phase speed during swing / stance (rad/s);
        swing lasts π/ω_swing s, stance π/ω_stance s, commanded duty factor
        ω_swing / (ω_swing + ω_stance).
    coupling_strength: w_ij for i ≠ j (1/s per unit amplitude).
    d_step_m: half stride length at r = 1 (m).
    h_m: nominal foot depth below the hip (m).
    g_c_m: swing foot clearance (m); g_p_m: stance penetration depth (m).
    x_offset_m: forward shift of the stride centre (m).
    y_offset_m: extra outward foot placement (m).
    dt_s: integration step (s).
    model: "polar" or "cartesian".
    """

    gait: str = "trot"
    mu: float = 1.0
    alpha: float = 50.0
    omega_swing_rad_s: float = 8.0 * 2 * np.pi
    omega_stance_rad_s: float = 2.0 * 2 * np.pi
    coupling_strength: float = 1.0
    d_step_m: float = 0.05
    h_m: float = 0.25
    g_c_m: float = 0.07
    g_p_m: float = 0.01
    x_offset_m: float = 0.0
    y_offset_m: float = 0.0
    dt_s: float = 0.001
    model: str = "polar"

    def __post_init__(self) -> None:
        gait_phases(self.gait)
        if self.model not in MODELS:
            raise ValueError(f"unknown CPG model {self.model!r}; known: {', '.join(MODELS)}")
        for name, value in asdict(self).items():
            if name in ("gait", "model"):
                continue
            if not np.isfinite(value):
                raise ValueError(f"CPG parameter {name} must be finite, got {value}")
        positive = ("mu", "alpha", "omega_swing_rad_s", "omega_stance_rad_s", "h_m", "dt_s")
        for name in positive:
            if getattr(self, name) <= 0:
                raise ValueError(f"CPG parameter {name} must be positive, got {getattr(self, name)}")
        for name in ("coupling_strength", "d_step_m", "g_c_m", "g_p_m"):
            if getattr(self, name) < 0:
                raise ValueError(f"CPG parameter {name} must be non-negative, got {getattr(self, name)}")
        if self.dt_s > 0.01:
            raise ValueError(f"dt_s must be at most 0.01 s for a stable phase integration, got {self.dt_s}")

    @property
    def duty_factor(self) -> float:
        """Commanded duty factor: stance time / cycle time."""
        return self.omega_swing_rad_s / (self.omega_swing_rad_s + self.omega_stance_rad_s)

    @property
    def frequency_hz(self) -> float:
        """Gait cycle frequency (Hz)."""
        period = np.pi / self.omega_swing_rad_s + np.pi / self.omega_stance_rad_s
        return 1.0 / period


def foot_xz(r, theta, params: CPGParams, step_scale=1.0, x_shift=0.0, clearance_m=None, z_shift=0.0):
    """The foot map in the leg's sagittal plane: x and z (m), each shaped like r and θ.

    ``step_scale`` (scalar or per leg) multiplies d_step; unequal left and right
    values steer (used by the closed-loop heading correction). ``x_shift`` (m) adds to
    the stride centre, ``clearance_m`` replaces g_c and ``z_shift`` (m, + = foot higher,
    leg shorter) moves the whole trajectory up or down (scalars or per leg; the env's
    optional foot-placement, swing-height and foot-height channels).
    """
    sin_t = np.sin(theta)
    # Scalars stay Python floats (the env's hot path); per-leg values broadcast.
    scale = step_scale if isinstance(step_scale, float) else np.asarray(step_scale)
    shift = x_shift if isinstance(x_shift, float) else np.asarray(x_shift)
    x = -params.d_step_m * scale * r
    x *= np.cos(theta)
    x += params.x_offset_m + shift
    clearance = params.g_c_m if clearance_m is None else np.asarray(clearance_m)
    z = np.where(sin_t > 0, clearance, params.g_p_m)
    z *= sin_t
    z += -params.h_m
    if not (isinstance(z_shift, float) and z_shift == 0.0):
        z += np.asarray(z_shift)
    return x, z


def foot_xyz(r, theta, params: CPGParams, step_scale=1.0, x_shift=0.0, clearance_m=None, z_shift=0.0,
             direction_rad=0.0, y_shift=0.0):
    """The foot map with a step direction: x, y and z (m), each shaped like r and θ.

    The stride of :func:`foot_xz` (−d·s·r·cos θ about the stride centre) runs along
    (cos ψ, sin ψ) in the leg frame, ψ = ``direction_rad`` (scalar or per leg; 0: straight
    ahead, π: backwards, ±π/2: sideways), so a gait can side-step and turn; the stride centre
    (x_offset + ``x_shift``, the hip's y + ``y_shift``) and the height profile are unchanged.
    """
    x, z = foot_xz(r, theta, params, step_scale, 0.0, clearance_m, z_shift)
    stride = x - params.x_offset_m
    psi = np.asarray(direction_rad, dtype=float)
    x = params.x_offset_m + np.asarray(x_shift) + stride * np.cos(psi)
    y = foot_y(params) + np.asarray(y_shift) + stride * np.sin(psi)
    return x, y, z


def foot_y(params: CPGParams) -> np.ndarray:
    """Lateral foot positions (m) in the leg frames, (4,): ±(hip-to-thigh offset + y_offset)."""
    return SIDE_SIGN * (HIP_TO_THIGH_M + params.y_offset_m)


def foot_targets(r, theta, params: CPGParams, step_scale=1.0, x_shift=0.0, clearance_m=None) -> np.ndarray:
    """Foot positions (m), (..., 4, 3), in the leg frames for oscillator states r, θ (see :func:`foot_xz`)."""
    x, z = foot_xz(np.asarray(r, dtype=float), np.asarray(theta, dtype=float), params, step_scale, x_shift,
                   clearance_m)
    return np.stack([x, np.broadcast_to(foot_y(params), x.shape), z], axis=-1)


class HopfNetwork:
    """Four coupled Hopf oscillators (FR, FL, RR, RL) in the polar or Cartesian model.

    ``step()`` advances by ``params.dt_s``. ``mu`` and ``omega`` may be given per leg
    (4,) to modulate the oscillators (the CPG-RL action); a given ``omega`` replaces
    both the swing and the stance frequency.
    """

    def __init__(self, params: CPGParams | None = None, rng: np.random.Generator | None = None):
        self.params = params or CPGParams()
        self._phi = coupling_phase_matrix(self.params.gait)
        self._weights = self.params.coupling_strength * (1.0 - np.eye(4))
        self.reset(rng=rng)

    def reset(self, theta=None, r=None, rng: np.random.Generator | None = None) -> None:
        """Set the state. Default: small amplitude, phases from the gait table, or random with ``rng``."""
        if theta is None:
            if rng is not None:
                theta = rng.uniform(0, 2 * np.pi, 4)
            else:
                theta = (-2 * np.pi * gait_phases(self.params.gait)) % (2 * np.pi)
        r = np.full(4, 0.1) if r is None else np.asarray(r, dtype=float)
        theta = np.asarray(theta, dtype=float)
        if theta.shape != (4,) or r.shape != (4,) or not (np.all(np.isfinite(theta)) and np.all(np.isfinite(r))):
            raise ValueError("theta and r must be 4 finite values")
        if np.any(r < 0):
            raise ValueError(f"amplitudes must be non-negative, got {r}")
        self._r = r.copy()
        self._theta = theta % (2 * np.pi)
        self._mu = np.full(4, self.params.mu)
        self._omega = None
        self._frequency_scale = np.ones(4)
        self._dr, self._dtheta = self._derivatives(self._r, self._theta)

    def advance(self, times_s: np.ndarray, mu: np.ndarray | None = None,
                omega: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        """r and θ at the given times (s, shape (n, 1)) ahead, the state moving to the last time.

        The one integrator of the polar model. ``mu`` and ``omega`` per leg are held over
        the interval (the CPG-RL action); ``None`` keeps the network's own μ and takes
        ω_swing or ω_stance by each leg's current phase. r² is logistic (exact) and,
        with the frequency and the coupling term evaluated at the current state and held
        (operator splitting at the caller's rate, e.g. the 10 ms control step), θ is
        linear in time, so n physics steps cost one vectorised call. One 1 ms step is
        explicit Euler on θ; without coupling and with a given ω it is exact at any length.
        For trusted inputs (the env validates its actions).
        """
        mu = self._mu if mu is None else mu
        if omega is not None:
            self._omega = omega
        omega_eff = self._frequencies(self._theta) + self._phase_coupling(self._r, self._theta)
        r = logistic_amplitude(self._r, mu, self.params.alpha, times_s)
        theta = np.remainder(self._theta + omega_eff * times_s, 2 * np.pi)
        self._r, self._theta, self._mu = r[-1], theta[-1], mu
        self._dr = self.params.alpha * (mu - self._r * self._r) * self._r
        self._dtheta = self._frequencies(self._theta) + self._phase_coupling(self._r, self._theta)
        return r, theta

    @property
    def r(self) -> np.ndarray:
        return self._r.copy()

    @property
    def theta(self) -> np.ndarray:
        return self._theta.copy()

    @property
    def dr(self) -> np.ndarray:
        """ṙ at the current state."""
        return self._dr.copy()

    @property
    def dtheta(self) -> np.ndarray:
        """θ̇ at the current state."""
        return self._dtheta.copy()

    @property
    def frequency_scale(self) -> np.ndarray:
        """Per-leg factor (4,) on the gait's own ω_swing and ω_stance (1 after :meth:`reset`;
        ignored while a given ω drives the network)."""
        return self._frequency_scale.copy()

    @frequency_scale.setter
    def frequency_scale(self, value) -> None:
        scale = np.broadcast_to(np.asarray(value, dtype=float), (4,)).copy()
        if not (np.all(np.isfinite(scale)) and np.all(scale > 0)):
            raise ValueError(f"frequency scales must be positive and finite, got {scale}")
        self._frequency_scale = scale

    def _frequencies(self, theta: np.ndarray) -> np.ndarray:
        if self._omega is not None:
            return self._omega
        p = self.params
        return self._frequency_scale * np.where(np.sin(theta) > 0, p.omega_swing_rad_s, p.omega_stance_rad_s)

    def _phase_coupling(self, r: np.ndarray, theta: np.ndarray) -> np.ndarray:
        if self.params.coupling_strength == 0.0:
            return np.zeros(4)
        diff = theta[None, :] - theta[:, None] - self._phi
        return np.sum(self._weights * r[None, :] * np.sin(diff), axis=1)

    def _derivatives(self, r: np.ndarray, theta: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        dr = self.params.alpha * (self._mu - r * r) * r
        dtheta = self._frequencies(theta) + self._phase_coupling(r, theta)
        return dr, dtheta

    def _set_inputs(self, mu, omega) -> None:
        if mu is not None:
            mu = np.broadcast_to(np.asarray(mu, dtype=float), (4,))
            if not np.all(np.isfinite(mu)) or np.any(mu <= 0):
                raise ValueError(f"mu must be positive and finite, got {mu}")
            self._mu = mu.copy()
        if omega is not None:
            omega = np.broadcast_to(np.asarray(omega, dtype=float), (4,))
            if not np.all(np.isfinite(omega)):
                raise ValueError(f"omega must be finite, got {omega}")
            self._omega = omega.copy()

    def step(self, mu=None, omega=None) -> None:
        """Advance the network by one ``dt_s`` (polar: :meth:`advance`, the same integrator the env uses)."""
        self._set_inputs(mu, omega)
        if self.params.model == "polar":
            self.advance(np.array([[self.params.dt_s]]))
            return
        self._step_cartesian(self.params.dt_s)
        self._dr, self._dtheta = self._derivatives(self._r, self._theta)

    def _step_cartesian(self, dt: float) -> None:
        # The rotation ω J z is applied exactly (a rotation by ω dt); explicit Euler on a
        # pure rotation would inflate the radius by a factor sqrt(1 + (ω dt)²) every step.
        z = np.stack([self._r * np.cos(self._theta), self._r * np.sin(self._theta)], axis=1)
        omega = self._frequencies(self._theta)
        radial = self.params.alpha * (self._mu - self._r**2)
        dz = radial[:, None] * z
        cos_p, sin_p = np.cos(self._phi), np.sin(self._phi)
        # R(−φ_ij) z_j for every pair (i, j).
        rot_x = cos_p * z[None, :, 0] + sin_p * z[None, :, 1]
        rot_y = -sin_p * z[None, :, 0] + cos_p * z[None, :, 1]
        dz[:, 0] += np.sum(self._weights * (rot_x - z[:, None, 0]), axis=1)
        dz[:, 1] += np.sum(self._weights * (rot_y - z[:, None, 1]), axis=1)
        c, s = np.cos(omega * dt), np.sin(omega * dt)
        z = np.stack([c * z[:, 0] - s * z[:, 1], s * z[:, 0] + c * z[:, 1]], axis=1) + dz * dt
        self._r = np.hypot(z[:, 0], z[:, 1])
        self._theta = np.arctan2(z[:, 1], z[:, 0]) % (2 * np.pi)

    def foot_targets(self, step_scale=1.0) -> np.ndarray:
        """Foot positions (m), (4, 3), in the leg frames."""
        return foot_targets(self._r, self._theta, self.params, step_scale)


def logistic_amplitude(r, mu, alpha: float, dt: float) -> np.ndarray:
    """Exact solution of ṙ = α (μ − r²) r after ``dt`` seconds (r² is logistic)."""
    u0 = r * r
    decay = np.exp((-2.0 * alpha) * mu * dt)
    # (μ − u0)·decay + u0 + 1e-300, summed in an order that keeps the small arrays small.
    denominator = (mu - u0) * decay
    denominator += u0
    denominator += 1e-300
    return np.sqrt(mu * u0 / denominator)
