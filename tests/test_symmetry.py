"""Mirror symmetry (env/symmetry.py, training/auxiliary_ppo.py): the maps are checked against what
PyBullet does with mirrored states and actions, the PPO term against its definition and by
what a few updates do with it."""

from __future__ import annotations

import numpy as np
import pytest

from env import a1
from env.quadruped_gym_env import QuadrupedGymEnv
from env.symmetry import (JOINT_SIGNS, MIRROR_LEG, SignedPermutation, action_mirror, env_mirrors, gait_is_symmetric,
                          heightmap_mirror, per_channel, per_leg)
from training.recipes import resolved_config
from utils.config import ROOT, deep_merge, env_kwargs, make_env_fn


def _env(config: str, **changes) -> QuadrupedGymEnv:
    """The env of a config file or recipe stage (``configs/ppo.yaml``, ``recipes/omni.yaml:omni_slow``;
    with ``changes`` merged into its keyword arguments), a planar command held for the whole episode."""
    kwargs = deep_merge(env_kwargs(resolved_config(ROOT / config if config.endswith(".yaml") else config)), changes)
    if "command_vx_m_s" in (kwargs.get("task_options") or {}):
        kwargs["task_options"] = dict(kwargs["task_options"], command_resample_s=None)
    return QuadrupedGymEnv(**kwargs)


# ----------------------------------------------------------------- pure maps
def test_signed_permutations_apply_as_their_matrix_and_refuse_non_permutations():
    p = SignedPermutation(np.array([2, 0, 1]), np.array([1.0, -1.0, 1.0]))
    x = np.array([0.5, -2.0, 3.0])
    np.testing.assert_allclose(p(x), [3.0, -0.5, -2.0])
    np.testing.assert_allclose(p.matrix() @ x, p(x))
    with pytest.raises(ValueError, match="signed permutation"):
        SignedPermutation(np.array([0, 0, 1]), np.ones(3))


def test_the_mirror_swaps_left_and_right_legs_and_negates_abduction_and_step_direction():
    joints = per_leg(JOINT_SIGNS)
    q = np.arange(12, dtype=float) + 1  # FR 1-3, FL 4-6, RR 7-9, RL 10-12
    np.testing.assert_allclose(joints(q), [-4, 5, 6, -1, 2, 3, -10, 11, 12, -7, 8, 9])
    cpg = action_mirror("CPG", ("mu", "omega", "step_direction"))
    a = np.arange(12, dtype=float) + 1
    np.testing.assert_allclose(cpg(a), [2, 1, 4, 3, 6, 5, 8, 7, -10, -9, -12, -11])
    np.testing.assert_allclose(action_mirror("CARTESIAN_PD")(a), [4, -5, 6, 1, -2, 3, 10, -11, 12, 7, -8, 9])
    assert MIRROR_LEG.tolist() == [a1.LEG_NAMES.index(n) for n in ("FL", "FR", "RL", "RR")]


@pytest.mark.parametrize("config", ["recipes/omni.yaml:omni_slow", "recipes/terrain.yaml:distill", "configs/ppo.yaml", "configs/slopes.yaml"])
def test_every_mirror_is_its_own_inverse(config):
    """Mirroring twice gives the state back: M² = I for every observation layout and action space used."""
    env = _env(config)
    try:
        for m in env_mirrors(env):
            np.testing.assert_allclose(m.matrix() @ m.matrix(), np.eye(m.size))
    finally:
        env.close()


def test_gaits_with_a_mirror_and_without():
    """A gait has a mirror when swapping its left and right legs only shifts its phase table."""
    assert [g for g in ("trot", "walk", "pace", "bound", "pronk", "gallop") if gait_is_symmetric(g)] == \
        ["trot", "walk", "pace", "bound", "pronk"]
    with pytest.raises(ValueError, match="gallop"):
        action_mirror("CPG", ("mu", "omega"), gait="gallop")
    with pytest.raises(ValueError, match="CPG action channels"):
        action_mirror("CPG", ("mu", "wings"))


def test_the_heightmap_mirror_needs_a_grid_symmetric_in_y():
    gx, gy = np.meshgrid([0.0, 0.3], [-0.13, 0.0, 0.13], indexing="ij")
    points = np.stack([gx.ravel(), gy.ravel()], axis=1)
    m = heightmap_mirror(points)
    np.testing.assert_allclose(points[m.index] * [1, -1], points)
    with pytest.raises(ValueError, match="not symmetric"):
        heightmap_mirror(points + [0.0, 0.05])


