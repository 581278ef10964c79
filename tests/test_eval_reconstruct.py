"""The reconstruction evaluation end to end on a tiny synthetic test split."""

from __future__ import annotations

import json
import shutil

import mediapipe  # noqa: F401  (a dependency: a broken install fails here, not skips)
import numpy as np
import pytest
import torch


def test_evaluate_reconstruction_scores_every_method_and_the_body_fit(photo_synth):
    from clothwild.eval.fits import FitsConfig
    from clothwild.eval.reconstruct import METHODS, evaluate_reconstruction
    from clothwild.photo import Pipeline
    from clothwild.recon.pipeline import ReconConfig

    pipe = Pipeline(recon=ReconConfig(resolution=32))
    try:
        result = evaluate_reconstruction(photo_synth, "test", pipeline=pipe,
                                         fits=FitsConfig(iterations=3))
    finally:
        pipe.close()
    json.dumps(result)
    assert result["people"] == 3
    done = result["people"] - result["failures"]
    assert done >= 2  # mediapipe finds these people from their true boxes
    for m in METHODS:
        r = result["methods"][m]
        assert r["people"] >= 1 and 0 < r["cd_mm"] < 500 and r["s_per_image"] > 0, m
        assert r["surface_cd_mm"] <= r["cd_mm"] + 1e-9  # surface distances are no longer
        # finding the codes is part of the whole, and only the two regressors/fitters do it
        if m in ("clothwild", "smplicit_fits"):
            assert 0 < r["code_s_per_image"] < r["s_per_image"], m
        else:
            assert r["code_s_per_image"] is None, m
        # without pre-processing (the paper's protocol): the codes and the meshes, which
        # body only has none of; more than the codes, less than the whole
        if m == "body_only":
            assert r["model_s_per_image"] is None and r["model_s_people"] == 0
        else:
            assert r["model_s_people"] == r["people"], m
            assert r["model_s_per_image"] < r["s_per_image"], m
            assert r["model_s_per_image"] > (r["code_s_per_image"] or 0), m
        # every person's DensePose points scored with the method's garment codes
        assert r["bcc_people"] == done and 0 <= r["bcc"] <= 1, m
    # no garments: every non-cloth point right, every clothed one wrong
    acc = result["methods"]["body_only"]["bcc_per_category"]
    assert acc["upper"] == 0 and acc["non_cloth"] == 1
    assert acc["lower"] in (0, None)
    # paired errors of ClothWild against each other method, on the same people
    for key in ("bcc_paired_stderr", "cd_paired_stderr"):
        paired = result["methods"]["clothwild"][key]
        assert set(paired) == set(METHODS) - {"clothwild"}, key
        assert all(v is not None and v > 0 for v in paired.values()), (key, paired)
    body = result["bodynet"]
    assert body["people"] == done
    # a fitted body lands on its person: a few pixels in 256x192, a few centimetres in 3D
    assert 0 < body["keypoint_px"] < 25 and 5 < body["pa_mpjpe_mm"] < 150
    assert 5 < body["pa_mpjpe_mean_mm"] < 150 and 0 <= body["share_over_100mm"] <= 1
    # the same means by body fit and by garment worn: the two fit groups hold every photo
    groups = {e["group"]: e for e in result["breakdown"]}
    fit = [e for g, e in groups.items() if g.startswith("body fit")]
    assert sum(e["people"] for e in fit) == done
    worn = [e for g, e in groups.items() if g.startswith("wearing ")]
    assert worn and all(1 <= e["people"] <= done for e in worn)
    if len(fit) == 1:  # one group holding every photo: the overall means
        for m in METHODS:
            assert fit[0]["cd_mm"][m] == pytest.approx(result["methods"][m]["cd_mm"]), m


def test_the_pipelines_canonical_meshes_are_what_decoding_its_codes_again_gives(photo_synth):
    """BCC of ``clothwild`` scores the photo result's own canonical meshes
    (``PhotoReconstruction.canonical``): the same vertices, so the same counts, as
    decoding its codes again around the fitted body's canonical poses."""
    from clothwild.cloth.config import garment_config
    from clothwild.eval.clothnet import canonical_bcc_counts, decoded_bcc_counts
    from clothwild.photo import Pipeline, PipelineConfig
    from clothwild.recon.pipeline import ReconConfig, decode_garment

    pipe = Pipeline(PipelineConfig(existence_threshold=0.0), recon=ReconConfig(resolution=32))
    try:
        r = pipe.reconstruct(sorted((photo_synth / "images" / "test").glob("*"))[0])
        codes = {g: (torch.tensor(v["z_cut"]), torch.tensor(v["z_style"]))
                 for g, v in r.params["garments"].items()}
        assert set(r.canonical) == set(codes) and len(codes) >= 2
        model = pipe.body_model
        for g, (z_cut, z_style) in codes.items():
            can = model.canonical(r.fit.shape, garment_config(g).canonical_pose)
            (verts, _), _, _ = decode_garment(pipe.cloth_assets, g, can, z_cut, z_style,
                                              pipe.config.recon)
            assert np.array_equal(r.canonical[g], verts), g
        rng = np.random.default_rng(0)
        vertex = rng.integers(0, model.num_verts, 400)
        label = rng.integers(0, 5, 400)
        again = decoded_bcc_counts(model, r.fit.shape, codes, pipe.cloth_assets, vertex,
                                   label, pipe.config.recon)
        own = canonical_bcc_counts(model, r.fit.shape, r.canonical, vertex, label)
        assert own.to_doc() == again.to_doc() and own.bcc() is not None
    finally:
        pipe.close()


