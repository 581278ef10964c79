"""The cloth-model commands (train, render) and garment controls in parameter files."""

from __future__ import annotations

import json

import numpy as np
import pytest
from PIL import Image

from clothwild.cli import main
from clothwild.errors import ParamsError
from clothwild.io.params import parse_params


@pytest.fixture(scope="module")
def tiny_model(tmp_path_factory, anny_body):
    out = tmp_path_factory.mktemp("cli_model") / "model"
    rc = main(["train", "cloth-model", "-o", str(out), "--garments", "shoes", "--steps", "3",
               "--n-garments", "2"])
    assert rc == 0
    return out


def test_train_writes_a_model_and_resumes(tiny_model, capsys):
    assert (tiny_model / "shoes.pt").exists()
    sums = json.loads((tiny_model / "checksums.json").read_text())
    assert set(sums) == {"shoes.pt"}
    assert main(["train", "cloth-model", "-o", str(tiny_model), "--garments", "shoes",
                 "--steps", "3", "--n-garments", "2"]) == 0  # finished garments are kept
    assert json.loads((tiny_model / "checksums.json").read_text()) == sums
    assert (f"shoes: {tiny_model / 'shoes.pt'} exists, kept (remove it to train shoes again)"
            in capsys.readouterr().out)


def test_train_rejects_unknown_garments(tmp_path, capsys):
    assert main(["train", "cloth-model", "-o", str(tmp_path / "m"), "--garments", "hat"]) == 2
    assert "unknown garment 'hat'" in capsys.readouterr().err
    assert not (tmp_path / "m").exists()


@pytest.mark.parametrize("what, option", [
    ("cloth-model", ["--lr", "0.1"]),  # a clothnet option
    ("clothnet", ["--lambda-z", "1"]),  # a cloth-model option
    ("gender-head", ["--blend", "0.5"]),  # a code-heads option
    ("code-heads", ["--seed", "3"]),
])
def test_train_refuses_another_subcommands_option(tmp_path, capsys, what, option):
    # each training job takes only the options it reads (they were all accepted, and an
    # option of another job ignored without a word)
    assert main(["train", what, "-o", str(tmp_path / "m"), *option]) == 2
    assert f"unrecognized arguments: {' '.join(option)}" in capsys.readouterr().err
    assert not (tmp_path / "m").exists()


def test_train_help_lists_only_its_own_options(capsys):
    assert main(["train", "gender-head", "--help"]) == 0
    text = capsys.readouterr().out
    assert "--init" in text and "--val" in text
    assert "--lr" not in text and "--blend" not in text and "--widths" not in text


def test_write_card_refuses_before_the_benchmark_and_writes_both_files_or_neither(
        tiny_model, tmp_path, capsys):
    """``bench cloth-model --write-card`` with a folder where the card goes ran the whole
    benchmark, rewrote bench.json and then failed on the card."""
    import shutil

    from clothwild.cloth.model_card import write_model_card

    # without a folder it would rewrite the shipped (installed) model's card: refused
    assert main(["bench", "cloth-model", "--write-card", "--heldout", "1"]) == 2
    assert "write_card: name the model folder" in capsys.readouterr().err
    model = tmp_path / "model"
    shutil.copytree(tiny_model, model)
    (model / "MODEL_CARD.md").mkdir()
    assert main(["bench", "cloth-model", "--model", str(model), "--write-card",
                 "--heldout", "1", "--garments", "shoes"]) == 2
    assert f"{model / 'MODEL_CARD.md'} is a folder" in capsys.readouterr().err
    assert not (model / "bench.json").exists()
    with pytest.raises(IsADirectoryError):  # the library's write: both files or neither
        write_model_card(model, {"garments": {}})
    assert not (model / "bench.json").exists()
    from clothwild.bench.cloth_model import run_cloth_model_bench

    for kw in ({"n_heldout": 0}, {"fit_steps": 0}, {"fit_points": -1}):
        with pytest.raises(ValueError, match=f"{next(iter(kw))}: expected a positive integer"):
            run_cloth_model_bench(str(model), garments=("shoes",), **kw)
    with pytest.raises(ValueError, match="MODEL_CARD.md is a folder"):  # before the hour
        run_cloth_model_bench(str(model), n_heldout=1, garments=("shoes",), write_card=True)
    (model / "MODEL_CARD.md").rmdir()
    # an earlier bench.json the new figures merge into, damaged: refused before the hour
    for text in ("{oops", "[1, 2]", '{"median_cd_mm": [1]}'):
        (model / "bench.json").write_text(text)
        with pytest.raises(ValueError, match="bench.json"):
            run_cloth_model_bench(str(model), n_heldout=1, garments=("shoes",),
                                  write_card=True)
    (model / "bench.json").unlink()
    lines: list[str] = []
    done = run_cloth_model_bench(str(model), n_heldout=1, garments=("shoes",), fit_steps=3,
                                 fit_points=512, write_card=True, report=lines.append)
    assert lines[0].startswith("shoes       median CD") and lines[-1].startswith("{")
    assert done["model_card"] == str(model / "MODEL_CARD.md")
    assert "shoes" in (model / "MODEL_CARD.md").read_text()
    bench = json.loads((model / "bench.json").read_text())
    assert bench["median_cd_mm"] == done["median_cd_mm"] and bench["fit_steps"] == 3
    # one garment has no standard error: the card writes no "± nan"
    card = (model / "MODEL_CARD.md").read_text()
    assert "nan" not in card and " (1) |" in card
    # the width comparison trains its own networks: the model's options are refused
    assert main(["bench", "cloth-model", "--compare-widths", "--model", str(model),
                 "--heldout", "3"]) == 2
    assert "--compare-widths takes none of --model, --heldout" in capsys.readouterr().err


