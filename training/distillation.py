"""Policy distillation by DAgger: one student from several teachers with a shared action space.

Ross et al. (AISTATS 2011), Rusu et al. (ICLR 2016): roll out a driver, label every state
with the deterministic action of the teacher responsible for it, add the pairs to one data
set, regress the student's action mean on all of it, repeat. The first ``teacher_rounds``
rounds are driven by the teachers, the rest by the student, so the data covers the states
the student itself reaches. Here the teacher of a state is the one for the terrain section
under the trunk (:meth:`env.terrain.TerrainInstance.section_at`: the section the robot is on,
or the next one ahead on the start platform and the joins), or with ``teacher_lag_m`` the one
under the point that far behind the trunk, so a section keeps its teacher until the hind feet
have left it; ``default`` labels any other.

The student is a PPO model (its value network kept as it was for a later fine-tuning); its
observation statistics are updated with every state collected, as VecNormalize would.
Every round's data set, weights and statistics are saved in ``<run>/distill_state/``, so an
interrupted distillation continues with the next round. The run folder it writes is a
normal one (``config.yaml``, ``model.zip``, ``vecnormalize.pkl``, ``training_log.yaml``)
plus ``distill_log.yaml``: per round the samples, the regression loss and, for student
rounds, each course's success rate under the student.
"""

from __future__ import annotations

import pickle
import shutil
import time
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np
import torch
import yaml
from stable_baselines3 import PPO
from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

from env.terrain import SECTION_NAMES
from evaluation.replay import LoadedPolicy
from training.callbacks import save_model_and_statistics
from training.run_config import TrainingConfig
from utils.config import deep_merge, make_env_fn, total_steps

TEACHER_KEYS = (*SECTION_NAMES, "flat", "default")


def check_teachers(teachers, lag_m: float, what: str) -> None:
    """ValueError unless ``teachers`` maps known section keys to run folders and the hand-over
    lag lies in [0, 1] m (``what`` names the config section in the message)."""
    if not isinstance(teachers, dict) or not teachers:
        raise ValueError(f"{what} teachers must map section terrains to run folders")
    unknown = set(teachers) - set(TEACHER_KEYS)
    if unknown:
        raise ValueError(f"unknown {what} teacher keys {sorted(unknown)}; known: {', '.join(TEACHER_KEYS)}")
    if not (np.isfinite(float(lag_m)) and 0 <= float(lag_m) <= 1.0):
        raise ValueError(f"{what} teacher_lag_m must lie in [0, 1] m, got {lag_m}")


@dataclass(frozen=True)
class DistillConfig:
    """The ``distill:`` section of a recipe stage.

    teachers: section terrain (``gaps``, ``stairs``, ``slopes``, ``random``, ``flat``) or
        ``default`` -> run folder of the teacher that labels states there.
    courses: env settings of each course the rounds roll out on (``terrain``,
        ``terrain_options``, optionally ``max_episode_steps``), merged over the stage's env.
    rounds: DAgger rounds; teacher_rounds: how many of the first are driven by the teachers.
    episodes_per_course: episodes per course and round.
    epochs, batch_size, learning_rate: the regression after each round (Adam, MSE on the
        action mean over the whole data set so far).
    teacher_lag_m: the teacher is the one of the section at the trunk's x minus this (m). 0
        (default): the section under the trunk, whose teacher hands over as the trunk leaves it,
        while the hind feet (≈ 0.2 m behind the trunk origin on the A1) still have its last gap
        or step to cross; 0.3 hands over once they are past it.
    """

    teachers: dict
    courses: list
    rounds: int = 12
    teacher_rounds: int = 1
    episodes_per_course: int = 8
    epochs: int = 8
    batch_size: int = 256
    learning_rate: float = 1e-3
    teacher_lag_m: float = 0.0

    def __post_init__(self) -> None:
        check_teachers(self.teachers, self.teacher_lag_m, "distill")
        if not isinstance(self.courses, list) or not self.courses or not all(isinstance(c, dict) for c in self.courses):
            raise ValueError("distill courses must be a non-empty list of env settings")
        if not (int(self.rounds) >= 1 and 0 <= int(self.teacher_rounds) <= int(self.rounds)):
            raise ValueError(f"distill needs rounds >= 1 and 0 <= teacher_rounds <= rounds, got {self.rounds}, "
                             f"{self.teacher_rounds}")
        if int(self.episodes_per_course) < 1 or int(self.epochs) < 1 or int(self.batch_size) < 1:
            raise ValueError("distill episodes_per_course, epochs and batch_size must be at least 1")
        if not float(self.learning_rate) > 0:
            raise ValueError(f"distill learning_rate must be positive, got {self.learning_rate}")

    @classmethod
    def from_dict(cls, section: dict) -> "DistillConfig":
        known = {"teachers", "courses", "rounds", "teacher_rounds", "episodes_per_course", "epochs", "batch_size",
                 "learning_rate", "teacher_lag_m"}
        unknown = set(section) - known
        if unknown:
            raise ValueError(f"unknown distill keys {sorted(unknown)}; known: {', '.join(sorted(known))}")
        return cls(**section)

    def scaled(self, factor: float) -> "DistillConfig":
        """Fewer rounds and episodes for smoke tests (at least one teacher and one student round)."""
        if factor >= 1:
            return self
        rounds = max(2, round(self.rounds * factor))
        return replace(self, rounds=rounds, teacher_rounds=min(max(1, self.teacher_rounds), rounds - 1),
                       episodes_per_course=max(1, round(self.episodes_per_course * factor)),
                       epochs=max(1, round(self.epochs * factor)))

    def teacher_at(self, instance, trunk_x: float) -> str:
        """The teacher of a state whose trunk origin is at ``trunk_x`` on ``instance``."""
        return teacher_key(self.teachers, instance, trunk_x, self.teacher_lag_m)

    def teacher_for(self, section: str | None) -> str:
        return _key_for(self.teachers, section)

    def course_configs(self, config: dict) -> list[dict]:
        return [deep_merge(config, {"env": course}) for course in self.courses]


