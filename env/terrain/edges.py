"""Distances from points to a terrain's edges along a direction (pure numpy)."""

from __future__ import annotations

import numpy as np


def edge_distances(foot_x: np.ndarray, edges_x: np.ndarray, range_m: float) -> np.ndarray:
    """Per foot, the distance (m) to the next edge ahead, then from the last edge behind,
    clipped to ``range_m`` (also the value where there is none): 4 ahead, then 4 behind."""
    if edges_x.size == 0:
        return np.full(2 * len(foot_x), range_m)
    d = edges_x[None, :] - foot_x[:, None]
    ahead = np.where(d > 0, d, np.inf).min(axis=1)
    behind = np.where(d <= 0, -d, np.inf).min(axis=1)
    return np.minimum(np.concatenate([ahead, behind]), range_m)


def segment_crossings(points: np.ndarray, direction: np.ndarray, segments: np.ndarray) -> np.ndarray:
    """Signed distances (P, E) along the unit ``direction`` from each point (P, 2) to where its
    line crosses each segment (E, 2, 2); NaN where the line misses a segment or runs parallel to it."""
    if not len(segments):
        return np.full((len(points), 0), np.nan)
    a, b = segments[:, 0], segments[:, 1]
    ab = b - a
    denom = direction[0] * ab[:, 1] - direction[1] * ab[:, 0]  # cross(direction, ab)
    rel = a[None] - points[:, None]  # (P, E, 2)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (rel[..., 0] * ab[None, :, 1] - rel[..., 1] * ab[None, :, 0]) / denom[None]
        s = (rel[..., 0] * direction[1] - rel[..., 1] * direction[0]) / denom[None]
    hit = (np.abs(denom)[None] > 1e-12) & (s >= 0.0) & (s <= 1.0)
    return np.where(hit, t, np.nan)


def edges_along(points: np.ndarray, yaw_rad: float, segments: np.ndarray, range_m: float) -> np.ndarray:
    """Per point, the distance (m) along the heading ``yaw_rad`` to the next edge ahead, then from
    the last edge behind, clipped to ``range_m``: :func:`edge_distances` for edges in any direction."""
    direction = np.array([np.cos(yaw_rad), np.sin(yaw_rad)])
    t = segment_crossings(points[:, :2], direction, segments)
    ahead = np.where(t > 0, t, np.inf).min(axis=1, initial=np.inf)
    behind = np.where(t <= 0, -t, np.inf).min(axis=1, initial=np.inf)
    return np.minimum(np.concatenate([ahead, behind]), range_m)
