"""The critic warm-up of a fine-tuning, and the off-policy algorithm table (SAC, TQC, CrossQ)."""

from __future__ import annotations

import numpy as np
import pytest

from utils.config import ALGOS, OFF_POLICY, algorithm_class, deep_merge, default_config, make_env_fn


def _tiny_ppo(net_arch):
    import torch
    from stable_baselines3 import PPO
    from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

    torch.set_num_threads(1)
    config = deep_merge(default_config("ppo"), {"env": {"max_episode_steps": 40}})
    venv = VecNormalize(DummyVecEnv([make_env_fn(config, i, 0, None) for i in range(2)]))
    return PPO("MlpPolicy", venv, n_steps=32, batch_size=64, n_epochs=2, seed=0, learning_rate=1e-3,
               policy_kwargs={"net_arch": net_arch})


def _actor_critic(model):
    p = model.policy
    actor = [t.detach().clone() for t in [*p.mlp_extractor.policy_net.parameters(), *p.action_net.parameters(),
                                          p.log_std]]
    critic = [t.detach().clone() for t in [*p.mlp_extractor.value_net.parameters(), *p.value_net.parameters()]]
    return actor, critic


def _changed(before, after):
    return any(not np.allclose(a.numpy(), b.numpy()) for a, b in zip(before, after))


def test_critic_warmup_holds_the_actor_then_releases_it():
    """During the warm-up PPO's updates move the critic only; after it, both."""
    from training.callbacks import CriticWarmup

    model = _tiny_ppo({"pi": [16], "vf": [16]})
    warmup = CriticWarmup(128)
    actor0, critic0 = _actor_critic(model)
    model.learn(128, callback=warmup)
    actor1, critic1 = _actor_critic(model)
    assert not _changed(actor0, actor1), "the actor moved during the warm-up"
    assert _changed(critic0, critic1), "the critic did not train during the warm-up"
    model.learn(128, callback=CriticWarmup(128), reset_num_timesteps=False)
    actor2, _ = _actor_critic(model)
    assert _changed(actor1, actor2), "the actor stayed frozen after the warm-up"
    assert all(t.requires_grad for t in model.policy.parameters())


def test_trainer_refuses_critic_warmup_for_sac(tmp_path):
    from training.trainer import train

    config = deep_merge(default_config("sac"), {"env": {"max_episode_steps": 40},
                                                "training": {"seed": 0, "timesteps": 64, "n_envs": 1,
                                                             "critic_warmup_steps": 32}})
    with pytest.raises(ValueError, match="critic_warmup_steps is for PPO"):
        train(config, tmp_path / "run", resuming=False, progress=False)


@pytest.mark.parametrize("algo", OFF_POLICY)
def test_off_policy_algorithms_learn_a_few_steps(algo):
    """Every off-policy config trains from its defaults (a tiny buffer and budget) and acts in bounds."""
    import torch
    from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

    torch.set_num_threads(1)
    config = deep_merge(default_config(algo), {"env": {"max_episode_steps": 40}})
    assert config["algo"] == algo
    venv = VecNormalize(DummyVecEnv([make_env_fn(config, 0, 0, None)]), norm_reward=False)
    hp = {**config["hyperparams"], "learning_starts": 50, "buffer_size": 1000, "batch_size": 32}
    hp.pop("policy")
    model = algorithm_class(algo)("MlpPolicy", venv, seed=0, device="cpu", **hp)
    model.learn(120)
    assert model._n_updates > 0
    action, _ = model.predict(venv.normalize_obs(venv.get_original_obs()), deterministic=True)
    assert np.all(np.abs(action) <= 1.0 + 1e-6) and np.all(np.isfinite(action))


def test_unknown_algorithm_is_named():
    with pytest.raises(ValueError, match="unknown algorithm 'ddpg'.*ppo, sac, tqc, crossq"):
        algorithm_class("ddpg")
    assert ALGOS == ("ppo", "sac", "tqc", "crossq")


