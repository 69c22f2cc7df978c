"""The planar command sampler and the heading mode: a fixed number is exactly the command; the
shares act on ranges only; the heading mode's yaw rate turns the simulated trunk to the heading."""

import numpy as np
import pytest

from env.quadruped_gym_env import QuadrupedGymEnv
from env.tasks import TaskConfig

SHARES = {"zero_command_share": 0.3, "single_axis_share": 0.5, "edge_share": 0.5, "walk_turn_share": 0.5}


def test_fixed_numbers_are_exactly_the_command_whatever_the_shares():
    task = TaskConfig(name="velocity", command_vx_m_s=0.8, command_vy_m_s=0.2, command_yaw_rad_s=-0.4, **SHARES)
    rng = np.random.default_rng(0)
    assert all(np.array_equal(task.sample_planar(rng), [0.8, 0.2, -0.4]) for _ in range(200))


def test_shares_act_on_the_ranged_axes_only():
    task = TaskConfig(name="velocity", command_vx_m_s=(-0.5, 1.5), command_vy_m_s=0.3, command_yaw_rad_s=(-1, 1),
                      **SHARES)
    rng = np.random.default_rng(1)
    samples = np.array([task.sample_planar(rng) for _ in range(2000)])
    assert np.all(samples[:, 1] == 0.3)  # the fixed vy is never zeroed
    standing = (samples[:, 0] == 0) & (samples[:, 2] == 0)
    assert 0.2 < standing.mean() < 0.4  # the ranged axes stand still at the zero share
    one_axis = (samples[:, 0] == 0) ^ (samples[:, 2] == 0)
    assert one_axis.mean() > 0.2
    assert samples[:, 0].min() >= -0.5 and samples[:, 0].max() <= 1.5


def test_heading_mode_needs_a_heading_and_a_fixed_yaw_overrides_it():
    assert TaskConfig(name="velocity", command_vx_m_s=0.5, command_yaw_rad_s=(-1, 1), command_heading_rad=(-3, 3)).heading_mode
    assert not TaskConfig(name="velocity", command_vx_m_s=0.5, command_yaw_rad_s=0.3, command_heading_rad=1.0).heading_mode
    with pytest.raises(ValueError, match="command_heading_rad"):
        TaskConfig(name="velocity", command_vx_m_s=0.5, command_heading_rad=(2.0, 1.0))
    task = TaskConfig(name="velocity", command_vx_m_s=0.5, command_yaw_rad_s=(-1, 1), command_heading_rad=0.0)
    assert task.heading_yaw_rate(0.5, 0.0) == pytest.approx(0.25)
    assert task.heading_yaw_rate(3.0, -3.0) == pytest.approx(0.5 * (6.0 - 2 * np.pi))  # the short way round
    assert task.heading_yaw_rate(3.0, 0.0) == pytest.approx(1.0)  # clipped to the yaw range


def test_the_heading_modes_yaw_rate_is_the_gain_times_the_simulated_trunks_heading_error():
    """A planar-command env in heading mode: the observation's yaw-rate command is the gain times
    the heading error of the simulated trunk, and the error shrinks as the trunk turns."""
    env = QuadrupedGymEnv(motor_control_mode="CPG", task="velocity",
                          task_options={"command_vx_m_s": 0.0, "command_vy_m_s": 0.0, "command_yaw_rad_s": (-1.0, 1.0),
                                        "command_heading_rad": 1.2, "heading_gain_per_s": 1.0})
    try:
        env.reset(seed=0)
        assert env.heading_target == 1.2
        rate = env.command_now()[2]
        assert rate == pytest.approx(env.config.task.heading_yaw_rate(1.2, env.state.base_rpy[2]))
        yaw0 = env.state.base_rpy[2]
        # the trunk turned by hand to 1.0 rad: the commanded rate shrinks with the error
        env.robot.reset(base_orientation=np.array([0.0, 0.0, np.sin(0.5), np.cos(0.5)]))
        env.sync_state()
        assert env.command_now()[2] == pytest.approx(1.0 * (1.2 - env.state.base_rpy[2]), abs=1e-9)
        assert abs(env.command_now()[2]) < abs(rate) or abs(yaw0 - 1.2) < 0.2
        env.set_command([0.5, 0.0, 0.0])
        assert env.heading_target is None and env.command_now()[2] == 0.0
    finally:
        env.close()


