"""Terrain: builders that describe a world as data (pure numpy), which every physics back end builds.

Two families share one registry of names (:func:`terrain_config`):

- **courses** (:mod:`env.terrain.course`): a corridor along +x (``flat``, ``gaps``, ``stairs``,
  ``slopes``, ``random``, ``mixed``) with a start and a finish platform;
- **tiles** (:mod:`env.terrain.tiles`, :mod:`env.terrain.grid`): ``grid``, rows of difficulty ×
  columns of kinds, or ``terrain=KIND`` for a world filled with tiles of one kind
  (``rough``, ``pyramid_slopes``, ``pyramid_stairs``, ``discrete_obstacles``,
  ``stepping_stones``, ``gap``, ``wave``; ``flat`` as a tile is the grid's level kind).

Either way the result is a :class:`env.terrain.world.World` (boxes, heightfields, edges) that
the PyBullet and the MuJoCo back ends build the same way.
"""

from __future__ import annotations

import dataclasses

from env.terrain.course import (COURSE_NAMES, DIFFICULTY_RANGES, NON_NUMERIC_FIELDS, SECTION_COLOURS, SECTION_FIELDS,
                                SECTION_NAMES, SECTION_ORDERS, TerrainConfig, TerrainInstance, build_course_world,
                                difficulty_options, section_colour)
from env.terrain.grid import GRID_NAME, TileTerrainConfig, TileTerrainInstance, fill_config, next_row
from env.terrain.tiles import TILE_KINDS, SubTerrain, register_tile, tile_config
from env.terrain.world import PIT_DEPTH_M, Box, BuiltTerrain, HeightField, World

TERRAIN_NAMES = COURSE_NAMES + (GRID_NAME,) + tuple(k for k in TILE_KINDS if k not in COURSE_NAMES)
"""Every name ``terrain=`` takes."""

__all__ = ["COURSE_NAMES", "DIFFICULTY_RANGES", "GRID_NAME", "NON_NUMERIC_FIELDS", "PIT_DEPTH_M", "SECTION_COLOURS",
           "SECTION_FIELDS", "SECTION_NAMES", "SECTION_ORDERS", "TERRAIN_NAMES", "TILE_KINDS", "Box", "BuiltTerrain",
           "HeightField",
           "SubTerrain", "TerrainConfig", "TerrainInstance", "TileTerrainConfig", "TileTerrainInstance", "World",
           "build_course_world", "difficulty_options", "fill_config", "is_terrain_config", "next_row",
           "register_tile", "section_colour", "terrain_config", "tile_config"]


def is_terrain_config(value) -> bool:
    return isinstance(value, (TerrainConfig, TileTerrainConfig))


def terrain_config(name: str, options: dict | None = None):
    """The config of terrain ``name`` with ``options`` (``terrain_options``); one clear error for an
    unknown name or option."""
    options = dict(options or {})
    if name in COURSE_NAMES:
        names = {f.name for f in dataclasses.fields(TerrainConfig)} - {"name"}
        unknown = sorted(set(options) - names)
        if unknown:
            raise ValueError(f"unknown terrain options {unknown} for the {name} course; known: {', '.join(sorted(names))}")
        return TerrainConfig(name=name, **options)
    if name == GRID_NAME:
        names = {f.name for f in dataclasses.fields(TileTerrainConfig)} - {"name", "tiles_per_side"}
        unknown = sorted(set(options) - names)
        if unknown:
            raise ValueError(f"unknown grid options {unknown}; known: {', '.join(sorted(names))}")
        return TileTerrainConfig(name=GRID_NAME, **options)
    if name in TILE_KINDS:
        return fill_config(name, options)
    raise ValueError(f"unknown terrain {name!r}; known terrains: {', '.join(TERRAIN_NAMES)}")
