"""Gait analysis functions on synthetic sequences with known answers."""

import numpy as np
import pytest

from analysis import gait_analysis as ga

DT = 0.001


def synthetic_contacts(period_s=0.5, duty=0.6, offsets=(0.0, 0.5, 0.5, 0.0), seconds=5.0):
    """Leg i is in stance for the first ``duty`` of each cycle shifted by offsets[i]."""
    t = np.arange(int(seconds / DT)) * DT
    phase = (t[:, None] / period_s - np.asarray(offsets)[None, :]) % 1.0
    return phase < duty


def test_duty_factor_and_durations():
    contact = synthetic_contacts(duty=0.6)
    out = ga.duty_factors(contact, DT)
    np.testing.assert_allclose(out["duty_factor"], 0.6, atol=2e-3)
    np.testing.assert_allclose(out["stance_duration_s"], 0.3, atol=2e-3)
    np.testing.assert_allclose(out["swing_duration_s"], 0.2, atol=2e-3)


def test_bounces_are_debounced():
    contact = synthetic_contacts(duty=0.5)
    noisy = contact.copy()
    td = ga.touchdown_indices(contact[:, 0])
    for i in td:
        noisy[i + 3 : i + 6, 0] = False  # a 3 ms bounce right after touch-down
    assert ga.duty_factors(noisy, DT, min_phase_s=0.0)["stance_duration_s"][0] < 0.2
    assert ga.duty_factors(noisy, DT)["stance_duration_s"][0] == pytest.approx(0.25, abs=2e-3)


def test_phase_offsets_from_touchdowns():
    offsets = (0.0, 0.5, 0.25, 0.75)
    contact = synthetic_contacts(offsets=offsets, duty=0.75)
    measured = ga.touchdown_phase_offsets(contact, DT)
    np.testing.assert_allclose(measured, offsets, atol=3e-3)
    assert ga.phase_errors_rad(measured, offsets).max() < 0.02
    # Shifting the whole table leaves relative offsets (and the error) unchanged.
    assert ga.phase_errors_rad(measured, np.add(offsets, 0.3)).max() < 0.02
    assert ga.phase_errors_rad(measured, (0.0, 0.0, 0.0, 0.0))[1] == pytest.approx(np.pi, abs=0.02)


def test_cost_of_transport():
    torque = np.full((1000, 12), 2.0)
    velocity = np.full((1000, 12), -3.0)
    # 12 joints * 6 W * 1 s = 72 J over 2 m with 10 kg.
    assert ga.cost_of_transport(torque, velocity, DT, 10.0, 2.0) == pytest.approx(72 / (10 * 9.81 * 2))
    assert np.isnan(ga.cost_of_transport(torque, velocity, DT, 10.0, 0.0))


def test_support_margin():
    square = np.array([[0.2, 0.1], [0.2, -0.1], [-0.2, 0.1], [-0.2, -0.1]])
    assert ga.support_margin([0.0, 0.0], square) == pytest.approx(0.1)
    assert ga.support_margin([0.15, 0.0], square) == pytest.approx(0.05)
    assert ga.support_margin([0.3, 0.0], square) == pytest.approx(-0.1)
    diagonal = square[[0, 3]]
    assert ga.support_margin([0.0, 0.0], diagonal) == pytest.approx(0.0)
    assert ga.support_margin([0.0, 0.05], diagonal) < 0
    assert ga.support_margin([1.0, 1.0], square[:1]) == pytest.approx(-np.hypot(0.8, 0.9))
    assert np.isnan(ga.support_margin([0, 0], np.zeros((0, 2))))


def test_zmp_of_static_and_accelerating_masses():
    t = np.arange(2000) * DT
    still = np.zeros((len(t), 2, 3))
    still[:, 0] = [0.1, 0.0, 0.3]
    still[:, 1] = [-0.1, 0.2, 0.3]
    zmp = ga.zero_moment_point(still, [1.0, 3.0], DT)
    np.testing.assert_allclose(zmp, np.tile([-0.05, 0.15], (len(t), 1)), atol=1e-9)
    # A point mass at height z accelerating with a: ZMP = x - z a / g (cart-table model).
    a, z = 2.0, 0.3
    moving = np.zeros((len(t), 1, 3))
    moving[:, 0, 0] = 0.5 * a * t**2
    moving[:, 0, 2] = z
    zmp = ga.zero_moment_point(moving, [5.0], DT)
    mid = slice(100, -100)
    np.testing.assert_allclose(zmp[mid, 0], moving[mid, 0, 0] - z * a / 9.81, atol=1e-4)


def test_locomotion_metrics_on_a_synthetic_log():
    n = 3000
    t = np.arange(n) * DT
    log = {
        "base_position": np.stack([0.5 * t, 0.01 * t, np.full(n, 0.3)], axis=1),
        "base_orientation": np.tile([0, 0, 0, 1.0], (n, 1)),
        "foot_contact": synthetic_contacts(seconds=n * DT),
        "joint_torque": np.ones((n, 12)),
        "joint_velocity": np.ones((n, 12)),
        "link_mass": np.array([10.0]),
    }
    m = ga.locomotion_metrics(log, DT, table_phases=(0.0, 0.5, 0.5, 0.0))
    assert m["forward_speed_m_s"] == pytest.approx(0.5)
    assert m["lateral_drift_ratio"] == pytest.approx(0.02)
    assert m["yaw_drift_rad"] == pytest.approx(0.0)
    assert m["phase_error_max_rad"] < 0.02
    assert m["cost_of_transport"] == pytest.approx(12 * (n - 1000) * DT / (10 * 9.81 * 1.0), rel=1e-2)