def test_one_photo_per_person(photo_synth, tmp_path):
    """Photos of a person already evaluated are skipped, and ``limit`` counts people."""
    from clothwild.eval.reconstruct import evaluate_reconstruction
    from clothwild.photo import Pipeline
    from clothwild.recon.pipeline import ReconConfig

    root = tmp_path / "synth"
    shutil.copytree(photo_synth, root)
    gt = root / "gt" / "test"
    first = json.loads((gt / "00000000.json").read_text())["people"][0]["person_key"]
    doc = json.loads((gt / "00000001.json").read_text())
    doc["people"][0]["person_key"] = first  # photo 1 now shows photo 0's person
    (gt / "00000001.json").write_text(json.dumps(doc))
    pipe = Pipeline(recon=ReconConfig(resolution=32))
    try:
        one = evaluate_reconstruction(root, "test", limit=2, pipeline=pipe,
                                      methods=("body_only",))
        every = evaluate_reconstruction(root, "test", limit=2, pipeline=pipe,
                                        methods=("body_only",), one_per_person=False)
    finally:
        pipe.close()
    assert one["people"] == 2 and one["photos_skipped"] == 1  # photos 0 and 2
    assert every["people"] == 2 and every["photos_skipped"] == 0  # photos 0 and 1
    assert one["bodynet"]["people"] + one["failures"] == 2
    # every photo: photos 0 and 1 are one person, so its bootstrap has a single unit
    assert every["failures"] == 0 and one["failures"] == 0
    assert every["methods"]["body_only"]["bcc_people"] == 2
    assert every["methods"]["body_only"]["bcc_stderr"] is None
    assert one["methods"]["body_only"]["bcc_stderr"] == pytest.approx(0.0, abs=1e-12)


def test_the_true_garments_diagnostic_decodes_clothnets_codes_for_the_parsings_garments(
        photo_synth, tmp_path, monkeypatch):
    """``clothwild_true_garments`` is ``clothwild`` with the parsing's garments: when the
    parsing "shows" every garment and the pipeline keeps every garment (threshold 0), the
    two give the same meshes, so the same CD and BCC photo for photo."""
    import clothwild.eval.fits as fits
    from clothwild.eval.reconstruct import evaluate_reconstruction
    from clothwild.names import GARMENTS
    from clothwild.photo import Pipeline, PipelineConfig
    from clothwild.recon.pipeline import ReconConfig

    methods = ("clothwild", "clothwild_true_garments")
    pipe = Pipeline(PipelineConfig(existence_threshold=0.0), recon=ReconConfig(resolution=32))
    real = fits.garments_in_parsing
    try:
        # every result carries ClothNet's codes for every garment, the kept ones as params
        r = pipe.reconstruct(sorted((photo_synth / "images" / "test").glob("*"))[0])
        assert set(r.codes) == set(GARMENTS)
        for g, v in r.params["garments"].items():
            assert v["z_cut"] == r.codes[g][0].tolist() and v["z_style"] == \
                r.codes[g][1].tolist()
        monkeypatch.setattr(fits, "garments_in_parsing",
                            lambda parsing, **kw: {g: None for g in GARMENTS})
        every = tmp_path / "every.json"
        result = evaluate_reconstruction(photo_synth, "test", pipeline=pipe, methods=methods,
                                         records=every)
        monkeypatch.setattr(fits, "garments_in_parsing", real)
        with pytest.raises(ValueError, match="unknown"):
            evaluate_reconstruction(photo_synth, "test", pipeline=pipe,
                                    methods=("clothwild", "oracle"))
    finally:
        pipe.close()
    photos = json.loads(every.read_text())["photos"]
    scored = [p for p in photos if p["result"]]
    assert len(scored) >= 2
    for p in scored:
        a, b = p["methods"]["clothwild"], p["methods"]["clothwild_true_garments"]
        assert a["cd_mm"] == b["cd_mm"] and a["bcc"] == b["bcc"]
    cw = result["methods"]["clothwild"]
    assert cw["cd_paired_difference_mm"]["clothwild_true_garments"] == 0.0
    assert result["methods"]["clothwild_true_garments"]["cd_mm"] == cw["cd_mm"]


def test_records_resume_and_extend_a_run(photo_synth, tmp_path, monkeypatch):
    """A records file keeps every photo's scores: a later run reuses them and evaluates only
    the photos past them, wherever the data folder lies; other settings, other ClothNet
    weights or a broken file are refused."""
    from clothwild.eval import reconstruct as rc
    from clothwild.photo import Pipeline
    from clothwild.recon.pipeline import ReconConfig

    records = tmp_path / "records.json"
    calls: list[int] = []
    score = rc._score_photo

    def counted(root, split, path, *args):
        calls.append(int(path.stem))
        return score(root, split, path, *args)

    monkeypatch.setattr(rc, "_score_photo", counted)
    pipe = Pipeline(recon=ReconConfig(resolution=32))
    try:
        first = rc.evaluate_reconstruction(photo_synth, "test", limit=2, pipeline=pipe,
                                           methods=("body_only",), records=records)
        assert calls == [0, 1]
        doc = json.loads(records.read_text())
        assert doc["format"] == rc.RECORDS_FORMAT and [r["index"] for r in doc["photos"]] == [0, 1]
        # the same run again: nothing evaluated, the same result
        again = rc.evaluate_reconstruction(photo_synth, "test", limit=2, pipeline=pipe,
                                           methods=("body_only",), records=records)
        assert calls == [0, 1] and again == first
        # a larger limit evaluates only the new photo
        more = rc.evaluate_reconstruction(photo_synth, "test", limit=3, pipeline=pipe,
                                          methods=("body_only",), records=records)
        assert calls == [0, 1, 2] and more["people"] == 3
        worn = {i: rc.worn_garments(rc._gt_doc(photo_synth, "test", i)) for i in range(3)}
        assert more == rc.summarise_records(json.loads(records.read_text())["photos"],
                                            ("body_only",), worn=worn)
        # seconds from a timing run of the same settings (here its first two photos, at
        # 9 s each): its medians replace this run's, and the result says where they are from
        timing_doc = json.loads(records.read_text())
        timing_doc["photos"] = timing_doc["photos"][:2]
        for r in timing_doc["photos"]:
            for e in r["methods"].values():
                e["seconds"] = 9.0
        timing = tmp_path / "timing.json"
        timing.write_text(json.dumps(timing_doc))
        timed = rc.evaluate_reconstruction(photo_synth, "test", limit=3, pipeline=pipe,
                                           methods=("body_only",), records=records,
                                           seconds=timing)
        assert calls == [0, 1, 2]
        got = timed.pop("seconds_source")
        assert got["records"] == str(timing) and got["methods"] == ["body_only"]
        assert got["photos"] == 2 and got["people"] == sum(
            r["result"] for r in timing_doc["photos"])
        assert got["people"] > 0
        assert timed["methods"]["body_only"]["s_per_image"] == 9.0
        timed["methods"]["body_only"].update(
            {k: more["methods"]["body_only"][k] for k in ("s_per_image", "code_s_per_image",
                                                          "model_s_per_image",
                                                          "model_s_people")})
        assert timed == more  # nothing else changes
        # the same data elsewhere (a moved checkout): the records are reused
        moved = tmp_path / "moved"
        shutil.copytree(photo_synth, moved)
        assert rc.evaluate_reconstruction(moved, "test", limit=3, pipeline=pipe,
                                          methods=("body_only",), records=records) == more
        assert calls == [0, 1, 2]
        # records of an older clothwild, without the except-codes hash: still resumed
        doc = json.loads(records.read_text())
        del doc["config"]["clothnet_sha256_except_codes"]
        older = tmp_path / "older.json"
        older.write_text(json.dumps(doc))
        assert rc.evaluate_reconstruction(photo_synth, "test", limit=3, pipeline=pipe,
                                          methods=("body_only",), records=older) == more
        assert calls == [0, 1, 2]
        # other ClothNet weights under the same settings (a new stage shipped): refused
        shipped = tmp_path / "other_stage"
        shipped.mkdir()
        _write_variant(shipped / "clothnet.pt", codes=0.5)
        with monkeypatch.context() as m:
            m.setattr("clothwild.net.shipped.SHIPPED_CLOTHNET_DIR", shipped)
            with pytest.raises(ValueError, match=r"records.json.*\(clothnet_sha256: "
                                                 r"'[0-9a-f]{64}' here, '[0-9a-f]{64}' in "
                                                 r"the file\)"):
                rc.evaluate_reconstruction(photo_synth, "test", limit=3, pipeline=pipe,
                                           methods=("body_only",), records=records)
        # other settings: refused, naming the file and what differs
        with pytest.raises(ValueError, match="records.json.*methods"):
            rc.evaluate_reconstruction(photo_synth, "test", limit=3, pipeline=pipe,
                                       methods=("body_only", "mean_garments"), records=records)
        bad = tmp_path / "bad.json"
        bad.write_text("{not json")
        with pytest.raises(ValueError, match="bad.json"):
            rc.evaluate_reconstruction(photo_synth, "test", limit=1, pipeline=pipe,
                                       methods=("body_only",), records=bad)
        assert bad.read_text() == "{not json"  # left as it was
    finally:
        pipe.close()


