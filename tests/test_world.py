"""The 2-D world: every tile kind's geometry against its parameters and against both engines' own
ray casts, the grid's layout, and bad options refused with one clear line."""

from pathlib import Path

import numpy as np
import pybullet as pb
import pytest

from env.pybullet_physics import build_world
from env.terrain import TILE_KINDS, TileTerrainConfig, World, terrain_config, tile_config
from env.terrain.edges import edges_along, segment_crossings
from env.terrain.grid import DEFAULT_GRID_KINDS, next_row

mujoco_robot = pytest.importorskip("env.mujoco_robot", reason="needs the mujoco extra")

TILE = 8.0


def one_tile(kind: str, seed: int = 0, **options) -> World:
    """A world of one tile of ``kind`` centred on the origin, on the pit floor."""
    config = TileTerrainConfig(name=kind, kind_options={kind: options}, tiles_per_side=1, border_m=0.0)
    return config.sample(None).world(np.random.default_rng(seed))


def pybullet_heights(world: World, xy: np.ndarray) -> np.ndarray:
    cid = pb.connect(pb.DIRECT)
    try:
        build_world(cid, terrain_config("flat").sample(np.random.default_rng(0)), world)
        hits = pb.rayTestBatch([[x, y, 3.0] for x, y in xy], [[x, y, -3.0] for x, y in xy], physicsClientId=cid)
        return np.array([h[3][2] if h[0] >= 0 else np.nan for h in hits])
    finally:
        pb.disconnect(cid)


def mujoco_heights(world: World, xy: np.ndarray) -> np.ndarray:
    robot = mujoco_robot.MujocoQuadruped(world=world)
    robot.reset(base_position=np.array([0.0, 0.0, 20.0]))  # out of the rays' way
    return robot.ray_heights(xy, 3.0, -3.0)


def random_points(n: int, seed: int = 1, margin: float = 0.02) -> np.ndarray:
    return np.random.default_rng(seed).uniform(-TILE / 2 + margin, TILE / 2 - margin, (n, 2))


@pytest.mark.parametrize("kind", list(TILE_KINDS))
def test_both_engines_see_the_described_ground(kind):
    """At 1,000 random points of a tile, PyBullet's and MuJoCo's ray casts agree with the world
    description's own height and with each other within 5 mm (points within one heightfield cell,
    10 cm, of an edge excepted, where a ray may meet either side)."""
    world = one_tile(kind)
    xy = random_points(1000)
    away = world.edge_distance(xy) > 0.1
    described = world.height_at(xy)
    bullet, mujoco = pybullet_heights(world, xy), mujoco_heights(world, xy)
    assert away.sum() > 300
    for name, measured in (("PyBullet", bullet), ("MuJoCo", mujoco)):
        error = np.abs(measured - described)[away]
        assert error.max() < 0.005, f"{name}: {error.max():.4f} m off the description"
    assert np.abs(bullet - mujoco)[away].max() < 0.005


@pytest.mark.parametrize("kind, relief", [("rough", 0.01), ("pyramid_slopes", 0.3), ("pyramid_stairs", 0.1),
                                          ("discrete_obstacles", 0.01), ("wave", 0.02)])
def test_heights_vary_along_both_axes(kind, relief):
    """Along x at fixed y and along y at fixed x the ground rises and falls (a 2-D world, not a corridor)."""
    world = one_tile(kind)
    line = np.linspace(-3.5, 3.5, 141)
    for y in (-1.3, 0.7):
        assert np.ptp(world.height_at(np.column_stack([line, np.full_like(line, y)]))) > relief
        assert np.ptp(world.height_at(np.column_stack([np.full_like(line, y), line]))) > relief


@pytest.mark.parametrize("inverted", [False, True])
def test_pyramid_stairs_rise_by_their_height_whichever_way_one_walks(inverted):
    """Ray casts along each of the four directions from the centre meet steps of exactly
    ``stair_height`` every ``stair_depth``, up (or down, inverted) towards the centre."""
    world = one_tile("pyramid_stairs", stair_height=0.12, stair_depth=0.3, inverted=inverted)
    r = np.linspace(0.9, 3.95, 300)
    for direction in ((1, 0), (-1, 0), (0, 1), (0, -1)):
        xy = np.outer(r, direction) + 1e-3
        h = pybullet_heights(world, xy)
        steps = np.diff(h)[np.abs(np.diff(h)) > 1e-4]
        expected = 0.12 if inverted else -0.12
        assert len(steps) == 10  # nine rings' inner sides and the platform's
        assert np.allclose(steps, expected, atol=1e-4), steps


def test_pyramid_slopes_have_their_angle():
    for slope, inverted in ((20.0, False), (12.0, True)):
        world = one_tile("pyramid_slopes", slope_deg=slope, inverted=inverted)
        x = np.linspace(-3.0, -1.0, 50)
        h = pybullet_heights(world, np.column_stack([x, np.full_like(x, 0.05)]))
        grade = np.polyfit(x, h, 1)[0]
        assert np.degrees(np.arctan(abs(grade))) == pytest.approx(slope, abs=0.3)
        assert (grade > 0) != inverted  # up towards the centre, or down into the pit


