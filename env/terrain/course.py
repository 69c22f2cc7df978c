"""The course terrains, a corridor along +x from a seeded config: flat, gaps, stairs, slopes, random, mixed.

The robot starts at x = 0 on flat ground (the start platform, top at z = 0); the
course begins ``start_length_m`` ahead along +x and ends with a finish platform.
Every numeric field may be a single value or a ``(low, high)`` range that is
sampled once per episode (so a curriculum can widen it).

Fields (units in the names): ``gap_width`` (m), ``gap_spacing`` (m, platform length
between gaps), ``num_gaps``, ``stair_height`` (m), ``stair_depth`` (m),
``num_stairs`` (per flight: up, a landing, then down), ``slope_deg`` (degrees),
``ramp_length_m`` (m, along the slope's horizontal run), ``box_height_max_m`` and
``box_size_m`` (random rough boxes), ``start_length_m``, ``finish_length_m``,
``course_width_m``, ``friction``, ``join_length_m`` (m of flat ground between two sections of
a mixed course).

``mixed`` is one course of obstacle sections, each built as its single terrain would be and
joined by ``join_length_m`` of flat ground: ``sections`` lists them (``gaps``, ``stairs``,
``slopes``, ``random``; default one each of the first three), ``section_order`` is
``random`` (a seeded shuffle per episode) or ``fixed`` (as listed). Every section of one kind
shares the episode's sampled fields (one gap width, one step height, ...). Every section
starts and ends at z = 0, so the course is level between sections.

The difficulty of a course (:func:`difficulty_options`) sets the gap width, step height and
ramp angle together from one number in [0, 1], between easy and hard ends
(:data:`DIFFICULTY_RANGES`), as legged_gym's terrain levels do.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from env.footholds import keep_out_intervals
from env.terrain.edges import edge_distances
from env.terrain.world import BOX_BOTTOM_Z_M, PIT_DEPTH_M, Box, World, shade

COURSE_NAMES = ("flat", "gaps", "stairs", "slopes", "random", "mixed")
SECTION_NAMES = ("gaps", "stairs", "slopes", "random")
"""The terrains a ``mixed`` course can hold as sections."""
SECTION_ORDERS = ("random", "fixed")
DIFFICULTY_RANGES = {"gap_width": (0.05, 0.30), "stair_height": (0.02, 0.15), "slope_deg": (5.0, 30.0)}
"""Easy (difficulty 0) and hard (difficulty 1) ends of the fields a difficulty sets: 5-30 cm gaps,
2-15 cm steps, 5-30 degree ramps. Difficulty 0.6 is 20 cm, 9.8 cm and 20 degrees."""
SECTION_FIELDS = {"gaps": ("gap_width", "gap_spacing", "num_gaps"),
                  "stairs": ("stair_height", "stair_depth", "num_stairs"),
                  "slopes": ("slope_deg", "ramp_length_m"),
                  "random": ("box_height_max_m", "box_size_m")}
"""The terrain fields that shape each kind of section (what a per-section curriculum level sets)."""
RUN_OUT_M = 40.0
"""Flat ground after the finish platform, so a 10 s episode never runs off the end."""
BEHIND_START_M = 5.0
"""Flat ground behind the start."""
FLAT_WIDTH_M = 2 * RUN_OUT_M
"""Width of the ``flat`` ground: the courses are ``course_width_m`` wide, but flat ground has no
sides to walk off (a policy drifting 1.5 m sideways in 10 s on slippery ground must not fall
off a 3 m strip)."""
FLAT_BEHIND_START_M = RUN_OUT_M
"""Flat ground behind the start of the ``flat`` course: a planar command walks backwards too
(``models/a1`` at −0.6 m/s passed the courses' 5 m in 8 s and fell off the edge)."""

Number = float | int | tuple


@dataclass(frozen=True)
class TerrainConfig:
    """What terrain to build; see the module docstring for the fields and units."""

    name: str = "flat"
    gap_width: Number = 0.15
    gap_spacing: Number = 0.6
    num_gaps: Number = 4
    stair_height: Number = 0.05
    stair_depth: Number = 0.3
    num_stairs: Number = 4
    slope_deg: Number = 10.0
    ramp_length_m: Number = 2.0
    box_height_max_m: Number = 0.04
    box_size_m: Number = 0.3
    start_length_m: Number = 1.5
    finish_length_m: Number = 3.0
    course_width_m: float = 3.0
    friction: Number = 1.0
    join_length_m: Number = 1.0
    sections: tuple = ("gaps", "stairs", "slopes")
    section_order: str = "random"
    max_course_length_m: float = 40.0

    def __post_init__(self) -> None:
        if self.name not in COURSE_NAMES:
            raise ValueError(f"unknown course {self.name!r}; known courses: {', '.join(COURSE_NAMES)}")
        sections = self.sections
        if isinstance(sections, str):
            sections = tuple(s.strip() for s in sections.split(","))
        try:
            sections = tuple(str(s) for s in sections)
        except TypeError:
            raise ValueError(f"sections must be a list of terrain names, got {self.sections!r}") from None
        if not sections or any(s not in SECTION_NAMES for s in sections):
            raise ValueError(f"sections must be a non-empty list of {', '.join(SECTION_NAMES)}, got {self.sections!r}")
        object.__setattr__(self, "sections", sections)
        if self.section_order not in SECTION_ORDERS:
            raise ValueError(f"section_order must be one of {', '.join(SECTION_ORDERS)}, got {self.section_order!r}")
        for f in dataclasses.fields(self):
            if f.name in NON_NUMERIC_FIELDS:
                continue
            lo, hi = _bounds(getattr(self, f.name), f.name)
            _check_value(f.name, lo)
            _check_value(f.name, hi)
        if not 0 < self.course_width_m <= 50:
            raise ValueError(f"course_width_m must be in (0, 50] m, got {self.course_width_m}")
        worst = self.sample(np.random.default_rng(0), extreme=True)
        if worst.course_length_m() > self.max_course_length_m:
            raise ValueError(
                f"the {self.name} course is {worst.course_length_m():.1f} m long, more than max_course_length_m="
                f"{self.max_course_length_m} m: reduce the number or size of gaps/stairs/ramps"
            )

    def sample(self, rng: np.random.Generator, extreme: bool = False) -> "TerrainInstance":
        """Draw every range once; ``extreme`` takes the upper bounds (for validation)."""
        values = {}
        for f in dataclasses.fields(self):
            if f.name in NON_NUMERIC_FIELDS or f.name in ("course_width_m", "max_course_length_m"):
                continue
            lo, hi = _bounds(getattr(self, f.name), f.name)
            value = hi if extreme else (lo if lo == hi else rng.uniform(lo, hi))
            if f.name in ("num_gaps", "num_stairs"):
                value = int(round(value))
            values[f.name] = float(value) if not isinstance(value, int) else value
        sections = ()
        if self.name == "mixed":
            order = np.arange(len(self.sections))
            if self.section_order == "random" and not extreme:
                order = rng.permutation(len(self.sections))
            sections = tuple(self.sections[i] for i in order)
        return TerrainInstance(name=self.name, course_width_m=self.course_width_m, sections=sections, **values)


NON_NUMERIC_FIELDS = ("name", "sections", "section_order")
"""TerrainConfig fields that are not numbers or ranges."""


def difficulty_options(difficulty: float, ranges: dict | None = None) -> dict:
    """The terrain fields a difficulty in [0, 1] sets: each field at ``easy + d (hard − easy)``
    (``ranges``: field -> (easy, hard); default :data:`DIFFICULTY_RANGES`)."""
    d = float(difficulty)
    if not (np.isfinite(d) and 0.0 <= d <= 1.0):
        raise ValueError(f"difficulty must lie in [0, 1], got {difficulty}")
    ranges = DIFFICULTY_RANGES if ranges is None else ranges
    names = {f.name for f in dataclasses.fields(TerrainConfig)} - set(NON_NUMERIC_FIELDS)
    out = {}
    for name, ends in ranges.items():
        if name not in names:
            raise ValueError(f"difficulty range for unknown terrain field {name!r}")
        easy, hard = (float(v) for v in ends)
        out[name] = easy + d * (hard - easy)
    return out


def _bounds(value, name: str) -> tuple[float, float]:
    if isinstance(value, (tuple, list)):
        if len(value) != 2:
            raise ValueError(f"terrain option {name} range must be (low, high), got {value}")
        lo, hi = float(value[0]), float(value[1])
        if lo > hi:
            raise ValueError(f"terrain option {name} range has low > high: {value}")
        return lo, hi
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"terrain option {name} must be a number or (low, high), got {value!r}") from None
    return v, v


