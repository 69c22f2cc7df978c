"""A world of tiles: ``terrain="grid"`` (rows of difficulty × columns of kinds) or ``terrain=KIND``
(the world filled with tiles of one kind around the start), as legged_gym's terrain grid.

Grid: tile (row r, column c) covers x ∈ [r L, (r + 1) L] and y ∈ [(c − C/2) L, (c + 1 − C/2) L]
for tiles of side L = ``tile_size_m``; row r is built at difficulty
``lo + (hi − lo) r / (rows − 1)`` (``difficulty_range``), column c holds the kind its share of
``proportions`` gives it (legged_gym's rule: columns in order, each kind its share of them).
``border_m`` of level ground surrounds the grid. A robot spawns at a tile's centre; with
``curriculum`` its row rises when it walked more than half a tile from where it started, and
falls when it walked less than half of what its command asked (:func:`next_row`); with
``rows_per_kind`` each env keeps a row per kind and moves only the row of the kind it just
walked on, so an easy kind's promotions do not lift a hard kind above what the robot can do.

Fill (``terrain=KIND``): ``tiles_per_side`` × ``tiles_per_side`` tiles of KIND, each with its own
random draw, the centre tile centred on the origin where the robot starts: 9 tiles of 8 m reach
36 m in every direction, more than a 20 s episode at 1.5 m/s walks.

The world is built once per env (reset is a teleport), from the env's layout seed.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

import numpy as np

from env.footholds import keep_out_intervals
from env.terrain.edges import edges_along, segment_crossings
from env.terrain.tiles import TILE_KINDS, SubTerrain, TileGeometry, tile_colour, tile_config
from env.terrain.world import BOX_BOTTOM_Z_M, PIT_DEPTH_M, Box, World

GRID_NAME = "grid"
MAX_TILES = 400
"""At most this many tiles in one world (a 20 × 20 grid of 8 m tiles is 160 m across)."""
MAX_WORLD_SIDE_M = 400.0
LEVEL_PITCH_PROBE_M = 0.3
"""The fall test's ground slope on tiles: the height difference this far ahead and behind the trunk."""
LEVEL_PITCH_OFFSETS_M = np.linspace(-LEVEL_PITCH_PROBE_M, LEVEL_PITCH_PROBE_M, 7)
"""Where along the heading (m) that slope is probed (centred on the trunk)."""
LEVEL_PITCH_INV_SS = 1.0 / float(LEVEL_PITCH_OFFSETS_M @ LEVEL_PITCH_OFFSETS_M)
FLOOR_BELOW_LOWEST_M = 0.2
"""The pit floor lies 1 m down, or this far below the lowest ground of a deeper tile (an inverted pyramid)."""
DEFAULT_GRID_KINDS = ("flat", "rough", "pyramid_slopes", "pyramid_stairs", "discrete_obstacles", "stepping_stones",
                      "gap", "wave")
"""The default grid's columns, one each: the kinds the grid runs of ``models/`` trained on (a kind
registered later, the pits for one, joins a grid by name, so no default moves a shipped run)."""
WORLD_FIELDS = ("tile_size_m", "tiles_per_side", "friction")
"""Options of ``terrain=KIND`` that shape the world; every other option is the kind's own."""


