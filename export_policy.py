"""Export a run folder's policy for use outside this repo: ONNX (normalisation folded in), TorchScript, and its description.

    python export_policy.py models/flat --out exports/flat
    python export_policy.py runs/my_run --best --out exports/my_run --check 1000

Writes ``policy.onnx`` (input ``observation`` float32 [batch, n_obs], output ``action``
[batch, n_act], the deterministic action clipped to its bounds), ``policy.pt`` (the same
graph as TorchScript) and ``policy.json`` (observation groups with slices and bounds, action
channels with their physical ranges, control rate, PD gains, torque limit, joint order, CPG
parameters). ``--check N`` compares onnxruntime's actions with SB3's
``predict(deterministic=True)`` on N observations recorded from the env and exits 1 if any
differs by more than 1e-5. Needs ``pip install -e ".[deploy]"`` (onnx, onnxruntime).
"""

from __future__ import annotations

import utils.reproducibility  # noqa: F401  (first: numpy's SIMD capped before numpy loads)

# isort: split

import argparse
import sys
from pathlib import Path

import numpy as np

from evaluation.export import export
from evaluation.replay import LoadedPolicy, replay_config
from utils.config import RunFolderError, make_env_fn


def recorded_observations(policy, n: int, seed: int) -> np.ndarray:
    """``n`` raw observations from the policy's own replay env, driven by the policy itself."""
    env = make_env_fn(replay_config(policy.config), 0, seed, None)()
    rows = []
    try:
        obs, _ = env.reset(seed=seed)
        while len(rows) < n:
            rows.append(obs)
            obs, _, terminated, truncated, _ = env.step(policy.act(obs))
            if terminated or truncated:
                obs, _ = env.reset(seed=seed + len(rows))
    finally:
        env.close()
    return np.asarray(rows, dtype=np.float32)


def parity(policy, onnx_path: Path, observations: np.ndarray) -> float:
    """Largest absolute difference between onnxruntime's and SB3's deterministic actions."""
    import onnxruntime as ort

    session = ort.InferenceSession(str(onnx_path), providers=["CPUExecutionProvider"])
    onnx_actions = session.run(["action"], {"observation": observations.astype(np.float32)})[0]
    sb3_actions = np.stack([policy.act(o) for o in observations])
    return float(np.abs(onnx_actions - sb3_actions).max())


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("run_dir", type=Path, help="run folder (model.zip, vecnormalize.pkl, config.yaml)")
    parser.add_argument("--out", type=Path, required=True, help="folder for policy.onnx, policy.pt, policy.json")
    parser.add_argument("--best", action="store_true", help="export best/best_model.zip instead of model.zip")
    parser.add_argument("--check", type=int, default=0, metavar="N", help="parity check on N recorded observations")
    parser.add_argument("--seed", type=int, default=0, help="seed of the recorded episodes")
    args = parser.parse_args(argv)
    if args.check < 0:
        parser.error("--check must be >= 0")
    try:
        import onnx  # noqa: F401
        import onnxruntime  # noqa: F401
    except ImportError:
        parser.error('export needs onnx and onnxruntime: pip install -e ".[deploy]"')

    try:
        policy = LoadedPolicy(args.run_dir, best=args.best)
    except RunFolderError as err:
        parser.error(str(err))
    if (args.out / "policy.onnx").exists() and not (args.out / "policy.json").is_file():
        parser.error(f"{args.out} holds a policy.onnx that is not an export of this tool: nothing is overwritten")
    try:
        description = export(args.run_dir, args.out, policy)
    except ValueError as err:
        parser.error(str(err))
    print(f"wrote {args.out}/policy.onnx, policy.pt, policy.json ({description['observation']['size']} observations -> "
          f"{description['action']['size']} actions, {description['action']['mode']} at "
          f"{1 / description['control']['control_dt_s']:.0f} Hz)")
    if args.check:
        worst = parity(policy, args.out / "policy.onnx", recorded_observations(policy, args.check, args.seed))
        print(f"parity over {args.check} recorded observations: max |onnx - sb3| = {worst:.2e}")
        if worst > 1e-5:
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