_LIMITS = {
    "gap_width": (0.0, 1.0),
    "gap_spacing": (0.2, 5.0),
    "num_gaps": (0, 20),
    "stair_height": (0.0, 0.25),
    "stair_depth": (0.15, 2.0),
    "num_stairs": (0, 20),
    "slope_deg": (0.0, 35.0),
    "ramp_length_m": (0.5, 10.0),
    "box_height_max_m": (0.0, 0.15),
    "box_size_m": (0.1, 2.0),
    "start_length_m": (0.8, 10.0),
    "finish_length_m": (0.5, 20.0),
    "friction": (0.05, 3.0),
    "join_length_m": (0.0, 10.0),
}


def _check_value(name: str, value: float) -> None:
    if name not in _LIMITS:
        return
    lo, hi = _LIMITS[name]
    if not np.isfinite(value) or value < lo or value > hi:
        raise ValueError(f"terrain option {name}={value} is outside the buildable range [{lo}, {hi}]")


@dataclass(frozen=True)
class TerrainInstance:
    """One sampled terrain: concrete numbers, and where the course starts and ends along x."""

    name: str
    gap_width: float
    gap_spacing: float
    num_gaps: int
    stair_height: float
    stair_depth: float
    num_stairs: int
    slope_deg: float
    ramp_length_m: float
    box_height_max_m: float
    box_size_m: float
    start_length_m: float
    finish_length_m: float
    course_width_m: float
    friction: float
    join_length_m: float = 1.0
    sections: tuple = ()

    def section_length_m(self, name: str) -> float:
        """Length along x of one obstacle section of terrain ``name`` with this instance's fields."""
        return dataclasses.replace(self, name=name, sections=()).obstacle_length_m()

    def section_spans(self) -> list[tuple[str, float, float]]:
        """(terrain, x where it begins, x where it ends) of every obstacle section, in course order
        (one span on a single terrain, none on flat ground)."""
        if self.name == "flat":
            return []
        if self.name != "mixed":
            return [(self.name, self.start_length_m, self.start_length_m + self.obstacle_length_m())]
        spans, x = [], self.start_length_m
        for k, name in enumerate(self.sections):
            length = self.section_length_m(name)
            spans.append((name, x, x + length))
            x += length + (self.join_length_m if k < len(self.sections) - 1 else 0.0)
        return spans

    def section_at(self, x: float) -> str | None:
        """The terrain of the section at ``x``, or of the next one ahead on the start platform and the
        joins (what a foot placed there prepares for); the last section beyond the course; None on flat."""
        spans = self.section_spans()
        for name, _, end in spans:
            if x < end:
                return name
        return spans[-1][0] if spans else None

    def _local(self, name: str, x0: float) -> "TerrainInstance":
        """This instance as the single terrain ``name`` whose obstacles begin at ``x0``."""
        return dataclasses.replace(self, name=name, sections=(), start_length_m=x0)

    def obstacle_length_m(self) -> float:
        """Length along x of the obstacle section between start and finish platforms."""
        if self.name == "mixed":
            spans = self.section_spans()
            return spans[-1][2] - self.start_length_m if spans else 0.0
        if self.name == "gaps":
            return self.num_gaps * self.gap_width + max(self.num_gaps - 1, 0) * self.gap_spacing
        if self.name == "stairs":
            return (2 * self.num_stairs) * self.stair_depth + (self.stair_depth * 2 if self.num_stairs else 0)
        if self.name == "slopes":
            return 2 * self.ramp_length_m + 1.0
        if self.name == "random":
            return 6.0
        return 0.0

    def course_length_m(self) -> float:
        return self.start_length_m + self.obstacle_length_m() + self.finish_length_m

    @property
    def finish_x(self) -> float:
        """x where the finish platform begins: reaching it is success."""
        return self.start_length_m + self.obstacle_length_m()

    def edges_x(self) -> np.ndarray:
        """x (m) of the course's edges across it, sorted: both rims of every gap and the nosing
        of every step (up and down); none on flat ground, ramps or rough boxes. A foot planted
        at an edge is half on nothing (the ``foot_edge`` reward term penalises it)."""
        x0 = self.start_length_m
        if self.name == "mixed":
            parts = [self._local(n, a).edges_x() for n, a, _ in self.section_spans()]
            return np.sort(np.concatenate(parts)) if parts else np.zeros(0)
        if self.name == "gaps":
            return np.sort(self.gaps_x().ravel())
        if self.name == "stairs" and self.num_stairs:
            up = x0 + np.arange(self.num_stairs) * self.stair_depth
            down_start = x0 + (self.num_stairs + 2) * self.stair_depth
            down = down_start + np.arange(self.num_stairs) * self.stair_depth
            return np.concatenate([up, down])
        return np.zeros(0)

    def gaps_x(self) -> np.ndarray:
        """(N, 2) x (m) of where every gap begins and ends; (0, 2) on terrain without gaps."""
        if self.name == "mixed":
            parts = [self._local(n, a).gaps_x() for n, a, _ in self.section_spans() if n == "gaps"]
            return np.concatenate(parts) if parts else np.zeros((0, 2))
        if self.name != "gaps" or not self.num_gaps:
            return np.zeros((0, 2))
        starts = self.start_length_m + np.arange(self.num_gaps) * (self.gap_width + self.gap_spacing)
        return np.stack([starts, starts + self.gap_width], axis=1)

    def keep_out_x(self, margin_m: float) -> np.ndarray:
        """Merged (K, 2) x intervals (m) a foot should not touch down in: every gap widened by
        ``margin_m`` at both rims and every step nosing ± ``margin_m`` (foothold adaptation)."""
        spans = [(n, a) for n, a, _ in self.section_spans() if n == "stairs"]
        parts = [self._local(n, a).edges_x() for n, a in spans]
        steps = np.concatenate(parts) if parts else np.zeros(0)
        return keep_out_intervals(steps, self.gaps_x(), margin_m)

    def mean_slope_rad(self, x: float) -> float:
        """The ground's mean inclination along +x at ``x`` (rad, + rising): a ramp's angle, a
        flight of stairs' rise over run, 0 elsewhere (flat parts, gaps, rough boxes).

        The fall test measures the trunk's pitch against it, so a robot pitched along a
        ramp or a staircase is not taken for a fallen one.
        """
        x0 = self.start_length_m
        if self.name == "mixed":
            for name, start, end in self.section_spans():
                if start <= x < end:
                    return self._local(name, start).mean_slope_rad(x)
            return 0.0
        if self.name == "slopes":
            up_end = x0 + self.ramp_length_m
            down_start = up_end + 1.0
            if x0 <= x < up_end:
                return float(np.radians(self.slope_deg))
            if down_start <= x < down_start + self.ramp_length_m:
                return -float(np.radians(self.slope_deg))
        elif self.name == "stairs" and self.num_stairs:
            flight = self.num_stairs * self.stair_depth
            angle = float(np.arctan2(self.stair_height, self.stair_depth))
            if x0 <= x < x0 + flight:
                return angle
            down_start = x0 + flight + 2 * self.stair_depth
            if down_start <= x < down_start + flight:
                return -angle
        return 0.0

    def as_dict(self) -> dict:
        """The instance's fields (reset info and eval.json's ``terrain_instance``)."""
        return dataclasses.asdict(self)

    # What the env asks of every terrain; a course answers from x alone (it is a corridor along +x),
    # so it needs no world description (``world``, which a tile world answers from).
    @property
    def redraws_layout(self) -> bool:
        """A new seed draws a new layout (the rough boxes of ``random``), not only new sampled fields."""
        return "random" in (self.name, *self.sections)

    @property
    def course_finish_x(self) -> float | None:
        """x where the finish platform begins, None on flat ground (no finish)."""
        return None if self.name == "flat" else self.finish_x

    def section_at_xy(self, xy, world=None) -> str | None:
        """:meth:`section_at` at the point ``xy``."""
        return self.section_at(float(xy[0]))

    def level_pitch_rad(self, xy, yaw_rad: float, world=None) -> float:
        """The pitch (rad) of a trunk at ``xy`` heading ``yaw_rad`` that is level with the ground's
        mean slope under it (:meth:`mean_slope_rad`; nose down is positive, PyBullet's convention)."""
        slope = self.mean_slope_rad(float(xy[0]))
        if slope == 0.0:
            return 0.0
        return -float(np.arctan(np.tan(slope) * np.cos(yaw_rad)))

    def foot_edge_distance(self, feet: np.ndarray, world=None, within_m: float | None = None) -> np.ndarray:
        """Per foot (rows of ``feet``, world m), the distance along x to the nearest edge (inf: none,
        or farther than ``within_m``)."""
        edges = self.edges_x()
        if edges.size == 0:
            return np.full(len(feet), np.inf)
        distance = np.abs(feet[:, 0][:, None] - edges[None, :]).min(axis=1)
        return distance if within_m is None else np.where(distance <= within_m, distance, np.inf)

    def edges_ahead_behind(self, points: np.ndarray, yaw_rad: float, range_m: float, world=None) -> np.ndarray:
        """Per point, the distance along the course (x, m) to the next edge ahead, then from the last
        edge behind, clipped to ``range_m`` (:func:`env.observations.edge_distances`)."""
        return edge_distances(points[:, 0], self.edges_x(), range_m)

    def world(self, rng: np.random.Generator) -> World:
        """The boxes of this course (the robot stands on z = 0 at x = 0), drawn with ``rng``."""
        return build_course_world(self, rng)