# ------------------------------------------------------------- against PyBullet
def test_mirrored_joint_angles_put_each_foot_at_its_twins_mirror_image_in_pybullet():
    """Random joint angles and their mirror, PyBullet's forward kinematics (the feet's link
    positions with the trunk at the origin): each foot lands at (x, −y, z) of its twin."""
    env = _env("configs/ppo.yaml")
    rng = np.random.default_rng(3)
    lower, upper = a1.limits_for_all_joints()
    try:
        env.reset(seed=0)
        for _ in range(5):
            q = rng.uniform(lower + 0.1, upper - 0.1)
            feet = []
            for angles in (q, per_leg(JOINT_SIGNS)(q)):
                env.robot.reset(joint_position=angles, base_position=np.array([0.0, 0.0, 1.0]))
                feet.append(env.robot.foot_positions_world() - [0.0, 0.0, 1.0])
            np.testing.assert_allclose(feet[1], feet[0][MIRROR_LEG] * [1, -1, 1], atol=1e-6)
    finally:
        env.close()


def _twin_errors(config: str, command, action_of, steps: int = 100, action_mirror_map=None, changes=None):
    """Env A from a seeded reset, env B in A's mirror state (joints, CPG phases, the command); A
    acts ``action_of(k)``, B its mirror, for ``steps`` control steps. Per observation group, the
    largest |obs_B − M_o(obs_A)|, and the largest |y_A + y_B| of the trunks (m)."""
    a_env, b_env = _env(config, **(changes or {})), _env(config, **(changes or {}))
    m_obs, m_act = env_mirrors(a_env)
    m_act = m_act if action_mirror_map is None else action_mirror_map
    try:
        command = np.asarray(command, dtype=float)
        mirrored = command * ([1.0, -1.0, -1.0] if command.size == 3 else [1.0])
        a_env.reset(seed=3, options={"command": command})
        b_env.reset(seed=3, options={"command": mirrored})
        if a_env.cpg_network is not None:
            b_env.cpg_network.reset(theta=a_env.cpg_network.theta[MIRROR_LEG], r=a_env.cpg_network.r[MIRROR_LEG])
        b_env.robot.reset(joint_position=per_leg(JOINT_SIGNS)(a_env.state.joint_position),
                          base_position=np.asarray(a_env.state.base_position) * [1, -1, 1])
        b_env.sync_state()
        errors, y = np.zeros(m_obs.size), 0.0
        for k in range(steps):
            action = action_of(k)
            obs_a, *_ = a_env.step(action)
            obs_b, *_ = b_env.step(m_act(action))
            errors = np.maximum(errors, np.abs(obs_b - m_obs(obs_a)))
            y = max(y, abs(a_env.state.base_position[1] + b_env.state.base_position[1]))
        return {name: float(errors[s].max()) for name, s in a_env.observation_layout.items()}, y
    finally:
        a_env.close()
        b_env.close()


SMOOTH_GROUPS = ("joint_position", "base_rpy", "base_linear_velocity", "previous_action", "cpg_r", "cpg_theta",
                 "command")


def test_a_mirrored_state_and_action_walk_the_mirror_image_of_a_steered_trot():
    """the omni recipe's omni_slow stage (steering prior, Raibert feedback), a command turning right while
    walking and side-stepping left, one constant action with a different step direction per leg:
    the mirror twin walks the mirror path for 1 s (trunk y within 1 cm, joint angles within
    0.06 rad; measured 3 mm, 0.024 rad), and with the step direction left un-negated it does not
    (measured 0.23 m, 0.19 rad)."""
    action = np.r_[np.full(4, -0.3), np.full(4, -0.2), [0.3, -0.2, 0.1, 0.4]]
    errors, y = _twin_errors("recipes/omni.yaml:omni_slow", (0.6, 0.2, -0.5), lambda k: action)
    assert y < 0.01, y
    assert errors["joint_position"] < 0.06 and errors["base_rpy"] < 0.03 and errors["base_linear_velocity"] < 0.1, errors
    assert max(errors[g] for g in SMOOTH_GROUPS if g not in ("joint_position", "base_rpy", "base_linear_velocity")) < 1e-6
    env = _env("recipes/omni.yaml:omni_slow")
    unsigned = per_channel([1.0] * len(env.config.action.cpg_channels()))
    env.close()
    errors, y = _twin_errors("recipes/omni.yaml:omni_slow", (0.6, 0.2, -0.5), lambda k: action, action_mirror_map=unsigned)
    assert y > 0.05 and errors["joint_position"] > 0.1, (y, errors)


