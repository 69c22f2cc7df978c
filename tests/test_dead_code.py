"""No module-level name in the project is defined and never used (vulture, over the project and its
tests: a maths function whose only caller is the test that checks it against PyBullet is used)."""

from pathlib import Path

import vulture

ROOT = Path(__file__).resolve().parent.parent
SOURCES = ["env", "cpg", "utils", "analysis", "evaluation", "training", "benchmarks", "tests", "run_cpg.py",
           "run_sb3.py", "load_sb3.py", "tune_sb3.py", "export_policy.py"]
DECORATORS = ["@register_tile"]  # sub-terrain classes reach the grid through the registry
NAMES = ["pytestmark", "pytest_configure"]  # pytest reads them


def module_level_dead_code(paths, root: Path) -> list[str]:
    """``file:line name`` (relative to ``root``) of every unused function, class or variable defined
    at a module's top level."""
    finder = vulture.Vulture(ignore_names=NAMES, ignore_decorators=DECORATORS)
    finder.scavenge([str(p) for p in paths])
    out = []
    for item in finder.get_unused_code(min_confidence=60):
        if item.typ not in ("function", "class", "variable"):
            continue
        line = Path(item.filename).read_text().splitlines()[item.first_lineno - 1]
        if not line[:1].isspace():
            out.append(f"{Path(item.filename).relative_to(root)}:{item.first_lineno} {item.name}")
    return out


def test_no_module_level_name_is_unused():
    assert module_level_dead_code([ROOT / s for s in SOURCES], ROOT) == []


def test_the_check_finds_a_dead_function(tmp_path):
    module = tmp_path / "m.py"
    module.write_text("def used():\n    return 1\n\n\ndef dead():\n    return 2\n\n\nLIMIT = 3\nprint(used())\n")
    assert module_level_dead_code([module], tmp_path) == ["m.py:5 dead", "m.py:9 LIMIT"]