def build_course_world(instance: TerrainInstance, rng: np.random.Generator) -> World:
    """The world of a course: the pit floor, the start platform, every section's boxes and the
    joins between them, the finish platform and the run-out; the robot stands on z = 0 at x = 0."""
    builder = _CourseBuilder(instance)
    if instance.name == "flat":
        builder.box(-FLAT_BEHIND_START_M, instance.course_length_m() + RUN_OUT_M, 0.0, width=FLAT_WIDTH_M)
        return builder.finish()
    spans = instance.section_spans()
    builder.box(-BEHIND_START_M, instance.start_length_m, 0.0)
    for k, (name, x0, x1) in enumerate(spans):
        if k and x0 - spans[k - 1][2] > 1e-6:
            builder.box(spans[k - 1][2], x0, 0.0)  # the flat join
        builder.kind = name
        _SECTIONS[name](builder, instance, x0, rng)
        builder.kind = "flat"
    end = spans[-1][2]
    builder.box(end, end + instance.finish_length_m + RUN_OUT_M, 0.0)
    return builder.finish()


class _CourseBuilder:
    """Collects a course's boxes: top surface given, extending down below the pit floor."""

    def __init__(self, instance: TerrainInstance):
        self.instance = instance
        self.boxes: list[Box] = []
        self.kind = "flat"  # the section being built: its boxes' colour
        self._count = 0
        self.box(-BEHIND_START_M, instance.course_length_m() + RUN_OUT_M, -PIT_DEPTH_M,
                 width=instance.course_width_m + 4)

    def box(self, x0: float, x1: float, top_z: float, width: float | None = None, y_center: float = 0.0,
            y_width: float | None = None, bottom_z: float | None = None) -> None:
        width = y_width or width or self.instance.course_width_m
        bottom = BOX_BOTTOM_Z_M if bottom_z is None else bottom_z
        half = ((x1 - x0) / 2, width / 2, (top_z - bottom) / 2)
        centre = ((x0 + x1) / 2, y_center, (top_z + bottom) / 2)
        self.add(Box(centre, half, 0.0, self.colour(), self.kind))

    def add(self, box: Box) -> None:
        self.boxes.append(box)

    def colour(self) -> tuple[float, ...]:
        """The next box's colour: its section's hue, consecutive boxes alternately lighter and
        darker, so every gap rim, step nosing and ramp edge shows in the window and in videos."""
        self._count += 1
        return tuple(section_colour(self.kind, self._count))

    def finish(self) -> World:
        half_width = self.instance.course_width_m / 2
        edges = [((x, -half_width), (x, half_width)) for x in self.instance.edges_x()]
        return World(boxes=self.boxes, edges_xy=np.array(edges, dtype=float).reshape(-1, 2, 2), legacy_multibodies=True)


