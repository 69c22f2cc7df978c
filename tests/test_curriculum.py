"""The legged_gym-style terrain curriculum: the level rule, the per-env wrapper, and training with it."""

from types import SimpleNamespace

import gymnasium as gym
import numpy as np
import pybullet as pb
import pytest
import yaml

from env.curriculum import CurriculumConfig, CurriculumWrapper, level_histogram, next_level, next_section_levels
from env.quadruped_gym_env import QuadrupedGymEnv
from env.tasks import TaskConfig
from env.terrain import TerrainConfig

GAPS = CurriculumConfig(parameter="gap_width", low=0.05, high=0.40, num_levels=8)


class ScriptedCourse(gym.Env):
    """A stand-in for the A1 env whose episodes end as a scripted policy decides.

    Action 1: the robot reaches the finish (success); action 0: it falls after 0.1 m.
    It records the terrain config of every reset.
    """

    observation_space = gym.spaces.Box(-1, 1, (1,))
    action_space = gym.spaces.Discrete(2)

    def __init__(self, task="traverse"):
        self.config = SimpleNamespace(terrain=TerrainConfig(name="gaps"), task=TaskConfig(name=task))
        self.terrains = []
        self.seeds = []

    def set_terrain(self, terrain):
        self.config.terrain = terrain

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        self.terrains.append(self.config.terrain)
        self.seeds.append(seed)
        return np.zeros(1, dtype=np.float32), {"finish_x": 4.0, "terrain": {"start_length_m": 1.5}}

    def step(self, action):
        success = bool(action)
        info = {"is_success": success, "distance": 4.3 if success else 0.1, "command": 1.0}
        return np.zeros(1, dtype=np.float32), 0.0, True, False, info


def run_episodes(wrapper, action, n):
    levels = []
    wrapper.reset(seed=0)
    for _ in range(n):
        _, _, _, _, info = wrapper.step(action)
        levels.append(info["terrain_level"])
        wrapper.reset()
    return levels


def test_levels_from_low_high_and_start_in_the_lower_half():
    assert GAPS.values == pytest.approx(np.linspace(0.05, 0.40, 8))
    assert GAPS.start_level_max == 3
    starts = {CurriculumWrapper(ScriptedCourse(), GAPS, 10.0, seed=s).level for s in range(60)}
    assert starts == {0, 1, 2, 3}


def test_always_succeeding_policy_climbs_then_restarts_at_random_levels():
    course = ScriptedCourse()
    wrapper = CurriculumWrapper(course, GAPS, 10.0, seed=3, level=0)
    levels = run_episodes(wrapper, 1, 40)
    assert levels[:8] == list(range(8))  # one level per successful episode
    # Solving the top level sends the robot to a random level, from where it climbs again.
    later = levels[8:]
    assert len(set(later)) > 3 and all(0 <= v < 8 for v in later)
    widths = [t.gap_width for t in course.terrains]
    assert widths[:8] == pytest.approx(GAPS.values)


def test_always_failing_policy_goes_down_to_level_zero_and_stays():
    wrapper = CurriculumWrapper(ScriptedCourse(), GAPS, 10.0, seed=0, level=5)
    levels = run_episodes(wrapper, 0, 10)
    assert levels[:6] == [5, 4, 3, 2, 1, 0]
    assert set(levels[6:]) == {0}


def test_level_rule():
    rng = np.random.default_rng(0)
    course = (1.5, 4.3)  # obstacles from 1.5 m, success line at 4.3 m: half the course is at 2.9 m
    assert next_level(GAPS, 2, False, 3.0, course, None, 10.0, rng) == 3
    # Crossing only the first obstacles is not half the course (the start platform does not count).
    assert next_level(GAPS, 2, False, 2.7, course, 0.1, 10.0, rng) == 2
    # Less than half of what the command would cover: demoted (1 m/s for 10 s -> < 5 m), unless promoted.
    assert next_level(GAPS, 2, False, 1.0, course, 1.0, 10.0, rng) == 1
    # Without a command the configured speed is used (0.5 m/s -> 2.5 m).
    assert next_level(GAPS, 2, False, 2.0, course, None, 10.0, rng) == 1
    assert next_level(GAPS, 2, False, 2.6, course, None, 10.0, rng) == 2
    assert level_histogram([0, 0, 3, 7], 8) == [2, 0, 0, 1, 0, 0, 0, 1]


@pytest.mark.parametrize("section, message", [
    ({"parameter": "lava_depth", "low": 0, "high": 1}, "unknown curriculum parameter"),
    ({"parameter": "gap_width"}, "needs values"),
    ({"parameter": "gap_width", "values": [0.1]}, "at least 2"),
    ({"parameter": "gap_width", "low": 0.1, "high": 0.3, "start_level_max": 12}, "start_level_max"),
    ({"parameter": "gap_width", "low": 0.1, "high": 0.3, "speed": 3}, "unknown curriculum keys"),
])
def test_bad_curriculum_sections(section, message):
    with pytest.raises(ValueError, match=message):
        CurriculumConfig.from_dict(section)


