"""The README tables that quote measurements, rendered from the JSON files they came from.

Every table of measured numbers in ``README.md`` and ``models/*/README.md`` sits between
``<!-- table: NAME -->`` and ``<!-- /table -->`` and is this script's rendering of committed
JSON: a model's held-out ``eval.json`` or ``targets.json`` (``benchmarks/terrain_targets.py``), its
``lineage.json``, or a benchmark's JSON under ``docs/measurements/``. ``tests/test_claims.py``
fails when a block and its JSON disagree, so a number edited by hand, or a model replaced
without its tables, shows::

    python benchmarks/readme_tables.py           # rewrite every block from its JSON
    python benchmarks/readme_tables.py --check   # exit 1 and name the stale blocks
"""

from __future__ import annotations

import argparse
import json
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from analysis.stats import wilson_interval  # noqa: E402

BLOCK = re.compile(r"(<!-- table: (?P<name>[\w/.-]+) -->\n)(?P<body>.*?)(<!-- /table -->)", re.S)
COURSE_MODELS = ("slopes", "slopes_sac", "stairs", "gaps", "terrain")
SPEED_MODELS = ("flat_nominal", "flat", "flat_sac")
RULES = {"rear_foot": "the rear-most foot past the last obstacle, then 0.5 s on the platform, no fall",
         "trunk": "the trunk past the finish line, no fall"}


def load(path: str) -> dict:
    return json.loads((ROOT / path).read_text())


def _is(policy: str, model: str) -> bool:
    """Whether a row's ``policy`` (a run folder as given on the command line) is ``models/MODEL``."""
    return Path(policy).resolve() == (ROOT / "models" / model).resolve() or policy.rstrip("/") == f"models/{model}"


def pct(x: float) -> str:
    return f"{100 * x:.0f} %"


def interval(successes: int, n: int) -> str:
    lo, hi = wilson_interval(successes, n)
    return f"{pct(lo)}–{pct(hi)}"


def describe_course(terrain: str, options: dict) -> str:
    """A course in words, from its terrain options."""
    parts = []
    if terrain in ("gaps", "mixed") and "gap_width" in options:
        parts.append(f"{options.get('num_gaps', 4)} × {100 * options['gap_width']:.0f} cm gaps on "
                     f"{options.get('gap_spacing', 0.6)} m platforms")
    if terrain in ("stairs", "mixed") and "stair_height" in options:
        parts.append(f"{options.get('num_stairs', 4)} × {100 * options['stair_height']:.0f} cm steps up and down on "
                     f"{options.get('stair_depth', 0.3):.2f} m treads")
    if terrain in ("slopes", "mixed") and "slope_deg" in options:
        parts.append(f"a {options['slope_deg']:.0f}° ramp up and down")
    if terrain == "flat":
        return "flat ground"
    text = ", ".join(parts)
    return f"mixed course: {text}, in random order" if terrain == "mixed" else text


def short_course(course: dict) -> str:
    """A course in a few words: ``mixed course``, ``20 cm gaps``, ``15 cm steps``, ``30° ramps``, ``flat``."""
    terrain, options = course["terrain"], course["options"]
    if terrain == "gaps":
        return f"{100 * options['gap_width']:.0f} cm gaps"
    if terrain == "stairs":
        return f"{100 * options['stair_height']:.0f} cm steps"
    if terrain == "slopes":
        return f"{options['slope_deg']:.0f}° ramps"
    return "mixed course" if terrain == "mixed" else terrain


def protocol(rows: list[dict]) -> str:
    """The seeds, start noise and success rule the rows were measured with, in one line."""
    first, last = min(r["seeds"][0] for r in rows), max(r["seeds"][1] for r in rows)
    noise = {r.get("start_noise", "mild") for r in rows}
    rule = {r.get("success_rule", "trunk") for r in rows}
    return (f"Held-out seeds {first}–{last}; start states: {', '.join(sorted(noise))} noise; success: "
            f"{'; '.join(RULES[r] for r in sorted(rule))}.")


def course_table(model: str) -> str:
    """A course policy's held-out table from ``models/MODEL/targets.json``."""
    data = load(f"models/{model}/targets.json")
    rows = [r for r in data["rows"] if _is(r["policy"], model)]
    lines = ["| course | episode | success | 95 % interval | falls | mean speed m/s |", "|---|---|---|---|---|---|"]
    for r in rows:
        course = data["courses"][r["course"]]
        lines.append(f"| {describe_course(course['terrain'], course['options'])} | {course['episode_seconds']:.0f} s | "
                     f"{r['successes']}/{r['episodes']} | {interval(r['successes'], r['episodes'])} | {r['falls']} | "
                     f"{r['speed_mean_m_s']:.2f} |")
    return "\n".join(lines) + "\n\n" + protocol(rows) + "\n"


