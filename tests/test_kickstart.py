"""Kickstarting (utils/kickstart.py): PPO anchored to teachers' actions on the states it visits."""

from __future__ import annotations

import numpy as np
import pytest
from stable_baselines3.common.callbacks import BaseCallback, CallbackList

from utils.kickstart import KickstartConfig, KickstartPPO, TeacherLabels
from utils.training import ROOT, deep_merge, load_yaml, make_env_fn

STAIRS = ROOT / "models" / "stairs"
FLAT = ROOT / "models" / "flat_nominal"


def _model(config, n_envs=2, n_steps=32, seed=0, lr=1e-3):
    import torch
    from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

    torch.set_num_threads(1)
    venv = VecNormalize(DummyVecEnv([make_env_fn(config, i, seed, None) for i in range(n_envs)]), norm_reward=False)
    return KickstartPPO("MlpPolicy", venv, n_steps=n_steps, batch_size=64, n_epochs=4, seed=seed, learning_rate=lr,
                        policy_kwargs={"net_arch": {"pi": [32], "vf": [32]}})


class _Recorder(BaseCallback):
    """The raw observations each label should be of, and the labels before the update flattens them."""

    def __init__(self):
        super().__init__()
        self.raw, self.labels, self.resets = [], [], 0

    def _on_training_start(self):
        self.raw.append(self.training_env.get_original_obs().copy())

    def _on_step(self):
        self.raw.append(self.training_env.get_original_obs().copy())
        self.resets += int(np.sum(self.locals["dones"]))
        return True

    def _on_rollout_end(self):
        self.labels.append(self.model.rollout_buffer.labels.copy())


def test_labels_are_the_teachers_actions_on_the_states_stored_beside_them():
    """Row k of the buffer holds the teacher's action on the state acted on at step k, resets included."""
    from utils.evaluation import LoadedPolicy

    config = deep_merge(load_yaml(STAIRS / "config.yaml"), {"env": {"max_episode_steps": 30}})
    model = _model(config)
    labels, recorder = TeacherLabels(KickstartConfig({"default": "models/stairs"}), ROOT), _Recorder()
    model.learn(192, callback=CallbackList([labels, recorder]))
    assert recorder.resets >= 4, "the rollouts should cross episode ends"
    teacher = LoadedPolicy(STAIRS)
    low, high = model.action_space.low, model.action_space.high
    for r, buffer_labels in enumerate(recorder.labels):
        for k in range(model.n_steps):
            raw = recorder.raw[r * model.n_steps + k]
            expected = [np.clip(teacher.act(raw[i]), low, high) for i in range(model.n_envs)]
            np.testing.assert_allclose(buffer_labels[k], expected, rtol=0, atol=1e-6)
    assert len(recorder.labels) == 3 and labels.teacher_counts == {"default": 192 + 2}


def _buffer_error(model) -> float:
    """MSE between the actor's action mean and the labels on the last rollout's states."""
    import torch

    buffer = model.rollout_buffer
    with torch.no_grad():
        mean = model.policy.get_distribution(torch.as_tensor(buffer.observations)).distribution.mean.numpy()
    return float(np.mean((mean - buffer.labels) ** 2))


def test_the_anchor_pulls_a_fresh_actor_towards_the_teacher():
    """From random weights, six updates with the anchor bring the actor's action mean close to the
    teacher's on the states it visits; PPO's own update (weight 0) from the same start does not."""
    config = deep_merge(load_yaml(FLAT / "config.yaml"), {"env": {"max_episode_steps": 200}})
    errors = {}
    for weight in (0.0, 5.0):
        model = _model(config, n_steps=64, lr=3e-3)
        model.learn(6 * 128, callback=TeacherLabels(KickstartConfig({"default": "models/flat_nominal"},
                                                                    weight=weight), ROOT))
        errors[weight] = _buffer_error(model)
        assert model.logger.name_to_value["train/anchor_weight"] == weight
    assert errors[5.0] < 0.4 * errors[0.0], errors


def test_the_weight_decays_linearly_and_bad_settings_are_refused():
    c = KickstartConfig({"stairs": "models/stairs"}, weight=2.0, decay_steps=1000)
    assert [c.weight_at(s) for s in (0, 250, 1000, 5000)] == [2.0, 1.5, 0.0, 0.0]
    assert KickstartConfig({"stairs": "x"}, weight=0.5).weight_at(10 ** 9) == 0.5
    for bad, match in (({"teachers": {"lava": "x"}}, "unknown kickstart teacher"),
                       ({"teachers": {}}, "must map"),
                       ({"teachers": {"gaps": "x"}, "weight": float("nan")}, "weight"),
                       ({"teachers": {"gaps": "x"}, "weight": -1}, "weight"),
                       ({"teachers": {"gaps": "x"}, "decay_steps": -5}, "decay_steps"),
                       ({"teachers": {"gaps": "x"}, "teacher_lag_m": 2.0}, "teacher_lag_m"),
                       ({"teachers": {"gaps": "x"}, "weigth": 1.0}, "unknown kickstart keys")):
        with pytest.raises(ValueError, match=match):
            KickstartConfig.from_dict(bad)