def test_a_kind_given_its_own_difficulty_ends_builds_its_rows_between_them():
    """``ranges`` moves a kind's hard end past its default (slopes 5-32 deg instead of 5-25): the
    grid's first and last rows of that column have the slopes PyBullet's rays find; other kinds
    and an explicit parameter keep theirs, and a range outside what can be built is refused."""
    config = TileTerrainConfig(name="grid", kinds=("pyramid_slopes", "flat"), rows=3, tile_size_m=8.0, border_m=1.0,
                               kind_options={"pyramid_slopes": {"ranges": {"slope_deg": [5, 32]}}})
    instance = config.sample(None)
    world = instance.world(np.random.default_rng(0))
    for row, slope in ((0, 5.0), (2, 32.0)):
        centre = np.asarray(instance.tile_centre(row, 0))
        x = centre[0] - np.linspace(3.0, 1.2, 40)
        h = pybullet_heights(world, np.column_stack([x, np.full_like(x, centre[1] + 0.05)]))
        assert np.degrees(np.arctan(np.polyfit(x, h, 1)[0])) == pytest.approx(slope, abs=0.3)
    assert config.tile("pyramid_slopes", 1.0).resolved()["slope_deg"] == 32.0
    assert TileTerrainConfig().tile("pyramid_slopes", 1.0).resolved()["slope_deg"] == 25.0
    assert tile_config("pyramid_slopes", {"slope_deg": 12.0, "ranges": {"slope_deg": [5, 32]}}).at(1.0).resolved()[
        "slope_deg"] == 12.0
    for bad, words in (({"slope_deg": [5, 45]}, "buildable range"), ({"platform_m": [1, 2]}, "does not set"),
                       ({"slope_deg": 30}, "two numbers")):
        with pytest.raises(ValueError, match=words):
            TileTerrainConfig(kind_options={"pyramid_slopes": {"ranges": bad}})


def test_height_queries_near_each_other_see_every_shape_a_full_scan_sees():
    """``World.height_at`` keeps a neighbourhood of shapes between queries: a robot's walk of small
    queries across the whole grid (its window refreshed many times), and queries far apart, give
    exactly the heights of every shape tested one by one."""
    world = TileTerrainConfig(name="grid", rows=3, tile_size_m=4.0, border_m=1.0).sample(None).world(
        np.random.default_rng(2))

    def scan(xy):
        tops = [box.top_heights(xy) for box in world.boxes] + [field.surface(xy) for field in world.heightfields]
        top = np.max(tops, axis=0)
        return np.where(np.isfinite(top), top, world.floor_z_m)

    x0, x1, y0, y1 = world.extent()
    rng = np.random.default_rng(5)
    walk = np.column_stack([np.linspace(x0, x1, 300), np.linspace(y0, y1, 300) + rng.normal(0, 0.5, 300)])
    refreshes, last = 0, None
    for centre in [*walk, *rng.uniform((x0, y0), (x1, y1), (40, 2))]:
        xy = centre + rng.uniform(-0.9, 0.9, (77, 2))
        np.testing.assert_array_equal(world.height_at(xy), scan(xy))
        refreshes += world._window is not last
        last = world._window
    assert 20 < refreshes < 340  # the neighbourhood was reused and refreshed


def test_edge_distances_within_a_reach_are_a_full_scans_near_each_other_and_far_apart():
    """``World.edge_distance(xy, within_m)`` measures only the edges in a window kept between
    queries: over a walk of four feet across a grid of stones and gaps (hundreds of edges, the
    window refreshed many times) and jumps far apart, it gives exactly a scan of every segment
    cut at ``within_m``, and many feet lie within it; a reach beyond the window is refused."""
    config = TileTerrainConfig(name="grid", rows=2, tile_size_m=4.0, border_m=1.0,
                               kinds=("stepping_stones", "gap", "pyramid_stairs"))
    world = config.sample(None).world(np.random.default_rng(3))
    edges = world.edges_xy
    assert len(edges) > 200

    def scan(xy, within):
        a, b = edges[:, 0], edges[:, 1]
        out = []
        for p in xy:
            t = np.clip(((p - a) * (b - a)).sum(1) / np.maximum(((b - a) ** 2).sum(1), 1e-12), 0, 1)
            d = np.linalg.norm(p - (a + t[:, None] * (b - a)), axis=1).min()
            out.append(d if d <= within else np.inf)
        return np.array(out)

    x0, x1, y0, y1 = world.extent()
    rng = np.random.default_rng(6)
    walk = np.column_stack([np.linspace(x0, x1, 250), np.linspace(y0, y1, 250) + rng.normal(0, 0.5, 250)])
    near, refreshes, last = 0, 0, None
    for centre in [*walk, *rng.uniform((x0, y0), (x1, y1), (30, 2))]:
        feet = centre + rng.uniform(-0.25, 0.25, (4, 2))
        for within in (0.04, 0.3):
            got = world.edge_distance(feet, within)
            np.testing.assert_allclose(got, scan(feet, within), rtol=0, atol=1e-12)
        near += int(np.isfinite(got).sum())
        refreshes += world._edge_window is not last
        last = world._edge_window
    assert near > 200 and 10 < refreshes < 280
    np.testing.assert_allclose(world.edge_distance(walk[:5]), [scan(p[None], np.inf)[0] for p in walk[:5]], atol=1e-12)
    with pytest.raises(ValueError, match="within_m must lie in"):
        world.edge_distance(walk[:2], 2.0)


def test_level_pitch_on_tiles_is_the_slope_pybullet_rays_find_along_the_heading():
    """The fall test's ground pitch on a pyramid-slopes tile, at 20 random places and headings on
    its faces: the least-squares slope of PyBullet ray-cast heights over ±0.3 m along the heading."""
    config = TileTerrainConfig(name="pyramid_slopes", kind_options={"pyramid_slopes": {"slope_deg": 18.0}},
                               tiles_per_side=1, border_m=0.0)
    instance = config.sample(None)
    world = instance.world(np.random.default_rng(0))
    rng = np.random.default_rng(4)
    s = np.linspace(-0.3, 0.3, 7)
    checked = 0
    while checked < 20:
        xy, yaw = rng.uniform(-3.3, 3.3, 2), float(rng.uniform(-np.pi, np.pi))
        if max(abs(xy)) < 1.5:  # the level platform at the centre
            continue
        line = xy + s[:, None] * np.array([np.cos(yaw), np.sin(yaw)])
        heights = pybullet_heights(world, line)
        expected = -np.arctan(np.polyfit(s, heights, 1)[0])
        assert instance.level_pitch_rad(xy, yaw, world) == pytest.approx(expected, abs=0.01)
        checked += 1


