"""The observation layout table, task-owned termination and success, and the CPG action channels."""

import numpy as np
import pybullet as pb
import pytest

from env.observations import ObservationConfig, build_layout, edge_distances
from env.quadruped_gym_env import QuadrupedGymEnv
from env.tasks import FALL_CAUSES, StepInfo, Task, TaskConfig


@pytest.mark.parametrize("mode, task, observation", [("PD", "forward", "default"), ("CPG", "velocity", "heightmap"),
                                                     ("CARTESIAN_PD", "traverse", "heightmap")])
def test_layout_slices_cover_the_vector_and_hold_the_named_values(mode, task, observation):
    e = QuadrupedGymEnv(motor_control_mode=mode, task=task, observation=observation, terrain="stairs")
    obs, _ = e.reset(seed=3)
    for _ in range(5):
        obs, *_ = e.step(np.zeros(e.action_space.shape))
    layout = e.observation_layout
    covered = sorted((s.start, s.stop) for s in layout.values())
    assert covered[0][0] == 0 and covered[-1][1] == obs.shape[0]
    assert all(a[1] == b[0] for a, b in zip(covered, covered[1:]))
    raw, s = e.raw_observation, e.state
    np.testing.assert_allclose(raw[layout["joint_position"]], s.joint_position)
    np.testing.assert_allclose(raw[layout["base_linear_velocity"]], s.base_linear_velocity_body)
    np.testing.assert_array_equal(raw[layout["foot_contact"]], s.foot_contact)
    assert ("command" in layout) == (task == "velocity")
    assert ("cpg_theta" in layout) == (mode == "CPG")
    if mode == "CPG":
        np.testing.assert_allclose(raw[layout["cpg_theta"]], e.cpg_network.theta)
    if observation == "heightmap":
        np.testing.assert_allclose(raw[layout["heightmap"]], e.heightmap())
    e.close()


def test_bounds_come_from_the_configs():
    base = QuadrupedGymEnv(motor_control_mode="CPG", task="velocity")
    other = QuadrupedGymEnv(motor_control_mode="CPG", task="velocity",
                            action_options={"cpg": {"alpha": 100.0}, "omega_range_rad_s": (0.0, 20.0)},
                            task_options={"command_limit_m_s": 3.0, "command_m_s": (0.5, 2.5)})
    for e in (base, other):
        e.reset(seed=0)
    lb, lo = base.observation_layout, other.observation_layout
    high_b, high_o = base.observation_space.high, other.observation_space.high
    assert high_o[lo["cpg_dr"]][0] == pytest.approx(2 * high_b[lb["cpg_dr"]][0])  # α doubles the |ṙ| bound
    assert high_o[lo["cpg_dtheta"]][0] < high_b[lb["cpg_dtheta"]][0]
    assert high_o[lo["command"]][0] == pytest.approx(3.0) and high_b[lb["command"]][0] == pytest.approx(5.0)
    with pytest.raises(ValueError, match="command"):
        other.set_command(4.0)
    with pytest.raises(ValueError, match="command_limit_m_s"):
        TaskConfig(name="velocity", command_m_s=6.0)
    layout = build_layout(ObservationConfig(preset="heightmap", heightmap_clip_m=1.5), 8)
    assert layout.high[layout.slices["heightmap"]].max() == pytest.approx(1.5)
    base.close()
    other.close()


def _info(**kw) -> StepInfo:
    z = np.zeros(3)
    defaults = dict(dt=0.01, base_position=np.array([0.0, 0.0, 0.3]), previous_base_position=np.array([0.0, 0.0, 0.3]),
                    base_rpy=z, base_velocity=z, base_velocity_body=z, base_angular_velocity_body=z, energy_j=0.0,
                    torque_sq_mean=0.0, action=np.zeros(8), previous_action=np.zeros(8), foot_contact=np.ones(4),
                    foot_velocity_xy=np.zeros((4, 2)), command_m_s=1.0, terrain_height_m=0.0)
    return StepInfo(**{**defaults, **kw})