def test_records_of_before_the_paper_timing_still_summarise():
    """Records written before ``model_seconds`` existed count for everything else; the
    paper-protocol seconds come from the records that hold them, and say how many."""
    from clothwild.eval.reconstruct import summarise_records

    def rec(i, cd, seconds, model=None):
        entry = {"cd_mm": cd, "surface_cd_mm": cd - 1, "seconds": seconds,
                 "code_seconds": 0.1, "bcc": None}
        if model is not None:
            entry["model_seconds"] = model
        return {"index": i, "person": f"p{i}", "result": True, "bcc_key": None,
                "kp_px": None, "kp_mm": None, "methods": {"clothwild": entry}}

    out = summarise_records([rec(0, 30.0, 2.0), rec(1, 40.0, 3.0, 1.25),
                             rec(2, 50.0, 4.0, 1.75)], ("clothwild",))
    r = out["methods"]["clothwild"]
    assert r["people"] == 3 and r["cd_mm"] == 40.0 and r["s_per_image"] == 3.0
    assert r["model_s_people"] == 2 and r["model_s_per_image"] == 1.5
    assert r["cd_median_mm"] == 40.0 and r["surface_cd_mm"] == 39.0


def test_the_summary_cd_is_the_mean_over_the_photos_with_the_median_beside_it():
    """The release prints ``np.mean`` of the per-photo CDs; one failed body fit moves the
    mean, not the median, and the paired errors of both differences are reported."""
    from clothwild.eval.reconstruct import summarise_records

    def rec(i, cds):
        return {"index": i, "person": f"p{i // 2}", "result": True, "bcc_key": None,
                "kp_px": None, "kp_mm": None,
                "methods": {m: {"cd_mm": cd, "surface_cd_mm": cd - 2.0, "seconds": 1.0,
                                "code_seconds": None, "bcc": None}
                            for m, cd in zip(("clothwild", "smplicit_fits"), cds, strict=True)}}

    # ten people, two photos each; the fits 1 mm worse on every photo but the last, a
    # failed body fit where the fits' garments come 50 mm closer
    cds = [(30.0 + i, 31.0 + i) for i in range(19)] + [(200.0, 150.0)]
    out = summarise_records([rec(i, c) for i, c in enumerate(cds)],
                            ("clothwild", "smplicit_fits"))
    cw, fits = out["methods"]["clothwild"], out["methods"]["smplicit_fits"]
    assert cw["cd_mm"] == pytest.approx(47.05) and fits["cd_mm"] == pytest.approx(45.5)
    assert cw["cd_median_mm"] == 39.5 and fits["cd_median_mm"] == 40.5
    assert cw["surface_cd_mm"] == pytest.approx(45.05) and cw["surface_cd_median_mm"] == 37.5
    # the mean's difference carries that one person, the median's does not
    assert cw["cd_paired_stderr"]["smplicit_fits"] > 1.0
    assert cw["cd_median_paired_stderr"]["smplicit_fits"] < 0.1


