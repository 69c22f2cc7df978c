"""The world description: what every terrain builder makes and every physics back end builds.

A :class:`World` is data, not bodies: static boxes (a top surface, a bottom, an optional pitch
about y for ramps), heightfields (vertex heights on a square grid of ``cell_m``) and the edges
a foot should not stand on (2-D segments). PyBullet and MuJoCo build the same world from it,
and :meth:`World.height_at` gives the height of the ground anywhere without a simulator, so
both engines' ray casts can be tested against it.

Heightfield triangulation: every cell ``(i, j)`` (x index, y index) is split along the diagonal
from vertex ``(i, j)`` to vertex ``(i + 1, j + 1)``, as MuJoCo splits its heightfields; the
PyBullet back end builds the same triangles as a static mesh, so both engines collide with and
ray-cast the same surface.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

PIT_DEPTH_M = 1.0
"""Depth of the floor below gaps and pits (a foot that misses falls, and ray casts find it)."""
NEAR_WINDOW_M = 1.5
"""How far around a query ``World.height_at``'s cached neighbourhood of shapes reaches (m)."""
BOX_BOTTOM_Z_M = -PIT_DEPTH_M - 0.1
"""Where a terrain box's solid ends below ground unless told otherwise."""


@dataclass(frozen=True)
class Box:
    """A static box: centre and half extents (m) in the world frame, turned by ``pitch_rad``
    about the world y axis (a ramp), coloured ``rgba``; ``kind`` is the terrain kind it belongs to."""

    centre: tuple[float, float, float]
    half_extents: tuple[float, float, float]
    pitch_rad: float = 0.0
    rgba: tuple[float, float, float, float] = (0.62, 0.62, 0.66, 1.0)
    kind: str = "flat"
    group: int = -1
    """Boxes of one group (a tile) may be built as one body (a compound shape); -1: a body of its own."""

    def top_heights(self, xy: np.ndarray) -> np.ndarray:
        """Height (m) of the box's top face above the points ``xy`` (n, 2); −inf off its top."""
        cx, cy, cz = self.centre
        hx, hy, hz = self.half_extents
        x, y = xy[:, 0], xy[:, 1]
        if self.pitch_rad == 0.0:
            inside = (np.abs(x - cx) <= hx) & (np.abs(y - cy) <= hy)
            return np.where(inside, cz + hz, -np.inf)
        c, s = np.cos(self.pitch_rad), np.sin(self.pitch_rad)
        u = (x - cx - hz * s) / c  # the top face's own x coordinate under each point
        inside = (np.abs(u) <= hx) & (np.abs(y - cy) <= hy)
        return np.where(inside, cz - u * s + hz * c, -np.inf)

    def footprint(self) -> tuple[float, float, float, float]:
        """(x_min, x_max, y_min, y_max) of the box seen from above (m)."""
        cx, cy, _ = self.centre
        hx, hy, hz = self.half_extents
        c, s = abs(np.cos(self.pitch_rad)), abs(np.sin(self.pitch_rad))
        rx = hx * c + hz * s
        return cx - rx, cx + rx, cy - hy, cy + hy


