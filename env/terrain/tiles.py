"""Sub-terrain builders: one small class per kind of tile, registered by name (pure numpy).

Each kind is a frozen dataclass of its own parameters (units in the names) plus a
``difficulty`` in [0, 1]. A parameter left at None takes its value from the difficulty, between
the kind's easy and hard ends (``DIFFICULTY``, or the config's own ``ranges``); a parameter given
explicitly overrides it; with
no options at all a kind builds at difficulty 0.5. ``build`` makes the tile's boxes,
heightfields and edges on a square of ``size_m`` whose corner is ``origin_xy``, with the tile's
border at z = 0 so neighbouring tiles meet, and a spawn area at its centre.

Adding a kind is one class here with ``@register_tile`` (and its tests): the grid, both physics
back ends, the heightmap and the fall test take it from there.

| kind | parameters (easy → hard) |
|---|---|
| ``flat`` | none |
| ``rough`` | ``height_range_m`` 0.01 → 0.10 (uniform random heights, peak to peak), ``feature_size_m`` 0.2 |
| ``pyramid_slopes`` | ``slope_deg`` 5 → 25, ``inverted`` (down into a pit), ``platform_m`` 1.5 |
| ``pyramid_stairs`` | ``stair_height`` 0.02 → 0.15, ``stair_depth`` 0.30, ``inverted``, ``platform_m`` 1.5 |
| ``pyramid_slopes_pit`` / ``pyramid_stairs_pit`` | the same, inverted by default: a robot spawned at the centre climbs out first |
| ``discrete_obstacles`` | ``obstacle_height_m`` 0.02 → 0.10, ``num_obstacles`` 40, ``obstacle_size_m`` (0.3, 1.0) |
| ``stepping_stones`` | ``stone_size_m`` 0.8 → 0.35, ``stone_gap_m`` 0.02 → 0.25 (a pit below) |
| ``gap`` | ``gap_width`` 0.05 → 0.40 (a platform ringed by a gap), ``platform_m`` 2.0 |
| ``wave`` | ``wave_amplitude_m`` 0.02 → 0.15, ``num_waves`` 4 |
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np

from env.terrain.world import BOX_BOTTOM_Z_M, Box, HeightField, rectangle_edges, shade

DEFAULT_DIFFICULTY = 0.5
TILE_COLOURS = {
    "flat": (0.62, 0.62, 0.66),
    "rough": (0.60, 0.50, 0.38),
    "pyramid_slopes": (0.45, 0.75, 0.40),
    "pyramid_stairs": (0.90, 0.60, 0.25),
    "pyramid_slopes_pit": (0.35, 0.62, 0.32),
    "pyramid_stairs_pit": (0.80, 0.45, 0.20),
    "discrete_obstacles": (0.70, 0.45, 0.70),
    "stepping_stones": (0.35, 0.65, 0.70),
    "gap": (0.35, 0.55, 0.85),
    "wave": (0.55, 0.70, 0.85),
}
"""RGB of each kind's geometry (boxes alternate ±12 % so every edge shows)."""


@dataclass
class TileGeometry:
    """What one tile's builder makes: boxes, heightfields, edges (E, 2, 2) and the ground height at
    its centre, where a robot spawns."""

    boxes: list[Box] = field(default_factory=list)
    heightfields: list[HeightField] = field(default_factory=list)
    edges_xy: list[np.ndarray] = field(default_factory=list)
    spawn_z_m: float = 0.0


TILE_KINDS: dict[str, type["SubTerrain"]] = {}
"""Kind name -> its builder class."""


def register_tile(cls):
    """Class decorator: make a :class:`SubTerrain` subclass buildable by its ``kind`` name."""
    TILE_KINDS[cls.kind] = cls
    return cls


def tile_config(kind: str, options: dict | None = None) -> "SubTerrain":
    """The builder config of ``kind`` with ``options`` (one clear error for an unknown kind or option)."""
    if kind not in TILE_KINDS:
        raise ValueError(f"unknown terrain kind {kind!r}; known kinds: {', '.join(TILE_KINDS)}")
    cls = TILE_KINDS[kind]
    options = dict(options or {})
    names = {f.name for f in dataclasses.fields(cls)}
    unknown = sorted(set(options) - names)
    if unknown:
        raise ValueError(f"unknown options {unknown} for terrain kind {kind}; known: {', '.join(sorted(names))}")
    return cls(**options)


