"""mediapipe landmarks: the retries on square views when the first attempt finds no one."""

from __future__ import annotations

import mediapipe  # noqa: F401  (a dependency: a broken install fails here, not skips)
import numpy as np
import pytest
from skimage import data

from clothwild.bodynet.landmarks import MediapipePose, PoseConfig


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


class _Result:
    """A mediapipe result with ``seen`` landmarks at visibility 0.9, the rest at 0.1."""

    def __init__(self, seen: int) -> None:
        from types import SimpleNamespace as NS

        vis = [0.9] * seen + [0.1] * (33 - seen)
        marks = [NS(x=0.5, y=0.1 + 0.02 * i, z=0.0, visibility=v) for i, v in enumerate(vis)]
        self.pose_landmarks = NS(landmark=marks)
        self.pose_world_landmarks = NS(landmark=marks)
        self.segmentation_mask = None


def _scripted(pose, monkeypatch, seen_per_attempt):
    """Make mediapipe answer attempt ``j`` with ``seen_per_attempt[j]`` seen landmarks
    (None: nobody); returns the list the calls are recorded in."""
    from types import SimpleNamespace as NS

    calls = []

    def process(pixels):
        j = len(calls)
        calls.append(pixels.shape)
        seen = seen_per_attempt[j] if j < len(seen_per_attempt) else None
        return NS(pose_landmarks=None) if seen is None else _Result(seen)

    monkeypatch.setattr(pose, "_graph", lambda confidence: NS(process=process))
    return calls


def test_a_person_too_few_landmarks_of_whom_are_seen_is_a_miss(pose, monkeypatch):
    """A retry that returns a "person" with 2 confident landmarks (the body fit needs 4)
    does not end the search: the next attempt's person wins."""
    img = np.zeros((64, 48, 3), np.uint8)
    calls = _scripted(pose, monkeypatch, [None, 2, 33])
    lm = pose.detect(img)
    assert len(calls) == 3
    assert lm is not None and int((lm.visibility >= 0.5).sum()) == 33


def test_only_people_too_few_landmarks_of_whom_are_seen_is_nobody(pose, monkeypatch):
    img = np.zeros((64, 48, 3), np.uint8)
    attempts = len(list(pose._attempts(img)))
    calls = _scripted(pose, monkeypatch, [3] * attempts)
    assert pose.detect(img) is None
    assert len(calls) == attempts == 12  # per threshold (3): the crop and 3 square views


def _noise(indices):
    rng = np.random.default_rng(0)
    imgs = [rng.integers(0, 255, (480, 640, 3), dtype=np.uint8) for _ in range(max(indices) + 1)]
    return [imgs[i] for i in indices]


def test_low_threshold_people_in_pure_noise_are_refused(pose):
    """At a detector threshold of 0.05 mediapipe finds "people" in random noise (these
    three images, among the first 20 of the seed); the body-like checks refuse them."""
    imgs = _noise([1, 16, 19])
    off = PoseConfig(retry_min_span=0.0, retry_min_aspect=0.0, retry_min_mask=0.0)
    with MediapipePose(off) as lax:
        assert sum(lax.detect(img) is not None for img in imgs) >= 2
    assert all(pose.detect(img) is None for img in imgs)


def test_the_body_like_checks_apply_to_lower_thresholds_only(pose, monkeypatch):
    """A small cluster of landmarks, or one off mediapipe's person mask, is a miss at a
    lower threshold; at the main threshold it is taken as it is."""
    from types import SimpleNamespace as NS

    def result(span: float, mask: float):
        marks = [NS(x=0.5 + span * (i % 2 - 0.5) / 2, y=0.5 + span * (i / 32 - 0.5), z=0.0,
                    visibility=0.9) for i in range(33)]
        return NS(pose_landmarks=NS(landmark=marks), pose_world_landmarks=NS(landmark=marks),
                  segmentation_mask=np.full((64, 48), mask, np.float32))

    img = np.zeros((64, 48, 3), np.uint8)
    plan = {}

    def graph(confidence):
        def process(pixels):
            return plan.get(confidence, NS(pose_landmarks=None))
        return NS(process=process)

    monkeypatch.setattr(pose, "_graph", graph)
    for span, mask, found in [(0.05, 1.0, False), (0.6, 0.1, False), (0.6, 0.9, True)]:
        plan.clear()
        plan[0.05] = result(span, mask)
        assert (pose.detect(img) is not None) == found, (span, mask)
    plan.clear()
    plan[0.5] = result(0.05, 0.0)
    assert pose.detect(img) is not None


def test_the_seen_landmarks_needed_are_a_setting(monkeypatch):
    with MediapipePose(PoseConfig(min_visible=2, retry_confidences=())) as p:
        _scripted(p, monkeypatch, [2])
        assert p.detect(np.zeros((64, 48, 3), np.uint8)) is not None
    with pytest.raises(ValueError, match="min_visible"):
        PoseConfig(min_visible=34)
    with pytest.raises(ValueError, match="retry_min_mask"):
        PoseConfig(retry_min_mask=1.5)


def test_bad_settings():
    with pytest.raises(ValueError, match="thresholds"):
        PoseConfig(retry_confidences=(0.2, 1.5))
    with pytest.raises(ValueError, match="retry_size"):
        PoseConfig(retry_size=8)
