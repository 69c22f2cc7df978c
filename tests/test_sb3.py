"""Training and replay end to end: run_sb3.py / load_sb3.py smoke tests, resume, signals, bad input."""

import copy
import json
import pickle
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import yaml

from utils.config import checkpoints

ROOT = Path(__file__).resolve().parent.parent
EVAL_KEYS = ("episodes", "return_mean", "return_std", "episode_length_mean", "forward_speed_mean", "distance_mean",
             "falls", "success_rate", "cost_of_transport_mean", "command", "duty_factor_mean",
             "touchdown_phase_offsets_mean", "zmp_margin_mean_m", "per_episode")


def tiny_config(tmp_path: Path, algo: str) -> Path:
    hp = {"n_steps": 64, "batch_size": 64, "n_epochs": 2} if algo == "ppo" else {
        "learning_starts": 50, "batch_size": 32, "buffer_size": 5000, "train_freq": 1, "gradient_steps": 1}
    cfg = {"env": {"max_episode_steps": 60},
           "training": {"n_envs": 2, "checkpoint_freq": 128, "eval_freq": 128, "eval_episodes": 1},
           "hyperparams": {**hp, "policy_kwargs": {"net_arch": [32, 32]}}}
    path = tmp_path / f"{algo}.yaml"
    path.write_text(yaml.safe_dump(cfg))
    return path


def run(script: str, *args):
    """``python SCRIPT ARGS`` from the project root, in this process (:func:`conftest.run_main`)."""
    from conftest import run_main

    return run_main(script, *args)


@pytest.mark.slow
@pytest.mark.parametrize("algo", ["ppo", "sac"])
def test_train_resume_replay(tmp_path, algo):
    out = tmp_path / "run"
    cfg = tiny_config(tmp_path, algo)
    first = run("run_sb3.py", "--algo", algo, "--config", cfg, "--timesteps", 256, "--out", out, "--seed", 1,
                "--no-progress")
    assert first.returncode == 0, first.stderr
    for name in ("model.zip", "vecnormalize.pkl", "config.yaml", "command.txt", "training_log.yaml"):
        assert (out / name).is_file()
    assert list((out / "checkpoints").glob("model_*_steps.zip"))
    assert list((out / "checkpoints").glob("model_vecnormalize_*_steps.pkl"))
    assert list((out / "tb").iterdir())
    before = np.load(out / "eval" / "evaluations.npz")["timesteps"].tolist()
    resumed = run("run_sb3.py", "--resume", out, "--timesteps", 128, "--no-progress")
    assert resumed.returncode == 0, resumed.stderr
    after = np.load(out / "eval" / "evaluations.npz")["timesteps"].tolist()
    assert len(before) >= 1 and after[: len(before)] == before and len(after) > len(before)
    log = yaml.safe_load((out / "training_log.yaml").read_text())
    assert [entry["start"] for entry in log] == [0, 1]
    assert log[1]["total_steps"] >= 256 + 128
    assert len((out / "command.txt").read_text().splitlines()) == 2
    assert {p.name.split("-")[0] for p in (out / "monitor").glob("*.csv")} == {"start0", "start1"}
    replay = run("load_sb3.py", out, "--episodes", 2, "--seed", 3)
    assert replay.returncode == 0, replay.stderr
    result = json.loads((out / "eval" / "eval.json").read_text())
    for key in EVAL_KEYS:
        assert key in result
    assert result["episodes"] == 2 and len(result["per_episode"]) == 2
    for png in ("training_curves.png", "base_velocity.png", "foot_trajectories.png", "footfall.png"):
        assert (out / "eval" / png).stat().st_size > 5000


@pytest.mark.slow
def test_replay_section_sets_the_replay_env_unless_as_trained(tmp_path):
    """The replay section's settings apply unless --as-trained, but not its start noise: replay
    starts as noisy as training unless --start-noise mild asks for the env's standard states."""
    out = tmp_path / "run"
    cfg = tiny_config(tmp_path, "ppo")
    data = yaml.safe_load(cfg.read_text())
    data["replay"] = {"env": {"initial_joint_noise_rad": 0.0, "max_episode_steps": 7}}
    cfg.write_text(yaml.safe_dump(data))
    assert run("run_sb3.py", "--config", cfg, "--timesteps", 128, "--out", out, "--no-progress").returncode == 0
    saved = yaml.safe_load((out / "config.yaml").read_text())["replay"]["env"]
    assert saved["initial_joint_noise_rad"] == 0.0
    results = {}
    for name, flag in (("replay", []), ("trained", ["--as-trained"]), ("mild", ["--start-noise", "mild"])):
        target = tmp_path / name
        result = run("load_sb3.py", out, "--episodes", 1, "--out", target, *flag)
        assert result.returncode == 0, result.stderr
        results[name] = json.loads((target / "eval.json").read_text())
    assert results["replay"]["replay_env"] == saved and results["trained"]["replay_env"] == {}
    assert results["replay"]["episode_length_mean"] == 7 and results["trained"]["episode_length_mean"] > 7
    training_noise = yaml.safe_load((out / "config.yaml").read_text())["env"].get("initial_joint_noise_rad", 0.02)
    assert results["replay"]["start_noise"]["initial_joint_noise_rad"] == training_noise
    assert results["mild"]["start_noise"]["initial_joint_noise_rad"] == 0.02
    assert results["mild"]["start_noise"]["setting"] == "mild"


