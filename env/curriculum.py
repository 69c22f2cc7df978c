"""A terrain curriculum with per-env difficulty levels, the rule of legged_gym.

Levels map one terrain parameter to values of rising difficulty (for example gap width
0.05 → 0.40 m in 10 levels). Every env holds its own level; after each episode:

- **promote** one level when the episode succeeded (the trunk reached the finish without
  a fall) or got more than ``promote_fraction`` of the way through the course (the
  obstacles between the start platform and the success line: the flat start platform
  does not count, so half the course means half the gaps or steps, not just the first);
- otherwise **demote** one level when it covered less than ``demote_fraction`` of what
  the commanded speed would cover in the episode's time limit (tasks without a command
  use ``demote_speed_m_s``);
- a robot promoted past the top level restarts at a random level, so the top stays in
  the mix without forgetting the rest.

With ``parameter: difficulty`` one level sets several fields together (legged_gym's
``difficulty = level / num_levels``): each field of ``ranges`` (default
:data:`env.terrain.DIFFICULTY_RANGES`: gap width, step height, ramp angle) goes from its easy
to its hard end as the difficulty goes from 0 to 1, so every section of a mixed course gets
harder at once. With ``per_section`` as well, each kind of section (gaps, stairs, ramps) has
a level of its own, set by its own fields of ``ranges`` (:data:`env.terrain.SECTION_FIELDS`),
so a skill the policy has mastered keeps getting harder while one it lags in waits, where one
shared level stops at the hardest course the weakest skill can cross. After an episode every
kind of section the trunk crossed (got ``section_clear_m`` past its end) is promoted, the one
it failed on (the first it reached and did not cross) is demoted, and the ones it never
reached keep their level; a finished course promotes them all. Each kind thus settles where it
is crossed about half the times it is reached: the frontier of that skill.

Start levels are drawn uniformly from ``0 … start_level_max`` (default: the lower half).
:class:`CurriculumWrapper` applies the rule around one env; the run folder keeps the
levels (``curriculum.yaml``) so ``run_sb3.py --resume`` continues from them.
"""

from __future__ import annotations

import dataclasses
import itertools
from dataclasses import dataclass

import gymnasium as gym
import numpy as np

from env.terrain import (DIFFICULTY_RANGES, NON_NUMERIC_FIELDS, SECTION_FIELDS, TerrainConfig, TerrainInstance,
                         difficulty_options)