def test_render_garments_writes_a_png(tiny_model, tmp_path):
    out = tmp_path / "grid.png"
    assert main(["render", "garments", "-o", str(out), "--model", str(tiny_model),
                 "--resolution", "24", "--samples", "1"]) == 0
    img = np.asarray(Image.open(out))
    # one row of 5 tiles of 200x150 (the mean, one sample, three control values), labelled
    from clothwild.render.raster import label_height

    band = label_height(["shoes: sample 1"])  # its descender sets the band
    assert img.shape == (band + 200 + 2 * 4, 5 * 150 + 6 * 4, 3)


def test_render_garment_grid_draws_each_codes_garment_over_the_body(tiny_model, tmp_path,
                                                                     monkeypatch):
    """Each tile is the body with its code's garment: the mean (z = 0), the prior's samples,
    then the control's three values; a tile whose garment decodes empty shows the body
    alone (measured against the same grid with every garment empty)."""
    import torch

    from clothwild.cloth.preview import render_garment_grid
    from clothwild.render.raster import label_height

    codes = []

    def decode(assets, g, body, z_cut, z_style, config, empty=False):
        codes.append(torch.cat([z_cut, z_style]))
        if empty:
            return (np.zeros((0, 3)), np.zeros((0, 3), np.int64)), None, None
        a = np.asarray(body.named_joints["left_ankle"], np.float64)
        k = np.asarray(body.named_joints["left_knee"], np.float64)
        tri = np.stack([a + [0, 0, 0.3], k + [0, 0, 0.3], a + [0.2, 0, 0.3]])
        return (tri, np.array([[0, 1, 2]])), None, None

    monkeypatch.setattr("clothwild.recon.pipeline.decode_garment", decode)
    drawn = render_garment_grid(tmp_path / "a.png", str(tiny_model), resolution=24,
                                samples=2)
    assert len(codes) == 6 and not codes[0].any() and codes[1].any()
    monkeypatch.setattr("clothwild.recon.pipeline.decode_garment",
                        lambda *a: decode(*a, empty=True))
    bare = render_garment_grid(tmp_path / "b.png", str(tiny_model), resolution=24,
                               samples=2)
    assert torch.equal(codes[1], codes[7])  # the same seed draws the same samples
    band, pad = label_height(["shoes: sample 1"]), 4
    for k in range(6):
        x = pad + k * (150 + pad)
        a, b = drawn[pad + band:pad + band + 200, x:x + 150], bare[pad + band:, x:x + 150]
        assert (a != b[:200]).any(axis=-1).sum() > 50, k  # the garment's pixels
    assert np.array_equal(np.asarray(Image.open(tmp_path / "a.png")), drawn)


def test_params_accept_named_controls():
    doc = {"garments": {"pants": {"controls": {"length": 0.9, "flare": 0.2}}}}
    p = parse_params(doc, "p.json")
    assert p.garments["pants"].controls == {"length": 0.9, "flare": 0.2}
    assert p.to_json()["garments"]["pants"] == {"exists": True,
                                                "controls": {"length": 0.9, "flare": 0.2}}
    with pytest.raises(ParamsError, match="p.json.*garments.pants.controls.*unknown|unknown"):
        parse_params({"garments": {"pants": {"controls": {"sleeve": 0.2}}}}, "p.json")
    with pytest.raises(ParamsError, match="garments.pants.controls.length.*in \\[0, 1\\]"):
        parse_params({"garments": {"pants": {"controls": {"length": 2}}}}, "p.json")
    with pytest.raises(ParamsError, match="not both"):
        parse_params({"garments": {"pants": {"controls": {}, "z_cut": [0] * 6}}}, "p.json")
