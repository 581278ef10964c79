"""The aligned Chamfer distance on constructed cases with known answers."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from clothwild.body.lbs import axis_angle_to_matrix
from clothwild.eval.chamfer import aligned_chamfer, similarity_fit, spans_plane
from clothwild.render.raster import Camera, merge_meshes


def _rotation(aa) -> np.ndarray:
    import torch

    return axis_angle_to_matrix(torch.tensor(aa, dtype=torch.float64)).numpy()


def test_similarity_fit_recovers_a_transform():
    rng = np.random.default_rng(0)
    src = rng.normal(size=(50, 3))
    R = _rotation([0.3, -1.2, 0.5])
    dst = 1.7 * src @ R.T + [0.1, -2.0, 3.0]
    s, R2, t = similarity_fit(src, dst)
    assert s == pytest.approx(1.7) and np.allclose(R2, R) and np.allclose(t, [0.1, -2, 3])
    assert np.linalg.det(R2) == pytest.approx(1.0)


def _person():
    """A crude 'person': a tall box (torso) and a sphere (head), metres."""
    torso = trimesh.creation.box((0.4, 0.9, 0.25))
    head = trimesh.creation.icosphere(3, 0.12)
    head.apply_translation([0, 0.6, 0])
    return merge_meshes([(torso.vertices, torso.faces), (head.vertices, head.faces)])[:2]


def test_the_same_body_in_another_frame_has_zero_distance():
    gt = _person()
    gt_cam = Camera("pinhole", 96, 128, focal=200.0, t=np.array([0.0, 0.0, 3.0]))
    # the prediction: the same mesh scaled, turned and moved, seen by a camera that
    # makes it project to the same pixels
    s0, R0, t0 = 0.8, _rotation([0.2, 0.9, -0.1]), np.array([0.5, -0.3, 1.0])
    pred = (s0 * gt[0] @ R0.T + t0, gt[1])
    R_c = gt_cam.R @ R0.T
    pred_cam = Camera("pinhole", 96, 128, R=R_c, focal=200.0,
                      t=s0 * gt_cam.t - R_c @ t0)
    r = aligned_chamfer(pred, pred_cam, gt, gt_cam)
    assert r is not None and r.pairs > 1000
    assert r.cd_mm == pytest.approx(0.0, abs=1e-6)
    # point-to-surface distances come from a float32 BVH: zero to well under a micrometre
    assert r.surface_cd_mm == pytest.approx(0.0, abs=1e-3)
    assert r.scale == pytest.approx(1 / s0)


def test_a_wider_prediction_costs_its_offset():
    gt = _person()
    cam = Camera("pinhole", 96, 128, focal=200.0, t=np.array([0.0, 0.0, 3.0]))
    torso = trimesh.creation.box((0.44, 0.9, 0.25))  # 2 cm wider on each side
    head = trimesh.creation.icosphere(3, 0.12)
    head.apply_translation([0, 0.6, 0])
    pred = merge_meshes([(torso.vertices, torso.faces), (head.vertices, head.faces)])[:2]
    r = aligned_chamfer(pred, cam, gt, cam)
    # the similarity shrinks the wider box a little, so the cost is at most the offset
    assert 0.5 < r.surface_cd_mm < 20.0 and r.cd_mm > r.surface_cd_mm


def test_similarity_fit_stays_a_rotation_for_a_mirrored_target():
    # a nearly flat cloud and its mirror image across its plane: the best proper
    # similarity is about the identity; the reflection itself is not a rotation
    rng = np.random.default_rng(1)
    src = np.c_[rng.normal(size=(60, 2)), 0.01 * rng.normal(size=60)]
    dst = src * [1.0, 1.0, -1.0]
    s, R, t = similarity_fit(src, dst)
    assert np.linalg.det(R) == pytest.approx(1.0)
    assert np.allclose(R, np.eye(3), atol=1e-2) and s == pytest.approx(1.0, abs=1e-3)
    assert np.abs(dst - (s * src @ R.T + t)).max() < 0.1  # the z noise, doubled


def test_similarity_fit_refuses_what_it_cannot_fit():
    pts = np.random.default_rng(2).normal(size=(5, 3))
    for src, dst, says in ((pts[:2], pts[:2], "at least 3"), (pts, pts[:4], "one shape"),
                           (pts[:, :2], pts[:, :2], "one shape"),
                           (np.r_[pts[:4], [[np.nan, 0, 0]]], pts, "NaN")):
        with pytest.raises(ValueError, match=says):
            similarity_fit(src, dst)


def test_spans_plane():
    rng = np.random.default_rng(3)
    line = np.outer(rng.normal(size=40), [0.3, -0.2, 0.9]) + [1.0, 2.0, 3.0]
    assert not spans_plane(line.astype(np.float32).astype(np.float64))  # float32 residue
    assert not spans_plane(np.tile([[0.1, 0.7, 2.3]], (7, 1)))
    assert not spans_plane(rng.normal(size=(2, 3)))
    flat = np.c_[rng.normal(size=(40, 2)), np.zeros(40)] + [0.0, 0.0, 3.0]
    assert spans_plane(flat) and spans_plane(rng.normal(size=(40, 3)))


def test_an_alignment_through_one_face_is_no_result():
    # one big triangle covers the whole crop: every pixel pairs the same centroid, so the
    # similarity's scale and rotation are arbitrary (it shrank the prediction to a point)
    ball = trimesh.creation.icosphere(2, 0.3)
    mesh = (np.asarray(ball.vertices), np.asarray(ball.faces))
    cam = Camera("pinhole", 32, 24, focal=40.0, t=np.array([0.0, 0.0, 3.0]))
    wall = (np.array([[-50.0, -50, 1], [50, -50, 1], [0, 50, 1]]), np.array([[0, 1, 2]]))
    assert aligned_chamfer(mesh, cam, mesh, cam) is not None
    assert aligned_chamfer(mesh, cam, wall, cam) is None
    assert aligned_chamfer(wall, cam, mesh, cam) is None
    for bad in (2, 0, -1, True, 3.5):
        with pytest.raises(ValueError, match="min_pairs"):
            aligned_chamfer(mesh, cam, mesh, cam, min_pairs=bad)


def _hidden_patch(mesh: tuple[np.ndarray, np.ndarray], depth: float):
    """``mesh`` with a tiny triangle ``depth`` metres out from its farthest vertex from
    the camera (+z): hidden behind it, so the rasterised pairs (and the alignment) are
    those of ``mesh`` alone; returns the mesh and the triangle's three vertices."""
    v, f = mesh
    back = v[np.argmax(v[:, 2])]
    tip = back * (1 + depth / np.linalg.norm(back))
    tri = tip + np.array([[0.0, 0, 0], [1e-4, 0, 0], [0, 1e-4, 0]])
    return (np.vstack([v, tri]), np.vstack([f, len(v) + np.arange(3)[None]])), tri


