"""Auto-decoder training, code whitening, latent fitting, controls and model files."""

from __future__ import annotations

import json
import re
from dataclasses import replace

import numpy as np
import pytest
import torch

from clothwild.cloth.anchors import anny_anchor_indices
from clothwild.cloth.controls import SemanticControls, fit_inverse, param_encoder
from clothwild.cloth.decoder import ClothDecoder, DecoderWidths, encode_offsets
from clothwild.cloth.train import (
    DEFAULT_EXTENSIONS,
    ExtensionConfig,
    GarmentSet,
    TrainConfig,
    batched_forward,
    build_garment_set,
    code_forward,
    default_train_config,
    fit_code,
    query_features,
    shell_target,
    train_cloth_model,
    train_decoder,
    whiten_codes,
)
from clothwild.cloth.trained import TrainedClothAssets, write_checksums
from clothwild.errors import AssetError

TINY = DecoderWidths(cloth=8, query=(8, 16), trunk=(16, 16, 16, 8))


@pytest.fixture(scope="module")
def tiny_set(anny_body):
    anchors = anny_anchor_indices(anny_body, "pants")
    return build_garment_set(anny_body, "pants", 4, 1024, seed=3, anchor_index=anchors)


def test_garment_set_is_deterministic_and_seeds_differ(anny_body, tiny_set):
    anchors = anny_anchor_indices(anny_body, "pants")
    again = build_garment_set(anny_body, "pants", 4, 1024, seed=3, anchor_index=anchors)
    assert torch.equal(again.points, tiny_set.points)
    assert torch.equal(again.targets, tiny_set.targets)
    other = build_garment_set(anny_body, "pants", 2, 256, seed=4, anchor_index=anchors)
    assert not np.allclose(other.params, tiny_set.params[:2])
    assert tiny_set.anchors.shape == (4, 500, 3)
    # targets: the shifted, clamped unsigned distance
    assert float(tiny_set.targets.min()) >= 0.0002 - 0.006 - 1e-7
    assert float(tiny_set.targets.max()) <= 0.1 + 1e-7
    assert float((tiny_set.targets < 0.0002).float().mean()) > 0.2  # many samples in the shell


def test_shell_target():
    udf = np.array([0.0, 0.006, 0.2])
    np.testing.assert_allclose(shell_target(udf, "uppercloth"), [0.0003 - 0.006, 0.0003, 0.1])


def test_batched_forward_equals_the_network():
    torch.manual_seed(0)
    dec = ClothDecoder(6, 12, 20, TINY)
    pts = torch.randn(3, 7, 3) * 0.3
    anchors = torch.randn(3, 20, 3) * 0.3
    z = torch.randn(3, 18)
    ref = dec(z[:, :6], z[:, 6:], encode_offsets(pts, anchors))
    out = batched_forward(dec, pts, anchors, z[:, :6], z[:, 6:])
    torch.testing.assert_close(out, ref, atol=1e-5, rtol=0)


def test_query_features_then_code_forward_is_the_batched_forward():
    # the code fits run the query branch once and the rest per step: the same numbers, and
    # the codes' gradients flow through the rest alone
    torch.manual_seed(2)
    dec = ClothDecoder(6, 12, 20, TINY)
    pts, anchors = torch.randn(2, 9, 3) * 0.3, torch.randn(2, 20, 3) * 0.3
    z = torch.randn(2, 18, requires_grad=True)
    feats = query_features(dec, pts, anchors)
    assert feats.shape == (2, 9, TINY.query[1])
    split = code_forward(dec, feats, z[:, :6], z[:, 6:])
    torch.testing.assert_close(split, batched_forward(dec, pts, anchors, z[:, :6], z[:, 6:]),
                               atol=0, rtol=0)
    (g_split,) = torch.autograd.grad(split.sum(), z)
    (g_full,) = torch.autograd.grad(batched_forward(dec, pts, anchors, z[:, :6],
                                                    z[:, 6:]).sum(), z)
    torch.testing.assert_close(g_split, g_full, atol=0, rtol=0)


