"""The shipped policies replay: flat-ground tracking, the robust policy under load, slopes, stairs, gaps."""

import json
from pathlib import Path

import pytest

import load_sb3

ROOT = Path(__file__).resolve().parent.parent


def _replay(tmp_path, name, *args) -> dict:
    """``python load_sb3.py models/<name> ARGS --out tmp_path``, in this process; its eval.json."""
    assert load_sb3.main([str(ROOT / "models" / name), *map(str, args), "--out", str(tmp_path)]) == 0
    return json.loads((tmp_path / "eval.json").read_text())


@pytest.mark.parametrize("name", ["flat", "flat_nominal", "flat_sac", "slopes", "slopes_sac", "stairs", "gaps",
                                  "terrain"])
def test_shipped_run_folder_is_complete_and_small(name):
    folder = ROOT / "models" / name
    for file in ("model.zip", "vecnormalize.pkl", "config.yaml", "eval.json", "training_log.yaml"):
        path = folder / file
        assert path.is_file(), f"{path} is missing"
    assert sum(p.stat().st_size for p in folder.rglob("*") if p.is_file()) < 10 * 1024 * 1024


@pytest.mark.parametrize("config", ["recipes/stairs.yaml:stairs_calm", "recipes/gaps.yaml:gaps_stairs",
                                    "recipes/terrain.yaml:slopes_teacher", "recipes/terrain.yaml:distill"])
def test_configs_that_start_from_models_stairs_match_its_spaces(config):
    """The configs documented as ``--init-from models/stairs`` (its last stage, gaps, the slopes
    teacher and the mixed course from it) build envs whose observation and action spaces are the
    shipped policy's."""
    import yaml

    from training.recipes import resolved_config
    from utils.config import make_env_fn

    shipped = yaml.safe_load((ROOT / "models" / "stairs" / "config.yaml").read_text())
    fresh = resolved_config(config if config.startswith("recipes/") else ROOT / config)
    envs = [make_env_fn(c, 0, 0, None)() for c in (shipped, fresh)]
    try:
        assert envs[0].observation_space == envs[1].observation_space
        assert envs[0].action_space == envs[1].action_space
    finally:
        for e in envs:
            e.close()


@pytest.mark.slow
@pytest.mark.parametrize("name", ["flat", "flat_nominal"])
def test_shipped_policy_tracks_the_command(tmp_path, name):
    """Seeded episodes at three commanded speeds at nominal conditions: no fall, each within ±0.15 m/s."""
    commands = [0.5, 1.25, 2.0]
    summary = _replay(tmp_path, name, "--episodes", 2, "--seed", 123, "--command", *commands)
    assert summary["falls"] == 0
    assert sorted(float(c) for c in summary["per_command"]) == commands
    episodes = summary["per_episode"]
    assert len(episodes) == 6
    for episode in episodes:
        assert episode["length"] == 1000
        assert abs(episode["forward_speed_m_s"] - episode["command"]) <= 0.15


REPLAY_EPISODES, REPLAY_MIN_SUCCESSES = 10, 8
"""The shipped terrain replays: 10 seeded episodes (seeds 321-330) on an easy course, at least 8
successes. On seeds 321-360 the policies scored 40/40 (slopes 12 degrees, stairs 6 cm, terrain's
easy mixed course, and its short version the test runs) and 38/40 (gaps 10 cm): at a true rate of 0.95, 8 of 10 fail to come up with
probability 1 %, at 0.9 with 7 %; a policy that broke to 50 % passes with 5.5 %. Two fixed seeds
that both had to succeed failed on another machine when one of them sat near a policy's edge."""


@pytest.mark.slow
def test_shipped_sac_policy_replays_its_eval(tmp_path):
    """models/flat_sac, two seeds of its held-out evaluation at 0.75, 1.0 and 1.5 m/s (its own
    protocol: the training start noise): no fall, the speeds eval.json recorded for those seeds
    (to 0.01 m/s: the replay needs only the folder), each within 0.15 m/s of its command (max
    errors 0.080, 0.025 and 0.016 over 10 seeds there)."""
    commands = [0.75, 1.0, 1.5]
    shipped = json.loads((ROOT / "models" / "flat_sac" / "eval.json").read_text())
    replay = _replay(tmp_path, "flat_sac", "--episodes", 2, "--seed", shipped["seeds"][0], "--command", *commands)
    recorded = {(e["seed"], e["command"]): e["forward_speed_m_s"] for e in shipped["per_episode"]}
    assert replay["falls"] == 0
    for episode in replay["per_episode"]:
        assert episode["forward_speed_m_s"] == pytest.approx(recorded[(episode["seed"], episode["command"])], abs=0.01)
        assert abs(episode["forward_speed_m_s"] - episode["command"]) <= 0.15


@pytest.mark.slow
def test_shipped_sac_slopes_policy_replays_its_eval(tmp_path):
    """models/slopes_sac, the first ten seeds of its held-out evaluation on 20 degree ramps (99/100
    there, strict rule, training start noise): at least 8 successes, and at least 8 episodes replay the speed eval.json recorded for
    their seed to 0.01 m/s (replay needs only the folder). Not all ten: where numpy's kernels round
    differently from those the eval was recorded with (an ARM machine, or an AVX-512 one without
    utils/reproducibility.py's cap), one ramp episode can be chaotic enough to fall (seed 50021 of the
    older table on an AVX-512 machine, with the nine others identical to the recorded ones)."""
    shipped = json.loads((ROOT / "models" / "slopes_sac" / "eval.json").read_text())
    replay = _replay(tmp_path, "slopes_sac", "--episodes", REPLAY_EPISODES, "--seed", shipped["seeds"][0])
    recorded = {e["seed"]: e for e in shipped["per_episode"]}
    episodes = replay["per_episode"]
    assert len(episodes) == REPLAY_EPISODES
    assert all(e["terrain_instance"]["slope_deg"] == 20.0 for e in episodes)
    assert sum(e["success"] for e in episodes) >= REPLAY_MIN_SUCCESSES
    same = [e["seed"] for e in episodes
            if abs(e["forward_speed_m_s"] - recorded[e["seed"]]["forward_speed_m_s"]) <= 0.01
            and e["success"] == recorded[e["seed"]]["success"]]
    assert len(same) >= REPLAY_MIN_SUCCESSES, f"only seeds {same} replay their recorded episode"