def test_reloaded_policy_acts_the_same(tmp_path):
    """A run folder saved the way training saves it (training.callbacks.save_model_and_statistics),
    loaded by the loader load_sb3.py uses (evaluation.replay.LoadedPolicy): the same deterministic
    actions on raw observations as the model in memory with its live statistics, and the
    statistics are frozen (acting does not update them)."""
    import torch
    from stable_baselines3 import PPO
    from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

    from training.callbacks import save_model_and_statistics
    from evaluation.replay import LoadedPolicy
    from utils.config import deep_merge, default_config, make_env_fn

    torch.set_num_threads(1)
    config = deep_merge(default_config("ppo"), {"env": {"max_episode_steps": 50}})
    venv = VecNormalize(DummyVecEnv([make_env_fn(config, i, 0, None) for i in range(2)]))
    model = PPO("MlpPolicy", venv, n_steps=64, batch_size=64, n_epochs=1, seed=0, policy_kwargs={"net_arch": [32]})
    model.learn(128)
    run_dir = tmp_path / "run"
    run_dir.mkdir()
    (run_dir / "config.yaml").write_text(yaml.safe_dump(config))
    (run_dir / "training_log.yaml").write_text("[]\n")
    save_model_and_statistics(model, run_dir / "model.zip", run_dir / "vecnormalize.pkl")
    raw = np.stack([make_env_fn(config, 5, 9, None)().reset(seed=s)[0] for s in range(4)])
    venv.training = False
    before = model.predict(venv.normalize_obs(raw), deterministic=True)[0]
    loaded = LoadedPolicy(run_dir)
    mean_before = loaded.vecnorm.obs_rms.mean.copy()
    after = np.stack([loaded.act(o) for o in raw])
    np.testing.assert_allclose(after, before, atol=1e-6)
    np.testing.assert_array_equal(loaded.vecnorm.obs_rms.mean, mean_before)
    np.testing.assert_allclose(loaded.vecnorm.obs_rms.mean, venv.obs_rms.mean)
    stats_env = loaded.vecnorm.venv.envs[0].unwrapped  # built for the spaces only: a grid world is a gigabyte
    assert stats_env.client_id is None, "the loaded policy holds a simulator open"


def _ignore_sigint():
    signal.signal(signal.SIGINT, signal.SIG_IGN)


@pytest.mark.slow
@pytest.mark.parametrize("background, repeat", [(False, False), (True, False), (False, True)],
                         ids=["foreground", "sigint-ignored-like-nohup", "ctrl-c-pressed-again-while-saving"])
def test_sigint_saves_a_usable_model(tmp_path, background, repeat):
    """Ctrl-C saves the model, also for a job started in the background (which inherits an ignored SIGINT),
    and more Ctrl-Cs while it saves do not cut the model, statistics or training log short."""
    out = tmp_path / "run"
    cfg = tiny_config(tmp_path, "ppo")
    proc = subprocess.Popen([sys.executable, "run_sb3.py", "--config", str(cfg), "--timesteps", "1000000",
                             "--out", str(out), "--no-progress"], cwd=ROOT, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, preexec_fn=_ignore_sigint if background else None)
    deadline = time.time() + 120
    while time.time() < deadline and not list((out / "checkpoints").glob("model_*_steps.zip")):
        time.sleep(0.5)
    proc.send_signal(signal.SIGINT)
    while repeat and proc.poll() is None:
        time.sleep(0.02)
        if proc.poll() is None:
            proc.send_signal(signal.SIGINT)
    stdout, stderr = proc.communicate(timeout=120)
    if repeat:
        # The interpreter's own shutdown restores the default SIGINT action, so a Ctrl-C that
        # lands after everything is written may still end the process by the signal.
        assert proc.returncode in (0, -signal.SIGINT), stderr
        assert "Traceback" not in stderr, stderr
    else:
        assert proc.returncode == 0, stderr
        assert "interrupted" in stdout
    assert (out / "model.zip").is_file() and (out / "vecnormalize.pkl").is_file()
    assert yaml.safe_load((out / "training_log.yaml").read_text())[0]["status"] == "interrupted"
    replay = run("load_sb3.py", out, "--episodes", 1)
    assert replay.returncode == 0, replay.stderr


