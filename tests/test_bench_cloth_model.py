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
