"""Shared fixtures: a headless PyBullet world per test; a tiny warm-started pair of runs."""

import subprocess
import sys
from pathlib import Path

import pybullet as pb
import pytest
import yaml

from env.robot import make_world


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


def warm_started_pair(tmp_path: Path, source_config: dict, target_config: dict) -> tuple[Path, Path, str]:
    """Train ``source_config`` for 128 steps, then ``--init-from`` it with ``target_config`` at
    learning rate 0 (so the second run's weights are what the warm start made of the first's).
    Returns the two run folders and the second run's stdout."""
    root = Path(__file__).resolve().parents[1]
    folders = []
    stdout = ""
    for name, config in (("source", source_config), ("tuned", target_config)):
        path = tmp_path / f"{name}.yaml"
        path.write_text(yaml.safe_dump(config))
        extra = ["--init-from", str(folders[0]), "--hp", "learning_rate=0.0"] if folders else []
        proc = subprocess.run([sys.executable, "run_sb3.py", "--config", str(path), "--timesteps", "128", "--out",
                               str(tmp_path / name), "--no-progress", *extra], cwd=root, capture_output=True,
                              text=True, timeout=300)
        assert proc.returncode == 0, proc.stderr
        folders.append(tmp_path / name)
        stdout = proc.stdout
    return folders[0], folders[1], stdout