def test_the_heightmap_and_edge_distances_mirror_on_a_mixed_course():
    """models/stairs' observation (13 x 3 heightmap, foot and landing edges) on the mixed
    course: the twin's heightmap, edge distances and CPG states are the mirror of the original's
    along 1 s of a trot with varying actions."""
    rng = np.random.default_rng(0)
    actions = rng.uniform(-0.4, 0.4, (100, 16))
    errors, y = _twin_errors("recipes/terrain.yaml:distill", 0.8, lambda k: actions[k])
    assert y < 0.01, y
    assert errors["heightmap"] < 0.02 and errors["foot_edges"] < 0.02 and errors["landing_edges"] < 0.02, errors
    assert errors["joint_position"] < 0.06, errors


def test_the_height_samples_around_the_feet_mirror_on_a_mixed_course():
    """The same twins with two rings of height samples around each foot: the twin's samples are
    the mirror of the original's (legs swapped, each ring read the other way round)."""
    rng = np.random.default_rng(1)
    actions = rng.uniform(-0.4, 0.4, (100, 16))
    rings = {"observation_options": {"foot_heights_rings_m": [0.08, 0.16], "foot_heights_ring_points": 6}}
    errors, y = _twin_errors("recipes/terrain.yaml:distill", 0.8, lambda k: actions[k], changes=rings)
    assert y < 0.01 and errors["foot_heights"] < 0.02, (y, errors)
    env = _env("recipes/terrain.yaml:distill", **rings)
    try:
        m_obs, _ = env_mirrors(env)
        group = env.observation_layout["foot_heights"]
        assert group.stop - group.start == 4 * 13
        within = m_obs.index[group][:13] - group.start
        assert within[0] == 13 * 1  # FR's point under the foot comes from FL's
        assert (within - 13).tolist() == [0, 1, 6, 5, 4, 3, 2, 7, 12, 11, 10, 9, 8]
    finally:
        env.close()


def test_the_landing_heights_mirror_on_a_mixed_course():
    """The same twins with the height samples at each foot's predicted touchdown and on a ring
    around it: the twin's samples are the mirror of the original's."""
    rng = np.random.default_rng(2)
    actions = rng.uniform(-0.4, 0.4, (100, 16))
    landing = {"observation_options": {"landing_heights": True, "landing_heights_rings_m": [0.08],
                                       "foot_heights_ring_points": 6}}
    errors, y = _twin_errors("recipes/terrain.yaml:distill", 0.8, lambda k: actions[k], changes=landing)
    assert y < 0.01 and errors["landing_heights"] < 0.02, (y, errors)
    env = _env("recipes/terrain.yaml:distill", **landing)
    try:
        m_obs, _ = env_mirrors(env)
        group = env.observation_layout["landing_heights"]
        assert group.stop - group.start == 4 * 7
        within = m_obs.index[group][:7] - group.start
        assert (within - 7).tolist() == [0, 1, 6, 5, 4, 3, 2]
    finally:
        env.close()


# ------------------------------------------------------------- the PPO term
def _model(config: dict, weight: float, seed: int = 0):
    import torch
    from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

    from training.auxiliary_ppo import AuxiliaryPPO

    torch.set_num_threads(1)
    venv = VecNormalize(DummyVecEnv([make_env_fn(config, i, seed, None) for i in range(2)]), norm_reward=False)
    model = AuxiliaryPPO("MlpPolicy", venv, n_steps=32, batch_size=64, n_epochs=4, seed=seed, learning_rate=1e-3,
                         policy_kwargs={"net_arch": {"pi": [32], "vf": [32]}, "log_std_init": -1.0})
    model.set_symmetry(*env_mirrors(venv.venv.envs[0]), weight)
    return model


def _omni_config() -> dict:
    config = deep_merge(resolved_config("recipes/omni.yaml:omni_slow"), {"env": {"max_episode_steps": 40}})
    del config["training"]["critic_warmup_steps"]  # how that stage started, not what these tests train
    return config


def test_mirrored_inputs_are_the_normalised_mirror_of_the_raw_observation():
    """What the term feeds the actor: normalise(M_o · raw) under the running statistics."""
    import torch

    model = _model(_omni_config(), 1.0)
    model.learn(64)
    venv = model.get_vec_normalize_env()
    raw = np.array([venv.venv.envs[0].unwrapped.raw_observation, venv.get_original_obs()[1]])
    m_obs, _ = env_mirrors(venv.venv.envs[0])
    got = model.mirror_observations(torch.as_tensor(venv.normalize_obs(raw), dtype=torch.float32)).numpy()
    np.testing.assert_allclose(got, venv.normalize_obs(m_obs(raw)), atol=1e-4)


