"""Soak test: many env steps over every mode and terrain with world rebuilds and randomisation.

    python benchmarks/soak.py --steps 1000000

Random actions (CPG amplitudes low so the robot keeps moving), episodes of at most
``--episode-steps``, every reset on a new seed so terrains are redrawn (random ranges of
every terrain parameter) and the world is rebuilt, randomisation with pushes on. Prints
resident-memory growth (MB) after the first env (so imports do not count) and after every
terrain has been built once, the number of NaN or inf values in observations and rewards
(must be 0), world rebuilds, and resets and steps per second. Not a unit test.
"""

from __future__ import annotations

import utils.reproducibility  # noqa: F401  (first: numpy's SIMD capped before numpy loads)

# isort: split

import argparse
import itertools
import resource
import time

import numpy as np

from env.actions import MotorControlMode
from env.quadruped_gym_env import QuadrupedGymEnv

TERRAINS = {
    "flat": {},
    "gaps": {"gap_width": (0.05, 0.4), "gap_spacing": (0.3, 0.8)},
    "stairs": {"stair_height": (0.02, 0.2), "stair_depth": (0.2, 0.4)},
    "slopes": {"slope_deg": (5.0, 35.0)},
    "random": {"box_height_max_m": (0.02, 0.1)},
}
RANDOMIZATION = {"push_interval_s": 1.0, "push_velocity_m_s": (0.0, 1.0)}


def rss_mb() -> float:
    """Resident set size now (MB), from /proc (ru_maxrss is the peak, not the current value)."""
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * resource.getpagesize() / 2**20


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--steps", type=int, default=1_000_000)
    parser.add_argument("--episode-steps", type=int, default=200)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)
    combos = list(itertools.product(MotorControlMode, TERRAINS))
    per_combo = max(1, args.steps // len(combos))
    rng = np.random.default_rng(args.seed)
    bad = rebuilds = resets = steps = 0
    start_rss, warm_rss, started = rss_mb(), None, time.perf_counter()
    seen_rss, seen_steps, last_terrain = None, 0, list(TERRAINS)[-1]
    for mode, terrain in combos:
        env = QuadrupedGymEnv(motor_control_mode=mode, terrain=terrain, terrain_options=TERRAINS[terrain],
                              observation="heightmap", task="traverse", randomization=RANDOMIZATION)
        done_here, length, world = 0, 0, None
        while done_here < per_combo:
            if length == 0:
                obs, _ = env.reset(seed=int(rng.integers(2**31)))
                resets += 1
                rebuilds += env.terrain is not world
                world = env.terrain
                bad += int(np.count_nonzero(~np.isfinite(obs)))
            action = rng.uniform(-1, 1, env.action_space.shape)
            if mode is MotorControlMode.CPG:
                action[:4] = -1.0
            obs, reward, terminated, truncated, _ = env.step(action)
            bad += int(np.count_nonzero(~np.isfinite(obs))) + int(not np.isfinite(reward))
            done_here += 1
            length = 0 if terminated or length + 1 >= args.episode_steps else length + 1
        steps += done_here
        env.close()
        if warm_rss is None:
            warm_rss = rss_mb()  # after the first env: imports and PyBullet's own buffers are in
        if terrain == last_terrain and seen_rss is None:
            seen_rss, seen_steps = rss_mb(), steps  # every terrain built once: PyBullet's high-water marks set
        print(f"{mode.value:<13} {terrain:<7} {done_here} steps, RSS {rss_mb():.1f} MB")
    elapsed, end_rss = time.perf_counter() - started, rss_mb()
    print(f"{steps} steps, {resets} resets ({rebuilds} world rebuilds) in {elapsed / 60:.1f} min: "
          f"{steps / elapsed:.0f} steps/s, {resets / elapsed:.1f} resets/s; resident memory {start_rss:.1f} MB at the "
          f"start, {warm_rss:.1f} MB after the first env, {end_rss:.1f} MB at the end (growth after the first env "
          f"{end_rss - warm_rss:+.1f} MB; over the last {steps - seen_steps} steps, after every terrain had been "
          f"built once, {end_rss - seen_rss:+.1f} MB); NaN/inf in observations and rewards: {bad}")
    return 0 if bad == 0 else 1


if __name__ == "__main__":
    raise SystemExit(main())