def test_chamfer_of_a_known_extra_patch_in_either_mesh():
    ball = trimesh.creation.icosphere(2, 0.3)
    gt = (np.asarray(ball.vertices), np.asarray(ball.faces))
    cam = Camera("pinhole", 96, 128, focal=200.0, t=np.array([0.0, 0.0, 3.0]))
    pred, tri = _hidden_patch(gt, 0.1)
    # the slow answer: the patch's three vertices are the only ones off the other mesh
    near = np.sqrt(((tri[:, None] - gt[0][None]) ** 2).sum(-1)).min(1)
    expected = 1000.0 * 0.5 * near.sum() / len(pred[0])
    assert expected == pytest.approx(1000 * 0.5 * 0.3 / 165, rel=1e-3)  # ~0.909 mm
    for a, b in ((pred, gt), (gt, pred)):  # both directed terms, halved
        r = aligned_chamfer(a, cam, b, cam)
        assert r.scale == pytest.approx(1.0, abs=1e-9)
        assert r.cd_mm == pytest.approx(expected, rel=1e-6)
        # point to surface: the patch lies out along the sphere's own vertex direction,
        # so its nearest surface point is that vertex (float32 BVH)
        assert r.surface_cd_mm == pytest.approx(expected, abs=1e-3)


def test_surface_chamfer_of_two_parallel_squares():
    from clothwild.eval.chamfer import surface_chamfer_mm

    v = np.array([[0.0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])
    f = np.array([[0, 1, 2], [0, 2, 3]])
    lifted = v + [0.0, 0.0, 0.01]  # 1 cm above, the same extent: every sample 10 mm away
    assert surface_chamfer_mm((v, f), (lifted, f)) == pytest.approx(10.0, abs=1e-3)
    assert surface_chamfer_mm((v, f), (v, f)) == pytest.approx(0.0, abs=1e-4)


def test_too_few_shared_pixels():
    gt = _person()
    cam = Camera("pinhole", 96, 128, focal=200.0, t=np.array([0.0, 0.0, 3.0]))
    away = Camera("pinhole", 96, 128, focal=200.0, t=np.array([5.0, 0.0, 3.0]))
    assert aligned_chamfer(gt, away, gt, cam) is None
    with pytest.raises(ValueError, match="same size"):
        aligned_chamfer(gt, Camera("pinhole", 50, 50, focal=1.0), gt, cam)


def test_synthetic_ground_truth_projects_onto_the_person(tiny_synth, anny_body):
    from clothwild.data.parsing import read_parsing
    from clothwild.eval.reconstruct import synthetic_ground_truth
    from clothwild.render.raster import rasterize

    doc, (v, f), cam = synthetic_ground_truth(tiny_synth, "val", 0, anny_body)
    person = doc["people"][0]
    frags = rasterize(v, f, cam)
    parsing = read_parsing(tiny_synth / "parsing" / "val" / f"1_{person['ann_id']}.png")
    mask = parsing > 0  # the person's own labelled pixels (hair aside: 2)
    mesh = frags.face >= 0
    hair = parsing == 2
    inter = (mask & mesh & ~hair).sum()
    union = ((mask & ~hair) | mesh).sum()
    assert inter / union > 0.8, inter / union


def test_a_damaged_ground_truth_names_its_file(tiny_synth, anny_body, tmp_path):
    """A gt JSON that is not JSON, a mesh archive without the garment's arrays, and one
    of pickled objects: a DataError naming the file (they were a bare codec error, a
    KeyError's traceback and numpy's advice to load it unsafely)."""
    import json
    import shutil

    import numpy as np

    from clothwild.data.sample import DataError
    from clothwild.eval.reconstruct import synthetic_ground_truth

    root = tmp_path / "synth"
    shutil.copytree(tiny_synth / "gt", root / "gt")
    doc_path = root / "gt" / "val" / "00000000.json"
    doc = json.loads(doc_path.read_text())
    npz = root / doc["meshes"]
    if not doc["people"][0]["garments"]:
        pytest.skip("the fixture's first person wears nothing")
    np.savez(npz, other=np.zeros(3))
    with pytest.raises(DataError, match=f"{npz.name}: no array .*_verts"):
        synthetic_ground_truth(root, "val", 0, anny_body)
    np.savez(npz, **{f"{k}_{p}": np.array([object()], dtype=object)
                     for g in doc["people"][0]["garments"] for k in g["meshes"]
                     for p in ("verts", "faces")})
    with pytest.raises(DataError, match="pickled objects, which are never read") as err:
        synthetic_ground_truth(root, "val", 0, anny_body)
    assert "allow_pickle" not in str(err.value)
    doc_path.write_bytes(b"\x8c\xff")
    with pytest.raises(DataError, match="00000000.json: cannot read"):
        synthetic_ground_truth(root, "val", 0, anny_body)


def test_report_files(tmp_path):
    import json

    from clothwild.eval.report import write_report

    scores = {"existence_acc": 0.91, "gender_acc": 0.96, "bcc": 0.87, "people": 10,
              "bcc_per_category": {"upper": 0.9, "lower": 0.8, "non_cloth": 0.9}}
    recon = {"people": 4, "failures": 0, "methods": {
        "clothwild": {"cd_mm": 30.0, "cd_median_mm": 29.0, "surface_cd_mm": 28.0,
                      "s_per_image": 4.0, "people": 4,
                      "bcc": 0.81, "bcc_stderr": 0.02, "code_s_per_image": 0.05,
                      "model_s_per_image": 1.5, "model_s_people": 2,
                      "bcc_per_photo": 0.84, "bcc_per_photo_stderr": 0.01,
                      "bcc_per_photo_paired_stderr": {"smplicit_fits": 0.05}},
        "smplicit_fits": {"cd_mm": 35.0, "surface_cd_mm": 33.0, "s_per_image": 40.0,
                          "people": 4, "bcc": 0.75, "code_s_per_image": 36.5,
                          "model_s_per_image": 37.8, "model_s_people": 2}}}
    blocked = tmp_path / "blocked"
    (blocked / "cd.png").mkdir(parents=True)  # the three files or none of them
    with pytest.raises(IsADirectoryError, match=r"Is a directory: .*cd\.png"):
        write_report(blocked, scores, recon, ["clothwild eval report ..."])
    assert [p.name for p in blocked.iterdir()] == ["cd.png"]
    path = write_report(tmp_path, scores, recon, ["clothwild eval report ..."])
    text = path.read_text()
    assert ("| clothwild | 30.0 | 29.0 | 28.0 | 0.840 +- 0.010 | 0.810 +- 0.020 | 4.00 | 0.050 "
            "| 1.50 | 40.34 | 0.846 | 10.21 |" in text)
    # a summary without medians and per-photo BCC (an older one) leaves their columns empty
    assert ("| smplicit_fits | 35.0 | n/a | 33.0 | n/a | 0.750 | 40.00 | 36.500 | 37.80 | 45.66 "
            "| 0.700 | 105.43 |" in text)
    # ClothNet scores without the per-photo average: the pooled BCC, not beside the paper's
    assert ("| BCC pooled over all points (the paper's 0.846 averages each photo's; not "
            "recorded here) | 0.870 | |") in text and "Not run for this report" in text
    # results.json says the claims as the report does, to be read without it
    saved = json.loads((tmp_path / "results.json").read_text())
    assert saved["claims"][0] in text and saved["claims"][0].startswith("- lower CD")
    # without an error a difference is not read (it was "holds")
    assert ("- lower CD than the fits: **unresolved (no error)** (mean 30.0 vs 35.0 mm, "
            "difference -5.0 mm)") in text
    assert "on the medians" not in text  # the fits have none here
    # the fits of an older summary have no per-photo BCC: the pooled one makes the claim
    assert ("- higher BCC than the fits: **unresolved (no error)** (0.810 vs 0.750, "
            "difference +0.060)") in text
    both = json.loads(json.dumps(recon))
    both["methods"]["smplicit_fits"]["bcc_per_photo"] = 0.80
    text2 = write_report(tmp_path / "per_photo", scores, both, []).read_text()
    assert ("- higher BCC than the fits, each photo's accuracies averaged as the release's "
            "evaluation does: **within the noise** (0.840 vs 0.800, difference +0.040 +- "
            "0.050 (paired SE, same people))") in text2
    assert ("  - pooled over all points, where people with many labelled points weigh more: "
            "**unresolved (no error)** (0.810 vs 0.750, difference +0.060)") in text2
    assert json.loads((tmp_path / "per_photo" / "results.json").read_text())[
        "smplicit_fits"]["bcc_per_photo"] == 0.80
    assert "BCC, each photo's" not in text2
    # scores that do not record their threshold are of before 2026-12-24, at 0.5
    assert ("| existence threshold of these decisions | 0.5 (not recorded: the default "
            "before 2026-12-24) | 0.25 |") in text2
    per_sample = dict(scores, bcc_per_sample=0.88, bcc_per_sample_stderr=0.01,
                      existence_threshold=0.25)
    text3 = write_report(tmp_path / "per_sample", per_sample, recon, []).read_text()
    assert ("| BCC, each photo's accuracies averaged (as the paper) | 0.880 +- 0.010 | "
            "0.846 |") in text3
    assert "| BCC pooled over all points | 0.870 | |" in text3
    assert "| existence threshold of these decisions | 0.25 | 0.25 |" in text3
    doc3 = json.loads((tmp_path / "per_sample" / "results.json").read_text())
    assert doc3["clothnet_eval"]["bcc_per_sample"] == 0.88
    assert "- at least 50x faster per image: **does not hold** (10.0x; the paper's" in text
    # the codes alone, and the bound the shared stages (3.95 s) put on the whole
    assert "codes alone (ClothNet's forward pass against the fits' optimisation): 730x" in text
    assert "(0.050 vs 36.50 s)" in text and "end-to-end ratio at 10.1x" in text
    # without pre-processing, as the paper times it; only 2 of the 4 records hold it
    assert ("as the paper measures it (pre-processing excluded: the codes' network, decoding, "
            "meshing, posing; the stages' seconds added up, both decoding workers' counted): "
            "25.2x (1.50 vs 37.80 s, over the 2 people whose records hold "
            "it)") in text
    assert "Seconds per image" not in text
    # seconds from a timing run of their own: said under the table, kept in results.json
    timed = dict(recon, seconds_source={"records": "timing.json", "photos": 3, "people": 2,
                                        "methods": ["clothwild", "smplicit_fits"],
                                        "run_methods": ["clothwild", "smplicit_fits"],
                                        "seconds": {}})
    text4 = write_report(tmp_path / "timed", scores, timed, []).read_text()
    assert ("Seconds per image (the three s / image columns and the speed claims below) of "
            "clothwild, smplicit_fits: the medians of a run of their own on 2 of these photos "
            "(`timing.json`, its command below)") in text4
    assert json.loads((tmp_path / "timed" / "results.json").read_text())[
        "seconds_source"] == {"records": "timing.json", "photos": 3, "people": 2,
                              "methods": ["clothwild", "smplicit_fits"]}
    doc = json.loads((tmp_path / "results.json").read_text())
    assert "seconds_source" not in doc and "claims_release_fits" not in doc
    assert "SMPLicit's own fitting framework" not in text
    # SMPLicit's own framework, when scored: a row of the table, claims of its own
    release = json.loads(json.dumps(recon))
    release["methods"]["smplicit_release_fits"] = {"cd_mm": 33.0, "s_per_image": 6.0,
                                                   "people": 4, "bcc": 0.70}
    text5 = write_report(tmp_path / "release", scores, release, []).read_text()
    assert "| smplicit_release_fits | 33.0 | n/a | n/a |" in text5
    own = text5.split("SMPLicit's own fitting framework (smplicit_release_fits")[1]
    assert "- lower CD than the fits: **unresolved (no error)** (mean 30.0 vs 33.0 mm" in own
    assert "**does not hold** (1.5x" in own
    doc5 = json.loads((tmp_path / "release" / "results.json").read_text())
    assert doc5["claims_release_fits"][0] in own and doc5["claims"] == saved["claims"]
    assert doc5["smplicit_release_fits"]["cd_mm"] == 33.0
    # each method's BCC on the reconstruction's photos; the ClothNet evaluation apart
    assert doc["clothwild"]["cd_mm"] == 30.0 and doc["clothwild"]["bcc"] == 0.81
    assert doc["clothwild"]["cd_median_mm"] == 29.0 and doc["smplicit_fits"]["cd_median_mm"] is None
    assert doc["smplicit_fits"]["s_per_image"] == 40.0 and doc["smplicit_fits"]["bcc"] == 0.75
    assert doc["smplicit_fits"]["code_s_per_image"] == 36.5
    assert doc["smplicit_fits"]["model_s_per_image"] == 37.8
    assert doc["clothnet_eval"]["bcc"] == 0.87 and doc["clothnet_eval"]["gender_acc"] == 0.96
    assert (tmp_path / "cd.png").stat().st_size > 1000
    assert "| gender accuracy | 0.960 | 0.918 |" in text and "plain crop" not in text
    # the gender read over the pipeline's views says so, with the plain crop's beside it
    tta = dict(scores, gender_tta_views=6, gender_acc_plain=0.94)
    text = write_report(tmp_path / "tta", tta, recon, []).read_text()
    assert "| gender accuracy (6 views, `clothwild.net.tta`) | 0.960 | 0.918 |" in text
    assert "| gender accuracy, the plain crop only (as the paper) | 0.940 | |" in text
    doc = json.loads((tmp_path / "tta" / "results.json").read_text())
    assert doc["clothnet_eval"]["gender_acc_plain"] == 0.94
    assert "cd_breakdown" not in doc and "groups of the photos" not in text
    # the breakdown by body fit and garment worn: a table, kept in results.json
    group = {"group": "wearing skirts", "people": 3,
             "cd_mm": {"clothwild": 60.0, "smplicit_fits": 56.0},
             "difference_mm": {"smplicit_fits": 4.0}, "stderr": {"smplicit_fits": 1.5}}
    text = write_report(tmp_path / "groups", scores, dict(recon, breakdown=[group]),
                        []).read_text()
    assert "| wearing skirts | 3 | 60.0 | 56.0 | +4.0 +- 1.5 |" in text
    assert ("clothwild is behind the fits beyond twice the error on: wearing skirts (+4.0 +- "
            "1.5 mm).") in text
    doc = json.loads((tmp_path / "groups" / "results.json").read_text())
    assert doc["cd_breakdown"] == [group]
    assert "bcc_breakdown" not in doc and "three categories" not in text
    # BCC by group, with its categories: a table of its own, kept in results.json
    bcc_group = {"group": "all photos", "people": 3,
                 "bcc": {"clothwild": 0.8, "smplicit_fits": 0.83},
                 "bcc_per_category": {m: {"upper": 0.85, "lower": 0.75, "non_cloth": 0.8}
                                      for m in ("clothwild", "smplicit_fits")},
                 "difference": {"smplicit_fits": -0.03}, "stderr": {"smplicit_fits": 0.01}}
    text = write_report(tmp_path / "bcc", scores, dict(recon, bcc_breakdown=[bcc_group]),
                        []).read_text()
    assert ("| all photos | 3 | 0.800 (0.850 / 0.750 / 0.800) | 0.830 (0.850 / 0.750 / 0.800) "
            "| -0.030 +- 0.010 |") in text
    assert "three categories" in text
    assert json.loads((tmp_path / "bcc" / "results.json").read_text())["bcc_breakdown"] == [
        bcc_group]
    assert "garment_fidelity" not in doc and "## Garment fidelity" not in text
    # the garment fidelity diagnostic: its own table, kept in results.json
    fidelity = {"people": 5, "resolution": 64, "garments": {"skirts": {
        "people": 2, "clothnet_mm": 90.0, "mean_garment_mm": 70.0, "difference_mm": 20.0,
        "stderr": 4.0, "closer_share": 0.5, "code_spread": 0.21, "code_correlation": 0.05}}}
    text = write_report(tmp_path / "fid", scores, recon, [], fidelity=fidelity).read_text()
    assert "## Garment fidelity (synthetic only; a diagnostic, not in the paper)" in text
    assert "| skirts | 2 | 90.0 | 70.0 | +20.0 +- 4.0 | 50% | 0.21 | 0.05 |" in text
    assert text.index("## Garment fidelity") < text.index("## Ablations")
    doc = json.loads((tmp_path / "fid" / "results.json").read_text())
    assert doc["garment_fidelity"] == fidelity


def test_fits_claims_read_the_noise():
    from clothwild.eval.report import fits_claims

    a = {"cd_mm": 50.0, "bcc": 0.80, "bcc_stderr": 0.02, "s_per_image": 1.0}
    b = {"cd_mm": 46.0, "bcc": 0.78, "bcc_stderr": 0.02, "s_per_image": 60.0}
    cd, bcc, speed = fits_claims({"clothwild": a, "smplicit_fits": b})  # no code times
    assert "**unresolved (no error)** (mean 50.0 vs 46.0 mm, difference +4.0 mm)" in cd
    assert "**within the noise**" in bcc and "+0.020 +- 0.028" in bcc
    assert "**holds** (60.0x; the paper's own figures: 10.3x)" in speed
    assert fits_claims({"clothwild": a}) == []
    # the paired error of the same people, when the evaluation has it, decides instead
    paired = {**a, "bcc_paired_stderr": {"smplicit_fits": 0.005}}
    _, bcc, _ = fits_claims({"clothwild": paired, "smplicit_fits": b})
    assert "**holds**" in bcc and "+0.020 +- 0.005 (paired SE, same people)" in bcc
    # the CD claim reads the paired error of the means the same way
    noisy = {**a, "cd_paired_stderr": {"smplicit_fits": 2.5}}
    cd, _, _ = fits_claims({"clothwild": noisy, "smplicit_fits": b})
    assert ("**within the noise** (mean 50.0 vs 46.0 mm, difference +4.0 +- 2.5 mm (paired "
            "SE of the means, same people))") in cd
    sure = {**a, "cd_mm": 40.0, "cd_paired_stderr": {"smplicit_fits": 2.5}}
    cd, _, _ = fits_claims({"clothwild": sure, "smplicit_fits": b})
    assert cd.startswith("- lower CD than the fits: **holds** (mean 40.0 vs 46.0 mm")
    # the claim is the mean's (the release's CD); the medians' reading follows it, and
    # may differ: here the fits win on the mean and the two are level on the median
    both = {**a, "cd_mm": 58.2, "cd_paired_stderr": {"smplicit_fits": 0.5},
            "cd_median_mm": 41.5, "cd_median_paired_stderr": {"smplicit_fits": 0.6}}
    fits = {**b, "cd_mm": 56.9, "cd_median_mm": 41.8}
    cd, median, _, _ = fits_claims({"clothwild": both, "smplicit_fits": fits})
    assert cd.startswith("- lower CD than the fits: **does not hold** (mean 58.2 vs 56.9 mm, "
                         "difference +1.3 +- 0.5 mm")
    assert median == ("  - on the medians, which the few photos with a failed body fit sway "
                      "less: **within the noise** (median 41.5 vs 41.8 mm, difference -0.3 "
                      "+- 0.6 mm (paired SE of the medians, same people))")


def test_fits_claims_read_the_fits_they_are_asked_for():
    """The same claims against SMPLicit's own framework: its figures and its paired
    errors, not the other fits'."""
    from clothwild.eval.report import fits_claims

    a = {"cd_mm": 50.0, "s_per_image": 1.0,
         "cd_paired_stderr": {"smplicit_fits": 9.0, "smplicit_release_fits": 0.5},
         "cd_paired_difference_mm": {"smplicit_fits": -1.0, "smplicit_release_fits": -4.0}}
    methods = {"clothwild": a, "smplicit_fits": {"cd_mm": 51.0, "s_per_image": 40.0},
               "smplicit_release_fits": {"cd_mm": 54.0, "s_per_image": 3.0}}
    cd, speed = fits_claims(methods, "smplicit_release_fits")
    assert cd.startswith("- lower CD than the fits: **holds** (mean 50.0 vs 54.0 mm, "
                         "difference -4.0 +- 0.5 mm")
    assert "**does not hold** (3.0x" in speed
    assert fits_claims(methods)[0].startswith("- lower CD than the fits: **within the "
                                              "noise** (mean 50.0 vs 51.0 mm")
    assert fits_claims({"clothwild": a}, "smplicit_release_fits") == []


def test_the_cd_claim_is_read_on_the_photos_both_methods_have():
    """A method without a CD on the hardest photos had the lower mean and the claim "held"
    by 15 mm, where it was 1 mm worse on every photo both had."""
    from clothwild.eval.reconstruct import summarise_records
    from clothwild.eval.report import fits_claims

    def rec(i):
        hard = i >= 90
        fits = 200.0 if hard else 40.0 + i % 7
        return {"index": i, "person": f"p{i}", "result": True, "bcc_key": None,
                "kp_px": 3.0, "kp_mm": 50.0,
                "methods": {"clothwild": {"cd_mm": None if hard else fits + 1.0,
                                          "surface_cd_mm": None if hard else fits + 1.0,
                                          "seconds": 1.0, "code_seconds": 0.1, "bcc": None},
                            "smplicit_fits": {"cd_mm": fits, "surface_cd_mm": fits,
                                              "seconds": 40.0, "code_seconds": 39.0,
                                              "bcc": None}}}

    summary = summarise_records([rec(i) for i in range(100)],
                                ("clothwild", "smplicit_fits"))["methods"]
    cw = summary["clothwild"]
    assert cw["cd_paired_photos"] == {"smplicit_fits": 90}
    assert cw["cd_paired_difference_mm"]["smplicit_fits"] == pytest.approx(1.0)
    assert cw["cd_median_paired_difference_mm"]["smplicit_fits"] == pytest.approx(1.0)
    cd = fits_claims(summary)[0]
    assert cd.startswith("- lower CD than the fits: **does not hold** (mean ")
    assert "difference on the 90 photos both have +1.0 +- 0.0 mm" in cd


def test_mean_difference_stderr_is_the_paired_bootstrap_of_the_means():
    from clothwild.eval.chamfer import mean_difference_stderr, median_difference_stderr

    rng = np.random.default_rng(3)
    a = rng.uniform(20, 80, 30)
    b = a + rng.normal(0, 2.0, 30)
    assert mean_difference_stderr(a, a + 5.0) == pytest.approx(0.0, abs=1e-9)
    # draw for draw the plain paired bootstrap (the draws of bootstrap_draws, seed 0)
    draws = np.random.default_rng(0).integers(0, 30, (1000, 30))
    plain = np.std(a[draws].mean(1) - b[draws].mean(1))
    assert mean_difference_stderr(a, b) == pytest.approx(plain, rel=1e-12)
    # near the textbook error of a mean of paired differences
    assert mean_difference_stderr(a, b) == pytest.approx(
        np.std(a - b, ddof=1) / np.sqrt(30), rel=0.15)
    # a person's photos move together: four identical photos each are still 30 people
    keys = np.repeat(np.arange(30), 4).tolist()
    assert mean_difference_stderr(np.repeat(a, 4), np.repeat(b, 4), keys=keys) == \
        pytest.approx(plain, rel=1e-12)
    # one wild photo moves the mean's error, hardly the median's
    wild_a, wild_b = a.copy(), b.copy()
    wild_a[0], wild_b[0] = 300.0, 200.0
    assert mean_difference_stderr(wild_a, wild_b) > 5 * mean_difference_stderr(a, b)
    assert median_difference_stderr(wild_a, wild_b) < 2 * median_difference_stderr(a, b)
    assert mean_difference_stderr(a[:1], b[:1]) is None
    with pytest.raises(ValueError, match="same people"):
        mean_difference_stderr(a, b[:-1])


def test_median_difference_stderr_is_paired():
    from clothwild.eval.chamfer import median_difference_stderr

    rng = np.random.default_rng(0)
    a = rng.uniform(20, 80, 40)  # people differ a lot
    # a constant offset on every person: the medians differ by exactly it in every draw
    assert median_difference_stderr(a, a - 3.0) == pytest.approx(0.0, abs=1e-9)
    b = a + rng.normal(0, 2.0, 40)  # a per-person difference of 2 mm
    se = median_difference_stderr(a, b)
    assert 0.05 < se < 2.0
    # unpaired draws would carry the spread of the people themselves
    draws = np.random.default_rng(1).integers(0, 40, (1000, 40))
    unpaired = np.std(np.median(a[draws], 1) - np.median(b[draws[::-1]], 1))
    assert se < unpaired / 2
    assert median_difference_stderr(a[:1], b[:1]) is None
    with pytest.raises(ValueError, match="same people"):
        median_difference_stderr(a, b[:-1])


def test_median_difference_stderr_draws_a_persons_photos_together():
    from clothwild.eval.chamfer import median_difference_stderr

    rng = np.random.default_rng(2)
    a = rng.uniform(20, 80, 12)
    b = a + rng.normal(0, 3.0, 12)
    # a key per photo is the plain paired bootstrap, draw for draw
    draws = np.random.default_rng(0).integers(0, 12, (1000, 12))
    plain = np.std(np.median(a[draws], 1) - np.median(b[draws], 1))
    assert median_difference_stderr(a, b) == pytest.approx(plain, rel=1e-12)
    assert median_difference_stderr(a, b, keys=list("abcdefghijkl")) == pytest.approx(plain)
    # each person photographed 4 times with the same scores: 48 photos are still 12
    # people, so the error is the 12-person one (drawing photos one by one gives another)
    a4, b4 = np.repeat(a, 4), np.repeat(b, 4)
    keys = np.repeat(np.arange(12), 4).tolist()
    assert median_difference_stderr(a4, b4, keys=keys) == pytest.approx(plain, rel=1e-12)
    assert median_difference_stderr(a4, b4) != pytest.approx(plain, rel=1e-3)
    assert median_difference_stderr(a4, b4, keys=[0] * 48) is None
    with pytest.raises(ValueError, match="person keys"):
        median_difference_stderr(a4, b4, keys=keys[:-1])


def test_ablation_order_checks_the_paper_claims():
    from clothwild.eval.report import ablation_order

    paper = {"silhouette": 0.644, "densepose+silhouette": 0.684, "densepose": 0.689,
             "without_regulariser": 0.381}
    assert all(ok for _, ok, _ in ablation_order(paper)) and len(ablation_order(paper)) == 3
    flipped = dict(paper, silhouette=0.70)
    assert [ok for _, ok, _ in ablation_order(flipped)] == [True, False, True]
    close = dict(paper, without_regulariser=0.63)  # lowest, but not clearly
    claim, ok, detail = ablation_order(close)[-1]
    assert claim == "without the regulariser clearly worst (by >= 0.02)" and not ok
    assert detail == "difference -0.014 (against silhouette)"
    se = {k: 0.01 for k in paper}
    (_, ok, d), = ablation_order({"densepose": 0.7, "silhouette": 0.6}, stderr=se)
    assert ok and d == "difference +0.100 +- 0.014 (combined), resolved"
    (_, ok, d), = ablation_order({"densepose": 0.7, "silhouette": 0.69}, stderr=se)
    assert ok and d.endswith("within the noise of this sample")
    # the same people: the paired error of the difference overrules the combined one,
    # whichever way round it is given
    for paired in ({"densepose": {"silhouette": 0.004}}, {"silhouette": {"densepose": 0.004}}):
        (_, ok, d), = ablation_order({"densepose": 0.7, "silhouette": 0.69}, stderr=se,
                                     paired=paired)
        assert ok and d == "difference +0.010 +- 0.004 (paired), resolved"
    assert ablation_order({"densepose": 0.7}) == []


def test_report_with_ablations(tmp_path):
    import json

    from clothwild.eval.report import write_report

    scores = {"existence_acc": 0.91, "gender_acc": 0.96, "bcc": 0.87, "people": 10}
    recon = {"people": 1, "failures": 0, "methods": {},
             "bodynet": {"keypoint_px": 5.04, "pa_mpjpe_mm": 68.58, "people": 1}}
    ablations = {"densepose": {"bcc": 0.70, "existence_acc": 0.9, "gender_acc": 0.8,
                               "bcc_stderr": 0.01},
                 "silhouette": {"bcc": 0.72, "existence_acc": 0.9, "gender_acc": 0.8,
                                "code_rms": 0.5},
                 "mean_garments": {"bcc": 0.10, "code_rms": 0.0}}
    text = write_report(tmp_path, scores, recon, [], ablations=ablations,
                        ablation_notes="600 steps each").read_text()
    assert "| yes | no | yes | 0.700 +- 0.010 | 0.900 | 0.800 | n/a | 0.689 |" in text
    assert "| no | yes | yes | 0.720 | 0.900 | 0.800 | 0.500 | 0.644 |" in text
    assert "(mean garments) | | | 0.100 | n/a | n/a | 0.000 | n/a |" in text
    assert "The mean-garment control scores BCC 0.100." in text
    assert "5.0 px 2D error, PA-MPJPE 68.6 mm." in text
    # with the mean and the share of failed fits beside the median
    recon["bodynet"].update(pa_mpjpe_mean_mm=81.27, share_over_100mm=0.3)
    again = write_report(tmp_path / "b", scores, recon, []).read_text()
    assert ("PA-MPJPE 68.6 mm (mean 81.3 mm; 30% of the people at 100 mm or more)."
            in again)
    assert "It differs from densepose, silhouette." in text
    assert ("- DensePose > silhouette: **does not hold** (difference -0.020)" in text
            and "600 steps each" in text)
    doc = json.loads((tmp_path / "results.json").read_text())
    assert doc["ablation_silhouette"] == {"bcc": 0.72, "bcc_stderr": None, "code_rms": 0.5,
                                          "existence_acc": 0.9, "existence_threshold": None,
                                          "gender_acc": 0.8,
                                          "people": None, "distinct_people": None,
                                          "bcc_paired_stderr": None, "weights": None,
                                          "trained": None}


def test_ablation_results_read_back_from_a_report(tmp_path):
    import json
    import re

    import pytest

    from clothwild.eval.report import read_ablation_results, write_report

    scores = {"existence_acc": 0.91, "gender_acc": 0.96, "bcc": 0.87, "people": 10}
    recon = {"people": 1, "failures": 0, "methods": {}}
    ablations = {"densepose": {"bcc": 0.70, "bcc_stderr": 0.01, "existence_acc": 0.9,
                               "gender_acc": 0.8, "code_rms": 0.4, "people": 4,
                               "existence_threshold": 0.25,
                               "distinct_people": 4, "bcc_paired_stderr": {"silhouette": 0.003},
                               "weights": "runs/dp/clothnet.pt", "trained": "900 steps"},
                 "silhouette": {"bcc": 0.65, "bcc_paired_stderr": {"densepose": 0.003}},
                 "mean_garments": {"bcc": 0.60}}
    first = write_report(tmp_path / "a", scores, recon, [], ablations=ablations).read_text()
    back = read_ablation_results(tmp_path / "a" / "results.json")
    assert list(back) == list(ablations)
    assert back["densepose"] == ablations["densepose"]
    assert back["silhouette"]["bcc_paired_stderr"] == {"densepose": 0.003}
    # a report from the read-back scores has the same ablation table and claims
    second = write_report(tmp_path / "b", scores, recon, [], ablations=back).read_text()
    section = slice(first.index("## Ablations"), first.index("## Commands"))
    assert first[section] == second[second.index("## Ablations"):second.index("## Commands")]
    bad = tmp_path / "bad.json"
    for text, needle in (("{not json", "expected a report's results.json"),
                         ("[1, 2]", "expected a JSON object"),
                         (json.dumps({"clothwild": {"cd_mm": 1.0}}), "no ablation_* entries"),
                         (json.dumps({"ablation_dense": {"bcc": 0.7}}), "unknown ablation"),
                         (json.dumps({"ablation_densepose": {"bcc": "high"}}), "numeric bcc"),
                         (json.dumps({"ablation_densepose": {"bcc": True}}), "numeric bcc")):
        bad.write_text(text)
        with pytest.raises(ValueError, match=re.escape(needle)) as e:
            read_ablation_results(bad)
        assert "bad.json" in str(e.value)
    with pytest.raises(ValueError, match="nope.json"):
        read_ablation_results(tmp_path / "nope.json")


def test_clothnet_results_read_back_from_an_evaluation_or_a_report(tmp_path):
    import json
    import re

    import pytest

    from clothwild.eval.report import CLOTHNET_KEYS, read_clothnet_results, write_report

    scores = {"existence_acc": 0.91, "gender_acc": 0.96, "gender_stderr": 0.005, "bcc": 0.87,
              "bcc_stderr": 0.003, "people": 10, "distinct_people": 5,
              "bcc_per_category": {"upper": 0.9, "lower": 0.8, "non_cloth": 0.9},
              "bcc_per_sample": 0.88, "bcc_per_sample_stderr": 0.004,
              "bcc_per_sample_per_category": {"upper": 0.91, "lower": 0.83, "non_cloth": 0.9},
              "existence_per_garment": {"coat": 0.8}, "bcc_ground_truth_garments": 0.79,
              "bcc_ground_truth_per_category": {"upper": 0.7, "lower": 0.8,
                                                "non_cloth": 0.9},
              "weights_sha256": "ab" * 32, "label_fit_steps": None}
    recon = {"people": 1, "failures": 0, "methods": {}}
    first = write_report(tmp_path / "a", scores, recon, []).read_text()
    back = read_clothnet_results(tmp_path / "a" / "results.json", "ab" * 32)
    assert back == {k: v for k, v in scores.items() if k in CLOTHNET_KEYS}
    assert "| BCC upper / lower / non-cloth, per photo | 0.910 / 0.830 / 0.900 |" in first
    # a report from the read-back scores has the same ClothNet section, and says whence
    second = write_report(tmp_path / "b", back, recon, [],
                          clothnet_source="a/results.json").read_text()
    part = "## ClothNet: existence, gender, body-cloth correspondence"
    a = first[first.index(part):first.index("## Ablations")]
    b = second[second.index(part):second.index("## Ablations")]
    assert b.startswith(a)
    assert b[len(a):] == ("These scores are read from `a/results.json` (`--clothnet-results`), "
                          "an earlier evaluation; this run did not evaluate ClothNet again (the "
                          "weights' sha256 abababababab..., checked).\n\n")
    assert "read from" not in first
    # the output of eval clothnet (progress lines, then its JSON) and of eval report
    evaluated = tmp_path / "eval.txt"
    evaluated.write_text("synthetic test: 10 people\n  BCC 0.870\n" + json.dumps(scores) + "\n")
    assert read_clothnet_results(evaluated) == back
    reported = tmp_path / "report.log"
    reported.write_text("report in x\n" + json.dumps({"clothnet": scores, "reconstruct": {}}))
    assert read_clothnet_results(reported, "ab" * 32) == back
    # scores that name no weights are taken, and the report says they were not checked
    old = {k: v for k, v in scores.items() if k != "weights_sha256"}
    evaluated.write_text(json.dumps(old))
    assert "weights_sha256" not in read_clothnet_results(evaluated, "cd" * 32)
    text = write_report(tmp_path / "c", old, recon, [], clothnet_source="eval.txt").read_text()
    assert "(it does not record which weights it scored: not checked)." in text
    for body, needle in (("{not json", "expected the output of clothwild eval clothnet"),
                         ("", "expected the output of clothwild eval clothnet"),
                         ("[1, 2]", "expected the output of clothwild eval clothnet"),
                         (json.dumps({"bcc": 0.8}), "numeric existence_acc"),
                         (json.dumps({"bcc": True, "existence_acc": 0.9}), "numeric bcc"),
                         (json.dumps({"clothnet_eval": {"bcc": None, "existence_acc": 0.9}}),
                          "numeric bcc"),
                         # each field of its kind (read unchecked before)
                         (json.dumps({**scores, "bcc_per_category": "high"}),
                          "bcc_per_category: expected an object of finite numbers, got 'high'"),
                         (json.dumps({**scores, "gender_acc": "0.9"}),
                          "gender_acc: expected a finite number, got '0.9'"),
                         (json.dumps({**scores, "bcc": float("nan")}),
                          "bcc: expected a finite number, got nan"),
                         (json.dumps({**scores, "people": 2.5}),
                          "people: expected an integer >= 0, got 2.5")):
        evaluated.write_text(body)
        with pytest.raises(ValueError, match=re.escape(needle)) as e:
            read_clothnet_results(evaluated)
        assert "eval.txt" in str(e.value)
    with pytest.raises(ValueError, match="other weights") as e:
        read_clothnet_results(tmp_path / "a" / "results.json", "cd" * 32)
    assert "results.json" in str(e.value) and "cd" * 32 in str(e.value)
    with pytest.raises(ValueError, match="nope.json"):
        read_clothnet_results(tmp_path / "nope.json")


def test_garment_fidelity_read_back_from_the_same_run(tmp_path):
    """The fidelity table comes from the run the ClothNet scores come from: eval clothnet
    --garment-fidelity's output (beside the scores), a report's results.json or output
    (beside them); a run without one gives None; other weights and a broken table are
    refused; the report says whence."""
    import json

    import pytest

    from clothwild.eval.report import read_garment_fidelity, write_report

    fidelity = {"people": 5, "resolution": 64, "garments": {"skirts": {
        "people": 2, "clothnet_mm": 55.0, "mean_garment_mm": 70.0, "difference_mm": -15.0,
        "stderr": 4.0, "closer_share": 0.5, "code_spread": 0.4, "code_correlation": 0.7}}}
    scores = {"existence_acc": 0.91, "bcc": 0.8, "weights_sha256": "ab" * 32}
    evaluated = tmp_path / "eval.txt"
    evaluated.write_text("progress\n" + json.dumps(dict(scores, garment_fidelity=fidelity)))
    assert read_garment_fidelity(evaluated, "ab" * 32) == fidelity
    recon = {"people": 1, "failures": 0, "methods": {}}
    write_report(tmp_path / "a", scores, recon, [], fidelity=fidelity)
    assert read_garment_fidelity(tmp_path / "a" / "results.json", "ab" * 32) == fidelity
    reported = tmp_path / "report.log"
    reported.write_text(json.dumps({"clothnet": scores, "garment_fidelity": fidelity}))
    assert read_garment_fidelity(reported) == fidelity
    evaluated.write_text(json.dumps(scores))
    assert read_garment_fidelity(evaluated) is None
    with pytest.raises(ValueError, match="other weights"):
        read_garment_fidelity(reported, "cd" * 32)
    evaluated.write_text(json.dumps(dict(scores, garment_fidelity={"people": 5})))
    with pytest.raises(ValueError, match="eval.txt.*people, resolution and garments"):
        read_garment_fidelity(evaluated)
    text = write_report(tmp_path / "b", scores, recon, [], fidelity=fidelity,
                        fidelity_source="eval.txt").read_text()
    assert "| skirts | 2 | 55.0 | 70.0 | -15.0 +- 4.0 | 50% | 0.40 | 0.70 |" in text
    assert ("These numbers are read from `eval.txt` (`--clothnet-results`), the run that "
            "measured the ClothNet scores; this run did not decode them again.") in text


def test_eval_report_says_where_reused_ablation_scores_come_from():
    from clothwild.eval.report import ablation_commands, ablation_notes

    abl = {"densepose": {"bcc": 0.8, "people": 400, "distinct_people": 400,
                         "weights": "runs/dp/clothnet.pt", "trained": "900 steps"},
           "mean_garments": {"bcc": 0.7, "people": 400, "distinct_people": 400}}
    # scores that do not record their existence threshold are of before 2026-12-24: 0.5,
    # which the commands that reproduce them must give
    fresh = ablation_notes(abl, None)
    assert fresh == ("Each variant was evaluated on the first 400 test people, one sample "
                     "of each, its garments present above an existence score of 0.5; "
                     "trained as:\n\n- densepose (`runs/dp/clothnet.pt`): 900 steps")
    reused = ablation_notes(abl, "old/results.json")
    assert reused.startswith("The variants' scores are read from `old/results.json`")
    assert reused.endswith(fresh)
    assert ablation_commands("d:test", abl, None) == [
        "clothwild eval clothnet --data d:test --limit 400 --one-per-person "
        "--weights runs/dp/clothnet.pt --existence-threshold 0.5"]
    again = ablation_commands("d:test", abl, "old/results.json")
    assert again[0].startswith("# the ablation variants' scores: read from old/results.json")
    assert again[1:] == ablation_commands("d:test", abl, None)
    assert ablation_notes({"mean_garments": abl["mean_garments"]}, None) == ""
    # scores at the default (the release's 0.25) need no option
    now = {v: dict(a, existence_threshold=0.25) for v, a in abl.items()}
    assert ablation_commands("d:test", now, None) == [
        "clothwild eval clothnet --data d:test --limit 400 --one-per-person "
        "--weights runs/dp/clothnet.pt"]
    assert "above an existence score of 0.25;" in ablation_notes(now, None)


def test_control_reading_names_the_variants_the_mean_garments_match():
    from clothwild.eval.report import _control_reading

    abl = {"densepose": {"bcc": 0.748, "bcc_stderr": 0.016},
           "without_regulariser": {"bcc": 0.797, "bcc_stderr": 0.011},
           "mean_garments": {"bcc": 0.747, "bcc_stderr": 0.016}}
    text = " ".join(_control_reading(abl))
    assert "equals densepose:" in text and "It differs from without_regulariser." in text
    # paired on the same people, a difference of 0.005 can be resolved
    abl["densepose"].update(bcc=0.752, bcc_paired_stderr={"mean_garments": 0.002})
    text = " ".join(_control_reading(abl))
    assert "It differs from densepose, without_regulariser." in text
    assert _control_reading({"densepose": {"bcc": 0.7}}) == []


def test_regulariser_reading_says_why_the_claim_fails_from_the_code_rms(tmp_path):
    from clothwild.eval.report import regulariser_reading, write_report

    moved = {"densepose": {"bcc": 0.808, "code_rms": 0.42},
             "without_regulariser": {"bcc": 0.815, "code_rms": 4.49}}
    text = " ".join(regulariser_reading(moved, holds=False))
    assert "codes grow to RMS 4.49, 10.7x densepose's 0.42" in text
    assert "yet BCC does not fall" in text
    assert regulariser_reading(moved, holds=True) == []  # nothing to explain
    stayed = {"densepose": {"bcc": 0.808, "code_rms": 0.42},
              "without_regulariser": {"bcc": 0.815, "code_rms": 0.5}}
    text = " ".join(regulariser_reading(stayed, holds=False))
    assert "codes stay near the others' (RMS 0.50 against densepose's 0.42)" in text
    assert regulariser_reading({"without_regulariser": {"code_rms": 4.0}}, False) == []
    # the report carries it under the claims, where the claim fails
    scores = {"existence_acc": 0.91, "gender_acc": 0.96, "bcc": 0.87, "people": 10}
    recon = {"people": 1, "failures": 0, "methods": {}, "bodynet": {"people": 0}}
    report = write_report(tmp_path, scores, recon, [], ablations=moved).read_text()
    assert "- without the regulariser clearly worst (by >= 0.02): **does not hold**" in report
    assert "Why the regulariser's claim does not hold here" in report
    moved["without_regulariser"]["bcc"] = 0.70
    report = write_report(tmp_path / "b", scores, recon, [], ablations=moved).read_text()
    assert "**holds**" in report and "Why the regulariser's claim" not in report


def test_report_results_json_is_strict_json(tmp_path):
    """A figure without a value (NaN: a mean over no photo) is null in results.json, which
    strict readers (browsers' JSON.parse, jq) take; Python's NaN they refuse."""
    import json

    from clothwild.eval.report import write_report

    scores = {"existence_acc": 0.91, "gender_acc": 0.96, "bcc": 0.87, "people": 10}
    recon = {"people": 4, "failures": 0, "methods": {
        "clothwild": {"cd_mm": 30.0, "surface_cd_mm": float("nan"), "s_per_image": 4.0,
                      "people": 4, "bcc": float("inf")}}}
    write_report(tmp_path, scores, recon, [])
    text = (tmp_path / "results.json").read_text()
    assert "NaN" not in text and "Infinity" not in text
    saved = json.loads(text, parse_constant=lambda c: pytest.fail(f"{c} in results.json"))
    assert saved["clothwild"]["cd_mm"] == 30.0 and saved["clothwild"]["surface_cd_mm"] is None


def test_eval_lines_are_strict_json():
    import json

    from clothwild import cli

    line = cli._strict_json({"se": float("nan"), "n": [1.0, float("inf")]})
    assert json.loads(line) == {"se": None, "n": [1.0, None]}


def _variants_in_3d_output(path, weights="runs/wr/clothnet.pt", baseline="runs/dp/clothnet.pt"):
    """An ``eval clothnet --weights W --baseline B --garment-fidelity`` output: progress,
    then the JSON line (the variant farther from the true pants, level on the coat)."""
    import json

    def garment(mine, base, diff, se):
        return {"people": 9, "clothnet_mm": mine, "mean_garment_mm": 20.0,
                "difference_mm": mine - 20.0, "stderr": 0.4, "closer_share": 0.5,
                "code_spread": 1.4, "code_correlation": 0.3,
                "baseline": {"people": 9, "clothnet_mm": mine, "baseline_mm": base,
                             "difference_mm": diff, "stderr": se, "closer_share": 0.2,
                             "baseline_code_spread": 0.5, "baseline_code_correlation": 0.6}}

    doc = {"bcc": 0.8, "existence_acc": 0.9, "existence_threshold": 0.5, "weights": weights,
           "baseline": {"bcc": 0.79, "weights": baseline},
           "garment_fidelity": {"people": 12, "resolution": 64, "garments": {
               "pants": garment(14.0, 8.0, 6.0, 0.8), "coat": garment(26.0, 25.5, 0.5, 0.9)}}}
    path.write_text("eval clothnet: 12 people\n" + json.dumps(doc) + "\n")
    return path


def test_two_variants_compared_in_3d_under_the_ablation_claims(tmp_path):
    """``eval report --ablation-fidelity``: an eval clothnet comparison of two variants'
    garments (matched to the variants by their weights) becomes a table under the
    claims, and the regulariser's reading says what it found instead of that BCC cannot
    see it; results.json keeps it where a later report's ablation reading ignores it."""
    import json
    import re

    import pytest

    from clothwild.eval.report import (
        read_ablation_fidelity,
        read_ablation_results,
        write_report,
    )

    scores = {"existence_acc": 0.91, "gender_acc": 0.96, "bcc": 0.87, "people": 10}
    recon = {"people": 1, "failures": 0, "methods": {}}
    ablations = {"densepose": {"bcc": 0.80, "bcc_stderr": 0.005, "code_rms": 0.4,
                               "weights": "runs/dp/clothnet.pt"},
                 "without_regulariser": {"bcc": 0.81, "bcc_stderr": 0.005, "code_rms": 4.5,
                                         "weights": "runs/./wr/clothnet.pt",
                                         "bcc_paired_stderr": {"densepose": 0.004}}}
    out = _variants_in_3d_output(tmp_path / "wr_vs_dp.txt")
    fid = read_ablation_fidelity(out, ablations)
    assert (fid["variant"], fid["baseline_variant"]) == ("without_regulariser", "densepose")
    assert fid["garments"]["pants"]["difference_mm"] == 6.0
    assert fid["garments"]["pants"]["code_spread"] == 1.4
    text = write_report(tmp_path / "r", scores, recon, [], ablations=ablations,
                        ablation_fidelity=[fid]).read_text()
    assert ("| pants | 9 | 14.0 | 8.0 | +6.0 +- 0.8 | 20% | 1.40 / 0.30 | 0.50 / 0.60 |"
            in text)
    assert ("its garments are farther from the true garments than densepose's beyond twice "
            "the error: pants +6.0 +- 0.8 mm; level with densepose's within the noise: coat +0.5 "
            "+- 0.9 mm." in text)
    assert "So the regulariser matters here too" not in text  # the coat is level
    assert "not of this variant" not in text
    assert f"Read from `{out}` (`--ablation-fidelity`)." in text
    doc = json.loads((tmp_path / "r" / "results.json").read_text())
    assert [f["variant"] for f in doc["variants_in_3d"]] == ["without_regulariser"]
    assert set(read_ablation_results(tmp_path / "r" / "results.json")) == set(ablations)
    # the same comparison made the other way round reads the same
    back = read_ablation_fidelity(_variants_in_3d_output(
        tmp_path / "dp_vs_wr.txt", "runs/dp/clothnet.pt", "runs/wr/clothnet.pt"), ablations)
    for g in back["garments"].values():
        g["difference_mm"] = -g["difference_mm"]
    again = write_report(tmp_path / "r2", scores, recon, [], ablations=ablations,
                         ablation_fidelity=[back]).read_text()
    assert ("its garments are farther from the true garments than densepose's beyond twice "
            "the error: pants +6.0 +- 0.8 mm; level with densepose's within the noise: coat "
            "+0.5 +- 0.9 mm." in again)
    # and under the table, the same seen from the variant the file was run on
    assert ("In 3D, densepose's garments are closer to them than without_regulariser's "
            "beyond twice the error: pants -6.0 +- 0.8 mm; level with "
            "without_regulariser's within the noise: coat -0.5 +- 0.9 mm." in again)
    # and where densepose's garments are the farther, those without the regulariser closer
    back["garments"]["pants"]["difference_mm"] = 6.0
    closer = write_report(tmp_path / "r4", scores, recon, [], ablations=ablations,
                          ablation_fidelity=[back]).read_text()
    assert ("its garments are closer to them than densepose's beyond twice the error: pants "
            "-6.0 +- 0.8 mm" in closer)
    # every garment farther beyond its error: the reading says what follows
    back["garments"]["pants"]["difference_mm"] = -6.0
    back["garments"]["coat"]["difference_mm"] = -2.5
    worse = write_report(tmp_path / "r5", scores, recon, [], ablations=ablations,
                         ablation_fidelity=[back]).read_text()
    assert ("pants +6.0 +- 0.8 mm, coat +2.5 +- 0.9 mm. So the regulariser matters here too, "
            "for the garments' shape in 3D, which BCC does not score." in worse)
    # several comparisons: a table each, the regulariser read off the first that has it
    both = write_report(tmp_path / "r6", scores, recon, [], ablations=ablations,
                        ablation_fidelity=[fid, back]).read_text()
    assert both.count("(`--ablation-fidelity`).") == 2
    assert both.count("| pants | 9 | 14.0 | 8.0 |") == 2
    from clothwild.eval.runs import ReportConfig

    with pytest.raises(ValueError, match="tuple of files"):
        ReportConfig(data="d", ablation_fidelity="wr_vs_dp.txt")
    # without it, the reading says nothing here measured the 3D question
    plain = write_report(tmp_path / "r3", scores, recon, [], ablations=ablations).read_text()
    assert "not of this variant" in plain
    for bad, needle in (
            (_variants_in_3d_output(tmp_path / "x.txt", "runs/other.pt"),
             "its --weights weights runs/other.pt are none of the ablation variants'"),
            (_variants_in_3d_output(tmp_path / "y.txt", "runs/dp/clothnet.pt"),
             "compares densepose with itself")):
        with pytest.raises(ValueError, match=re.escape(needle)) as e:
            read_ablation_fidelity(bad, ablations)
        assert bad.name in str(e.value)
    plain_eval = tmp_path / "plain.txt"
    plain_eval.write_text(json.dumps({"bcc": 0.8, "existence_acc": 0.9,
                                      "weights": "runs/dp/clothnet.pt"}))
    with pytest.raises(ValueError, match="--baseline B --garment-fidelity"):
        read_ablation_fidelity(plain_eval, ablations)
