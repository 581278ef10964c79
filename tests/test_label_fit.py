"""Codes fitted to a person's own labels (the loss's ceiling diagnostic)."""

from __future__ import annotations

import pytest
import torch

from clothwild.eval.label_fit import LabelFitConfig, fit_codes_to_labels
from clothwild.names import GARMENTS

_FITTED = ("uppercloth", "pants")


@pytest.fixture(scope="module")
def problem(tiny_synth, anny_body):
    """Two people of the tiny set: their labels, bodies, the shipped decoders and
    starting codes (the mean garment plus a fixed perturbation)."""
    from clothwild.cloth.trained import TrainedClothAssets
    from clothwild.data import load_dataset
    from clothwild.data.sample import collate
    from clothwild.train.labels import VertexLabels, existence_targets
    from clothwild.train.loop import sample_body_shape
    from clothwild.train.losses import canonical_batch

    ds = load_dataset("synthetic", tiny_synth, "val", augment=False)
    samples = [ds[0], ds[2]]
    batch = collate(samples, num_points=max(s.num_points for s in samples))
    labels = VertexLabels.from_batch(batch, anny_body.num_verts, True)
    present = existence_targets(labels.cloth).bool()
    assets = TrainedClothAssets()
    shapes = [sample_body_shape(s.meta, s.gender, anny_body) for s in samples]
    bodies = {g: canonical_batch(anny_body, shapes, g, assets.anchor_index(g)) for g in _FITTED}
    decoders = {g: assets.decoder(g) for g in _FITTED}
    gen = torch.Generator().manual_seed(0)
    z_cut = {g: 0.5 * torch.randn(2, 6 if g != "shoes" else 0, generator=gen) for g in GARMENTS}
    z_style = {g: 0.5 * torch.randn(2, 12 if g != "shoes" else 4, generator=gen)
               for g in GARMENTS}
    return labels.cloth, present, bodies, decoders, z_cut, z_style


def _loss(problem, z_cut, z_style):
    from clothwild.train.losses import densepose_loss

    labels, _, bodies, decoders, _, _ = problem
    with torch.no_grad():
        per = densepose_loss(z_cut, z_style, decoders, bodies, labels)
    return sum(per.values())  # (B,)


def test_the_fit_lowers_each_persons_loss_and_keeps_the_rest(problem):
    labels, present, bodies, decoders, z_cut, z_style = problem
    assert bool(present[:, GARMENTS.index("uppercloth")].all())
    grads = [p.requires_grad for d in decoders.values() for p in d.parameters()]
    cut, style = fit_codes_to_labels(z_cut, z_style, present, labels, decoders, bodies,
                                     config=LabelFitConfig(steps=15))
    before, after = _loss(problem, z_cut, z_style), _loss(problem, cut, style)
    assert bool((after < before).all()), (before, after)
    # garments without a decoder here, and people without the garment, keep their codes
    for g in GARMENTS:
        for b in range(2):
            moved = not torch.equal(style[g][b], z_style[g][b])
            assert moved == (g in _FITTED and bool(present[b, GARMENTS.index(g)])), (g, b)
    assert [p.requires_grad for d in decoders.values() for p in d.parameters()] == grads
    # the inputs are not modified
    assert not any(z.requires_grad for z in (*cut.values(), *style.values()))


def test_a_batch_fits_each_person_as_alone(problem):
    labels, present, bodies, decoders, z_cut, z_style = problem
    from clothwild.train.losses import CanonicalBatch

    cfg = LabelFitConfig(steps=5)
    both = fit_codes_to_labels(z_cut, z_style, present, labels, decoders, bodies, config=cfg)
    for b in range(2):
        one_bodies = {g: CanonicalBatch(x.verts[b:b + 1], x.joints[b:b + 1],
                                        x.anchors[b:b + 1], x.surface_mask)
                      for g, x in bodies.items()}
        alone = fit_codes_to_labels({g: z[b:b + 1] for g, z in z_cut.items()},
                                    {g: z[b:b + 1] for g, z in z_style.items()},
                                    present[b:b + 1], labels[b:b + 1], decoders, one_bodies,
                                    config=cfg)
        for g in _FITTED:
            torch.testing.assert_close(both[1][g][b:b + 1], alone[1][g], atol=1e-5, rtol=0)
            torch.testing.assert_close(both[0][g][b:b + 1], alone[0][g], atol=1e-5, rtol=0)


def test_zero_steps_and_bad_input(problem):
    labels, present, bodies, decoders, z_cut, z_style = problem
    cut, style = fit_codes_to_labels(z_cut, z_style, present, labels, decoders, bodies,
                                     config=LabelFitConfig(steps=0))
    assert all(torch.equal(style[g], z_style[g]) for g in GARMENTS)
    with pytest.raises(ValueError, match=r"present must be \(2, 5\)"):
        fit_codes_to_labels(z_cut, z_style, present[:, :4], labels, decoders, bodies)
    with pytest.raises(ValueError, match="steps=-1"):
        LabelFitConfig(steps=-1)
    with pytest.raises(ValueError, match="lr=0"):
        LabelFitConfig(lr=0)


def test_evaluate_clothnet_reports_the_label_fit(tiny_synth, anny_body):
    from clothwild.cloth.trained import TrainedClothAssets
    from clothwild.data import load_dataset
    from clothwild.eval.clothnet import evaluate_clothnet
    from clothwild.net.clothnet import ClothNet, ClothNetConfig

    torch.manual_seed(0)
    net = ClothNet(ClothNetConfig(backbone="efficientnet_lite0"))
    with torch.no_grad():  # says "upper cloth only": its existence is partly wrong
        head = net.cloth_net
        head.cloth_cls_layer[0].weight.zero_()
        head.cloth_cls_layer[0].bias.copy_(torch.tensor([5.0, -5, -5, -5, -5]))
    ds = load_dataset("synthetic", tiny_synth, "val", augment=False)
    plain = evaluate_clothnet(net, ds, anny_body, TrainedClothAssets(), batch_size=4,
                              resolution=40, limit=4)
    assert plain.label_fit_steps is None and "bcc_label_fit" not in plain.as_dict()
    scores = evaluate_clothnet(net, ds, anny_body, TrainedClothAssets(), batch_size=4,
                               resolution=40, limit=4, label_fit=LabelFitConfig(steps=20))
    assert scores.bcc == pytest.approx(plain.bcc)  # the network's own figure is unchanged
    doc = scores.as_dict()
    assert doc["label_fit_steps"] == 20
    # the true existence adds the garments the network missed; the fit then beats both
    assert scores.bcc_true_existence is not None and scores.bcc_label_fit is not None
    assert scores.bcc_label_fit > max(scores.bcc_true_existence, scores.bcc)
    assert set(doc["bcc_label_fit_per_category"]) == {"upper", "lower", "non_cloth"}