def test_the_symmetry_term_makes_a_fresh_actor_symmetric():
    """An actor made lopsided (random output weights, SB3's own start is near zero and so near
    symmetric): updates with the term at weight 1 shrink it at least fivefold on the rollout's
    states, where PPO alone leaves it within a factor of two."""
    import torch

    def term(model):
        with torch.no_grad():
            obs = torch.as_tensor(model.rollout_buffer.observations.reshape(-1, model.observation_space.shape[0]))
            return model.symmetry_loss(obs).item()

    losses = {}
    for weight in (0.0, 1.0):
        model = _model(_omni_config(), weight)
        with torch.no_grad():
            torch.manual_seed(1)
            model.policy.action_net.weight.normal_(0.0, 0.3)
        model.learn(64)
        first = term(model)
        model.learn(1024, reset_num_timesteps=False)
        losses[weight] = (first, term(model))
    assert losses[1.0][1] < losses[1.0][0] / 5, losses
    assert losses[0.0][1] > losses[0.0][0] / 2, losses


def test_the_straight_states_term_is_the_term_on_the_straight_command_states_alone():
    """``states: straight``: of normalised observations it keeps those whose raw command has
    vy = ω = 0 (standing still included) and is the full term on them; a batch without one
    gives 0."""
    import torch

    model = _model(_omni_config(), 1.0)
    model.learn(64)
    venv = model.get_vec_normalize_env()
    env = venv.venv.envs[0].unwrapped
    command = env.observation_layout["command"]
    raw = np.repeat(env.raw_observation[None], 5, axis=0)
    raw[:, command] = [(0.5, 0.0, 0.0), (0.0, 0.0, 0.0), (0.5, 0.1, 0.0), (0.5, 0.0, 0.2), (-0.3, 0.0, 0.0)]
    obs = torch.as_tensor(venv.normalize_obs(raw), dtype=torch.float32)
    with torch.no_grad():
        everywhere = [model.symmetry_loss(obs[i:i + 1]).item() for i in range(5)]
        model.set_symmetry(*env_mirrors(env), 1.0, straight_index=(command.start + 1, command.start + 2))
        assert model.straight_mask(obs).tolist() == [True, True, False, False, True]
        assert model.symmetry_loss(obs).item() == pytest.approx(np.mean([everywhere[i] for i in (0, 1, 4)]), rel=1e-5)
        assert model.symmetry_loss(obs[2:4]).item() == 0.0
    assert min(everywhere) > 0


def _train_config(**symmetry) -> dict:
    return deep_merge(_omni_config(), {
        "hyperparams": {"n_steps": 32, "batch_size": 64, "n_epochs": 1},
        "training": {"seed": 0, "timesteps": 64, "n_envs": 2, "vec": "dummy", "checkpoint_freq": 64, "init_from": None,
                     "eval_freq": 10 ** 6, "eval_episodes": 1, "symmetry": {"weight": 0.5, **symmetry}}})


def test_a_symmetric_run_saves_a_plain_ppo_model_and_resumes_with_its_term(tmp_path):
    from stable_baselines3 import PPO

    from training.trainer import train

    run = tmp_path / "run"
    assert train(_train_config(), run, resuming=False, progress=False).total_steps == 64
    assert type(PPO.load(str(run / "model.zip"))) is PPO
    assert train(_train_config(), run, resuming=True, progress=False).total_steps == 128
    straight = tmp_path / "straight"
    assert train(_train_config(states="straight"), straight, resuming=False, progress=False).total_steps == 64


@pytest.mark.parametrize("change, match", [
    ({"algo": "sac"}, "training.symmetry: it is for PPO"),
    ({"training": {"symmetry": {"weight": -1}}}, "training.symmetry: symmetry weight"),
    ({"training": {"symmetry": {"wieght": 1}}}, "unknown symmetry keys"),
    ({"training": {"symmetry": {"states": "curved"}}}, "symmetry states must be 'all' or 'straight'"),
    ({"env": {"action_options": {"cpg": {"gait": "gallop"}}}}, "gallop"),
])
def test_the_trainer_refuses_what_the_symmetry_term_cannot_do(tmp_path, change, match):
    from training.trainer import train

    with pytest.raises(ValueError, match=match):
        train(deep_merge(_train_config(), change), tmp_path / "run", resuming=False, progress=False)
    assert not (tmp_path / "run" / "model.zip").exists()


# ------------------------------------------------- the env's command mirror
def _mirror_env(on: bool) -> QuadrupedGymEnv:
    return _env("recipes/omni.yaml:omni_slow", mirror_right_commands=on)