def test_impossible_level_fails_before_training():
    cfg = CurriculumConfig(parameter="gap_width", values=(0.1, 1.5))
    with pytest.raises(ValueError, match="gap_width"):
        CurriculumWrapper(ScriptedCourse(), cfg, 10.0)


def test_real_env_gets_the_level_terrain():
    """In the A1 env a robot that stands still is demoted and the world is rebuilt with narrower gaps."""
    env = gym.wrappers.TimeLimit(QuadrupedGymEnv(motor_control_mode="CPG", task="traverse", terrain="gaps"), 30)
    wrapper = CurriculumWrapper(env, GAPS, 0.3, seed=0, level=3)
    _, info = wrapper.reset(seed=0)
    assert info["terrain"]["gap_width"] == pytest.approx(0.20) and info["terrain_level"] == 3
    stand = np.array([-1.0] * 4 + [-1.0] * 4)  # mu at its minimum, omega 0: no stepping
    done = False
    while not done:
        _, _, terminated, truncated, info = wrapper.step(stand)
        done = terminated or truncated
    assert truncated and info["distance"] < 0.1
    _, info = wrapper.reset()
    assert info["terrain_level"] == 2 and info["terrain"]["gap_width"] == pytest.approx(0.15)
    wrapper.close()


def test_a_planar_command_driven_robot_is_demoted_by_its_forward_command():
    """A planar-command (vx, vy, yaw rate) policy on a course under a curriculum: its episode's
    commanded distance is vx times the episode's length, so a robot that stands is demoted."""
    env = gym.wrappers.TimeLimit(QuadrupedGymEnv(
        motor_control_mode="CPG", task="velocity", terrain="gaps",
        task_options={"command_vx_m_s": 0.8, "command_vy_m_s": 0.0, "command_yaw_rad_s": 0.0}), 30)
    wrapper = CurriculumWrapper(env, GAPS, 0.3, seed=0, level=3)
    wrapper.reset(seed=0)
    done = False
    while not done:
        _, _, terminated, truncated, info = wrapper.step(np.full(env.action_space.shape, -1.0))
        done = terminated or truncated
    assert list(info["command"]) == pytest.approx([0.8, 0.0, 0.0]) and info["distance"] < 0.1
    _, info = wrapper.reset()
    assert info["terrain_level"] == 2
    wrapper.close()


def test_curriculum_yaml_round_trip(tmp_path):
    from training.callbacks import load_levels, save_levels

    save_levels(tmp_path / "curriculum.yaml", [1, 2, 3], 4096)
    assert yaml.safe_load((tmp_path / "curriculum.yaml").read_text()) == {"steps": 4096, "levels": [1, 2, 3]}
    assert load_levels(tmp_path / "curriculum.yaml", 5) == [1, 2, 3, 1, 2]
    assert load_levels(tmp_path / "missing.yaml", 2) is None


@pytest.mark.slow
def test_training_with_a_curriculum_logs_and_resumes_levels(tmp_path):
    from conftest import run_main

    cfg = {"env": {"motor_control_mode": "CPG", "task": "traverse", "terrain": "gaps", "max_episode_steps": 40},
           "curriculum": {"parameter": "gap_width", "low": 0.05, "high": 0.30, "num_levels": 6},
           "training": {"n_envs": 2, "checkpoint_freq": 128, "eval_freq": 128, "eval_episodes": 1},
           "hyperparams": {"n_steps": 64, "batch_size": 64, "n_epochs": 1, "policy_kwargs": {"net_arch": [16]}}}
    (tmp_path / "c.yaml").write_text(yaml.safe_dump(cfg))
    out = tmp_path / "run"

    def train(*args):
        proc = run_main("run_sb3.py", *args, "--no-progress")
        assert proc.returncode == 0, proc.stderr

    train("--config", tmp_path / "c.yaml", "--timesteps", 256, "--out", out, "--seed", 2)
    saved = yaml.safe_load((out / "curriculum.yaml").read_text())["levels"]
    log = yaml.safe_load((out / "training_log.yaml").read_text())
    assert sum(log[0]["curriculum_levels"]) == 2 and len(log[0]["curriculum_levels"]) == 6
    assert log[0]["curriculum_levels"] == level_histogram(saved, 6)
    assert list((out / "tb").rglob("events.out.tfevents.*"))
    train("--resume", out, "--timesteps", 128)
    # Each env's first episode after the resume runs at the level it had when training stopped.
    for rank, level in enumerate(saved):
        rows = (out / "monitor" / f"start1-env{rank}.monitor.csv").read_text().splitlines()
        header = rows[1].split(",")
        assert int(float(rows[2].split(",")[header.index("terrain_level")])) == level