def test_the_task_owns_the_fall_test_and_success():
    task = Task(TaskConfig(name="velocity"))
    task.reset(finish_x=3.0)
    assert not task.fallen(_info())
    assert task.fallen(_info(base_rpy=np.array([0.9, 0.0, 0.0])))
    assert task.fallen(_info(trunk_contact=True))
    assert task.fallen(_info(base_position=np.array([0.0, 0.0, 0.35]), terrain_height_m=0.25))
    # Height is measured from the terrain under the trunk: 0.30 m above a 0.1 m step is fine.
    assert not task.fallen(_info(base_position=np.array([0.0, 0.0, 0.40]), terrain_height_m=0.10))
    out = task.step(_info(base_position=np.array([3.3, 0.0, 0.3])))
    assert out.reached_finish and out.success and not out.terminated  # velocity: the episode goes on
    out = task.step(_info(base_position=np.array([3.5, 0.0, 0.3]), base_rpy=np.array([1.0, 0.0, 0.0])))
    assert out.fell and out.terminated and not out.success  # a fall after the finish is not a success
    traverse = Task(TaskConfig(name="traverse"))
    traverse.reset(finish_x=3.0)
    near = traverse.step(_info(base_position=np.array([3.1, 0.0, 0.3])))
    assert not near.reached_finish  # finish_margin_m (0.2 m) past the finish platform's start
    there = traverse.step(_info(base_position=np.array([3.25, 0.0, 0.3])))
    assert there.terminated and there.success and there.reward >= TaskConfig(name="traverse").success_bonus
    flat = Task(TaskConfig(name="forward"))
    flat.reset(finish_x=None)
    assert flat.step(_info(base_position=np.array([30.0, 0.0, 0.3]))).success


def test_the_fall_test_names_each_condition_that_holds():
    task = Task(TaskConfig(name="traverse", fall_foot_depth_m=0.05))
    task.reset(finish_x=3.0)
    assert task.fall_causes(_info()) == ()
    cases = {
        "low": dict(base_position=np.array([0.0, 0.0, 0.35]), terrain_height_m=0.25),
        "below_ground": dict(base_position=np.array([0.0, 0.0, -0.5]), terrain_height_m=-1.0, ground_top_m=0.0),
        "roll": dict(base_rpy=np.array([-0.9, 0.0, 0.0])),
        "pitch": dict(base_rpy=np.array([0.0, -0.9, 0.0])),
        "trunk_contact": dict(trunk_contact=True),
        "foot_in_gap": dict(lowest_foot_z_m=-0.06),
    }
    assert set(cases) == set(FALL_CAUSES)
    for cause, kw in cases.items():
        assert task.fall_causes(_info(**kw)) == (cause,), cause
        assert task.fallen(_info(**kw))
    # A trunk pitched along a 0.5 rad ramp is level with it; tilted both ways it names both, in order.
    assert task.fall_causes(_info(base_rpy=np.array([0.0, -0.9, 0.0]), terrain_pitch_rad=-0.5)) == ()
    both = task.step(_info(base_rpy=np.array([1.0, 1.0, 0.0]), trunk_contact=True))
    assert both.fell and both.fall_causes == ("roll", "pitch", "trunk_contact")
    assert task.step(_info()).fall_causes == ()


def test_a_foot_down_a_gap_is_a_fall_only_when_asked_for():
    deep = Task(TaskConfig(name="traverse", fall_foot_depth_m=0.05))
    deep.reset(finish_x=3.0)
    assert deep.fallen(_info(lowest_foot_z_m=-0.06)) and not deep.fallen(_info(lowest_foot_z_m=-0.04))
    assert not Task(TaskConfig(name="traverse")).fallen(_info(lowest_foot_z_m=-0.5))
    with pytest.raises(ValueError, match="fall_foot_depth_m"):
        TaskConfig(name="traverse", fall_foot_depth_m=-0.1)
    # Physics: the robot stood with its front feet over a 25 cm gap drops them in.
    outcomes = {}
    for depth in (None, 0.05):
        e = QuadrupedGymEnv(motor_control_mode="PD", task="traverse", terrain="gaps",
                            terrain_options={"num_gaps": 1, "gap_width": 0.25},
                            task_options={"fall_foot_depth_m": depth})
        _, info = e.reset(seed=0)
        gap_centre = e.terrain.instance.edges_x()[0] + 0.125
        e.robot.reset(base_position=np.array([gap_centre - 0.19, 0.0, 0.305]))
        e.sync_state()
        for k in range(60):
            _, _, terminated, _, info = e.step(np.zeros(12))
            if terminated:
                break
        outcomes[depth] = (terminated, info["fell"], e.robot.foot_positions_world()[:2, 2].min(), info["fall_causes"],
                           info.get("fall_section"))
        e.close()
    terminated, fell, front_z, causes, section = outcomes[0.05]
    assert terminated and fell and front_z < -0.05, outcomes
    assert "foot_in_gap" in causes and section == "gaps", outcomes
    assert not outcomes[None][0], outcomes


def test_velocity_task_on_terrain_reports_success_in_the_env():
    e = QuadrupedGymEnv(motor_control_mode="PD", task="velocity", terrain="gaps", terrain_options={"num_gaps": 1})
    _, info = e.reset(seed=0)
    e.robot.reset(base_position=np.array([info["finish_x"] + 0.5, 0.0, 0.305]))
    e.sync_state()
    _, _, terminated, _, info = e.step(np.zeros(12))
    assert info["is_success"] and info["reached_finish"] and not terminated
    e.robot.reset(base_orientation=pb.getQuaternionFromEuler([1.2, 0, 0]))
    _, _, terminated, _, info = e.step(np.zeros(12))
    assert terminated and info["fell"] and not info["is_success"]
    e.close()


