"""Gait metrics measured from logged physics: contacts, phases, energy, stability.

Pure numpy, shared by ``run_cpg.py`` (hand-tuned CPG gaits) and ``load_sb3.py``
(learned policies). Contact arrays are (T, 4) booleans in FR, FL, RR, RL order,
sampled every ``dt`` seconds.
"""

from __future__ import annotations

import numpy as np

GRAVITY_M_S2 = 9.81


def _runs(values: np.ndarray) -> list[tuple[bool, int, int]]:
    """Maximal runs of equal values as (value, start, end_exclusive)."""
    if len(values) == 0:
        return []
    change = np.flatnonzero(np.diff(values.astype(np.int8))) + 1
    starts = np.concatenate([[0], change])
    ends = np.concatenate([change, [len(values)]])
    return [(bool(values[s]), int(s), int(e)) for s, e in zip(starts, ends)]


def debounce(contact: np.ndarray, min_steps: int) -> np.ndarray:
    """Remove contact flickers: interior runs shorter than ``min_steps`` take their neighbours' value.

    Swing gaps are filled first (a foot bouncing on touch-down stays in stance),
    then short stance blips are removed (a toe scuff during swing stays swing).
    """
    out = np.asarray(contact, dtype=bool).copy()
    if min_steps <= 1:
        return out
    for target in (False, True):
        for value, start, end in _runs(out):
            if value == target and end - start < min_steps and start > 0 and end < len(out):
                out[start:end] = not target
    return out


def touchdown_indices(contact_1d: np.ndarray) -> np.ndarray:
    """Indices where a foot goes from swing to stance."""
    c = np.asarray(contact_1d, dtype=bool)
    return np.flatnonzero(~c[:-1] & c[1:]) + 1


def duty_factors(contact: np.ndarray, dt: float, min_phase_s: float = 0.01) -> dict:
    """Per-leg duty factor and mean stance/swing durations (s) over whole cycles.

    Cycles run from one touch-down to the next; a leg with fewer than two
    touch-downs reports its contact fraction as duty factor and NaN durations.
    """
    contact = debounce_all(contact, dt, min_phase_s)
    duty, stance, swing = [], [], []
    for leg in range(contact.shape[1]):
        c = contact[:, leg]
        td = touchdown_indices(c)
        if len(td) < 2:
            duty.append(float(c.mean()))
            stance.append(float("nan"))
            swing.append(float("nan"))
            continue
        window = c[td[0] : td[-1]]
        runs = _runs(window)
        duty.append(float(window.mean()))
        stance.append(float(np.mean([e - s for v, s, e in runs if v]) * dt))
        swing.append(float(np.mean([e - s for v, s, e in runs if not v]) * dt) if any(not v for v, _, _ in runs) else 0.0)
    return {"duty_factor": duty, "stance_duration_s": stance, "swing_duration_s": swing}


def debounce_all(contact: np.ndarray, dt: float, min_phase_s: float) -> np.ndarray:
    """:func:`debounce` applied to every leg with a minimum phase duration in seconds."""
    contact = np.asarray(contact, dtype=bool)
    steps = int(round(min_phase_s / dt))
    return np.stack([debounce(contact[:, leg], steps) for leg in range(contact.shape[1])], axis=1)


def touchdown_phase_offsets(contact: np.ndarray, dt: float, reference_leg: int = 0, min_phase_s: float = 0.01) -> np.ndarray:
    """Each leg's touch-down time after the reference leg's, as a fraction of its cycle, (4,).

    For every reference cycle (touch-down to touch-down) the first touch-down of the
    other leg inside it gives one sample; samples are averaged on the circle.
    NaN for a leg that never lands inside a reference cycle.
    """
    contact = debounce_all(contact, dt, min_phase_s)
    ref = touchdown_indices(contact[:, reference_leg])
    offsets = np.full(contact.shape[1], np.nan)
    if len(ref) < 2:
        return offsets
    for leg in range(contact.shape[1]):
        td = touchdown_indices(contact[:, leg])
        samples = []
        for start, end in zip(ref[:-1], ref[1:]):
            inside = td[(td >= start) & (td < end)]
            if len(inside):
                samples.append((inside[0] - start) / (end - start))
        if samples:
            angle = np.angle(np.mean(np.exp(2j * np.pi * np.array(samples))))
            offsets[leg] = (angle / (2 * np.pi)) % 1.0
    return offsets


def phase_errors_rad(measured_offsets, table_phases, reference_leg: int = 0) -> np.ndarray:
    """Circular distance (rad) between measured touch-down offsets and the gait table's, (4,).

    The table gives swing-onset phases; with equal swing durations across legs,
    touch-down offsets relative to the reference leg equal swing-onset offsets.
    """
    table = np.asarray(table_phases, dtype=float)
    expected = (table - table[reference_leg]) % 1.0
    diff = (np.asarray(measured_offsets) - expected + 0.5) % 1.0 - 0.5
    return np.abs(diff) * 2 * np.pi