def test_cd_breakdown_groups_the_photos_by_body_fit_and_by_garment_worn():
    """Each group's means and clothwild's paired differences are those of its photos; a
    photo where a method has no CD is left out of every group."""
    from clothwild.eval.reconstruct import cd_breakdown
    from clothwild.eval.report import breakdown_lines

    def rec(i, kp_mm, cw, fits):
        return {"index": i, "person": f"p{i}", "result": True, "kp_mm": kp_mm,
                "methods": {"clothwild": {"cd_mm": cw}, "smplicit_fits": {"cd_mm": fits}}}

    records = [rec(0, 50.0, 30.0, 32.0), rec(1, 60.0, 40.0, 41.0), rec(2, 150.0, 90.0, 80.0),
               rec(3, 120.0, 100.0, 96.0), rec(4, 70.0, 20.0, None),
               {"index": 5, "person": "p5", "result": False, "kp_mm": None, "methods": {}}]
    worn = {0: ("uppercloth", "pants"), 1: ("uppercloth", "skirts"),
            2: ("coat", "skirts"), 3: ("uppercloth", "skirts"), 4: ("uppercloth",)}
    out = cd_breakdown(records, worn, ("clothwild", "smplicit_fits"))
    groups = {e["group"]: e for e in out}
    assert list(groups) == ["body fit PA-MPJPE < 100 mm", "body fit PA-MPJPE >= 100 mm",
                            "wearing uppercloth", "wearing coat", "wearing pants",
                            "wearing skirts"]  # no one wears shoes: no group
    good, poor = groups["body fit PA-MPJPE < 100 mm"], groups["body fit PA-MPJPE >= 100 mm"]
    assert good["people"] == 2 and good["cd_mm"] == {"clothwild": 35.0, "smplicit_fits": 36.5}
    assert good["difference_mm"]["smplicit_fits"] == -1.5
    assert poor["people"] == 2 and poor["difference_mm"]["smplicit_fits"] == 7.0
    assert groups["wearing skirts"]["people"] == 3
    assert groups["wearing skirts"]["cd_mm"]["clothwild"] == pytest.approx(230 / 3)
    assert groups["wearing uppercloth"]["people"] == 3  # photo 4 has no fits' CD
    # a paired bootstrap error: zero where every photo's difference is the same
    same = cd_breakdown([rec(i, 50.0, 30.0 + i, 31.0 + i) for i in range(5)], None,
                        ("clothwild", "smplicit_fits"))
    assert len(same) == 1 and same[0]["stderr"]["smplicit_fits"] == pytest.approx(0.0)
    # the report's table, and the groups beyond twice the error named
    lines = breakdown_lines(out)
    assert lines[0] == "| photos | people | clothwild | smplicit_fits | clothwild - smplicit_fits |"
    assert lines[2].startswith("| body fit PA-MPJPE < 100 mm | 2 | 35.0 | 36.5 | -1.5 +- ")
    assert breakdown_lines(same)[-1] == ("clothwild is ahead of the fits beyond twice the "
                                         "error on: body fit PA-MPJPE < 100 mm (-1.0 +- 0.0 "
                                         "mm).")
    mixed = [dict(e, difference_mm={"smplicit_fits": d}, stderr={"smplicit_fits": 0.5})
             for e, d in zip(out[:2], (-2.0, 3.0), strict=True)]
    assert breakdown_lines(mixed)[-1] == (
        "clothwild is ahead of the fits beyond twice the error on: body fit PA-MPJPE < 100 mm "
        "(-2.0 +- 0.5 mm). It is behind them on: body fit PA-MPJPE >= 100 mm (+3.0 +- 0.5 "
        "mm).")
    assert breakdown_lines([]) == []


def test_bcc_breakdown_pools_each_groups_counts_and_pairs_the_differences(tmp_path, capsys,
                                                                         monkeypatch):
    """BCC by group is the pooled accuracy of its photos' counts, category by category; a
    photo without DensePose points is in no group; the report's table and sentence, and
    the lines `eval reconstruct` prints."""
    from clothwild import cli
    from clothwild.eval.reconstruct import bcc_breakdown, summarise_records
    from clothwild.eval.report import bcc_breakdown_lines

    def counts(up, low, non):
        return {"correct": {"upper": up, "lower": low, "non_cloth": non},
                "total": {"upper": 10, "lower": 10, "non_cloth": 10}}

    def rec(i, kp_mm, cw, fits, key=True):
        return {"index": i, "person": f"p{i}", "result": True,
                "bcc_key": f"p{i}" if key else None, "kp_px": 3.0, "kp_mm": kp_mm,
                "methods": {m: {"cd_mm": 40.0, "surface_cd_mm": 40.0, "seconds": 1.0,
                                "code_seconds": None, "bcc": b}
                            for m, b in (("clothwild", cw), ("smplicit_fits", fits))}}

    # clothwild covers one more upper point than the fits on every person, and on the
    # skirt wearer two fewer lower points
    records = [rec(0, 50.0, counts(9, 8, 6), counts(8, 8, 6)),
               rec(1, 150.0, counts(7, 3, 9), counts(6, 5, 9)),
               rec(2, 60.0, counts(5, 10, 7), counts(4, 10, 7)),
               rec(3, 70.0, None, None, key=False)]
    worn = {0: ("pants",), 1: ("skirts",), 2: ("pants",), 3: ("skirts",)}
    methods = ("clothwild", "smplicit_fits")
    out = bcc_breakdown(records, worn, methods)
    groups = {e["group"]: e for e in out}
    assert list(groups) == ["all photos", "body fit PA-MPJPE < 100 mm",
                            "body fit PA-MPJPE >= 100 mm", "wearing pants", "wearing skirts"]
    everyone = groups["all photos"]
    assert everyone["people"] == 3
    assert everyone["bcc_per_category"]["clothwild"] == pytest.approx(
        {"upper": 0.7, "lower": 0.7, "non_cloth": 22 / 30})
    assert everyone["bcc"]["smplicit_fits"] == pytest.approx((0.6 + 23 / 30 + 22 / 30) / 3)
    assert everyone["difference"]["smplicit_fits"] == pytest.approx((0.1 - 2 / 30) / 3)
    pants = groups["wearing pants"]
    assert pants["people"] == 2 and pants["bcc_per_category"]["clothwild"]["lower"] == 0.9
    # the same gain on every person: the paired error is zero
    assert pants["difference"]["smplicit_fits"] == pytest.approx(0.1 / 3)
    assert pants["stderr"]["smplicit_fits"] == pytest.approx(0.0, abs=1e-12)
    skirts = groups["wearing skirts"]
    assert skirts["people"] == 1 and skirts["stderr"]["smplicit_fits"] is None
    assert skirts["difference"]["smplicit_fits"] == pytest.approx((0.1 - 0.2) / 3)
    assert summarise_records(records, methods, worn=worn)["bcc_breakdown"] == out
    assert bcc_breakdown(records[3:], worn, methods) == []

    lines = bcc_breakdown_lines(out)
    assert lines[0] == ("| photos | people | clothwild | smplicit_fits "
                        "| clothwild - smplicit_fits |")
    assert lines[2].startswith("| all photos | 3 | 0.711 (0.700 / 0.700 / 0.733) | "
                               "0.700 (0.600 / 0.767 / 0.733) | +0.011 +- ")
    assert lines[-1].startswith("clothwild is ahead of the fits beyond twice the error on: ")
    assert "wearing pants (+0.033 +- 0.000)" in lines[-1]
    assert lines[-1].endswith("By category, on all photos: upper +0.100, lower -0.067, "
                              "non-cloth +0.000.")
    assert bcc_breakdown_lines([]) == []

    result = summarise_records(records, methods, worn=worn)
    monkeypatch.setattr("clothwild.eval.runs.reconstruction_scores",
                        lambda *a, **k: ("test", result))
    assert cli.main(["eval", "reconstruct", "--data", str(tmp_path),
                     "--methods", "clothwild,smplicit_fits"]) == 0
    out = capsys.readouterr().out
    assert ("  BCC all photos (3 people): clothwild 0.711 (0.700/0.700/0.733), smplicit_fits "
            "0.700 (0.600/0.767/0.733); clothwild - smplicit_fits +0.011 +- ") in out
    assert "  BCC wearing skirts (1 person): clothwild 0.633 (0.700/0.300/0.900)" in out