def test_foot_placement_and_clearance_channels_move_the_feet():
    opts = {"cpg_foot_x_offset_m": 0.07, "cpg_clearance_range_m": (0.03, 0.15), "initial_phase_noise_rad": 0.0}
    e = QuadrupedGymEnv(motor_control_mode="CPG", action_options=opts)
    assert e.action_space.shape == (16,)
    assert QuadrupedGymEnv(motor_control_mode="CPG").action_space.shape == (8,)
    feet = {}
    for name, extra in {"neutral": (0.0, 0.0), "forward_high": (1.0, 1.0), "back_low": (-1.0, -1.0)}.items():
        e.reset(seed=0)
        action = np.concatenate([np.zeros(8), np.full(4, extra[0]), np.full(4, extra[1])])
        e.step(action)
        feet[name] = e.targets.feet
    dx = feet["forward_high"][..., 0] - feet["neutral"][..., 0]
    np.testing.assert_allclose(dx, 0.07, atol=1e-12)
    np.testing.assert_allclose(feet["back_low"][..., 0] - feet["neutral"][..., 0], -0.07, atol=1e-12)
    swing = np.sin(e.cpg_network.theta) > 0
    z_high, z_low = feet["forward_high"][-1, :, 2], feet["back_low"][-1, :, 2]
    assert np.all(z_high[swing] > z_low[swing]) and np.allclose(z_high[~swing], z_low[~swing])
    with pytest.raises(ValueError, match="cpg_clearance_range_m"):
        QuadrupedGymEnv(motor_control_mode="CPG", action_options={"cpg_clearance_range_m": (0.2, 0.1)})
    with pytest.raises(ValueError, match="cpg_action"):
        QuadrupedGymEnv(motor_control_mode="CPG", action_options={"cpg_action": "dance"})
    e.close()


def _stand_in_place(options: dict, z_action: np.ndarray, seconds: float = 1.5):
    """Trunk position and pitch (PyBullet) after stepping in place (stride scale 0)."""
    e = QuadrupedGymEnv(motor_control_mode="CPG", action_options=options)
    e.reset(seed=3)
    action = np.concatenate([-np.ones(4), z_action])
    for _ in range(int(seconds / e.config.control_dt)):
        e.step(action)
    pos, quat = e.robot.base_pose()
    feet = e.targets.feet
    e.close()
    return np.asarray(pos), pb.getEulerFromQuaternion(quat)[1], feet


def test_foot_height_channel_shifts_the_whole_foot_path_and_tilts_the_trunk():
    opts = {"cpg_action": "stride_scale", "cpg_foot_z_offset_m": 0.05, "initial_phase_noise_rad": 0.0,
            "cpg": {"gait": "trot", "omega_swing_rad_s": 60.0, "omega_stance_rad_s": 30.0, "coupling_strength": 2.0}}
    assert QuadrupedGymEnv(motor_control_mode="CPG", action_options=opts).action_space.shape == (8,)
    low, _, feet_up = _stand_in_place(opts, np.ones(4))
    high, _, feet_down = _stand_in_place(opts, -np.ones(4))
    np.testing.assert_allclose(feet_up[..., 2] - feet_down[..., 2], 0.10, atol=1e-12)
    np.testing.assert_allclose(feet_up[..., 0], feet_down[..., 0], atol=1e-12)
    # Physics: feet 5 cm higher in the legs' frames -> trunk 5 cm lower (and the reverse).
    assert 0.07 < high[2] - low[2] < 0.13, (high, low)
    # Front feet up, hind feet down: the nose goes down by about atan(0.10 / 0.37 m).
    _, pitch, _ = _stand_in_place(opts, np.array([1.0, 1.0, -1.0, -1.0]))
    assert 0.18 < pitch < 0.36, pitch
    with pytest.raises(ValueError, match="cpg_foot_z_offset_m"):
        QuadrupedGymEnv(motor_control_mode="CPG", action_options={"cpg_foot_z_offset_m": 0.5})
    with pytest.raises(ValueError, match="cpg_foot_z_offset_m"):
        QuadrupedGymEnv(motor_control_mode="CPG", action_options={"cpg_foot_z_offset_m": float("nan")})


