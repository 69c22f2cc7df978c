"""Imports flow one way through the rooms of the project (see the README's layout), lazy imports
inside functions included: a static scan of every import statement, and fresh interpreters
that import each package and check that no module of a higher room was loaded."""

import ast
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent

#: Rooms from the bottom up; a module may import its own room and the ones below it.
ROOMS = [
    ("cpg",),
    ("env.a1", "env.kinematics", "env.control", "env.footholds", "env.swing"),
    ("env.terrain",),
    ("env.robot", "env.camera", "env.mujoco_robot", "env.pybullet_physics", "env.mujoco_physics"),
    ("env.actions", "env.observations", "env.tasks", "env.action_terms"),
    ("env", "env.quadruped_gym_env", "env.curriculum", "env.mujoco_env"),
    ("utils",),
    ("analysis",),
    ("evaluation",),
    ("training",),
    ("run_cpg", "run_sb3", "load_sb3", "tune_sb3", "export_policy", "benchmarks", "a1_description"),
]
PROJECT_TOP = {"cpg", "env", "utils", "analysis", "evaluation", "training", "run_cpg", "run_sb3", "load_sb3", "tune_sb3",
               "export_policy", "benchmarks", "a1_description"}
PURE = ("cpg", "env.a1", "env.kinematics", "env.control", "env.footholds", "env.swing", "env.terrain")
"""Rooms that never import the simulator (they test in milliseconds)."""


def room_of(module: str) -> int:
    """The highest-ranked room whose name is the module or one of its parents."""
    best = None
    for rank, names in enumerate(ROOMS):
        for name in names:
            if module == name or module.startswith(name + "."):
                if best is None or len(name) > best[1]:
                    best = (rank, len(name))
    assert best is not None, f"module {module} is in no room"
    return best[0]


def module_name(path: Path) -> str:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


def project_sources():
    for top in ("cpg", "env", "utils", "analysis", "evaluation", "training", "benchmarks", "a1_description"):
        yield from sorted((ROOT / top).rglob("*.py"))
    for script in ("run_cpg.py", "run_sb3.py", "load_sb3.py", "tune_sb3.py", "export_policy.py"):
        yield ROOT / script


def imports_of(path: Path):
    """Every module an import statement in the file names (top level and inside functions)."""
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield alias.name, node.lineno
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            for alias in node.names:
                yield f"{node.module}.{alias.name}", node.lineno


def test_every_import_statement_points_down_or_sideways():
    wrong = []
    for path in project_sources():
        me = module_name(path)
        mine = room_of(me)
        for target, line in imports_of(path):
            if target.split(".")[0] not in PROJECT_TOP:
                continue
            if target.split(".")[0] == "env" and target.count(".") >= 2:
                target = ".".join(target.split(".")[:2])  # env.kinematics.LEGS -> env.kinematics
            if room_of(target) > mine:
                wrong.append(f"{path.relative_to(ROOT)}:{line} imports {target} (a higher room)")
    assert not wrong, "\n".join(wrong)


#: Optional extras (pyproject's deploy, mujoco, contrib, teleop) and the one module that gates
#: MuJoCo: imported inside the function that needs them, so the core install never needs them.
OPTIONAL = ("mujoco", "onnx", "onnxruntime", "sb3_contrib", "pygame", "env.mujoco_physics")


def function_level_imports(path: Path) -> list[str]:
    """``file:line module`` of every import statement inside a function."""
    out = []
    for fn in ast.walk(ast.parse(path.read_text())):
        if isinstance(fn, (ast.FunctionDef, ast.AsyncFunctionDef)):
            for node in ast.walk(fn):
                if isinstance(node, ast.Import):
                    out += [f"{path.relative_to(ROOT)}:{node.lineno} {a.name}" for a in node.names]
                elif isinstance(node, ast.ImportFrom):
                    out.append(f"{path.relative_to(ROOT)}:{node.lineno} {node.module}")
    return out


def test_imports_sit_at_the_top_but_for_optional_extras():
    """At most 10 imports inside functions outside the optional extras (today: none)."""
    lazy = [i for path in project_sources() for i in function_level_imports(path)]
    core = [i for i in lazy if not i.split(" ")[1].startswith(OPTIONAL)]
    assert len(core) <= 10, "\n".join(core)
    assert len(lazy) > len(core)  # the scan sees the optional ones


