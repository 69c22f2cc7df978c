"""The strict success rule, measured on the simulated robot: the rear-most foot past the last
obstacle, then time on the finish platform without a fall."""

import json
from pathlib import Path

import numpy as np
import pytest

import load_sb3
from env.tasks import TaskConfig

ROOT = Path(__file__).resolve().parent.parent


def test_impossible_rules_are_refused():
    with pytest.raises(ValueError, match="success_rule"):
        TaskConfig(name="traverse", success_rule="photo_finish")
    with pytest.raises(ValueError, match="finish_hold_s"):
        TaskConfig(name="traverse", success_rule="rear_foot", finish_hold_s=-1)


@pytest.mark.slow
def test_the_strict_rule_ends_an_episode_later_and_with_every_foot_across(tmp_path):
    """models/gaps on 10 cm gaps, two seeds, both rules: each success under the strict rule comes at
    least finish_hold_s later than under the trunk rule, and its summary says the rule it used."""
    lengths = {}
    for rule in ("trunk", "rear_foot"):
        out = tmp_path / rule
        assert load_sb3.main([str(ROOT / "models" / "gaps"), "--episodes", "2", "--seed", "45000", "--terrain-option",
                              "gap_width=0.1", "--success-rule", rule, "--out", str(out)]) == 0
        summary = json.loads((out / "eval.json").read_text())
        lengths[rule] = [(e["length"], e["success"]) for e in summary["per_episode"]]
        assert summary["success_rule"] == rule
        assert ("rear-most foot" in summary["success_definition"]) == (rule == "rear_foot")
    for (trunk, ok_trunk), (strict, ok_strict) in zip(lengths["trunk"], lengths["rear_foot"]):
        if ok_trunk and ok_strict:
            assert strict >= trunk + 25  # the hind feet across, then 0.5 s on the platform
    assert any(ok for _, ok in lengths["rear_foot"])


@pytest.mark.parametrize("rule", ["trunk", "rear_foot"])
def test_standing_on_the_finish_platform_counts_only_with_every_foot_across(rule):
    """A robot standing still (PD, zero action) put with its trunk 0.22 m onto the finish platform
    (its hind feet still short of the 5 cm margin) succeeds at once under the trunk rule and never
    under the strict one; put 0.45 m onto it, it succeeds under the strict rule after 0.5 s."""
    from env.quadruped_gym_env import QuadrupedGymEnv

    env = QuadrupedGymEnv(motor_control_mode="PD", task="traverse", terrain="gaps",
                          terrain_options={"gap_width": 0.1, "num_gaps": 1}, task_options={"success_rule": rule})
    try:
        for onto, strict_steps in ((0.22, None), (0.45, 51)):  # seen across at step 1, then 0.5 s
            _, info = env.reset(seed=0)
            start = env.state.base_position.copy()
            env.robot.reset(base_position=np.array([info["finish_x"] + onto, 0.0, start[2]]))
            env.sync_state()
            rear = env.feet_world()[:, 0].min() - info["finish_x"]
            outcomes = []
            for _ in range(80):
                *_, terminated, _, step_info = env.step(np.zeros(12))
                outcomes.append(step_info["is_success"])
                if terminated:
                    break
            if rule == "trunk":
                assert outcomes[0]
            elif strict_steps is None:
                assert rear < 0.05 and not any(outcomes)
            else:
                assert rear > 0.05 and outcomes.index(True) + 1 == strict_steps
    finally:
        env.close()