def test_landing_edges_predict_where_the_feet_touch_down():
    """The predicted next touchdown x of each foot against where PyBullet's foot lands
    (first contact after the prediction), over a trot-fast run; and the observation group."""
    cpg = {"gait": "trot", "omega_swing_rad_s": 79.07, "omega_stance_rad_s": 40.5, "d_step_m": 0.089, "h_m": 0.226,
           "g_c_m": 0.087, "coupling_strength": 2.0, "x_offset_m": 0.02}
    e = QuadrupedGymEnv(motor_control_mode="CPG", terrain="gaps", terrain_options={"gap_width": 0.1},
                        action_options={"cpg": cpg, "cpg_action": "stride_scale", "cpg_foot_x_offset_m": 0.07},
                        observation_options={"foot_edges": True, "landing_edges": True})
    obs, _ = e.reset(seed=1)
    group = e.observation_layout["landing_edges"]
    action = np.zeros(e.action_space.shape)
    predicted, contact, foot_x = [], [], []
    for _ in range(250):
        predicted.append(e.predicted_touchdown_x())
        obs, *_ = e.step(action)
        contact.append(e.robot.read_state().foot_contact.copy())
        foot_x.append(e.robot.foot_positions_world()[:, 0])
    np.testing.assert_allclose(obs[group], np.clip(edge_distances(e.predicted_touchdown_x(), e.terrain.instance.edges_x(), 1.0), 0, 1),
                               atol=1e-5)
    predicted, contact, foot_x = np.array(predicted), np.array(contact), np.array(foot_x)
    errors = []
    for leg in range(4):
        touchdowns = np.flatnonzero(contact[1:, leg] & ~contact[:-1, leg]) + 1
        for t0 in range(80, 200, 5):
            later = touchdowns[touchdowns > t0]
            if later.size:
                errors.append(predicted[t0, leg] - foot_x[later[0], leg])
    errors = np.abs(errors)
    assert len(errors) > 60
    assert np.median(errors) < 0.035 and np.percentile(errors, 75) < 0.06, np.percentile(errors, [50, 75, 90])
    with pytest.raises(ValueError, match="landing_edges"):
        QuadrupedGymEnv(motor_control_mode="PD", observation_options={"landing_edges": True})
    e.close()


def test_mean_slope_of_the_courses():
    from env.terrain import TerrainConfig

    ramp = TerrainConfig(name="slopes", slope_deg=20.0, ramp_length_m=2.0).sample(np.random.default_rng(0))
    assert ramp.mean_slope_rad(1.0) == 0.0 and ramp.mean_slope_rad(4.0) == 0.0  # start, top
    assert ramp.mean_slope_rad(2.0) == pytest.approx(np.radians(20)) and ramp.mean_slope_rad(5.0) == pytest.approx(
        -np.radians(20))
    stairs = TerrainConfig(name="stairs", stair_height=0.1, stair_depth=0.3, num_stairs=4).sample(
        np.random.default_rng(0))
    assert stairs.mean_slope_rad(2.0) == pytest.approx(np.arctan2(0.1, 0.3))
    assert stairs.mean_slope_rad(2.9) == 0.0  # the landing
    assert stairs.mean_slope_rad(3.6) == pytest.approx(-np.arctan2(0.1, 0.3))
    gaps = TerrainConfig(name="gaps").sample(np.random.default_rng(0))
    assert gaps.mean_slope_rad(1.6) == 0.0


def test_a_trunk_pitched_along_a_ramp_has_not_fallen():
    """The fall test measures pitch against the ground's mean slope (PyBullet: nose up is negative)."""
    slope = np.radians(30)
    e = QuadrupedGymEnv(motor_control_mode="PD", terrain="slopes", terrain_options={"slope_deg": 30.0},
                        task_options={"fall_tilt_rad": 0.4})
    e.reset(seed=0)
    x = 2.5
    e.robot.reset(base_position=np.array([x, 0.0, (x - 1.5) * np.tan(slope) + 0.31 / np.cos(slope)]),
                  base_orientation=pb.getQuaternionFromEuler([0.0, -slope, 0.0]))
    e.sync_state()
    _, _, terminated, _, info = e.step(np.zeros(12))
    assert e.state.base_rpy[1] < -0.4  # beyond the tilt limit in absolute terms
    assert not info["fell"] and not terminated
    # The same pitch on the flat top of the ramp is a fall.
    top = 1.5 + 2.0 + 0.5
    e.robot.reset(base_position=np.array([top, 0.0, 2.0 * np.tan(slope) + 0.31]),
                  base_orientation=pb.getQuaternionFromEuler([0.0, -slope, 0.0]))
    e.sync_state()
    _, _, terminated, _, info = e.step(np.zeros(12))
    assert info["fell"] and terminated
    e.close()


