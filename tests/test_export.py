"""export_policy.py: every shipped policy as ONNX + TorchScript + policy.json, and the parity the issue asks for."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
SHIPPED = sorted(p.name for p in (ROOT / "models").iterdir() if (p / "model.zip").is_file())

onnxruntime = pytest.importorskip("onnxruntime", reason='the deploy extra is not installed: pip install -e ".[deploy]"')


@pytest.mark.parametrize("name", SHIPPED)
def test_export_matches_sb3_on_1000_recorded_observations(tmp_path, name):
    """onnxruntime's actions equal SB3's predict(deterministic=True) on 1,000 observations the
    policy met in its replay env, to 1e-5; TorchScript gives the same; policy.json's groups tile
    the observation and its channels the action."""
    import torch

    import export_policy
    from utils.evaluation import LoadedPolicy

    policy = LoadedPolicy(ROOT / "models" / name)
    assert export_policy.main([str(ROOT / "models" / name), "--out", str(tmp_path)]) == 0
    observations = export_policy.recorded_observations(policy, 1000, seed=77)
    assert observations.shape[0] == 1000 and np.isfinite(observations).all()
    assert export_policy.parity(policy, tmp_path / "policy.onnx", observations) <= 1e-5
    scripted = torch.jit.load(str(tmp_path / "policy.pt"))
    session = onnxruntime.InferenceSession(str(tmp_path / "policy.onnx"), providers=["CPUExecutionProvider"])
    with torch.no_grad():
        np.testing.assert_allclose(scripted(torch.as_tensor(observations)).numpy(),
                                   session.run(["action"], {"observation": observations})[0], atol=1e-5)
    d = json.loads((tmp_path / "policy.json").read_text())
    groups = d["observation"]["groups"]
    assert groups[0]["start"] == 0 and groups[-1]["stop"] == d["observation"]["size"] == observations.shape[1]
    assert all(a["stop"] == b["start"] for a, b in zip(groups, groups[1:]))
    assert [c["index"] for c in d["action"]["channels"]] == list(range(d["action"]["size"]))
    assert d["control"]["control_dt_s"] == pytest.approx(0.01) and len(d["control"]["joint_order"]) == 12
    if d["action"]["mode"] == "CPG":
        assert d["cpg"]["gait"] == "trot"


def test_export_of_a_sac_policy_squashes_like_predict(tmp_path):
    """A (tiny, briefly trained) SAC run: the graph applies tanh and the bounds as SB3 does."""
    import yaml

    cfg = tmp_path / "sac.yaml"
    cfg.write_text(yaml.safe_dump({"env": {"max_episode_steps": 60}, "training": {"n_envs": 1, "checkpoint_freq": 1000,
                                   "eval_freq": 1000, "eval_episodes": 1},
                                   "hyperparams": {"learning_starts": 50, "buffer_size": 1000, "batch_size": 32,
                                                   "policy_kwargs": {"net_arch": [16, 16]}}}))
    run = tmp_path / "run"
    proc = subprocess.run([sys.executable, "run_sb3.py", "--algo", "sac", "--config", str(cfg), "--timesteps", "200",
                           "--out", str(run), "--no-progress"], cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    proc = subprocess.run([sys.executable, "export_policy.py", str(run), "--out", str(tmp_path / "exp"), "--check",
                           "200"], cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    assert "parity over 200" in proc.stdout


def test_export_refuses_bad_input(tmp_path):
    missing = subprocess.run([sys.executable, "export_policy.py", str(tmp_path / "nope"), "--out", str(tmp_path / "o")],
                             cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert missing.returncode == 2 and "Traceback" not in missing.stderr
    foreign = tmp_path / "foreign"
    foreign.mkdir()
    (foreign / "policy.onnx").write_text("someone else's")
    refused = subprocess.run([sys.executable, "export_policy.py", str(ROOT / "models" / "flat"), "--out", str(foreign)],
                             cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert refused.returncode == 2 and "nothing is overwritten" in refused.stderr
    assert (foreign / "policy.onnx").read_text() == "someone else's"
