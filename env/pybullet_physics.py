"""The PyBullet back end: builds a :class:`env.terrain.World` and the A1 into one client, casts rays,
sets friction and payload, renders. With :mod:`env.robot` and :mod:`env.camera`, the only
modules of the env that call PyBullet.

Boxes become static box bodies; heightfields become static triangle meshes with the world
description's triangulation (:mod:`env.terrain.world`: MuJoCo's), so both engines collide with the
same surface. Terrain bodies are in collision group :data:`TERRAIN_COLLISION_GROUP`, the robot in
:data:`ROBOT_COLLISION_GROUP`, so terrain ray casts pass through the robot.
"""

from __future__ import annotations

import ctypes
import sys

import numpy as np
import pybullet as pb

from env import a1
from env.camera import LiveView, capture_frame
from env.robot import Quadruped
from env.terrain.world import BuiltTerrain, World

TERRAIN_COLLISION_GROUP = 1
"""Collision group bit of a course's bodies."""
ROBOT_COLLISION_GROUP = 2
"""The robot's collision group bit, outside the terrain's, so terrain ray casts pass through it."""
TILE_COLLISION_GROUP = 4
"""Collision group bit of a tile world's bodies, which collide with the robot and rays but not with
each other (thousands of touching static boxes would otherwise be collided at every step)."""
TERRAIN_RAY_MASK = TERRAIN_COLLISION_GROUP | TILE_COLLISION_GROUP
"""Ray casts with this mask see terrain only."""
MAX_COMPOUND_BOXES = 16
"""PyBullet builds at most this many shapes into one compound collision shape."""
RAY_BOTTOM_Z_M = -2.0
"""Where terrain ray casts end (m); a ray that meets nothing reports this height."""


def build_world(client: int, instance, world: World) -> BuiltTerrain:
    """Create the bodies of ``world`` in ``client`` with the terrain's friction; the first box is the ground.

    A tile world's thousands of boxes are static rigid bodies (maximal coordinates), compound
    bodies of up to 16 boxes per tile: as multibodies each box would cost the solver time at every step (3,300
    boxes: 16 ms a step), and PyBullet refreshes every body's bounding box at every step. A course
    keeps the one multibody per box it always had, so shipped policies replay bit for bit.
    """
    built = BuiltTerrain(instance, world)
    maximal = not world.legacy_multibodies
    groups: dict[int, list] = {}
    for box in world.boxes:
        if box.group < 0 or not maximal:
            _box_body(client, built, box, instance.friction, maximal)
        else:
            groups.setdefault(box.group, []).append(box)
    for boxes in groups.values():
        for k in range(0, len(boxes), MAX_COMPOUND_BOXES):
            _compound_body(client, built, boxes[k:k + MAX_COMPOUND_BOXES], instance.friction)
    for heightfield in world.heightfields:
        vertices, faces = heightfield.triangles()
        vertices, indices, normals = vertices.tolist(), faces.ravel().tolist(), heightfield.normals().tolist()
        with _references_returned(vertices, indices, normals):
            shape = pb.createCollisionShape(pb.GEOM_MESH, vertices=vertices, indices=indices, physicsClientId=client)
            visual = pb.createVisualShape(pb.GEOM_MESH, vertices=vertices, indices=indices, normals=normals,
                                          rgbaColor=list(heightfield.rgba), physicsClientId=client)
        body = pb.createMultiBody(0, shape, visual, [0.0, 0.0, 0.0], useMaximalCoordinates=maximal,
                                  physicsClientId=client)
        _register(client, built, body, instance.friction, maximal)
    if maximal:
        pb.performCollisionDetection(physicsClientId=client)  # static rigid bodies enter the broadphase (ray casts)
    return built


class _references_returned:
    """Gives back the references PyBullet's mesh calls keep to the Python lists they read.

    pybullet 3.2.x's ``createCollisionShape`` / ``createVisualShape`` never release the sequences
    they walk (the vertex list and each of its rows, the indices, the normals), though they copy
    every number out: every triangle mesh a world was built with stayed in memory, about 170 MB a
    training grid, so an evaluation that draws a new grid each episode grew by that much an
    episode. On leaving, each list and row drops exactly the references gained inside the block
    (none if a PyBullet release stops leaking); the lists must not be shared outside it."""

    def __init__(self, *lists: list):
        self._objects = [o for values in lists for o in (values, *(v for v in values if isinstance(v, list)))]

    def _count(self, k: int) -> int:
        return sys.getrefcount(self._objects[k])  # the same expression before and after: the same temporaries

    def __enter__(self) -> None:
        self._before = [self._count(k) for k in range(len(self._objects))]

    def __exit__(self, *exc) -> None:
        for k in range(len(self._objects)):
            for _ in range(self._count(k) - self._before[k]):
                ctypes.pythonapi.Py_DecRef(ctypes.py_object(self._objects[k]))