@dataclass(frozen=True)
class SubTerrain:
    """Base of every tile kind: the difficulty and the rules that turn it into parameters."""

    difficulty: float | None = None
    ranges: tuple | dict | None = None
    """Per parameter of :attr:`DIFFICULTY`, its own (easy, hard) ends (``{slope_deg: [5, 32]}``): a
    grid whose top row is steeper than the kind's default, within :attr:`LIMITS`."""
    kind: ClassVar[str] = ""
    DIFFICULTY: ClassVar[dict[str, tuple[float, float]]] = {}
    """Parameter -> (easy, hard) value at difficulty 0 and 1."""
    LIMITS: ClassVar[dict[str, tuple[float, float]]] = {}
    """Parameter -> the buildable [low, high]."""

    def __post_init__(self) -> None:
        if self.difficulty is not None:
            d = self.difficulty
            if not (isinstance(d, (int, float)) and np.isfinite(d) and 0.0 <= d <= 1.0):
                raise ValueError(f"{self.kind}: difficulty must lie in [0, 1], got {d!r}")
        object.__setattr__(self, "ranges", self._checked_ranges())
        for name, value in self.resolved().items():
            if name not in self.LIMITS:
                continue
            lo, hi = self.LIMITS[name]
            if not (isinstance(value, (int, float, np.floating)) and np.isfinite(value) and lo <= value <= hi):
                raise ValueError(f"{self.kind}: {name}={value!r} is outside the buildable range [{lo}, {hi}]")

    def _checked_ranges(self) -> tuple:
        """:attr:`ranges` as sorted ``(parameter, (easy, hard))`` pairs (hashable, like the rest of
        the config), each parameter one the difficulty sets and both ends buildable."""
        if self.ranges is None:
            return ()
        items = self.ranges.items() if isinstance(self.ranges, dict) else self.ranges
        out = {}
        for name, ends in items:
            if name not in self.DIFFICULTY:
                raise ValueError(f"{self.kind}: ranges names {name!r}, which the difficulty does not set; "
                                 f"it sets: {', '.join(self.DIFFICULTY) or 'nothing'}")
            try:
                easy, hard = (float(v) for v in ends)
            except (TypeError, ValueError):
                raise ValueError(f"{self.kind}: ranges {name} must be two numbers (easy, hard), got {ends!r}") from None
            lo, hi = self.LIMITS.get(name, (-np.inf, np.inf))
            if not all(np.isfinite(v) and lo <= v <= hi for v in (easy, hard)):
                raise ValueError(f"{self.kind}: ranges {name}={list(ends)!r} leaves the buildable range [{lo}, {hi}]")
            out[name] = (easy, hard)
        return tuple(sorted(out.items()))

    def resolved(self) -> dict:
        """Every parameter's value: as given, else set by the difficulty (default 0.5) between
        its ends (:attr:`ranges`, else :attr:`DIFFICULTY`)."""
        d = DEFAULT_DIFFICULTY if self.difficulty is None else float(self.difficulty)
        ends = {**self.DIFFICULTY, **dict(self.ranges)}
        out = {}
        for f in dataclasses.fields(self):
            if f.name in ("difficulty", "ranges"):
                continue
            value = getattr(self, f.name)
            if value is None and f.name in ends:
                easy, hard = ends[f.name]
                value = easy + d * (hard - easy)
            out[f.name] = value
        return out

    def at(self, difficulty: float) -> "SubTerrain":
        """This config at another difficulty (explicit parameters stay)."""
        return dataclasses.replace(self, difficulty=float(difficulty))

    def build(self, rng: np.random.Generator, origin_xy: tuple[float, float], size_m: float) -> TileGeometry:
        """The tile on the square [x0, x0 + size] × [y0, y0 + size]; ``rng`` draws any randomness."""
        min_size = self.min_size_m()
        if size_m < min_size:
            raise ValueError(f"{self.kind}: a {size_m} m tile is too small for its parameters (needs >= {min_size:.2f} m)")
        return self._build(self.resolved(), rng, np.asarray(origin_xy, dtype=float), float(size_m))

    def min_size_m(self) -> float:
        return 1.0

    def _build(self, p: dict, rng: np.random.Generator, origin: np.ndarray, size: float) -> TileGeometry:
        raise NotImplementedError


