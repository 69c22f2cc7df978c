"""A vec env that steps its envs in a few worker processes, several envs to a process.

SB3's ``SubprocVecEnv`` gives every env its own process: eight envs on two cores are eight
processes taking turns, each a copy of the world, and eight pipe round trips a step. Here the
``n`` envs are split over ``workers`` processes (two on two cores), each stepping its share in
turn as ``DummyVecEnv`` would; the envs, their seeds and their order are the same, and the rewards
float32 as ``DummyVecEnv`` keeps them, so a run steps the same episodes as in one process (tested
against ``DummyVecEnv``).
"""

from __future__ import annotations

import multiprocessing as mp
from collections.abc import Callable, Sequence

import gymnasium as gym
import numpy as np
from stable_baselines3.common.env_util import is_wrapped
from stable_baselines3.common.vec_env.base_vec_env import CloudpickleWrapper, VecEnv, VecEnvIndices
from stable_baselines3.common.vec_env.patch_gym import _patch_env


def _step(env: gym.Env, action) -> tuple:
    """One env's step in SB3's vec-env convention: a finished episode resets at once, its last
    observation kept in ``info["terminal_observation"]``."""
    observation, reward, terminated, truncated, info = env.step(action)
    done = terminated or truncated
    info["TimeLimit.truncated"] = truncated and not terminated
    reset_info = {}
    if done:
        info["terminal_observation"] = observation
        observation, reset_info = env.reset()
    return observation, reward, done, info, reset_info


def _reset(env: gym.Env, seed, options) -> tuple:
    return env.reset(seed=seed, **({"options": options} if options else {}))


def start_workers(target, payloads: list, start_method: str | None = None) -> tuple[list, list]:
    """One daemon process per payload, running ``target(remote, parent_remote, payload)`` with the
    payload cloudpickled (env factories need not be importable by name); (the parent's ends of
    their pipes, the processes). forkserver where the platform has it: a worker starts from a
    clean process, not a copy of a training's."""
    if start_method is None:
        start_method = "forkserver" if "forkserver" in mp.get_all_start_methods() else "spawn"
    context = mp.get_context(start_method)
    remotes, processes = [], []
    for payload in payloads:
        remote, work_remote = context.Pipe()
        process = context.Process(target=target, args=(work_remote, remote, CloudpickleWrapper(payload)), daemon=True)
        process.start()
        work_remote.close()
        remotes.append(remote)
        processes.append(process)
    return remotes, processes


def stop_workers(remotes: list, processes: list) -> None:
    """Ask every worker of :func:`start_workers` to ``close``, wait for it and close its pipe."""
    for remote in remotes:
        remote.send(("close", None))
    for process in processes:
        process.join()
    for remote in remotes:
        remote.close()


def _serve(remote, parent_remote, env_fns: CloudpickleWrapper) -> None:
    """A worker: build its envs, then answer the parent's commands until ``close``."""
    parent_remote.close()
    envs = [_patch_env(fn()) for fn in env_fns.var]
    handlers = {
        "step": lambda actions: [_step(env, a) for env, a in zip(envs, actions, strict=True)],
        "reset": lambda args: [_reset(env, seed, options) for env, (seed, options) in zip(envs, args, strict=True)],
        "spaces": lambda _: (envs[0].observation_space, envs[0].action_space),
        "env_method": lambda d: [envs[i].get_wrapper_attr(d[1])(*d[2], **d[3]) for i in d[0]],
        "get_attr": lambda d: [envs[i].get_wrapper_attr(d[1]) for i in d[0]],
        "has_attr": lambda name: all(env.has_wrapper_attr(name) for env in envs),
        "set_attr": lambda d: [setattr(envs[i], d[1], d[2]) for i in d[0]],
        "is_wrapped": lambda d: [is_wrapped(envs[i], d[1]) for i in d[0]],
        "render": lambda indices: [envs[i].render() for i in indices],
    }
    try:
        while True:
            command, data = remote.recv()
            if command == "close":
                for env in envs:
                    env.close()
                remote.close()
                return
            remote.send(handlers[command](data))
    except (EOFError, KeyboardInterrupt):
        return