def test_gap_ring_and_stepping_stones_have_their_sizes():
    """The gap tile: a ring of ``gap_width`` down to the pit around the platform; stones of
    ``stone_size_m`` with ``stone_gap_m`` between them, measured by ray casts along x."""
    deepest = one_tile("pyramid_stairs", difficulty=1.0, inverted=True)
    assert -2.0 <= deepest.floor_z_m < deepest.height_at(np.zeros((1, 2)))[0]  # the pit's floor is below the pit
    world = one_tile("gap", gap_width=0.25, platform_m=2.0)
    x = np.linspace(0.5, 2.0, 1501)
    h = pybullet_heights(world, np.column_stack([x, np.full_like(x, 0.03)]))
    pit = x[h < -0.5]
    assert pit.min() == pytest.approx(1.0, abs=2e-3) and pit.max() == pytest.approx(1.25, abs=2e-3)
    world = one_tile("stepping_stones", stone_size_m=0.5, stone_gap_m=0.2, platform_m=1.5)
    x = np.linspace(0.8, 3.9, 3101)
    h = pybullet_heights(world, np.column_stack([x, np.full_like(x, 0.03)]))
    up = (h > -0.5).astype(int)
    rises, falls = x[1:][np.diff(up) > 0], x[1:][np.diff(up) < 0]
    assert np.allclose(rises[1:] - falls[:len(rises) - 1], 0.2, atol=2e-3)  # the gaps between stones
    assert len(falls) >= 4 and np.allclose(falls - rises[:len(falls)], 0.5, atol=2e-3)  # the stones


def test_wave_amplitude_and_discrete_obstacle_heights():
    world = one_tile("wave", wave_amplitude_m=0.1)
    assert world.height_at(random_points(4000)).max() == pytest.approx(0.1, abs=0.005)
    world = one_tile("discrete_obstacles", obstacle_height_m=0.08)
    tops = [b.centre[2] + b.half_extents[2] for b in world.boxes[2:]]  # after the floor and the ground
    assert len(tops) == 40 and 0.04 <= min(tops) and max(tops) <= 0.08


def test_difficulty_sets_parameters_between_easy_and_hard_and_explicit_values_win():
    assert tile_config("pyramid_stairs").resolved()["stair_height"] == pytest.approx(0.085)  # difficulty 0.5
    assert tile_config("pyramid_stairs", {"difficulty": 1.0}).resolved()["stair_height"] == pytest.approx(0.15)
    assert tile_config("gap", {"difficulty": 0.0}).resolved()["gap_width"] == pytest.approx(0.05)
    assert tile_config("rough", {"difficulty": 1.0, "height_range_m": 0.03}).resolved()["height_range_m"] == 0.03
    stones = tile_config("stepping_stones", {"difficulty": 1.0}).resolved()
    assert stones["stone_size_m"] < tile_config("stepping_stones", {"difficulty": 0.0}).resolved()["stone_size_m"]


@pytest.mark.parametrize("make, message", [
    (lambda: terrain_config("lava"), "unknown terrain 'lava'"),
    (lambda: terrain_config("grid", {"kinds": ["rough", "lava"]}), "unknown terrain kind 'lava'"),
    (lambda: terrain_config("grid", {"proportions": [0] * len(DEFAULT_GRID_KINDS)}), "positive sum"),
    (lambda: terrain_config("grid", {"kinds": ["rough"], "proportions": [1, 2]}), "one per kind"),
    (lambda: terrain_config("grid", {"rows": 40, "columns": 30}), "too large"),
    (lambda: terrain_config("grid", {"tile_size_m": -8}), "tile_size_m"),
    (lambda: terrain_config("rough", {"height_range_m": -0.1}), "outside the buildable range"),
    (lambda: terrain_config("rough", {"heigth_range_m": 0.1}), "unknown options"),
    (lambda: terrain_config("pyramid_stairs", {"difficulty": 1.5}), "difficulty must lie in"),
    (lambda: terrain_config("gap", {"gap_width": 1.2, "tile_size_m": 4}), "tiles of at least"),
    (lambda: terrain_config("wave", {"tiles_per_side": 4}), "odd"),
])
def test_impossible_worlds_are_refused_with_one_line(make, message):
    with pytest.raises(ValueError, match=message) as err:
        make()
    assert "\n" not in str(err.value)


def test_grid_rows_are_difficulty_and_columns_are_kinds():
    config = terrain_config("grid", {"kinds": ["flat", "pyramid_stairs", "gap"], "proportions": [1, 2, 1],
                                     "columns": 4, "rows": 5})
    assert config.column_kinds() == ("flat", "pyramid_stairs", "pyramid_stairs", "gap")
    instance = config.sample(None)
    world = instance.world(np.random.default_rng(0))
    for row in range(5):
        centre, ground = instance.spawn(row, 1)
        assert instance.tile_at(centre) == (row, 1) and instance.section_at_xy(centre) == "pyramid_stairs"
        stairs = instance.tile_builder(row, 1).resolved()["stair_height"]
        assert stairs == pytest.approx(0.02 + 0.13 * row / 4)
        assert ground == pytest.approx(world.height_at(centre[None])[0])
    # the easiest row's gap is the narrowest
    gaps = [instance.tile_builder(r, 3).resolved()["gap_width"] for r in range(5)]
    assert gaps == sorted(gaps) and gaps[0] == pytest.approx(0.05)


def test_fill_reaches_a_20_s_walk_at_1_5_m_s_in_every_direction():
    instance = terrain_config("rough").sample(None)
    world = instance.world(np.random.default_rng(0))
    x0, x1, y0, y1 = world.extent()
    assert min(-x0, x1, -y0, y1) > 30.0
    assert instance.spawn(*instance.start_tile())[0] == pytest.approx([0.0, 0.0])


def test_grid_curriculum_rule():
    config = terrain_config("grid", {"rows": 4})  # 8 m tiles
    rng = np.random.default_rng(0)
    assert next_row(1, 4.5, 6.0, False, config, rng) == 2  # more than half a tile
    assert next_row(1, 2.0, 6.0, False, config, rng) == 0  # less than half the commanded displacement
    assert next_row(1, 3.5, 6.0, False, config, rng) == 1
    assert next_row(0, 0.0, 6.0, False, config, rng) == 0
    assert next_row(1, 2.5, 3.0, False, config, rng) == 2  # a turn's short displacement, tracked
    assert next_row(1, 1.5, 1.8, False, config, rng) == 1  # tracked, but under a quarter tile
    assert next_row(2, 4.5, 6.0, True, config, rng) == 1  # a fall demotes
    assert 0 <= next_row(3, 5.0, 6.0, False, config, rng) < 4  # past the top: a random row


