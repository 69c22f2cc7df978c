"""PNG figures of logged rollouts, drawn without pyplot (no GUI backend is ever chosen)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.figure import Figure

from analysis.stats import wilson_interval

LEG_NAMES = ("FR", "FL", "RR", "RL")
JOINT_LABELS = ("hip", "thigh", "calf")


def _save(fig: Figure, path: Path) -> Path:
    path = Path(path)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    return path


def cpg_states(log: dict, path, cycles: float = 2.0, frequency_hz: float | None = None, start_s: float = 0.0) -> Path:
    """r, θ, ṙ, θ̇ of every leg over ``cycles`` gait cycles from ``start_s`` (default: the start, showing r rise)."""
    t = np.asarray(log["t"])
    span = cycles / frequency_hz if frequency_hz else 1.0
    sel = (t >= start_s) & (t <= start_s + span)
    fig = Figure(figsize=(10, 8))
    keys = [("cpg_r", "r"), ("cpg_theta", "θ (rad)"), ("cpg_dr", "ṙ (1/s)"), ("cpg_dtheta", "θ̇ (rad/s)")]
    for k, (key, label) in enumerate(keys):
        ax = fig.add_subplot(4, 1, k + 1)
        for leg in range(4):
            ax.plot(t[sel], np.asarray(log[key])[sel, leg], label=LEG_NAMES[leg])
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    ax.set_xlabel("time (s)")
    fig.axes[0].legend(ncol=4, loc="upper right")
    fig.axes[0].set_title(f"CPG states over {cycles:g} cycles")
    return _save(fig, path)


def foot_tracking(logs: dict[str, dict], path, leg: int = 0, seconds: float = 1.0, start_s: float = 1.0) -> Path:
    """Desired vs actual foot x, z and joint angles of one leg, one line set per labelled log."""
    fig = Figure(figsize=(11, 8))
    axes = [fig.add_subplot(3, 2, k + 1) for k in range(5)]
    for label, log in logs.items():
        t = np.asarray(log["t"])
        sel = (t >= start_s) & (t <= start_s + seconds)
        foot, foot_des = np.asarray(log["foot_position"]), np.asarray(log["foot_position_desired"])
        for ax, axis, name in ((axes[0], 0, "x"), (axes[1], 2, "z")):
            line = ax.plot(t[sel], foot[sel, leg, axis], label=f"{label}: actual")[0]
            ax.plot(t[sel], foot_des[sel, leg, axis], "--", color=line.get_color(), label=f"{label}: desired")
            ax.set_ylabel(f"foot {name} (m)")
        q, q_des = np.asarray(log["joint_position"]), np.asarray(log["joint_position_desired"])
        for j in range(3):
            ax = axes[2 + j]
            line = ax.plot(t[sel], q[sel, 3 * leg + j], label=f"{label}: actual")[0]
            ax.plot(t[sel], q_des[sel, 3 * leg + j], "--", color=line.get_color(), label=f"{label}: desired")
            ax.set_ylabel(f"{JOINT_LABELS[j]} (rad)")
    for ax in axes:
        ax.grid(alpha=0.3)
        ax.set_xlabel("time (s)")
    axes[0].legend(fontsize=7)
    axes[0].set_title(f"{LEG_NAMES[leg]} foot in its leg frame")
    # The sixth panel shows the foot path in the x-z plane.
    ax = fig.add_subplot(3, 2, 6)
    for label, log in logs.items():
        t = np.asarray(log["t"])
        sel = (t >= start_s) & (t <= start_s + seconds)
        foot, foot_des = np.asarray(log["foot_position"]), np.asarray(log["foot_position_desired"])
        line = ax.plot(foot[sel, leg, 0], foot[sel, leg, 2], label=f"{label}: actual")[0]
        ax.plot(foot_des[sel, leg, 0], foot_des[sel, leg, 2], "--", color=line.get_color())
    ax.set_xlabel("x (m)")
    ax.set_ylabel("z (m)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(alpha=0.3)
    return _save(fig, path)


def footfall(contact, dt: float, path, start_s: float = 1.0, seconds: float = 2.0, title: str = "") -> Path:
    """Gait diagram: a bar for every interval a foot is on the ground."""
    contact = np.asarray(contact, dtype=bool)
    t0, n = int(start_s / dt), int(seconds / dt)
    window = contact[t0 : t0 + n]
    fig = Figure(figsize=(10, 2.8))
    ax = fig.add_subplot(1, 1, 1)
    for leg in range(4):
        c = window[:, leg]
        edges = np.flatnonzero(np.diff(np.concatenate([[0], c.astype(np.int8), [0]])))
        spans = [((s * dt) + start_s, (e - s) * dt) for s, e in zip(edges[::2], edges[1::2])]
        ax.broken_barh(spans, (3 - leg - 0.4, 0.8), color="black")
    ax.set_yticks([3, 2, 1, 0], LEG_NAMES)
    ax.set_xlabel("time (s)")
    ax.set_xlim(start_s, start_s + len(window) * dt)
    ax.set_title(title or "footfall diagram (black: stance)")
    return _save(fig, path)


def base_velocity(t, velocity, path, command: float | None = None) -> Path:
    """Base linear velocity components over time, with the commanded forward speed if any."""
    fig = Figure(figsize=(10, 3.5))
    ax = fig.add_subplot(1, 1, 1)
    v = np.asarray(velocity)
    for k, name in enumerate("xyz"):
        ax.plot(t, v[:, k], label=f"v_{name}")
    if command is not None:
        ax.axhline(command, color="k", ls="--", label="command")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("m/s")
    ax.grid(alpha=0.3)
    ax.legend()
    return _save(fig, path)


def planar_path(base_position, path, title: str = "trunk path", reference=None) -> Path:
    """The trunk's path seen from above (x, y in m, equal axes), start and end marked; an
    optional ``reference`` (N, 2) path drawn dashed (e.g. the schedule's ideal figure eight)."""
    fig = Figure(figsize=(6, 6))
    ax = fig.add_subplot(1, 1, 1)
    p = np.asarray(base_position)
    if reference is not None:
        r = np.asarray(reference)
        ax.plot(r[:, 0], r[:, 1], "k--", lw=1, label="commanded (integrated)")
    ax.plot(p[:, 0], p[:, 1], lw=2, label="trunk")
    ax.plot(p[0, 0], p[0, 1], "go", label="start")
    ax.plot(p[-1, 0], p[-1, 1], "rs", label="end")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.grid(alpha=0.3)
    ax.legend(loc="best")
    ax.set_title(title)
    return _save(fig, path)


def training_curves(steps, returns, lengths, path, window: int = 20) -> Path:
    """Episode return and length against env steps (moving average over ``window`` episodes)."""
    fig = Figure(figsize=(10, 6))
    for k, (values, label) in enumerate(((returns, "episode return"), (lengths, "episode length (steps)"))):
        ax = fig.add_subplot(2, 1, k + 1)
        if len(values):
            ax.plot(steps, values, ".", alpha=0.2, markersize=3)
            w = min(window, len(values))
            ax.plot(steps[w - 1 :], np.convolve(values, np.ones(w) / w, mode="valid"), lw=2)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    ax.set_xlabel("env steps")
    fig.axes[0].set_title("training curves (Monitor CSVs)")
    return _save(fig, path)


def foot_trajectories(log: dict, path, seconds: float = 1.0, start_s: float = 1.0) -> Path:
    """Each foot's path in the x-z plane of its leg frame, and foot height in world over time."""
    t = np.asarray(log["t"])
    sel = (t >= start_s) & (t <= start_s + seconds)
    if not sel.any():
        sel = np.ones_like(t, dtype=bool)
    foot = np.asarray(log["foot_position"])
    world = np.asarray(log["foot_position_world"])
    fig = Figure(figsize=(11, 4.5))
    ax = fig.add_subplot(1, 2, 1)
    for leg in range(4):
        ax.plot(foot[sel, leg, 0], foot[sel, leg, 2], label=LEG_NAMES[leg])
    ax.set_xlabel("x in leg frame (m)")
    ax.set_ylabel("z in leg frame (m)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.legend()
    ax.grid(alpha=0.3)
    ax = fig.add_subplot(1, 2, 2)
    for leg in range(4):
        ax.plot(t[sel], world[sel, leg, 2], label=LEG_NAMES[leg])
    ax.set_xlabel("time (s)")
    ax.set_ylabel("foot height in world (m)")
    ax.grid(alpha=0.3)
    return _save(fig, path)


def success_curves(rows: list[dict], path, parameter: str, terrain: str,
                   success: str = "finish reached without a fall") -> Path:
    """Success rate against a terrain parameter, one line per policy (rows of the terrain sweep),
    with 95 % Wilson intervals as error bars (10 episodes cannot separate 80 % from 50 %)."""
    fig = Figure(figsize=(7, 4.5))
    ax = fig.add_subplot(1, 1, 1)
    for policy in dict.fromkeys(r["policy"] for r in rows):
        mine = sorted((r for r in rows if r["policy"] == policy), key=lambda r: r["value"])
        rate = np.array([r["success_rate"] for r in mine])
        bounds = np.array([wilson_interval(r["successes"], r["episodes"]) for r in mine])
        ax.errorbar([r["value"] for r in mine], rate, yerr=[rate - bounds[:, 0], bounds[:, 1] - rate], marker="o",
                    capsize=3, label=policy)
    ax.set_xlabel(f"{parameter} ({terrain})")
    ax.set_ylabel("success rate")
    ax.set_ylim(-0.03, 1.03)
    ax.grid(alpha=0.3)
    ax.legend()
    ax.set_title(f"{terrain}: success ({success}), 95 % intervals", fontsize=10)
    return _save(fig, path)