def test_eval_reconstruct_prints_the_groups(tmp_path, capsys, monkeypatch):
    """The CLI prints each group's means and differences, and the JSON line holds them."""
    from clothwild import cli
    from clothwild.eval.reconstruct import summarise_records

    def rec(i, kp_mm, cw, fits):
        return {"index": i, "person": f"p{i}", "result": True, "bcc_key": None,
                "kp_px": 3.0, "kp_mm": kp_mm,
                "methods": {m: {"cd_mm": cd, "surface_cd_mm": cd, "seconds": 1.0,
                                "code_seconds": None, "bcc": None}
                            for m, cd in (("clothwild", cw), ("smplicit_fits", fits))}}

    methods = ("clothwild", "smplicit_fits")
    result = summarise_records([rec(0, 50.0, 30.0, 32.0), rec(1, 150.0, 90.0, 80.0)], methods,
                               worn={0: ("pants",), 1: ("skirts",)})
    monkeypatch.setattr("clothwild.eval.runs.reconstruction_scores",
                        lambda *a, **k: ("test", result))
    assert cli.main(["eval", "reconstruct", "--data", str(tmp_path),
                     "--methods", "clothwild,smplicit_fits"]) == 0
    out = capsys.readouterr().out
    assert ("  body fit PA-MPJPE < 100 mm (1 photo): clothwild 30.0, smplicit_fits 32.0 mm; "
            "clothwild - smplicit_fits -2.0") in out
    assert "  wearing skirts (1 photo): clothwild 90.0, smplicit_fits 80.0 mm" in out
    doc = json.loads(out.strip().splitlines()[-1])
    assert [e["group"] for e in doc["breakdown"]] == [
        "body fit PA-MPJPE < 100 mm", "body fit PA-MPJPE >= 100 mm", "wearing pants",
        "wearing skirts"]


def _write_variant(path, codes: float = 0.0, gender: float = 0.0) -> None:
    """The shipped weights with every code head's bias moved by ``codes`` and the gender
    head's by ``gender``."""
    import torch

    from clothwild.net.shipped import SHIPPED_CLOTHNET_DIR, is_code_head_key

    doc = torch.load(SHIPPED_CLOTHNET_DIR / "clothnet.pt", weights_only=True)
    model = dict(doc["model"])
    for k, v in model.items():
        if k.endswith(".bias") and is_code_head_key(k):
            model[k] = v + codes
        elif k.endswith(".bias") and "gender_cls_layer" in k:
            model[k] = v + gender
    torch.save(dict(doc, model=model), path)


def test_the_except_codes_hash_ignores_the_code_heads_only(tmp_path):
    from clothwild.net.shipped import clothnet_sha256, clothnet_sha256_except_codes

    shipped = clothnet_sha256_except_codes()
    _write_variant(tmp_path / "codes.pt", codes=0.5)
    _write_variant(tmp_path / "gender.pt", gender=0.5)
    assert clothnet_sha256(tmp_path / "codes.pt") != clothnet_sha256()
    assert clothnet_sha256_except_codes(tmp_path / "codes.pt") == shipped
    assert clothnet_sha256_except_codes(tmp_path / "gender.pt") != shipped


def test_a_code_head_variant_takes_the_baselines_of_an_earlier_run(photo_synth, tmp_path,
                                                                   monkeypatch):
    """``baselines``: the code-free methods come from the earlier records, only clothwild
    runs; the result is the earlier run's for them and clothwild's own for the variant;
    runs that differ elsewhere, a different body fit and records without the except-codes
    hash are refused."""
    from clothwild.eval import reconstruct as rc
    from clothwild.eval.fits import FitsConfig
    from clothwild.photo import Pipeline
    from clothwild.recon.pipeline import ReconConfig

    methods = ("clothwild", "mean_garments", "body_only", "smplicit_fits")
    fits = FitsConfig(iterations=2)
    earlier, later = tmp_path / "earlier.json", tmp_path / "later.json"
    variant, gender = tmp_path / "variant.pt", tmp_path / "gender.pt"
    _write_variant(variant, codes=0.5)
    _write_variant(gender, gender=0.5)
    ran: list[tuple[str, ...]] = []
    score = rc._score_photo

    def counted(root, split, path, doc, pipe, charts, methods, *args):
        ran.append(methods)
        return score(root, split, path, doc, pipe, charts, methods, *args)

    monkeypatch.setattr(rc, "_score_photo", counted)
    pipe = Pipeline(recon=ReconConfig(resolution=32))
    try:
        rc.evaluate_reconstruction(photo_synth, "test", limit=2, pipeline=pipe,
                                   methods=methods, fits=fits, records=earlier)
    finally:
        pipe.close()
    assert ran == [methods, methods]
    ran.clear()
    pipe = Pipeline(clothnet=str(variant), recon=ReconConfig(resolution=32))
    try:
        result = rc.evaluate_reconstruction(photo_synth, "test", limit=3, pipeline=pipe,
                                            methods=methods, fits=fits, records=later,
                                            baselines=earlier)
        # photos 0 and 1 from the earlier run; photo 2, which it lacks, in full
        assert ran == [("clothwild",), ("clothwild",), methods]
        old = {r["index"]: r for r in json.loads(earlier.read_text())["photos"]}
        new = json.loads(later.read_text())
        assert new["config"]["clothnet_sha256"] != json.loads(earlier.read_text())[
            "config"]["clothnet_sha256"]
        photos = {r["index"]: r for r in new["photos"]}
        assert result["people"] == 3
        changed = 0
        for i in (0, 1):
            assert photos[i]["kp_px"] == old[i]["kp_px"]
            for m in ("mean_garments", "body_only", "smplicit_fits"):
                assert photos[i]["methods"].get(m) == old[i]["methods"].get(m), (i, m)
            if photos[i]["result"]:
                changed += photos[i]["methods"]["clothwild"] != old[i]["methods"]["clothwild"]
        assert changed >= 1  # the variant's codes give other garments
        # a tampered body fit: refused, naming the photo
        doc = json.loads(earlier.read_text())
        doc["photos"][0]["kp_px"] = (doc["photos"][0]["kp_px"] or 0.0) + 1.0
        tampered = tmp_path / "tampered.json"
        tampered.write_text(json.dumps(doc))
        with pytest.raises(ValueError, match="tampered.json: photo 0: the body fit differs"):
            rc.evaluate_reconstruction(photo_synth, "test", limit=1, pipeline=pipe,
                                       methods=methods, fits=fits, baselines=tampered)
        # records of before the except-codes hash: refused
        del doc["config"]["clothnet_sha256_except_codes"]
        tampered.write_text(json.dumps(doc))
        with pytest.raises(ValueError, match="clothnet_sha256_except_codes"):
            rc.evaluate_reconstruction(photo_synth, "test", limit=1, pipeline=pipe,
                                       methods=methods, fits=fits, baselines=tampered)
        # other fits settings: refused
        with pytest.raises(ValueError, match="earlier.json.*fits"):
            rc.evaluate_reconstruction(photo_synth, "test", limit=1, pipeline=pipe,
                                       methods=methods, fits=FitsConfig(iterations=3),
                                       baselines=earlier)
    finally:
        pipe.close()
    # weights that differ in more than the codes (the gender head): refused
    pipe = Pipeline(clothnet=str(gender), recon=ReconConfig(resolution=32))
    try:
        with pytest.raises(ValueError, match="earlier.json.*clothnet_sha256_except_codes"):
            rc.evaluate_reconstruction(photo_synth, "test", limit=1, pipeline=pipe,
                                       methods=methods, fits=fits, baselines=earlier)
    finally:
        pipe.close()