def _box_body(client: int, built: BuiltTerrain, box, friction: float, maximal: bool) -> None:
    half = list(box.half_extents)
    shape = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=half, physicsClientId=client)
    visual = pb.createVisualShape(pb.GEOM_BOX, halfExtents=half, rgbaColor=list(box.rgba), physicsClientId=client)
    orn = pb.getQuaternionFromEuler([0.0, box.pitch_rad, 0.0])
    body = pb.createMultiBody(0, shape, visual, list(box.centre), orn, useMaximalCoordinates=maximal,
                              physicsClientId=client)
    _register(client, built, body, friction, maximal)


def _compound_body(client: int, built: BuiltTerrain, boxes: list, friction: float) -> None:
    """One static body of many boxes (a tile): one AABB for the broadphase to update per step instead
    of hundreds (PyBullet refreshes every object's AABB at every step)."""
    n = len(boxes)
    half = [list(b.half_extents) for b in boxes]
    centres = [list(b.centre) for b in boxes]
    orns = [list(pb.getQuaternionFromEuler([0.0, b.pitch_rad, 0.0])) for b in boxes]
    shape = pb.createCollisionShapeArray([pb.GEOM_BOX] * n, halfExtents=half, collisionFramePositions=centres,
                                         collisionFrameOrientations=orns, physicsClientId=client)
    visual = pb.createVisualShapeArray([pb.GEOM_BOX] * n, halfExtents=half, visualFramePositions=centres,
                                       visualFrameOrientations=orns, physicsClientId=client)
    body = pb.createMultiBody(0, shape, visual, [0.0, 0.0, 0.0], useMaximalCoordinates=True, physicsClientId=client)
    for k, box in enumerate(boxes):
        pb.changeVisualShape(body, -1, shapeIndex=k, rgbaColor=list(box.rgba), physicsClientId=client)
    _register(client, built, body, friction, True)


def _register(client: int, built: BuiltTerrain, body: int, friction: float, tile_world: bool) -> None:
    """Friction and collision group of a terrain body (:data:`TILE_COLLISION_GROUP` on a tile world)."""
    group, mask = (TILE_COLLISION_GROUP, ~TILE_COLLISION_GROUP) if tile_world else (TERRAIN_COLLISION_GROUP, -1)
    pb.changeDynamics(body, -1, lateralFriction=friction, physicsClientId=client)
    pb.setCollisionFilterGroupMask(body, -1, group, mask, physicsClientId=client)
    built.body_ids.append(body)