@pytest.mark.parametrize("simulator", ["pybullet", "mujoco"])
def test_a_robot_in_a_pit_stands_and_one_down_a_gap_has_fallen(simulator):
    """The deepest pits of the grid (15 cm stairs, 25° slopes, their floors 1.2-1.7 m down, where
    a robot spawned at the centre climbs out): 2 s standing on the floor, the trunk at its
    standing height over it, and no fall; a trunk put 0.35 m down a 40 cm gap, the highest
    ground beside it at 0, falls on its first step. (A fall test that took z < -0.3 m for a fall
    ended every episode in a pit deeper than 0.6 m on its first step.)"""
    for kind, options in (("pyramid_stairs_pit", {"difficulty": 1.0}), ("pyramid_slopes_pit", {"difficulty": 1.0})):
        e = QuadrupedGymEnv(motor_control_mode="PD", terrain=kind, terrain_options=options, simulator=simulator)
        e.reset(seed=0)
        floor = float(e.terrain.world.height_at(np.zeros((1, 2)))[0])
        assert floor < -1.2
        for _ in range(200):
            _, _, terminated, _, info = e.step(np.zeros(12))
            assert not terminated, f"{kind}: a robot standing on its pit's floor was taken for fallen"
        assert e.state.base_position[2] - floor == pytest.approx(0.27, abs=0.03)
        e.close()
    e = QuadrupedGymEnv(motor_control_mode="PD", terrain="gap", terrain_options={"difficulty": 1.0}, simulator=simulator)
    e.reset(seed=0)
    assert e.terrain.world.height_at(np.array([[1.2, 0.0]]))[0] < -0.9  # the gap ring, 1.0-1.4 m from the centre
    e.robot.reset(base_position=np.array([1.2, 0.0, -0.35]))
    e.sync_state()
    _, _, terminated, _, info = e.step(np.zeros(12))
    assert info["fell"] and terminated
    e.close()


@pytest.mark.parametrize("name, options", [
    ("gaps", {"gap_width": 0.15, "gap_spacing": 0.45, "num_gaps": 3}),
    ("stairs", {"stair_height": 0.08, "stair_depth": 0.27, "num_stairs": 3}),
])
def test_course_edges_are_where_pybullet_finds_the_ground_step(name, options):
    """Every edge of ``edges_x`` is a jump in the ground PyBullet's ray tests find (and nowhere
    between two edges is there one)."""
    e = QuadrupedGymEnv(motor_control_mode="PD", terrain=name, terrain_options=options)
    e.reset(seed=0)
    edges = e.terrain.instance.edges_x()
    assert edges.size == 6  # 3 gaps × 2 rims; 3 steps up + 3 down

    def ground(x):
        hit = pb.rayTest([x, 0.4, 2.0], [x, 0.4, -3.0], physicsClientId=e.robot.client_id)[0]
        return hit[3][2] if hit[0] >= 0 else -np.inf

    for x in edges:
        assert abs(ground(x - 0.01) - ground(x + 0.01)) > 0.05
    for a, b in zip(edges[:-1], edges[1:]):
        xs = np.linspace(a + 0.01, b - 0.01, 7)
        assert np.ptp([ground(x) for x in xs]) < 1e-6
    flat = QuadrupedGymEnv(motor_control_mode="PD", terrain="slopes")
    flat.reset(seed=0)
    assert flat.terrain.instance.edges_x().size == 0
    e.close()
    flat.close()


def test_overspeed_costs_only_the_speed_above_the_clip():
    from env.tasks import penalty_overspeed, reward_progress_clipped

    c = TaskConfig(name="traverse", progress_clip_m_s=0.9)
    for speed, expected in ((0.5, 0.0), (0.9, 0.0), (1.4, -0.25), (-1.0, 0.0)):
        info = _info(base_position=np.array([speed * 0.01, 0.0, 0.3]), previous_base_position=np.zeros(3), dt=0.01)
        assert penalty_overspeed(info, c) == pytest.approx(expected)
        assert reward_progress_clipped(info, c) == pytest.approx(min(speed, 0.9))


def test_foot_edge_counts_feet_in_contact_near_an_edge():
    from env.tasks import penalty_foot_edge

    c = TaskConfig(name="traverse", edge_margin_m=0.04)
    contact = np.array([True, True, False, True])
    near = np.array([0.01, 0.2, 0.0, 0.039])
    assert penalty_foot_edge(_info(foot_contact=contact, foot_edge_distance_m=near), c) == -2.0
    assert penalty_foot_edge(_info(foot_contact=contact), c) == 0.0  # no distances: not weighed
    with pytest.raises(ValueError, match="edge_margin_m"):
        TaskConfig(edge_margin_m=0.0)


