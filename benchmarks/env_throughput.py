"""Env steps/s per action mode, side by side with a bare PyBullet PD loop, and reset time.

The bare loop loads the same URDF on the same flat ground and applies the same
joint PD (plain Python on the getJointStates tuples, torques clipped) at the same
time step and action repeat to the joint targets the env produced for the same
random actions (recorded in an unmeasured pass), so both simulate the same motion;
it reads nothing else. Rounds alternate between the bare loop and the env so
machine noise hits both alike, and rates are per second of this process's CPU
time (time.process_time), so other jobs on a shared machine do not count; the
ratio is env / bare (median over rounds). Run::

    python benchmarks/env_throughput.py --steps 2000 --rounds 5
"""

from __future__ import annotations

import utils.reproducibility  # noqa: F401  (first: numpy's SIMD capped before numpy loads)

# isort: split

import argparse
import time

import numpy as np
import pybullet as pb

from env import a1
from env.quadruped_gym_env import QuadrupedGymEnv
from env.robot import Quadruped
from env.pybullet_physics import build_terrain
from env.terrain import TerrainConfig


class BareLoop:
    """The minimum a PD-controlled A1 simulation needs: replays recorded joint targets."""

    def __init__(self, action_repeat: int = 10):
        self.client = pb.connect(pb.DIRECT)
        pb.setGravity(0, 0, -a1.GRAVITY_M_S2, physicsClientId=self.client)
        pb.setTimeStep(0.001, physicsClientId=self.client)
        build_terrain(self.client, TerrainConfig().sample(np.random.default_rng(0)), np.random.default_rng(0))
        self.robot = Quadruped(self.client)
        self.repeat = action_repeat

    def run(self, targets: list, reset_every: int) -> float:
        """Control steps/s replaying ``targets`` (one list of per-substep rows per control step)."""
        uid, ids, cid = self.robot.uid, self.robot.joint_ids, self.client
        kp, kd, limit = 100.0, 2.0, a1.TORQUE_LIMIT_NM
        start = time.process_time()
        for i, rows in enumerate(targets):
            if i % reset_every == 0:
                self.robot.reset()
            for row in rows:
                states = pb.getJointStates(uid, ids, physicsClientId=cid)
                tau = [kp * (qd - s[0]) - kd * s[1] for qd, s in zip(row, states)]
                tau = [limit if t > limit else (-limit if t < -limit else t) for t in tau]
                pb.setJointMotorControlArray(uid, ids, pb.TORQUE_CONTROL, forces=tau, physicsClientId=cid)
                pb.stepSimulation(physicsClientId=cid)
        return len(targets) / (time.process_time() - start)


def random_actions(env: QuadrupedGymEnv, steps: int, rng: np.random.Generator) -> np.ndarray:
    """Random actions; CPG amplitudes at their minimum so the robot keeps walking."""
    actions = rng.uniform(-1, 1, size=(steps, env.action_space.shape[0])) * 0.3
    if env.config.motor_control_mode.value == "CPG":
        actions[:, :4] = -1.0
    return actions


def env_rate(env: QuadrupedGymEnv, actions: np.ndarray, reset_every: int) -> float:
    start = time.process_time()
    for i, action in enumerate(actions):
        if i % reset_every == 0:
            env.reset(seed=i)
        env.step(action)
    return len(actions) / (time.process_time() - start)


def record_targets(env: QuadrupedGymEnv, actions: np.ndarray, reset_every: int) -> list:
    """The joint targets the env sends to its PD in every substep (an unmeasured pass)."""
    targets = []
    for i, action in enumerate(actions):
        if i % reset_every == 0:
            env.reset(seed=i)
        env.step(action)
        targets.append([list(r) for r in env.targets.joint_rows])
    return targets


def reset_ms(env: QuadrupedGymEnv, n: int = 200) -> float:
    start = time.process_time()
    for _ in range(n):
        env.reset()
    return (time.process_time() - start) / n * 1000


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--steps", type=int, default=2000, help="control steps per round and contender")
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--reset-every", type=int, default=200)
    args = parser.parse_args()
    bare = BareLoop()
    print(f"{'mode':<14}{'env steps/s':>12}{'bare steps/s':>14}{'ratio':>8}{'reset ms':>10}")
    for mode in ("PD", "CPG", "CARTESIAN_PD"):
        env = QuadrupedGymEnv(motor_control_mode=mode)
        env.reset(seed=0)
        actions = random_actions(env, args.steps, np.random.default_rng(0))
        targets = record_targets(env, actions, args.reset_every)
        env_rates, bare_rates = [], []
        for _ in range(args.rounds):
            bare_rates.append(bare.run(targets, args.reset_every))
            env_rates.append(env_rate(env, actions, args.reset_every))
        ratio = np.median(np.array(env_rates) / np.array(bare_rates))
        print(f"{mode:<14}{np.median(env_rates):>12.0f}{np.median(bare_rates):>14.0f}{ratio:>8.2f}{reset_ms(env):>10.2f}")
        env.close()


if __name__ == "__main__":
    main()