def import_cycle(graph: dict) -> list | None:
    """One cycle of a module -> imported modules graph, or None."""
    state: dict[str, int] = {}

    def visit(node, trail):
        state[node] = 1
        for nxt in sorted(graph.get(node, ())):
            if state.get(nxt) == 1:
                return trail[trail.index(nxt):] + [nxt]
            if nxt not in state:
                found = visit(nxt, trail + [nxt])
                if found:
                    return found
        state[node] = 2
        return None

    for node in sorted(graph):
        if node not in state:
            found = visit(node, [node])
            if found:
                return found
    return None


def test_no_module_imports_itself_round_a_circle():
    """The graph of project imports (every statement, module to module) has no cycle, within a room too."""
    assert import_cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]
    modules = {module_name(path): path for path in project_sources()}
    graph = {}
    for name, path in modules.items():
        targets = set()
        for target, _ in imports_of(path):
            while target and target not in modules:
                target = target.rpartition(".")[0]
            if target and target != name and not name.startswith(target + "."):
                targets.add(target)
        graph[name] = targets
    assert import_cycle(graph) is None, " -> ".join(import_cycle(graph))


def test_pure_rooms_never_import_the_simulator():
    wrong = []
    for path in project_sources():
        me = module_name(path)
        if not any(me == p or me.startswith(p + ".") for p in PURE):
            continue
        for target, line in imports_of(path):
            top = target.split(".")[0]
            if top in ("pybullet", "pybullet_data", "gymnasium", "stable_baselines3", "torch", "matplotlib"):
                wrong.append(f"{path.relative_to(ROOT)}:{line} imports {top}")
    assert not wrong, "\n".join(wrong)


LOADED = "import importlib, pkgutil, sys, {pkg}\n" \
         "for m in pkgutil.walk_packages({pkg}.__path__, '{pkg}.'): importlib.import_module(m.name)\n" \
         "print(' '.join(sorted(sys.modules)))"


@pytest.mark.parametrize("package, forbidden", [
    ("cpg", ("env", "utils", "pybullet", "gymnasium", "run_cpg", "run_sb3", "load_sb3")),
    ("env", ("utils", "run_cpg", "run_sb3", "load_sb3", "benchmarks", "stable_baselines3", "mujoco", "onnxruntime")),
    ("utils", ("analysis", "evaluation", "training", "run_cpg", "run_sb3", "load_sb3", "tune_sb3", "benchmarks")),
    ("analysis", ("evaluation", "training", "run_cpg", "run_sb3", "load_sb3", "tune_sb3", "benchmarks")),
    ("evaluation", ("training", "run_cpg", "run_sb3", "load_sb3", "tune_sb3", "benchmarks")),
    ("training", ("run_cpg", "run_sb3", "load_sb3", "tune_sb3", "benchmarks")),
])
def test_importing_a_package_in_a_fresh_interpreter_loads_no_higher_room(package, forbidden):
    out = subprocess.run([sys.executable, "-c", LOADED.format(pkg=package)], cwd=ROOT, capture_output=True,
                         text=True, timeout=120, check=True).stdout.split()
    loaded = {name.split(".")[0] for name in out}
    assert not loaded & set(forbidden), f"importing {package} loaded {sorted(loaded & set(forbidden))}"


def test_pure_model_imports_without_pybullet():
    code = "import sys, env.a1, env.kinematics, env.control, cpg.planner, cpg.heading, cpg.presets; " \
           "print('pybullet' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=60, check=True)
    assert out.stdout.strip() == "False"


PYBULLET_BACK_END = {"env.robot", "env.camera", "env.pybullet_physics", "utils.teleop"}
"""The modules that may call PyBullet: its back end (robot, camera, world, rays) and the keyboard of
its window (teleop)."""


def test_only_the_pybullet_back_end_calls_pybullet():
    wrong = []
    for path in project_sources():
        me = module_name(path)
        if not me.startswith(("env", "utils", "analysis", "evaluation", "training")) or me in PYBULLET_BACK_END:
            continue
        wrong += [f"{path.relative_to(ROOT)}:{line}" for target, line in imports_of(path)
                  if target.split(".")[0] in ("pybullet", "pybullet_data")]
    assert not wrong, "pybullet imported outside its back end: " + ", ".join(wrong)