def test_difficulty_curriculum_sets_every_section_field_from_one_level():
    from env.curriculum import CurriculumConfig
    from env.terrain import TerrainConfig

    c = CurriculumConfig.from_dict({"parameter": "difficulty", "num_levels": 6,
                                    "ranges": {"gap_width": [0.05, 0.30], "stair_height": [0.02, 0.12]}})
    assert c.values == pytest.approx((0.0, 0.2, 0.4, 0.6, 0.8, 1.0))
    base = TerrainConfig(name="mixed", slope_deg=12.0)
    t = c.terrain_at(base, 3)
    assert t.gap_width == pytest.approx(0.20) and t.stair_height == pytest.approx(0.08)
    assert t.slope_deg == 12.0 and t.sections == base.sections   # fields not in ranges stay as configured
    default = CurriculumConfig.from_dict({"parameter": "difficulty", "num_levels": 2})
    hard = default.terrain_at(base, 1)
    assert (hard.gap_width, hard.stair_height, hard.slope_deg) == pytest.approx((0.30, 0.15, 30.0))
    with pytest.raises(ValueError, match="difficulty"):
        CurriculumConfig.from_dict({"parameter": "difficulty", "values": [0.0, 1.5]})
    with pytest.raises(ValueError, match="ranges go with"):
        CurriculumConfig.from_dict({"parameter": "gap_width", "low": 0.1, "high": 0.2, "ranges": {}})


def test_the_wrapper_keeps_the_envs_own_seed_stream():
    course = ScriptedCourse()
    run_episodes(CurriculumWrapper(course, GAPS, 10.0, seed=0, level=5), 0, 5)
    assert course.seeds == [0, None, None, None, None, None]


SECTIONS = CurriculumConfig.from_dict({"parameter": "difficulty", "num_levels": 6, "per_section": True})
# A mixed course: gaps 1.5-3.5 m, stairs 4.5-7.5 m, ramps 8.5-13.5 m (distances from the start).
SPANS = [("gaps", 1.5, 3.5), ("stairs", 4.5, 7.5), ("slopes", 8.5, 13.5)]


def test_per_section_rule_promotes_what_was_crossed_and_demotes_where_it_failed():
    rng = np.random.default_rng(0)
    levels = {"gaps": 2, "stairs": 3, "slopes": 4}

    def after(success, distance):
        return next_section_levels(SECTIONS, levels, success, distance, SPANS, rng)

    assert after(True, 14.0) == {"gaps": 3, "stairs": 4, "slopes": 5}
    # Fell on the stairs after crossing the gaps; the ramps were never reached.
    assert after(False, 6.0) == {"gaps": 3, "stairs": 2, "slopes": 4}
    # A fall within section_clear_m (0.5 m) of the last gap is the gaps' failure.
    assert after(False, 3.8) == {"gaps": 1, "stairs": 3, "slopes": 4}
    # Down on the start platform, short of every section: nothing moves.
    assert after(False, 0.5) == levels
    # The top level of a crossed section restarts at a random level; level 0 stays.
    top = next_section_levels(SECTIONS, {"gaps": 5, "stairs": 0, "slopes": 0}, False, 6.0, SPANS, rng)
    assert 0 <= top["gaps"] <= 5 and top["stairs"] == 0 and top["slopes"] == 0


def test_per_section_levels_set_each_sections_fields_and_bad_settings_are_refused():
    assert SECTIONS.sections == ("gaps", "stairs", "slopes")
    t = SECTIONS.terrain_at(TerrainConfig(name="mixed"), {"gaps": 5, "stairs": 0, "slopes": 3})
    assert (t.gap_width, t.stair_height, t.slope_deg) == pytest.approx((0.30, 0.02, 20.0))
    with pytest.raises(ValueError, match="go with parameter: difficulty"):
        CurriculumConfig.from_dict({"parameter": "gap_width", "low": 0.1, "high": 0.2, "per_section": True})
    with pytest.raises(ValueError, match="shape a section"):
        CurriculumConfig.from_dict({"parameter": "difficulty", "per_section": True,
                                    "ranges": {"gap_width": [0.1, 0.2], "friction": [1.0, 0.5]}})
    with pytest.raises(ValueError, match="section_clear_m"):
        CurriculumConfig.from_dict({"parameter": "difficulty", "per_section": True, "section_clear_m": -1})
    wrapper = CurriculumWrapper(ScriptedCourse(), SECTIONS, 10.0, seed=0)
    with pytest.raises(ValueError, match="must name"):
        wrapper.set_level({"gaps": 1})
    with pytest.raises(ValueError, match=r"lie in \[0, 5\]"):
        wrapper.set_level({"gaps": 1, "stairs": 9, "slopes": 0})


