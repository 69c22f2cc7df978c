"""The worker vec env steps the same episodes as SB3's one-process vec env, several envs to a process."""

from __future__ import annotations

import numpy as np
import pytest
from stable_baselines3.common.vec_env import DummyVecEnv
from stable_baselines3.common.vec_env.base_vec_env import VecEnv

from training.run_config import TrainingConfig
from training.trainer import vec_env
from training.vec_envs import WorkerVecEnv
from utils.config import deep_merge, default_config, make_env_fn


def _fns(n: int, steps: int = 25):
    config = deep_merge(default_config("ppo"), {"env": {"max_episode_steps": steps}})
    return [make_env_fn(config, rank, 7, None) for rank in range(n)]


def _rollout(venv: VecEnv, steps: int) -> list:
    venv.seed(3)
    record = [venv.reset()]
    rng = np.random.default_rng(0)
    for _ in range(steps):
        obs, rewards, dones, infos = venv.step(rng.uniform(-1, 1, (venv.num_envs, *venv.action_space.shape)))
        record += [obs, rewards, dones,
                   [info.get("terminal_observation", np.zeros(0)) for info in infos],
                   [info["TimeLimit.truncated"] for info in infos]]
    return record


def test_workers_step_the_same_episodes_as_one_process():
    """5 envs over 2 workers (shares of 3 and 2): every observation, reward, episode end and
    terminal observation equals DummyVecEnv's over 60 steps with two resets per env."""
    dummy, workers = DummyVecEnv(_fns(5)), WorkerVecEnv(_fns(5), 2)
    try:
        assert [len(s) for s in workers._shares] == [3, 2] and len(workers.processes) == 2
        a, b = _rollout(dummy, 60), _rollout(workers, 60)
        assert sum(np.sum(d) for d in a[3::5]) == 10  # every env ended two 25-step episodes
        for x, y in zip(a, b, strict=True):
            if isinstance(x, list):
                for u, v in zip(x, y, strict=True):
                    np.testing.assert_array_equal(u, v)
            else:
                np.testing.assert_array_equal(x, y)
        assert workers.get_attr("episode_steps", indices=[4, 0]) == dummy.get_attr("episode_steps", indices=[4, 0])
        assert workers.env_method("sync_state", indices=[2])[0].base_position.tolist() \
            == dummy.env_method("sync_state", indices=[2])[0].base_position.tolist()
        workers.env_method("set_randomization_scale", 0.25, indices=[1, 3])
        assert workers.get_attr("_randomization_scale") == [1.0, 0.25, 1.0, 0.25, 1.0]
        assert workers.has_attr("set_randomization_scale") and not workers.has_attr("no_such_attribute")
    finally:
        dummy.close()
        workers.close()
    assert all(not p.is_alive() for p in workers.processes)


def test_the_layout_follows_the_training_config():
    fns = _fns(2)
    layouts = {(): "DummyVecEnv", (("vec", "subproc"),): "SubprocVecEnv",
               (("vec", "subproc"), ("workers", 1)): "WorkerVecEnv",
               (("vec", "subproc"), ("workers", 2)): "SubprocVecEnv"}
    for settings, name in layouts.items():
        venv = vec_env(fns, TrainingConfig.from_dict({"n_envs": 2, **dict(settings)}))
        try:
            assert type(venv).__name__ == name
        finally:
            venv.close()
    with pytest.raises(ValueError, match="goes with vec: subproc"):
        TrainingConfig.from_dict({"n_envs": 4, "workers": 2})
    with pytest.raises(ValueError, match="at most n_envs"):
        TrainingConfig.from_dict({"n_envs": 4, "vec": "subproc", "workers": 5})
    for bad in (0, 5, 1.5):
        with pytest.raises(ValueError, match="workers must be an integer"):
            WorkerVecEnv(_fns(4), bad)


def test_a_training_runs_and_resumes_over_workers(tmp_path):
    """``training.workers`` end to end: a run over one worker process trains, writes both envs'
    monitors and resumes from its folder."""
    from training.trainer import train

    config = deep_merge(default_config("ppo"), {
        "env": {"max_episode_steps": 20},
        "hyperparams": {"n_steps": 16, "batch_size": 32, "n_epochs": 1},
        "training": {"seed": 0, "timesteps": 64, "n_envs": 2, "vec": "subproc", "workers": 1, "eval_freq": 0}})
    run = tmp_path / "run"
    assert train(config, run, resuming=False, progress=False).total_steps == 64
    assert (run / "model.zip").is_file() and len(list((run / "monitor").glob("*.monitor.csv"))) == 2
    assert train(config, run, resuming=True, progress=False).total_steps == 128