def test_whitening_is_exact():
    torch.manual_seed(1)
    dec = ClothDecoder(6, 12, 20, TINY)
    codes = torch.randn(30, 18) * 0.2 + 0.5
    new, u, mu, sigma = whiten_codes(dec, codes)
    torch.testing.assert_close(u.mean(0), torch.zeros(18), atol=1e-5, rtol=0)
    torch.testing.assert_close(u.std(0), torch.ones(18), atol=1e-5, rtol=0)
    pts, anchors = torch.randn(30, 5, 3), torch.randn(30, 20, 3)
    a = batched_forward(dec, pts, anchors, codes[:, :6], codes[:, 6:])
    b = batched_forward(new, pts, anchors, u[:, :6], u[:, 6:])
    torch.testing.assert_close(a, b, atol=1e-5, rtol=0)


def test_training_lowers_the_loss(tiny_set, tmp_path):
    cfg = TrainConfig(garment="pants", widths=TINY, n_garments=4, samples_per_garment=1024,
                      steps=40, garments_per_step=2, points_per_garment=256)
    full = train_decoder(tiny_set, cfg, checkpoint=tmp_path / "p.pt", checkpoint_every=20)
    first, last = full.history[0]["l1_mm"], full.history[-1]["l1_mm"]
    assert last < 0.7 * first
    assert torch.load(tmp_path / "p.pt", weights_only=True)["step"] == 40
    with pytest.raises(ValueError, match="different training config"):
        train_decoder(tiny_set, replace(cfg, lr=0.5), checkpoint=tmp_path / "p.pt")


def _stop_at(step: int, n: int) -> None:
    if step == n:
        raise KeyboardInterrupt(f"stopped at step {n}")


def test_interrupted_training_resumes_to_the_same_weights(tiny_set, tmp_path):
    cfg = TrainConfig(garment="pants", widths=TINY, n_garments=4, samples_per_garment=1024,
                      steps=30, garments_per_step=2, points_per_garment=128)
    straight = train_decoder(tiny_set, cfg)
    ckpt = tmp_path / "c.pt"
    import time

    def slow_then_stop(step: int, _loss: float) -> None:
        time.sleep(0.15 if step <= 10 else 0.0)  # the first ten steps take >= 1.5 s
        _stop_at(step, 15)

    with pytest.raises(KeyboardInterrupt, match="stopped at step 15"):
        train_decoder(tiny_set, cfg, checkpoint=ckpt, checkpoint_every=10,
                      on_step=slow_then_stop)
    saved = torch.load(ckpt, weights_only=True)
    assert saved["step"] == 10 and saved["elapsed_s"] >= 1.5
    resumed = train_decoder(tiny_set, cfg, checkpoint=ckpt, checkpoint_every=10)
    assert torch.equal(resumed.codes, straight.codes)
    # the optimisation seconds go on from the first run's (they restarted at 0, so the
    # card's train time of a resumed model counted its last run only)
    assert resumed.history[-1]["elapsed_s"] >= saved["elapsed_s"] >= 1.5
    assert [h["step"] for h in resumed.history] == [h["step"] for h in straight.history]
    for a, b in zip(straight.decoder.state_dict().values(),
                    resumed.decoder.state_dict().values(), strict=True):
        assert torch.equal(a, b)


def test_fit_code_recovers_a_training_garment(tiny_set):
    cfg = TrainConfig(garment="pants", widths=TINY, n_garments=4, samples_per_garment=1024,
                      steps=150, garments_per_step=4, points_per_garment=256, lambda_param=0)
    st = train_decoder(tiny_set, cfg)
    z = fit_code(st.decoder, tiny_set.points[1], tiny_set.targets[1], tiny_set.anchors[1],
                 steps=150, lr=0.01)

    def err(code):
        with torch.no_grad():
            p = batched_forward(st.decoder, tiny_set.points[1:2], tiny_set.anchors[1:2],
                                code[None, :6], code[None, 6:])
        return float((p - tiny_set.targets[1:2]).abs().mean())

    assert err(z) <= err(st.codes[1]) * 1.05 + 1e-4
    for bad in (0, -1, 2.5, True):  # steps=0 failed with an UnboundLocalError
        with pytest.raises(ValueError, match="steps: expected a positive integer"):
            fit_code(st.decoder, tiny_set.points[1], tiny_set.targets[1],
                     tiny_set.anchors[1], steps=bad)
    with pytest.raises(ValueError, match="n_starts: expected a positive integer"):
        fit_code(st.decoder, tiny_set.points[1], tiny_set.targets[1], tiny_set.anchors[1],
                 n_starts=0)
    assert err(z) < err(torch.zeros(18))