def test_turns_right_splits_the_command_space_in_two_mirror_halves():
    from env.symmetry import turns_right

    assert [turns_right(c) for c in ((0.6, 0, -0.6), (0.6, 0, 0.6), (0, -0.5, 0), (0, 0.5, 0), (1, 0, 0), (0, 0, 0),
                                     (-0.3, 0.2, -0.5), (0.5, -0.3, 0.1))] == \
        [True, False, True, False, False, False, True, False]


def test_mirror_right_commands_shows_the_policy_the_mirror_world_and_mirrors_its_actions_back():
    """The same seed and a right-turning command with and without the mirror: the mirrored env
    acting a and the plain one acting M_a(a) are the same simulation to the bit, the mirrored
    env's observations are M_o of the plain one's (a command turning left, ω > 0); with a
    left-turning command the two envs are one."""
    rng = np.random.default_rng(0)
    actions = rng.uniform(-0.5, 0.5, (30, 12))
    mirrored, plain = _mirror_env(True), _mirror_env(False)
    m_obs, m_act = env_mirrors(plain)
    try:
        for command, flipped in (((0.6, 0.1, -0.6), True), ((0.6, 0.1, 0.6), False)):
            obs_m, _ = mirrored.reset(seed=4, options={"command": command})
            obs_p, _ = plain.reset(seed=4, options={"command": command})
            assert mirrored.mirrored is flipped and not plain.mirrored
            for a in actions:
                np.testing.assert_array_equal(obs_m, m_obs(obs_p) if flipped else obs_p)
                obs_m, *_ = mirrored.step(a)
                obs_p, *_ = plain.step(m_act(a) if flipped else a)
            np.testing.assert_array_equal(mirrored.state.base_position, plain.state.base_position)
            if flipped:
                assert obs_m[mirrored.observation_layout["command"]][2] > 0
    finally:
        mirrored.close()
        plain.close()


def test_a_new_command_mirrors_from_the_next_observation_on():
    """Teleop sets the command between steps: the action for the observation already returned
    is read in that observation's world, the next observation is in the new one's."""
    env = _mirror_env(True)
    try:
        env.reset(seed=1, options={"command": (0.5, 0.0, 0.5)})
        env.set_command((0.5, 0.0, -0.5))
        assert not env.mirrored
        env.step(np.zeros(12))
        assert env.mirrored
    finally:
        env.close()


def test_mirror_right_commands_needs_a_planar_command():
    with pytest.raises(ValueError, match="mirror_right_commands needs a planar velocity command"):
        QuadrupedGymEnv(motor_control_mode="CPG", task="velocity", mirror_right_commands=True)


def test_an_export_of_a_mirror_policy_writes_down_the_mirror(tmp_path):
    """policy.json of a run with mirror_right_commands holds the maps the env applies, so a
    controller outside the repo can do what the env does."""
    import json

    from evaluation.export import describe
    config = resolved_config("recipes/omni.yaml:omni_mirror")
    model = _model(deep_merge(config, {"env": {"max_episode_steps": 40}}), 0.0)
    env = _mirror_env(True)
    try:
        d = json.loads(json.dumps(describe(tmp_path, config, model, model.get_vec_normalize_env(), env), default=float))
        m_obs, m_act = env_mirrors(env)
    finally:
        env.close()
    mirror = d["mirror_right_commands"]
    assert mirror["observation_index"] == m_obs.index.tolist() and mirror["action_sign"] == m_act.sign.tolist()
    assert "yaw rate < 0" in mirror["rule"]


def test_mirror_straight_share_walks_that_share_of_straight_commands_in_the_mirror_world():
    """Straight commands (vy = ω = 0) are mirrored in about the share asked for, drawn per
    command; right turns always, left turns never; the share needs the mirror on."""
    env = _env("recipes/omni.yaml:omni_mirror", mirror_straight_share=0.5)
    try:
        straight = [env.reset(seed=s, options={"command": (0.5, 0.0, 0.0)}) and env.mirrored for s in range(40)]
        assert 10 <= sum(straight) <= 30, sum(straight)
        assert all(env.reset(seed=s, options={"command": (0.5, 0.0, -0.3)}) and env.mirrored for s in range(5))
        assert not any(env.reset(seed=s, options={"command": (0.5, 0.1, 0.3)}) and env.mirrored for s in range(5))
    finally:
        env.close()
    with pytest.raises(ValueError, match="mirror_straight_share mirrors straight commands"):
        QuadrupedGymEnv(motor_control_mode="CPG", task="velocity", mirror_straight_share=0.5)
    with pytest.raises(ValueError, match=r"mirror_straight_share must lie in \[0, 1\]"):
        _env("recipes/omni.yaml:omni_mirror", mirror_straight_share=1.5)