@dataclass(frozen=True)
class CurriculumConfig:
    """The ``curriculum:`` section of a training config.

    parameter: the terrain field the levels set (e.g. ``gap_width``, ``stair_height``,
        ``slope_deg``), or ``difficulty`` (every field of ``ranges`` at once); every other
        terrain option stays as configured.
    values: the parameter per level, easiest first; or give ``low``, ``high`` and
        ``num_levels`` for evenly spaced values (difficulty: 0 … 1 in ``num_levels`` by default).
    ranges: with ``difficulty``, the easy and hard end of each field it sets
        (``{gap_width: [0.05, 0.30], ...}``; default :data:`env.terrain.DIFFICULTY_RANGES`).
    start_level_max: start levels are uniform in 0 … this (default ``num_levels // 2 - 1``).
    promote_fraction: fraction of the course that counts as solving a level.
    demote_fraction: fraction of the commanded distance below which the level drops.
    demote_speed_m_s: the speed (m/s) that distance is computed with when the task has no
        command (e.g. ``traverse``).
    per_section: with ``difficulty``, one level per kind of section (module docstring) instead
        of one for the whole course; every field of ``ranges`` must shape a section.
    section_clear_m: how far past a section's end (m) the trunk must get for it to count as
        crossed (a fall just after the last gap is the gaps' failure).
    """

    parameter: str
    values: tuple[float, ...] = ()
    low: float | None = None
    high: float | None = None
    num_levels: int = 10
    start_level_max: int | None = None
    promote_fraction: float = 0.5
    demote_fraction: float = 0.5
    demote_speed_m_s: float = 0.5
    ranges: dict | None = None
    per_section: bool = False
    section_clear_m: float = 0.5

    def __post_init__(self) -> None:
        names = {f.name for f in dataclasses.fields(TerrainConfig)} - {*NON_NUMERIC_FIELDS, "course_width_m",
                                                                        "max_course_length_m"}
        if self.parameter != "difficulty" and self.parameter not in names:
            raise ValueError(f"unknown curriculum parameter {self.parameter!r}; terrain fields: {', '.join(sorted(names))}"
                             ", or difficulty")
        if self.ranges is not None and self.parameter != "difficulty":
            raise ValueError("curriculum ranges go with parameter: difficulty")
        if self.parameter == "difficulty":
            ranges = {k: tuple(float(x) for x in v) for k, v in (self.ranges or DIFFICULTY_RANGES).items()}
            if any(len(v) != 2 for v in ranges.values()):
                raise ValueError(f"curriculum ranges must map fields to [easy, hard], got {self.ranges}")
            object.__setattr__(self, "ranges", ranges)
            if not self.values and self.low is None and self.high is None:
                object.__setattr__(self, "low", 0.0)
                object.__setattr__(self, "high", 1.0)
        if not self.values:
            if self.low is None or self.high is None or int(self.num_levels) < 2:
                raise ValueError("a curriculum needs values, or low, high and num_levels >= 2")
            object.__setattr__(self, "values", tuple(np.linspace(self.low, self.high, int(self.num_levels)).tolist()))
        values = tuple(float(v) for v in self.values)
        if len(values) < 2 or not all(np.isfinite(values)):
            raise ValueError(f"a curriculum needs at least 2 finite level values, got {self.values}")
        object.__setattr__(self, "values", values)
        object.__setattr__(self, "num_levels", len(values))
        top = len(values) // 2 - 1 if self.start_level_max is None else int(self.start_level_max)
        if not 0 <= top < len(values):
            raise ValueError(f"start_level_max must lie in [0, {len(values) - 1}], got {self.start_level_max}")
        object.__setattr__(self, "start_level_max", top)
        if self.parameter == "difficulty":
            for v in values:
                difficulty_options(v, self.ranges)  # ValueError outside [0, 1] or on an unknown field
        if not (0 < self.promote_fraction <= 1 and 0 <= self.demote_fraction <= 1 and self.demote_speed_m_s >= 0):
            raise ValueError("promote_fraction must lie in (0, 1], demote_fraction in [0, 1], demote_speed_m_s >= 0")
        if self.per_section:
            if self.parameter != "difficulty":
                raise ValueError("per_section levels go with parameter: difficulty")
            loose = [f for f in self.ranges if _section_of(f) is None]
            if loose:
                raise ValueError(f"per_section levels need every ranges field to shape a section; {loose} do not "
                                 f"(section fields: {SECTION_FIELDS})")
        if not (np.isfinite(self.section_clear_m) and self.section_clear_m >= 0):
            raise ValueError(f"section_clear_m must be >= 0 (m), got {self.section_clear_m}")

    @classmethod
    def from_dict(cls, section: dict) -> "CurriculumConfig":
        known = {f.name for f in dataclasses.fields(cls)}
        unknown = set(section) - known
        if unknown:
            raise ValueError(f"unknown curriculum keys {sorted(unknown)}; known: {', '.join(sorted(known))}")
        values = section.get("values") or ()
        return cls(**{**section, "values": tuple(values)})

    @property
    def sections(self) -> tuple[str, ...]:
        """With ``per_section``: the kinds of section that have a level, in ``ranges`` order."""
        if not self.per_section:
            return ()
        return tuple(dict.fromkeys(_section_of(f) for f in self.ranges))

    def terrain_at(self, terrain: TerrainConfig, level) -> TerrainConfig:
        """``terrain`` with the parameter set to the level's value (validated); with
        ``per_section``, ``level`` maps each kind of section to its level."""
        if self.per_section:
            options = {}
            for name, ends in self.ranges.items():
                options.update(difficulty_options(self.values[level[_section_of(name)]], {name: ends}))
            return dataclasses.replace(terrain, **options)
        if self.parameter == "difficulty":
            return dataclasses.replace(terrain, **difficulty_options(self.values[level], self.ranges))
        return dataclasses.replace(terrain, **{self.parameter: self.values[level]})

    def validate(self, terrain: TerrainConfig) -> None:
        """Build every level's terrain config once, so an impossible level fails before training."""
        for level in range(self.num_levels):
            self.terrain_at(terrain, {k: level for k in self.sections} if self.per_section else level)
        if self.per_section:
            for corner in itertools.product((0, self.num_levels - 1), repeat=len(self.sections)):
                self.terrain_at(terrain, dict(zip(self.sections, corner)))


def _section_of(field_name: str) -> str | None:
    return next((k for k, names in SECTION_FIELDS.items() if field_name in names), None)


def _promoted(config: CurriculumConfig, level: int, rng: np.random.Generator) -> int:
    return level + 1 if level + 1 < config.num_levels else int(rng.integers(config.num_levels))


def next_level(config: CurriculumConfig, level: int, success: bool, distance_m: float, course: tuple[float, float],
               command_m_s: float | None, episode_time_s: float, rng: np.random.Generator) -> int:
    """The level after one episode (pure function of the outcome; see the module docstring).

    ``course``: where the obstacles start and where the success line is, as distances (m)
    from the robot's start.
    """
    start, end = course
    promote = success or distance_m > start + config.promote_fraction * (end - start)
    if promote:
        return _promoted(config, level, rng)
    speed = config.demote_speed_m_s if command_m_s is None else command_m_s
    if distance_m < config.demote_fraction * speed * episode_time_s:
        return max(level - 1, 0)
    return level