class _Boxes:
    """A tile's boxes in its colours: tops given, solids down to ``bottom_z``."""

    def __init__(self, kind: str):
        self.kind = kind
        self.geometry = TileGeometry()
        self._count = 0

    def box(self, x0: float, x1: float, y0: float, y1: float, top_z: float, bottom_z: float = BOX_BOTTOM_Z_M) -> None:
        if x1 - x0 <= 1e-9 or y1 - y0 <= 1e-9:
            return
        bottom = min(bottom_z, top_z - 0.05)
        self._count += 1
        self.geometry.boxes.append(Box(((x0 + x1) / 2, (y0 + y1) / 2, (top_z + bottom) / 2),
                                       ((x1 - x0) / 2, (y1 - y0) / 2, (top_z - bottom) / 2),
                                       0.0, tile_colour(self.kind, self._count), self.kind))

    def ring(self, centre: np.ndarray, inner: float, outer: float, top_z: float) -> None:
        """A square ring of half-sizes ``inner`` to ``outer`` around ``centre`` (four boxes)."""
        cx, cy = centre
        self.box(cx - outer, cx + outer, cy + inner, cy + outer, top_z)
        self.box(cx - outer, cx + outer, cy - outer, cy - inner, top_z)
        self.box(cx + inner, cx + outer, cy - inner, cy + inner, top_z)
        self.box(cx - outer, cx - inner, cy - inner, cy + inner, top_z)

    def edge_square(self, centre: np.ndarray, half: float) -> None:
        cx, cy = centre
        self.geometry.edges_xy.append(rectangle_edges(cx - half, cx + half, cy - half, cy + half))


def tile_colour(kind: str, i: int) -> tuple[float, float, float, float]:
    """RGBA of the ``i``-th box of a tile of ``kind``: its hue, alternately ±12 % bright."""
    return shade(TILE_COLOURS.get(kind, TILE_COLOURS["flat"]), i)


def _heightfield(kind: str, origin: np.ndarray, size: float, cell_m: float, heights) -> TileGeometry:
    """A tile that is one heightfield: ``heights(x, y)`` (arrays of world x, y) at its vertices."""
    n = int(round(size / cell_m)) + 1
    xs = origin[0] + np.linspace(0.0, size, n)
    ys = origin[1] + np.linspace(0.0, size, n)
    gx, gy = np.meshgrid(xs, ys, indexing="ij")
    h = np.asarray(heights(gx, gy), dtype=float)
    field_ = HeightField((float(origin[0]), float(origin[1])), size / (n - 1), h,
                         base_z_m=min(BOX_BOTTOM_Z_M, float(h.min()) - 0.1), rgba=tile_colour(kind, 1), kind=kind)
    centre = origin + size / 2
    near = (np.abs(gx - centre[0]) <= 0.3) & (np.abs(gy - centre[1]) <= 0.3)
    return TileGeometry(heightfields=[field_], spawn_z_m=float(h[near].max()))


@register_tile
@dataclass(frozen=True)
class FlatTile(SubTerrain):
    """Level ground."""

    kind: ClassVar[str] = "flat"

    def _build(self, p, rng, origin, size):
        b = _Boxes(self.kind)
        b.box(origin[0], origin[0] + size, origin[1], origin[1] + size, 0.0)
        return b.geometry


