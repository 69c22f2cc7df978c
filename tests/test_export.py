"""export_policy.py: every shipped policy as ONNX + TorchScript + policy.json, and the parity the issue asks for."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
SHIPPED = sorted(p.name for p in (ROOT / "models").iterdir() if (p / "model.zip").is_file())

onnxruntime = pytest.importorskip("onnxruntime", reason='the deploy extra is not installed: pip install -e ".[deploy]"')


@pytest.mark.parametrize("name", SHIPPED)
@pytest.mark.filterwarnings("ignore:`torch.jit.load` is deprecated:DeprecationWarning")  # policy.pt is TorchScript
def test_export_matches_sb3_on_recorded_observations(tmp_path, name):
    """onnxruntime's actions equal SB3's predict(deterministic=True) on 300 observations the
    policy met in its replay env (3 s of walking; ``export_policy.py --check N`` takes more), to
    1e-5, and ``LoadedPolicy.act`` equals it exactly; TorchScript gives the same; policy.json's groups tile the observation and its channels
    the action. models/flat_sac covers SAC's tanh squashing and bounds."""
    import torch

    import export_policy
    from evaluation.replay import LoadedPolicy

    policy = LoadedPolicy(ROOT / "models" / name)
    assert export_policy.main([str(ROOT / "models" / name), "--out", str(tmp_path)]) == 0
    observations = export_policy.recorded_observations(policy, 300, seed=77)
    assert observations.shape[0] == 300 and np.isfinite(observations).all()
    assert export_policy.parity(policy, tmp_path / "policy.onnx", observations) <= 1e-5
    # LoadedPolicy.act's direct forward pass (every replay and evaluation) is SB3's predict to the bit.
    for obs in observations[::10]:
        predicted = policy.model.predict(policy.vecnorm.normalize_obs(obs[None, :])[0], deterministic=True)[0]
        acted = policy.act(obs)
        assert acted.dtype == predicted.dtype and np.array_equal(acted, predicted)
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
        # The env-side features a deployment must reproduce are named with their settings.
        action = policy.config["env"].get("action_options", {})
        assert d["cpg"]["env_side"] == {k: action[k] for k in ("heading_assist_gain_per_rad", "foothold_margin_m",
                                                                "swing_terrain_lift_max_m",
                                                                "cpg_cadence_stride_exponent") if action.get(k)}


def test_export_refuses_bad_input(tmp_path, capsys):
    import export_policy

    with pytest.raises(SystemExit) as missing:
        export_policy.main([str(tmp_path / "nope"), "--out", str(tmp_path / "o")])
    assert missing.value.code == 2 and "Traceback" not in capsys.readouterr().err
    foreign = tmp_path / "foreign"
    foreign.mkdir()
    (foreign / "policy.onnx").write_text("someone else's")
    with pytest.raises(SystemExit) as refused:
        export_policy.main([str(ROOT / "models" / "flat"), "--out", str(foreign)])
    assert refused.value.code == 2 and "nothing is overwritten" in capsys.readouterr().err
    assert (foreign / "policy.onnx").read_text() == "someone else's"