def teacher_key(teachers: dict, instance, trunk_x: float, lag_m: float = 0.0) -> str:
    """The key in ``teachers`` of the one for a state whose trunk origin is at ``trunk_x`` on the
    terrain ``instance``: the section at ``trunk_x - lag_m``'s terrain, else ``default``."""
    return _key_for(teachers, instance.section_at(float(trunk_x) - float(lag_m)))


def _key_for(teachers: dict, section: str | None) -> str:
    key = section if section in teachers else "default"
    if key not in teachers:
        raise ValueError(f"no teacher for {section or 'flat'} sections and no default teacher")
    return key


@dataclass
class _State:
    round: int = 0
    observations: list = field(default_factory=list)
    labels: list = field(default_factory=list)
    log: list = field(default_factory=list)
    samples: int = 0


def distill(config: dict, d: DistillConfig, source: Path, run: Path, teachers: dict, seed: int,
            sample_budget: int | None = None, command_line: str = "", log=print) -> dict:
    """Distil ``teachers`` into a student that starts from ``source``'s model and statistics;
    write the run folder ``run`` (see the module docstring). Returns the training-log entry."""

    run = Path(run)
    run.mkdir(parents=True, exist_ok=True)
    state_dir = run / "distill_state"
    torch.set_num_threads(TrainingConfig.from_dict(config["training"]).torch_threads)
    torch.manual_seed(seed)
    state, model, vecnorm = _load_state(state_dir, source, config)
    policies = {name: LoadedPolicy(path) for name, path in teachers.items()}
    params = [*model.policy.mlp_extractor.policy_net.parameters(), *model.policy.action_net.parameters()]
    optimiser = torch.optim.Adam(params, lr=float(d.learning_rate))
    courses = d.course_configs(config)
    started = time.time()
    samples_before = state.samples
    with open(run / "command.txt", "a") as f:
        f.write(command_line + "\n")
    (run / "config.yaml").write_text(yaml.safe_dump(config, sort_keys=False))
    while state.round < int(d.rounds) and (sample_budget is None or state.samples < sample_budget):
        k = state.round
        by_teacher = k < int(d.teacher_rounds)
        outcomes = {}
        for c, course in enumerate(courses):
            env = make_env_fn(course, 0, seed, None)()
            low, high = env.action_space.low, env.action_space.high
            for policy in policies.values():
                policy.check_spaces(env)
            wins = []
            try:
                for e in range(int(d.episodes_per_course)):
                    episode_seed = 1_000_000 + 100_000 * seed + 1_000 * k + 100 * c + e
                    obs_list, label_list, success = _episode(env, d, policies, model, vecnorm, by_teacher, low, high,
                                                             episode_seed)
                    state.observations.append(np.asarray(obs_list, dtype=np.float32))
                    state.labels.append(np.asarray(label_list, dtype=np.float32))
                    state.samples += len(obs_list)
                    vecnorm.obs_rms.update(np.asarray(obs_list, dtype=np.float64))
                    wins.append(success)
            finally:
                env.close()
            outcomes[_course_name(course, c)] = float(np.mean(wins))
        loss = _regress(model, vecnorm, optimiser, state, d, seed + k)
        entry = {"round": k, "driver": "teachers" if by_teacher else "student", "samples": int(state.samples),
                 "loss": round(loss, 5), "success": outcomes, "wall_minutes": round((time.time() - started) / 60, 2)}
        state.log.append(entry)
        state.round += 1
        log(f"  distill round {k} ({entry['driver']}): {state.samples:,} samples, loss {loss:.4f}, success "
            + ", ".join(f"{n} {v:.2f}" for n, v in outcomes.items()))
        _save_state(state_dir, state, model, vecnorm)
    _save_run(run, model, vecnorm, state)
    elapsed = time.time() - started
    steps = state.samples - samples_before
    source_steps = total_steps(source)
    entry = {"start": 0, "status": "finished", "steps": int(steps), "total_steps": int(source_steps + state.samples),
             "wall_minutes": round(elapsed / 60, 2), "steps_per_s": round(steps / max(elapsed, 1e-9), 1),
             "distillation_samples": int(state.samples)}
    log_path = run / "training_log.yaml"
    history = (yaml.safe_load(log_path.read_text()) or []) if log_path.is_file() else []
    entry["start"] = len(history)
    history.append(entry)
    log_path.write_text(yaml.safe_dump(history, sort_keys=False))
    return entry


