"""Built terrain geometry measured with PyBullet ray casts, and impossible parameters."""

import numpy as np
import pybullet as pb
import pytest

from env.pybullet_physics import build_terrain
from env.terrain import TerrainConfig


@pytest.fixture
def client():
    cid = pb.connect(pb.DIRECT)
    yield cid
    pb.disconnect(cid)


def heights_along_x(client, xs, y=0.0):
    hits = pb.rayTestBatch([[x, y, 3.0] for x in xs], [[x, y, -3.0] for x in xs], physicsClientId=client)
    return np.array([h[3][2] if h[0] >= 0 else np.nan for h in hits])


def build(client, seed, **options):
    config = TerrainConfig(**options)
    rng = np.random.default_rng(seed)
    inst = config.sample(rng)
    build_terrain(client, inst, rng)
    return inst



@pytest.mark.parametrize("seed", range(3))
def test_gap_widths(client, seed):
    rng = np.random.default_rng(100 + seed)
    width, spacing, n = rng.uniform(0.05, 0.4), rng.uniform(0.3, 1.0), int(rng.integers(1, 5))
    inst = build(client, seed, name="gaps", gap_width=width, gap_spacing=spacing, num_gaps=n)
    xs = np.arange(0.0, inst.finish_x + 1.0, 0.001)
    z = heights_along_x(client, xs)
    in_gap = z < -0.5
    edges = np.flatnonzero(np.diff(in_gap.astype(int)))
    assert len(edges) == 2 * n
    widths = (edges[1::2] - edges[::2]) * 0.001
    np.testing.assert_allclose(widths, width, atol=0.01)
    platforms = (edges[2::2] - edges[1:-1:2]) * 0.001
    np.testing.assert_allclose(platforms, spacing, atol=0.01)
    assert xs[edges[0]] == pytest.approx(inst.start_length_m, abs=0.01)
    np.testing.assert_allclose(z[~in_gap], 0.0, atol=1e-6)


@pytest.mark.parametrize("seed", range(3))
def test_stair_heights_and_depths(client, seed):
    rng = np.random.default_rng(200 + seed)
    height, depth, n = rng.uniform(0.02, 0.15), rng.uniform(0.2, 0.5), int(rng.integers(2, 6))
    inst = build(client, seed, name="stairs", stair_height=height, stair_depth=depth, num_stairs=n)
    xs = np.arange(0.0, inst.finish_x + 1.0, 0.002)
    z = heights_along_x(client, xs)
    levels = np.round(z / 1e-4) * 1e-4
    steps = np.diff(levels)
    risers = steps[np.abs(steps) > 1e-3]
    assert len(risers) == 2 * n
    np.testing.assert_allclose(np.abs(risers), height, atol=0.01)
    assert np.all(risers[:n] > 0) and np.all(risers[n:] < 0)
    assert z.max() == pytest.approx(n * height, abs=0.01)
    riser_x = xs[1:][np.abs(steps) > 1e-3]
    np.testing.assert_allclose(np.diff(riser_x[:n]), depth, atol=0.01)


@pytest.mark.parametrize("slope", [5.0, 12.5, 20.0, 30.0])
def test_slope_angles(client, slope):
    inst = build(client, 0, name="slopes", slope_deg=slope, ramp_length_m=1.5)
    up = np.linspace(inst.start_length_m + 0.2, inst.start_length_m + 1.3, 50)
    z = heights_along_x(client, up)
    measured = np.degrees(np.arctan(np.polyfit(up, z, 1)[0]))
    assert measured == pytest.approx(slope, abs=0.5)
    down = np.linspace(inst.start_length_m + 2.7, inst.start_length_m + 3.8, 50)
    measured_down = np.degrees(np.arctan(-np.polyfit(down, heights_along_x(client, down), 1)[0]))
    assert measured_down == pytest.approx(slope, abs=0.5)
    top = heights_along_x(client, [inst.start_length_m + 2.0])[0]
    assert top == pytest.approx(1.5 * np.tan(np.radians(slope)), abs=0.01)


def test_random_boxes_are_rough_but_bounded(client):
    inst = build(client, 1, name="random", box_height_max_m=0.05)
    xs = np.arange(inst.start_length_m, inst.finish_x, 0.01)
    z = heights_along_x(client, xs, y=0.3)
    assert z.max() <= 0.05 + 1e-6 and z.min() >= -1e-6
    assert np.std(z) > 0.005
    np.testing.assert_allclose(heights_along_x(client, np.linspace(-1, inst.start_length_m - 0.1, 20)), 0, atol=1e-9)


