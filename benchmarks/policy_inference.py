"""Deterministic actions per second: ``LoadedPolicy.act`` against SB3's ``predict``, side by side.

Every replay, evaluation, selection and distillation asks a policy for one action at a time.
``LoadedPolicy.act`` runs the actor's float32 network directly on the normalised observation;
``model.predict`` adds per-call checks and builds the action distribution. For each run
folder both turn the same observations (recorded from the policy's own replay env) into
actions, in alternating rounds so machine noise hits both alike; rates are per second of this
process's CPU time (``time.process_time``), the ratio is act / predict (median over rounds),
and the actions must be identical to the bit. Run::

    python benchmarks/policy_inference.py --runs models/flat models/flat_sac models/terrain --rounds 5
"""

from __future__ import annotations

import utils.reproducibility  # noqa: F401  (first: numpy's SIMD capped before numpy loads)

# isort: split

import argparse
import time
from pathlib import Path

import numpy as np

from evaluation.replay import LoadedPolicy
from export_policy import recorded_observations
from utils.config import RunFolderError, check_run_folders


def _rate(function, observations: np.ndarray) -> tuple[float, np.ndarray]:
    """Calls per CPU second of ``function`` over the observations, and its actions."""
    start = time.process_time()
    actions = np.array([function(obs) for obs in observations])
    return len(observations) / max(time.process_time() - start, 1e-9), actions


def measure(run: Path, n_obs: int, rounds: int, seed: int) -> dict:
    """One run folder's row: act and predict calls per second (medians), their ratio, parity."""
    policy = LoadedPolicy(run)
    observations = recorded_observations(policy, n_obs, seed)

    def predict(obs):
        return policy.model.predict(policy.vecnorm.normalize_obs(obs[None, :])[0], deterministic=True)[0]

    act_rates, predict_rates, identical = [], [], True
    for _ in range(rounds):
        rate, acted = _rate(policy.act, observations)
        act_rates.append(rate)
        rate, predicted = _rate(predict, observations)
        predict_rates.append(rate)
        identical &= bool(np.array_equal(acted, predicted))
    ratios = np.array(act_rates) / np.array(predict_rates)
    return {"run": str(run), "act_per_s": float(np.median(act_rates)), "predict_per_s": float(np.median(predict_rates)),
            "ratio": float(np.median(ratios)), "identical": identical}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--runs", nargs="+", type=Path, default=[Path("models/flat"), Path("models/flat_sac")])
    parser.add_argument("--observations", type=int, default=500, help="recorded observations per run")
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--seed", type=int, default=77)
    args = parser.parse_args(argv)
    if args.observations < 1 or args.rounds < 1:
        parser.error("--observations and --rounds must be positive")
    try:
        check_run_folders(args.runs)
    except RunFolderError as err:
        parser.error(f"--runs: {err}")
    rows = [measure(run, args.observations, args.rounds, args.seed) for run in args.runs]
    print("| run | act calls/s | predict calls/s | act / predict | identical actions |\n|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['run']} | {r['act_per_s']:.0f} | {r['predict_per_s']:.0f} | {r['ratio']:.2f} | "
              f"{'yes' if r['identical'] else 'NO'} |")
    return 0 if all(r["identical"] for r in rows) else 1


if __name__ == "__main__":
    raise SystemExit(main())