def test_edges_along_a_heading_match_the_course_distances():
    """The 2-D edge distances along a heading reduce to the course's 1-D ones along +x."""
    segments = np.array([[[1.0, -2.0], [1.0, 2.0]], [[1.6, -2.0], [1.6, 2.0]]])
    feet = np.array([[0.3, 0.1], [1.2, -0.4], [2.0, 0.0], [-1.0, 1.0]])
    out = edges_along(feet, 0.0, segments, 1.0)
    assert out[:4] == pytest.approx([0.7, 0.4, 1.0, 1.0])
    assert out[4:] == pytest.approx([1.0, 0.2, 0.4, 1.0])
    t = segment_crossings(np.zeros((1, 2)), np.array([np.cos(0.3), np.sin(0.3)]), segments)
    assert t[0] == pytest.approx([1.0 / np.cos(0.3), 1.6 / np.cos(0.3)])


def test_foothold_keep_outs_on_tiles_cover_gaps_and_edges_along_any_heading():
    """On a gap tile, along a heading from the platform, the keep-out covers the whole pit (where
    ray casts find the floor) widened by the margin; along a diagonal the ring is crossed at
    the diagonal's distances. An env with foothold adaptation runs on the tile world."""
    instance = TileTerrainConfig(name="gap", kind_options={"gap": {"gap_width": 0.3, "platform_m": 2.0}},
                                 tiles_per_side=1, border_m=0.0).sample(None)
    world = instance.world(np.random.default_rng(0))
    keep = instance.keep_out_along(world, np.array([0.2, 0.1]), 0.0, 0.05, reach_m=2.0)
    assert keep.shape == (1, 2) and keep[0] == pytest.approx([0.75, 1.15])  # rims at x = 1.0, 1.3 seen from 0.2
    s = np.linspace(-0.2, 1.9, 400)
    pit = world.height_at(np.column_stack([0.2 + s, np.full_like(s, 0.1)])) < -0.5
    assert np.all((s[pit] > keep[0, 0]) & (s[pit] < keep[0, 1]))
    diagonal = instance.keep_out_along(world, np.zeros(2), np.pi / 4, 0.0, reach_m=2.0)
    assert diagonal.shape == (1, 2) and diagonal[0] == pytest.approx([np.sqrt(2), 1.3 * np.sqrt(2)])
    from env.quadruped_gym_env import QuadrupedGymEnv

    env = QuadrupedGymEnv(motor_control_mode="CPG", terrain="gap", action_options={"foothold_margin_m": 0.04})
    try:
        env.reset(seed=0)
        for _ in range(30):
            env.step(np.zeros(env.action_space.shape))
        assert "footholds" in env.action_term_names
    finally:
        env.close()


def _readings_at(envs, places, read) -> list[tuple]:
    """Per place ((x, y), yaw): every env's ``read(env)`` with its trunk put 0.3 m above the
    ground there, turned to ``yaw`` (each env reset with seed 5 first)."""
    for e in envs:
        e.reset(seed=5)
    out = []
    for (x, y), yaw in places:
        readings = []
        for e in envs:
            ground = e.terrain.world.height_at(np.array([[x, y]]))[0]
            e.robot.reset(base_position=np.array([x, y, max(ground, 0.0) + 0.3]),
                          base_orientation=np.array([0.0, 0.0, np.sin(yaw / 2), np.cos(yaw / 2)]))
            e.sync_state()
            readings.append(read(e))
        out.append(tuple(readings))
    return out


@pytest.mark.parametrize("simulator", ["pybullet", "mujoco"])
@pytest.mark.parametrize("terrain", ["mixed", "pyramid_stairs", "rough"])
def test_the_heightmap_from_the_world_description_matches_the_engines_rays(terrain, simulator):
    """``heightmap_source: world`` and the engine's own rays give the same heightmap within 5 mm
    at most points (a sample that straddles an edge may see either side), with the trunk put at
    30 places over the obstacles, turned every way."""
    from env.quadruped_gym_env import QuadrupedGymEnv

    options = {} if terrain == "mixed" else {"tiles_per_side": 3}
    envs = [QuadrupedGymEnv(motor_control_mode="CPG", terrain=terrain, observation="heightmap", simulator=simulator,
                            terrain_options=options, observation_options={"heightmap_source": source})
            for source in ("rays", "world")]
    try:
        rng = np.random.default_rng(0)
        places = [((rng.uniform(1.5, 12.0), rng.uniform(-1.0, 1.0)) if terrain == "mixed" else rng.uniform(-3.5, 3.5, 2),
                   rng.uniform(-np.pi, np.pi)) for _ in range(30)]
        maps = _readings_at(envs, places, lambda e: e.heightmap())
        close = [np.abs(rays - world) < 0.005 for rays, world in maps]
        assert np.mean(close) > 0.95 and max(np.ptp(rays) for rays, _ in maps) > 0.03
    finally:
        for e in envs:
            e.close()