def test_ranges_are_sampled_per_episode():
    config = TerrainConfig(name="gaps", gap_width=(0.05, 0.3))
    rng = np.random.default_rng(0)
    widths = {config.sample(rng).gap_width for _ in range(10)}
    assert len(widths) == 10 and all(0.05 <= w <= 0.3 for w in widths)


@pytest.mark.parametrize(
    "options, message",
    [
        ({"name": "gaps", "gap_width": -0.1}, "gap_width"),
        ({"name": "slopes", "slope_deg": 90}, "slope_deg"),
        ({"name": "stairs", "stair_height": -0.05}, "stair_height"),
        ({"name": "gaps", "gap_width": 0.9, "num_gaps": 20, "gap_spacing": 5.0}, "longer|long"),
        ({"name": "gaps", "gap_width": (0.3, 0.1)}, "low > high"),
        ({"name": "lava"}, "known courses"),
        ({"name": "gaps", "gap_width": "wide"}, "number"),
    ],
)
def test_impossible_parameters(options, message):
    with pytest.raises(ValueError, match=message):
        TerrainConfig(**options)


def test_flat_ground_has_no_sides_to_walk_off(client):
    """Flat ground reaches far to both sides (a drifting policy must not fall off a 3 m strip) and
    behind the start (a planar command walks backwards); the courses keep their ``course_width_m``."""
    build_terrain(client, TerrainConfig(name="flat").sample(np.random.default_rng(0)), np.random.default_rng(0))
    for x, y in ((3.0, 0.0), (10.0, 20.0), (10.0, -20.0), (30.0, 35.0), (-8.0, 0.0), (-35.0, -30.0)):
        hit = pb.rayTest([x, y, 1.0], [x, y, -3.0], physicsClientId=client)[0]
        assert hit[0] >= 0 and abs(hit[3][2]) < 1e-6, (x, y)
    pb.resetSimulation(physicsClientId=client)
    build_terrain(client, TerrainConfig(name="gaps").sample(np.random.default_rng(0)), np.random.default_rng(0))
    hit = pb.rayTest([1.0, 2.5, 1.0], [1.0, 2.5, -3.0], physicsClientId=client)[0]
    assert hit[0] >= 0 and hit[3][2] < -0.5  # beyond the course's side: the pit floor


def _profile_expected(inst, xs):
    """The course height the instance's own description implies at each x (NaN in a gap)."""
    z = np.zeros_like(xs)
    for name, x0, x1 in inst.section_spans():
        inside = (xs >= x0) & (xs < x1)
        u = xs[inside] - x0
        if name == "gaps":
            period = inst.gap_width + inst.gap_spacing
            z[inside] = np.where((u % period) < inst.gap_width, np.nan, 0.0)
        elif name == "stairs":
            n, d, h = inst.num_stairs, inst.stair_depth, inst.stair_height
            k = np.floor(u / d)
            z[inside] = np.where(k < n, (k + 1) * h, np.where(k < n + 2, n * h, (2 * n + 1 - k) * h))
        elif name == "slopes":
            r, t = inst.ramp_length_m, np.tan(np.radians(inst.slope_deg))
            z[inside] = np.where(u < r, u * t, np.where(u < r + 1.0, r * t, (2 * r + 1.0 - u) * t))
    return z


@pytest.mark.parametrize("seed", range(4))
def test_mixed_course_sections_match_their_single_terrains(client, seed):
    """Every section of a mixed course has the height profile its fields describe (gaps, step
    risers, ramp angles), at the x its span says, with flat joins between sections."""
    inst = build(client, seed, name="mixed", gap_width=(0.1, 0.25), gap_spacing=(0.4, 0.7), num_gaps=3,
                 stair_height=(0.05, 0.12), stair_depth=(0.25, 0.35), num_stairs=3, slope_deg=(10, 25),
                 ramp_length_m=1.5, join_length_m=0.8)
    assert sorted(inst.sections) == ["gaps", "slopes", "stairs"]
    spans = inst.section_spans()
    assert spans[0][1] == pytest.approx(inst.start_length_m)
    for (_, _, end), (_, start, _) in zip(spans, spans[1:]):
        assert start - end == pytest.approx(0.8)
    assert inst.finish_x == pytest.approx(spans[-1][2])
    xs = np.arange(0.0, inst.finish_x + 1.0, 0.002)
    expected = _profile_expected(inst, xs)
    z = heights_along_x(client, xs)
    edges_x = np.concatenate([[a, b] for n, a, b in spans])
    away = np.min(np.abs(xs[:, None] - np.concatenate([edges_x, inst.edges_x()])[None, :]), axis=1) > 0.01
    gap = np.isnan(expected)
    assert np.all(z[gap & away] < -0.5)
    np.testing.assert_allclose(z[~gap & away], expected[~gap & away], atol=0.005)
    # The fall test's ground slope is the ramp's on the ramps, the flight's on the stairs, 0 between.
    name_at = [inst.section_at(x) for x in xs]
    for name, x0, x1 in spans:
        mid = (x0 + x1) / 2
        assert inst.section_at(mid) == name and name_at[np.searchsorted(xs, mid)] == name
    slopes = next(s for s in spans if s[0] == "slopes")
    assert inst.mean_slope_rad(slopes[1] + 0.5) == pytest.approx(np.radians(inst.slope_deg))
    assert inst.mean_slope_rad(spans[0][1] - 0.3) == 0.0