def cost_of_transport(joint_torque, joint_velocity, dt: float, mass_kg: float, distance_m: float) -> float:
    """Mechanical cost of transport Σ|τ·q̇| dt / (m g d); NaN when the robot did not move."""
    work = float(np.sum(np.abs(np.asarray(joint_torque) * np.asarray(joint_velocity))) * dt)
    if distance_m <= 1e-6:
        return float("nan")
    return work / (mass_kg * GRAVITY_M_S2 * distance_m)


def convex_hull(points: np.ndarray) -> np.ndarray:
    """Counter-clockwise convex hull of 2-D points (Andrew's monotone chain)."""
    pts = sorted(map(tuple, np.asarray(points, dtype=float)))
    if len(pts) <= 2:
        return np.array(pts)

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return np.array(lower[:-1] + upper[:-1])


def _segment_distance(p, a, b) -> float:
    ab = b - a
    denom = float(ab @ ab)
    t = 0.0 if denom == 0 else float(np.clip((p - a) @ ab / denom, 0.0, 1.0))
    return float(np.linalg.norm(p - (a + t * ab)))


def support_margin(point_xy, support_xy) -> float:
    """Signed distance (m) from a point to the support polygon's boundary: + inside, − outside.

    With one or two feet on the ground the polygon is a point or a segment, so the
    margin is minus the distance to it (never positive). NaN with no support.
    """
    p = np.asarray(point_xy, dtype=float)
    support = np.asarray(support_xy, dtype=float).reshape(-1, 2)
    if len(support) == 0:
        return float("nan")
    hull = convex_hull(support)
    if len(hull) == 1:
        return -float(np.linalg.norm(p - hull[0]))
    edges = list(zip(hull, np.roll(hull, -1, axis=0))) if len(hull) > 2 else [(hull[0], hull[1])]
    dist = min(_segment_distance(p, a, b) for a, b in edges)
    if len(hull) <= 2:
        return -dist
    inside = all((b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]) >= 0 for a, b in edges)
    return dist if inside else -dist