def test_randomization_ramp_grows_the_envs_scale_with_the_runs_steps(tmp_path, monkeypatch):
    """A training with ``randomization_ramp_steps`` sets its envs' scale to steps / ramp at each
    rollout (what the envs then report drawing), and it is refused without randomisation."""
    import yaml

    from training import trainer
    from training.callbacks import RandomizationRamp

    config = deep_merge(default_config("ppo"), {
        "env": {"max_episode_steps": 16, "randomization": {"push_interval_s": 0.0}},
        "hyperparams": {"n_steps": 16, "batch_size": 32, "n_epochs": 1},
        "training": {"seed": 0, "timesteps": 96, "n_envs": 2, "eval_freq": 0, "randomization_ramp_steps": 64}})
    seen = []

    class Watch(RandomizationRamp):
        def _on_rollout_start(self):
            super()._on_rollout_start()
            seen.append((self.model.num_timesteps, self.training_env.get_attr("_randomization_scale")))

    monkeypatch.setattr(trainer, "RandomizationRamp", Watch)
    trainer.train(config, tmp_path / "run", resuming=False, progress=False)
    assert [steps for steps, _ in seen] == [0, 32, 64]
    assert [scales for _, scales in seen] == [[0.0, 0.0], [0.5, 0.5], [1.0, 1.0]]
    assert yaml.safe_load((tmp_path / "run" / "config.yaml").read_text())["training"]["randomization_ramp_steps"] == 64
    config["env"]["randomization"] = False
    with pytest.raises(ValueError, match="randomization_ramp_steps needs env.randomization"):
        trainer.train(config, tmp_path / "off", resuming=False, progress=False)


def test_update_threads_give_the_update_its_threads_and_the_collection_its_own(tmp_path, monkeypatch):
    """With ``training.update_threads: 2`` and ``torch_threads: 1`` the PPO update runs on 2 torch
    threads and every policy step of the collection on 1, and 1 is left set after the training."""
    import torch
    from stable_baselines3 import PPO
    from stable_baselines3.common.policies import ActorCriticPolicy

    from training import trainer

    config = deep_merge(default_config("ppo"), {
        "env": {"max_episode_steps": 16},
        "hyperparams": {"n_steps": 16, "batch_size": 32, "n_epochs": 1},
        "training": {"seed": 0, "timesteps": 64, "n_envs": 2, "eval_freq": 0, "torch_threads": 1,
                     "update_threads": 2}})
    during_update, during_collection = [], []
    original_train, original_forward = PPO.train, ActorCriticPolicy.forward

    def train(self):
        during_update.append(torch.get_num_threads())
        return original_train(self)

    def forward(self, *args, **kwargs):
        during_collection.append(torch.get_num_threads())
        return original_forward(self, *args, **kwargs)

    monkeypatch.setattr(PPO, "train", train)
    monkeypatch.setattr(ActorCriticPolicy, "forward", forward)
    trainer.train(config, tmp_path / "run", resuming=False, progress=False)
    assert during_update == [2, 2] and during_collection and set(during_collection) == {1}
    assert torch.get_num_threads() == 1


def test_a_resume_takes_update_threads_and_records_them(tmp_path, capsys):
    """``run_sb3.py --resume RUN --update-threads 2`` continues the run with the update on two
    threads and writes that into its config.yaml, and ``--eval-workers 2`` its evaluation on two
    processes; a negative count is refused with one line."""
    import yaml

    import run_sb3

    run = tmp_path / "run"
    base = ["--algo", "ppo", "--mode", "CPG", "--n-envs", "2", "--timesteps", "64", "--hp", "n_steps=32",
            "--hp", "batch_size=64", "--hp", "n_epochs=1", "--no-progress"]
    assert run_sb3.main(base + ["--out", str(run), "--seed", "1"]) == 0
    assert run_sb3.main(["--resume", str(run), "--timesteps", "64", "--update-threads", "2", "--no-progress"]) == 0
    assert yaml.safe_load((run / "config.yaml").read_text())["training"]["update_threads"] == 2
    with pytest.raises(SystemExit) as refused:
        run_sb3.main(["--resume", str(run), "--timesteps", "64", "--update-threads", "-1", "--no-progress"])
    assert refused.value.code == 2 and "update_threads" in capsys.readouterr().err
    assert run_sb3.main(["--resume", str(run), "--timesteps", "64", "--eval-workers", "2", "--no-progress"]) == 0
    assert yaml.safe_load((run / "config.yaml").read_text())["training"]["eval_workers"] == 2
    with pytest.raises(SystemExit) as refused:
        run_sb3.main(["--resume", str(run), "--timesteps", "64", "--eval-workers", "-2", "--no-progress"])
    assert refused.value.code == 2 and "eval_workers" in capsys.readouterr().err