def test_the_true_codes_diagnostic_decodes_the_ground_truths_codes(make_synth, tmp_path,
                                                                   monkeypatch):
    """``true_codes`` decodes, around the fitted body, the garments the person wears with
    the codes the ground truth holds (not ClothNet's), and scores them like the others;
    data without codes, or another cloth model, is refused with the file named."""
    import clothwild.recon.pipeline as rp
    from clothwild.eval import reconstruct as rc
    from clothwild.photo import Pipeline
    from clothwild.recon.pipeline import ReconConfig

    root = make_synth("coded_synth", 2, seed=11, split="test", group_size=1, codes=True)
    decoded: list[dict] = []
    real = rp.reconstruct

    def spy(model, shape, rotations, codes, *args, **kwargs):
        decoded.append({g: torch.cat(z).tolist() for g, z in codes.items()})
        return real(model, shape, rotations, codes, *args, **kwargs)

    monkeypatch.setattr(rp, "reconstruct", spy)
    records = tmp_path / "records.json"
    pipe = Pipeline(recon=ReconConfig(resolution=32))
    try:
        result = rc.evaluate_reconstruction(root, "test", pipeline=pipe, records=records,
                                            methods=("clothwild", "true_codes"))
        assert result["methods"]["true_codes"]["people"] >= 1
        scored = [p for p in json.loads(records.read_text())["photos"] if p["result"]]
        assert scored
        for p in scored:
            truth = json.loads((root / "gt" / "test" / f"{p['index']:08d}.json").read_text())
            want = {g["type"]: g["code"] for g in truth["people"][0]["garments"]}
            # the pipeline's own call decodes ClothNet's codes; one more decodes the truth's
            assert any(d.keys() == want.keys() and all(
                np.allclose(d[g], want[g], atol=1e-6) for g in want) for d in decoded)
            m = p["methods"]["true_codes"]
            assert m["cd_mm"] is not None and 0 < m["cd_mm"] < 500 and m["bcc"] is not None
            assert m["code_seconds"] is None and m["model_seconds"] > 0
        # a garment without its code (data written without the cloth model's files)
        gt = root / "gt" / "test" / "00000000.json"
        doc = json.loads(gt.read_text())
        del doc["people"][0]["garments"][0]["code"]
        person = doc["people"][0]
        with pytest.raises(ValueError, match=r"00000000\.json: the \w+ has no code"):
            rc.true_garment_codes(root, "test", 0, person, pipe.cloth_assets)
    finally:
        pipe.close()

    class Other:
        name = "smplicit"

    with pytest.raises(ValueError, match="clothwild's own cloth model.*'smplicit'"):
        rc.true_garment_codes(root, "test", 1, person, Other())


def test_summary_gives_bcc_pooled_and_per_photo():
    """The summary's ``bcc`` pools every point; ``bcc_per_photo`` averages each photo's
    accuracies as the release's evaluation does (a photo with few points weighs as much
    as one with many), each with its bootstrap and paired errors."""
    from clothwild.eval.reconstruct import summarise_records

    def rec(i, cw, fits, total):
        return {"index": i, "person": f"p{i}", "result": True, "bcc_key": f"p{i}",
                "kp_px": 3.0, "kp_mm": 50.0,
                "methods": {m: {"cd_mm": 40.0, "surface_cd_mm": 40.0, "seconds": 1.0,
                                "code_seconds": None,
                                "bcc": {"correct": dict(zip(("upper", "lower", "non_cloth"),
                                                            c, strict=True)),
                                        "total": dict(zip(("upper", "lower", "non_cloth"),
                                                          total, strict=True))}}
                            for m, c in (("clothwild", cw), ("smplicit_fits", fits))}}

    # photo 0: 100 points a category, photo 1: 10 (and no lower ones)
    records = [rec(0, (90, 50, 80), (90, 40, 80), (100, 100, 100)),
               rec(1, (2, 0, 10), (2, 0, 5), (10, 0, 10))]
    s = summarise_records(records, ("clothwild", "smplicit_fits"))["methods"]
    cw, fits = s["clothwild"], s["smplicit_fits"]
    assert cw["bcc"] == pytest.approx((92 / 110 + 50 / 100 + 90 / 110) / 3)
    assert cw["bcc_per_photo_per_category"] == pytest.approx(
        {"upper": (0.9 + 0.2) / 2, "lower": 0.5, "non_cloth": (0.8 + 1.0) / 2})
    assert cw["bcc_per_photo"] == pytest.approx((0.55 + 0.5 + 0.9) / 3)
    assert fits["bcc_per_photo"] == pytest.approx((0.55 + 0.4 + 0.65) / 3)
    assert cw["bcc_per_photo_stderr"] > 0
    assert cw["bcc_per_photo_paired_stderr"]["smplicit_fits"] > 0