def next_section_levels(config: CurriculumConfig, levels: dict, success: bool, distance_m: float,
                        spans: list[tuple[str, float, float]], rng: np.random.Generator) -> dict:
    """The per-section levels after one episode (pure function of the outcome; see the module
    docstring). ``spans``: (kind, start, end) of the course's sections as distances (m) from the
    robot's start, in course order."""
    if success:
        return {k: _promoted(config, v, rng) for k, v in levels.items()}
    crossed = {k: True for k in levels}
    failed = None
    for kind, start, end in spans:
        if kind not in levels:
            continue
        if distance_m < end + config.section_clear_m:
            crossed[kind] = False
            if failed is None and distance_m >= start - config.section_clear_m:
                failed = kind
    reached = {kind for kind, start, _ in spans if distance_m >= start - config.section_clear_m}
    out = dict(levels)
    for kind in levels:
        if kind == failed:
            out[kind] = max(levels[kind] - 1, 0)
        elif crossed[kind] and kind in reached:
            out[kind] = _promoted(config, levels[kind], rng)
    return out


class CurriculumWrapper(gym.Wrapper):
    """Applies the per-env level rule: after each episode, the next level's terrain is set.

    ``info["terrain_level"]`` reports the level of the running episode at every step (with
    ``per_section``, the mean of its section levels, rounded down).
    """

    def __init__(self, env: gym.Env, config: CurriculumConfig, episode_time_s: float, seed: int = 0,
                 level: int | dict | None = None):
        super().__init__(env)
        self.curriculum = config
        self.episode_time_s = float(episode_time_s)
        self._rng = np.random.default_rng(seed)
        self._base_terrain = env.unwrapped.config.terrain
        config.validate(self._base_terrain)
        if level is not None:
            self._level = self._checked(level)
        elif config.per_section:
            self._level = {k: int(self._rng.integers(config.start_level_max + 1)) for k in config.sections}
        else:
            self._level = int(self._rng.integers(config.start_level_max + 1))
        self._outcome = None
        self._course = (0.0, 0.0)
        self._spans: list = []
        self._uses_command = env.unwrapped.config.task.name == "velocity"

    @property
    def level(self) -> int:
        """The env's level (with ``per_section``, the mean of its section levels, rounded down)."""
        return _summary(self._level)

    @property
    def section_levels(self) -> dict | None:
        """With ``per_section``: the level of each kind of section; otherwise None."""
        return dict(self._level) if isinstance(self._level, dict) else None

    def set_level(self, level: int | dict) -> None:
        """Put the env at ``level`` from its next reset on (e.g. when resuming a run); with
        ``per_section``, a mapping of section kinds to levels, or one level for all of them."""
        self._level = self._checked(level)
        self._outcome = None

    def _checked(self, level: int | dict) -> int | dict:
        top = self.curriculum.num_levels - 1
        if self.curriculum.per_section:
            if not isinstance(level, dict):
                level = {k: level for k in self.curriculum.sections}
            if set(level) != set(self.curriculum.sections):
                raise ValueError(f"section levels must name {list(self.curriculum.sections)}, got {sorted(level)}")
            bad = {k: v for k, v in level.items() if not 0 <= int(v) <= top}
            if bad:
                raise ValueError(f"section levels must lie in [0, {top}], got {bad}")
            return {k: int(level[k]) for k in self.curriculum.sections}
        if isinstance(level, dict) or not 0 <= int(level) <= top:
            raise ValueError(f"level must lie in [0, {top}], got {level}")
        return int(level)

    def reset(self, **kwargs):
        if self._outcome is not None:
            success, distance, command = self._outcome
            if self.curriculum.per_section:
                self._level = next_section_levels(self.curriculum, self._level, success, distance, self._spans,
                                                  self._rng)
            else:
                self._level = next_level(self.curriculum, self._level, success, distance, self._course, command,
                                         self.episode_time_s, self._rng)
            self._outcome = None
        self.env.unwrapped.set_terrain(self.curriculum.terrain_at(self._base_terrain, self._level))
        obs, info = self.env.reset(**kwargs)
        base = self.env.unwrapped
        self._course = (info["terrain"]["start_length_m"], info["finish_x"] + base.config.task.finish_margin_m)
        if self.curriculum.per_section:
            self._spans = TerrainInstance(**info["terrain"]).section_spans()
        info["terrain_level"] = _summary(self._level)
        return obs, info

    def step(self, action):
        obs, reward, terminated, truncated, info = self.env.step(action)
        info["terrain_level"] = _summary(self._level)
        if terminated or truncated:
            command = _forward_command(info["command"]) if self._uses_command else None
            self._outcome = (bool(info["is_success"]), float(info["distance"]), command)
        return obs, reward, terminated, truncated, info


def _forward_command(command) -> float:
    """The commanded speed along the course (m/s): a forward-speed command, or a planar command's vx."""
    return float(command) if np.ndim(command) == 0 else float(np.asarray(command, dtype=float)[0])


def _summary(level: int | dict) -> int:
    return int(np.floor(np.mean(list(level.values())))) if isinstance(level, dict) else int(level)


def level_histogram(levels, num_levels: int) -> list[int]:
    """How many envs sit at each level."""
    counts = np.bincount(np.asarray(levels, dtype=int), minlength=num_levels)
    return [int(c) for c in counts]