@pytest.mark.parametrize("simulator", ["pybullet", "mujoco"])
def test_the_height_samples_around_the_feet_are_the_ground_under_them_relative_to_each_foot(simulator):
    """``foot_heights_rings_m``: standing on flat ground, every sample is minus the foot's height
    above the ground where the engine puts it (−0.02 m, the foot sphere's radius, within 5 mm);
    on pyramid stairs the world description's samples match the engine's rays within 5 mm at most
    points with the robot put at 20 places, turned every way, and show the steps."""
    from env.quadruped_gym_env import QuadrupedGymEnv

    rings = {"foot_heights_rings_m": [0.08, 0.16], "foot_heights_ring_points": 8}
    flat = QuadrupedGymEnv(motor_control_mode="CPG", simulator=simulator, observation_options=rings)
    try:
        obs, _ = flat.reset(seed=0)
        for _ in range(50):
            obs, *_ = flat.step(np.zeros(flat.action_space.shape))
        standing = flat.foot_heights().reshape(4, 17)
        contact = flat.state.foot_contact > 0.5
        assert contact.sum() >= 2
        np.testing.assert_allclose(standing[contact], -0.02, atol=0.005)
        assert obs[flat.observation_layout["foot_heights"]].shape == (68,)
    finally:
        flat.close()
    envs = [QuadrupedGymEnv(motor_control_mode="CPG", terrain="pyramid_stairs", simulator=simulator,
                            terrain_options={"tiles_per_side": 3, "stair_height": 0.1},
                            observation_options={**rings, "heightmap_source": source}) for source in ("rays", "world")]
    try:
        rng = np.random.default_rng(0)
        places = [(rng.uniform(-3.5, 3.5, 2), rng.uniform(-np.pi, np.pi)) for _ in range(20)]
        samples = _readings_at(envs, places, lambda e: e.foot_heights())
        close = [np.abs(rays - world) < 0.005 for rays, world in samples]
        assert np.mean(close) > 0.95 and max(np.ptp(rays.reshape(4, 17), axis=1).max() for rays, _ in samples) > 0.09
    finally:
        for e in envs:
            e.close()
    with pytest.raises(ValueError, match="foot_heights_rings_m"):
        QuadrupedGymEnv(observation_options={"foot_heights_rings_m": [0.8]})
    with pytest.raises(ValueError, match="foot_heights_ring_points"):
        QuadrupedGymEnv(observation_options={"foot_heights_rings_m": [0.1], "foot_heights_ring_points": 0})


def test_a_steps_ground_queries_read_at_once_are_each_consumers_own():
    """On a grid, the level pitch's probes, the heightmap and the feet's samples are read from the
    world description in one query a step: each equals its own query of the same points, step
    after step, and a robot moved by hand is seen where it now stands."""
    from env.quadruped_gym_env import QuadrupedGymEnv

    env = QuadrupedGymEnv(motor_control_mode="CPG", terrain="grid", observation="heightmap",
                          terrain_options={"rows": 2, "kinds": ["pyramid_stairs", "rough", "stepping_stones"]},
                          observation_options={"heightmap_source": "world", "foot_heights_rings_m": [0.06, 0.12]})
    try:
        env.reset(seed=4)
        world, instance, rng = env.terrain.world, env.terrain.instance, np.random.default_rng(0)

        def own_queries():
            s = env.state
            clip = env.config.observation.heightmap_clip_m
            heightmap = np.clip(world.height_at(env._heightmap_points()) - s.base_position[2], -clip, clip)
            feet = env.feet_world()
            relative = world.height_at(env._foot_points()).reshape(4, -1) - feet[:, 2:3]
            pitch = instance.level_pitch_rad(s.base_position, s.base_rpy[2], world)
            return heightmap, np.clip(relative, -clip, clip).reshape(-1), pitch

        for _ in range(40):
            env.step(rng.uniform(-0.5, 0.5, env.action_space.shape))
            heightmap, feet, pitch = own_queries()
            assert env._level_pitch(env.state) == pitch
            np.testing.assert_array_equal(env.heightmap(), heightmap)
            np.testing.assert_array_equal(env.foot_heights(), feet)
        before = env.heightmap()
        env.robot.reset(base_position=env.state.base_position + np.array([1.3, -0.7, 0.2]))
        env.sync_state()
        moved, _, _ = own_queries()
        np.testing.assert_array_equal(env.heightmap(), moved)
        assert not np.array_equal(moved, before)
    finally:
        env.close()


def test_the_grid_curriculum_moves_rows_by_the_distance_walked_and_monitors_log_them(tmp_path):
    """An env on a 4-row grid: a robot that stands still while commanded 1 m/s is demoted, one
    put 5 m from its spawn (more than half a tile) is promoted; the training's Monitor CSV logs the
    row of every episode."""
    from env.quadruped_gym_env import QuadrupedGymEnv
    from utils.config import make_env_fn

    env = QuadrupedGymEnv(motor_control_mode="CPG", task="velocity", terrain="grid",
                          task_options={"command_m_s": 1.0}, terrain_options={"rows": 4, "start_row_max": 2})
    try:
        env.reset(seed=0)
        env.set_terrain_level(2)
        env.reset()
        assert env.spawn_tile[0] == 2
        for _ in range(100):
            env.step(-np.ones(env.action_space.shape))  # the smallest amplitudes: it stays put
        env.reset()
        assert env.terrain_level == 1 and env.spawn_tile[0] == 1
        start = env.state.base_position.copy()
        env.step(np.zeros(env.action_space.shape))
        env.robot.reset(base_position=start + np.array([5.0, 0.0, 0.0]))
        env.sync_state()
        env.reset()
        assert env.terrain_level == 2
        with pytest.raises(ValueError, match="rows are 0"):
            env.set_terrain_level(7)
    finally:
        env.close()
    config = {"env": {"motor_control_mode": "CPG", "task": "velocity", "terrain": "grid",
                      "terrain_options": {"rows": 2}, "max_episode_steps": 20}}
    monitored = make_env_fn(config, 0, 0, tmp_path)()
    for _ in range(25):
        *_, terminated, truncated, info = monitored.step(np.zeros(monitored.action_space.shape))
        if terminated or truncated:
            assert info["terrain_level"] in (0, 1)
            monitored.reset()
    monitored.close()
    header = (tmp_path / "env0.monitor.csv").read_text().splitlines()[1]
    assert "terrain_level" in header


