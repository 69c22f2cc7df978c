"""The Hopf oscillators: amplitude, phase locking, foot-target continuity, long-run stability."""

import numpy as np
import pytest

from cpg.gaits import GAIT_NAMES, coupling_phase_matrix, gait_phases, wrap_to_pi
from cpg.hopf import CPGParams, HopfNetwork, foot_targets, logistic_amplitude
from cpg.presets import PRESET_NAMES, get_preset


@pytest.mark.parametrize("model", ["polar", "cartesian"])
@pytest.mark.parametrize("mu", [0.5, 1.0, 4.0])
def test_amplitude_converges_to_sqrt_mu(model, mu):
    """Polar: r is uncoupled, any frequencies. Cartesian: the coupling vanishes once phases lock,
    which needs equal swing and stance speeds (otherwise phase differences wobble within a cycle)."""
    rng = np.random.default_rng(7)
    speeds = {} if model == "polar" else {"omega_swing_rad_s": 12.0, "omega_stance_rad_s": 12.0}
    net = HopfNetwork(CPGParams(mu=mu, model=model, **speeds))
    net.reset(theta=rng.uniform(0, 2 * np.pi, 4), r=rng.uniform(0.05, 3.0, 4))
    for _ in range(3000):
        net.step()
    np.testing.assert_allclose(net.r, np.sqrt(mu), atol=1e-3)


def test_both_models_settle_on_the_same_limit_cycle():
    out = {}
    for model in ("polar", "cartesian"):
        net = HopfNetwork(CPGParams(mu=2.0, model=model, omega_swing_rad_s=10.0, omega_stance_rad_s=10.0))
        net.reset(theta=np.array([0.3, 2.0, 4.0, 5.5]), r=np.array([0.2, 1.0, 2.0, 0.5]))
        for _ in range(3000):
            net.step()
        out[model] = (net.r, net.theta)
    np.testing.assert_allclose(out["polar"][0], np.sqrt(2.0), atol=1e-3)
    np.testing.assert_allclose(out["cartesian"][0], np.sqrt(2.0), atol=1e-3)
    rel = lambda th: wrap_to_pi(th - th[0])  # noqa: E731
    np.testing.assert_allclose(rel(out["polar"][1]), rel(out["cartesian"][1]), atol=0.02)


def test_logistic_amplitude_is_the_exact_solution():
    r0, mu, alpha = np.array([0.1, 0.5, 2.0, 3.0]), 1.5, 50.0
    r = r0.copy()
    dt = 1e-5
    for _ in range(2000):
        r = r + alpha * (mu - r**2) * r * dt
    np.testing.assert_allclose(logistic_amplitude(r0, mu, alpha, 0.02), r, rtol=1e-3)


@pytest.mark.parametrize("model", ["polar", "cartesian"])
@pytest.mark.parametrize("gait", GAIT_NAMES)
def test_phases_lock_to_the_gait_table(gait, model):
    """From random phases, θ_j − θ_i reaches φ_ij within 0.05 rad in 3 s (equal swing/stance speeds)."""
    phi = coupling_phase_matrix(gait)
    for seed in range(3):
        rng = np.random.default_rng(seed)
        params = CPGParams(gait=gait, model=model, omega_swing_rad_s=4 * np.pi, omega_stance_rad_s=4 * np.pi)
        net = HopfNetwork(params, rng=rng)
        net.reset(theta=rng.uniform(0, 2 * np.pi, 4), r=np.ones(4))
        for _ in range(3000):
            net.step()
        th = net.theta
        err = wrap_to_pi(th[None, :] - th[:, None] - phi)
        assert np.abs(err).max() < 0.05, (gait, seed, err)


def test_swing_onset_order_follows_the_table():
    """With unequal swing and stance speeds, legs still start their swings in the table's order and spacing."""
    for gait in GAIT_NAMES:
        params = CPGParams(gait=gait, coupling_strength=4.0)
        net = HopfNetwork(params)
        net.reset(r=np.ones(4))
        theta_prev = net.theta
        onsets = [[] for _ in range(4)]
        period = 1 / params.frequency_hz
        for i in range(int(8 * period / params.dt_s)):
            net.step()
            wrapped = net.theta < theta_prev
            for leg in np.flatnonzero(wrapped):
                onsets[leg].append(i * params.dt_s)
            theta_prev = net.theta
        t_ref = onsets[0][-3]
        measured = [((min(t for t in onsets[leg] if t >= t_ref - 1e-9) - t_ref) / period) % 1 for leg in range(4)]
        expected = (gait_phases(gait) - gait_phases(gait)[0]) % 1
        diff = (np.array(measured) - expected + 0.5) % 1 - 0.5
        assert np.abs(diff).max() < 0.08, (gait, measured, expected)