@dataclass(frozen=True)
class TileTerrainConfig:
    """A tile world: ``name`` is ``grid`` or a tile kind (module docstring for the layout).

    kinds / proportions / columns: the grid's kinds (default :data:`DEFAULT_GRID_KINDS`), their
        shares of the columns (default equal; every share >= 0, their sum > 0) and the number of
        columns (default one per kind).
    rows: difficulty levels; difficulty_range: the difficulty of the first and last row.
    kind_options: per kind, its own options (``{pyramid_stairs: {stair_depth: 0.35}}``); on a
        fill, the kind's options (``difficulty``, ``height_range_m``, ...).
    tile_size_m: side of a tile (m); border_m: level ground around a grid (m);
    tiles_per_side: a fill's tiles along each side (odd, so the start is at a tile's centre).
    friction: the ground's friction coefficient.
    curriculum: on a grid, move each env's row by :func:`next_row` after every episode.
    rows_per_kind: with ``curriculum``, each env keeps one row per kind (the last episode's
        kind's row moves; the next episode starts on its own kind's row).
    start_row_max: curriculum start rows are uniform in 0 … this (default the lower half).
    """

    name: str = GRID_NAME
    kinds: tuple = DEFAULT_GRID_KINDS
    proportions: tuple | None = None
    columns: int | None = None
    rows: int = 10
    difficulty_range: tuple = (0.0, 1.0)
    kind_options: dict = field(default_factory=dict)
    tile_size_m: float = 8.0
    border_m: float = 8.0
    tiles_per_side: int = 9
    friction: float = 1.0
    curriculum: bool = True
    rows_per_kind: bool = False
    start_row_max: int | None = None

    def __post_init__(self) -> None:
        if self.name != GRID_NAME and self.name not in TILE_KINDS:
            raise ValueError(f"unknown tile terrain {self.name!r}; known: grid, {', '.join(TILE_KINDS)}")
        kinds = (self.kinds,) if isinstance(self.kinds, str) else tuple(self.kinds)
        if self.name != GRID_NAME:
            kinds = (self.name,)
        if not kinds:
            raise ValueError("grid kinds must name at least one terrain kind")
        for k in kinds:
            if k not in TILE_KINDS:
                raise ValueError(f"unknown terrain kind {k!r} in kinds; known kinds: {', '.join(TILE_KINDS)}")
        object.__setattr__(self, "kinds", kinds)
        shares = np.ones(len(kinds)) if self.proportions is None else np.asarray(self.proportions, dtype=float)
        if shares.shape != (len(kinds),) or not np.all(np.isfinite(shares)) or np.any(shares < 0) or shares.sum() <= 0:
            raise ValueError(f"proportions must be {len(kinds)} non-negative numbers with a positive sum (one per "
                             f"kind), got {self.proportions!r}")
        object.__setattr__(self, "proportions", tuple(float(s) for s in shares / shares.sum()))
        unknown = sorted(set(self.kind_options) - set(TILE_KINDS))
        if unknown:
            raise ValueError(f"kind_options for unknown terrain kinds {unknown}; known kinds: {', '.join(TILE_KINDS)}")
        _check_range("tile_size_m", self.tile_size_m, 2.0, 50.0)
        _check_range("border_m", self.border_m, 0.0, 100.0)
        _check_range("friction", self.friction, 0.05, 3.0)
        for name in ("rows", "tiles_per_side") + (() if self.columns is None else ("columns",)):
            value = getattr(self, name)
            if not (isinstance(value, (int, np.integer)) and value >= 1):
                raise ValueError(f"{name} must be a positive integer, got {value!r}")
        if self.name != GRID_NAME and self.tiles_per_side % 2 == 0:
            raise ValueError(f"tiles_per_side must be odd (the start at a tile's centre), got {self.tiles_per_side}")
        lo, hi = _pair("difficulty_range", self.difficulty_range)
        if not (0.0 <= lo <= hi <= 1.0):
            raise ValueError(f"difficulty_range must satisfy 0 <= low <= high <= 1, got {self.difficulty_range!r}")
        object.__setattr__(self, "difficulty_range", (lo, hi))
        rows, cols = self.shape
        if rows * cols > MAX_TILES or max(rows, cols) * self.tile_size_m + 2 * self.border_m > MAX_WORLD_SIDE_M:
            raise ValueError(f"a {rows} x {cols} grid of {self.tile_size_m} m tiles is too large (at most {MAX_TILES} "
                             f"tiles and {MAX_WORLD_SIDE_M:.0f} m across)")
        if self.rows_per_kind and not (self.name == GRID_NAME and self.curriculum):
            raise ValueError("rows_per_kind moves the grid curriculum's rows: it needs terrain 'grid' with curriculum: true")
        if self.start_row_max is not None and not (0 <= self.start_row_max < self.rows):
            raise ValueError(f"start_row_max must lie in 0 … rows − 1 = {self.rows - 1}, got {self.start_row_max}")
        for kind in set(kinds):
            for d in (self.difficulty_range if self.name == GRID_NAME else (None,)):
                tile = self.tile(kind, d)
                if tile.min_size_m() > self.tile_size_m:
                    raise ValueError(f"{kind} needs tiles of at least {tile.min_size_m():.2f} m, tile_size_m is "
                                     f"{self.tile_size_m}")

    @property
    def shape(self) -> tuple[int, int]:
        """(rows, columns) of tiles."""
        if self.name != GRID_NAME:
            return self.tiles_per_side, self.tiles_per_side
        return self.rows, self.columns or len(self.kinds)

    def tile(self, kind: str, difficulty: float | None) -> SubTerrain:
        """The builder config of one tile of ``kind`` (its options; at ``difficulty`` unless None)."""
        config = tile_config(kind, self.kind_options.get(kind))
        return config if difficulty is None else config.at(difficulty)

    def row_difficulty(self, row: int) -> float:
        lo, hi = self.difficulty_range
        return lo if self.rows == 1 else lo + (hi - lo) * row / (self.rows - 1)

    def column_kinds(self) -> tuple[str, ...]:
        """The kind of each column (a fill: its kind everywhere)."""
        _, cols = self.shape
        if self.name != GRID_NAME:
            return (self.name,) * cols
        edges = np.cumsum(self.proportions)
        return tuple(self.kinds[int(np.searchsorted(edges, (c + 0.5) / cols))] for c in range(cols))

    def sample(self, rng: np.random.Generator) -> "TileTerrainInstance":
        """The instance (a tile world is drawn once, from the layout seed, when it is built)."""
        return TileTerrainInstance(self)