SECTION_COLOURS = {
    "flat": (0.62, 0.62, 0.66),
    "gaps": (0.35, 0.55, 0.85),
    "stairs": (0.90, 0.60, 0.25),
    "slopes": (0.45, 0.75, 0.40),
    "random": (0.70, 0.45, 0.70),
}
"""RGB of each section kind's boxes (flat: the start, the joins, the finish, flat ground)."""


def section_colour(kind: str, i: int) -> list[float]:
    """RGBA of the ``i``-th box of a section of ``kind``: its hue, alternately ±12 % bright."""
    return list(shade(SECTION_COLOURS.get(kind, SECTION_COLOURS["flat"]), i))


def _gaps(b: _CourseBuilder, t: TerrainInstance, x: float, rng: np.random.Generator) -> None:
    """The platforms between the gaps (the gaps are the space between boxes)."""
    x += t.gap_width
    for _ in range(max(t.num_gaps - 1, 0)):
        b.box(x, x + t.gap_spacing, 0.0)
        x += t.gap_spacing + t.gap_width


def _stairs(b: _CourseBuilder, t: TerrainInstance, x: float, rng: np.random.Generator) -> None:
    """``num_stairs`` steps up, a two-tread landing, the same steps down."""
    for k in range(t.num_stairs):
        b.box(x, x + t.stair_depth, (k + 1) * t.stair_height)
        x += t.stair_depth
    if t.num_stairs:
        b.box(x, x + 2 * t.stair_depth, t.num_stairs * t.stair_height)
        x += 2 * t.stair_depth
    for k in range(t.num_stairs):
        b.box(x, x + t.stair_depth, (t.num_stairs - 1 - k) * t.stair_height)
        x += t.stair_depth