def test_foot_targets_are_continuous_at_zero_and_pi():
    params = CPGParams(d_step_m=0.06, h_m=0.27, g_c_m=0.08, g_p_m=0.02)
    r = np.ones(4)
    for theta in (0.0, np.pi, 2 * np.pi):
        lo = foot_targets(r, np.full(4, theta - 1e-7), params)
        hi = foot_targets(r, np.full(4, theta + 1e-7), params)
        np.testing.assert_allclose(lo, hi, atol=1e-6)
    top = foot_targets(r, np.full(4, np.pi / 2), params)
    bottom = foot_targets(r, np.full(4, 3 * np.pi / 2), params)
    np.testing.assert_allclose(top[:, 2], -0.27 + 0.08)
    np.testing.assert_allclose(bottom[:, 2], -0.27 - 0.02)
    np.testing.assert_allclose(top[:, 1], [-0.0838, 0.0838, -0.0838, 0.0838])
    # Swing (0 < θ < π) moves the foot forward: x goes from −d to +d.
    assert foot_targets(r, np.zeros(4), params)[0, 0] == pytest.approx(-0.06)
    assert foot_targets(r, np.full(4, np.pi), params)[0, 0] == pytest.approx(0.06)


@pytest.mark.parametrize("model", ["polar", "cartesian"])
def test_integration_is_stable_for_60_s(model):
    net = HopfNetwork(CPGParams(model=model, mu=4.0, coupling_strength=2.0, omega_swing_rad_s=60.0))
    net.reset(rng=np.random.default_rng(3))
    rs = []
    for i in range(60_000):
        net.step()
        if i % 100 == 0:
            rs.append(net.r)
    rs = np.array(rs)
    assert np.all(np.isfinite(rs)) and np.all(np.isfinite(net.theta))
    # Polar r is uncoupled; Cartesian r wobbles slightly while unequal swing/stance speeds
    # keep the phase differences moving within each cycle.
    np.testing.assert_allclose(rs[-100:], 2.0, atol=1e-3 if model == "polar" else 0.03)
    assert np.all((net.theta >= 0) & (net.theta < 2 * np.pi))


def test_modulated_inputs_and_derivatives():
    net = HopfNetwork(CPGParams())
    net.reset(r=np.ones(4))
    net.step(mu=np.array([1.0, 2.0, 3.0, 4.0]), omega=np.full(4, 10.0))
    np.testing.assert_allclose(net.dr, 50 * (np.array([1.0, 2.0, 3.0, 4.0]) - net.r**2) * net.r)
    with pytest.raises(ValueError):
        net.step(mu=np.array([1.0, -1.0, 1.0, 1.0]))
    with pytest.raises(ValueError):
        net.step(omega=np.array([np.nan, 1.0, 1.0, 1.0]))


def test_bad_names_and_parameters():
    with pytest.raises(ValueError, match="known gaits: walk, trot, pace, bound, gallop, pronk"):
        CPGParams(gait="canter")
    with pytest.raises(ValueError, match="known presets"):
        get_preset("trot-medium")
    with pytest.raises(ValueError, match="model"):
        CPGParams(model="matsuoka")
    for field, value in [("mu", 0.0), ("alpha", -1.0), ("dt_s", 0.1), ("d_step_m", -0.01), ("h_m", float("nan"))]:
        with pytest.raises(ValueError, match=field):
            CPGParams(**{field: value})


def test_every_gait_has_a_preset():
    for gait in GAIT_NAMES:
        assert get_preset(gait).params.gait == gait
    assert {"trot-fast", "trot-slow"} <= set(PRESET_NAMES)


def test_advance_without_coupling_matches_exact_stepping():
    """Uncoupled, advance() over 10 substeps equals ten exact 1 ms steps (r logistic, θ linear)."""
    params = CPGParams(coupling_strength=0.0)
    a, b = HopfNetwork(params), HopfNetwork(params)
    mu, omega = np.array([1.0, 2.0, 3.0, 4.0]), np.array([5.0, 10.0, 20.0, 30.0])
    r, theta = a.advance(np.arange(1, 11)[:, None] * 1e-3, mu, omega)
    for k in range(10):
        b.step(mu=mu, omega=omega)
        np.testing.assert_allclose(r[k], b.r, atol=1e-12)
        np.testing.assert_allclose(wrap_to_pi(theta[k] - b.theta), 0.0, atol=1e-12)


@pytest.mark.parametrize("gait", ["trot", "walk", "bound"])
def test_advance_with_held_coupling_locks_the_table_like_the_stepped_network(gait):
    """Coupling held over 10 ms control steps locks the same phase differences as 1 ms Euler steps."""
    params = CPGParams(gait=gait, coupling_strength=4.0)
    rng = np.random.default_rng(3)
    start = rng.uniform(0, 2 * np.pi, 4)
    held, stepped = HopfNetwork(params), HopfNetwork(params)
    for net in (held, stepped):
        net.reset(theta=start, r=np.full(4, 1.5))
    mu, omega = np.full(4, 2.25), np.full(4, 12.0)
    times = np.arange(1, 11)[:, None] * 1e-3
    for _ in range(300):
        held.advance(times, mu, omega)
        for _ in range(10):
            stepped.step(mu=mu, omega=omega)
    phi = coupling_phase_matrix(gait)
    for net in (held, stepped):
        th = net.theta
        assert np.abs(wrap_to_pi(th[None, :] - th[:, None] - phi)).max() < 0.02
    np.testing.assert_allclose(held.dtheta, stepped.dtheta, atol=0.05)
