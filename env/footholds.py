"""Foothold adaptation: move a swinging foot's touchdown out of a gap or off a step's edge.

The CPG predicts where each foot will touch down (``ActionMapper.touchdowns``); this module
shifts a predicted touchdown that falls inside a keep-out interval of the course (a gap
widened by a margin on both rims, or a step nosing ± the margin) to the nearer border of
that interval, as model-based foothold adaptation does on a known or perceived terrain
map. Pure numpy; the env adds the shift to the policy's own stride-centre shift.

Per leg the shift is chosen during swing (θ in [0, π)) and held through the following
stance, so the planted foot's stride stays where it landed; the side (short of the gap or
past it) is fixed at the first swing step that needs a shift, so a prediction that
wanders across the middle of a gap does not flip the foot between rims.
"""

from __future__ import annotations

import numpy as np


def keep_out_intervals(edges_x: np.ndarray, gaps: np.ndarray, margin_m: float) -> np.ndarray:
    """Merged, sorted keep-out intervals (K, 2) along x (m): every gap (N, 2) widened by
    ``margin_m`` on both sides and every step edge in ``edges_x`` ± ``margin_m``."""
    parts = [np.asarray(gaps, dtype=float).reshape(-1, 2) + np.array([-margin_m, margin_m])]
    edges = np.asarray(edges_x, dtype=float).reshape(-1)
    parts.append(np.stack([edges - margin_m, edges + margin_m], axis=1))
    intervals = np.concatenate(parts)
    if intervals.size == 0:
        return np.zeros((0, 2))
    intervals = intervals[np.argsort(intervals[:, 0])]
    merged = [intervals[0].copy()]
    for lo, hi in intervals[1:]:
        if lo <= merged[-1][1]:
            merged[-1][1] = max(merged[-1][1], hi)
        else:
            merged.append(np.array([lo, hi]))
    return np.array(merged)


def touchdown_corrections(x_pred: np.ndarray, keep_out: np.ndarray, max_shift_m: float,
                          side: np.ndarray | None = None, x_now: np.ndarray | None = None,
                          min_step_m: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """Per foot, the x shift (m) that moves a predicted touchdown ``x_pred`` (4,) out of the
    keep-out interval it falls in, and the side taken (−1 short of it, +1 past it, 0 none);
    ``keep_out`` is one (K, 2) array for every foot, or a list of one per foot (a tile world,
    where each foot's intervals lie along its own line).

    The nearer border wins unless ``side`` (4,) already fixes it for that foot, or unless
    stopping short would leave the foot, now at ``x_now`` (4,), less than ``min_step_m`` of
    forward step (a foot already at the rim must go across, or the robot stalls there); a
    border farther than ``max_shift_m`` is replaced by the other one, and if both are, the
    shift is ``max_shift_m`` towards the nearer (the foot lands as close to safe as it can).
    """
    x_pred = np.asarray(x_pred, dtype=float)
    shift, taken = np.zeros_like(x_pred), np.zeros(x_pred.shape, dtype=int)
    per_foot = isinstance(keep_out, (list, tuple))
    if (not per_foot and keep_out.size == 0) or (per_foot and not any(k.size for k in keep_out)):
        return shift, taken
    side = np.zeros(x_pred.shape, dtype=int) if side is None else np.asarray(side, dtype=int)
    for i, x in enumerate(x_pred):
        intervals = keep_out[i] if per_foot else keep_out
        inside = np.nonzero((intervals[:, 0] < x) & (x < intervals[:, 1]))[0]
        if inside.size == 0:
            continue
        lo, hi = intervals[inside[0]]
        back, ahead = lo - x, hi - x
        if side[i] == 0:
            too_short = x_now is not None and lo - x_now[i] < min_step_m
            want = -1 if -back <= ahead and not too_short else 1
        else:
            want = int(side[i])
        chosen = back if want < 0 else ahead
        if abs(chosen) > max_shift_m:
            other = ahead if want < 0 else back
            if abs(other) <= max_shift_m:
                want, chosen = -want, other
            else:
                want = 1 if ahead <= -back else -1
                chosen = want * max_shift_m
        shift[i], taken[i] = chosen, want
    return shift, taken


class FootholdGuard:
    """The per-leg state of foothold adaptation over an episode (see the module docstring)."""

    def __init__(self, max_shift_m: float, min_step_m: float = 0.0):
        self.max_shift_m = float(max_shift_m)
        self.min_step_m = float(min_step_m)
        self.reset()

    def reset(self) -> None:
        self.shift_m = np.zeros(4)
        self._side = np.zeros(4, dtype=int)
        self._was_swing = np.zeros(4, dtype=bool)

    def update(self, theta: np.ndarray, x_pred: np.ndarray, keep_out: np.ndarray,
               x_now: np.ndarray | None = None) -> np.ndarray:
        """The world-x shift (m), (4,), of every foot for the coming control step, given the
        oscillator phases ``theta``, the touchdowns predicted without this shift and where
        the feet are now (world x, m)."""
        swing = np.mod(theta, 2 * np.pi) < np.pi
        lift_off = swing & ~self._was_swing
        self._side[lift_off] = 0
        shift, taken = touchdown_corrections(x_pred, keep_out, self.max_shift_m, self._side, x_now,
                                             self.min_step_m)
        self.shift_m[swing] = shift[swing]
        keep = swing & (taken != 0)
        self._side[keep] = taken[keep]
        self._was_swing = swing
        return self.shift_m.copy()