def _noise(summary: dict) -> str:
    noise = summary["start_noise"]
    return (f"{noise['setting']} start noise ({noise['initial_joint_noise_rad']} rad joints, "
            f"{noise['initial_phase_noise_rad']} rad phases)")


def speed_table(model: str) -> str:
    """A forward-speed policy's held-out table from ``models/MODEL/eval.json``: per command."""
    data = load(f"models/{model}/eval.json")
    per = data["per_command"]
    keys = list(per)
    lines = ["| command m/s | " + " | ".join(f"{per[k]['command']:.2f}" for k in keys) + " |",
             "|---|" + "---|" * len(keys),
             "| speed m/s (after the settle) | " + " | ".join(f"{per[k]['forward_speed_mean']:.3f}" for k in keys) + " |",
             "| max abs error m/s | " + " | ".join(f"{per[k]['tracking_error_max_m_s']:.3f}" for k in keys) + " |",
             "| falls | " + " | ".join(f"{per[k]['falls']}/{per[k]['episodes']}" for k in keys) + " |"]
    seeds = data["seeds"]
    return "\n".join(lines) + f"\n\nHeld-out seeds {seeds[0]}–{seeds[-1]} per command; {_noise(data)}.\n"


def omni_table() -> str:
    """``models/omni``'s held-out table from its ``eval.json``: per planar command."""
    data = load("models/omni/eval.json")
    lines = ["| command (vx, vy, ω) | max error vx / vy m/s, ω rad/s (mean over the episode after the settle) | falls |",
             "|---|---|---|"]
    for c in data["per_command"].values():
        vx, vy, wz = c["command"]
        lines.append(f"| {vx:g}, {vy:g}, {wz:g} | {c['tracking_error_max_vx_m_s']:.2f} / "
                     f"{c['tracking_error_max_vy_m_s']:.2f} / {c['tracking_error_max_yaw_rate_rad_s']:.2f} | "
                     f"{c['falls']}/{c['episodes']} |")
    seeds = data["seeds"]
    return "\n".join(lines) + f"\n\nHeld-out seeds {seeds[0]}–{seeds[-1]} per command; {_noise(data)}.\n"


def falls_by_cause(row: dict) -> str:
    """A row's falls by the fall test's cause, most frequent first: ``roll 12, pitch 3``, or ``none``."""
    causes = sorted(row.get("falls_by", {}).get("causes", {}).items(), key=lambda kv: (-kv[1], kv[0]))
    return ", ".join(f"{name} {n}" for name, n in causes) or "none"


def _a1_result(row: dict) -> str:
    return f"{row['successes']}/{row['episodes']}" + (" commands" if row["row"] == "flat" else "")


def a1_table() -> str:
    """``models/a1``'s held-out target table from its ``eval.json`` (``benchmarks/a1_targets.py``)."""
    data = load("models/a1/eval.json")
    lines = ["| case | target | result | 95 % interval | falls by cause | met |", "|---|---|---|---|---|---|"]
    for r in data["rows"]:
        span = "–" if r["row"] == "flat" else interval(r["successes"], r["episodes"])
        lines.append(f"| {r['row']} | {r['target']} | {_a1_result(r)} | {span} | {falls_by_cause(r)} | "
                     f"{'yes' if r['met'] else 'no'} |")
    met = sum(r["met"] for r in data["rows"])
    seed = data["seed"]
    return ("\n".join(lines) + f"\n\nHeld-out seeds {seed}–{seed + data['episodes'] - 1}, {data['episodes']} episodes a "
            f"row ({data['flat_episodes']} per flat command); {met} of {len(data['rows'])} rows met.\n")


