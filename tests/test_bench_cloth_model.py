"""The cloth-model benchmark's statistics and Chamfer distance."""

from __future__ import annotations

import math

import numpy as np
import pytest
import trimesh

from clothwild.bench.cloth_model import chamfer_mm, median_summary


def test_median_summary_spread_and_determinism() -> None:
    v = [4.0, 9.0, 11.0, 10.0, 8.0, 30.0, 7.0]
    s = median_summary(v)
    assert s["median"] == 9.0 and s["n"] == 7
    assert s["q25"] == pytest.approx(7.5) and s["q75"] == pytest.approx(10.5)
    assert 0 < s["se"] < 5
    assert median_summary(v) == s  # seeded
    # more garments of the same spread: a smaller standard error
    rng = np.random.default_rng(0)
    small = median_summary(list(rng.normal(10, 2, 6)))["se"]
    large = median_summary(list(rng.normal(10, 2, 96)))["se"]
    assert large < small


def test_median_summary_edge_cases() -> None:
    assert math.isnan(median_summary([5.0])["se"])
    s = median_summary([5.0, 6.0, float("inf")])  # an empty decode counts as the worst
    assert s["median"] == 6.0
    with pytest.raises(ValueError, match="non-empty"):
        median_summary([])


def test_chamfer_of_concentric_spheres_is_their_gap() -> None:
    a = trimesh.creation.icosphere(subdivisions=4, radius=0.30)
    b = trimesh.creation.icosphere(subdivisions=4, radius=0.31)
    mesh = lambda m: (np.asarray(m.vertices), np.asarray(m.faces))  # noqa: E731
    cd = chamfer_mm(mesh(a), mesh(b), n=4000)
    assert cd == pytest.approx(10.0, abs=0.3)  # 10 mm apart everywhere
    assert chamfer_mm(mesh(a), mesh(a), n=4000) < 0.05


def test_model_card_reports_the_spread_and_the_missed_targets() -> None:
    from clothwild.cloth.model_card import model_card

    bench = {
        "median_cd_mm": {"uppercloth": 7.5, "coat": 10.4, "shoes": 3.9},
        "cd_spread_mm": {"uppercloth": {"median": 7.5, "q25": 7.0, "q75": 8.1, "se": 0.21,
                                        "n": 24}},
        "control_error": {"uppercloth": 0.05, "coat": 0.06, "shoes": 0.34},
        "control_monotonic": {"uppercloth": True, "coat": False, "shoes": True},
        "details": {"coat": {"control": "sleeve_length", "asked": [0.1, 0.3, 0.5],
                             "got": [float("nan"), 0.3, 0.5]}},
    }
    card = model_card(None, bench)
    assert "| 7.50 ± 0.21 (24) |" in card
    assert "coat: the held-out median Chamfer distance, 10.40 mm, is above the 10 mm" in card
    assert "uppercloth: the held-out" not in card
    assert "coat: the sleeve_length control is not monotonic (requests of 0.1 decode" in card
    assert "shoes: the" not in card  # 3.9 <= 5 mm, and the shoe control has no 0.1 target


def test_heldout_set_draws_the_extension_share(anny_body) -> None:
    from clothwild.bench.cloth_model import heldout_set
    from clothwild.cloth.anchors import anny_anchor_indices
    from clothwild.cloth.train import default_train_config

    anchors = anny_anchor_indices(anny_body, "coat")
    coat = default_train_config("coat").to_dict()  # 256 + 96 garments
    held, n_ext = heldout_set(anny_body, "coat", 8, 64, 123, anchors, coat)
    assert n_ext == 2 and len(held) == 8
    assert (held.params[:6, 0] >= 0.4).all() and (held.params[6:, 0] <= 0.4).all()
    plain, none = heldout_set(anny_body, "coat", 8, 64, 123, anchors,
                              default_train_config("coat").first_stage().to_dict())
    assert none == 0 and len(plain) == 8
    np.testing.assert_array_equal(plain.params[:6], held.params[:6])  # same first draws


def test_write_model_card_merges_a_partial_run(tmp_path) -> None:
    import json
    import shutil

    from clothwild.cloth.model_card import merge_bench, write_model_card
    from clothwild.cloth.trained import CLOTH_MODEL_DIR

    folder = tmp_path / "model"
    shutil.copytree(CLOTH_MODEL_DIR, folder)
    full = {"median_cd_mm": {"uppercloth": 7.6, "coat": 9.3}, "heldout_per_type": 24,
            "control_monotonic": {"uppercloth": True, "coat": False},
            "control_error": {"uppercloth": 0.05, "coat": 0.06}}
    (folder / "bench.json").write_text(json.dumps(full))
    coat = {"median_cd_mm": {"coat": 9.1}, "control_monotonic": {"coat": True},
            "control_error": {"coat": 0.02}, "heldout_per_type": 24, "seconds": 400.0}
    merged = merge_bench(full, coat)
    assert merged["median_cd_mm"] == {"uppercloth": 7.6, "coat": 9.1}
    assert merged["control_monotonic"] == {"uppercloth": True, "coat": True}
    assert merged["seconds"] == 400.0 and merged["heldout_per_type"] == 24
    card = write_model_card(folder, coat).read_text()
    assert json.loads((folder / "bench.json").read_text()) == merged
    assert "| 7.60 |" in card and "| 9.10 |" in card and "not monotonic" not in card
    # without a new result the card is rebuilt from the saved one
    assert write_model_card(folder).read_text() == card