def _train_config(**kickstart):
    config = deep_merge(load_yaml(STAIRS / "config.yaml"), {
        "env": {"max_episode_steps": 40},
        "hyperparams": {"n_steps": 32, "batch_size": 64, "n_epochs": 1},
        "training": {"seed": 0, "timesteps": 64, "n_envs": 2, "vec": "dummy", "checkpoint_freq": 64, "init_from": None,
                     "eval_freq": 10 ** 6, "eval_episodes": 1,
                     "kickstart": {"teachers": {"default": "models/stairs"}, "weight": 1.0, **kickstart}}})
    config.pop("curriculum", None)
    return config


def test_a_kickstarted_run_saves_a_plain_ppo_model_and_resumes(tmp_path):
    from stable_baselines3 import PPO
    from stable_baselines3.common.buffers import RolloutBuffer

    from utils.evaluation import LoadedPolicy
    from utils.trainer import train

    run = tmp_path / "run"
    first = train(_train_config(decay_steps=1000), run, resuming=False, progress=False)
    assert first.status == "finished" and first.total_steps == 64
    plain = PPO.load(str(run / "model.zip"))
    assert type(plain) is PPO and plain.rollout_buffer_class is RolloutBuffer
    LoadedPolicy(run).act(np.zeros(plain.observation_space.shape, dtype=np.float32))
    second = train(_train_config(decay_steps=1000), run, resuming=True, progress=False)
    assert second.total_steps == 128


@pytest.mark.parametrize("change, match", [
    ({"algo": "sac"}, "kickstart is for PPO with vec: dummy"),
    ({"training": {"vec": "subproc"}}, "kickstart is for PPO with vec: dummy"),
    ({"training": {"kickstart": {"teachers": {"default": "models/slopes"}}}}, "kickstart teacher default: .*expects"),
    ({"training": {"kickstart": {"teachers": {"default": "models/none"}}}}, "kickstart teacher default"),
    ({"training": {"kickstart": {"weight": "heavy"}}}, "training.kickstart"),
])
def test_the_trainer_refuses_what_kickstarting_cannot_do(tmp_path, change, match):
    from utils.trainer import train
    from utils.training import RunFolderError

    with pytest.raises((ValueError, RunFolderError), match=match):
        train(deep_merge(_train_config(), change), tmp_path / "run", resuming=False, progress=False)
    assert not (tmp_path / "run" / "model.zip").exists(), "a refused run must not leave a model behind"


def test_the_anchor_term_is_the_mean_only_gaussian_kl_and_leaves_the_noise_alone():
    """anchor_loss = mean over states of KL(N(label, sigma) || N(mu, sigma)), computed by torch's
    own KL; its gradient reaches the action mean's weights and not log_std."""
    import torch
    from torch.distributions import Normal, kl_divergence

    config = deep_merge(load_yaml(FLAT / "config.yaml"), {"env": {"max_episode_steps": 50}})
    model = _model(config)
    with torch.no_grad():
        model.policy.log_std.copy_(torch.linspace(-2.0, 0.5, model.policy.log_std.numel()))
    obs = torch.as_tensor(np.random.default_rng(0).normal(size=(64, *model.observation_space.shape)),
                          dtype=torch.float32)
    labels = torch.as_tensor(np.random.default_rng(1).uniform(-1, 1, size=(64, *model.action_space.shape)),
                             dtype=torch.float32)
    loss = model.anchor_loss(obs, labels)
    normal = model.policy.get_distribution(obs).distribution
    expected = kl_divergence(Normal(labels, normal.stddev), normal).sum(dim=-1).mean()
    assert float(loss.detach()) == pytest.approx(float(expected.detach()), rel=1e-5)
    model.policy.zero_grad()
    loss.backward()
    assert model.policy.log_std.grad is None or float(model.policy.log_std.grad.abs().sum()) == 0.0
    assert float(model.policy.action_net.weight.grad.abs().sum()) > 0


def test_the_weight_follows_the_runs_step_count_across_a_resume(tmp_path):
    """decay_steps counts the run's steps: the second start of a run continues the decay."""
    from utils.trainer import train

    run = tmp_path / "run"
    weights = []

    class Weight(BaseCallback):
        def __init__(self, _evaluation):
            super().__init__()

        def _on_step(self):
            return True

        def _on_rollout_end(self):
            weights.append((self.model.num_timesteps, self.model.anchor_weight))

    train(_train_config(decay_steps=256), run, resuming=False, progress=False, extra_callbacks=(Weight,))
    train(_train_config(decay_steps=256), run, resuming=True, progress=False, extra_callbacks=(Weight,))
    assert weights == [(64, 1.0), (128, 0.75)], weights   # set at each rollout's start: 0 and 64 steps