@pytest.mark.parametrize(
    "args, message",
    [
        (["--algo", "dqn"], "invalid choice"),
        (["--mode", "TORQUE"], "invalid choice"),
        (["--resume", "/nonexistent/run"], "does not exist"),
        (["--task", "dance", "--timesteps", "10"], "choose from 'forward', 'velocity', 'traverse'"),
        (["--terrain", "lava"], "invalid choice"),
        (["--terrain", "gaps", "--terrain-option", "gap_width=-1"], "gap_width"),
        (["--task-option", "command_ramp_sx=1"], "unknown task options"),
        (["--task-option", "command_ramp_s=-1"], "command_ramp_s"),
    ],
)
def test_run_sb3_bad_input_exits_2(args, message):
    result = run("run_sb3.py", *args)
    assert result.returncode == 2
    assert message in result.stderr


def test_resume_rejects_incomplete_or_mismatched_folders(tmp_path):
    incomplete = tmp_path / "incomplete"
    incomplete.mkdir()
    (incomplete / "config.yaml").write_text("algo: ppo\n")
    result = run("run_sb3.py", "--resume", incomplete, "--timesteps", 10)
    assert result.returncode == 2 and "incomplete" in result.stderr
    fake = tmp_path / "fake"
    fake.mkdir()
    (fake / "config.yaml").write_text(yaml.safe_dump({"algo": "ppo", "env": {"motor_control_mode": "CPG"}}))
    (fake / "model.zip").write_text("x")
    (fake / "vecnormalize.pkl").write_text("x")
    result = run("run_sb3.py", "--resume", fake, "--mode", "PD", "--timesteps", 10)
    assert result.returncode == 2 and "observation/action space" in result.stderr
    assert (fake / "model.zip").read_text() == "x"


def test_out_folder_is_never_overwritten(tmp_path):
    out = tmp_path / "existing"
    out.mkdir()
    (out / "model.zip").write_text("precious")
    result = run("run_sb3.py", "--out", out, "--timesteps", 10)
    assert result.returncode == 2 and "nothing is overwritten" in result.stderr
    assert (out / "model.zip").read_text() == "precious"


def test_load_sb3_rejects_a_truncated_model_with_a_clear_error(tmp_path):
    shipped = ROOT / "models" / "flat"
    broken = tmp_path / "broken"
    broken.mkdir()
    for name in ("config.yaml", "vecnormalize.pkl"):
        (broken / name).write_bytes((shipped / name).read_bytes())
    (broken / "model.zip").write_bytes((shipped / "model.zip").read_bytes()[:5000])
    result = run("load_sb3.py", broken, "--episodes", 1)
    assert result.returncode == 2
    assert "truncated" in result.stderr and "model.zip" in result.stderr and "Traceback" not in result.stderr


def test_run_sb3_rejects_a_bad_curriculum(tmp_path):
    cfg = tmp_path / "c.yaml"
    cfg.write_text(yaml.safe_dump({"env": {"terrain": "gaps"}, "curriculum": {"parameter": "gap_width", "low": 0.1,
                                                                              "high": 1.5}}))
    result = run("run_sb3.py", "--config", cfg, "--timesteps", 10, "--out", tmp_path / "run")
    assert result.returncode == 2 and "curriculum" in result.stderr and "gap_width" in result.stderr
    assert not (tmp_path / "run").exists()


def test_load_sb3_bad_input_exits_2(tmp_path):
    assert run("load_sb3.py", tmp_path / "missing").returncode == 2
    empty = tmp_path / "empty"
    empty.mkdir()
    result = run("load_sb3.py", empty)
    assert result.returncode == 2 and "incomplete" in result.stderr


def test_load_sb3_randomization_fixes_named_fields_and_records_them(tmp_path):
    result = run("load_sb3.py", ROOT / "models" / "flat", "--episodes", 1, "--seed", 5, "--command", 1.0,
                 "--randomization", "added_mass_kg_range=6", "--randomization", "push_interval_s=3",
                 "--randomization", "push_velocity_m_s=0.3", "--out", tmp_path)
    assert result.returncode == 0, result.stderr
    summary = json.loads((tmp_path / "eval.json").read_text())
    assert summary["randomization"]["added_mass_kg_range"] == [6.0, 6.0]
    assert summary["randomization"]["friction_range"] is None
    episode = summary["per_episode"][0]
    assert episode["randomization"] == {"friction": 1.0, "added_mass_kg": 6.0, "payload_offset_m": [0.0, 0.0],
                                        "motor_strength": 1.0}
    assert [round(p[0], 6) for p in episode["pushes"]][:3] == [3.0, 6.0, 9.0]
    assert all(abs(np.hypot(p[1], p[2]) - 0.3) < 1e-9 for p in episode["pushes"])
    bad = run("load_sb3.py", ROOT / "models" / "flat", "--randomization", "gravity=3")
    assert bad.returncode == 2 and "unknown randomization fields" in bad.stderr