def _replay_on_terrain(tmp_path, name, *terrain_options):
    """``load_sb3.py models/<name>`` for the replay episodes with these terrain options; its eval.json."""
    options = [arg for option in terrain_options for arg in ("--terrain-option", option)]
    return _replay(tmp_path, name, "--episodes", REPLAY_EPISODES, "--seed", 321, *options)


@pytest.mark.slow
def test_shipped_slopes_policy_climbs_and_descends_a_12_degree_course(tmp_path):
    """models/slopes on a 12° ramp up and down: at least 8 of 10 seeded episodes reach the finish without a fall."""
    summary = _replay_on_terrain(tmp_path, "slopes", "slope_deg=12")
    assert sum(e["success"] for e in summary["per_episode"]) >= REPLAY_MIN_SUCCESSES
    for episode in summary["per_episode"]:
        assert episode["terrain_instance"]["slope_deg"] == 12.0


@pytest.mark.slow
def test_shipped_stairs_policy_climbs_and_descends_6_cm_steps(tmp_path):
    """models/stairs over 4 steps of 6 cm up, a landing and 4 down (0.30 m treads): at least 8 of 10
    seeded episodes pass the finish line without a fall, on the stairs the episode asked for."""
    summary = _replay_on_terrain(tmp_path, "stairs", "stair_height=0.06", "stair_depth=0.3")
    assert sum(e["success"] for e in summary["per_episode"]) >= REPLAY_MIN_SUCCESSES
    for episode in summary["per_episode"]:
        instance = episode["terrain_instance"]
        assert instance["name"] == "stairs" and instance["stair_height"] == 0.06 and instance["num_stairs"] == 4


@pytest.mark.slow
def test_shipped_gaps_policy_crosses_10_cm_gaps(tmp_path):
    """models/gaps over 4 gaps of 10 cm with 0.6 m platforms: at least 8 of 10 seeded episodes pass
    the finish line without a fall (no foot 12 cm down a gap), on the gaps the episode asked for."""
    summary = _replay_on_terrain(tmp_path, "gaps", "gap_width=0.1", "gap_spacing=0.6")
    assert sum(e["success"] for e in summary["per_episode"]) >= REPLAY_MIN_SUCCESSES
    for episode in summary["per_episode"]:
        instance = episode["terrain_instance"]
        assert instance["name"] == "gaps" and instance["gap_width"] == 0.1 and instance["num_gaps"] == 4
        assert instance["gap_spacing"] == 0.6


@pytest.mark.slow
def test_shipped_terrain_policy_crosses_an_easy_mixed_course(tmp_path):
    """models/terrain over two 10 cm gaps, two 5 cm steps up and down and 1 m ramps of 10 degrees
    in a seeded order (its own 23 s limit; the short sections halve the replay's time): at least 8
    of 10 seeded episodes succeed, on the course asked for."""
    summary = _replay_on_terrain(tmp_path, "terrain", "gap_width=0.1", "stair_height=0.05", "slope_deg=10",
                                 "num_gaps=2", "num_stairs=2", "ramp_length_m=1.0")
    assert sum(e["success"] for e in summary["per_episode"]) >= REPLAY_MIN_SUCCESSES
    for episode in summary["per_episode"]:
        instance = episode["terrain_instance"]
        assert instance["name"] == "mixed" and sorted(instance["sections"]) == ["gaps", "slopes", "stairs"]
        assert (instance["gap_width"], instance["stair_height"], instance["slope_deg"]) == (0.1, 0.05, 10.0)
        assert (instance["num_gaps"], instance["num_stairs"], instance["ramp_length_m"]) == (2, 2, 1.0)


@pytest.mark.slow
@pytest.mark.parametrize("setting", ["added_mass_kg_range=6", "friction_range=0.4", "motor_strength_range=0.85"])
def test_shipped_robust_policy_walks_under_load_and_on_slippery_ground(tmp_path, setting):
    """models/flat (the robust policy) at 1.0 m/s with 6 kg on its trunk, on friction 0.4 or with 85 % motor
    strength (everything else nominal): two seeded 10 s episodes each, no fall, still walking."""
    summary = _replay(tmp_path, "flat", "--episodes", 2, "--seed", 456, "--command", 1.0, "--randomization", setting)
    assert summary["falls"] == 0
    key, value = setting.split("=")
    drawn_key = {"added_mass_kg_range": "added_mass_kg", "friction_range": "friction",
                 "motor_strength_range": "motor_strength"}[key]
    for episode in summary["per_episode"]:
        assert episode["length"] == 1000 and episode["forward_speed_m_s"] > 0.5
        assert episode["randomization"][drawn_key] == pytest.approx(float(value))
        # The torques sent stay under the scaled limit (tests/test_env.py shows PyBullet applies
        # exactly those); at nominal strength this policy reaches the full 33.5 N·m at 1.0 m/s.
        limit = 33.5 * (float(value) if key == "motor_strength_range" else 1.0)
        assert episode["peak_joint_torque_nm"] <= limit + 1e-6
        if key == "motor_strength_range":
            assert episode["peak_joint_torque_nm"] == pytest.approx(limit, rel=1e-6)
