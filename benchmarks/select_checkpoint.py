"""Score every checkpoint of a run on named seeds and keep the best as a replayable folder.

    python benchmarks/select_checkpoint.py runs/gaps/10-gaps_polish --seeds 45000 --episodes 80 \
        --terrain-option gap_width=0.2 --terrain-option gap_spacing=0.6 --from-steps 500000

Every candidate (each checkpoint from ``--from-steps`` on, and the final model) plays the
same ``--episodes`` seeds from ``--seeds`` on, in the run's replay settings. Scores are cached
in RUN/selection.json, so a second call only scores new checkpoints. Writes the table
(``selection.json``, ``selection.csv``) and the best candidate as a run folder in ``--out``
(default RUN/selected), which ``load_sb3.py`` replays and ``--init-from`` starts from. Seeds
that the run's own ``eval.json`` was measured on are refused: they are held out.
"""

from __future__ import annotations

import utils.reproducibility  # noqa: F401  (first: numpy's SIMD capped before numpy loads)

# isort: split

import argparse
import csv
import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from evaluation.replay import parse_command, planar_policy  # noqa: E402
from analysis.stats import wilson_interval
from training.selection import METRICS, SelectionConfig, select_checkpoint  # noqa: E402
from utils.config import (CommandArgumentParser, RunFolderError, check_run_folder, load_yaml,  # noqa: E402
                            parse_key_values)


def held_out_seeds(run: Path) -> set[int]:
    """Seeds of the run's own eval.json (its held-out figure)."""
    path = run / "eval.json"
    if not path.is_file():
        return set()
    rows = json.loads(path.read_text()).get("per_episode", [])
    return {int(r["seed"]) for r in rows if "seed" in r}


def main(argv=None) -> int:
    p = CommandArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("run", type=Path, help="run folder with checkpoints/")
    p.add_argument("--seeds", type=int, required=True, metavar="S", help="first selection seed (S ... S+N-1)")
    p.add_argument("--episodes", type=int, default=80, help="episodes per candidate (default 80)")
    p.add_argument("--metric", choices=METRICS, default="success")
    p.add_argument("--from-steps", type=int, default=0, help="only checkpoints at or after this many steps")
    p.add_argument("--terrain-option", action="append", default=[], metavar="KEY=VALUE",
                   help="terrain of the scored episodes over the run's replay settings, repeatable")
    p.add_argument("--task-option", action="append", default=[], metavar="KEY=VALUE",
                   help="task settings of the scored episodes over the run's replay settings, e.g. "
                        "command_m_s=0.5,2.0; repeatable")
    p.add_argument("--command", nargs="+", default=[], metavar="V|VX,VY,WZ",
                   help="fixed commands to score on (episode k at command k mod N), as a recipe's "
                        "select: {commands: ...}")
    p.add_argument("--out", type=Path, help="folder of the best candidate (default RUN/selected)")
    args = p.parse_args(argv)
    try:
        run = args.run
        if not (run / "config.yaml").is_file():
            check_run_folder(run)  # names what is missing
        planar = planar_policy(load_yaml(run / "config.yaml"))
        selection = SelectionConfig(args.seeds, args.episodes, args.metric, args.from_steps,
                                    parse_key_values(args.terrain_option, "--terrain-option"),
                                    task_options=parse_key_values(args.task_option, "--task-option"),
                                    commands=[parse_command(c, planar) for c in args.command])
    except (RunFolderError, ValueError) as err:
        p.error(str(err))
    clash = held_out_seeds(run) & set(range(args.seeds, args.seeds + args.episodes))
    if clash:
        p.error(f"seeds {min(clash)}-{max(clash)} are the held-out seeds of {run}/eval.json: select on others")
    out = args.out or run / "selected"
    try:
        table = select_checkpoint(run, selection, out)
    except RunFolderError as err:
        p.error(str(err))
    with open(out / "selection.csv", "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["steps", "successes", "episodes", "success_rate", "ci95_low", "ci95_high", "return_mean",
                         "falls", "model"])
        for r in table["candidates"]:
            lo, hi = wilson_interval(r["successes"], r["episodes"])
            writer.writerow([r["steps"], r["successes"], r["episodes"], f"{r['success_rate']:.3f}", f"{lo:.3f}",
                             f"{hi:.3f}", f"{r['return_mean']:.2f}", r["falls"], r["model"]])
    print("| steps | successes | 95 % interval | return | falls |\n|---|---|---|---|---|")
    for r in table["candidates"]:
        lo, hi = wilson_interval(r["successes"], r["episodes"])
        mark = " **chosen**" if r["steps"] == table["chosen_steps"] else ""
        print(f"| {r['steps']:,}{mark} | {r['successes']}/{r['episodes']} | {lo:.2f}-{hi:.2f} | "
              f"{r['return_mean']:.1f} | {r['falls']} |")
    print(f"best: {table['chosen_steps']} steps ({table['chosen_model']}) -> {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
