"""The gender head refit: logistic regression on frozen features, folded into the layer."""

from __future__ import annotations

import json

import numpy as np
import pytest
import torch

from clothwild.train.heads import GenderHeadConfig, fit_gender_head


def _features(n: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    fixed = np.random.default_rng(99)  # the same feature scales and offsets for every draw
    scale, offset = fixed.uniform(0.01, 50, 12), fixed.normal(0, 100, 12)
    scale[3] = 7.0
    rng = np.random.default_rng(seed)
    g = rng.integers(0, 2, n)
    x = rng.normal(0, 1, (n, 12)) * scale + offset
    x[:, 3] += np.where(g == 1, 4.0, -4.0) * 7.0  # feature 3 (scale 7) tells the gender
    return x.astype(np.float32), g


def test_fit_recovers_a_separable_gender_in_raw_feature_coordinates() -> None:
    x, g = _features(400, 0)
    w, b = fit_gender_head(x, g, l2=1e-4)
    assert w.shape == (2, 12) and b.shape == (2,) and w.dtype == torch.float32
    pred = (torch.from_numpy(x) @ w.T + b).argmax(1).numpy()
    assert (pred == g).mean() > 0.99
    xt, gt = _features(400, 1)  # held out
    assert ((torch.from_numpy(xt) @ w.T + b).argmax(1).numpy() == gt).mean() > 0.97
    # the standardisation is folded in: one informative weight dominates
    d = (w[1] - w[0]).abs()
    assert int(d.argmax()) == 3


def test_fit_ignores_unknown_gender_and_checks_input() -> None:
    x, g = _features(200, 2)
    g2 = g.copy()
    g2[:50] = -1
    w_all, _ = fit_gender_head(x[50:], g[50:])
    w_unk, _ = fit_gender_head(x, g2)
    torch.testing.assert_close(w_all, w_unk)
    with pytest.raises(ValueError, match="both genders"):
        fit_gender_head(x, np.zeros(200, dtype=np.int64))
    with pytest.raises(ValueError, match=r"\(N, F\)"):
        fit_gender_head(x[:10], g)
    with pytest.raises(ValueError, match="l2"):
        GenderHeadConfig(l2=-1)


def test_refit_changes_only_the_gender_head_cli(tiny_synth, tmp_path, capsys) -> None:
    from clothwild.cli import main
    from clothwild.net.clothnet import ClothNet, ClothNetConfig
    from clothwild.train.loop import load_clothnet_weights, save_clothnet_weights

    torch.manual_seed(0)
    net = ClothNet(ClothNetConfig(backbone="efficientnet_lite0"))
    init = save_clothnet_weights(tmp_path / "init.pt", net)
    out = tmp_path / "refit"
    code = main(["train", "gender-head", "--init", str(init), "-o", str(out),
                 "--data", f"synthetic:{tiny_synth}:val", "--val", f"{tiny_synth}:val",
                 "--workers", "0"])
    assert code == 0, capsys.readouterr().err
    doc = json.loads((out / "gender_head.json").read_text())
    assert doc["people"] == 8 and doc["train_acc_after"] == 1.0  # 8 people, 1280 features
    assert doc["val_acc_after"] == doc["train_acc_after"]  # the same people here
    new = load_clothnet_weights(out / "clothnet.pt").state_dict()
    old = net.state_dict()
    changed = {k for k in old if not torch.equal(old[k], new[k])}
    assert changed == {"cloth_net.gender_cls_layer.0.weight", "cloth_net.gender_cls_layer.0.bias"}


def test_refit_bad_input_writes_nothing(tiny_synth, tmp_path, capsys) -> None:
    from clothwild.cli import main

    out = tmp_path / "bad"
    assert main(["train", "gender-head", "-o", str(out), "--data",
                 f"synthetic:{tiny_synth}:val"]) == 2
    assert "--init" in capsys.readouterr().err
    assert main(["train", "gender-head", "-o", str(out), "--init", str(tmp_path / "no.pt"),
                 "--data", f"synthetic:{tiny_synth}:val"]) == 2
    assert "no.pt" in capsys.readouterr().err
    assert not out.exists()
