"""Crop geometry, the bilinear warp and the augmentation draws (clothwild.data.crop)."""

from __future__ import annotations

import numpy as np
import pytest

from clothwild.data.crop import (
    CROP_HW,
    AugmentConfig,
    AugmentParams,
    apply_affine,
    box_to_crop_affine,
    crop_person,
    invert_affine,
    pad_box,
    points_in_crop,
    process_box,
    sample_augment,
    sanitize_box,
    warp_affine,
)


def _warp_naive(image: np.ndarray, affine: np.ndarray, out_hw: tuple[int, int]) -> np.ndarray:
    """Looped reference of :func:`warp_affine` (zero outside the image)."""
    inv = invert_affine(affine)
    h, w = image.shape[:2]
    out = np.zeros((*out_hw, image.shape[2]), dtype=np.float64)
    for i in range(out_hw[0]):
        for j in range(out_hw[1]):
            x, y = inv @ np.array([j, i, 1.0])
            x0, y0 = int(np.floor(x)), int(np.floor(y))
            for dx in (0, 1):
                for dy in (0, 1):
                    xs, ys = x0 + dx, y0 + dy
                    if 0 <= xs < w and 0 <= ys < h:
                        wgt = (1 - abs(x - xs)) * (1 - abs(y - ys))
                        out[i, j] += wgt * image[ys, xs]
    return out


def test_pad_box_aspect_scale_and_centre() -> None:
    tall = pad_box(np.array([10.0, 20.0, 30.0, 80.0]))
    np.testing.assert_allclose(tall, [25 - 37.5, 60 - 50, 75, 100])
    wide = pad_box(np.array([0.0, 0.0, 90.0, 30.0]))
    np.testing.assert_allclose(wide[2] / wide[3], 0.75)
    np.testing.assert_allclose(wide[2], 90 * 1.25)
    np.testing.assert_allclose(wide[:2] + wide[2:] / 2, [45, 15])


def test_sanitize_box_clips_like_the_release() -> None:
    np.testing.assert_allclose(sanitize_box([-5, 10, 50, 20], (40, 100)), [0, 10, 39, 19])
    assert sanitize_box([5, 5, 0, 10], (40, 40)) is None
    assert sanitize_box([50, 5, 10, 10], (40, 40)) is None
    assert process_box([50, 5, 10, 10], (40, 40)) is None


def test_box_centre_lands_at_crop_centre_and_corners_at_crop_corners() -> None:
    box = process_box(np.array([20.0, 10.0, 60.0, 120.0]), (200, 160))
    assert box is not None
    affine = box_to_crop_affine(box)
    centre = box[:2] + box[2:] / 2
    np.testing.assert_allclose(apply_affine(affine, centre[None]), [[96.0, 128.0]], atol=1e-9)
    corners = np.array([box[:2], box[:2] + box[2:]])
    np.testing.assert_allclose(apply_affine(affine, corners), [[0, 0], [192, 256]], atol=1e-9)
    # Rotation and scale keep the centre fixed.
    rotated = box_to_crop_affine(box, scale=1.2, rot_deg=37.0)
    np.testing.assert_allclose(apply_affine(rotated, centre[None]), [[96.0, 128.0]], atol=1e-9)
    np.testing.assert_allclose(np.linalg.det(rotated[:, :2]), (192 / box[2] / 1.2) ** 2)


def test_affine_round_trip() -> None:
    rng = np.random.default_rng(0)
    affine = box_to_crop_affine(np.array([5.0, 7.0, 90.0, 120.0]), scale=0.8, rot_deg=-50)
    inverse = invert_affine(affine)
    pts = rng.uniform(-100, 300, size=(20, 2))
    np.testing.assert_allclose(apply_affine(inverse, apply_affine(affine, pts)), pts, atol=1e-9)
    both = np.vstack([affine, [0, 0, 1]]) @ np.vstack([inverse, [0, 0, 1]])
    np.testing.assert_allclose(both, np.eye(3), atol=1e-12)


def test_warp_matches_naive_reference() -> None:
    rng = np.random.default_rng(1)
    image = rng.uniform(0, 255, size=(13, 11, 3))
    affine = box_to_crop_affine(np.array([-2.0, 1.0, 12.0, 16.0]), (9, 7), 1.1, 25.0)
    np.testing.assert_allclose(
        warp_affine(image, affine, (9, 7)), _warp_naive(image, affine, (9, 7)), rtol=1e-5, atol=1e-3
    )
    grey = warp_affine(image[:, :, 0], affine, (9, 7))
    assert grey.shape == (9, 7)


def test_crop_identity_pixels_and_colour() -> None:
    image = np.zeros((64, 48, 3), dtype=np.uint8)
    image[..., 0] = np.arange(48, dtype=np.uint8)[None, :] * 5
    box = np.array([0.0, 0.0, 48.0, 64.0])
    crop = crop_person(image, box, out_hw=(64, 48))
    assert crop.image.dtype == np.float32 and crop.image.shape == (64, 48, 3)
    np.testing.assert_allclose(crop.image[:, :, 0], image[:, :, 0] / 255.0, atol=1e-6)
    tinted = crop_person(image, box, AugmentParams(color=(2.0, 1.0, 1.0)), out_hw=(64, 48))
    assert tinted.image.max() <= 1.0
    np.testing.assert_allclose(
        tinted.image[:, :, 0], np.clip(2.0 * image[:, :, 0] / 255, 0, 1), atol=1e-6
    )


def test_points_in_crop_bounds() -> None:
    pts = np.array([[0, 0], [191.9, 255.9], [192, 10], [10, 256], [-0.1, 5]])
    assert points_in_crop(pts, CROP_HW).tolist() == [True, True, False, False, False]


def test_augmentation_is_deterministic_for_a_seed_and_in_range() -> None:
    config = AugmentConfig(train=True)
    draws = [sample_augment(config, np.random.default_rng(s)) for s in range(200)]
    again = [sample_augment(config, np.random.default_rng(s)) for s in range(200)]
    assert draws == again
    assert len(set(draws)) == 200
    scales = np.array([d.scale for d in draws])
    rots = np.array([d.rot_deg for d in draws])
    colours = np.array([d.color for d in draws])
    assert scales.min() >= 0.75 and scales.max() <= 1.25
    assert np.abs(rots).max() <= 60.0
    assert 0.45 < np.mean(rots != 0) < 0.75  # rotation with probability 0.6
    assert colours.min() >= 0.8 and colours.max() <= 1.2


def test_eval_mode_is_identity_and_draws_nothing() -> None:
    rng = np.random.default_rng(5)
    state = rng.bit_generator.state
    params = sample_augment(AugmentConfig(train=False), rng)
    assert params == AugmentParams()
    assert rng.bit_generator.state == state
    assert sample_augment(AugmentConfig(), None) == AugmentParams()
    with pytest.raises(ValueError, match="Generator"):
        sample_augment(AugmentConfig(train=True), None)