def _pants_controls(garments: int, steps: int) -> SemanticControls:
    """Semantic controls of the pants fitted to ``garments`` random parameter sets."""
    torch.manual_seed(0)
    params = torch.rand(garments, 3)
    enc = param_encoder(3, 18)
    with torch.no_grad():
        codes = enc(params)
    mu, sigma = codes.mean(0), codes.std(0)
    inv = fit_inverse((codes - mu) / sigma, params, steps=steps)
    return SemanticControls("pants", enc, inv, mu, sigma, 6)


def test_semantic_controls_round_trip_and_errors():
    ctl = _pants_controls(64, 800)
    code = ctl.code(length=0.8, flare=0.2)
    assert code.shape == (18,)
    back = ctl.params(code)
    assert set(back) == {"length", "looseness", "flare"}
    assert back["length"] == pytest.approx(0.8, abs=0.1)
    z_cut, z_style = ctl.split(code)
    assert z_cut.shape == (6,) and z_style.shape == (12,)
    again = SemanticControls.from_state("pants", ctl.state())
    torch.testing.assert_close(again.code(length=0.8, flare=0.2), code)
    with pytest.raises(ValueError, match="unknown pants parameter"):
        ctl.code(sleeve_length=0.2)


def test_train_cloth_model_writes_a_verified_model_folder(anny_body, tmp_path):
    cfg = TrainConfig(garment="shoes", widths=TINY, n_garments=3, samples_per_garment=512,
                      steps=6, garments_per_step=2, points_per_garment=128)
    out = tmp_path / "model"
    summary = train_cloth_model(anny_body, out, ("shoes",), {"shoes": cfg}, progress=False)
    assert set(summary) == {"shoes"}
    assert (out / "shoes.pt").exists() and (out / "checksums.json").exists()
    log = [json.loads(line) for line in (out / "train.log").read_text().splitlines()]
    assert log[-1]["garment"] == "shoes" and log[-1]["history"]
    assets = TrainedClothAssets(out)
    assert assets.available() == ("shoes",)
    dec = assets.decoder("shoes")
    assert dec.widths == TINY and dec.n_z_style == 4 and dec.num_anchors == 100
    assert assets.anchor_index("shoes").shape == (100,)
    assert assets.lipschitz("shoes") > 0
    assert assets.controls("shoes").code(height=0.5).shape == (4,)
    # A second call skips the finished garment.
    assert train_cloth_model(anny_body, out, ("shoes",), {"shoes": cfg}, progress=False) == {}
    # Tampering is refused.
    data = bytearray((out / "shoes.pt").read_bytes())
    data[-10] ^= 0xFF
    (out / "shoes.pt").write_bytes(bytes(data))
    with pytest.raises(AssetError, match="checksum mismatch"):
        TrainedClothAssets(out).decoder("shoes")
    (out / "shoes.pt").write_bytes(bytes(data[: len(data) // 2]))  # truncated
    write_checksums(out)  # re-signed, but the content is not a model file
    with pytest.raises(AssetError, match="shoes.pt"):
        TrainedClothAssets(out).decoder("shoes")
    (out / "checksums.json").write_text("{}")
    with pytest.raises(AssetError, match="not listed"):
        TrainedClothAssets(out).decoder("shoes")
    with pytest.raises(AssetError, match="no coat decoder"):
        TrainedClothAssets(out).decoder("coat")


def test_extension_stage_keeps_the_first_stage_and_its_whitening(anny_body, tiny_set, tmp_path):
    ext = ExtensionConfig(ranges=(("length", 0.0, 0.1),), n_garments=2, steps=30, lr=1e-3)
    cfg = TrainConfig(garment="pants", widths=TINY, n_garments=4, samples_per_garment=1024,
                      steps=20, garments_per_step=2, points_per_garment=128, extension=ext)
    with pytest.raises(ValueError, match="one stage"):
        train_decoder(tiny_set, cfg)
    first = train_decoder(tiny_set, cfg.first_stage())
    anchors = anny_anchor_indices(anny_body, "pants")
    extra = build_garment_set(anny_body, "pants", 2, 1024, seed=11, anchor_index=anchors,
                              ranges=ext.range_map())
    assert (extra.params[:, 0] <= 0.1).all()
    joined = GarmentSet.concat(tiny_set, extra)
    assert len(joined) == 6 and joined.params.shape == (6, 3)
    stage = cfg.extension_stage()
    assert stage.extension is None and stage.steps == 30 and stage.n_garments == 6
    ckpt = tmp_path / "ext.pt"
    with pytest.raises(KeyboardInterrupt, match="stopped at step 15"):
        train_decoder(joined, stage, checkpoint=ckpt, checkpoint_every=10, init=first,
                      on_step=lambda s, _loss: _stop_at(s, 15))
    out = train_decoder(joined, stage, checkpoint=ckpt, checkpoint_every=10, init=first)
    straight = train_decoder(joined, stage, init=first)
    torch.testing.assert_close(out.codes, straight.codes)  # resumable like stage 1
    # the first stage's codes are frozen; the new ones moved from their nearest-parameter start
    torch.testing.assert_close(out.codes[:4], first.codes, rtol=0, atol=0)
    nearest = ((extra.params[:, None] - tiny_set.params[None]) ** 2).sum(-1).argmin(1)
    assert not torch.allclose(out.codes[4:], first.codes[nearest])
    # the decoder changed, and the first stage's decoder was left alone
    assert not torch.equal(out.decoder.fc4.bias, first.decoder.fc4.bias)
    assert first.decoder.training is False
    # whitening by the first stage's codes: the same mu / sigma as the first stage alone
    _, u, mu, sigma = whiten_codes(out.decoder, out.codes, out.codes[:4])
    _, _, mu1, sigma1 = whiten_codes(first.decoder, first.codes)
    torch.testing.assert_close(mu, mu1)
    torch.testing.assert_close(sigma, sigma1)
    assert u.shape == (6, 18)
    with pytest.raises(ValueError, match="more garments"):
        train_decoder(tiny_set, stage, init=first)
    with pytest.raises(ValueError, match="cannot join"):
        GarmentSet.concat(tiny_set, build_garment_set(anny_body, "pants", 1, 512, seed=2,
                                                      anchor_index=anchors))


def test_default_configs_extend_the_coat_only():
    coat = default_train_config("coat")
    assert coat.extension is DEFAULT_EXTENSIONS["coat"]
    assert coat.extension.range_map() == {"sleeve_length": (0.0, 0.4)}
    assert default_train_config("pants").extension is None
    assert default_train_config("coat", steps=7).steps == 7
    d = coat.to_dict()
    assert d["extension"]["ranges"] == [["sleeve_length", 0.0, 0.4]]
    assert "extension" not in coat.first_stage().to_dict()
    assert json.loads(json.dumps(d)) == d


def test_a_budget_scales_the_extension_stage_too():
    """``--steps`` / ``--n-garments`` made the coat's first stage short and small and left
    its extension at 2500 steps on 96 garments."""
    coat = default_train_config("coat")  # 5000 steps, 256 garments; extension 2500, 96
    small = coat.with_budget(steps=100, n_garments=16)
    assert (small.steps, small.n_garments) == (100, 16)
    assert (small.extension.steps, small.extension.n_garments) == (50, 6)
    assert small.extension.ranges == coat.extension.ranges
    tiny = coat.with_budget(steps=1, n_garments=2)
    assert (tiny.extension.steps, tiny.extension.n_garments) == (1, 1)
    assert coat.with_budget() == coat
    assert default_train_config("pants").with_budget(steps=9).extension is None


def test_cached_data_of_other_settings_is_refused(anny_body, tmp_path):
    """``data-{g}.pt`` was reused whatever it was made with (another ``--n-garments``
    trained on the old garments); now its settings are stored and checked, and an older
    file without them by what its arrays show."""
    cfg = TrainConfig(garment="shoes", widths=TINY, n_garments=2, samples_per_garment=256,
                      steps=2, garments_per_step=2, points_per_garment=64)
    anchors = anny_anchor_indices(anny_body, "shoes")
    data = build_garment_set(anny_body, "shoes", 2, 256, seed=0, anchor_index=anchors)
    assert data.settings == {"n_garments": 2, "samples_per_garment": 256, "seed": 0,
                             "ranges": None}
    out = tmp_path / "m"
    out.mkdir()
    data.save(out / "data-shoes.pt")
    assert GarmentSet.load(out / "data-shoes.pt").settings == data.settings
    for other, needle in ((replace(cfg, n_garments=3), "n_garments 2 (asked for 3)"),
                          (replace(cfg, seed=4), "seed 0 (asked for 4)"),
                          (replace(cfg, samples_per_garment=128),
                           "samples_per_garment 256 (asked for 128)")):
        with pytest.raises(ValueError, match=re.escape(f"{out / 'data-shoes.pt'}: training "
                                                       "data made with other settings: ")
                           + f".*{re.escape(needle)}.*remove it"):
            train_cloth_model(anny_body, out, ("shoes",), {"shoes": other}, progress=False)
    assert not (out / "shoes.pt").exists()
    data.settings = None  # as written before the settings were stored
    data.save(out / "data-shoes.pt")
    with pytest.raises(ValueError, match=re.escape("n_garments 2 (asked for 3)")):
        train_cloth_model(anny_body, out, ("shoes",), {"shoes": replace(cfg, n_garments=3)},
                          progress=False)
    train_cloth_model(anny_body, out, ("shoes",), {"shoes": cfg}, progress=False)  # same
    assert (out / "shoes.pt").exists()
    ext = ExtensionConfig(ranges=(("height", 0.0, 0.1),), n_garments=1, steps=1)
    extra = build_garment_set(anny_body, "shoes", 1, 256, seed=5, anchor_index=anchors,
                              ranges=ext.range_map())
    assert extra.settings["ranges"] == [["height", 0.0, 0.1]]
    with pytest.raises(ValueError, match="garment 'shoes' \\(asked for 'pants'\\)"):
        extra.check_made_with(out / "x.pt", "pants", 1, 256, 5, ext.range_map())
    with pytest.raises(ValueError, match="ranges"):
        extra.check_made_with(out / "x.pt", "shoes", 1, 256, 5, None)


def test_train_cloth_model_runs_the_extension_stage(anny_body, tmp_path):
    ext = ExtensionConfig(ranges=(("height", 0.0, 0.1),), n_garments=2, steps=4)
    cfg = TrainConfig(garment="shoes", widths=TINY, n_garments=3, samples_per_garment=512,
                      steps=6, garments_per_step=2, points_per_garment=128, extension=ext)
    out = tmp_path / "model"
    # a cached data file made with other anchors (an older anchor choice): both stages
    # and the written model use the anchors the data was made with
    other = anny_anchor_indices(anny_body, "shoes")[::-1].copy()
    out.mkdir()
    build_garment_set(anny_body, "shoes", 3, 512, seed=0,
                      anchor_index=other).save(out / "data-shoes.pt")
    assert np.array_equal(GarmentSet.load(out / "data-shoes.pt").anchor_index, other)
    train_cloth_model(anny_body, out, ("shoes",), {"shoes": cfg}, progress=False)
    for name in ("data-shoes.pt", "data-shoes-extension.pt", "ckpt-shoes.pt",
                 "ckpt-shoes-extension.pt"):
        assert (out / name).exists(), name
    extra = GarmentSet.load(out / "data-shoes-extension.pt")
    assert len(extra) == 2 and (extra.params[:, 0] <= 0.1).all()
    log = json.loads((out / "train.log").read_text().splitlines()[-1])
    assert len(log["history"]) and len(log["extension_history"])
    assert np.array_equal(extra.anchor_index, other)
    assets = TrainedClothAssets(out)
    assert np.array_equal(assets.anchor_index("shoes"), other)
    assert assets.train_config("shoes")["extension"]["steps"] == 4
    m = assets.metrics("shoes")
    assert m["optimise_s"] > 0 and m["extension_optimise_s"] > 0
    from clothwild.cloth.model_card import model_card

    card = model_card(out)
    assert "| shoes | " in card and "| 6 + 4 |" in card
    assert "adds 2 garments with `height` in [0, 0.1], 4 steps" in card
    # the codes are whitened by the first stage's: its codes have mean 0 in the shipped space
    first = torch.load(out / "ckpt-shoes.pt", weights_only=True)["codes"]
    ctl = assets.controls("shoes")
    torch.testing.assert_close(ctl.mu, first.mean(0))
    torch.testing.assert_close(ctl.sigma, first.std(0))


def test_a_data_file_without_its_anchor_index_is_checked(anny_body, tmp_path):
    cfg = TrainConfig(garment="shoes", widths=TINY, n_garments=2, samples_per_garment=256,
                      steps=2, garments_per_step=2, points_per_garment=64)
    anchors = anny_anchor_indices(anny_body, "shoes")
    for name, index, ok in (("same", anchors, True), ("other", anchors[::-1].copy(), False)):
        out = tmp_path / name
        out.mkdir()
        data = build_garment_set(anny_body, "shoes", 2, 256, seed=0, anchor_index=index)
        data.anchor_index = None  # as written before the index was stored
        data.save(out / "data-shoes.pt")
        if ok:
            train_cloth_model(anny_body, out, ("shoes",), {"shoes": cfg}, progress=False)
            assert np.array_equal(TrainedClothAssets(out).anchor_index("shoes"), anchors)
        else:
            with pytest.raises(ValueError, match="data-shoes.pt: its anchors are not"):
                train_cloth_model(anny_body, out, ("shoes",), {"shoes": cfg}, progress=False)
            assert not (out / "shoes.pt").exists()


def test_a_new_run_uses_the_shipped_anchors(anny_body):
    from clothwild.cloth.train import default_anchor_index

    shipped = TrainedClothAssets()
    for g in ("coat", "shoes"):
        assert np.array_equal(default_anchor_index(anny_body, g), shipped.anchor_index(g))
    # the shipped coat's anchors are not what the current picker chooses
    assert not np.array_equal(default_anchor_index(anny_body, "coat"),
                              anny_anchor_indices(anny_body, "coat"))


def test_training_settings_are_checked():
    """One garment has no code spread to whiten by (its model was all NaN); a step count,
    rate or weight out of range is named."""
    for bad, needle in (({"n_garments": 1}, "n_garments: expected at least 2"),
                        ({"steps": 0}, "steps: expected a positive integer"),
                        ({"garments_per_step": 2.5}, "garments_per_step: expected a positive"),
                        ({"lr": float("nan")}, "lr: expected a finite number > 0"),
                        ({"lr_latent": -1.0}, "lr_latent: expected a finite number > 0"),
                        ({"lambda_z": -1e-3}, "lambda_z: expected a finite number >= 0"),
                        ({"garment": "hat"}, "unknown garment 'hat'")):
        with pytest.raises(ValueError, match=needle):
            TrainConfig(**{"garment": "pants", **bad})
    TrainConfig(garment="pants", n_garments=2, lambda_z=0.0, lambda_param=0.0)


def test_a_model_with_nan_values_is_not_written():
    """A diverged training (NaN in a weight or a control) is refused before any bytes."""
    from clothwild.cloth.trained import garment_file_bytes

    ctl = _pants_controls(16, 5)
    dec = ClothDecoder(6, 12, 10, TINY)
    anchors = np.arange(10)
    assert garment_file_bytes("pants", dec, anchors, 1.0, 0.01, ctl, {}, {})  # finite: fine
    with pytest.raises(ValueError, match="pants: the trained model holds NaN or inf values "
                                         r"\(its Lipschitz bound\)"):
        garment_file_bytes("pants", dec, anchors, float("nan"), 0.01, ctl, {}, {})
    with torch.no_grad():
        next(iter(dec.parameters())).fill_(float("nan"))
    with pytest.raises(ValueError, match="pants: the trained model holds NaN"):
        garment_file_bytes("pants", dec, anchors, 1.0, 0.01, ctl, {}, {})
    bad_ctl = SemanticControls("pants", ctl.encoder, ctl.inverse, ctl.mu * float("nan"),
                               ctl.sigma, 6)
    with pytest.raises(ValueError, match=r"controls\.mu"):
        garment_file_bytes("pants", ClothDecoder(6, 12, 10, TINY), anchors, 1.0, 0.01,
                           bad_ctl, {}, {})


def test_damaged_training_files_are_named(tiny_set, tmp_path):
    """A truncated garment data file or checkpoint is an AssetError naming it (it was
    torch's traceback), and one of another layout too."""
    data = tmp_path / "data-pants.pt"
    tiny_set.save(data)
    assert GarmentSet.load(data).garment == "pants"
    data.write_bytes(data.read_bytes()[:100])
    with pytest.raises(AssetError, match="data-pants.pt: not a readable garment data file"):
        GarmentSet.load(data)
    torch.save({"garment": "pants"}, data)
    with pytest.raises(AssetError, match="data-pants.pt: not a garment data file.*KeyError"):
        GarmentSet.load(data)
    cfg = TrainConfig(garment="pants", widths=TINY, n_garments=4, samples_per_garment=1024,
                      steps=2, garments_per_step=2, points_per_garment=64)
    ckpt = tmp_path / "ckpt-pants.pt"
    torch.save({"config": cfg.to_dict()}, ckpt)
    with pytest.raises(AssetError, match="ckpt-pants.pt: not a cloth-model training checkpoint"):
        train_decoder(tiny_set, cfg, checkpoint=ckpt)
    ckpt.write_bytes(b"PK\x03\x04 truncated")
    with pytest.raises(AssetError, match="ckpt-pants.pt: not a readable cloth-model training"):
        train_decoder(tiny_set, cfg, checkpoint=ckpt)


def test_cloth_train_config_is_the_commands_settings():
    """``cloth_train_config``: the shipped settings at the asked widths, budget, stage and
    prior; what ``train cloth-model`` trains with."""
    from clothwild.cloth.decoder import DecoderWidths
    from clothwild.cloth.train import NARROW_WIDTHS, cloth_train_config, default_train_config

    assert cloth_train_config("coat") == default_train_config("coat", widths=NARROW_WIDTHS,
                                                              seed=0)
    c = cloth_train_config("coat", widths="official", seed=3, steps=10, n_garments=4,
                           extension=False, lambda_z=0.5)
    assert c.widths == DecoderWidths() and c.seed == 3 and c.lambda_z == 0.5
    assert c.extension is None and c.steps == 10 and c.n_garments == 4
    with_ext = cloth_train_config("coat", steps=10)
    assert with_ext.extension is not None and with_ext.steps == 10
    with pytest.raises(ValueError, match="widths: expected 'narrow' or 'official'"):
        cloth_train_config("coat", widths="wide")


def test_frozen_weights_restores_every_flag_also_on_an_error():
    import pytest
    import torch

    from clothwild.cloth.train import frozen_weights

    a, b = torch.nn.Linear(2, 2), torch.nn.Linear(2, 1)
    b.bias.requires_grad_(False)  # already frozen: stays so
    with frozen_weights(a, b):
        assert not any(p.requires_grad for m in (a, b) for p in m.parameters())
    assert a.weight.requires_grad and a.bias.requires_grad and b.weight.requires_grad
    assert not b.bias.requires_grad
    with pytest.raises(RuntimeError, match="inside"), frozen_weights(a):
        assert not a.weight.requires_grad
        raise RuntimeError("inside")
    assert a.weight.requires_grad and a.bias.requires_grad