class WorkerVecEnv(VecEnv):
    """``len(env_fns)`` envs in ``workers`` processes, split into contiguous shares as evenly as
    they go (10 envs over 3 workers: 4, 3, 3)."""

    def __init__(self, env_fns: Sequence[Callable[[], gym.Env]], workers: int, start_method: str | None = None):
        n = len(env_fns)
        if not (isinstance(workers, int) and 1 <= workers <= n):
            raise ValueError(f"workers must be an integer in [1, {n}] (the number of envs), got {workers!r}")
        bounds = np.cumsum([0] + [n // workers + (k < n % workers) for k in range(workers)])
        self._shares = [range(int(a), int(b)) for a, b in zip(bounds[:-1], bounds[1:], strict=True)]
        self._worker_of = [(w, i - share.start) for w, share in enumerate(self._shares) for i in share]
        self.remotes, self.processes = start_workers(_serve, [[env_fns[i] for i in share] for share in self._shares],
                                                     start_method)
        self.waiting = False
        self.closed = False
        observation_space, action_space = self._ask(0, "spaces", None)
        if not isinstance(observation_space, gym.spaces.Box):
            self.close()
            raise TypeError(f"WorkerVecEnv stacks Box observations, got {type(observation_space).__name__}")
        super().__init__(n, observation_space, action_space)

    def _ask(self, worker: int, command: str, data):
        self.remotes[worker].send((command, data))
        return self.remotes[worker].recv()

    def _broadcast(self, command: str, per_worker: list) -> list:
        """Send each worker its data, then gather the answers in order (the workers run meanwhile)."""
        for remote, data in zip(self.remotes, per_worker, strict=True):
            remote.send((command, data))
        return [remote.recv() for remote in self.remotes]

    def _indexed(self, command: str, indices: VecEnvIndices, *data) -> list:
        """Ask each worker about its envs among ``indices``; the answers in the order of ``indices``."""
        targets = [self._worker_of[i] for i in self._get_indices(indices)]
        grouped: dict[int, list[int]] = {}
        for worker, local in targets:
            grouped.setdefault(worker, []).append(local)
        for worker, local in grouped.items():
            self.remotes[worker].send((command, (local, *data)))
        answers = {worker: dict(zip(local, self.remotes[worker].recv(), strict=True))
                   for worker, local in grouped.items()}
        return [answers[worker][local] for worker, local in targets]

    def step_async(self, actions: np.ndarray) -> None:
        for remote, share in zip(self.remotes, self._shares, strict=True):
            remote.send(("step", [actions[i] for i in share]))
        self.waiting = True

    def step_wait(self):
        results = [r for remote in self.remotes for r in remote.recv()]
        self.waiting = False
        obs, rewards, dones, infos, self.reset_infos = zip(*results, strict=True)
        return np.stack(obs), np.array(rewards, dtype=np.float32), np.array(dones), infos

    def reset(self):
        args = [[(self._seeds[i], self._options[i]) for i in share] for share in self._shares]
        results = [r for answer in self._broadcast("reset", args) for r in answer]
        obs, self.reset_infos = zip(*results, strict=True)
        self._reset_seeds()
        self._reset_options()
        return np.stack(obs)

    def close(self) -> None:
        if self.closed:
            return
        if self.waiting:
            for remote in self.remotes:
                remote.recv()
        stop_workers(self.remotes, self.processes)
        self.closed = True

    def get_images(self) -> Sequence[np.ndarray | None]:
        return [image for answer in self._broadcast("render", [list(range(len(s))) for s in self._shares])
                for image in answer]

    def has_attr(self, attr_name: str) -> bool:
        return all(self._broadcast("has_attr", [attr_name] * len(self.remotes)))

    def get_attr(self, attr_name: str, indices: VecEnvIndices = None) -> list:
        return self._indexed("get_attr", indices, attr_name)

    def set_attr(self, attr_name: str, value, indices: VecEnvIndices = None) -> None:
        self._indexed("set_attr", indices, attr_name, value)

    def env_method(self, method_name: str, *method_args, indices: VecEnvIndices = None, **method_kwargs) -> list:
        return self._indexed("env_method", indices, method_name, method_args, method_kwargs)

    def env_is_wrapped(self, wrapper_class: type[gym.Wrapper], indices: VecEnvIndices = None) -> list[bool]:
        return self._indexed("is_wrapped", indices, wrapper_class)

