"""Script paths the README names but no other test drives: ``run_cpg.py --video`` / ``--cartesian-pd``,
``load_sb3.py --best`` / ``--latest`` / ``--video``, ``run_sb3.py --vec subproc`` with ``--resume``,
the VecNormalize statistics carried over by ``--resume`` and ``--init-from``, and a curriculum
over a field other than ``gap_width``."""

from __future__ import annotations

import importlib
import json
import os
import pickle
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
pytestmark = pytest.mark.slow


def run(script, *args, cwd=ROOT):
    """``python SCRIPT ARGS`` from ``cwd``, in this process (each subprocess costs seconds of imports)."""
    module = importlib.import_module(Path(script).stem)
    here = os.getcwd()
    os.chdir(cwd)
    try:
        assert module.main([str(a) for a in args]) in (None, 0)
    finally:
        os.chdir(here)


def frames(path: Path) -> int:
    import imageio_ffmpeg

    return imageio_ffmpeg.count_frames_and_secs(str(path))[0]


def stats_count(run_dir: Path) -> float:
    with open(run_dir / "vecnormalize.pkl", "rb") as f:
        return float(pickle.load(f).obs_rms.count)


def test_run_cpg_video_has_one_frame_per_30th_of_a_second(tmp_path):
    """``make run``'s command at 2 s: video.mp4 with 30 frames per simulated second (61 frames,
    t = 0 ... 2 s), at the --video-size asked for (the default is 1280 x 720)."""
    import imageio.v2 as imageio

    run(ROOT / "run_cpg.py", "--gait", "trot", "--duration", 2, "--seed", 0, "--out", tmp_path / "trot", "--video",
        "--video-size", 480, 320)
    video = tmp_path / "trot" / "video.mp4"
    assert frames(video) == 61
    first = imageio.get_reader(video).get_data(0)
    assert first.shape == (320, 480, 3) and first.std() > 5


@pytest.mark.parametrize("flags", [["--cartesian-pd"], ["--model", "cartesian"]], ids=["cartesian-pd", "cartesian-model"])
def test_run_cpg_cartesian_variants_walk(tmp_path, flags):
    run(ROOT / "run_cpg.py", "--preset", "trot", "--duration", 3, "--seed", 1, *flags, "--out", tmp_path)
    m = json.loads((tmp_path / "metrics.json").read_text())
    assert m["fell"] is False and m["forward_speed_m_s"] > 0.15


def test_subproc_training_resumes_and_replays_best_latest_and_video(tmp_path):
    """--vec subproc trains and resumes with its statistics carried over (the observation count
    goes on from the saved one); --init-from starts from the source's statistics; load_sb3.py
    --latest finds the newest run under ./runs, --best replays best/, --video writes the first episode."""
    cfg = tmp_path / "tiny.yaml"
    cfg.write_text(yaml.safe_dump({
        "env": {"max_episode_steps": 60},
        "training": {"n_envs": 2, "vec": "subproc", "checkpoint_freq": 128, "eval_freq": 128, "eval_episodes": 1},
        "hyperparams": {"n_steps": 64, "batch_size": 64, "n_epochs": 1, "policy_kwargs": {"net_arch": [16]}}}))
    first = tmp_path / "runs" / "first"
    run(ROOT / "run_sb3.py", "--config", cfg, "--timesteps", 256, "--out", first, "--seed", 2, "--no-progress")
    assert yaml.safe_load((first / "config.yaml").read_text())["training"]["vec"] == "subproc"
    count = stats_count(first)
    assert count >= 256
    run(ROOT / "run_sb3.py", "--resume", first, "--timesteps", 128, "--no-progress")
    assert stats_count(first) >= count + 128, "--resume restarted the observation statistics"
    tuned = tmp_path / "runs" / "tuned"
    run(ROOT / "run_sb3.py", "--config", cfg, "--init-from", first, "--timesteps", 128, "--out", tuned, "--no-progress")
    assert stats_count(tuned) >= stats_count(first) + 128, "--init-from did not start from the source's statistics"

    run(ROOT / "load_sb3.py", "--latest", "--episodes", 1, "--seed", 4, "--video", "--video-size", 320, 240,
        cwd=tmp_path)
    latest = json.loads((tuned / "eval" / "eval.json").read_text())
    assert Path(latest["run"]).name == "tuned" and latest["episodes"] == 1
    steps = latest["per_episode"][0]["length"]
    # A frame at every 1/30 s of the episode's simulated time, t = 0 included (10 ms control steps).
    assert frames(tuned / "eval" / "video.mp4") == int(30 * steps * 0.01 + 1e-9) + 1
    run(ROOT / "load_sb3.py", first, "--best", "--episodes", 1, "--out", tmp_path / "best")
    best = json.loads((tmp_path / "best" / "eval.json").read_text())
    assert best["model"].endswith("best/best_model.zip")


def _highest_box_top(env) -> float:
    import pybullet as pb

    tops = [pb.getAABB(b, -1, physicsClientId=env.client_id)[1][2] for b in env.terrain.body_ids]
    return max(t for t in tops if t < 10)


def _steepest_ramp_deg(env) -> float:
    import numpy as np
    import pybullet as pb

    pitches = [abs(pb.getEulerFromQuaternion(pb.getBasePositionAndOrientation(b, physicsClientId=env.client_id)[1])[1])
               for b in env.terrain.body_ids]
    return float(np.degrees(max(pitches)))


@pytest.mark.parametrize("terrain, parameter, low, high, measure", [
    ("stairs", "stair_height", 0.02, 0.12, lambda e: _highest_box_top(e) / 4),
    ("slopes", "slope_deg", 5.0, 25.0, _steepest_ramp_deg),
], ids=["stair_height", "slope_deg"])
def test_curriculum_over_other_fields_sets_the_built_world(terrain, parameter, low, high, measure):
    """A curriculum over stair height or slope (not gap width): the level's value reaches the world
    PyBullet built (the top of a 4-step flight / the ramp's pitch), and a robot that stands still
    is demoted to the next easier level, rebuilt the same way."""
    import gymnasium as gym
    import numpy as np

    from env.curriculum import CurriculumConfig, CurriculumWrapper
    from env.quadruped_gym_env import QuadrupedGymEnv

    config = CurriculumConfig.from_dict({"parameter": parameter, "low": low, "high": high, "num_levels": 5})
    options = {"num_stairs": 4} if terrain == "stairs" else {}
    env = gym.wrappers.TimeLimit(QuadrupedGymEnv(motor_control_mode="CPG", task="traverse", terrain=terrain,
                                                 terrain_options=options), 30)
    wrapper = CurriculumWrapper(env, config, 0.3, seed=0, level=3)
    values = np.linspace(low, high, 5)
    _, info = wrapper.reset(seed=0)
    assert info["terrain_level"] == 3 and info["terrain"][parameter] == pytest.approx(values[3])
    assert measure(env.unwrapped) == pytest.approx(values[3], rel=1e-3)
    stand = np.full(8, -1.0)
    done = False
    while not done:
        _, _, terminated, truncated, info = wrapper.step(stand)
        done = terminated or truncated
    _, info = wrapper.reset(seed=1)
    assert info["terrain_level"] == 2 and info["terrain"][parameter] == pytest.approx(values[2])
    assert measure(env.unwrapped) == pytest.approx(values[2], rel=1e-3)
    wrapper.close()
