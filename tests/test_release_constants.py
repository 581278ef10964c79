"""The release's constants, written out here from REFERENCE.md and the paper, so that a
change to any of them in the code fails a test (the other tests read them from the code)."""

from __future__ import annotations


def test_densepose_loss_settings_per_garment():
    from clothwild.train.losses import RELEASE_GARMENT_LOSS

    # (tau, min_dist, d_max, regulariser weight): dist_thresh, min_dist_thresh,
    # sdf_thresh and cloth_reg_weight of the release's config
    expected = {"uppercloth": (0.03, 0.0, 0.1, 1.0), "coat": (0.10, 0.03, 0.1, 1.0),
                "pants": (0.03, 0.0, 0.1, 1.0), "skirts": (0.03, 0.0, 0.1, 1.0),
                "shoes": (0.03, 0.0, 0.01, 0.1)}
    got = {g: (c.tau, c.min_dist, c.d_max, c.reg_weight)
           for g, c in RELEASE_GARMENT_LOSS.items()}
    assert got == expected
    assert [g for g, c in RELEASE_GARMENT_LOSS.items() if c.drop_empty] == ["uppercloth",
                                                                              "coat"]
    assert [g for g, c in RELEASE_GARMENT_LOSS.items() if c.mirror_x] == ["shoes"]


def test_metric_constants():
    from clothwild.eval.bcc import BCC_CATEGORIES, BCC_THRESHOLD
    from clothwild.eval.chamfer import MIN_PAIRS

    assert BCC_THRESHOLD == 0.03  # 3 cm coverage
    assert MIN_PAIRS == 32  # PW3D.cd_inlier_threshold
    assert BCC_CATEGORIES == {"upper": (1, 2), "lower": (3, 4), "non_cloth": (0,)}


def test_existence_threshold_and_smoothing():
    from clothwild.photo import PipelineConfig
    from clothwild.recon.pipeline import SMOOTH_LAMBDA

    assert SMOOTH_LAMBDA == 0.5
    assert PipelineConfig().existence_threshold == 0.25  # cls_threshold; paper Sec. 3.3
    # the CLI's default is the library's
    from clothwild import cli

    args = cli._build_parser().parse_args(["reconstruct", "photo.jpg", "-o", "out"])
    assert args.existence_threshold == PipelineConfig().existence_threshold


def test_mediapipe_to_coco17():
    from clothwild.bodynet.fit import MP_KEYPOINTS
    from clothwild.bodynet.landmarks import FOOT_LANDMARKS, MP_TO_COCO17

    assert MP_TO_COCO17 == (0, 2, 5, 7, 8, 11, 12, 13, 14, 15, 16, 23, 24, 25, 26, 27, 28)
    assert FOOT_LANDMARKS == (27, 28, 29, 30, 31, 32)
    assert {i: MP_KEYPOINTS[i] for i in (29, 30, 31, 32)} == {
        29: "left_heel", 30: "right_heel", 31: "left_big_toe", 32: "right_big_toe"}
    coco = ("nose", "left_eye", "right_eye", "left_ear", "right_ear", "left_shoulder",
            "right_shoulder", "left_elbow", "right_elbow", "left_wrist", "right_wrist",
            "left_hip", "right_hip", "left_knee", "right_knee", "left_ankle", "right_ankle")
    assert tuple(MP_KEYPOINTS[i] for i in MP_TO_COCO17) == coco


def test_training_schedule_and_crop_camera():
    from clothwild.photo import RELEASE_CROP_FOCAL, RELEASE_CROP_PRINCIPAL
    from clothwild.train.loop import ClothNetTrainConfig

    c = ClothNetTrainConfig()
    assert (c.lr, c.lr_decay, c.lr_decay_epochs, c.epochs, c.batch_size) == (
        1e-4, 0.1, (5.0,), 8, 8)
    assert RELEASE_CROP_FOCAL == (5000.0, 5000.0) and RELEASE_CROP_PRINCIPAL == (96.0, 128.0)



def test_densepose_loss_target_labels():
    """REFERENCE.md §4: upper cloth counts its own and the coat's label, the others their
    own (the release's ``target_cloth_idx``; cloth labels 1-5 in garment order)."""
    from clothwild.train.labels import TARGET_LABELS

    assert TARGET_LABELS == {"uppercloth": (1, 2), "coat": (2,), "pants": (3,),
                             "skirts": (4,), "shoes": (5,)}