@register_tile
@dataclass(frozen=True)
class RoughTile(SubTerrain):
    """Uniform random heights in ±``height_range_m`` / 2 on a ``feature_size_m`` grid, interpolated
    onto a heightfield of ``cell_m`` (legged_gym's random uniform terrain); the border at 0."""

    height_range_m: float | None = None
    feature_size_m: float = 0.2
    cell_m: float = 0.1
    kind: ClassVar[str] = "rough"
    DIFFICULTY: ClassVar[dict] = {"height_range_m": (0.01, 0.10)}
    LIMITS: ClassVar[dict] = {"height_range_m": (0.0, 0.3), "feature_size_m": (0.05, 2.0), "cell_m": (0.02, 0.5)}

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.feature_size_m < self.cell_m:
            raise ValueError(f"rough: feature_size_m={self.feature_size_m} must be >= cell_m={self.cell_m}")

    def _build(self, p, rng, origin, size):
        n = int(round(size / p["feature_size_m"])) + 1
        coarse = rng.uniform(-0.5, 0.5, (n, n)) * p["height_range_m"]
        coarse[[0, -1], :] = 0.0
        coarse[:, [0, -1]] = 0.0

        def heights(gx, gy):
            u, w = (gx - origin[0]) / size * (n - 1), (gy - origin[1]) / size * (n - 1)
            i, j = np.clip(np.floor(u).astype(int), 0, n - 2), np.clip(np.floor(w).astype(int), 0, n - 2)
            fu, fw = u - i, w - j
            return ((1 - fu) * (1 - fw) * coarse[i, j] + fu * (1 - fw) * coarse[i + 1, j]
                    + (1 - fu) * fw * coarse[i, j + 1] + fu * fw * coarse[i + 1, j + 1])

        return _heightfield(self.kind, origin, size, p["cell_m"], heights)


@register_tile
@dataclass(frozen=True)
class PyramidSlopesTile(SubTerrain):
    """Four slopes of ``slope_deg`` rising from the tile's border to a central platform of
    ``platform_m`` (``inverted``: down into a pit), as a heightfield of ``cell_m``."""

    slope_deg: float | None = None
    inverted: bool = False
    platform_m: float = 1.5
    cell_m: float = 0.1
    kind: ClassVar[str] = "pyramid_slopes"
    DIFFICULTY: ClassVar[dict] = {"slope_deg": (5.0, 25.0)}
    LIMITS: ClassVar[dict] = {"slope_deg": (0.0, 40.0), "platform_m": (0.5, 20.0), "cell_m": (0.02, 0.5)}

    def min_size_m(self) -> float:
        return self.platform_m + 1.0

    def _build(self, p, rng, origin, size):
        grade = np.tan(np.radians(p["slope_deg"])) * (-1.0 if p["inverted"] else 1.0)
        run = (size - p["platform_m"]) / 2

        def heights(gx, gy):
            border = np.minimum.reduce([gx - origin[0], origin[0] + size - gx, gy - origin[1], origin[1] + size - gy])
            return grade * np.clip(border, 0.0, run)

        return _heightfield(self.kind, origin, size, p["cell_m"], heights)


@register_tile
@dataclass(frozen=True)
class PyramidStairsTile(SubTerrain):
    """Square steps of ``stair_height`` and ``stair_depth`` from the tile's border up to a central
    platform of at least ``platform_m`` (``inverted``: down into a pit), whichever way one walks."""

    stair_height: float | None = None
    stair_depth: float = 0.30
    inverted: bool = False
    platform_m: float = 1.5
    kind: ClassVar[str] = "pyramid_stairs"
    DIFFICULTY: ClassVar[dict] = {"stair_height": (0.02, 0.15)}
    LIMITS: ClassVar[dict] = {"stair_height": (0.0, 0.3), "stair_depth": (0.1, 2.0), "platform_m": (0.5, 20.0)}

    def min_size_m(self) -> float:
        return self.platform_m + 2 * self.stair_depth

    def _build(self, p, rng, origin, size):
        b = _Boxes(self.kind)
        centre = origin + size / 2
        rise = p["stair_height"] * (-1.0 if p["inverted"] else 1.0)
        steps = int(np.floor((size - p["platform_m"]) / 2 / p["stair_depth"] + 1e-9))
        half = size / 2
        for k in range(steps):
            outer, inner = half - k * p["stair_depth"], half - (k + 1) * p["stair_depth"]
            b.ring(centre, inner, outer, (k + 1) * rise)
            b.edge_square(centre, outer)
        top = half - steps * p["stair_depth"]
        b.box(centre[0] - top, centre[0] + top, centre[1] - top, centre[1] + top, (steps + 1) * rise)
        b.edge_square(centre, top)
        b.geometry.spawn_z_m = (steps + 1) * rise
        return b.geometry


