"""mediapipe landmarks: the retries on square views when the first attempt finds no one."""

from __future__ import annotations

import numpy as np
import pytest
from skimage import data

from clothwild.bodynet.landmarks import MediapipePose, PoseConfig

pytest.importorskip("mediapipe")


@pytest.fixture(scope="module")
def pose():
    with MediapipePose() as p:
        yield p


@pytest.fixture(scope="module")
def astronaut(pose):
    img = data.astronaut()
    lm = pose.detect(img)
    assert lm is not None
    return img, lm


def _only_attempt(pose, k, monkeypatch):
    attempts = pose._attempts
    monkeypatch.setattr(pose, "_attempts",
                        lambda crop: [a for j, a in enumerate(attempts(crop)) if j == k])


@pytest.mark.parametrize("k", [1, 2, 3])
def test_a_square_view_maps_back_to_the_image(pose, astronaut, monkeypatch, k):
    """Each retry view (black and edge padded, tight) gives the landmarks and the mask
    of the direct attempt, in the image's pixels."""
    img, direct = astronaut
    _only_attempt(pose, k, monkeypatch)
    lm = pose.detect(img)
    assert lm is not None
    seen = direct.visibility > 0.5
    dist = np.linalg.norm(lm.xy - direct.xy, axis=1)[seen]
    assert np.median(dist) < 8.0  # px, on a 512 px photo; both are mediapipe estimates
    assert lm.mask.shape == direct.mask.shape
    assert ((lm.mask > 0.5) != (direct.mask > 0.5)).mean() < 0.05


def test_retries_find_a_person_the_first_attempt_misses(pose, astronaut):
    """Without the head, mediapipe's face-keyed detector misses the astronaut; a retry
    finds her, with the landmarks where the full photo put them."""
    img, full = astronaut
    top = 150
    headless = np.ascontiguousarray(img[top:])
    with MediapipePose(PoseConfig(retry_confidences=())) as single:
        assert single.detect(headless) is None
    lm = pose.detect(headless)
    assert lm is not None and lm.image_size == (512, 512 - top)
    shoulders = [11, 12]  # mediapipe's left and right shoulder
    width = np.linalg.norm(full.xy[11] - full.xy[12])  # about 200 px
    off = np.linalg.norm(lm.xy[shoulders] - (full.xy[shoulders] - [0, top]), axis=1)
    assert off.max() < 0.25 * width


def test_a_blank_image_stays_empty(pose):
    for value in (0, 128, 200):
        assert pose.detect(np.full((96, 72, 3), value, np.uint8)) is None


def test_bad_settings():
    with pytest.raises(ValueError, match="thresholds"):
        PoseConfig(retry_confidences=(0.2, 1.5))
    with pytest.raises(ValueError, match="retry_size"):
        PoseConfig(retry_size=8)
