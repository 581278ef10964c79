"""Test-time augmentation of the gender: views, their geometry and the averaged answer."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from fakes import rig_gender_head

from clothwild.data.crop import AugmentParams, box_to_crop_affine, crop_person
from clothwild.net.tta import (
    GenderTTA,
    average_gender_logits,
    gender_over_views,
    predict_with_gender_tta,
    scaled_affine,
    tta_views,
)


def test_views_and_their_validation():
    tta = GenderTTA()
    assert tta.views == ((1.0, False), (0.9, False), (1.1, False), (0.9, True), (1.0, True),
                         (1.1, True))
    assert tta.num_views == 6
    assert GenderTTA(scales=(1.0,), flip=False).views == ((1.0, False),)
    assert GenderTTA(scales=(1,), flip=True).views == ((1.0, False), (1.0, True))
    for bad, match in [((0.9, 1.1), "include 1.0"), ((), "positive"), ((1.0, -1.0), "positive"),
                       ((1.0, float("nan")), "positive"), ((1.0, 1.0), "repeat")]:
        with pytest.raises(ValueError, match=match):
            GenderTTA(scales=bad)


@pytest.mark.parametrize("rot", [0.0, 17.0])
def test_scaled_affine_is_the_box_scale_of_the_crop(rot):
    box = np.array([31.0, 12.0, 90.0, 120.0])
    plain = box_to_crop_affine(box, rot_deg=rot)
    for s in (0.8, 1.0, 1.3):
        np.testing.assert_allclose(scaled_affine(plain, s), box_to_crop_affine(box, scale=s,
                                                                               rot_deg=rot),
                                   atol=1e-12)


def test_tta_views_are_the_crops_of_the_scaled_boxes():
    rng = np.random.default_rng(0)
    image = rng.integers(0, 256, (150, 130, 3), dtype=np.uint8)
    box = np.array([20.0, 10.0, 90.0, 120.0])
    plain = crop_person(image, box)
    tta = GenderTTA(scales=(0.9, 1.0, 1.2))
    for given in (None, plain.image):
        views = tta_views(image, plain.image_to_crop, tta, plain=given)
        assert views.shape == (6, 256, 192, 3) and views.dtype == np.float32
        for v, (s, mirrored) in zip(views, tta.views, strict=True):
            want = crop_person(image, box, AugmentParams(scale=s)).image
            np.testing.assert_allclose(v, want[:, ::-1] if mirrored else want, atol=1e-6)
    # the scales differ from each other (a view is not the plain crop again)
    assert np.abs(views[1] - views[0]).max() > 0.1


def test_average_gender_logits_is_the_geometric_mean_of_the_probabilities():
    logits = torch.randn(4, 5, 2, dtype=torch.float64) * 3
    p = torch.softmax(logits, -1)
    geo = p.prod(1) ** (1 / 5)
    want = geo / geo.sum(-1, keepdim=True)
    torch.testing.assert_close(torch.softmax(average_gender_logits(logits), -1), want)
    with pytest.raises(ValueError, match=r"\(B, V, 2\)"):
        average_gender_logits(torch.zeros(4, 2))


@pytest.fixture(scope="module")
def net():
    from clothwild.net.clothnet import ClothNet, ClothNetConfig

    torch.manual_seed(0)
    return ClothNet(ClothNetConfig(backbone="efficientnet_lite0")).eval()


def test_predict_with_gender_tta(net):
    torch.manual_seed(1)
    views = torch.rand(2, 4, 3, 64, 48)
    with torch.no_grad():
        out = predict_with_gender_tta(net, views, chunk=3)
        plain = net(views[:, 0])
        one_by_one = torch.stack([net(views[:, v]).gender_logits for v in range(4)], 1)
        only_plain = predict_with_gender_tta(net, views[:, :1])
    # codes and existence from view 0, the gender over all four views
    torch.testing.assert_close(out.existence_logits, plain.existence_logits)
    for g in plain.z_style:
        torch.testing.assert_close(out.z_cut[g], plain.z_cut[g])
        torch.testing.assert_close(out.z_style[g], plain.z_style[g])
    torch.testing.assert_close(out.gender_logits, average_gender_logits(one_by_one),
                               atol=1e-5, rtol=1e-5)
    torch.testing.assert_close(only_plain.gender_logits, plain.gender_logits)
    with torch.no_grad():
        torch.testing.assert_close(
            gender_over_views(net, plain.gender_logits, views[:, 1:]), out.gender_logits)
    with pytest.raises(ValueError, match="V, 3, H, W"):
        predict_with_gender_tta(net, views[:, 0])


def test_the_averaged_gender_can_overrule_the_plain_crop(net):
    torch.manual_seed(2)
    views = torch.rand(1, 6, 3, 64, 48)
    rig_gender_head(net, views[:, 0], views[0, 1:])
    with torch.no_grad():
        assert int(net(views[:, 0]).gender_logits.argmax()) == 0  # male on the plain crop
        assert int(predict_with_gender_tta(net, views).gender_logits.argmax()) == 1