def test_a_command_set_by_hand_holds_where_drawn_ones_are_resampled():
    """With ``command_resample_s`` 0.5 s, the drawn commands change during 3 s; a command given
    at the reset (``load_sb3.py --command``) or set later holds to the end of the episode."""
    env = QuadrupedGymEnv(motor_control_mode="CPG", task="velocity",
                          task_options={"command_vx_m_s": (-0.5, 1.5), "command_vy_m_s": (-0.5, 0.5),
                                        "command_yaw_rad_s": (-1.0, 1.0), "command_resample_s": 0.5})
    try:
        def commands(steps: int) -> set:
            seen = set()
            for _ in range(steps):
                env.step(np.zeros(env.action_space.shape))
                seen.add(tuple(env.command))
            return seen

        env.reset(seed=0)
        assert len(commands(300)) >= 5
        env.reset(seed=0, options={"command": [0.8, 0.0, 0.2]})
        assert commands(300) == {(0.8, 0.0, 0.2)}
        env.reset(seed=1)
        commands(30)
        env.set_command([0.0, 0.3, 0.0])
        assert commands(270) == {(0.0, 0.3, 0.0)}
        env.reset(seed=2)
        assert len(commands(300)) >= 5  # the next episode draws again
    finally:
        env.close()


def test_nothing_in_the_a1_stages_control_path_reads_the_true_geometry():
    """The models/a1 recipe's last stage's env has no geometry helper (no heading assist, edge
    distances, terrain-aware swing); models/terrain's has them; a noisy heightmap differs from the
    true one by its configured noise."""
    import yaml

    from training.recipes import load_recipe, stage_config_of
    from utils.config import make_env_fn

    root = __import__("pathlib").Path(__file__).resolve().parent.parent
    last = load_recipe(root / "recipes" / "a1.yaml").stages[-1].name
    a1 = stage_config_of(f"recipes/a1.yaml:{last}")
    a1["env"]["terrain_options"] = {"rows": 2, "kinds": ["flat", "pyramid_stairs"]}
    terrain = yaml.safe_load((root / "models" / "terrain" / "config.yaml").read_text())
    envs = [make_env_fn(c, 0, 0, None)() for c in (a1, terrain)]
    try:
        assert envs[0].unwrapped.geometry_helpers == ()
        assert {"heading_assist", "terrain_swing", "foot_edges", "landing_edges"} <= set(
            envs[1].unwrapped.geometry_helpers)
    finally:
        for e in envs:
            e.close()
    noisy = QuadrupedGymEnv(motor_control_mode="CPG", terrain="pyramid_stairs", observation="heightmap",
                            terrain_options={"tiles_per_side": 1},
                            observation_options={"heightmap_noise_m": 0.02})
    try:
        obs, _ = noisy.reset(seed=0)
        group = noisy.observation_layout["heightmap"]
        error = obs[group] - noisy.heightmap()
        assert 0.01 < error.std() < 0.03
    finally:
        noisy.close()
    with pytest.raises(ValueError, match="heightmap_noise_m"):
        QuadrupedGymEnv(observation_options={"heightmap_noise_m": -1.0})


def _control_path_queries(monkeypatch, env, steps: int) -> set[str]:
    """The geometry queries ``env`` makes while it plans its targets and runs its controller,
    over ``steps`` control steps at zero action: every method of the world description and the
    terrain instances, the physics back ends' ground queries and PyBullet's ray casts, recorded
    by name when called from inside the control path (outside it, the observation, rewards and
    curriculum may read them)."""
    import inspect

    import pybullet as pb

    from env.mujoco_physics import MujocoPhysics
    from env.pybullet_physics import PyBulletPhysics
    from env.terrain import TerrainInstance, TileTerrainInstance, World

    inside, queries = [False], set()

    def spy(owner, name, original, wrap=lambda f: f):
        def call(*args, **kwargs):
            if inside[0]:
                queries.add(f"{getattr(owner, '__name__', 'pybullet')}.{name}")
            return original(*args, **kwargs)
        monkeypatch.setattr(owner, name, wrap(call))

    for owner in (World, TerrainInstance, TileTerrainInstance):
        for name, member in vars(owner).items():
            if isinstance(member, staticmethod):
                spy(owner, name, member.__func__, staticmethod)
            elif inspect.isfunction(member) and name != "__init__":
                spy(owner, name, member)
    for owner in (PyBulletPhysics, MujocoPhysics):
        for name in ("terrain_height", "ground_heights"):
            spy(owner, name, getattr(owner, name))
    for name in ("rayTest", "rayTestBatch"):
        spy(pb, name, getattr(pb, name))

    def within(method):
        def call(*args, **kwargs):
            inside[0] = True
            try:
                return method(*args, **kwargs)
            finally:
                inside[0] = False
        return call

    base = env.unwrapped
    base._plan, base._run_controller = within(base._plan), within(base._run_controller)
    for seed in range(3):
        env.reset(seed=seed)
        for _ in range(steps):
            _, _, terminated, truncated, _ = env.step(np.zeros(env.action_space.shape))
            if terminated or truncated:
                break
    return queries