def _slopes(b: _CourseBuilder, t: TerrainInstance, x: float, rng: np.random.Generator) -> None:
    """Up ramp, 1 m flat top, down ramp. Ramps are thick boxes rotated about y."""
    angle = np.radians(t.slope_deg)
    rise = t.ramp_length_m * np.tan(angle)
    thickness = 0.2
    for direction, x_start, z_start in ((1, x, 0.0), (-1, x + t.ramp_length_m + 1.0, rise)):
        length = t.ramp_length_m / np.cos(angle)
        # Box of the ramp length, its top face passing through (x_start, z_start) and the far end.
        cx = x_start + t.ramp_length_m / 2
        cz = z_start + direction * rise / 2
        normal = np.array([-direction * np.sin(angle), np.cos(angle)])
        centre = np.array([cx, cz]) - normal * thickness / 2
        half = (length / 2, t.course_width_m / 2, thickness / 2)
        b.add(Box((centre[0], 0.0, centre[1]), half, -direction * angle, b.colour(), b.kind))
    top_x0 = x + t.ramp_length_m
    b.box(top_x0, top_x0 + 1.0, rise)


def _random(b: _CourseBuilder, t: TerrainInstance, x: float, rng: np.random.Generator) -> None:
    """Flat ground of the section's length with rough boxes of random heights on it."""
    end = x + t.section_length_m("random")
    b.box(x, end, 0.0)
    n_x = int(np.ceil((end - x) / t.box_size_m))
    n_y = int(np.ceil(t.course_width_m / t.box_size_m))
    for i in range(n_x):
        for j in range(n_y):
            height = rng.uniform(0.0, t.box_height_max_m)
            if height < 0.003:
                continue
            y = -t.course_width_m / 2 + (j + 0.5) * t.box_size_m
            b.box(x + i * t.box_size_m, x + (i + 1) * t.box_size_m, height, y_center=y, y_width=t.box_size_m,
                  bottom_z=-0.05)


_SECTIONS = {"gaps": _gaps, "stairs": _stairs, "slopes": _slopes, "random": _random}