@register_tile
@dataclass(frozen=True)
class PyramidSlopesPitTile(PyramidSlopesTile):
    """Pyramid slopes down into a pit (``inverted`` by default): a robot spawned at the tile's
    centre climbs before it descends, where the raised pyramid has it descend first. A grid
    column of each trains both orders, as legged_gym's slopes up and down."""

    inverted: bool = True
    kind: ClassVar[str] = "pyramid_slopes_pit"


@register_tile
@dataclass(frozen=True)
class PyramidStairsPitTile(PyramidStairsTile):
    """Pyramid stairs down into a pit (``inverted`` by default): a robot spawned at the tile's
    centre climbs the flights out before it walks down the next tile's, where the raised pyramid
    has it descend first (legged_gym's stairs up and stairs down)."""

    inverted: bool = True
    kind: ClassVar[str] = "pyramid_stairs_pit"


@register_tile
@dataclass(frozen=True)
class DiscreteObstaclesTile(SubTerrain):
    """``num_obstacles`` boxes of random footprint in ``obstacle_size_m`` and height uniform in
    [``obstacle_height_m`` / 2, ``obstacle_height_m``] on level ground, clear of a central
    ``platform_m`` square."""

    obstacle_height_m: float | None = None
    num_obstacles: int = 40
    obstacle_size_m: tuple[float, float] = (0.3, 1.0)
    platform_m: float = 1.5
    kind: ClassVar[str] = "discrete_obstacles"
    DIFFICULTY: ClassVar[dict] = {"obstacle_height_m": (0.02, 0.10)}
    LIMITS: ClassVar[dict] = {"obstacle_height_m": (0.0, 0.5), "num_obstacles": (0, 500), "platform_m": (0.0, 20.0)}

    def __post_init__(self) -> None:
        super().__post_init__()
        try:
            lo, hi = (float(v) for v in self.obstacle_size_m)
        except (TypeError, ValueError):
            raise ValueError(f"discrete_obstacles: obstacle_size_m must be (low, high) m, got "
                             f"{self.obstacle_size_m!r}") from None
        if not (0.05 <= lo <= hi <= 5.0):
            raise ValueError(f"discrete_obstacles: obstacle_size_m must satisfy 0.05 <= low <= high <= 5, got {(lo, hi)}")
        object.__setattr__(self, "obstacle_size_m", (lo, hi))

    def min_size_m(self) -> float:
        return self.platform_m + 2 * self.obstacle_size_m[1]

    def _build(self, p, rng, origin, size):
        b = _Boxes(self.kind)
        b.box(origin[0], origin[0] + size, origin[1], origin[1] + size, 0.0)
        centre = origin + size / 2
        clear = p["platform_m"] / 2
        placed = 0
        for _ in range(50 * max(p["num_obstacles"], 1)):
            if placed == p["num_obstacles"]:
                break
            w, d = rng.uniform(*p["obstacle_size_m"], size=2)
            x = rng.uniform(origin[0], origin[0] + size - w)
            y = rng.uniform(origin[1], origin[1] + size - d)
            if x < centre[0] + clear and x + w > centre[0] - clear and y < centre[1] + clear and y + d > centre[1] - clear:
                continue
            height = rng.uniform(0.5, 1.0) * p["obstacle_height_m"]
            b.box(x, x + w, y, y + d, height, bottom_z=-0.05)
            b.geometry.edges_xy.append(rectangle_edges(x, x + w, y, y + d))
            placed += 1
        return b.geometry


