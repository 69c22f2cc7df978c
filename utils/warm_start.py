"""Starting a run from another run's weights and statistics (``run_sb3.py --init-from``).

The source's spaces must match this config's, or this config's observation must be the
source's with groups appended at its end (the same leading layout and bounds, e.g. the
``foot_edges`` group added to a heightmap policy). Then the inputs that are new start with
zero weights in every first layer, so the new run's policy acts exactly as the source's
until training finds a use for them, and their normalisation starts from their bounds
(mean at the centre, standard deviation a quarter of the width) while the source's
running statistics keep everything else.
"""

from __future__ import annotations

import pickle
from pathlib import Path

import numpy as np


class WarmStartError(ValueError):
    """A source run whose spaces neither match this config's nor extend into them."""


def appended_inputs(source_space, target_space) -> int:
    """How many observation entries ``target_space`` appends to ``source_space`` (0: the same
    size, as SB3 itself checks); WarmStartError unless the target is the source followed by
    new entries with the source's bounds."""
    n_old, n_new = source_space.shape[0], target_space.shape[0]
    if n_new < n_old or len(source_space.shape) != 1 or len(target_space.shape) != 1:
        raise WarmStartError(f"observations {source_space.shape} cannot grow into {target_space.shape}")
    if n_new == n_old:
        return 0  # the same layout (its bounds may have been refined since the source was saved)
    same_bounds = np.allclose(source_space.low, target_space.low[:n_old]) and \
        np.allclose(source_space.high, target_space.high[:n_old])
    if not same_bounds:
        raise WarmStartError(f"observations {source_space.shape} and {target_space.shape} differ in their "
                             "leading entries (only groups appended at the end can be added)")
    return n_new - n_old


def widen_first_layers(source_state: dict, target_state: dict, n_old: int, n_new: int) -> dict:
    """The target's state dict holding the source's tensors; a tensor whose input width grew by
    ``n_new − n_old`` (a first layer reading the observation, in SAC's critic followed by the
    action) gets zero columns for the new observation entries. WarmStartError on any other
    difference."""
    import torch

    if source_state.keys() != target_state.keys():
        raise WarmStartError(f"the networks differ: {sorted(set(source_state) ^ set(target_state))}")
    grown = n_new - n_old
    out = {}
    for key, src in source_state.items():
        dst = target_state[key]
        if src.shape == dst.shape:
            out[key] = src.clone()
        elif src.dim() == 2 and dst.dim() == 2 and src.shape[0] == dst.shape[0] and dst.shape[1] - src.shape[1] == grown:
            wide = torch.zeros_like(dst)
            wide[:, :n_old] = src[:, :n_old]
            wide[:, n_new:] = src[:, n_old:]
            out[key] = wide
        else:
            raise WarmStartError(f"{key}: {tuple(src.shape)} does not fit {tuple(dst.shape)}")
    return out


def load_statistics(path: Path, venv, gamma: float):
    """``venv`` wrapped in the source's VecNormalize statistics, extended to appended entries.
    Returns (the VecNormalize, number of appended entries)."""
    from stable_baselines3.common.vec_env import VecNormalize

    try:
        with open(path, "rb") as f:
            saved = pickle.load(f)
    except Exception as err:
        raise WarmStartError(f"cannot read {path}: {type(err).__name__}: {err}") from None
    if not isinstance(saved, VecNormalize):
        raise WarmStartError(f"{path} holds a {type(saved).__name__}, not VecNormalize statistics")
    added = appended_inputs(saved.observation_space, venv.observation_space)
    if added == 0:
        saved.set_venv(venv)
        return saved, 0
    out = VecNormalize(venv, norm_obs=saved.norm_obs, norm_reward=saved.norm_reward, clip_obs=saved.clip_obs,
                       clip_reward=saved.clip_reward, gamma=gamma, epsilon=saved.epsilon)
    n_old = saved.observation_space.shape[0]
    low, high = venv.observation_space.low[n_old:], venv.observation_space.high[n_old:]
    out.obs_rms.mean = np.concatenate([saved.obs_rms.mean, (low + high) / 2.0])
    out.obs_rms.var = np.concatenate([saved.obs_rms.var, ((high - low) / 4.0) ** 2])
    out.obs_rms.count = saved.obs_rms.count
    out.ret_rms = saved.ret_rms
    return out, added


def load_weights(model, path: Path, algo_cls, device: str, added: int) -> None:
    """The source model's weights into ``model`` (its optimiser starts afresh when inputs were added)."""
    if added == 0:
        model.set_parameters(str(path), exact_match=True, device=device)
        return
    try:
        source = algo_cls.load(str(path), device=device)
    except Exception as err:
        raise WarmStartError(f"cannot load {path}: {type(err).__name__}: {err}") from None
    if source.action_space.shape != model.action_space.shape:
        raise WarmStartError(f"actions {source.action_space.shape} differ from {model.action_space.shape}")
    n_old = source.observation_space.shape[0]
    n_new = model.observation_space.shape[0]
    model.policy.load_state_dict(widen_first_layers(source.policy.state_dict(), model.policy.state_dict(), n_old, n_new))


def reset_log_std(model, log_std: float) -> None:
    """Set a PPO policy's state-independent action noise to ``exp(log_std)`` on every action.

    A long training lets PPO's noise shrink (``ent_coef`` 0): a fine-tuning that should
    explore again (new terrain, a stalled curriculum) starts it afresh here, weights kept.
    """
    import torch

    param = getattr(model.policy, "log_std", None)
    if param is None:
        raise WarmStartError(f"{type(model.policy).__name__} has no state-independent log_std to reset")
    if not np.isfinite(log_std):
        raise WarmStartError(f"log_std_init must be finite, got {log_std}")
    with torch.no_grad():
        param.fill_(float(log_std))