@dataclass(frozen=True, eq=False)
class HeightField:
    """Vertex heights ``heights_m`` (nx, ny), x index first, on a grid of ``cell_m`` whose vertex
    (0, 0) is at ``origin_xy``; a solid from ``base_z_m`` up to the surface (module docstring)."""

    origin_xy: tuple[float, float]
    cell_m: float
    heights_m: np.ndarray
    base_z_m: float = BOX_BOTTOM_Z_M
    rgba: tuple[float, float, float, float] = (0.62, 0.62, 0.66, 1.0)
    kind: str = "flat"

    def __post_init__(self) -> None:
        h = np.asarray(self.heights_m, dtype=float)
        if h.ndim != 2 or min(h.shape) < 2 or not np.all(np.isfinite(h)):
            raise ValueError(f"a heightfield needs finite (nx >= 2, ny >= 2) heights, got shape {h.shape}")
        if not self.cell_m > 0:
            raise ValueError(f"heightfield cell_m must be positive, got {self.cell_m}")
        if self.base_z_m >= h.min():
            raise ValueError(f"heightfield base_z_m={self.base_z_m} must lie below its lowest point {h.min()}")
        object.__setattr__(self, "heights_m", h)

    @property
    def size_m(self) -> tuple[float, float]:
        nx, ny = self.heights_m.shape
        return (nx - 1) * self.cell_m, (ny - 1) * self.cell_m

    def footprint(self) -> tuple[float, float, float, float]:
        sx, sy = self.size_m
        x0, y0 = self.origin_xy
        return x0, x0 + sx, y0, y0 + sy

    def surface(self, xy: np.ndarray) -> np.ndarray:
        """Height (m) of the triangulated surface above the points ``xy`` (n, 2); −inf outside."""
        h = self.heights_m
        nx, ny = h.shape
        fx = (xy[:, 0] - self.origin_xy[0]) / self.cell_m
        fy = (xy[:, 1] - self.origin_xy[1]) / self.cell_m
        inside = (fx >= 0) & (fx <= nx - 1) & (fy >= 0) & (fy <= ny - 1)
        # np.minimum(np.maximum(...)) is np.clip without its per-call overhead (a hot path on the grid)
        i = np.minimum(np.maximum(np.floor(fx).astype(int), 0), nx - 2)
        j = np.minimum(np.maximum(np.floor(fy).astype(int), 0), ny - 2)
        u, w = np.minimum(np.maximum(fx - i, 0.0), 1.0), np.minimum(np.maximum(fy - j, 0.0), 1.0)
        z00, z10, z11, z01 = h[i, j], h[i + 1, j], h[i + 1, j + 1], h[i, j + 1]
        lower = z00 + u * (z10 - z00) + w * (z11 - z10)  # the triangle (i,j), (i+1,j), (i+1,j+1)
        upper = z00 + w * (z01 - z00) + u * (z11 - z01)  # the triangle (i,j), (i,j+1), (i+1,j+1)
        return np.where(inside, np.where(u >= w, lower, upper), -np.inf)

    def normals(self) -> np.ndarray:
        """Unit surface normals (nx·ny, 3) at the vertices, in :meth:`triangles`' vertex order (shading)."""
        gx, gy = np.gradient(self.heights_m, self.cell_m)
        n = np.stack([-gx, -gy, np.ones_like(gx)], axis=-1).reshape(-1, 3)
        return n / np.linalg.norm(n, axis=1, keepdims=True)

    def triangles(self) -> tuple[np.ndarray, np.ndarray]:
        """(vertices (nx·ny, 3), triangle indices (2 (nx−1)(ny−1), 3)) of the surface, wound upwards."""
        h = self.heights_m
        nx, ny = h.shape
        xs = self.origin_xy[0] + self.cell_m * np.arange(nx)
        ys = self.origin_xy[1] + self.cell_m * np.arange(ny)
        gx, gy = np.meshgrid(xs, ys, indexing="ij")
        vertices = np.column_stack([gx.ravel(), gy.ravel(), h.ravel()])
        i, j = np.meshgrid(np.arange(nx - 1), np.arange(ny - 1), indexing="ij")
        a, b, c, d = (i * ny + j).ravel(), ((i + 1) * ny + j).ravel(), ((i + 1) * ny + j + 1).ravel(), \
            (i * ny + j + 1).ravel()
        faces = np.concatenate([np.column_stack([a, b, c]), np.column_stack([a, c, d])])
        return vertices, faces