def test_baselines_of_another_existence_threshold_give_only_what_ignores_it(tmp_path):
    """A run at another existence threshold still scores body only, the fits and the
    true codes the same (they never read the existence scores), not the mean garments;
    anything else that differs refuses the file. Settings that change no result
    (``workers``, absent from older records) are not compared."""
    from clothwild.eval.reconstruct import _read_baselines, _write_records

    def config(pipeline: str) -> dict:
        return {"data": "d", "split": "test", "methods": ["clothwild", "mean_garments",
                                                          "body_only", "smplicit_fits"],
                "fits": {}, "one_per_person": True, "pipeline": pipeline,
                "clothnet_sha256": "a", "clothnet_sha256_except_codes": "b"}

    ours = config("PipelineConfig(existence_threshold=0.25, recon=ReconConfig(precision="
                  "'fp32', lipschitz_retries=2, workers=None), fit=1)")
    methods = ("clothwild", "mean_garments", "body_only", "smplicit_fits")
    path = tmp_path / "earlier.json"
    _write_records(path, {**config("PipelineConfig(existence_threshold=0.5, recon=ReconConfig("
                                   "precision='fp32', lipschitz_retries=2), fit=1)"),
                          "clothnet_sha256": "other heads"}, {})
    _, taken = _read_baselines(path, ours, methods)
    assert taken == ("body_only", "smplicit_fits")
    _write_records(path, config("PipelineConfig(existence_threshold=0.25, recon=ReconConfig("
                                "precision='fp32', lipschitz_retries=2), fit=1)"), {})
    assert _read_baselines(path, ours, methods)[1] == ("mean_garments", "body_only",
                                                       "smplicit_fits")
    _write_records(path, config("PipelineConfig(existence_threshold=0.5, recon=ReconConfig("
                                "precision='fp32', lipschitz_retries=2), fit=2)"), {})
    with pytest.raises(ValueError, match="differs in more than"):
        _read_baselines(path, ours, methods)


def test_seconds_come_from_a_run_of_the_same_settings_but_its_methods(tmp_path):
    """``seconds``: a timing run's records give the seconds per image of the methods it
    scores when it differs from this run in nothing but its methods (and its photos);
    any other setting, a missing file or no shared method is refused."""
    from clothwild.eval.reconstruct import _read_seconds, _write_records

    ours = {"data": "d", "split": "test", "methods": ["clothwild", "mean_garments"],
            "pipeline": "PipelineConfig(existence_threshold=0.25)", "clothnet_sha256": "a",
            "clothnet_sha256_except_codes": "b"}

    def rec(i, seconds, result=True):
        entry = {"cd_mm": 40.0, "surface_cd_mm": 39.0, "seconds": seconds,
                 "code_seconds": seconds / 10, "model_seconds": seconds / 2, "bcc": None}
        return {"index": i, "person": f"p{i}", "result": result, "bcc_key": None,
                "kp_px": None, "kp_mm": None,
                "methods": {} if not result else {"clothwild": entry,
                                                  "smplicit_fits": dict(entry, seconds=10 *
                                                                        seconds)}}

    path = tmp_path / "timing.json"
    _write_records(path, {**ours, "methods": ["clothwild", "smplicit_fits"]},
                   {0: rec(0, 1.0), 1: rec(1, 2.0), 2: rec(2, 0.0, result=False),
                    3: rec(3, 4.0)})
    got = _read_seconds(path, ours, ("clothwild", "mean_garments"))
    assert got["methods"] == ["clothwild"] and got["run_methods"] == ["clothwild",
                                                                      "smplicit_fits"]
    assert got["photos"] == 4 and got["people"] == 3
    assert got["seconds"] == {"clothwild": {"s_per_image": 2.0, "code_s_per_image": 0.2,
                                            "model_s_per_image": 1.0, "model_s_people": 3}}
    with pytest.raises(ValueError, match="timing.json: times none of"):
        _read_seconds(path, ours, ("mean_garments",))
    # the part of the pipeline's settings that differs is shown (it named "pipeline" alone)
    with pytest.raises(ValueError, match=r"timing.json: written by a run with other settings "
                                         r"\(pipeline: 'existence_threshold=0.5' here, "
                                         r"'existence_threshold=0.25' in the file\)"):
        _read_seconds(path, {**ours, "pipeline": "PipelineConfig(existence_threshold=0.5)"},
                      ("clothwild",))
    with pytest.raises(ValueError, match="missing.json: no such records file"):
        _read_seconds(tmp_path / "missing.json", ours, ("clothwild",))


def test_records_without_the_settings_that_change_no_result_resume():
    """Records of a clothwild before ``ReconConfig.workers``, ``ReconConfig.kernel`` and
    ``ReconConfig.smooth_volume`` (at True, the only smoothing before it) still resume a
    run; any other difference (here the existence threshold, or smooth_volume=False)
    refuses them."""
    import tempfile
    from pathlib import Path

    from clothwild.eval.reconstruct import _read_records, _write_records

    ours = {"data": "d", "pipeline": "PipelineConfig(existence_threshold=0.25, recon="
                                     "ReconConfig(smooth=True, smooth_volume=True, "
                                     "lipschitz_retries=2, workers=None, kernel='auto'))"}
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "r.json"
        rec = {"index": 0, "person": "p0", "result": False, "methods": {}}  # a failed photo
        _write_records(path, {**ours, "pipeline": "PipelineConfig(existence_threshold=0.25, "
                                                  "recon=ReconConfig(smooth=True, "
                                                  "lipschitz_retries=2))"},
                       {0: rec})
        assert _read_records(path, ours) == {0: rec}
        without = {**ours, "pipeline": ours["pipeline"].replace("smooth_volume=True",
                                                                "smooth_volume=False")}
        with pytest.raises(ValueError, match="other settings"):
            _read_records(path, without)
        _write_records(path, {**ours, "pipeline": "PipelineConfig(existence_threshold=0.5, "
                                                  "recon=ReconConfig(lipschitz_retries=2))"},
                       {0: rec})
        with pytest.raises(ValueError, match="other settings"):
            _read_records(path, ours)
    from clothwild import cli

    args = cli._build_parser().parse_args(["eval", "reconstruct", "--data", "d"])
    assert args.existence_threshold == 0.25


