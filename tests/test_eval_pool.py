"""The periodic evaluation on worker processes plays what the one-process evaluation plays."""

from __future__ import annotations

import numpy as np
import pytest
from stable_baselines3 import PPO
from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

from evaluation.rollouts import policy_episode
from training.eval_pool import EvalPool, observation_statistics
from utils.config import deep_merge, default_config, load_yaml, make_env_fn


def _config(**env):
    return deep_merge(default_config("ppo"), {"env": {"max_episode_steps": 120, "exact_reset": True, **env}})


def test_the_pool_plays_every_seed_as_the_main_process_does():
    """Five seeded episodes over two workers (shares of 3 and 2), each env rebuilt at every reset
    so an episode depends on its seed alone: returns, lengths, successes and distances equal the
    in-process evaluation's, which normalises with the same statistics."""
    config = _config()
    venv = VecNormalize(DummyVecEnv([make_env_fn(config, 0, 3, None)]))
    model = PPO("MlpPolicy", venv, n_steps=64, batch_size=64, n_epochs=1, seed=0,
                policy_kwargs={"net_arch": [32, 32]})
    model.learn(128)  # statistics away from their start
    env = make_env_fn(config, 0, 10_000, None)()
    pool = EvalPool(make_env_fn(config, 0, 10_000, None), 2)
    try:
        seeds = [10_000 + k for k in range(5)]
        pooled = pool.episodes(model.policy, observation_statistics(venv), seeds)

        def act(obs):
            return model.predict(venv.normalize_obs(obs[None, :])[0], deterministic=True)[0]

        alone = [policy_episode(env, act, seed, record=False) for seed in seeds]
        for a, b in zip(alone, pooled, strict=True):
            assert (a["return"], a["length"], a["is_success"], a["distance_m"], a["dt"]) == \
                (b["return"], b["length"], b["is_success"], b["distance_m"], b["dt"])
        assert len({round(o["return"], 6) for o in pooled}) > 1  # the seeds play different episodes
    finally:
        pool.close()
        env.close()
        venv.close()
    assert all(not p.is_alive() for p in pool.processes)
    with pytest.raises(ValueError, match="2 or more workers"):
        EvalPool(make_env_fn(config, 0, 0, None), 1)


def test_a_training_evaluates_over_eval_workers(tmp_path):
    """``training.eval_workers: 2`` end to end: the periodic evaluation's four episodes land in
    evaluations.npz and the config records the setting; a bad value is refused by name."""
    from training.run_config import TrainingConfig
    from training.trainer import train

    config = deep_merge(_config(exact_reset=False), {
        "hyperparams": {"n_steps": 32, "batch_size": 32, "n_epochs": 1, "policy_kwargs": {"net_arch": [16]}},
        "training": {"seed": 0, "timesteps": 64, "n_envs": 2, "eval_freq": 64, "eval_episodes": 4,
                     "eval_workers": 2}})
    run = tmp_path / "run"
    train(config, run, resuming=False, progress=False)
    with np.load(run / "eval" / "evaluations.npz") as data:
        assert data["results"].shape == (1, 4) and np.all(data["ep_lengths"] > 0)
    assert load_yaml(run / "config.yaml")["training"]["eval_workers"] == 2
    with pytest.raises(ValueError, match="training.eval_workers"):
        TrainingConfig.from_dict({"eval_workers": -1})


def test_the_evaluation_speed_benchmark_times_both_ways(tmp_path, run_script):
    """``benchmarks/eval_pool_speed.py`` on a tiny run folder: both ways play the run's
    evaluation seeds, and the JSON holds their times and ratio."""
    import json

    from training.trainer import train

    config = deep_merge(_config(exact_reset=False, max_episode_steps=40), {
        "hyperparams": {"n_steps": 32, "batch_size": 32, "n_epochs": 1, "policy_kwargs": {"net_arch": [16]}},
        "training": {"seed": 0, "timesteps": 64, "n_envs": 2, "eval_freq": 0, "eval_episodes": 3}})
    train(config, tmp_path / "run", resuming=False, progress=False)
    run_script("benchmarks/eval_pool_speed.py", "--run", tmp_path / "run", "--rounds", 1, "--out", tmp_path / "t.json")
    table = json.loads((tmp_path / "t.json").read_text())
    assert table["seeds"] == [10_000, 10_001, 10_002] and table["ratio"] > 0
    assert len(table["seconds"]["main_process"]) == len(table["seconds"]["pool"]) == 1
