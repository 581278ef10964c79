"""Garment fidelity (clothwild/eval/garment_fidelity.py): ClothNet's codes against the true
ones on synthetic data, with the mean garment as the reference."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from clothwild.names import GARMENTS


class _FixedCodes(torch.nn.Module):
    """A stand-in ClothNet that answers each call with the next person's given codes."""

    def __init__(self, codes: list[dict[str, np.ndarray]]) -> None:
        super().__init__()
        self.codes = list(codes)

    def forward(self, image: torch.Tensor):
        from clothwild.net.clothnet import ClothNetOutput

        given = self.codes.pop(0)
        cut, style = {}, {}
        for g in GARMENTS:
            n_cut, n_style = (0, 4) if g == "shoes" else (6, 12)
            z = torch.as_tensor(given.get(g, np.zeros(n_cut + n_style)), dtype=torch.float32)
            cut[g], style[g] = z[None, :n_cut], z[None, n_cut:]
        return ClothNetOutput(cut, style, torch.zeros(1, 5), torch.zeros(1, 2))


def _setup(root, anny_body):
    from clothwild.api import load_cloth_assets
    from clothwild.data import load_dataset
    from clothwild.eval.clothnet import first_sample_per_person, true_person

    dataset = load_dataset("synthetic", root, "val", augment=False)
    people = [true_person(root, "val", dataset[i])[1]
              for i in first_sample_per_person(dataset)]
    return dataset, load_cloth_assets("auto", anny_body), people


def test_the_true_codes_lie_on_the_truth_and_zeros_on_the_mean_garment(coded_synth,
                                                                        anny_body):
    from clothwild.eval.garment_fidelity import (
        FIDELITY_GARMENTS,
        garment_fidelity,
        has_true_codes,
    )

    dataset, assets, people = _setup(coded_synth, anny_body)
    assert has_true_codes(dataset)
    true = [{g["type"]: np.asarray(g["code"]) for g in p["garments"]} for p in people]
    worn = {g["type"] for p in people for g in p["garments"]} & set(FIDELITY_GARMENTS)
    assert worn  # every synthetic person wears something scored
    exact = garment_fidelity(_FixedCodes(true), dataset, anny_body, assets, resolution=32,
                             samples=2000)
    assert exact["people"] == len(people) and set(exact["garments"]) == worn
    for g, r in exact["garments"].items():
        # the same decode: no distance but the sampling's, and the mean garment is farther
        assert r["clothnet_mm"] < 1.0 < r["mean_garment_mm"], g
        assert r["difference_mm"] < 0 and r["closer_share"] == 1.0, g
        if r["people"] >= 2:
            assert r["code_spread"] == pytest.approx(1.0)
            assert r["code_correlation"] == pytest.approx(1.0)
    zero = garment_fidelity(_FixedCodes([{}] * len(people)), dataset, anny_body, assets,
                            resolution=32, samples=2000)
    for g, r in zero["garments"].items():
        # zero codes are the mean garment: the very same distance, never closer
        assert r["clothnet_mm"] == r["mean_garment_mm"] and r["difference_mm"] == 0.0, g
        assert r["closer_share"] == 0.0 and r["stderr"] in (None, 0.0), g
        if r["people"] >= 2:
            assert r["code_spread"] == 0.0 and r["code_correlation"] == 0.0