def _pair(name, value) -> tuple[float, float]:
    try:
        lo, hi = (float(v) for v in value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be (low, high), got {value!r}") from None
    return lo, hi


def _check_range(name: str, value, lo: float, hi: float) -> None:
    if not (isinstance(value, (int, float)) and np.isfinite(value) and lo <= value <= hi):
        raise ValueError(f"{name} must lie in [{lo}, {hi}], got {value!r}")


def fill_config(kind: str, options: dict | None) -> TileTerrainConfig:
    """``terrain=KIND`` with ``terrain_options``: the world fields, the rest the kind's own options."""
    options = dict(options or {})
    world = {k: options.pop(k) for k in WORLD_FIELDS if k in options}
    tile_config(kind, options)  # the kind's own options, checked with its own message
    return TileTerrainConfig(name=kind, kind_options={kind: options}, **world)


@dataclass(frozen=True)
class TileTerrainInstance:
    """A tile world as the env sees it: where every tile is and what it holds."""

    config: TileTerrainConfig

    @property
    def name(self) -> str:
        return self.config.name

    @property
    def friction(self) -> float:
        return self.config.friction

    @property
    def sections(self) -> tuple:
        return ()

    def as_dict(self) -> dict:
        """The world's config fields (reset info and eval.json's ``terrain_instance``)."""
        return dataclasses.asdict(self.config)

    redraws_layout = False
    course_finish_x = None
    finish_x = None

    @property
    def origin_xy(self) -> np.ndarray:
        """The corner of tile (0, 0)."""
        rows, cols = self.config.shape
        size = self.config.tile_size_m
        if self.name == GRID_NAME:
            return np.array([0.0, -cols * size / 2])
        return np.array([-rows * size / 2, -cols * size / 2])

    def tile_centre(self, row: int, column: int) -> np.ndarray:
        return self.origin_xy + self.config.tile_size_m * (np.array([row, column]) + 0.5)

    def tile_at(self, xy) -> tuple[int, int] | None:
        """(row, column) of the tile under ``xy``, None off the tiles."""
        rows, cols = self.config.shape
        r, c = np.floor((np.asarray(xy[:2], dtype=float) - self.origin_xy) / self.config.tile_size_m).astype(int)
        return (int(r), int(c)) if 0 <= r < rows and 0 <= c < cols else None

    def tile_builder(self, row: int, column: int) -> SubTerrain:
        kind = self.config.column_kinds()[column]
        difficulty = self.config.row_difficulty(row) if self.name == GRID_NAME else None
        return self.config.tile(kind, difficulty)

    def world(self, rng: np.random.Generator) -> World:
        """Every tile, the level border around a grid, and the pit floor under it all."""
        rows, cols = self.config.shape
        size = self.config.tile_size_m
        boxes, fields, edges = [], [], []
        spawn_z = np.zeros((rows, cols))
        for r in range(rows):
            for c in range(cols):
                geometry: TileGeometry = self.tile_builder(r, c).build(rng, self.origin_xy + size * np.array([r, c]),
                                                                        size)
                group = r * cols + c
                boxes += [dataclasses.replace(box, group=group) for box in geometry.boxes]
                fields += geometry.heightfields
                edges += geometry.edges_xy
                spawn_z[r, c] = geometry.spawn_z_m
        object.__setattr__(self, "_spawn_z", spawn_z)  # a cache of the built world, not part of the instance
        x0, y0 = self.origin_xy
        x1, y1 = x0 + rows * size, y0 + cols * size
        b = self.config.border_m
        if b > 0:
            half_z = -BOX_BOTTOM_Z_M / 2
            for bx0, bx1, by0, by1 in ((x0 - b, x1 + b, y1, y1 + b), (x0 - b, x1 + b, y0 - b, y0),
                                       (x1, x1 + b, y0, y1), (x0 - b, x0, y0, y1)):
                boxes.append(Box(((bx0 + bx1) / 2, (by0 + by1) / 2, -half_z), ((bx1 - bx0) / 2, (by1 - by0) / 2, half_z),
                                 0.0, tile_colour("flat", 0), "flat"))
        lowest = min([bx.centre[2] + bx.half_extents[2] for bx in boxes] + [float(f.heights_m.min()) for f in fields])
        floor_top = min(-PIT_DEPTH_M, lowest - FLOOR_BELOW_LOWEST_M)
        floor = Box(((x0 + x1) / 2, (y0 + y1) / 2, floor_top - 0.5), ((x1 - x0) / 2 + b + 2, (y1 - y0) / 2 + b + 2, 0.5),
                    0.0, (0.35, 0.35, 0.38, 1.0), "floor")
        return World(boxes=[floor, *boxes], heightfields=fields, floor_z_m=floor_top,
                     edges_xy=np.concatenate(edges) if edges else np.zeros((0, 2, 2)))

    def spawn(self, row: int, column: int) -> tuple[np.ndarray, float]:
        """The xy (m) of tile (row, column)'s centre and the ground height there (after ``world``)."""
        return self.tile_centre(row, column), float(self._spawn_z[row, column])

    def start_tile(self) -> tuple[int, int]:
        """Where a robot starts without a curriculum: a fill's centre tile, or the grid's (0, 0)."""
        rows, cols = self.config.shape
        return (rows // 2, cols // 2) if self.name != GRID_NAME else (0, 0)

    def section_at_xy(self, xy, world: World | None = None) -> str | None:
        """The kind of the tile under ``xy`` (None on the border)."""
        tile = self.tile_at(xy)
        return None if tile is None else self.config.column_kinds()[tile[1]]

    def level_pitch_rad(self, xy, yaw_rad: float, world: World) -> float:
        """The pitch (rad, nose down positive) of a trunk at ``xy`` heading ``yaw_rad`` that is level
        with the ground: the least-squares rise of the ground over ±0.3 m along the heading, from the
        world description, pits and gaps left out (a gap is no slope, as on a course)."""
        return self.level_pitch_from(world.height_at(self.level_pitch_points(xy, yaw_rad)), world.floor_z_m)

    @staticmethod
    def level_pitch_points(xy, yaw_rad: float) -> np.ndarray:
        """Where :meth:`level_pitch_rad` probes the ground (7, 2): ±0.3 m along the heading."""
        s = LEVEL_PITCH_OFFSETS_M
        points = np.empty((len(s), 2))
        points[:, 0] = xy[0] + s * math.cos(yaw_rad)
        points[:, 1] = xy[1] + s * math.sin(yaw_rad)
        return points

    @staticmethod
    def level_pitch_from(heights: np.ndarray, floor_z_m: float) -> float:
        """:meth:`level_pitch_rad` from the ground heights at its probes."""
        s = LEVEL_PITCH_OFFSETS_M
        solid = heights > floor_z_m + 0.05
        if solid.all():  # the offsets are centred: the slope is Σ s h / Σ s²
            return -math.atan(float(s @ heights) * LEVEL_PITCH_INV_SS)
        if solid.sum() < 2 or np.ptp(s[solid]) < LEVEL_PITCH_PROBE_M:
            return 0.0
        s, h = s[solid], heights[solid]
        s_centred = s - s.mean()
        grade = float(s_centred @ (h - h.mean())) / float(s_centred @ s_centred)  # the least-squares line's slope
        return -math.atan(grade)

    def keep_out_along(self, world: World, point, yaw_rad: float, margin_m: float, reach_m: float = 1.0) -> np.ndarray:
        """Foothold adaptation on tiles: merged keep-out intervals (K, 2) in metres along the heading
        ``yaw_rad`` from ``point``, out to ``reach_m`` ahead (and 0.3 m behind): every edge the line
        crosses ± ``margin_m``, and every stretch between two crossings that is a pit (a gap, the
        water between stepping stones) widened by ``margin_m``."""
        heading = np.array([np.cos(yaw_rad), np.sin(yaw_rad)])
        origin = np.asarray(point[:2], dtype=float)
        t = segment_crossings(origin[None], heading, world.edges_xy)[0]
        t = np.unique(t[np.isfinite(t) & (t > -0.3) & (t < reach_m)])
        if not t.size:
            return np.zeros((0, 2))
        middles = origin + ((t[:-1] + t[1:]) / 2)[:, None] * heading
        pits = world.height_at(middles) < world.floor_z_m + 0.05 if len(middles) else np.zeros(0, bool)
        gaps = np.stack([t[:-1], t[1:]], axis=1)[pits]
        return keep_out_intervals(t, gaps, margin_m)

    def foot_edge_distance(self, feet: np.ndarray, world: World, within_m: float | None = None) -> np.ndarray:
        """Per foot, the distance in the ground plane (m) to the nearest edge (inf: none, or
        farther than ``within_m``: :meth:`World.edge_distance`)."""
        return world.edge_distance(feet[:, :2], within_m)

    def edges_ahead_behind(self, points: np.ndarray, yaw_rad: float, range_m: float, world: World) -> np.ndarray:
        """Per point, the distance along the heading to the next edge ahead, then from the last behind."""
        return edges_along(points, yaw_rad, world.edges_xy, range_m)


def next_row(row: int, walked_m: float, commanded_m: float, fell: bool, config: TileTerrainConfig,
             rng: np.random.Generator) -> int:
    """The row of the next episode after one that started on ``row``.

    legged_gym's rule, with the command's own displacement as the measure: ``walked_m`` is the
    trunk's distance from its spawn, ``commanded_m`` the length of the displacement the command
    asked for (its velocity summed along the trunk's heading), so a turn that asks for a circle is
    not taken for a failure to walk. One row down after a fall, or when it walked less than half
    the commanded displacement; one row up when it walked more than half a tile, or at least 80 %
    of a commanded displacement of a quarter tile or more; promoted past the top row, a random row
    (so the top stays in the mix without forgetting the rest)."""
    if fell:
        return max(row - 1, 0)
    tracked = commanded_m >= config.tile_size_m / 4 and walked_m >= 0.8 * commanded_m
    if walked_m > config.tile_size_m / 2 or tracked:
        return int(rng.integers(config.rows)) if row + 1 >= config.rows else row + 1
    if walked_m < 0.5 * commanded_m:
        return max(row - 1, 0)
    return row