def test_foot_edge_in_the_env_fires_when_a_planted_foot_is_at_a_rim():
    """The env's distances come from PyBullet's foot positions: the robot standing with a front
    foot on a gap's rim is penalised, standing in the middle of a platform is not."""
    e = QuadrupedGymEnv(motor_control_mode="PD", terrain="gaps", task="traverse",
                        terrain_options={"gap_width": 0.2, "gap_spacing": 0.8, "num_gaps": 2},
                        task_options={"weights": {"foot_edge": 1.0}})
    e.reset(seed=0)
    rim = e.terrain.instance.edges_x()[0]
    front_x = e.robot.foot_positions_world()[0, 0] - e.state.base_position[0]
    for base_x, expected in ((rim - front_x - 0.02, True), (rim + 0.2 + 0.4, False)):
        e.robot.reset(base_position=np.array([base_x, 0.0, 0.3]))
        e.sync_state()
        hits = []
        for _ in range(30):
            _, _, _, _, info = e.step(np.zeros(12))
            hits.append(info["reward_terms"]["foot_edge"])
        assert (min(hits) < 0) == expected, (base_x, hits)
    e.close()


def test_edge_distances_ahead_and_behind_each_foot():
    from env.observations import edge_distances

    edges = np.array([1.0, 1.2, 1.8, 2.0])
    feet = np.array([0.7, 1.1, 1.9, 2.5])
    d = edge_distances(feet, edges, range_m=1.0)
    np.testing.assert_allclose(d[:4], [0.3, 0.1, 0.1, 1.0])  # ahead; none ahead of the last foot
    np.testing.assert_allclose(d[4:], [1.0, 0.1, 0.1, 0.5])  # behind; none behind the first foot
    np.testing.assert_allclose(edge_distances(feet, edges, range_m=0.2)[:4], [0.2, 0.1, 0.1, 0.2])
    np.testing.assert_array_equal(edge_distances(feet, np.array([]), range_m=0.5), np.full(8, 0.5))
    with pytest.raises(ValueError, match="edge_range_m"):
        ObservationConfig(foot_edges=True, edge_range_m=0.0)


def test_foot_edges_observation_matches_pybullet_feet_and_the_course():
    """The ``foot_edges`` group holds, for PyBullet's foot positions, the distances to the rims
    of the built gaps; it is an option (off by default: the default layout is unchanged)."""
    options = {"gap_width": 0.2, "gap_spacing": 0.6, "num_gaps": 2}
    plain = QuadrupedGymEnv(motor_control_mode="CPG", terrain="gaps", observation="heightmap", terrain_options=options)
    e = QuadrupedGymEnv(motor_control_mode="CPG", terrain="gaps", observation="heightmap", terrain_options=options,
                        observation_options={"foot_edges": True, "edge_range_m": 1.5})
    assert "foot_edges" not in plain.observation_layout
    assert e.observation_space.shape[0] == plain.observation_space.shape[0] + 8
    e.reset(seed=1)
    for _ in range(20):
        e.step(np.zeros(e.action_space.shape))
    edges = e.terrain.instance.edges_x()
    feet_x = e.robot.foot_positions_world()[:, 0]
    got = e.raw_observation[e.observation_layout["foot_edges"]]
    for leg in range(4):
        ahead = edges[edges > feet_x[leg]]
        assert got[leg] == pytest.approx(min(ahead[0] - feet_x[leg], 1.5), abs=1e-9)
        assert got[4 + leg] == pytest.approx(1.5)  # the start platform: no edge behind
    assert e.observation_space.contains(e.step(np.zeros(e.action_space.shape))[0])
    e.close()
    plain.close()


def test_progress_terms_clip_or_track_the_forward_speed():
    """progress_clipped pays the speed up to its clip; progress_tracking peaks at its target and
    pays less for rushing past it (forward speed from the trunk's displacement over the step)."""
    from env.tasks import reward_progress_clipped, reward_progress_tracking

    c = TaskConfig(name="traverse", progress_clip_m_s=1.0, progress_target_m_s=0.8, tracking_sigma_m2_s2=0.25)

    def moved(speed):
        return _info(base_position=np.array([speed * 0.01, 0.0, 0.3]))

    assert reward_progress_clipped(moved(0.5), c) == pytest.approx(0.5)
    assert reward_progress_clipped(moved(1.7), c) == pytest.approx(1.0)
    assert reward_progress_tracking(moved(0.8), c) == pytest.approx(1.0)
    assert reward_progress_tracking(moved(1.3), c) == pytest.approx(np.exp(-0.25 / 0.25))
    assert reward_progress_tracking(moved(1.8), c) < reward_progress_tracking(moved(1.3), c) < 1.0
    assert reward_progress_tracking(moved(0.3), c) == pytest.approx(reward_progress_tracking(moved(1.3), c))
    with pytest.raises(ValueError, match="progress_target_m_s"):
        TaskConfig(progress_target_m_s=float("nan"))


def _trot_channels(frequency: bool) -> dict:
    return {"cpg_action": "stride_scale", "cpg_foot_x_offset_m": 0.07, "initial_phase_noise_rad": 0.0,
            "cpg_frequency_scale_max": 0.4 if frequency else 0.0,
            "cpg": {"gait": "trot", "omega_swing_rad_s": 60.0, "omega_stance_rad_s": 30.0, "coupling_strength": 2.0,
                    "d_step_m": 0.07, "h_m": 0.24}}