def test_a_baseline_is_compared_person_by_person_without_moving_the_figures(coded_synth,
                                                                           anny_body):
    """The true codes against the mean garment's as a baseline: every person's garment
    is the closer, by the mean garment's whole distance; the figures of the network
    itself are those of a run without a baseline, and swapping the two flips the sign."""
    from clothwild.eval.garment_fidelity import garment_fidelity
    from clothwild.eval.runs import ClothNetRun

    dataset, assets, people = _setup(coded_synth, anny_body)
    true = [{g["type"]: np.asarray(g["code"]) for g in p["garments"]} for p in people]
    zeros = [{}] * len(people)
    alone = garment_fidelity(_FixedCodes(true), dataset, anny_body, assets, resolution=32,
                             samples=2000)
    both = garment_fidelity(_FixedCodes(true), dataset, anny_body, assets, resolution=32,
                            samples=2000, baseline=_FixedCodes(zeros))
    swapped = garment_fidelity(_FixedCodes(zeros), dataset, anny_body, assets,
                               resolution=32, samples=2000, baseline=_FixedCodes(true))
    assert alone["garments"]
    for g, r in both["garments"].items():
        b = r["baseline"]
        assert {k: v for k, v in r.items() if k != "baseline"} == alone["garments"][g], g
        assert b["people"] == r["people"] and b["clothnet_mm"] == r["clothnet_mm"], g
        assert b["baseline_mm"] == r["mean_garment_mm"], g  # the zeros decode the mean
        assert b["difference_mm"] == pytest.approx(r["difference_mm"]) and b["difference_mm"] < 0
        assert b["closer_share"] == 1.0, g
        if b["people"] >= 2:
            assert b["baseline_code_spread"] == 0.0 and b["stderr"] > 0
        s = swapped["garments"][g]["baseline"]
        assert s["difference_mm"] == pytest.approx(-b["difference_mm"]), g
        assert s["closer_share"] == 0.0, g
        if s["people"] >= 2:
            assert s["baseline_code_spread"] == pytest.approx(1.0)
    # the command's summary gives the comparison a line under each garment
    run = ClothNetRun("synthetic", "d", "val", _Scores(), {"garment_fidelity": both})
    lines = run.summary().splitlines()
    g = next(iter(both["garments"]))
    at = next(i for i, line in enumerate(lines) if line.strip().startswith(f"{g} "))
    assert "against the baseline" in lines[at + 1] and "closer for 100%" in lines[at + 1]


class _Scores:
    """The fields of :class:`clothwild.eval.clothnet.ClothNetScores` the summary reads."""

    people = distinct_people = 2
    seconds = 1.0
    existence_acc = gender_acc = gender_stderr = bcc = bcc_stderr = None
    existence_per_garment: dict = {}
    bcc_per_category: dict = {}
    gender_tta_views = gender_acc_plain = bcc_per_sample = label_fit_steps = None


def test_data_without_codes_is_refused(tiny_synth, anny_body):
    from clothwild.api import load_cloth_assets
    from clothwild.data import load_dataset
    from clothwild.eval.garment_fidelity import garment_fidelity, has_true_codes

    dataset = load_dataset("synthetic", tiny_synth, "val", augment=False)
    assert not has_true_codes(dataset)
    with pytest.raises(ValueError, match="has no code"):
        garment_fidelity(_FixedCodes([{}] * 8), dataset, anny_body,
                         load_cloth_assets("auto", anny_body), resolution=32, samples=500)


def test_code_agreement():
    from clothwild.eval.garment_fidelity import code_agreement

    rng = np.random.default_rng(0)
    true = rng.normal(size=(50, 3))
    same = code_agreement(true, true)
    assert same["code_spread"] == pytest.approx(1.0)
    assert same["code_correlation"] == pytest.approx(1.0)
    half = code_agreement(0.5 * true + 2.0, true)
    assert half["code_spread"] == pytest.approx(0.5)
    assert half["code_correlation"] == pytest.approx(1.0)
    flat = code_agreement(np.ones_like(true), true)
    assert flat == {"code_spread": 0.0, "code_correlation": 0.0}
    opposite = code_agreement(-true, true)
    assert opposite["code_correlation"] == pytest.approx(-1.0)
    assert code_agreement(true[:1], true[:1]) == {"code_spread": None,
                                                 "code_correlation": None}
    with pytest.raises(ValueError, match="one shape"):
        code_agreement(true[:, :2], true)
