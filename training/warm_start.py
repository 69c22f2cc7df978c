"""Starting a run from another run's weights and statistics (``run_sb3.py --init-from``).

The source's spaces must match this config's, or grow into them group by group: this
config's observation may add groups (e.g. ``foot_edges``), widen the command (a forward
speed → the planar (vx, vy, ω_z): the forward entry carries over) and its actions may add
CPG channels (e.g. the step direction), which also widens the ``previous_action`` group.
Every source entry must still be there with the same bounds. The new inputs start with
zero weights in every first layer and the new actions with zero weights in every output
layer (their mean at 0, the channel's neutral value; PPO's noise on them at this config's
``log_std_init``), so the new run's policy acts exactly as the source's until training finds
a use for them; the new inputs' normalisation starts from their bounds (mean at the
centre, standard deviation a quarter of the width) while the source's running statistics
keep everything else.

A carried CPG channel whose range differs here (``cpg_clearance_range_m`` widened, another
``cpg_foot_z_offset_m``; :meth:`env.actions.ActionConfig.channel_scales`) is rescaled so that
it still commands the same swing height or shift: with value = offset + gain · a in both
configs, a' = α·a + β (α = gain_source / gain_here, β = (offset_source − offset_here) / gain_here)
on the policy's mean output (its rows and bias), its noise (log_std + log α) and the statistics
of the ``previous_action`` entries that feed it back (mean α·m + β, variance α²·v), so every
normalised input, and so every action, is the source's.
"""

from __future__ import annotations

import pickle
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
from stable_baselines3.common.vec_env import VecNormalize

from utils.config import load_yaml, make_env_fn


class WarmStartError(ValueError):
    """A source run whose spaces neither match this config's nor extend into them."""


@dataclass(frozen=True)
class SpaceLayout:
    """What an env's spaces are made of: observation groups (name, size), their bounds, and
    the action's CPG channel names (4 entries each; empty outside CPG mode)."""

    groups: tuple[tuple[str, int], ...]
    low: np.ndarray
    high: np.ndarray
    channels: tuple[str, ...]
    action_size: int
    scales: tuple = ()
    """Per channel, its (offset, gain) (:meth:`env.actions.ActionConfig.channel_scales`) or None."""

    @classmethod
    def of_env(cls, env) -> "SpaceLayout":
        base = env.unwrapped
        layout = base._layout
        channels = base.config.action.cpg_channels() if base.config.motor_control_mode.value == "CPG" else ()
        scales = base.config.action.channel_scales()
        return cls(tuple((g.name, g.size) for g in layout.groups), layout.low.copy(), layout.high.copy(),
                   tuple(channels), int(env.action_space.shape[0]), tuple(scales.get(c) for c in channels))

    @classmethod
    def of_config(cls, config: dict) -> "SpaceLayout":
        env = make_env_fn(config, 0, 0, None)()
        try:
            return cls.of_env(env)
        finally:
            env.close()


@dataclass(frozen=True)
class EntryMaps:
    """For each target observation entry and action, the source's index (−1: new)."""

    obs: np.ndarray
    act: np.ndarray
    n_source_obs: int
    n_source_act: int
    act_scale: np.ndarray | None = None
    """Per target action, α of its rescaling a' = α·a + β (None: every α 1, β 0)."""
    act_shift: np.ndarray | None = None
    obs_action: np.ndarray | None = None
    """Per target observation entry, the target action a ``previous_action`` entry holds (−1: none)."""
    rescaled: tuple[str, ...] = ()
    """The channels rescaled, by name."""

    @property
    def identity(self) -> bool:
        return (len(self.obs) == self.n_source_obs and len(self.act) == self.n_source_act
                and np.array_equal(self.obs, np.arange(self.n_source_obs))
                and np.array_equal(self.act, np.arange(self.n_source_act)) and not self.rescaled)

    @property
    def added_inputs(self) -> int:
        return int(np.count_nonzero(self.obs < 0))

    @property
    def added_actions(self) -> int:
        return int(np.count_nonzero(self.act < 0))