@dataclass(eq=False)
class World:
    """Everything a terrain builder makes: boxes, heightfields and edges (module docstring).

    edges_xy: (E, 2, 2) segments (m) on the ground where the height jumps: gap rims, step
    nosings, stone and platform borders; a foot planted on one is half on nothing.
    """

    boxes: list[Box] = field(default_factory=list)
    heightfields: list[HeightField] = field(default_factory=list)
    edges_xy: np.ndarray = field(default_factory=lambda: np.zeros((0, 2, 2)))
    floor_z_m: float = -PIT_DEPTH_M
    legacy_multibodies: bool = False
    """Build the boxes as PyBullet multibodies, as the courses always were (what their shipped
    policies replay bit for bit on); a tile world's are static rigid bodies."""

    def height_at(self, xy) -> np.ndarray:
        """Ground height (m) at the points ``xy`` (n, 2): the highest surface above each point,
        the pit floor where there is none. The level boxes near the points are tested all at once;
        ramps and heightfields one by one, only those whose footprint overlaps the points."""
        xy = np.atleast_2d(np.asarray(xy, dtype=float))
        x0, y0 = xy.min(axis=0)
        x1, y1 = xy.max(axis=0)
        near = self._near(x0, x1, y0, y1)
        top = np.full(len(xy), -np.inf)
        if near["level_top"].size:
            inside = ((np.abs(xy[:, 0, None] - near["level_x"]) <= near["level_hx"])
                      & (np.abs(xy[:, 1, None] - near["level_y"]) <= near["level_hy"]))
            top = np.maximum(top, np.where(inside, near["level_top"], -np.inf).max(axis=1))
        for shape, (p0, p1, p2, p3) in near["others"]:
            if p0 <= x1 and p1 >= x0 and p2 <= y1 and p3 >= y0:
                surface = shape.top_heights(xy) if isinstance(shape, Box) else shape.surface(xy)
                np.maximum(top, surface, out=top)
        return np.where(np.isfinite(top), top, self.floor_z_m)

    def _near(self, x0: float, x1: float, y0: float, y1: float) -> dict:
        """The shapes whose footprints meet a window around the query box (x0..x1, y0..y1), kept
        while queries stay inside it: a robot's queries all fall near it, and testing its few dozen
        neighbours instead of a grid's thousands of shapes is what makes a query cheap. A box of
        the window that no point is on adds nothing, so the heights are a full scan's. The level
        boxes as arrays (centre x, y, half extents, top z); the other shapes with their footprints,
        in the index's order."""
        window = getattr(self, "_window", None)
        if window is None or window[1] is not self._index() or not (
                window[0][0] <= x0 and x1 <= window[0][1] and window[0][2] <= y0 and y1 <= window[0][3]):
            index = self._index()
            bounds = (x0 - NEAR_WINDOW_M, x1 + NEAR_WINDOW_M, y0 - NEAR_WINDOW_M, y1 + NEAR_WINDOW_M)
            prints = index["prints"]
            keep = (prints[:, 0] <= bounds[1]) & (prints[:, 1] >= bounds[0]) & (prints[:, 2] <= bounds[3]) \
                & (prints[:, 3] >= bounds[2])
            level = np.flatnonzero(keep & index["level"])
            centre, half = index["centre"][level], index["half"][level]
            near = {"level_x": centre[:, 0], "level_y": centre[:, 1], "level_hx": half[:, 0], "level_hy": half[:, 1],
                    "level_top": centre[:, 2] + half[:, 2],
                    "others": [(index["shapes"][k], tuple(prints[k])) for k in np.flatnonzero(keep & ~index["level"])]}
            self._window = window = (bounds, index, near)
        return window[2]

    def _index(self) -> dict:
        """Every shape, its footprint, and the level boxes' centres and half extents as arrays,
        computed once (a built world does not change)."""
        key = (len(self.boxes), len(self.heightfields))
        if getattr(self, "_cache", None) is None or self._cache[0] != key:
            shapes = [*self.boxes, *self.heightfields]
            level = np.array([isinstance(s, Box) and s.pitch_rad == 0.0 for s in shapes], dtype=bool)
            centre = np.array([s.centre if isinstance(s, Box) else (0.0, 0.0, 0.0) for s in shapes]).reshape(-1, 3)
            half = np.array([s.half_extents if isinstance(s, Box) else (0.0, 0.0, 0.0) for s in shapes]).reshape(-1, 3)
            self._cache = (key, {"shapes": shapes, "prints": np.array([s.footprint() for s in shapes]).reshape(-1, 4),
                                 "level": level, "centre": centre, "half": half})
        return self._cache[1]

    def extent(self) -> tuple[float, float, float, float]:
        """(x_min, x_max, y_min, y_max) of everything built (m)."""
        prints = self._index()["prints"]
        return float(prints[:, 0].min()), float(prints[:, 1].max()), float(prints[:, 2].min()), float(prints[:, 3].max())

    def edge_distance(self, xy: np.ndarray, within_m: float | None = None) -> np.ndarray:
        """Distance (m) in the ground plane from each point ``xy`` (n, 2) to its nearest edge (inf:
        none). With ``within_m`` (at most :data:`NEAR_WINDOW_M`), a distance beyond it comes back
        as inf, and only the edges near the points are measured (a window around the query kept
        while queries stay inside it, as :meth:`height_at` keeps its shapes): a grid has thousands
        of edges, a reward asking whether a foot stands on one needs the few near it."""
        xy = np.atleast_2d(np.asarray(xy, dtype=float))
        if not len(self.edges_xy):
            return np.full(len(xy), np.inf)
        if within_m is None:
            return _segment_distance(xy, self.edges_xy)
        if not (0 <= within_m <= NEAR_WINDOW_M):
            raise ValueError(f"within_m must lie in [0, {NEAR_WINDOW_M}] m, got {within_m}")
        x0, y0 = xy.min(axis=0) - within_m
        x1, y1 = xy.max(axis=0) + within_m
        window = getattr(self, "_edge_window", None)
        if window is None or window[1] is not self.edges_xy or not (
                window[0][0] <= x0 and x1 <= window[0][1] and window[0][2] <= y0 and y1 <= window[0][3]):
            bounds = (x0 - NEAR_WINDOW_M, x1 + NEAR_WINDOW_M, y0 - NEAR_WINDOW_M, y1 + NEAR_WINDOW_M)
            lo, hi = self.edges_xy.min(axis=1), self.edges_xy.max(axis=1)
            keep = (lo[:, 0] <= bounds[1]) & (hi[:, 0] >= bounds[0]) & (lo[:, 1] <= bounds[3]) & (hi[:, 1] >= bounds[2])
            self._edge_window = window = (bounds, self.edges_xy, self.edges_xy[keep])
        near = window[2]
        if not len(near):
            return np.full(len(xy), np.inf)
        distance = _segment_distance(xy, near)
        return np.where(distance <= within_m, distance, np.inf)


