"""A terrain curriculum: widen the sampled difficulty as the robot succeeds.

The curriculum interpolates every numeric terrain field between an ``easy`` and a
``hard`` value. At level L in [0, 1] the env samples each field from the range
[easy, easy + L · (hard − easy)], so the hardest episodes get harder while easy ones
stay in the mix. After each episode call :meth:`TerrainCurriculum.record`; when the
success rate over the last ``window`` episodes reaches ``promote_at`` the level rises
by ``step``, and it falls by ``step`` when the rate drops under ``demote_at``.
"""

from __future__ import annotations

import dataclasses
from collections import deque
from dataclasses import dataclass, field

from env.terrain import TerrainConfig


@dataclass
class TerrainCurriculum:
    """Level-based widening of terrain ranges from ``easy`` towards ``hard``."""

    name: str
    easy: dict
    hard: dict
    level: float = 0.0
    step: float = 0.1
    window: int = 20
    promote_at: float = 0.8
    demote_at: float = 0.3
    _results: deque = field(default_factory=deque, repr=False)

    def __post_init__(self) -> None:
        if set(self.easy) != set(self.hard):
            raise ValueError("easy and hard must name the same terrain fields")
        if not (0 <= self.level <= 1 and 0 < self.step <= 1 and self.window >= 1):
            raise ValueError("level must be in [0, 1], step in (0, 1], window >= 1")
        if not (0 <= self.demote_at < self.promote_at <= 1):
            raise ValueError("need 0 <= demote_at < promote_at <= 1")
        self._results = deque(maxlen=self.window)
        self.terrain_config()

    def terrain_config(self) -> TerrainConfig:
        """The terrain config of the current level (validated, so impossible levels fail early)."""
        options = {}
        for key, easy in self.easy.items():
            top = easy + self.level * (self.hard[key] - easy)
            options[key] = (min(easy, top), max(easy, top))
        return dataclasses.replace(TerrainConfig(name=self.name), **options)

    def record(self, success: bool) -> bool:
        """Add one episode's outcome; True when the level changed (the window then restarts)."""
        self._results.append(bool(success))
        if len(self._results) < self.window:
            return False
        rate = sum(self._results) / len(self._results)
        old = self.level
        if rate >= self.promote_at:
            self.level = min(1.0, self.level + self.step)
        elif rate < self.demote_at:
            self.level = max(0.0, self.level - self.step)
        if self.level != old:
            self._results.clear()
            return True
        return False