def action_map(source: SpaceLayout, target: SpaceLayout) -> np.ndarray:
    """Per target action, its source action (−1: a new CPG channel)."""
    if not source.channels or not target.channels:
        if source.action_size != target.action_size or bool(source.channels) != bool(target.channels):
            raise WarmStartError(f"actions ({source.action_size},) cannot grow into ({target.action_size},)")
        return np.arange(target.action_size)
    missing = [c for c in source.channels if c not in target.channels]
    if missing:
        raise WarmStartError(f"this config drops the source's action channels {missing}")
    out = []
    for name in target.channels:
        k = source.channels.index(name) if name in source.channels else -1
        out.extend(range(4 * k, 4 * k + 4) if k >= 0 else [-1] * 4)
    return np.array(out)


def channel_rescaling(source: SpaceLayout, target: SpaceLayout) -> tuple[np.ndarray, np.ndarray, tuple[str, ...]]:
    """Per target action, (α, β) carrying a source channel's action to the one that commands the
    same value here (1, 0 for a channel whose scale is unchanged, new or not affine), and the
    rescaled channels' names."""
    scale, shift, names = np.ones(target.action_size), np.zeros(target.action_size), []
    source_scales = dict(zip(source.channels, source.scales or (None,) * len(source.channels)))
    for k, (name, here) in enumerate(zip(target.channels, target.scales or (None,) * len(target.channels))):
        there = source_scales.get(name)
        if here is None or there is None or np.allclose(here, there, rtol=0, atol=1e-12):
            continue
        if not here[1] > 0:
            raise WarmStartError(f"action channel {name!r}: a range of zero width cannot carry the source's")
        scale[4 * k:4 * k + 4] = there[1] / here[1]
        shift[4 * k:4 * k + 4] = (there[0] - here[0]) / here[1]
        names.append(name)
    return scale, shift, tuple(names)


def entry_maps(source: SpaceLayout, target: SpaceLayout) -> EntryMaps:
    """How the target's observation and action entries come from the source's; WarmStartError
    when the target drops a source group or channel or changes a carried entry's bounds."""
    act = action_map(source, target)
    scale, shift, rescaled = channel_rescaling(source, target)
    src_start, start = {}, 0
    for name, size in source.groups:
        src_start[name] = (start, size)
        start += size
    target_names = {name for name, _ in target.groups}
    dropped = [name for name, _ in source.groups if name not in target_names]
    if dropped:
        raise WarmStartError(f"this config's observations lack the source's groups {dropped}")
    obs, obs_action = [], []
    for name, size in target.groups:
        first, src_size = src_start.get(name, (0, 0))
        obs_action.extend(range(size) if name == "previous_action" else [-1] * size)
        if name not in src_start:
            obs.extend([-1] * size)
        elif name == "previous_action":
            obs.extend(np.where(act >= 0, first + act, -1).tolist())
        elif size == src_size or (name == "command" and size > src_size):
            carried = min(size, src_size)
            obs.extend(list(range(first, first + carried)) + [-1] * (size - carried))
        else:
            raise WarmStartError(f"observation group {name!r} has {src_size} entries in the source and {size} here")
    obs = np.array(obs)
    kept = obs >= 0
    if not (np.allclose(source.low[obs[kept]], target.low[kept]) and np.allclose(source.high[obs[kept]],
                                                                                 target.high[kept])):
        raise WarmStartError("observations carried over from the source have other bounds here")
    if rescaled:
        return EntryMaps(obs, act, len(source.low), source.action_size, scale, shift, np.array(obs_action), rescaled)
    return EntryMaps(obs, act, len(source.low), source.action_size)


OUTPUT_KEYS = ("action_net.weight", "action_net.bias", "log_std")
"""The state-dict entries of an SB3 actor's action mean (rows, bias) and its noise."""


def rescale_outputs(state: dict, maps: EntryMaps) -> dict:
    """``state`` (the target's, remapped) with each rescaled action's mean α·a + β and its noise
    ×α (:func:`channel_rescaling`)."""
    if not maps.rescaled:
        return state
    missing = [k for k in OUTPUT_KEYS if k not in state]
    if missing:
        raise WarmStartError(f"the channels {list(maps.rescaled)} change range, and this network has no {missing} "
                             "to rescale")
    alpha = torch.as_tensor(maps.act_scale, dtype=state["action_net.bias"].dtype)
    beta = torch.as_tensor(maps.act_shift, dtype=alpha.dtype)
    out = dict(state)
    out["action_net.weight"] = state["action_net.weight"] * alpha[:, None]
    out["action_net.bias"] = state["action_net.bias"] * alpha + beta
    out["log_std"] = state["log_std"] + torch.log(alpha)
    return out