def _touchdown_period_s(env, action: np.ndarray, seconds: float = 3.0) -> float:
    """The mean time (s) between PyBullet touchdowns of the front-left foot after a 1 s settle."""
    dt = env.config.control_dt
    touchdowns, before = [], True
    for k in range(int(seconds / dt)):
        _, _, terminated, _, info = env.step(action)
        assert not terminated
        contact = bool(info["foot_contact"][0])
        if contact and not before and k * dt > 1.0:
            touchdowns.append(k * dt)
        before = contact
    return float(np.mean(np.diff(touchdowns)))


def test_frequency_channel_is_neutral_at_zero_and_slows_the_trot_in_pybullet():
    """At a = 0 the frequency channel changes nothing (same targets as without it, to the bit);
    at a = −1 (k = 0.6) the oscillators and PyBullet's foot contacts run at 0.6 times the rate."""
    plain = QuadrupedGymEnv(motor_control_mode="CPG", action_options=_trot_channels(False))
    freq = QuadrupedGymEnv(motor_control_mode="CPG", action_options=_trot_channels(True))
    assert plain.action_space.shape == (8,) and freq.action_space.shape == (12,)
    assert freq.config.action.cpg_channels() == ("stride_scale", "foot_x_offset", "frequency")
    plain.reset(seed=4)
    freq.reset(seed=4)
    rng = np.random.default_rng(0)
    for _ in range(50):
        a = rng.uniform(-0.5, 0.5, 8)
        plain.step(a)
        freq.step(np.concatenate([a, np.zeros(4)]))
        np.testing.assert_array_equal(freq.targets.joint_rows, plain.targets.joint_rows)
    np.testing.assert_array_equal(freq.cpg_network.theta, plain.cpg_network.theta)
    periods, advance = {}, {}
    for k in (0.0, -1.0):
        action = np.concatenate([np.zeros(8), np.full(4, k)])
        freq.reset(seed=5)
        theta0 = freq.cpg_network.theta
        freq.step(action)
        advance[k] = np.mod(freq.cpg_network.theta - theta0, 2 * np.pi)
        freq.reset(seed=5)
        periods[k] = _touchdown_period_s(freq, action)
    # One control step on the trot table (no coupling pull): the phases move 0.6 times as far.
    np.testing.assert_allclose(advance[-1.0], 0.6 * advance[0.0], rtol=1e-6)
    ratio = periods[-1.0] / periods[0.0]
    assert 1 / 0.6 - 0.15 < ratio < 1 / 0.6 + 0.15, periods
    # The landing prediction uses the scaled frequencies too: time to touchdown grows by 1 / 0.6.
    freq.reset(seed=6)
    slow = np.concatenate([np.zeros(8), -np.ones(4)])
    _, t_fast = freq._mapper.touchdowns(np.zeros(12))
    _, t_slow = freq._mapper.touchdowns(slow)
    np.testing.assert_allclose(t_slow, t_fast / 0.6)
    plain.close()
    freq.close()
    with pytest.raises(ValueError, match="cpg_frequency_scale_max"):
        QuadrupedGymEnv(motor_control_mode="CPG", action_options={"cpg_frequency_scale_max": 0.5})  # modulate
    with pytest.raises(ValueError, match="cpg_frequency_scale_max"):
        QuadrupedGymEnv(motor_control_mode="CPG", action_options={"cpg_action": "stride_scale",
                                                                  "cpg_frequency_scale_max": 1.5})


def test_cadence_factor_is_one_up_to_the_unit_stride_then_falls_as_its_power():
    from env.actions import cadence_factor

    assert cadence_factor([0.3, 0.8, 1.0, 0.9], 1.0, 0.5) == 1.0
    assert cadence_factor([1.5] * 4, 1.0, 0.5) == pytest.approx(1 / 1.5)
    assert cadence_factor([1.2, 1.8, 1.5, 1.5], 0.5, 0.5) == pytest.approx(1.5 ** -0.5)
    assert cadence_factor([2.0] * 4, 2.0, 0.5) == 0.5  # the floor
    assert cadence_factor([2.0] * 4, 0.0, 0.5) == 1.0  # off


def _coupled_trot(exponent: float) -> QuadrupedGymEnv:
    options = {**_trot_channels(False), "cpg_cadence_stride_exponent": exponent}
    env = QuadrupedGymEnv(motor_control_mode="CPG", task="traverse", action_options=options)
    env.reset(seed=3)
    return env