class PyBulletPhysics:
    """One PyBullet client (``gui``: the window) holding one world and one A1."""

    name = "pybullet"

    def __init__(self, gui: bool = False):
        self.client_id = pb.connect(pb.GUI if gui else pb.DIRECT)
        self._live_view = LiveView(self.client_id) if gui else None
        self.robot: Quadruped | None = None
        self.terrain: BuiltTerrain | None = None
        self._payload = None

    def handle(self) -> int:
        """PyBullet's own handle: the physics client id."""
        return self.client_id

    def rebuild(self, instance, world: World, robot_config: a1.RobotConfig) -> Quadruped:
        """A fresh simulation with the terrain and the robot.

        Resetting the whole simulation (rather than removing and adding bodies) keeps seeded
        episodes bit-for-bit reproducible; the env does it only when the terrain changes.
        """
        cid = self.client_id
        pb.resetSimulation(physicsClientId=cid)
        pb.setGravity(0, 0, -a1.GRAVITY_M_S2, physicsClientId=cid)
        pb.setTimeStep(robot_config.time_step_s, physicsClientId=cid)
        self.terrain = build_world(cid, instance, world)
        self.robot = Quadruped(cid, robot_config)
        for link in [-1] + list(range(pb.getNumJoints(self.robot.uid, physicsClientId=cid))):
            pb.setCollisionFilterGroupMask(self.robot.uid, link, ROBOT_COLLISION_GROUP, -1, physicsClientId=cid)
        self._payload = None
        return self.robot

    def set_ground_friction(self, friction: float) -> None:
        for body in self.terrain.body_ids:
            pb.changeDynamics(body, -1, lateralFriction=friction, physicsClientId=self.client_id)

    def set_payload(self, mass_kg: float, offset_xy: np.ndarray, trunk_start: np.ndarray) -> None:
        """A collision-free box fixed on top of the trunk (mass kg, offset m in trunk x, y), placed
        there for a trunk starting at ``trunk_start`` (m)."""
        cid = self.client_id
        if self._payload is None:
            shape = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=[0.05, 0.05, 0.02], physicsClientId=cid)
            body = pb.createMultiBody(1.0, shape, -1, [0, 0, 1], physicsClientId=cid)
            pb.setCollisionFilterGroupMask(body, -1, 0, 0, physicsClientId=cid)
            self._payload = (body, None)
        body, constraint = self._payload
        if constraint is not None:
            pb.removeConstraint(constraint, physicsClientId=cid)
        pb.changeDynamics(body, -1, mass=max(mass_kg, 1e-3), physicsClientId=cid)
        pivot = [float(offset_xy[0]), float(offset_xy[1]), 0.08]
        start = np.asarray(trunk_start, dtype=float) + pivot
        pb.resetBasePositionAndOrientation(body, start.tolist(), [0, 0, 0, 1], physicsClientId=cid)
        constraint = pb.createConstraint(self.robot.uid, -1, body, -1, pb.JOINT_FIXED, [0, 0, 0], pivot, [0, 0, 0],
                                         physicsClientId=cid)
        pb.changeConstraint(constraint, maxForce=1e5, physicsClientId=cid)
        self._payload = (body, constraint)

    def refresh_contacts(self) -> None:
        """Contacts of the current pose (after a teleport), not the stale ones of the last step."""
        pb.performCollisionDetection(physicsClientId=self.client_id)

    def terrain_height(self, position: np.ndarray) -> float:
        """The terrain's height (m) under ``position``: a ray from 0.5 m above it."""
        hit = pb.rayTest([position[0], position[1], position[2] + 0.5], [position[0], position[1], RAY_BOTTOM_Z_M],
                         collisionFilterMask=TERRAIN_RAY_MASK, physicsClientId=self.client_id)[0]
        return float(hit[3][2]) if hit[0] >= 0 else RAY_BOTTOM_Z_M

    def ground_heights(self, xy: np.ndarray, top_z: float) -> np.ndarray:
        """Terrain heights (m) at the world points ``xy`` (n, 2): vertical ray casts from ``top_z``
        down to −2 m (−2 where a ray meets no terrain)."""
        starts = np.column_stack([xy, np.full(len(xy), top_z)])
        ends = np.column_stack([xy, np.full(len(xy), RAY_BOTTOM_Z_M)])
        hits = pb.rayTestBatch(starts.tolist(), ends.tolist(), physicsClientId=self.client_id,
                               collisionFilterMask=TERRAIN_RAY_MASK)
        return np.array([h[3][2] if h[0] >= 0 else RAY_BOTTOM_Z_M for h in hits])

    def foot_velocities_xy(self) -> np.ndarray:
        states = pb.getLinkStates(self.robot.uid, self.robot.foot_ids, computeLinkVelocity=1,
                                  computeForwardKinematics=1, physicsClientId=self.client_id)
        return np.array([s[6][:2] for s in states])

    def render_frame(self, target, width: int, height: int) -> np.ndarray:
        return capture_frame(self.client_id, target, width, height)

    def update_view(self, target, sim_time_s: float) -> None:
        if self._live_view is not None:
            self._live_view.update(target, sim_time_s)

    def close(self) -> None:
        if self.client_id is not None and pb.isConnected(self.client_id):
            pb.disconnect(self.client_id)
        self.client_id = None


def build_terrain(client: int, instance, rng: np.random.Generator) -> BuiltTerrain:
    """The terrain ``instance`` (its world drawn with ``rng``) built into ``client``."""
    return build_world(client, instance, instance.world(rng))