def _course_name(course: dict, index: int) -> str:
    env = course["env"]
    return f"{index}:{env.get('terrain', 'flat')}"


def _episode(env, d, policies, model, vecnorm, by_teacher, low, high, seed):
    """One episode: every state with its teacher's label; the driver's actions step the env."""
    base = env.unwrapped
    obs, _ = env.reset(seed=seed)
    instance = base.terrain.instance
    observations, labels = [], []
    info = {}
    while True:
        teacher = policies[d.teacher_at(instance, base.state.base_position[0])]
        label = np.clip(teacher.act(obs), low, high)
        observations.append(obs.copy())
        labels.append(label)
        if by_teacher:
            action = label
        else:
            with torch.no_grad():
                x = torch.as_tensor(vecnorm.normalize_obs(obs[None, :]).astype(np.float32))
                action = np.clip(_mean(model, x).numpy()[0], low, high)
        obs, _, terminated, truncated, info = env.step(action)
        if terminated or truncated:
            break
    return observations, labels, bool(info.get("is_success", False))


def _mean(model, x):
    policy = model.policy
    return policy.action_net(policy.mlp_extractor.forward_actor(x))


def _regress(model, vecnorm, optimiser, state, d, seed) -> float:
    """``epochs`` passes of MSE regression over the whole data set (normalised with the current statistics)."""
    obs = np.concatenate(state.observations)
    labels = torch.as_tensor(np.concatenate(state.labels))
    x = torch.as_tensor(vecnorm.normalize_obs(obs).astype(np.float32))
    rng = np.random.default_rng(seed)
    model.policy.train()
    for _ in range(int(d.epochs)):
        order = rng.permutation(len(x))
        for start in range(0, len(x), int(d.batch_size)):
            idx = torch.as_tensor(order[start:start + int(d.batch_size)])
            loss = torch.nn.functional.mse_loss(_mean(model, x[idx]), labels[idx])
            optimiser.zero_grad()
            loss.backward()
            optimiser.step()
    model.policy.eval()
    with torch.no_grad():
        return float(torch.nn.functional.mse_loss(_mean(model, x), labels))


def _load_state(state_dir: Path, source: Path, config: dict):
    """(state, student, statistics): a saved round's, or a fresh start from ``source``."""
    state = _State()
    folder = Path(source)
    if (state_dir / "state.pkl").is_file():
        with open(state_dir / "state.pkl", "rb") as f:
            saved = pickle.load(f)
        data = np.load(state_dir / "data.npz")
        state = _State(saved["round"], [data["observations"]], [data["labels"]], saved["log"], saved["samples"])
        folder = state_dir
    model = PPO.load(str(folder / "model.zip"), device="cpu")
    # A venv of the student's env, so the statistics pickle again as VecNormalize writes them.
    spaces = DummyVecEnv([make_env_fn(config, 0, 0, None)])
    try:
        vecnorm = VecNormalize.load(str(folder / "vecnormalize.pkl"), spaces)
    finally:
        spaces.close()  # the spaces are checked; the env itself is not stepped
    vecnorm.training = False
    return state, model, vecnorm


def _save_state(state_dir: Path, state: _State, model, vecnorm) -> None:
    """Atomically: the data set, the student and its statistics after a round."""
    tmp = state_dir.with_name(state_dir.name + ".partial")
    if tmp.exists():
        shutil.rmtree(tmp)
    tmp.mkdir(parents=True)
    np.savez(tmp / "data.npz", observations=np.concatenate(state.observations), labels=np.concatenate(state.labels))
    model.save(str(tmp / "model.zip"))
    vecnorm.save(str(tmp / "vecnormalize.pkl"))
    with open(tmp / "state.pkl", "wb") as f:
        pickle.dump({"round": state.round, "log": state.log, "samples": state.samples}, f)
    if state_dir.exists():
        shutil.rmtree(state_dir)
    tmp.rename(state_dir)


def _save_run(run: Path, model, vecnorm, state: _State) -> None:
    class _Holder:
        """What :func:`save_model_and_statistics` asks of a model: itself and its statistics."""

        def get_vec_normalize_env(self):
            return vecnorm

        def save(self, path):
            model.save(path)

    save_model_and_statistics(_Holder(), run / "model.zip", run / "vecnormalize.pkl")
    vecnorm.venv.close()
    (run / "distill_log.yaml").write_text(yaml.safe_dump(state.log, sort_keys=False))

