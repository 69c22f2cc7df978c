"""Shared fixtures: a headless PyBullet world per test."""

import pybullet as pb
import pytest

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
