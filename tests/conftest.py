"""Shared fixtures: a headless PyBullet world per test; a script's ``main`` run in-process; a
tiny warm-started pair of runs."""

import utils.reproducibility  # noqa: F401  (before numpy: the recorded episodes replay to the bit)

# isort: split

import importlib.util
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import pybullet as pb
import pytest
import yaml

from env.robot import make_world


def pytest_configure(config):
    """SB3 makes an empty log folder in the system temp dir for every model trained without one
    (the tests' direct ``model.learn`` calls): here they all go to one folder, removed at the end."""
    folder = tempfile.mkdtemp(prefix="sb3-logs-")
    config.add_cleanup(lambda: shutil.rmtree(folder, ignore_errors=True))
    os.environ["SB3_LOGDIR"] = folder


@pytest.fixture
def world():
    """A DIRECT PyBullet client with gravity, 1 ms step and a ground plane."""
    client = make_world()
    yield client
    pb.disconnect(client)


@pytest.fixture
def empty_world():
    """A DIRECT PyBullet client with gravity and no ground."""
    client = make_world(plane=False)
    yield client
    pb.disconnect(client)


ROOT = Path(__file__).resolve().parents[1]


def _script(script, args) -> tuple:
    """The script's module (a top-level script by name, ``benchmarks/x.py`` from its path) and
    its arguments as strings; in-process scripts cannot hand functions to worker processes."""
    args = [str(a) for a in args]
    if "--workers" in args:
        assert args[args.index("--workers") + 1] == "1", "in-process scripts run with --workers 1"
    if "/" not in str(script):
        return importlib.import_module(Path(script).stem), args
    spec = importlib.util.spec_from_file_location(Path(script).stem, ROOT / script)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module, args


def run_main(script, *args, cwd=None) -> subprocess.CompletedProcess:
    """``python SCRIPT ARGS`` (from ``cwd``, default the project root) in this process: the
    script's ``main`` with its exit code and what it printed, as ``subprocess.run`` reports them
    (a subprocess costs seconds of imports). ``--workers`` must be 1 (see :func:`run_script`)."""
    import contextlib
    import io

    module, args = _script(script, args)
    out, err = io.StringIO(), io.StringIO()
    here = os.getcwd()
    os.chdir(cwd or ROOT)
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            try:
                code = module.main(args) or 0
            except SystemExit as exit_:
                code = exit_.code if isinstance(exit_.code, int) else (0 if exit_.code is None else 1)
                if not isinstance(exit_.code, (int, type(None))):
                    print(exit_.code, file=sys.stderr)
    finally:
        os.chdir(here)
    return subprocess.CompletedProcess([script, *args], code, out.getvalue(), err.getvalue())


@pytest.fixture
def run_script(capsys, monkeypatch):
    """Run a script's ``main`` in this process as ``python SCRIPT ARGS`` from the project root
    would (the same argv and working directory; a subprocess costs seconds of imports each) and
    return what it printed; a refusal raises ``SystemExit``. Scripts loaded from their path
    cannot hand functions to worker processes, so ``--workers`` must be 1."""
    monkeypatch.chdir(ROOT)
    monkeypatch.setenv("MPLBACKEND", "Agg")

    def call(script, *args):
        module, args = _script(script, args)
        monkeypatch.setattr(sys, "argv", [script, *args])
        capsys.readouterr()
        assert module.main() in (None, 0)
        return capsys.readouterr().out

    return call


def warm_started_pair(tmp_path: Path, source_config: dict, target_config: dict) -> tuple[Path, Path, str]:
    """Train ``source_config`` for 128 steps, then ``--init-from`` it with ``target_config`` at
    learning rate 0 (so the second run's weights are what the warm start made of the first's).
    Returns the two run folders and the second run's stdout."""
    folders = []
    stdout = ""
    for name, config in (("source", source_config), ("tuned", target_config)):
        path = tmp_path / f"{name}.yaml"
        path.write_text(yaml.safe_dump(config))
        extra = ["--init-from", str(folders[0]), "--hp", "learning_rate=0.0"] if folders else []
        proc = run_main("run_sb3.py", "--config", path, "--timesteps", 128, "--out", tmp_path / name, "--no-progress",
                        *extra)
        assert proc.returncode == 0, proc.stderr
        folders.append(tmp_path / name)
        stdout = proc.stdout
    return folders[0], folders[1], stdout