@register_tile
@dataclass(frozen=True)
class SteppingStonesTile(SubTerrain):
    """Square stones of ``stone_size_m`` ``stone_gap_m`` apart, tops at z = 0, over a pit (the
    world's floor 1 m down), around a central platform of ``platform_m``; the outermost stones are
    cut at the tile's border, so tiles of stones meet without a wider gap."""

    stone_size_m: float | None = None
    stone_gap_m: float | None = None
    platform_m: float = 1.5
    kind: ClassVar[str] = "stepping_stones"
    DIFFICULTY: ClassVar[dict] = {"stone_size_m": (0.8, 0.35), "stone_gap_m": (0.02, 0.25)}
    LIMITS: ClassVar[dict] = {"stone_size_m": (0.1, 3.0), "stone_gap_m": (0.0, 1.0), "platform_m": (0.5, 20.0)}

    def min_size_m(self) -> float:
        return self.platform_m + 1.0

    def _build(self, p, rng, origin, size):
        b = _Boxes(self.kind)
        centre = origin + size / 2
        stone, pitch = p["stone_size_m"], p["stone_size_m"] + p["stone_gap_m"]
        clear = p["platform_m"] / 2
        b.box(centre[0] - clear, centre[0] + clear, centre[1] - clear, centre[1] + clear, 0.0)
        b.edge_square(centre, clear)
        inner = clear + p["stone_gap_m"] + pitch * np.arange(int(np.ceil(size / 2 / pitch)) + 1)
        inner = inner[inner < size / 2 - 0.05]  # each ring of stones' side nearest the centre
        outer = np.minimum(inner + stone, size / 2)  # the outermost stones end at the tile's border
        starts = np.concatenate([centre[0] - outer[::-1], [centre[0] - clear], centre[0] + inner])
        ends = np.concatenate([centre[0] - inner[::-1], [centre[0] + clear], centre[0] + outer])
        count = len(inner)
        for i, (x0, x1) in enumerate(zip(starts, ends)):
            for j, (y0, y1) in enumerate(zip(starts - centre[0] + centre[1], ends - centre[0] + centre[1])):
                if i == count and j == count:
                    continue  # the platform
                b.box(x0, x1, y0, y1, 0.0)
                b.geometry.edges_xy.append(rectangle_edges(x0, x1, y0, y1))
        return b.geometry


@register_tile
@dataclass(frozen=True)
class GapTile(SubTerrain):
    """A central platform of ``platform_m`` ringed by a gap of ``gap_width`` over a pit, level
    ground beyond it."""

    gap_width: float | None = None
    platform_m: float = 2.0
    kind: ClassVar[str] = "gap"
    DIFFICULTY: ClassVar[dict] = {"gap_width": (0.05, 0.40)}
    LIMITS: ClassVar[dict] = {"gap_width": (0.0, 1.5), "platform_m": (0.5, 20.0)}

    def min_size_m(self) -> float:
        return self.platform_m + 2 * (self.resolved()["gap_width"] + 0.3)

    def _build(self, p, rng, origin, size):
        b = _Boxes(self.kind)
        centre = origin + size / 2
        inner = p["platform_m"] / 2
        outer = inner + p["gap_width"]
        b.box(centre[0] - inner, centre[0] + inner, centre[1] - inner, centre[1] + inner, 0.0)
        b.ring(centre, outer, size / 2, 0.0)
        b.edge_square(centre, inner)
        b.edge_square(centre, outer)
        return b.geometry


@register_tile
@dataclass(frozen=True)
class WaveTile(SubTerrain):
    """Smooth waves z = A sin(2π n x / L) sin(2π n y / L) of amplitude ``wave_amplitude_m`` and
    ``num_waves`` periods across the tile, zero at its border, as a heightfield of ``cell_m``."""

    wave_amplitude_m: float | None = None
    num_waves: int = 4
    cell_m: float = 0.1
    kind: ClassVar[str] = "wave"
    DIFFICULTY: ClassVar[dict] = {"wave_amplitude_m": (0.02, 0.15)}
    LIMITS: ClassVar[dict] = {"wave_amplitude_m": (0.0, 0.5), "num_waves": (1, 40), "cell_m": (0.02, 0.5)}

    def _build(self, p, rng, origin, size):
        k = 2 * np.pi * int(p["num_waves"]) / size

        def heights(gx, gy):
            return p["wave_amplitude_m"] * np.sin(k * (gx - origin[0])) * np.sin(k * (gy - origin[1]))

        return _heightfield(self.kind, origin, size, p["cell_m"], heights)