def test_mixed_course_edges_and_gaps_are_those_of_its_sections(client):
    inst = build(client, 3, name="mixed", sections=["stairs", "gaps"], section_order="fixed", gap_width=0.2,
                 num_gaps=2, stair_height=0.1, num_stairs=2, stair_depth=0.3)
    (_, s0, s1), (_, g0, g1) = inst.section_spans()
    assert inst.sections == ("stairs", "gaps") and s0 == pytest.approx(inst.start_length_m)
    np.testing.assert_allclose(inst.gaps_x(), [[g0, g0 + 0.2], [g0 + 0.8, g0 + 1.0]])
    stair_edges = s0 + np.array([0.0, 0.3, 1.2, 1.5])
    np.testing.assert_allclose(inst.edges_x(), np.sort(np.concatenate([stair_edges, inst.gaps_x().ravel()])))
    # Measured: the risers and rims are where edges_x says.
    xs = np.arange(s0 - 0.2, g1 + 0.2, 0.001)
    z = heights_along_x(client, xs)
    jumps = xs[1:][np.abs(np.diff(np.nan_to_num(z, nan=-1.0))) > 0.02]
    np.testing.assert_allclose(jumps, inst.edges_x(), atol=0.002)
    assert inst.section_at(0.0) == "stairs" and inst.section_at(g0 - 0.1) == "gaps"
    assert inst.section_at(inst.finish_x + 5) == "gaps"
    keep_out = inst.keep_out_x(0.05)
    assert any(a <= s0 <= b for a, b in keep_out) and any(a <= g0 + 0.1 <= b for a, b in keep_out)


def test_mixed_section_order_is_seeded():
    config = TerrainConfig(name="mixed", sections=["gaps", "stairs", "slopes", "random"])
    orders = {config.sample(np.random.default_rng(s)).sections for s in range(30)}
    assert len(orders) > 5
    assert config.sample(np.random.default_rng(7)).sections == config.sample(np.random.default_rng(7)).sections
    fixed = TerrainConfig(name="mixed", sections="slopes,gaps", section_order="fixed")
    assert fixed.sample(np.random.default_rng(0)).sections == ("slopes", "gaps")


@pytest.mark.parametrize("options, message", [
    ({"name": "mixed", "sections": []}, "non-empty"),
    ({"name": "mixed", "sections": ["gaps", "lava"]}, "sections must be"),
    ({"name": "mixed", "section_order": "sorted"}, "section_order"),
    ({"name": "mixed", "join_length_m": -1}, "join_length_m"),
    ({"name": "mixed", "sections": ["slopes"] * 6, "ramp_length_m": 3.0}, "long"),
])
def test_impossible_mixed_courses(options, message):
    with pytest.raises(ValueError, match=message):
        TerrainConfig(**options)


def test_difficulty_sets_every_section_field_together():
    from env.terrain import DIFFICULTY_RANGES, difficulty_options

    assert difficulty_options(0.0) == {k: v[0] for k, v in DIFFICULTY_RANGES.items()}
    mid = difficulty_options(0.6)
    assert mid["gap_width"] == pytest.approx(0.20) and mid["slope_deg"] == pytest.approx(20.0)
    assert difficulty_options(1.0, {"gap_width": (0.1, 0.4)}) == {"gap_width": pytest.approx(0.4)}
    with pytest.raises(ValueError, match="difficulty"):
        difficulty_options(1.5)
    with pytest.raises(ValueError, match="unknown terrain field"):
        difficulty_options(0.5, {"lava_depth": (0, 1)})