def test_the_a1_stages_control_path_makes_no_geometry_query(monkeypatch):
    """Measured, not declared: with every ground query spied on, the models/a1 recipe's last stage
    plans and controls 3 episodes on stairs and stepping stones without one (its observation and
    rewards still read the world); models/terrain's terrain-aware swing is caught doing it (ray
    casts each step), so the spy sees what it is meant to. Helpers that read the geometry once per
    world (the footholds' keep-out intervals) or none at all (the heading assist's course line)
    are what the declared ``geometry_helpers`` check above covers."""
    import yaml

    from training.recipes import load_recipe, stage_config_of
    from utils.config import make_env_fn

    root = __import__("pathlib").Path(__file__).resolve().parent.parent
    last = load_recipe(root / "recipes" / "a1.yaml").stages[-1].name
    a1 = stage_config_of(f"recipes/a1.yaml:{last}")
    a1["env"]["terrain_options"] = {"rows": 3, "kinds": ["pyramid_stairs", "stepping_stones"]}
    terrain = yaml.safe_load((root / "models" / "terrain" / "config.yaml").read_text())
    env = make_env_fn(a1, 0, 0, None)()
    try:
        assert _control_path_queries(monkeypatch, env, 150) == set()
    finally:
        env.close()
    env = make_env_fn(terrain, 0, 0, None)()
    try:
        assert _control_path_queries(monkeypatch, env, 150)
    finally:
        env.close()


@pytest.mark.slow
def test_a_resampled_episodes_tracking_error_is_measured_against_each_command_in_force():
    """models/omni over 9 s with a new command every 3 s: the episode's error is the mean of its
    segments', each segment's mean simulated velocity against the command drawn for it, not
    against the first command alone."""
    from pathlib import Path

    from evaluation.replay import LoadedPolicy, planar_errors, replay_config
    from evaluation.rollouts import policy_episode
    from utils.config import deep_merge, make_env_fn

    root = Path(__file__).resolve().parent.parent
    policy = LoadedPolicy(root / "models" / "omni")
    config = deep_merge(replay_config(policy.config, start_noise="mild"),
                        {"env": {"max_episode_steps": 900, "task_options": {"command_resample_s": 3.0}}})
    env = make_env_fn(config, 0, 6000, None)()
    try:
        log = policy_episode(env, policy.act, 6001, record=False)
    finally:
        env.close()
    segments = log["segments"]
    assert len(segments) == 3 and len({tuple(np.round(s["command"], 3)) for s in segments}) == 3
    for seg in segments:
        assert seg["steps_measured"] >= 150
        assert np.allclose(seg["error"], np.abs(np.array(seg["velocity"]) - seg["command"]))
    error = planar_errors(log)["planar_error"]
    assert error == pytest.approx(np.mean([s["error"] for s in segments], axis=0).tolist())
    against_first = np.abs(np.array(log["settled_velocity"]) - segments[0]["command"])
    assert max(error) < 0.3 and max(against_first) > max(error)


def test_a_course_replay_of_a_planar_policy_holds_the_courses_heading_by_command():
    """``evaluation.replay.heading_command`` (the terrain table's course command for a planar
    policy): vx 0.8 and vy 0 held all episode, and a trunk turned 0.6 rad off the course gets a
    yaw-rate command of −gain × 0.6 back to it; a forward-speed policy is refused."""
    import pybullet as pb

    from evaluation.replay import heading_command, replay_config
    from utils.config import load_yaml, make_env_fn

    config = heading_command(replay_config(load_yaml("models/omni/config.yaml"), "stairs"), 0.8)
    env = make_env_fn(config, 0, 0, None)()
    base = env.unwrapped
    try:
        env.reset(seed=1)
        assert base.config.task.heading_mode
        base.robot.reset(base_position=base.state.base_position.copy(),
                         base_orientation=pb.getQuaternionFromEuler([0.0, 0.0, 0.6]))
        base.sync_state()
        for _ in range(150):
            env.step(np.zeros(env.action_space.shape))
        vx, vy, wz = base.command_now()
        yaw = base.state.base_rpy[2]
        assert (vx, vy) == (0.8, 0.0)
        assert wz == pytest.approx(-base.config.task.heading_gain_per_s * yaw, abs=1e-6) and abs(yaw) > 0.1
    finally:
        env.close()
    with pytest.raises(ValueError, match="planar-command policy"):
        heading_command(load_yaml("models/stairs/config.yaml"), 0.8)