def _segment_distance(xy: np.ndarray, edges: np.ndarray) -> np.ndarray:
    """Per point (n, 2), the distance (m) to the nearest of the segments ``edges`` (E, 2, 2)."""
    a, b = edges[:, 0], edges[:, 1]
    ab = b - a
    t = np.einsum("pek,ek->pe", xy[:, None, :] - a[None], ab) / np.maximum(np.einsum("ek,ek->e", ab, ab), 1e-12)
    closest = a[None] + np.clip(t, 0.0, 1.0)[..., None] * ab[None]
    return np.linalg.norm(xy[:, None, :] - closest, axis=2).min(axis=1)


def shade(rgb, i: int) -> tuple[float, float, float, float]:
    """RGBA of the ``i``-th box of a kind of colour ``rgb``: alternately ±12 % bright, so every
    rim, nosing and edge between two boxes shows in the window and in videos."""
    scale = 1.12 if i % 2 else 0.88
    return (*np.clip(np.asarray(rgb, dtype=float) * scale, 0.0, 1.0).tolist(), 1.0)


def rectangle_edges(x0: float, x1: float, y0: float, y1: float) -> np.ndarray:
    """The four border segments (4, 2, 2) of an axis-aligned rectangle."""
    corners = np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]])
    return np.stack([corners, np.roll(corners, -1, axis=0)], axis=1)


@dataclass
class BuiltTerrain:
    """A world built into a simulator: the instance and description it came from, and the
    simulator's handles of its bodies (PyBullet body ids; empty in MuJoCo, where it is one model)."""

    instance: object
    world: World
    body_ids: list[int] = field(default_factory=list)