def smooth(x: np.ndarray, window: int) -> np.ndarray:
    """Centred moving average along axis 0 over an odd ``window`` (edges use the available samples)."""
    if window <= 1:
        return np.asarray(x, dtype=float)
    x = np.asarray(x, dtype=float)
    kernel = np.ones(window)
    pad = [(window // 2, window - 1 - window // 2)] + [(0, 0)] * (x.ndim - 1)
    num = np.apply_along_axis(lambda v: np.convolve(v, kernel, mode="valid"), 0, np.pad(x, pad))
    den = np.convolve(np.pad(np.ones(len(x)), pad[0]), kernel, mode="valid")
    return num / den.reshape((-1,) + (1,) * (x.ndim - 1))


def zero_moment_point(link_com, link_mass, dt: float, smoothing_s: float = 0.02,
                      min_support_fraction: float = 0.2) -> np.ndarray:
    """ZMP (x, y) per sample from link centre-of-mass trajectories (seed note 001).

        p_ZMP = [Σ m_i (z̈_i + g) r_i − Σ m_i r̈_i z_i] / Σ m_i (z̈_i + g)

    over all links (rotational inertia terms neglected, as in that formula);
    accelerations are central differences of positions smoothed over ``smoothing_s``.
    ``link_com`` is (T, L, 3) in world frame, ``link_mass`` (L,). Where the vertical
    ground force Σ m_i (z̈_i + g) is below ``min_support_fraction`` of the weight (flight,
    or the free fall before a touch-down) the ZMP is ill-defined (the denominator nears
    zero and single samples reach metres) and is NaN.
    """
    half = int(round(smoothing_s / dt / 2))
    pos = smooth(np.asarray(link_com, dtype=float), 2 * half + 1)
    acc = np.gradient(np.gradient(pos, dt, axis=0), dt, axis=0)
    m = np.asarray(link_mass, dtype=float)[None, :]
    weight = m * (acc[..., 2] + GRAVITY_M_S2)
    num = np.sum(weight[..., None] * pos[..., :2], axis=1) - np.sum(m[..., None] * acc[..., :2] * pos[..., 2:3], axis=1)
    support = np.sum(weight, axis=1)
    zmp = num / support[:, None]
    zmp[support < min_support_fraction * np.sum(m) * GRAVITY_M_S2] = np.nan
    return zmp


def centre_of_mass(link_com, link_mass) -> np.ndarray:
    """Whole-body centre of mass (T, 3) from link centres of mass (T, L, 3)."""
    m = np.asarray(link_mass, dtype=float)
    return np.einsum("tlk,l->tk", np.asarray(link_com, dtype=float), m) / m.sum()


def stability_margins(point_xy, foot_xy, contact) -> np.ndarray:
    """Support margin (m) per sample of a point against the feet in contact, (T,)."""
    return np.array([support_margin(p, f[c]) for p, f, c in zip(point_xy, foot_xy, np.asarray(contact, dtype=bool))])


def yaw_from_quaternion(quat) -> np.ndarray:
    """Yaw (rad) of x, y, z, w quaternions, (T,), unwrapped over time."""
    q = np.asarray(quat, dtype=float)
    yaw = np.arctan2(2 * (q[:, 3] * q[:, 2] + q[:, 0] * q[:, 1]), 1 - 2 * (q[:, 1] ** 2 + q[:, 2] ** 2))
    return np.unwrap(yaw)


def locomotion_metrics(log: dict, dt: float, settle_s: float = 1.0, table_phases=None, min_phase_s: float = 0.01) -> dict:
    """Speed, drift, gait, energy and stability metrics of a logged rollout.

    ``log`` holds at least ``base_position``, ``base_orientation``, ``foot_contact``,
    ``joint_torque`` and ``joint_velocity`` (or ``energy_j``, the work Σ|τ·q̇|dt of each
    sample's interval, which then gives the cost of transport) and, for the stability margins,
    ``link_com_position``, ``link_mass`` and ``foot_position_world``. Everything is
    measured after ``settle_s``; speed is base displacement / time.
    """
    start = min(int(round(settle_s / dt)), len(log["base_position"]) - 2)
    pos = np.asarray(log["base_position"])[start:]
    duration = (len(pos) - 1) * dt
    disp = pos[-1] - pos[0]
    yaw = yaw_from_quaternion(np.asarray(log["base_orientation"])[start:])
    forward = float(disp[0])
    contact = np.asarray(log["foot_contact"], dtype=bool)[start:]
    metrics = {
        "duration_s": float(duration),
        "forward_speed_m_s": forward / duration if duration > 0 else float("nan"),
        "distance_m": forward,
        "lateral_drift_m": float(abs(disp[1])),
        "lateral_drift_ratio": float(abs(disp[1]) / abs(forward)) if abs(forward) > 1e-6 else float("nan"),
        "yaw_drift_rad": float(abs(yaw[-1] - yaw[0])),
    }
    metrics.update(duty_factors(contact, dt, min_phase_s))
    metrics["stance_duration_mean_s"] = _nanmean(metrics["stance_duration_s"])
    metrics["swing_duration_mean_s"] = _nanmean(metrics["swing_duration_s"])
    offsets = touchdown_phase_offsets(contact, dt, 0, min_phase_s)
    metrics["touchdown_phase_offsets"] = offsets.tolist()
    if table_phases is not None:
        errors = phase_errors_rad(offsets, table_phases, 0)
        metrics["phase_error_rad"] = errors.tolist()
        metrics["phase_error_max_rad"] = float(np.max(errors))
    mass = float(np.sum(log["link_mass"])) if "link_mass" in log else float("nan")
    if "energy_j" in log:
        # Exact work per control step, summed over its physics substeps by the env.
        work = float(np.sum(np.asarray(log["energy_j"])[start + 1 :]))
        metrics["cost_of_transport"] = work / (mass * GRAVITY_M_S2 * abs(forward)) if abs(forward) > 1e-6 else float("nan")
    else:
        metrics["cost_of_transport"] = cost_of_transport(
            np.asarray(log["joint_torque"])[start:], np.asarray(log["joint_velocity"])[start:], dt, mass, abs(forward)
        )
    if "link_com_position" in log and "foot_position_world" in log:
        feet_xy = np.asarray(log["foot_position_world"])[start:, :, :2]
        zmp = zero_moment_point(log["link_com_position"], log["link_mass"], dt)[start:]
        com = centre_of_mass(log["link_com_position"], log["link_mass"])[start:, :2]
        zmp_margin = stability_margins(zmp, feet_xy, contact)
        com_margin = stability_margins(com, feet_xy, contact)
        metrics["zmp_margin_mean_m"] = _nanmean(zmp_margin)
        metrics["com_margin_mean_m"] = _nanmean(com_margin)
        defined = np.isfinite(zmp_margin)
        metrics["zmp_inside_support_fraction"] = float(np.mean(zmp_margin[defined] > 0)) if defined.any() else float("nan")
        metrics["flight_fraction"] = float(np.mean(~contact.any(axis=1)))
    return metrics


def _nanmean(values) -> float:
    values = np.asarray(values, dtype=float)
    return float(np.nanmean(values)) if np.any(np.isfinite(values)) else float("nan")