def test_real_env_stopped_at_a_section_demotes_that_section_alone():
    """In the A1 env on a mixed course whose first section is gaps, a robot that stands still on the
    start platform moves no level; one that stands at the first gap's rim demotes the gaps alone,
    and the world is rebuilt with narrower gaps and the stairs and ramps as they were."""
    terrain = {"sections": ["gaps", "stairs", "slopes"], "section_order": "fixed"}
    env = gym.wrappers.TimeLimit(QuadrupedGymEnv(motor_control_mode="CPG", task="traverse", terrain="mixed",
                                                 terrain_options=terrain), 30)
    wrapper = CurriculumWrapper(env, SECTIONS, 0.3, seed=0, level={"gaps": 3, "stairs": 2, "slopes": 4})
    _, info = wrapper.reset(seed=0)
    assert (info["terrain"]["gap_width"], info["terrain"]["stair_height"], info["terrain"]["slope_deg"]) == \
        pytest.approx((0.20, 0.072, 25.0))
    assert info["terrain_level"] == 3 and wrapper.section_levels == {"gaps": 3, "stairs": 2, "slopes": 4}
    stand = np.array([-1.0] * 8)

    def stand_out_the_episode():
        done = False
        while not done:
            _, _, terminated, truncated, info = wrapper.step(stand)
            done = terminated or truncated
        return info

    assert stand_out_the_episode()["distance"] < 0.1
    wrapper.reset()
    assert wrapper.section_levels == {"gaps": 3, "stairs": 2, "slopes": 4}
    base = env.unwrapped
    rim = base._terrain.instance.gaps_x()[0, 0]
    pos, orn = pb.getBasePositionAndOrientation(base.robot.uid, physicsClientId=base.client_id)
    pb.resetBasePositionAndOrientation(base.robot.uid, [rim - 0.25, 0.0, pos[2]], orn, physicsClientId=base.client_id)
    assert stand_out_the_episode()["distance"] > rim - 0.5
    _, info = wrapper.reset()
    assert wrapper.section_levels == {"gaps": 2, "stairs": 2, "slopes": 4}
    assert info["terrain"]["gap_width"] == pytest.approx(0.15) and info["terrain"]["stair_height"] == pytest.approx(0.072)
    wrapper.close()


def test_curriculum_yaml_round_trip_with_section_levels(tmp_path):
    from training.callbacks import load_levels, save_levels

    sections = [{"gaps": 1, "stairs": 4, "slopes": 2}, {"gaps": 0, "stairs": 0, "slopes": 5}]
    save_levels(tmp_path / "curriculum.yaml", [2, 1], 4096, sections)
    assert load_levels(tmp_path / "curriculum.yaml", 3) == [sections[0], sections[1], sections[0]]


@pytest.mark.slow
def test_training_with_per_section_levels_logs_and_resumes_them(tmp_path):
    from conftest import run_main

    cfg = {"env": {"motor_control_mode": "CPG", "task": "traverse", "terrain": "mixed", "max_episode_steps": 40},
           "curriculum": {"parameter": "difficulty", "num_levels": 6, "per_section": True},
           "training": {"n_envs": 2, "checkpoint_freq": 128, "eval_freq": 0},
           "hyperparams": {"n_steps": 64, "batch_size": 64, "n_epochs": 1, "policy_kwargs": {"net_arch": [16]}}}
    (tmp_path / "c.yaml").write_text(yaml.safe_dump(cfg))
    out = tmp_path / "run"
    proc = run_main("run_sb3.py", "--config", tmp_path / "c.yaml", "--timesteps", 192, "--out", out, "--seed", 4,
                    "--no-progress")
    assert proc.returncode == 0, proc.stderr
    saved = yaml.safe_load((out / "curriculum.yaml").read_text())["section_levels"]
    assert len(saved) == 2 and all(set(v) == {"gaps", "stairs", "slopes"} for v in saved)
    log = yaml.safe_load((out / "training_log.yaml").read_text())[0]["curriculum_section_levels"]
    assert {k: sum(v) for k, v in log.items()} == {"gaps": 2, "stairs": 2, "slopes": 2}
    assert log["stairs"] == level_histogram([v["stairs"] for v in saved], 6)
    from training.callbacks import load_levels
    from utils.config import make_env_fn

    # A resumed env starts from the saved section levels.
    env = make_env_fn(cfg, 1, 0, None, curriculum=True, curriculum_level=load_levels(out / "curriculum.yaml", 2)[1])()
    assert env.get_wrapper_attr("section_levels") == saved[1]
    env.close()
