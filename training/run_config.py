"""The ``training`` and ``normalize`` sections of a run's config, parsed once into typed configs.

A run's ``config.yaml`` keeps them as plain mappings (the run folder is a contract outside
scripts read); :func:`TrainingConfig.from_dict` and :func:`NormalizeConfig.from_dict` are where
they are checked (unknown keys, types, ranges) and turned into what the trainer reads. The
``env`` section is the env's keyword arguments (the env checks them), ``hyperparams`` the
algorithm's (:func:`training.recipes.check_hyperparams`), ``curriculum`` is
:class:`env.curriculum.CurriculumConfig`.
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields

from env.curriculum import CurriculumConfig
from training.auxiliary_ppo import SymmetryConfig
from utils.config import deep_merge

VEC_ENVS = ("dummy", "subproc")
EVAL_METRICS = ("return", "success")


def _known(section, cls, what: str) -> dict:
    if not isinstance(section, dict):
        raise ValueError(f"{what} must be a mapping, got {section!r}")
    known = [f.name for f in fields(cls)]
    unknown = sorted(set(section) - set(known))
    if unknown:
        raise ValueError(f"unknown {what} keys {unknown}; known: {', '.join(known)}")
    return dict(section)


def _count(section: dict, key: str, low: int) -> None:
    value = section.get(key)
    if value is None:
        return
    if isinstance(value, bool) or not isinstance(value, (int, float)) or int(value) != value or value < low:
        raise ValueError(f"training.{key} must be an integer >= {low}, got {value!r}")
    section[key] = int(value)


@dataclass(frozen=True)
class TrainingConfig:
    """How a run trains (``training:``).

    timesteps: env steps of this start (more steps when resuming); seed: the training seed
    (env ranks add to it; the periodic evaluation plays ``seed + 10000`` on);
    n_envs: training envs, stepped in one process (``vec: dummy``) or in worker processes
    (``subproc``): one per env, or with ``workers`` that many, each stepping its share of the envs
    (:class:`training.vec_envs.WorkerVecEnv`; the same episodes either way); torch_threads, device: torch's;
    update_threads: torch's threads during the update only (0: ``torch_threads``), the collection
    keeping ``torch_threads`` (:class:`training.callbacks.UpdateThreads`); checkpoint_freq, eval_freq: env steps between
    checkpoints and between evaluations of ``eval_episodes`` episodes on a separate env with the
    ``eval_env`` settings over the run's, ranked by ``eval_metric`` (``eval_freq: 0``: none), played in
    the main process or, with ``eval_workers`` >= 2, split over that many processes
    (:class:`training.eval_pool.EvalPool`); symmetry: PPO's
    mirror-symmetry term (:class:`training.auxiliary_ppo.SymmetryConfig`); critic_warmup_steps: env
    steps the actor is held while the critic fits; randomization_ramp_steps: env steps over which
    the env's randomisation grows linearly from nominal to its configured ranges
    (:meth:`env.quadruped_gym_env.RandomizationConfig.scaled`; 0: full from the start); init_from: where a fine-tuning started
    (``run``, ``total_steps``, optionally ``log_std_init``), filled in by ``--init-from``;
    carry_grid_rows: a fine-tuning on a grid with ``rows_per_kind`` starts each env on the rows per kind
    where the ``init_from`` run's envs ended (its ``grid_rows.yaml``, cycled over the env count),
    not in the grid's lower half, so a new stage does not spend its first steps climbing back;
    env_groups: envs that train on other settings beside the run's own (:func:`group_env`), each a
    mapping of ``envs`` (how many; they are the last of the ``n_envs``), ``env`` (settings over
    the run's ``env``) and optionally its own ``curriculum``, e.g. a share of the envs on a course
    beside a grid. The run's own envs (at least one) keep its ``env``, which the evaluation, the
    grid's rows and the replay read.
    """

    timesteps: int = 1_000_000
    seed: int = 0
    n_envs: int = 8
    vec: str = "dummy"
    workers: int = 0
    torch_threads: int = 1
    update_threads: int = 0
    device: str = "cpu"
    checkpoint_freq: int = 100_000
    eval_freq: int = 50_000
    eval_episodes: int = 4
    eval_metric: str = "return"
    eval_workers: int = 0
    eval_env: dict = field(default_factory=dict)
    symmetry: SymmetryConfig | None = None
    critic_warmup_steps: int = 0
    randomization_ramp_steps: int = 0
    init_from: dict | None = None
    carry_grid_rows: bool = False
    env_groups: tuple = ()

    @property
    def own_envs(self) -> int:
        """How many of the ``n_envs`` run on the run's own ``env`` (the first ones)."""
        return self.n_envs - sum(g["envs"] for g in self.env_groups)

    def env_group_of(self) -> list[dict | None]:
        """Per env, its group (None: the run's own settings)."""
        out: list[dict | None] = [None] * self.own_envs
        for g in self.env_groups:
            out += [g] * g["envs"]
        return out

    def curriculum_envs(self, config: dict) -> list[int]:
        """The envs a ``curriculum:`` section drives: the run's own with the run's section, or a group's with its own."""
        own = bool(config.get("curriculum"))
        return [i for i, g in enumerate(self.env_group_of()) if (g["curriculum"] is not None if g else own)]

    @classmethod
    def from_dict(cls, section) -> "TrainingConfig":
        """ValueError naming the key for an unknown key or a value out of range."""
        t = _known(section, cls, "training")
        for key, low in (("timesteps", 1), ("n_envs", 1), ("torch_threads", 1), ("checkpoint_freq", 1),
                         ("eval_freq", 0), ("eval_episodes", 1), ("critic_warmup_steps", 0), ("seed", 0),
                         ("randomization_ramp_steps", 0), ("workers", 0), ("update_threads", 0), ("eval_workers", 0)):
            _count(t, key, low)
        if t.get("critic_warmup_steps") is None:
            t.pop("critic_warmup_steps", None)
        if t.get("vec", "dummy") not in VEC_ENVS:
            raise ValueError(f"training.vec must be one of {', '.join(VEC_ENVS)}, got {t['vec']!r}")
        if t.get("workers"):
            if t.get("vec", "dummy") != "subproc":
                raise ValueError("training.workers splits the envs over processes: it goes with vec: subproc")
            if t["workers"] > t.get("n_envs", cls.n_envs):
                raise ValueError(f"training.workers must be at most n_envs ({t.get('n_envs', cls.n_envs)}), "
                                 f"got {t['workers']}")
        if t.get("eval_metric", "return") not in EVAL_METRICS:
            raise ValueError(f"training.eval_metric must be one of {', '.join(EVAL_METRICS)}, got {t['eval_metric']!r}")
        if not isinstance(t.get("eval_env") or {}, dict):
            raise ValueError(f"training.eval_env must be a mapping of env settings, got {t['eval_env']!r}")
        t["eval_env"] = dict(t.get("eval_env") or {})
        if t.get("symmetry"):
            try:
                t["symmetry"] = SymmetryConfig.from_dict(t["symmetry"])
            except (TypeError, ValueError) as err:
                raise ValueError(f"training.symmetry: {err}") from None
        else:
            t["symmetry"] = None
        init = t.get("init_from")
        if init is not None and not (isinstance(init, dict) and init.get("run")):
            raise ValueError(f"training.init_from must be a mapping with the source run, got {init!r}")
        if not isinstance(t.get("carry_grid_rows", False), bool):
            raise ValueError(f"training.carry_grid_rows must be true or false, got {t['carry_grid_rows']!r}")
        t["env_groups"] = _env_groups(t.get("env_groups"), t.get("n_envs", cls.n_envs))
        return cls(**t)


def _env_groups(groups, n_envs: int) -> tuple:
    """``training.env_groups`` checked: a list of ``{envs: N, env: {...}}`` (and optionally a
    ``curriculum:`` section of the group's own) leaving at least one of the ``n_envs`` to the
    run's own ``env``."""
    if groups is None:
        return ()
    if not isinstance(groups, (list, tuple)):
        raise ValueError(f"training.env_groups must be a list of {{envs: N, env: {{...}}}}, got {groups!r}")
    checked = []
    for i, g in enumerate(groups):
        if not isinstance(g, dict) or not {"env", "envs"} <= set(g) <= {"env", "envs", "curriculum"}:
            raise ValueError(f"training.env_groups[{i}] must be a mapping of envs (a count), env (settings) and "
                             f"optionally curriculum, got {g!r}")
        envs = g["envs"]
        if isinstance(envs, bool) or not isinstance(envs, int) or envs < 1:
            raise ValueError(f"training.env_groups[{i}].envs must be an integer >= 1, got {envs!r}")
        if not isinstance(g["env"], dict) or not g["env"]:
            raise ValueError(f"training.env_groups[{i}].env must be a non-empty mapping of env settings, got {g['env']!r}")
        if "max_episode_steps" in g["env"]:
            raise ValueError(f"training.env_groups[{i}].env: max_episode_steps is the run's (every env's episodes "
                             "end at the same length)")
        curriculum = g.get("curriculum")
        if curriculum is not None:
            try:
                CurriculumConfig.from_dict(curriculum)
            except (TypeError, ValueError) as err:
                raise ValueError(f"training.env_groups[{i}].curriculum: {err}") from None
        checked.append({"envs": envs, "env": dict(g["env"]), "curriculum": None if curriculum is None else dict(curriculum)})
    if sum(g["envs"] for g in checked) >= n_envs:
        raise ValueError(f"training.env_groups take {sum(g['envs'] for g in checked)} of the {n_envs} envs; at least "
                         "one must run the run's own env")
    return tuple(checked)


def check_one_curriculum(config: dict, t: TrainingConfig) -> None:
    """ValueError unless at most one ``curriculum:`` section drives the run's envs (the run's own or
    one group's): one curriculum log, ``curriculum.yaml``, keeps their levels."""
    sections = int(bool(config.get("curriculum"))) + sum(g["curriculum"] is not None for g in t.env_groups)
    if sections > 1:
        raise ValueError("at most one curriculum: section drives a run's envs (the run's own or one env group's)")


def group_env(config: dict, group: dict | None) -> dict:
    """The run config an env of ``group`` steps: the group's ``env`` deep-merged over the run's,
    except that a group naming its own ``terrain`` replaces the run's ``terrain_options`` whole
    (a course's options mean nothing to a grid), and the group's own ``curriculum`` (or none)
    instead of the run's. ``None``: the run's own config."""
    if group is None:
        return config
    settings = group["env"]
    env = dict(config["env"])
    if "terrain" in settings:
        env.pop("terrain_options", None)
    out = {**config, "env": deep_merge(env, settings)}
    out.pop("curriculum", None)
    if group["curriculum"] is not None:
        out["curriculum"] = dict(group["curriculum"])
    return out


@dataclass(frozen=True)
class NormalizeConfig:
    """VecNormalize's settings (``normalize:``): normalise observations and rewards, clip observations."""

    norm_obs: bool = True
    norm_reward: bool = True
    clip_obs: float = 10.0

    @classmethod
    def from_dict(cls, section) -> "NormalizeConfig":
        n = _known(section or {}, cls, "normalize")
        if not float(n.get("clip_obs", 10.0)) > 0:
            raise ValueError(f"normalize.clip_obs must be > 0, got {n['clip_obs']!r}")
        return cls(**n)