def _axis_map(src: int, dst: int, maps: EntryMaps) -> np.ndarray | None:
    """The index map of one tensor axis of ``src`` → ``dst`` entries, or None: unchanged."""
    n_obs, n_act = maps.n_source_obs, maps.n_source_act
    candidates = []
    if src == n_obs and dst == len(maps.obs):
        candidates.append(maps.obs)
    if src == n_act and dst == len(maps.act):
        candidates.append(maps.act)
    if src == n_obs + n_act and dst == len(maps.obs) + len(maps.act):
        candidates.append(np.concatenate([maps.obs, np.where(maps.act >= 0, maps.act + n_obs, -1)]))
    if not candidates:
        if src != dst:
            raise WarmStartError(f"an axis of {src} entries does not fit {dst}")
        return None
    if len(candidates) > 1 and not all(np.array_equal(candidates[0], c) for c in candidates[1:]):
        raise WarmStartError(f"an axis of {src} entries is ambiguous (observations and actions alike)")
    return None if src == dst and np.array_equal(candidates[0], np.arange(src)) else candidates[0]


def remap_state(source_state: dict, target_state: dict, maps: EntryMaps) -> dict:
    """The target's state dict holding the source's tensors, entry by entry through ``maps``:
    carried entries copied; in 2-D tensors new inputs (columns) and new actions (rows) zero;
    new entries of 1-D tensors (biases, PPO's log_std) keep the target's fresh values."""

    if source_state.keys() != target_state.keys():
        raise WarmStartError(f"the networks differ: {sorted(set(source_state) ^ set(target_state))}")
    out = {}
    for key, src in source_state.items():
        dst = target_state[key]
        if src.dim() != dst.dim() or src.dim() > 2:
            if src.shape != dst.shape:
                raise WarmStartError(f"{key}: {tuple(src.shape)} does not fit {tuple(dst.shape)}")
            out[key] = src.clone()
            continue
        try:
            axes = [_axis_map(s, d, maps) for s, d in zip(src.shape, dst.shape)]
        except WarmStartError as err:
            raise WarmStartError(f"{key}: {tuple(src.shape)} does not fit {tuple(dst.shape)}: {err}") from None
        if all(a is None for a in axes):
            out[key] = src.clone()
            continue
        full = [np.arange(n) if a is None else a for a, n in zip(axes, dst.shape)]
        new = dst.clone()
        if src.dim() == 2:
            rows, cols = full
            new[rows < 0, :] = 0.0
            new[:, cols < 0] = 0.0
            r_keep, c_keep = np.nonzero(rows >= 0)[0], np.nonzero(cols >= 0)[0]
            new[np.ix_(r_keep, c_keep)] = src[np.ix_(rows[r_keep], cols[c_keep])]
        else:
            keep = np.nonzero(full[0] >= 0)[0]
            new[keep] = src[full[0][keep]]
        out[key] = new.to(dst.dtype)
    return out


def warm_start_maps(source_run: Path, config: dict) -> EntryMaps:
    """The entry maps from the run folder ``source_run`` (its ``config.yaml``) to ``config``."""
    path = Path(source_run) / "config.yaml"
    try:
        source_config = load_yaml(path)
        source = SpaceLayout.of_config(source_config)
    except (OSError, ValueError, TypeError, KeyError) as err:
        raise WarmStartError(f"cannot build the env of {path}: {type(err).__name__}: {err}") from None
    return entry_maps(source, SpaceLayout.of_config(config))


