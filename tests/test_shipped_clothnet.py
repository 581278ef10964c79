"""Shipping ClothNet weights: model folder, card, checksums; tampered files are refused."""

from __future__ import annotations

import json

import pytest

from clothwild.errors import AssetError
from clothwild.net.model_card import ship_clothnet
from clothwild.net.shipped import SHIPPED_CLOTHNET_DIR, load_default_clothnet
from clothwild.train.loop import ClothNetTrainConfig, DataSource, train_clothnet


@pytest.fixture(scope="module")
def shipped(tiny_synth, tmp_path_factory):
    tmp = tmp_path_factory.mktemp("ship")
    cfg = ClothNetTrainConfig(data=(DataSource("synthetic", str(tiny_synth), "val"),),
                              batch_size=2, max_steps=1, threads=1, log_every=1)
    train_clothnet(cfg, tmp / "run", progress=False)
    scores = {"existence_acc": 0.9, "gender_acc": 0.8, "gender_stderr": 0.05, "bcc": 0.7,
              "people": 4, "distinct_people": 2,
              "bcc_per_category": {"upper": 0.7, "lower": 0.6, "non_cloth": 0.8},
              "existence_per_garment": {"uppercloth": 1.0}}
    (tmp / "eval.txt").write_text("some output\n" + json.dumps(scores) + "\n")
    return ship_clothnet(tmp / "run", tmp / "eval.txt", tmp / "model", notes="a test")


def test_ship_writes_a_loadable_folder(shipped):
    names = {p.name for p in shipped.iterdir()}
    assert names == {"clothnet.pt", "config.json", "train_log.csv", "eval.json",
                     "MODEL_CARD.md", "checksums.json"}
    card = (shipped / "MODEL_CARD.md").read_text()
    # scores without the per-photo average: the pooled figure, not beside the paper's
    assert ("| BCC pooled over all points (the paper's 0.846 averages each photo's; not "
            "recorded here) | 0.700 | |") in card and "a test" in card
    assert "| BCC upper / lower / non-cloth, pooled | 0.700 / 0.600 / 0.800 | |" in card
    assert "| gender accuracy | 0.800 +- 0.050 | 0.918 |" in card
    assert "4 people (2 distinct; the standard errors resample people):" in card
    net = load_default_clothnet(shipped)
    assert net.config.backbone == "efficientnet_lite0" and not net.training


def test_the_card_sets_the_per_photo_bcc_beside_the_papers():
    """The paper's BCC averages each photo's accuracies; the card set the pooled one there."""
    from clothwild.io.markdown import bcc_rows

    scores = {"bcc": 0.7, "bcc_stderr": 0.01, "bcc_per_sample": 0.75,
              "bcc_per_sample_stderr": 0.02,
              "bcc_per_category": {"upper": 0.7, "lower": 0.6, "non_cloth": 0.8},
              "bcc_per_sample_per_category": {"upper": 0.71, "lower": 0.61, "non_cloth": 0.81}}
    rows = bcc_rows(scores, 0.846, (0.830, 0.820, 0.887))
    assert rows == [
        "| BCC, each photo's accuracies averaged (as the paper) | 0.750 +- 0.020 | 0.846 |",
        "| BCC upper / lower / non-cloth, per photo | 0.710 / 0.610 / 0.810 | "
        "0.830 / 0.820 / 0.887 |",
        "| BCC pooled over all points | 0.700 +- 0.010 | |",
        "| BCC upper / lower / non-cloth, pooled | 0.700 / 0.600 / 0.800 | |"]
    # scores without the per-photo categories show no row of n/a for them
    del scores["bcc_per_sample_per_category"]
    assert bcc_rows(scores, 0.846, (0.830, 0.820, 0.887)) == [rows[0], *rows[2:]]


def test_tampered_weights_are_refused(shipped, tmp_path):
    import shutil

    copy = tmp_path / "m"
    shutil.copytree(shipped, copy)
    data = bytearray((copy / "clothnet.pt").read_bytes())
    data[-100] ^= 0xFF
    (copy / "clothnet.pt").write_bytes(bytes(data))
    with pytest.raises(AssetError, match="checksum mismatch"):
        load_default_clothnet(copy)
    (copy / "clothnet.pt").unlink()
    with pytest.raises(AssetError, match="no ClothNet weights"):
        load_default_clothnet(copy)


def test_the_shipped_weights_load():
    net = load_default_clothnet()
    assert net.config.backbone == "efficientnet_lite0"
    size = (SHIPPED_CLOTHNET_DIR / "clothnet.pt").stat().st_size
    assert size < 25e6