def a1_baselines_table() -> str:
    """``models/a1`` beside ``models/omni`` (the same table, ``baseline_omni.json``) and ``models/terrain``
    (its courses, ``baseline_terrain.json``) on the same seeds: who succeeds most on each row."""
    a1 = load("models/a1/eval.json")
    omni = {r["row"]: r for r in load("models/a1/baseline_omni.json")["rows"]}
    terrain = {r["course"]: r for r in load("models/a1/baseline_terrain.json")["rows"]}
    lines = ["| case | `models/a1` | `models/omni` | `models/terrain` | most successes |", "|---|---|---|---|---|"]
    for r in a1["rows"]:
        cells = {"models/a1": r, "models/omni": omni.get(r["row"])}
        course = r["measured"].get("course") if r["row"] != "flat" else None
        if course is not None and course in terrain:
            cells["models/terrain"] = terrain[course]
        text = {name: (_a1_result({**c, "row": r["row"]}) if c is not None else "–") for name, c in cells.items()}
        own_ground = r["measured"].get("case") == "grid_push_1m_s"  # pushed on each policy's own training terrain
        if own_ground:
            text["models/omni"] += " (on flat ground)"
            del cells["models/omni"]
        rates = {name: c["successes"] / c["episodes"] for name, c in cells.items() if c is not None}
        best = max(rates.values())
        leaders = [f"`{name}`" for name, rate in rates.items() if rate == best]
        ranked = ("–" if len(rates) < 2 else " and ".join(leaders) if best > 0 else "none")
        lines.append(f"| {r['row']} | {text['models/a1']} | {text['models/omni']} | {text.get('models/terrain', '–')} | "
                     f"{ranked} |")
    seed = a1["seed"]
    return ("\n".join(lines) + f"\n\nSeeds {seed}–{seed + a1['episodes'] - 1} for every policy (held out); "
            "`models/terrain` takes no planar command, so only its courses are measured, with its own forward "
            "command and its heading assist. The pushes are on each policy's own training terrain: the grid for "
            "`models/a1`, flat ground for `models/omni` (not the same case, so not ranked).\n")


def shipped_table() -> str:
    """README's table of shipped policies: each one's held-out headline, from its JSON."""
    lines = ["| policy | held-out result | 95 % interval | measured on |", "|---|---|---|---|"]
    data = load("models/a1/eval.json")
    rows = {r["row"]: r for r in data["rows"]}
    met = [r["row"] for r in data["rows"] if r["met"]]
    headline = rows["mixed course"]
    results = "; ".join(f"{name} {_a1_result(rows[name])}" for name in
                        ("flat", "mixed course", "15 cm stairs, up and down", "tile: rough 8 cm", "tile: obstacles 10 cm",
                         "tile: 25° pyramid slopes", "MuJoCo: flat"))
    lines.append(f"| `models/a1` | {len(met)} of {len(rows)} target rows met; {results} | mixed course "
                 f"{interval(headline['successes'], headline['episodes'])} | courses, grid tiles and MuJoCo, "
                 "training start noise, strict rule |")
    for model in ("flat_nominal", "flat", "flat_sac", "omni"):
        data = load(f"models/{model}/eval.json")
        n, falls = data["episodes"], data["falls"]
        commands = len(data["commands"])
        if model == "omni":
            error = (f"max error {max(c['tracking_error_max_vx_m_s'] for c in data['per_command'].values()):.2f} / "
                     f"{max(c['tracking_error_max_vy_m_s'] for c in data['per_command'].values()):.2f} m/s (vx / vy), "
                     f"{max(c['tracking_error_max_yaw_rate_rad_s'] for c in data['per_command'].values()):.2f} rad/s")
        else:
            standing = [abs(e["forward_speed_m_s"] - e["command"]) for e in data["per_episode"] if not e["fell"]]
            error = f"max error {max(standing):.3f} m/s" + (" (episodes without a fall)" if falls else "")
        lo, hi = wilson_interval(falls, n)
        lines.append(f"| `models/{model}` | {falls} fall{'' if falls == 1 else 's'} in {n} episodes ({commands} commands), {error} | "
                     f"falls {pct(lo)}–{pct(hi)} | flat ground, {data['start_noise']['setting']} start noise |")
    for model in COURSE_MODELS:
        data = load(f"models/{model}/targets.json")
        rows = [r for r in data["rows"] if _is(r["policy"], model)]
        head = rows[0]
        results = "; ".join(f"{short_course(data['courses'][r['course']])} {r['successes']}/{r['episodes']}"
                            for r in rows)
        rules = {"strict" if r["success_rule"] == "rear_foot" else "lenient" for r in rows}
        noises = {r["start_noise"] for r in rows}
        lines.append(f"| `models/{model}` | {results} | {short_course(data['courses'][head['course']])} "
                     f"{interval(head['successes'], head['episodes'])} | courses, {'/'.join(sorted(noises))} start "
                     f"noise, {'/'.join(sorted(rules))} rule |")
    return "\n".join(lines) + "\n"


