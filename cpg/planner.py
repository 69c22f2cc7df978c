"""The one CPG planner: oscillator network → foot targets in the leg frames, per physics step.

Used by the env's CPG action mode (for a policy and for the hand-tuned gaits of
``run_cpg.py`` alike); joint targets follow from the foot targets through the analytic
IK in ``env/``. Pure numpy.

Per control step of ``substeps`` physics steps of ``dt_s`` the planner advances the
network (:meth:`cpg.hopf.HopfNetwork.advance`, the one integrator of the polar model;
the Cartesian model steps its own equations 1 ms at a time) and maps every
substep's r, θ to foot positions with :func:`cpg.hopf.foot_targets`:

- ``mu``/``omega`` per leg from a policy, or ``None`` for the gait's own μ and
  ω_swing/ω_stance;
- ``step_scale`` per leg multiplies d_step (a hand-tuned gait's ramp and heading
  correction), ``x_shift`` (m) moves the stride centre, ``clearance_m`` sets g_c and
  ``z_shift`` (m) raises the whole foot path per leg (the optional foot-placement,
  swing-height and foot-height action channels), ``direction_rad`` turns each leg's stride
  (the optional steering channel: side steps, turns, walking backwards).
"""

from __future__ import annotations

import numpy as np

from cpg.gaits import gait_phases
from cpg.hopf import CPGParams, HopfNetwork, foot_targets, foot_xyz, foot_xz, foot_y


class CPGPlanner:
    """A Hopf network and its foot-target map, stepped ``substeps`` physics steps at a time."""

    def __init__(self, params: CPGParams, substeps: int, dt_s: float):
        self.params = params
        self.network = HopfNetwork(params)
        self.substeps = int(substeps)
        self._times = np.arange(1, self.substeps + 1)[:, None] * dt_s

    def reset(self, rng: np.random.Generator | None = None, phase_noise_rad: float = 0.0,
              amplitude: float | None = None) -> None:
        """Phases on the gait's table (± ``phase_noise_rad`` uniform per leg with ``rng``);
        amplitude ``amplitude`` (default 0.1, growing to √μ at rate α)."""
        theta = (-2 * np.pi * gait_phases(self.params.gait)) % (2 * np.pi)
        if rng is not None and phase_noise_rad > 0:
            theta = theta + rng.uniform(-phase_noise_rad, phase_noise_rad, 4)
        self.network.reset(theta=theta, r=None if amplitude is None else np.full(4, float(amplitude)))

    def plan(self, mu=None, omega=None, step_scale=1.0, x_shift=0.0, clearance_m=None,
             z_shift=0.0, direction_rad=None, y_shift=0.0) -> tuple:
        """Foot targets of the next control step: x and z (m), (substeps, 4) each, in the legs'
        sagittal planes (y is :attr:`foot_y`), or with ``direction_rad`` (per-leg step
        direction ψ, :func:`cpg.hopf.foot_xyz`, whose stride centre ``y_shift`` moves sideways)
        x, z and y; the network moves on."""
        if self.params.model == "polar":
            r, theta = self.network.advance(self._times, mu, omega)
        else:
            r, theta = np.empty((self.substeps, 4)), np.empty((self.substeps, 4))
            for k in range(self.substeps):
                self.network.step(mu, omega)
                r[k], theta[k] = self.network.r, self.network.theta
        if direction_rad is None:
            return foot_xz(r, theta, self.params, step_scale, x_shift, clearance_m, z_shift)
        x, y, z = foot_xyz(r, theta, self.params, step_scale, x_shift, clearance_m, z_shift, direction_rad, y_shift)
        return x, z, y

    @property
    def foot_y(self) -> np.ndarray:
        """Lateral foot targets (m), (4,), constant."""
        return foot_y(self.params)

    def current_feet(self) -> np.ndarray:
        """Foot targets (m), (4, 3), of the network's current state."""
        return foot_targets(self.network.r, self.network.theta, self.params)