def test_stride_cadence_coupling_slows_the_trot_only_past_the_unit_stride_in_pybullet():
    """Up to the unit stride the coupling changes nothing (the same targets to the bit); at a
    stride scale of 1.4 with γ = 1 the oscillators and PyBullet's foot contacts run at about
    1/1.4 of the uncoupled trot's rate, so the same stride is a longer-lasting step."""
    plain, coupled = _coupled_trot(0.0), _coupled_trot(1.0)
    rng = np.random.default_rng(1)
    for _ in range(50):
        a = np.concatenate([rng.uniform(-0.5, 0.0, 4), rng.uniform(-0.5, 0.5, 4)])
        plain.step(a)
        coupled.step(a)
        np.testing.assert_array_equal(coupled.targets.joint_rows, plain.targets.joint_rows)
    long_stride = np.concatenate([np.full(4, 0.4), np.zeros(4)])
    rates = []
    for env in (plain, coupled):
        advance, before = np.zeros(4), env.cpg_network.theta.copy()
        for _ in range(100):
            env.step(long_stride)
            now = env.cpg_network.theta.copy()
            advance += np.mod(now - before, 2 * np.pi)
            before = now
        rates.append(advance / (2 * np.pi) / (100 * env.config.control_dt))
    np.testing.assert_allclose(rates[1] / rates[0], 1 / 1.4, rtol=0.05)
    assert coupled.cpg_network.frequency_scale == pytest.approx(np.full(4, 1 / 1.4))
    periods = [_touchdown_period_s(env, long_stride, seconds=3.0) for env in (plain, coupled)]
    assert periods[1] / periods[0] == pytest.approx(1.4, rel=0.15)
    plain.close()
    coupled.close()
    with pytest.raises(ValueError, match="cpg_cadence_stride_exponent"):
        QuadrupedGymEnv(motor_control_mode="CPG", action_options={"cpg_cadence_stride_exponent": 1.0})  # modulate
    with pytest.raises(ValueError, match="cpg_cadence_stride_exponent"):
        QuadrupedGymEnv(motor_control_mode="CPG", action_options={**_trot_channels(False),
                                                                  "cpg_cadence_stride_exponent": float("nan")})
    with pytest.raises(ValueError, match="cpg_cadence_min"):
        QuadrupedGymEnv(motor_control_mode="CPG", action_options={**_trot_channels(False), "cpg_cadence_min": 0.0})


def test_overspeed_is_free_only_over_the_named_terrains():
    from env.tasks import penalty_overspeed

    c = TaskConfig(name="traverse", progress_clip_m_s=0.9, overspeed_free_terrains=["gaps"])
    assert c.overspeed_free_terrains == ("gaps",)
    fast = dict(base_position=np.array([0.014, 0.0, 0.3]), previous_base_position=np.zeros(3), dt=0.01)
    assert penalty_overspeed(_info(**fast, terrain_section="gaps"), c) == 0.0
    assert penalty_overspeed(_info(**fast, terrain_section="stairs"), c) == pytest.approx(-0.25)
    assert penalty_overspeed(_info(**fast), c) == pytest.approx(-0.25)  # flat ground, or not filled
    with pytest.raises(ValueError, match="unknown terrain kinds"):
        TaskConfig(name="traverse", overspeed_free_terrains=["gap"])


def test_the_env_frees_overspeed_on_the_gaps_run_up_and_not_on_the_join_after():
    """On a fixed-order mixed course the start platform leads to the gaps section (free) and the
    join after it to the stairs (penalised); the trunk is thrown forward at 2 m/s on each."""
    e = QuadrupedGymEnv(motor_control_mode="PD", terrain="mixed", task="traverse",
                        terrain_options={"sections": ["gaps", "stairs", "slopes"], "section_order": "fixed",
                                         "gap_width": 0.2, "join_length_m": 1.5},
                        task_options={"weights": {"progress_clipped": 1.0, "overspeed": 1.0},
                                      "progress_clip_m_s": 0.9, "overspeed_free_terrains": ["gaps"]})
    e.reset(seed=0)
    spans = e.terrain.instance.section_spans()
    terms = {}
    for name, x in (("gaps", spans[0][1] - 0.8), ("stairs", 0.5 * (spans[0][2] + spans[1][1]))):
        assert e.terrain.instance.section_at(x) == name
        pos, orn = pb.getBasePositionAndOrientation(e.robot.uid, physicsClientId=e.robot.client_id)
        pb.resetBasePositionAndOrientation(e.robot.uid, [x, 0.0, pos[2]], orn, physicsClientId=e.robot.client_id)
        pb.resetBaseVelocity(e.robot.uid, [2.0, 0.0, 0.0], [0.0, 0.0, 0.0], physicsClientId=e.robot.client_id)
        e._state = e.robot.read_state()
        _, _, _, _, info = e.step(np.zeros(e.action_space.shape))
        terms[name] = info["reward_terms"]["overspeed"]
    assert terms["gaps"] == 0.0
    assert terms["stairs"] < -0.1
    e.close()