def sim2sim_table() -> str:
    """README's sim-to-sim table from ``docs/measurements/sim2sim_flat.json`` and ``sim2sim_presets.json``."""
    lines = ["| case | falls PyBullet / MuJoCo | speed PyBullet → MuJoCo (m/s) | foot slip PyBullet → MuJoCo (m/s) |",
             "|---|---|---|---|"]
    for name in ("sim2sim_flat", "sim2sim_presets"):
        data = load(f"docs/measurements/{name}.json")
        by_case: dict = {}
        for row in data["rows"]:
            by_case.setdefault(row["case"], {})[row["simulator"]] = row
        if name == "sim2sim_flat":
            pairs = list(by_case.values())
            falls = " / ".join(f"{sum(p[s]['falls'] for p in pairs)}/{sum(p[s]['episodes'] for p in pairs)}"
                               for s in ("pybullet", "mujoco"))
            speeds = ", ".join(f"{p['pybullet']['speed_mean_m_s']:.3f} → {p['mujoco']['speed_mean_m_s']:.3f}"
                               for p in pairs)
            slips = ", ".join(f"{p['pybullet']['foot_slip_m_s']:.2f} → {p['mujoco']['foot_slip_m_s']:.2f}" for p in pairs)
            commands = " / ".join(f"{p['pybullet']['command_m_s']:.1f}" for p in pairs)
            lines.append(f"| `{data['source']}` at {commands} m/s | {falls} | {speeds} | {slips} |")
            continue
        for case, p in by_case.items():
            b, m = p["pybullet"], p["mujoco"]
            change = m["speed_mean_m_s"] / b["speed_mean_m_s"] - 1
            lines.append(f"| preset `{case}` | {b['falls']}/{b['episodes']} / {m['falls']}/{m['episodes']} | "
                         f"{b['speed_mean_m_s']:.3f} → {m['speed_mean_m_s']:.3f} ({100 * change:+.0f} %) | "
                         f"{b['foot_slip_m_s']:.2f} → {m['foot_slip_m_s']:.2f} |")
    return "\n".join(lines) + "\n"


def lineage_table(model: str) -> str:
    """A model's stages from its ``lineage.json``: how each started, its config, seed, env steps and wall time."""
    data = load(f"models/{model}/lineage.json")
    lines = ["| stage | how | config file (as recorded) | seed | env steps (or samples) | wall min |",
             "|---|---|---|---|---|---|"]
    steps = minutes = 0
    for name, stage in data["stages"].items():
        trained = sum(int(s["steps"]) for s in stage.get("starts", [])) or int(stage.get("stage_steps", 0))
        wall = sum(float(s["wall_minutes"]) for s in stage.get("starts", [])) or float(stage.get("wall_minutes", 0))
        steps, minutes = steps + trained, minutes + wall
        lines.append(f"| `{name}` | {stage.get('how', 'init_from')} | `{stage.get('config_file', '')}` | "
                     f"{stage.get('seed', '')} | {trained:,} | {wall:.1f} |")
    lines.append(f"| all | | | | **{steps:,}** | **{minutes:.1f}** |")
    return "\n".join(lines) + "\n"


def renderers() -> dict:
    """Block name -> the function that renders it."""
    out = {"shipped": shipped_table, "sim2sim": sim2sim_table, "heldout/omni": omni_table}
    out.update({f"heldout/{m}": (lambda m=m: course_table(m)) for m in COURSE_MODELS})
    out.update({f"heldout/{m}": (lambda m=m: speed_table(m)) for m in SPEED_MODELS})
    out["lineage/terrain"] = lambda: lineage_table("terrain")
    out.update({"heldout/a1": a1_table, "baselines/a1": a1_baselines_table, "lineage/a1": lambda: lineage_table("a1")})
    return out


def documents() -> list[Path]:
    return [ROOT / "README.md", *sorted((ROOT / "models").glob("*/README.md"))]


def rendered(text: str, render: dict) -> str:
    """``text`` with every block replaced by its rendering (ValueError naming an unknown block)."""
    def replace(match):
        name = match.group("name")
        if name not in render:
            raise ValueError(f"unknown table block {name!r}; known: {', '.join(sorted(render))}")
        return match.group(1) + render[name]() + match.group(4)
    return BLOCK.sub(replace, text)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--check", action="store_true", help="write nothing; exit 1 if a block differs from its JSON")
    args = p.parse_args(argv)
    render = renderers()
    stale = []
    for path in documents():
        text = path.read_text()
        new = rendered(text, render)
        if new != text:
            stale.append(path.relative_to(ROOT))
            if not args.check:
                path.write_text(new)
    verb = "stale" if args.check else "rewrote"
    print(f"{verb}: {', '.join(map(str, stale))}" if stale else "every table block matches its JSON")
    return 1 if stale and args.check else 0


if __name__ == "__main__":
    sys.exit(main())