def test_rows_per_kind_move_only_the_row_of_the_kind_just_walked_on():
    """A 2-kind grid with a row per kind: an episode that walked 5 m (more than half a tile)
    promotes its own kind's row only, and each episode starts on its column's kind's row."""
    from env.quadruped_gym_env import QuadrupedGymEnv

    env = QuadrupedGymEnv(motor_control_mode="CPG", task="velocity", terrain="grid",
                          task_options={"command_m_s": 1.0},
                          terrain_options={"rows": 6, "kinds": ["flat", "rough"], "rows_per_kind": True})
    try:
        env.reset(seed=3)
        env.set_terrain_level(1)
        kinds = env.config.terrain.column_kinds()
        for _ in range(12):
            env.reset()
            before, walked_kind = env.kind_rows, kinds[env.spawn_tile[1]]
            assert env.spawn_tile[0] == env.terrain_level == before[walked_kind]
            start = env.state.base_position.copy()
            env.step(np.zeros(env.action_space.shape))
            env.robot.reset(base_position=start + np.array([5.0, 0.0, 0.0]))
            env.sync_state()
            env.reset()
            after = env.kind_rows
            other = next(k for k in before if k != walked_kind)
            assert after[other] == before[other]
            assert after[walked_kind] == before[walked_kind] + 1 or before[walked_kind] == 5
            assert env.spawn_tile[0] == after[kinds[env.spawn_tile[1]]]
        assert max(env.kind_rows.values()) >= 4
    finally:
        env.close()
    with pytest.raises(ValueError, match="rows_per_kind"):
        terrain_config("grid", {"rows_per_kind": True, "curriculum": False})


def test_a_resumed_grid_training_starts_each_env_on_the_row_it_ended_on(tmp_path):
    """``run_sb3.py --resume`` on a grid: every env's first episode of the new start is on the row
    its last logged episode was on (the rows come back from the Monitor CSVs)."""
    import csv

    import yaml

    import run_sb3

    cfg = tmp_path / "grid.yaml"
    cfg.write_text(yaml.safe_dump({
        "env": {"motor_control_mode": "CPG", "task": "velocity", "terrain": "grid", "max_episode_steps": 20,
                "terrain_options": {"rows": 8, "kinds": ["flat", "rough"], "start_row_max": 7}},
        "training": {"n_envs": 2, "checkpoint_freq": 128, "eval_freq": 10_000, "eval_episodes": 1},
        "hyperparams": {"n_steps": 64, "batch_size": 64, "n_epochs": 1, "policy_kwargs": {"net_arch": [16]}}}))
    run = tmp_path / "run"
    assert run_sb3.main(["--config", str(cfg), "--timesteps", "256", "--out", str(run), "--seed", "3",
                         "--no-progress"]) == 0
    assert run_sb3.main(["--resume", str(run), "--timesteps", "128", "--no-progress"]) == 0

    def rows(path):
        with open(path) as f:
            next(f)
            return [int(float(r["terrain_level"])) for r in csv.DictReader(f)]

    for i in range(2):
        before, after = rows(run / "monitor" / f"start0-env{i}.monitor.csv"), rows(run / "monitor" / f"start1-env{i}.monitor.csv")
        assert before and after and after[0] == before[-1]


def test_rows_per_kind_are_logged_and_a_resumed_training_starts_every_kind_where_it_was(tmp_path):
    """A training on a grid with a row per kind writes every env's rows to ``grid_rows.yaml`` and
    each kind's mean row to ``training_log.yaml``; the envs of a resumed start hold those rows
    before their first step; rows naming other kinds or rows off the grid are refused."""
    import yaml

    import run_sb3
    from training.run_config import TrainingConfig
    from training.trainer import _training_envs
    from utils.config import load_yaml, make_env_fn

    cfg = tmp_path / "grid.yaml"
    cfg.write_text(yaml.safe_dump({
        "env": {"motor_control_mode": "CPG", "task": "velocity", "terrain": "grid", "max_episode_steps": 20,
                "terrain_options": {"rows": 8, "kinds": ["flat", "rough"], "start_row_max": 7,
                                    "rows_per_kind": True}},
        "training": {"n_envs": 2, "checkpoint_freq": 128, "eval_freq": 10_000, "eval_episodes": 1},
        "hyperparams": {"n_steps": 64, "batch_size": 64, "n_epochs": 1, "policy_kwargs": {"net_arch": [16]}}}))
    run = tmp_path / "run"
    assert run_sb3.main(["--config", str(cfg), "--timesteps", "256", "--out", str(run), "--seed", "3",
                         "--no-progress"]) == 0
    saved = yaml.safe_load((run / "grid_rows.yaml").read_text())["kind_rows"]
    assert len(saved) == 2 and all(sorted(r) == ["flat", "rough"] for r in saved)
    means = yaml.safe_load((run / "training_log.yaml").read_text())[-1]["grid_kind_row_means"]
    assert set(means) == {"flat", "rough"}
    config = load_yaml(run / "config.yaml")
    venv = _training_envs(config, TrainingConfig.from_dict(config["training"]), run, True, 1, None)
    try:
        assert venv.get_attr("kind_rows") == saved
    finally:
        venv.close()
    env = make_env_fn(config, 0, 0, None)()
    try:
        with pytest.raises(ValueError, match="must name the grid's kinds"):
            env.unwrapped.set_kind_rows({"flat": 1})
        with pytest.raises(ValueError, match="rows are 0"):
            env.unwrapped.set_kind_rows({"flat": 1, "rough": 9})
    finally:
        env.close()
    assert run_sb3.main(["--resume", str(run), "--timesteps", "128", "--no-progress"]) == 0


