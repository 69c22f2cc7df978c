"""The stumble reflex: its per-leg state machine (pure numpy) and what it does to a foot that meets a
face in PyBullet."""

import numpy as np
import pybullet as pb
import pytest

from env.quadruped_gym_env import QuadrupedGymEnv
from env.reflexes import StumbleReflex

FREE = np.ones(4)


def test_a_stumble_raises_the_rest_of_the_swing_and_the_next_one_each_fading_over_its_stance():
    r = StumbleReflex(0.06, 0.7)
    assert np.all(r.update(np.full(4, 0.2 * np.pi), FREE) == 0)
    # Leg 0 presses on a face (|n_z| 0.1) late in its swing; leg 1 lands on a tread (|n_z| 1).
    lift = r.update(np.full(4, 0.8 * np.pi), np.array([0.1, 1.0, 1.0, 1.0]))
    assert lift == pytest.approx([0.06, 0, 0, 0]) and r.stumbles == 1
    lift = r.update(np.full(4, 0.9 * np.pi), np.array([0.1, 1.0, 1.0, 1.0]))
    assert lift == pytest.approx([0.06, 0, 0, 0]) and r.stumbles == 1  # one stumble per swing
    assert r.update(np.full(4, 1.5 * np.pi), FREE) == pytest.approx([0.03, 0, 0, 0])  # half through stance
    # The next swing rises from the ground over its first half, then holds the raise to touchdown.
    assert r.update(np.full(4, 0.25 * np.pi), FREE) == pytest.approx([0.03, 0, 0, 0])
    assert r.update(np.full(4, 0.75 * np.pi), FREE) == pytest.approx([0.06, 0, 0, 0])
    assert r.update(np.full(4, 1.75 * np.pi), FREE) == pytest.approx([0.015, 0, 0, 0])
    assert np.all(r.update(np.full(4, 2.3 * np.pi), FREE) == 0)  # phases wrap: a third swing, unraised
    assert r.stumbles == 1


def test_a_face_touched_in_stance_or_a_ramp_is_no_stumble():
    r = StumbleReflex(0.06, 0.7)
    assert np.all(r.update(np.full(4, 1.3 * np.pi), np.full(4, 0.05)) == 0)  # stance: the foot pushes
    assert np.all(r.update(np.full(4, 0.5 * np.pi), np.full(4, np.cos(np.radians(30)))) == 0)  # a 30° ramp
    assert r.stumbles == 0
    r.update(np.full(4, 0.6 * np.pi), np.array([1.0, 1.0, 1.0, 0.2]))
    r.reset()
    assert np.all(r.update(np.full(4, 1.1 * np.pi), FREE) == 0)
    assert np.all(r.update(np.full(4, 0.1 * np.pi), FREE) == 0) and r.stumbles == 0


@pytest.mark.parametrize("lift, normal", [(0.0, 0.7), (-0.01, 0.7), (float("nan"), 0.7), (0.06, 1.0), (0.06, 0.0)])
def test_reflex_arguments_are_checked(lift, normal):
    with pytest.raises(ValueError):
        StumbleReflex(lift, normal)


@pytest.mark.parametrize("options, match", [({"stumble_lift_m": 0.2}, "stumble_lift_m"),
                                            ({"stumble_lift_m": float("inf")}, "stumble_lift_m"),
                                            ({"stumble_lift_m": 0.05, "stumble_normal_max_z": 1.2}, "stumble_normal_max_z")])
def test_reflex_options_are_checked(options, match):
    with pytest.raises(ValueError, match=match):
        QuadrupedGymEnv(motor_control_mode="CPG", action_options=options)
    with pytest.raises(ValueError, match="needs motor_control_mode CPG"):
        QuadrupedGymEnv(motor_control_mode="PD", action_options={"stumble_lift_m": 0.05})


TROT = {"gait": "trot", "omega_swing_rad_s": 60.0, "omega_stance_rad_s": 30.0, "d_step_m": 0.07, "h_m": 0.24,
        "g_c_m": 0.06, "coupling_strength": 2.0, "x_offset_m": 0.02}


def _on_rack(lift: float, robot_options: dict | None = None) -> QuadrupedGymEnv:
    options = {"cpg": TROT, "cpg_action": "stride_scale", "initial_phase_noise_rad": 0.0}
    if lift:
        options["stumble_lift_m"] = lift
    e = QuadrupedGymEnv(motor_control_mode="CPG", action_options=options, robot_options=robot_options)
    e.reset(seed=0)
    return e


def _box_run(lift: float, face_x: float, top_z: float, y: float) -> dict:
    """The front-right foot of a trot on the rack swinging into a box whose face is at ``face_x``
    and whose top is ``top_z`` (world m): PyBullet's foot positions and contact normals."""
    e = _on_rack(lift, {"on_rack": True})
    shape = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=[0.1, 0.04, top_z / 2], physicsClientId=e.client_id)
    pb.createMultiBody(0, shape, basePosition=[face_x + 0.1, y, top_z / 2], physicsClientId=e.client_id)
    out = {"face_in_swing": 0, "on_top": 0, "z_max": 0.0}
    for k in range(200):
        e.step(np.zeros(4))
        foot, nz = e.feet_world()[0], e.state.foot_contact_normal_z[0]
        swing = np.mod(e._mapper.network.theta[0], 2 * np.pi) < np.pi
        out["face_in_swing"] += int(swing and nz < 0.3)
        out["on_top"] += int(e.state.foot_contact[0] and nz > 0.9 and foot[0] > face_x + 0.02 and foot[2] > top_z)
        out["z_max"] = max(out["z_max"], float(foot[2])) if k >= 50 else 0.0
    e.close()
    return out


def test_on_the_rack_a_foot_swinging_into_a_box_is_stopped_by_its_face_and_the_reflex_puts_it_on_top():
    """Without the reflex the foot presses on the face (PyBullet's contact normal horizontal) and never
    gets above the box; with it the next swing comes down higher and the foot stands on the top."""
    e = _on_rack(0.0, {"on_rack": True})
    path = []
    for _ in range(150):
        e.step(np.zeros(4))
        path.append(e.feet_world()[0].copy())
    e.close()
    path = np.array(path[50:])
    face_x, top_z, y = path[:, 0].max() - 0.05, path[:, 2].max() + 0.025, float(path[:, 1].mean())
    blocked = _box_run(0.0, face_x, top_z, y)
    assert blocked["face_in_swing"] >= 3 and blocked["on_top"] == 0 and blocked["z_max"] < top_z
    lifted = _box_run(0.08, face_x, top_z, y)
    assert lifted["on_top"] >= 10 and lifted["z_max"] > top_z + 0.01


@pytest.mark.parametrize("stride", [-0.3, 0.0, 0.3])
def test_a_trot_on_flat_ground_never_stumbles(stride):
    """No false alarms: every contact of a walking trot on a plane is a tread (|n_z| ≈ 1)."""
    e = _on_rack(0.06)
    lowest = 1.0
    for _ in range(300):
        _, _, terminated, _, _ = e.step(np.full(4, stride))
        assert not terminated
        lowest = min(lowest, float(e.state.foot_contact_normal_z.min()))
    assert e.action_term("stumble_reflex").reflex.stumbles == 0 and lowest > 0.99
    e.close()