def test_ship_other_weights_with_their_reproduce_text(shipped, tmp_path):
    import torch

    from clothwild.train.loop import load_clothnet_weights, save_clothnet_weights

    run = shipped.parent / "run"
    net = load_clothnet_weights(run / "clothnet.pt")
    with torch.no_grad():
        net.cloth_net.gender_cls_layer[0].bias.add_(1.0)  # a refit head, say
    other = save_clothnet_weights(tmp_path / "refit.pt", net)
    out = ship_clothnet(run, shipped.parent / "eval.txt", tmp_path / "model",
                        reproduce="`three commands`", weights=other)
    assert (out / "clothnet.pt").read_bytes() == other.read_bytes()
    card = (out / "MODEL_CARD.md").read_text()
    assert "* Reproduce: `three commands`" in card and "configs/clothnet_synthetic" not in card
    back = load_default_clothnet(out)  # its checksum is the new file's
    torch.testing.assert_close(back.cloth_net.gender_cls_layer[0].bias,
                               net.cloth_net.gender_cls_layer[0].bias)
    with pytest.raises(FileNotFoundError, match="none.pt"):
        ship_clothnet(run, shipped.parent / "eval.txt", tmp_path / "m2",
                      weights=tmp_path / "none.pt")
    assert not (tmp_path / "m2").exists()


def test_card_names_the_folders_of_two_sources_of_one_kind():
    from clothwild.net.model_card import clothnet_model_card

    scores = {"existence_acc": 0.9, "gender_acc": 0.8, "bcc": 0.7, "people": 4}
    two = {"data": [{"name": "synthetic", "root": "data/synth", "split": "train"},
                    {"name": "synthetic", "root": "data/synth_g1", "split": "train"}]}
    card = clothnet_model_card(two, [], scores)
    assert "* synthetic `train` (`synth`), synthetic `train` (`synth_g1`):" in card
    one = {"data": [{"name": "synthetic", "root": "data/synth", "split": "train"}]}
    assert "* synthetic `train`: clothwild" in clothnet_model_card(one, [], scores)


def test_card_says_how_the_gender_was_read():
    from clothwild.net.model_card import clothnet_model_card

    plain = {"existence_acc": 0.9, "gender_acc": 0.8, "bcc": 0.7, "people": 4}
    card = clothnet_model_card({}, [], plain)
    assert "| gender accuracy | 0.800 |" in card and "plain crop" not in card
    tta = dict(plain, gender_acc=0.85, gender_tta_views=6, gender_acc_plain=0.8)
    card = clothnet_model_card({}, [], tta)
    assert "| gender accuracy (6 views, `clothwild.net.tta`) | 0.850 |" in card
    assert "| gender accuracy, the plain crop only (as the paper) | 0.800 | |" in card


def test_ship_refit_code_heads_lists_them_on_the_card(shipped, tmp_path):
    run = shipped.parent / "run"
    refit = {"config": {"blend": 0.5, "l2": [0.1, 1.0]},
             "garments": {"skirts": {"l2": 0.1, "train_people": 2048, "val_people": 486,
                                     "before": {"mse": 1.8, "correlation": 0.08},
                                     "after": {"mse": 0.856, "correlation": 0.67}}}}
    (tmp_path / "code_heads.json").write_text(json.dumps(refit))
    out = ship_clothnet(run, shipped.parent / "eval.txt", tmp_path / "model",
                        code_heads=[tmp_path / "code_heads.json"],
                        eval_command="clothwild eval clothnet --one-per-person")
    card = (out / "MODEL_CARD.md").read_text()
    # these scores record no threshold (made before 2026-12-24, at 0.5): the card's
    # command says so, or it would give other figures at today's default
    assert "`clothwild eval clothnet --one-per-person --existence-threshold 0.5`, 4 people" \
        in card
    assert "some code heads refit on the synthetic garments' true codes" in card
    assert "| skirts | 0.50 | 0.1 | 2048 | 486 | 1.800 -> 0.856 | 0.08 -> 0.67 |" in card
    assert json.loads((out / "code_heads.json").read_text()) == [refit]
    plain = (shipped / "MODEL_CARD.md").read_text()
    assert "refit" not in plain and not (shipped / "code_heads.json").exists()


def test_the_cards_command_names_the_threshold_its_scores_were_made_at():
    from clothwild.net.model_card import _threshold_option

    cmd = "clothwild eval clothnet --data data/synth:test"
    assert _threshold_option(cmd, {"existence_threshold": 0.25}) == ""  # the default
    assert _threshold_option(cmd, {}) == " --existence-threshold 0.5"  # before 2026-12-24
    assert _threshold_option(cmd, {"existence_threshold": 0.4}) == " --existence-threshold 0.4"
    assert _threshold_option(cmd + " --existence-threshold 0.4", {}) == ""  # already said