_RECORD = {"index": 0, "person": "test/0/0", "result": True, "bcc_key": "test/0/0",
           "kp_px": 3.5, "kp_mm": 52.8,
           "methods": {"clothwild": {"cd_mm": 30.4, "surface_cd_mm": 28.0, "seconds": 4.7,
                                     "bcc": {"correct": {"upper": 252}, "total": {"upper": 331}}},
                       "body_only": {"cd_mm": None, "surface_cd_mm": None, "seconds": 0.7}}}


def _mutated(change):
    import copy

    record = copy.deepcopy(_RECORD)
    change(record)
    return record


@pytest.mark.parametrize("record, message", [
    (_mutated(lambda r: r["methods"]["clothwild"].pop("cd_mm")),
     r"photos\[0\]\.methods\.clothwild: no 'cd_mm'"),
    (_mutated(lambda r: r["methods"].update(clothwild=[1, 2])),
     r"photos\[0\]\.methods\.clothwild: expected an object of scores"),
    (7, r"photos\[0\]: expected a record"),
    (_mutated(lambda r: r["methods"]["clothwild"].update(bcc="many")),
     r"photos\[0\]\.methods\.clothwild\.bcc: expected"),
    (_mutated(lambda r: r["methods"]["clothwild"].update(cd_mm="30")),
     r"photos\[0\]\.methods\.clothwild\.cd_mm: expected a finite number or null, got '30'"),
    (_mutated(lambda r: r["methods"]["clothwild"].update(cd_mm=float("nan"))),
     r"photos\[0\]\.methods\.clothwild\.cd_mm: expected a finite number or null, got nan"),
    (_mutated(lambda r: r.update(index="zero")), r"photos\[0\]\.index: expected an integer"),
    (_mutated(lambda r: r.pop("result")), r"photos\[0\]: no 'result'"),
])
def test_a_records_files_fields_are_checked(tmp_path, record, message):
    """Only a records file's format and settings were checked; a record's fields were read
    as they were (KeyError / TypeError tracebacks, a NaN into the result's JSON)."""
    from clothwild.eval.reconstruct import RECORDS_FORMAT, _load_records

    path = tmp_path / "records.json"
    path.write_text(json.dumps({"format": RECORDS_FORMAT, "config": {}, "photos": [_RECORD]}))
    assert _load_records(path)["photos"] == [_RECORD]
    path.write_text(json.dumps({"format": RECORDS_FORMAT, "config": {}, "photos": [record]}))
    with pytest.raises(ValueError, match=f"records.json: {message}"):
        _load_records(path)


def test_eval_reconstruct_where_every_photo_failed_exits_1(tmp_path, capsys, monkeypatch):
    """No photo with a result: the summary is printed (all n/a) and the exit status is 1,
    with why on stderr; one photo with a result is a run (status 0)."""
    from clothwild import cli
    from clothwild.eval.reconstruct import summarise_records

    failed = [{"index": i, "person": f"p{i}", "result": False, "bcc_key": None,
               "kp_px": None, "kp_mm": None, "methods": {}} for i in range(3)]
    methods = ("clothwild",)
    result = summarise_records(failed, methods, worn={})
    monkeypatch.setattr("clothwild.eval.runs.reconstruction_scores",
                        lambda *a, **k: ("test", result))
    argv = ["eval", "reconstruct", "--data", str(tmp_path), "--methods", "clothwild"]
    assert cli.main(argv) == 1
    out, err = capsys.readouterr()
    assert json.loads(out.strip().splitlines()[-1])["failures"] == 3
    assert f"{tmp_path}: none of the 3 photos gave a result" in err
    ok = {"index": 3, "person": "p3", "result": True, "bcc_key": None, "kp_px": 3.0,
          "kp_mm": 50.0, "methods": {"clothwild": {"cd_mm": 30.0, "surface_cd_mm": 30.0,
                                                   "seconds": 1.0, "code_seconds": None,
                                                   "bcc": None}}}
    result = summarise_records([*failed, ok], methods, worn={3: ()})
    assert cli.main(argv) == 0
    assert "none of" not in capsys.readouterr().err


def test_the_release_fits_diagnostic_is_scored_like_the_other_methods(photo_synth, tmp_path):
    """``smplicit_release_fits`` (SMPLicit's own framework) fits codes per photo; its
    settings are part of the records' config, and only of runs that score it."""
    from clothwild.eval.reconstruct import evaluate_reconstruction
    from clothwild.eval.release_fits import ReleaseFitsConfig
    from clothwild.photo import Pipeline
    from clothwild.recon.pipeline import ReconConfig

    methods = ("clothwild", "smplicit_release_fits")
    records = tmp_path / "records.json"
    pipe = Pipeline(recon=ReconConfig(resolution=32))
    try:
        result = evaluate_reconstruction(photo_synth, "test", limit=2, pipeline=pipe,
                                         methods=methods, records=records,
                                         release_fits=ReleaseFitsConfig(iterations=3))
        with pytest.raises(ValueError, match="release_fits"):
            evaluate_reconstruction(photo_synth, "test", limit=2, pipeline=pipe,
                                    methods=methods, records=records,
                                    release_fits=ReleaseFitsConfig(iterations=4))
    finally:
        pipe.close()
    r = result["methods"]["smplicit_release_fits"]
    assert r["people"] >= 1 and 0 < r["cd_mm"] < 500 and 0 <= r["bcc"] <= 1
    assert 0 < r["code_s_per_image"] < r["s_per_image"]
    assert r["code_s_per_image"] < r["model_s_per_image"]
    assert "smplicit_release_fits" in result["methods"]["clothwild"]["cd_paired_stderr"]
    assert json.loads(records.read_text())["config"]["release_fits"]["iterations"] == 3


def test_a_methods_own_settings_are_compared_only_where_both_runs_have_them():
    from clothwild.eval.reconstruct import _differences

    plain = {"fits": {"iterations": 200}, "methods": ["clothwild", "smplicit_fits"]}
    release = {**plain, "release_fits": {"iterations": 200}}
    assert _differences(plain, release) == [] and _differences(release, plain) == []
    assert _differences(release, {**plain, "release_fits": {"iterations": 3}}) == \
        ["release_fits"]
    assert _differences(plain, {**plain, "fits": {"iterations": 3}}) == ["fits"]