def test_a_fine_tuning_with_carry_grid_rows_starts_where_its_source_ended(tmp_path):
    """``training.carry_grid_rows``: a new run started from a grid run (more envs, one more kind,
    fewer rows) holds the source's rows per kind before its first step, cycled over its envs,
    clipped to its grid, a new kind on row 0; without the option it starts in the lower half;
    without a source or its rows it is refused before anything is written."""
    import yaml

    import run_sb3
    from training.run_config import TrainingConfig
    from training.trainer import _training_envs, carried_grid_rows

    source = tmp_path / "source"
    source.mkdir()
    saved = [{"flat": 7, "rough": 2}, {"flat": 5, "rough": 0}]
    (source / "grid_rows.yaml").write_text(yaml.safe_dump({"steps": 100, "kind_rows": saved}))
    env = {"motor_control_mode": "CPG", "task": "velocity", "terrain": "grid", "max_episode_steps": 20,
           "terrain_options": {"rows": 6, "kinds": ["flat", "rough", "wave"], "rows_per_kind": True,
                               "start_row_max": 0}}
    training = {"n_envs": 3, "carry_grid_rows": True, "init_from": {"run": str(source), "total_steps": 100}}
    config = {"env": env, "training": training}
    t = TrainingConfig.from_dict(training)
    expected = [{"flat": 5, "rough": 2, "wave": 0}, {"flat": 5, "rough": 0, "wave": 0}, {"flat": 5, "rough": 2, "wave": 0}]
    assert carried_grid_rows(config, t, 3) == expected
    venv = _training_envs(config, t, tmp_path / "run", False, 0, None, carried_grid_rows(config, t, 3))
    try:
        assert venv.get_attr("kind_rows") == expected
    finally:
        venv.close()
    fresh = _training_envs(config, TrainingConfig.from_dict({"n_envs": 3}), tmp_path / "fresh", False, 0, None)
    try:  # start_row_max 0: without the option every kind starts on row 0
        assert all(set(rows.values()) == {0} for rows in fresh.get_attr("kind_rows"))
    finally:
        fresh.close()
    (source / "grid_rows.yaml").unlink()
    with pytest.raises(ValueError, match="does not exist"):
        carried_grid_rows(config, t, 3)
    with pytest.raises(ValueError, match="--init-from"):
        carried_grid_rows(config, TrainingConfig.from_dict({"carry_grid_rows": True}), 3)
    with pytest.raises(ValueError, match="true or false"):
        TrainingConfig.from_dict({"carry_grid_rows": "yes"})
    cfg = tmp_path / "carry.yaml"
    cfg.write_text(yaml.safe_dump({"env": env, "training": {"n_envs": 1, "carry_grid_rows": True}}))
    with pytest.raises(SystemExit) as refused:
        run_sb3.main(["--config", str(cfg), "--timesteps", "64", "--out", str(tmp_path / "refused"), "--no-progress"])
    assert refused.value.code == 2
    assert not (tmp_path / "refused" / "config.yaml").exists()


def test_env_groups_train_a_share_of_the_envs_on_a_course_beside_the_grid(tmp_path):
    """``training.env_groups``: the last envs of a run step a course with the heading command while
    the first keep the grid and the rows carried from the source run; the grid's row log reads the
    grid's envs only, a group's own curriculum logs and resumes its envs' section levels, and a
    training with a group runs and resumes; a group that would leave no
    env to the run's own settings, that is not {envs, env}, or that observes other inputs is refused
    with one line."""
    import yaml

    import run_sb3
    from training.callbacks import load_kind_rows
    from training.run_config import TrainingConfig, check_one_curriculum
    from training.trainer import _run_curriculum, _training_envs, carried_grid_rows
    from utils.config import load_yaml

    source = tmp_path / "source"
    source.mkdir()
    (source / "grid_rows.yaml").write_text(yaml.safe_dump({"steps": 1, "kind_rows": [{"flat": 3, "rough": 1}]}))
    env = {"motor_control_mode": "CPG", "task": "velocity", "terrain": "grid", "max_episode_steps": 20,
           "task_options": {"command_vx_m_s": [-0.5, 1.0], "command_vy_m_s": [-0.3, 0.3],
                            "command_yaw_rad_s": [-1.0, 1.0]},
           "terrain_options": {"rows": 4, "kinds": ["flat", "rough"], "rows_per_kind": True, "start_row_max": 0}}
    course = {"terrain": "stairs", "terrain_options": {"num_stairs": 2, "stair_height": 0.05},
              "task_options": {"command_vx_m_s": [0.5, 1.0], "command_vy_m_s": 0.0, "command_heading_rad": 0.0}}
    training = {"n_envs": 3, "env_groups": [{"envs": 1, "env": course}], "carry_grid_rows": True,
                "init_from": {"run": str(source), "total_steps": 1}}
    config = {"env": env, "training": training}
    t = TrainingConfig.from_dict(training)
    assert t.own_envs == 2
    venv = _training_envs(config, t, tmp_path / "run", False, 0, None, carried_grid_rows(config, t, t.own_envs))
    try:
        built = venv.env_method("get_wrapper_attr", "config")
        assert [c.terrain.name for c in built] == ["grid", "grid", "stairs"]
        assert built[2].task.heading_mode and built[2].task.command_vy_m_s == 0.0
        assert tuple(built[0].task.command_vy_m_s) == (-0.3, 0.3)
        assert venv.get_attr("kind_rows", [0, 1]) == [{"flat": 3, "rough": 1}] * 2
        assert venv.get_attr("kind_rows", [2]) == [{}]
    finally:
        venv.close()
    for bad, match in (([{"envs": 3, "env": course}], "at least one"), ([{"envs": 1}], "envs .a count., env"),
                       ([{"envs": 0, "env": course}], "integer >= 1"), ({"envs": 1}, "must be a list"),
                       ([{"envs": 1, "env": {"max_episode_steps": 5}}], "max_episode_steps")):
        with pytest.raises(ValueError, match=match):
            TrainingConfig.from_dict({"n_envs": 3, "env_groups": bad})
    other = {"n_envs": 2, "env_groups": [{"envs": 1, "env": {"observation": "heightmap"}}]}
    with pytest.raises(ValueError, match="observation_space"):
        _training_envs({"env": env, "training": other}, TrainingConfig.from_dict(other), tmp_path / "other", False, 0,
                       None)
    sections = {"parameter": "difficulty", "per_section": True, "num_levels": 4, "start_level_max": 3,
                "ranges": {"gap_width": [0.05, 0.3], "stair_height": [0.02, 0.15]}}
    mixed = {"terrain": "mixed", "terrain_options": {"sections": ["gaps", "stairs"]},
             "task_options": course["task_options"]}
    with pytest.raises(ValueError, match="at most one curriculum"):
        check_one_curriculum({"env": env, "curriculum": sections}, TrainingConfig.from_dict(
            {"n_envs": 2, "env_groups": [{"envs": 1, "env": mixed, "curriculum": sections}]}))
    with pytest.raises(ValueError, match="curriculum"):
        TrainingConfig.from_dict({"n_envs": 2, "env_groups": [{"envs": 1, "env": mixed, "curriculum": {"x": 1}}]})
    cfg = tmp_path / "groups.yaml"
    cfg.write_text(yaml.safe_dump({
        "env": env, "training": {"n_envs": 2, "checkpoint_freq": 128, "eval_freq": 10_000, "eval_episodes": 1,
                                 "env_groups": [{"envs": 1, "env": mixed, "curriculum": sections}]},
        "hyperparams": {"n_steps": 64, "batch_size": 64, "n_epochs": 1, "policy_kwargs": {"net_arch": [16]}}}))
    run = tmp_path / "run2"
    assert run_sb3.main(["--config", str(cfg), "--timesteps", "128", "--out", str(run), "--seed", "3",
                         "--no-progress"]) == 0
    assert len(load_kind_rows(run / "grid_rows.yaml", 1)) == 1
    assert len(yaml.safe_load((run / "grid_rows.yaml").read_text())["kind_rows"]) == 1
    levels = yaml.safe_load((run / "curriculum.yaml").read_text())
    assert len(levels["levels"]) == 1 and sorted(levels["section_levels"][0]) == ["gaps", "stairs"]
    config = load_yaml(run / "config.yaml")
    venv = _training_envs(config, TrainingConfig.from_dict(config["training"]), run, True, 1,
                          _run_curriculum(config, TrainingConfig.from_dict(config["training"])))
    try:  # a resumed start: the course env on its saved section levels, the grid env on its rows
        assert venv.get_attr("section_levels", [1]) == levels["section_levels"]
        assert venv.get_attr("kind_rows", [0]) == yaml.safe_load((run / "grid_rows.yaml").read_text())["kind_rows"]
    finally:
        venv.close()
    assert run_sb3.main(["--resume", str(run), "--timesteps", "64", "--no-progress"]) == 0