@pytest.mark.slow
def test_a_killed_training_continues_from_its_newest_checkpoint(tmp_path):
    """SIGKILL leaves no model.zip: --resume names the newest checkpoint, --from-checkpoint continues from it."""
    out = tmp_path / "run"
    cfg = tiny_config(tmp_path, "ppo")
    proc = subprocess.Popen([sys.executable, "run_sb3.py", "--config", str(cfg), "--timesteps", "100000", "--out",
                             str(out), "--no-progress"], cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 240
    while time.time() < deadline and not checkpoints(out):  # a complete one: its statistics, then its model
        time.sleep(0.5)
    proc.kill()
    proc.wait()
    assert not (out / "model.zip").exists()
    refused = run("run_sb3.py", "--resume", out, "--timesteps", 128)
    assert refused.returncode == 2
    assert "newest checkpoint" in refused.stderr and "--from-checkpoint" in refused.stderr
    replay = run("load_sb3.py", out)
    assert replay.returncode == 2 and "newest checkpoint" in replay.stderr
    resumed = run("run_sb3.py", "--resume", out, "--from-checkpoint", "--timesteps", 128, "--no-progress")
    assert resumed.returncode == 0, resumed.stderr
    assert "from its checkpoint at" in resumed.stdout
    log = yaml.safe_load((out / "training_log.yaml").read_text())
    assert log[-1]["total_steps"] >= 128 + 128 and (out / "model.zip").is_file()
    assert run("load_sb3.py", out, "--episodes", 1).returncode == 0


@pytest.mark.parametrize("name", ["model.zip", "vecnormalize.pkl"])
@pytest.mark.parametrize("script", ["run_sb3.py", "load_sb3.py"])
def test_truncated_run_files_give_a_clear_error_naming_the_file(tmp_path, name, script):
    shipped = ROOT / "models" / "flat"
    run_dir = tmp_path / "run"
    run_dir.mkdir()
    for f in ("config.yaml", "model.zip", "vecnormalize.pkl"):
        data = (shipped / f).read_bytes()
        (run_dir / f).write_bytes(data[: len(data) // 3] if f == name else data)
    args = ["--resume", run_dir, "--timesteps", 64] if script == "run_sb3.py" else [run_dir, "--episodes", 1]
    result = run(script, *args)
    assert result.returncode == 2
    assert str(run_dir / name) in result.stderr and "truncated" in result.stderr and "Traceback" not in result.stderr
    assert len((run_dir / "model.zip").read_bytes()) > 0 and not (run_dir / "command.txt").exists()


def test_checkpoints_are_written_atomically(tmp_path):
    """A checkpoint file appears only complete: the write goes to a .partial file that is renamed."""
    from stable_baselines3 import PPO
    from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

    from training.callbacks import save_model_and_statistics
    from utils.config import (
        check_model_files,
        default_config,
        make_env_fn,
        newest_checkpoint,
    )

    config = default_config("ppo")
    venv = VecNormalize(DummyVecEnv([make_env_fn(config, 0, 0, None)]))
    model = PPO("MlpPolicy", venv, n_steps=32, batch_size=32, policy_kwargs={"net_arch": [8]})
    folder = tmp_path / "checkpoints"
    folder.mkdir()
    (folder / "model_64_steps.partial.zip").write_bytes(b"half")  # what a kill mid-write leaves behind
    save_model_and_statistics(model, folder / "model_32_steps.zip", folder / "model_vecnormalize_32_steps.pkl")
    assert not list(folder.glob("*.partial.pkl")) and (folder / "model_32_steps.zip").is_file()
    assert newest_checkpoint(tmp_path)[2] == 32  # the half-written one is never taken for a checkpoint
    check_model_files(folder / "model_32_steps.zip", folder / "model_vecnormalize_32_steps.pkl")
    venv.close()


@pytest.mark.slow
def test_init_from_starts_a_new_run_from_another_runs_weights_and_statistics(tmp_path):
    """Fine-tuning: with a zero learning rate the new run's policy is the source's, bit for bit;
    the source is recorded and untouched; a source of other spaces is refused with exit 2."""
    import torch
    from stable_baselines3 import PPO

    source = tmp_path / "source"
    cfg = tiny_config(tmp_path, "ppo")
    first = run("run_sb3.py", "--config", cfg, "--timesteps", 128, "--out", source, "--no-progress")
    assert first.returncode == 0, first.stderr
    stamp = (source / "model.zip").stat().st_mtime_ns
    tuned = tmp_path / "tuned"
    second = run("run_sb3.py", "--config", cfg, "--init-from", source, "--timesteps", 128, "--out", tuned,
                 "--hp", "learning_rate=0.0", "--no-progress")
    assert second.returncode == 0, second.stderr
    a = PPO.load(source / "model.zip", device="cpu").policy.state_dict()
    b = PPO.load(tuned / "model.zip", device="cpu").policy.state_dict()
    assert a.keys() == b.keys() and all(torch.equal(a[k], b[k]) for k in a)
    init = yaml.safe_load((tuned / "config.yaml").read_text())["training"]["init_from"]
    assert init == {"run": str(source), "total_steps": 128}
    assert (source / "model.zip").stat().st_mtime_ns == stamp
    other = run("run_sb3.py", "--config", cfg, "--init-from", source, "--mode", "PD",
                "--timesteps", 128, "--out", tmp_path / "other", "--no-progress")
    assert other.returncode == 2 and "--init-from" in other.stderr and "do not match" in other.stderr
    both = run("run_sb3.py", "--init-from", source, "--resume", source, "--timesteps", 128)
    assert both.returncode == 2 and "--init-from" in both.stderr


@pytest.mark.slow
def test_reset_log_std_restarts_the_action_noise_and_keeps_the_weights(tmp_path):
    """--init-from --reset-log-std: every weight is the source's, the noise is the new config's
    log_std_init (not the source's ~-1.0); ``CHANNEL=LOG_STD`` restarts that CPG channel's noise
    alone; an unknown channel, a non-finite value or a malformed item, without --init-from, or
    for SAC, exit 2."""
    import torch
    from stable_baselines3 import PPO

    source = tmp_path / "source"
    cfg = tiny_config(tmp_path, "ppo")
    first = run("run_sb3.py", "--config", cfg, "--timesteps", 128, "--out", source, "--no-progress")
    assert first.returncode == 0, first.stderr
    tuned = tmp_path / "tuned"
    second = run("run_sb3.py", "--config", cfg, "--init-from", source, "--reset-log-std", "--timesteps", 128,
                 "--out", tuned, "--hp", "learning_rate=0.0",
                 "--hp", "policy_kwargs={net_arch: [32, 32], log_std_init: -2.5}", "--no-progress")
    assert second.returncode == 0, second.stderr
    a = PPO.load(source / "model.zip", device="cpu").policy.state_dict()
    b = PPO.load(tuned / "model.zip", device="cpu").policy.state_dict()
    assert a.keys() == b.keys() and all(torch.equal(a[k], b[k]) for k in a if k != "log_std")
    assert abs(float(a["log_std"].mean()) + 1.0) < 0.05
    assert torch.allclose(b["log_std"], torch.full_like(b["log_std"], -2.5))
    init = yaml.safe_load((tuned / "config.yaml").read_text())["training"]["init_from"]
    assert init["log_std_init"] == -2.5
    # One CPG channel (the default mode's mu, omega): omega's four actions restart, mu keeps what it learnt.
    channel = run("run_sb3.py", "--config", cfg, "--init-from", source, "--reset-log-std", "omega=-0.4",
                  "--timesteps", 128, "--out", tmp_path / "omega", "--hp", "learning_rate=0.0", "--no-progress")
    assert channel.returncode == 0, channel.stderr
    c = PPO.load(tmp_path / "omega" / "model.zip", device="cpu").policy.state_dict()["log_std"]
    assert torch.equal(c[:4], a["log_std"][:4]) and torch.allclose(c[4:], torch.full((4,), -0.4))
    init = yaml.safe_load((tmp_path / "omega" / "config.yaml").read_text())["training"]["init_from"]
    assert init["log_std_init"] == {"omega": -0.4}
    for bad, message in ((["clearance=-0.7"], "no action channel 'clearance'"), (["omega=nan"], "finite number"),
                         (["omega"], "KEY=VALUE")):
        refused = run("run_sb3.py", "--config", cfg, "--init-from", source, "--reset-log-std", *bad,
                      "--timesteps", 128, "--out", tmp_path / "bad", "--no-progress")
        assert refused.returncode == 2 and message in refused.stderr, refused.stderr
        assert "Traceback" not in refused.stderr
    alone = run("run_sb3.py", "--config", cfg, "--reset-log-std", "--timesteps", 128, "--out", tmp_path / "x")
    assert alone.returncode == 2 and "goes with --init-from" in alone.stderr
    sac = run("run_sb3.py", "--algo", "sac", "--init-from", source, "--reset-log-std", "--timesteps", 128,
              "--out", tmp_path / "y")
    assert sac.returncode == 2 and "only PPO" in sac.stderr


@pytest.mark.slow
def test_eval_env_overrides_the_periodic_evaluation_settings(tmp_path):
    """training.eval_env sets the evaluation env alone: a fixed command there, a range in training."""
    from training.callbacks import PeriodicEvaluation

    cfg = yaml.safe_load(tiny_config(tmp_path, "ppo").read_text())
    cfg["env"]["task_options"] = {"command_m_s": [0.3, 2.3]}
    cfg["training"]["eval_env"] = {"task_options": {"command_m_s": 1.0}}
    seen = []
    original = PeriodicEvaluation._on_step

    def spy(self):
        seen.append(self.env.unwrapped.config.task.command_range())
        return original(self)

    from training.trainer import train
    from utils.config import deep_merge, default_config

    config = deep_merge(default_config("ppo"), cfg)
    config["training"].update(timesteps=128, seed=0)
    PeriodicEvaluation._on_step = spy
    try:
        train(config, tmp_path / "run", resuming=False, progress=False)
    finally:
        PeriodicEvaluation._on_step = original
    assert seen and all(c == (1.0, 1.0) for c in seen)


def test_a_signal_stops_training_at_the_next_step_and_never_inside_a_callback(tmp_path):
    """SIGINT sent from inside a callback (where a checkpoint or best-model write would be) does not
    cut that callback short: the handler only asks to stop, training ends at the next env step
    with status interrupted, and the saved model and statistics replay."""
    import os

    from stable_baselines3.common.callbacks import BaseCallback

    from training.trainer import train
    from utils.config import deep_merge, default_config

    class SignalMidCallback(BaseCallback):
        def __init__(self, evaluation):
            super().__init__()
            self.finished_after_signal = False
            self.steps_after = 0

        def _on_step(self) -> bool:
            if self.n_calls == 40:
                os.kill(os.getpid(), signal.SIGINT)
                self.finished_after_signal = True   # the rest of a save would run here
            elif self.n_calls > 40:
                self.steps_after += 1
            return True

    made = []
    config = deep_merge(default_config("ppo"), yaml.safe_load(tiny_config(tmp_path, "ppo").read_text()))
    config["training"].update(timesteps=100_000, seed=0)
    before = signal.getsignal(signal.SIGINT)   # Python's default, or SIG_IGN under nohup
    result = train(config, tmp_path / "run", resuming=False, progress=False,
                   extra_callbacks=[lambda evaluation: made.append(SignalMidCallback(evaluation)) or made[-1]])
    assert made[0].finished_after_signal and made[0].steps_after <= 1
    assert result.status == "interrupted" and result.steps < 200
    assert signal.getsignal(signal.SIGINT) is before, "train() must restore the handler it found"
    replay = run("load_sb3.py", tmp_path / "run", "--episodes", 1)
    assert replay.returncode == 0, replay.stderr


def _layout(groups, channels, bounds=None):
    from training.warm_start import SpaceLayout

    n = sum(size for _, size in groups)
    high = np.ones(n) if bounds is None else np.asarray(bounds, dtype=float)
    return SpaceLayout(tuple(groups), -high, high, tuple(channels), 4 * len(channels))


def test_entry_maps_follow_groups_and_cpg_channels():
    """A forward-speed policy (μ, ω) grows into a planar-command one with a step direction:
    previous_action gains the new channel's 4 entries, the command keeps its forward entry."""
    from training.warm_start import WarmStartError, entry_maps

    src = _layout([("joint", 2), ("previous_action", 8), ("command", 1)], ("mu", "omega"))
    dst = _layout([("joint", 2), ("previous_action", 12), ("command", 3), ("heightmap", 2)],
                  ("mu", "omega", "step_direction"))
    maps = entry_maps(src, dst)
    np.testing.assert_array_equal(maps.obs, [0, 1, *range(2, 10), -1, -1, -1, -1, 10, -1, -1, -1, -1])
    np.testing.assert_array_equal(maps.act, [*range(8), -1, -1, -1, -1])
    assert maps.added_inputs == 8 and maps.added_actions == 4 and not maps.identity
    assert entry_maps(src, src).identity
    # A channel in the middle (foot_x_offset before foot_z_offset) maps by name, not by position.
    a = _layout([("previous_action", 12)], ("mu", "omega", "foot_z_offset"))
    b = _layout([("previous_action", 16)], ("mu", "omega", "foot_x_offset", "foot_z_offset"))
    np.testing.assert_array_equal(entry_maps(a, b).act, [*range(8), -1, -1, -1, -1, 8, 9, 10, 11])
    with pytest.raises(WarmStartError, match="observations lack the source's groups"):
        entry_maps(src, _layout([("joint", 2), ("previous_action", 8)], ("mu", "omega")))
    with pytest.raises(WarmStartError, match="drops the source's action channels"):
        entry_maps(b, a)
    with pytest.raises(WarmStartError, match="other bounds"):
        entry_maps(src, _layout(src.groups, src.channels, bounds=[1, 1, *[1] * 8, 2]))
    with pytest.raises(WarmStartError, match="entries in the source"):
        entry_maps(src, _layout([("joint", 3), ("previous_action", 8), ("command", 1)], ("mu", "omega")))


def test_remap_state_copies_carried_entries_and_zeroes_new_ones():
    import torch

    from training.warm_start import EntryMaps, WarmStartError, remap_state

    # 3 source inputs, 2 source actions; the target adds input 1' (between) and one action.
    maps = EntryMaps(obs=np.array([0, -1, 1, 2]), act=np.array([0, 1, -1]), n_source_obs=3, n_source_act=2)
    src = {"pi.0.weight": torch.arange(12.0).reshape(4, 3), "action_net.weight": torch.arange(8.0).reshape(2, 4),
           "action_net.bias": torch.tensor([1.0, 2.0]), "log_std": torch.tensor([-1.0, -2.0]),
           "q.0.weight": torch.arange(20.0).reshape(4, 5), "hidden.weight": torch.ones(4, 4)}
    dst = {"pi.0.weight": torch.full((4, 4), 7.0), "action_net.weight": torch.full((3, 4), 7.0),
           "action_net.bias": torch.full((3,), 0.5), "log_std": torch.full((3,), -0.3),
           "q.0.weight": torch.full((4, 7), 7.0), "hidden.weight": torch.zeros(4, 4)}
    out = remap_state(src, dst, maps)
    w = out["pi.0.weight"]
    assert torch.equal(w[:, [0, 2, 3]], src["pi.0.weight"]) and not w[:, 1].any()
    assert torch.equal(out["action_net.weight"][:2], src["action_net.weight"]) and not out["action_net.weight"][2].any()
    assert out["action_net.bias"].tolist() == [1.0, 2.0, 0.5] and np.allclose(out["log_std"].tolist(), [-1.0, -2.0, -0.3])
    q = out["q.0.weight"]  # SAC critic: observation then action columns
    assert torch.equal(q[:, [0, 2, 3, 4, 5]], src["q.0.weight"]) and not q[:, [1, 6]].any()
    assert torch.equal(out["hidden.weight"], src["hidden.weight"])
    with pytest.raises(WarmStartError, match="does not fit"):
        remap_state({"w": torch.zeros(4, 5)}, {"w": torch.zeros(4, 9)}, maps)


@pytest.mark.slow
def test_init_from_a_run_whose_observation_lacks_appended_groups(tmp_path):
    """A source without the ``foot_edges`` group starts a run that has it: the new inputs'
    weights are zero, so the policy acts as the source's; their normalisation starts at their bounds."""
    import torch
    from conftest import warm_started_pair
    from stable_baselines3 import PPO
    from stable_baselines3.common.vec_env import DummyVecEnv

    from utils.config import make_env_fn
    from training.warm_start import load_statistics, warm_start_maps

    cfg = yaml.safe_load(tiny_config(tmp_path, "ppo").read_text())
    cfg["env"].update(terrain="gaps", observation="heightmap", observation_options={"grid_x_m": [0.0, 0.3], "grid_y_m": [0.0]})
    edged = copy.deepcopy(cfg)
    edged["env"]["observation_options"]["foot_edges"] = True
    source, tuned, stdout = warm_started_pair(tmp_path, cfg, edged)
    assert "8 observation entries and 0 actions are new" in stdout
    a = PPO.load(source / "model.zip", device="cpu")
    b = PPO.load(tuned / "model.zip", device="cpu")
    n = a.observation_space.shape[0]
    assert b.observation_space.shape[0] == n + 8
    sa, sb = a.policy.state_dict(), b.policy.state_dict()
    for key in sa:
        if sa[key].shape == sb[key].shape:
            assert torch.equal(sa[key], sb[key]), key
        else:
            assert torch.equal(sb[key][:, :n], sa[key]) and not sb[key][:, n:].any(), key
    obs = np.random.default_rng(0).uniform(-1, 1, (5, n + 8)).astype(np.float32)
    np.testing.assert_allclose(a.predict(obs[:, :n], deterministic=True)[0], b.predict(obs, deterministic=True)[0],
                               atol=1e-6)
    venv = DummyVecEnv([make_env_fn(yaml.safe_load((tuned / "config.yaml").read_text()), 0, 0, None)])
    maps = warm_start_maps(source, yaml.safe_load((tuned / "config.yaml").read_text()))
    stats = load_statistics(source / "vecnormalize.pkl", venv, 0.99, maps)
    assert maps.added_inputs == 8
    np.testing.assert_allclose(stats.obs_rms.mean[n:], 0.5)  # foot_edges lie in [0, 1 m]
    np.testing.assert_allclose(stats.obs_rms.var[n:], 0.25 ** 2)
    venv.close()


def test_key_values_read_exponent_numbers_as_numbers():
    """``--hp learning_rate=2e-4`` is the number 0.0002 (YAML 1.1 alone reads the string "2e-4",
    which reached SB3 as a learning-rate schedule and failed an assert inside it)."""
    from utils.config import parse_key_values

    out = parse_key_values(["learning_rate=2e-4", "n=1E3", "gap=0.1,3e-1", "name=e5", "flag=true", "x=1.5"], "--hp")
    assert out == {"learning_rate": 2e-4, "n": 1000.0, "gap": (0.1, 0.3), "name": "e5", "flag": True, "x": 1.5}
    assert isinstance(out["learning_rate"], float)


@pytest.mark.slow
def test_init_from_a_narrower_swing_height_range_commands_the_same_swings(tmp_path):
    """A CPG policy trained with swing heights of 0-14 cm starts a config of 0-20 cm (and foot
    height shifts of ±8 cm, ±10 cm here): its actions are rescaled, so on the same states (the
    fed-back previous actions on the new scale) it commands the same swing heights and shifts in
    metres, with its noise scaled alike; the other channels act as before."""
    import torch
    from conftest import run_main
    from stable_baselines3 import PPO
    from stable_baselines3.common.vec_env import DummyVecEnv

    from training.warm_start import load_statistics, load_weights, warm_start_maps
    from utils.config import make_env_fn

    narrow = yaml.safe_load(tiny_config(tmp_path, "ppo").read_text())
    narrow["env"].update(motor_control_mode="CPG", action_options={"cpg_clearance_range_m": [0.0, 0.14],
                                                                    "cpg_foot_z_offset_m": 0.08})
    (tmp_path / "narrow.yaml").write_text(yaml.safe_dump(narrow))
    assert run_main("run_sb3.py", "--config", tmp_path / "narrow.yaml", "--timesteps", 128, "--out",
                    tmp_path / "source", "--no-progress").returncode == 0
    narrow = yaml.safe_load((tmp_path / "source" / "config.yaml").read_text())  # as the run saved it
    wide = copy.deepcopy(narrow)
    wide["env"]["action_options"].update(cpg_clearance_range_m=[0.0, 0.2], cpg_foot_z_offset_m=0.1)
    maps = warm_start_maps(tmp_path / "source", wide)
    assert maps.rescaled == ("clearance", "foot_z_offset")
    venv = DummyVecEnv([make_env_fn(wide, 0, 0, None)])
    stats = load_statistics(tmp_path / "source" / "vecnormalize.pkl", venv, 0.99, maps)
    hp = {k: v for k, v in wide["hyperparams"].items() if k != "policy"}
    model = PPO("MlpPolicy", stats, device="cpu", **hp)
    load_weights(model, tmp_path / "source" / "model.zip", PPO, "cpu", maps)
    source = PPO.load(tmp_path / "source" / "model.zip", device="cpu")
    source_stats = pickle.loads((tmp_path / "source" / "vecnormalize.pkl").read_bytes())
    channels = venv.envs[0].unwrapped.config.action.cpg_channels()
    clearance = slice(4 * channels.index("clearance"), 4 * channels.index("clearance") + 4)
    z_shift = slice(4 * channels.index("foot_z_offset"), 4 * channels.index("foot_z_offset") + 4)
    previous = venv.envs[0].unwrapped.observation_layout["previous_action"]

    rng = np.random.default_rng(3)
    raw = np.stack([make_env_fn(narrow, 0, s, None)().reset(seed=s)[0] for s in range(3)])
    raw[:, previous] = rng.uniform(-0.9, 0.9, (3, previous.stop - previous.start))
    here = raw.copy()
    block = here[:, previous]  # the previous actions on the new scale: 0.07 + 0.07 a = 0.1 + 0.1 b; 0.08 a = 0.1 b
    block[:, clearance] = 0.7 * raw[:, previous][:, clearance] - 0.3
    block[:, z_shift] = 0.8 * raw[:, previous][:, z_shift]
    here[:, previous] = block
    with torch.no_grad():
        mean_source = source.policy.get_distribution(
            source.policy.obs_to_tensor(source_stats.normalize_obs(raw))[0]).distribution.mean.numpy()
        mean_here = model.policy.get_distribution(
            model.policy.obs_to_tensor(stats.normalize_obs(here))[0]).distribution.mean.numpy()
    np.testing.assert_allclose(0.1 + 0.1 * mean_here[:, clearance], 0.07 + 0.07 * mean_source[:, clearance], atol=1e-5)
    np.testing.assert_allclose(0.1 * mean_here[:, z_shift], 0.08 * mean_source[:, z_shift], atol=1e-5)
    others = np.ones(mean_here.shape[1], bool)
    others[clearance] = others[z_shift] = False
    np.testing.assert_allclose(mean_here[:, others], mean_source[:, others], atol=1e-5)
    std_source, std_here = source.policy.log_std.exp().detach().numpy(), model.policy.log_std.exp().detach().numpy()
    np.testing.assert_allclose(std_here[clearance], 0.7 * std_source[clearance], rtol=1e-5)
    np.testing.assert_allclose(std_here[z_shift], 0.8 * std_source[z_shift], rtol=1e-5)
    venv.close()