def load_statistics(path: Path, venv, gamma: float, maps: EntryMaps | None = None):
    """``venv`` wrapped in the source's VecNormalize statistics, carried over entry by entry
    (``maps``; None: the same spaces). Returns the VecNormalize."""
    try:
        with open(path, "rb") as f:
            saved = pickle.load(f)
    except Exception as err:
        raise WarmStartError(f"cannot read {path}: {type(err).__name__}: {err}") from None
    if not isinstance(saved, VecNormalize):
        raise WarmStartError(f"{path} holds a {type(saved).__name__}, not VecNormalize statistics")
    n_old = saved.observation_space.shape[0]
    if maps is None or maps.identity:
        if n_old != venv.observation_space.shape[0]:
            raise WarmStartError(f"{path}: observations ({n_old},) do not match ({venv.observation_space.shape[0]},)")
        saved.set_venv(venv)
        return saved
    if n_old != maps.n_source_obs:
        raise WarmStartError(f"{path}: observations ({n_old},) are not the source config's ({maps.n_source_obs},)")
    out = VecNormalize(venv, norm_obs=saved.norm_obs, norm_reward=saved.norm_reward, clip_obs=saved.clip_obs,
                       clip_reward=saved.clip_reward, gamma=gamma, epsilon=saved.epsilon)
    low, high = venv.observation_space.low, venv.observation_space.high
    keep = maps.obs >= 0
    mean, var = (low + high) / 2.0, ((high - low) / 4.0) ** 2
    mean[keep] = saved.obs_rms.mean[maps.obs[keep]]
    var[keep] = saved.obs_rms.var[maps.obs[keep]]
    if maps.rescaled:  # a previous action fed back on its new scale normalises to the same input
        fed = np.nonzero(keep & (maps.obs_action >= 0))[0]
        alpha, beta = maps.act_scale[maps.obs_action[fed]], maps.act_shift[maps.obs_action[fed]]
        mean[fed], var[fed] = alpha * mean[fed] + beta, alpha ** 2 * var[fed]
    out.obs_rms.mean, out.obs_rms.var = mean.astype(np.float64), var.astype(np.float64)
    out.obs_rms.count = saved.obs_rms.count
    out.ret_rms = saved.ret_rms
    return out


def load_weights(model, path: Path, algo_cls, device: str, maps: EntryMaps | None = None) -> None:
    """The source model's weights into ``model`` (its optimiser starts afresh when spaces grew)."""
    if maps is None or maps.identity:
        model.set_parameters(str(path), exact_match=True, device=device)
        return
    try:
        source = algo_cls.load(str(path), device=device)
    except Exception as err:
        raise WarmStartError(f"cannot load {path}: {type(err).__name__}: {err}") from None
    if source.observation_space.shape[0] != maps.n_source_obs or source.action_space.shape[0] != maps.n_source_act:
        raise WarmStartError(f"{path}: spaces {source.observation_space.shape}, {source.action_space.shape} are not "
                             f"the source config's ({maps.n_source_obs},), ({maps.n_source_act},)")
    model.policy.load_state_dict(rescale_outputs(remap_state(source.policy.state_dict(), model.policy.state_dict(), maps),
                                                 maps))


def action_channels(venv) -> tuple[str, ...]:
    """The CPG channel names of ``venv``'s envs, in action order (empty outside CPG mode)."""
    config = venv.get_attr("config", indices=[0])[0]
    return tuple(config.action.cpg_channels()) if config.motor_control_mode.value == "CPG" else ()


def reset_log_std(model, log_std, channels: tuple[str, ...] = ()) -> None:
    """Set a PPO policy's state-independent action noise to ``exp(log_std)``: on every action
    (a number), or on the CPG channel groups a mapping names (``{"clearance": -0.7}``: the four
    swing-height actions; ``channels`` is the policy's channel order, 4 actions each), the other
    actions keeping their learnt noise.

    A long training lets PPO's noise shrink (``ent_coef`` 0), and a channel added at zero weight
    keeps the noise it started with; a fine-tuning that should explore again (new terrain, a
    stalled curriculum, an unused channel) starts it afresh here, weights kept.
    """
    param = getattr(model.policy, "log_std", None)
    if param is None:
        raise WarmStartError(f"{type(model.policy).__name__} has no state-independent log_std to reset")
    values = np.full(param.shape, np.nan)
    if isinstance(log_std, dict):
        if not log_std:
            raise WarmStartError("log_std_init names no action channel")
        for name, value in log_std.items():
            if name not in channels:
                raise WarmStartError(f"log_std_init: no action channel {name!r}; this policy's channels: "
                                     f"{', '.join(channels) or 'none (not a CPG policy)'}")
            k = channels.index(name)
            values[4 * k:4 * k + 4] = _finite_log_std(value)
    else:
        values[:] = _finite_log_std(log_std)
    with torch.no_grad():
        keep = torch.as_tensor(np.isnan(values))
        param.copy_(torch.where(keep, param, torch.as_tensor(values, dtype=param.dtype)))


def _finite_log_std(value) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not np.isfinite(value):
        raise WarmStartError(f"log_std_init must be a finite number, got {value!r}")
    return float(value)