def test_the_landing_heights_are_the_ground_where_each_foot_then_lands():
    """``landing_heights``: the models/a1 recipe's last stage walking 6 cm pyramid stairs at 0.6 m/s
    (zero action: its steering prior's trot), two episodes. Two control steps before each swing's
    planned touchdown (θ = π) the group's centre sample, plus the foot's height, is the ground the
    engine then puts the foot on (its sphere's bottom at its first contact) within 2 cm at 90 % of
    the touchdowns, the touchdown point within 6 cm of the prediction's at the median; that holds
    where the foot steps onto another level than the one under it when predicted. The group's
    rings are refused without it, and the group outside CPG mode."""
    from env.a1 import FOOT_RADIUS_M
    from env.quadruped_gym_env import QuadrupedGymEnv
    from training.recipes import load_recipe, stage_config_of
    from utils.config import make_env_fn

    last = load_recipe(Path(__file__).resolve().parent.parent / "recipes" / "a1.yaml").stages[-1].name
    config = stage_config_of(f"recipes/a1.yaml:{last}")
    env_config = config["env"]
    env_config.update(terrain="pyramid_stairs", terrain_options={"tiles_per_side": 1, "stair_height": 0.06},
                      randomization={"enabled": False})
    env_config["task_options"].update(command_vx_m_s=0.6, command_vy_m_s=0.0, command_yaw_rad_s=0.0)
    env_config["observation_options"].update(landing_heights=True, landing_heights_rings_m=[0.05], noise_std=0.0)
    env = make_env_fn(config, 0, 0, None)()
    base = env.unwrapped
    z_errors, xy_errors, level_changes = [], [], []
    try:
        for seed in (0, 1):
            obs, _ = env.reset(seed=seed)
            assert obs[base.observation_layout["landing_heights"]].shape == (4 * 9,)
            log = {key: [] for key in ("ground", "under", "contact", "feet", "touchdown", "theta")}
            for _ in range(400):
                env.step(np.zeros(env.action_space.shape))
                feet = base.feet_world()
                log["ground"].append(base.landing_heights().reshape(4, 9)[:, 0] + feet[:, 2])
                log["under"].append(base.terrain.world.height_at(feet[:, :2]))
                log["contact"].append(base.state.foot_contact > 0.5)
                log["feet"].append(feet.copy())
                log["touchdown"].append(base.predicted_touchdown_xy())
                log["theta"].append(np.mod(base.action_mapper.planner.network.theta, 2 * np.pi))
            ground, under, contact, feet, touchdown, theta = (np.array(log[k]) for k in log)
            for t in range(3, len(theta) - 10):
                for leg in np.flatnonzero((theta[t - 1] < np.pi) & (theta[t] >= np.pi)):
                    hits = np.flatnonzero(contact[t - 2:t + 10, leg])
                    if not len(hits):
                        continue
                    land = t - 2 + hits[0]
                    landed = feet[land, leg, 2] - FOOT_RADIUS_M
                    z_errors.append(abs(ground[t - 2, leg] - landed))
                    xy_errors.append(np.linalg.norm(feet[land, leg, :2] - touchdown[t - 2, leg]))
                    if abs(under[t - 2, leg] - landed) > 0.04:
                        level_changes.append(z_errors[-1])
    finally:
        env.close()
    assert len(z_errors) > 60 and len(level_changes) >= 3, (len(z_errors), len(level_changes))
    assert np.mean(np.array(z_errors) < 0.02) > 0.9, np.round(z_errors, 3)
    assert np.median(xy_errors) < 0.06, np.round(xy_errors, 3)
    assert max(level_changes) < 0.02, np.round(level_changes, 3)
    with pytest.raises(ValueError, match="landing_heights_rings_m needs"):
        QuadrupedGymEnv(motor_control_mode="CPG", observation_options={"landing_heights_rings_m": [0.05]})
    with pytest.raises(ValueError, match="needs motor_control_mode CPG"):
        QuadrupedGymEnv(motor_control_mode="PD", observation_options={"landing_heights": True})
