"""The command line: success, and bad input -> a clear error, exit status 2, nothing written."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from fakes import POSE2POSE_DOC, write_fake_smplicit_folder

from clothwild.cli import main


@pytest.fixture(scope="module")
def dirs(release_dirs):
    return release_dirs


def _args(dirs, out, *extra, smplicit=None):
    return ["reconstruct-params", str(dirs / "p2p.json"), "-o", str(out),
            "--smpl-dir", str(dirs / "smpl"),
            "--smplicit-dir", str(smplicit or dirs / "smplicit"),
            "--resolution", "16", *extra]


def test_success_writes_outputs(dirs, tmp_path, capsys):
    out = tmp_path / "out"
    assert main(_args(dirs, out, "--garments", "uppercloth,shoes")) == 0
    assert sorted(p.name for p in out.iterdir()) == [
        "body.obj", "params.json", "scene.glb", "shoes.obj", "uppercloth.obj"]
    assert "wrote" in capsys.readouterr().out
    # the Pose2Pose body and the garments added, as a clothwild parameter file
    from clothwild.io.params import load_params

    written = load_params(out / "params.json")
    assert written.body.backend == "smpl" and written.body.camera is not None
    assert sorted(written.garments) == ["shoes", "uppercloth"]


def _fails(argv, out, capsys, *needles):
    assert main(argv) == 2
    err = capsys.readouterr().err
    for n in needles:
        assert n in err, err
    assert not out.exists()


@pytest.mark.parametrize("where", ["under", "is"])
def test_an_output_folder_the_system_refuses_is_named(dirs, tmp_path, capsys, where):
    """``-o`` under a regular file, or a regular file itself: the path and the system's
    reason, exit 2, no traceback (it was an uncaught NotADirectoryError)."""
    blocker = tmp_path / "regular"
    blocker.write_text("x")
    out = blocker / "sub" if where == "under" else blocker
    assert main(_args(dirs, out)) == 2
    err = capsys.readouterr().err
    assert err.startswith("clothwild: error: ") and str(out) in err, err
    assert ("in the way of a folder" if where == "under" else "expected a folder") in err
    assert "Traceback" not in err and blocker.read_text() == "x"


def test_malformed_params(dirs, tmp_path, capsys):
    bad = tmp_path / "bad.json"
    bad.write_text("{not json")
    out = tmp_path / "out"
    argv = _args(dirs, out)
    argv[1] = str(bad)
    _fails(argv, out, capsys, "bad.json", "not a valid JSON")


def test_wrong_field_named(dirs, tmp_path, capsys):
    doc = json.loads(json.dumps(POSE2POSE_DOC))
    doc["smpl_param"]["pose"] = [0.0] * 71
    p = tmp_path / "short.json"
    p.write_text(json.dumps(doc))
    out = tmp_path / "out"
    argv = _args(dirs, out)
    argv[1] = str(p)
    _fails(argv, out, capsys, "smpl_param.pose", "72")


def test_out_of_range_betas_and_another_files_pose_name_the_file(tmp_path, capsys):
    # the body model's "phenotype age must lie in [0, 1]" and edit_params' pose length
    # named no file
    doc = json.loads((Path(__file__).parent.parent / "examples" / "demo_params.json")
                     .read_text())
    doc["body"]["betas"][1] = 5.0  # a phenotype of Anny's, in [0, 1]
    p = tmp_path / "old.json"
    p.write_text(json.dumps(doc))
    out = tmp_path / "out"
    _fails(["reconstruct-params", str(p), "-o", str(out)], out, capsys,
           f"{p}: body.betas: ", "must lie in [0, 1], got 5.0")
    short = json.loads(json.dumps(doc))
    short["body"]["pose"] = [0.0] * 5
    q = tmp_path / "short.json"
    q.write_text(json.dumps(short))
    _fails(["edit", str(Path(__file__).parent.parent / "examples" / "demo_params.json"),
            "--pose-from", str(q), "-o", str(out)], out, capsys,
           f"{q}: body.pose has 5 values; the anny body expects ")


def test_unknown_garment(dirs, tmp_path, capsys):
    out = tmp_path / "out"
    _fails(_args(dirs, out, "--garments", "uppercloth,hat"), out, capsys, "hat", "uppercloth")


def test_missing_checkpoint(dirs, tmp_path, capsys):
    empty = tmp_path / "empty"
    empty.mkdir()
    out = tmp_path / "out"
    _fails(_args(dirs, out, "--garments", "pants", smplicit=empty), out, capsys,
           str(empty / "pants.pth"))


def test_corrupt_checkpoint(dirs, tmp_path, capsys):
    bad = tmp_path / "bad"
    write_fake_smplicit_folder(bad, num_vertices=600)
    (bad / "upperclothes.pth").write_bytes(b"\x00garbage" * 100)
    out = tmp_path / "out"
    _fails(_args(dirs, out, "--garments", "uppercloth", smplicit=bad), out, capsys,
           "upperclothes.pth")


def test_missing_params_file(dirs, tmp_path, capsys):
    out = tmp_path / "out"
    argv = _args(dirs, out)
    argv[1] = str(tmp_path / "nope.json")
    _fails(argv, out, capsys, "nope.json")


@pytest.mark.parametrize("signum", [None, 15])
def test_an_interrupted_command_returns_128_plus_the_signal(dirs, tmp_path, capsys,
                                                           monkeypatch, signum):
    """Ctrl-C (KeyboardInterrupt) returns 130 and SIGTERM (the CLI's handler) 143, each
    after one line naming the interruption; the process-level ending by the signal is
    ``tests/test_robustness.py``'s."""
    from clothwild import cli

    def interrupted(args):
        if signum is None:
            raise KeyboardInterrupt
        cli._terminate(signum, None)

    monkeypatch.setattr(cli, "_run_reconstruct", interrupted)
    code = main(["reconstruct-params", str(dirs / "p2p.json"), "-o", str(tmp_path / "o")])
    assert code == (130 if signum is None else 128 + signum)
    assert capsys.readouterr().err.strip() == "clothwild: interrupted"


def test_eval_report_checks_its_ablations_first(tmp_path, capsys):
    out = tmp_path / "reports"
    weights = tmp_path / "clothnet.pt"
    weights.write_bytes(b"not read")
    base = ["eval", "report", "--data", str(tmp_path), "-o", str(out)]
    _fails(base + ["--ablation", f"dense={weights}"], out, capsys, "dense", "densepose")
    _fails(base + ["--ablation", f"silhouette={tmp_path / 'nope.pt'}"], out, capsys,
           "nope.pt", "no such weights file")
    _fails(base + ["--ablation", f"silhouette={weights}", "--ablation",
                   f"silhouette={weights}"], out, capsys, "given twice")
    earlier = tmp_path / "results.json"
    earlier.write_text(json.dumps({"clothwild": {"cd_mm": 50.0}}))
    _fails(base + ["--ablation-results", str(earlier)], out, capsys, "results.json",
           "no ablation_* entries")
    _fails(base + ["--ablation", f"silhouette={weights}", "--ablation-results", str(earlier)],
           out, capsys, "give one of them")
    _fails(base + ["--notes", str(tmp_path / "notes.md")], out, capsys, "notes.md")
    _fails(base + ["--methods", "clothwild,nope"], out, capsys, "nope")
    # --benchmark DIR names the same data set as --data DIR
    _fails(["eval", "report", "--benchmark", str(tmp_path), "-o", str(out), "--notes",
            str(tmp_path / "notes.md")], out, capsys, "notes.md")
    _fails(["eval", "reconstruct", "--data", str(tmp_path), "--garment-fidelity"], out, capsys,
           "unrecognized arguments: --garment-fidelity")
    _fails(base + ["--clothnet-results", str(earlier)], out, capsys, "results.json",
           "numeric bcc")
    # scores of other weights than --weights are refused before anything is evaluated
    other = tmp_path / "eval.txt"
    other.write_text(json.dumps({"bcc": 0.8, "existence_acc": 0.9,
                                 "weights_sha256": "0" * 64}))
    _fails(base + ["--weights", str(weights), "--clothnet-results", str(other)], out, capsys,
           "eval.txt", "other weights")
    # and a garment fidelity table beside the scores that is not one
    other.write_text(json.dumps({"bcc": 0.8, "existence_acc": 0.9,
                                 "garment_fidelity": {"garments": {}}}))
    _fails(base + ["--clothnet-results", str(other)], out, capsys, "eval.txt",
           "people, resolution and garments")


def test_training_summary_reads_the_run_config(tmp_path):
    from clothwild.eval.ablation import training_summary

    run = tmp_path / "run"
    run.mkdir()
    (run / "clothnet.pt").write_bytes(b"")
    assert training_summary(run / "clothnet.pt") is None
    (run / "config.json").write_text(json.dumps({
        "data": [{"name": "synthetic", "split": "train"}], "max_steps": 600,
        "batch_size": 8, "pretrained": True, "init": None, "lr": 2e-4, "lr_decay": 0.1,
        "lr_decay_epochs": [0.15], "seed": 1, "loss_weights": {"weight_dp": 0.0},
        "silhouette": True}))
    text = training_summary(run / "clothnet.pt")
    assert text.startswith("600 steps of batch 8 on synthetic:train from ImageNet backbone")
    assert "{'weight_dp': 0.0}, silhouette True" in text


def test_eval_report_from_earlier_runs_names_their_commands(tiny_synth, tmp_path, capsys,
                                                           monkeypatch):
    """A report from an earlier eval clothnet run (its scores and garment fidelity) and
    earlier ablation scores evaluates only the reconstruction part, and its command list
    says how those runs were made (one sample per person, the fidelity, the records)."""
    from clothwild import cli
    from clothwild.eval.reconstruct import summarise_records
    from clothwild.net.shipped import clothnet_sha256

    fidelity = {"people": 2, "resolution": 64, "garments": {"pants": {
        "people": 2, "clothnet_mm": 8.0, "mean_garment_mm": 15.0, "difference_mm": -7.0,
        "stderr": 0.5, "closer_share": 1.0, "code_spread": 0.6, "code_correlation": 0.6}}}
    earlier = tmp_path / "eval.txt"
    earlier.write_text("progress\n" + json.dumps({
        "existence_acc": 0.95, "bcc": 0.8, "gender_acc": 0.95, "people": 2,
        "distinct_people": 2, "weights_sha256": clothnet_sha256(),
        "garment_fidelity": fidelity}))
    ablations = tmp_path / "results.json"
    ablations.write_text(json.dumps({
        "ablation_densepose": {"bcc": 0.8, "people": 2, "distinct_people": 2,
                               "weights": "runs/dp/clothnet.pt"},
        "ablation_without_regulariser": {"bcc": 0.81, "people": 2, "distinct_people": 2,
                                         "weights": "runs/wr/clothnet.pt"}}))
    in_3d = tmp_path / "wr_vs_dp.txt"  # eval clothnet --weights wr --baseline dp --garment-...
    in_3d.write_text(json.dumps({
        "bcc": 0.81, "existence_acc": 0.9, "existence_threshold": 0.5,
        "weights": "runs/wr/clothnet.pt", "baseline": {"weights": "runs/dp/clothnet.pt"},
        "garment_fidelity": {"people": 2, "resolution": 64, "garments": {"pants": {
            **fidelity["garments"]["pants"], "baseline": {
                "people": 2, "clothnet_mm": 8.0, "baseline_mm": 7.0, "difference_mm": 1.0,
                "stderr": 0.2, "closer_share": 0.0, "baseline_code_spread": 0.5,
                "baseline_code_correlation": 0.7}}}}}))
    record = {"index": 0, "person": "p0", "result": True, "bcc_key": None, "kp_px": 3.0,
              "kp_mm": 50.0, "methods": {"clothwild": {
                  "cd_mm": 40.0, "surface_cd_mm": 39.0, "seconds": 1.0, "code_seconds": 0.1,
                  "bcc": None}}}
    seen = {}

    def scores(data, settings, limit, methods=None, *, what, records, baselines_from,
               seconds_from, **_):
        seen.update(what=what, limit=limit, records=records, baselines=baselines_from,
                    methods=methods, seconds=seconds_from)
        return "val", dict(summarise_records([record], ("clothwild",)), seconds_source={
            "records": seconds_from, "methods": ["clothwild"], "photos": 3, "people": 2,
            "run_methods": ["clothwild", "smplicit_fits"], "seconds": {}})

    monkeypatch.setattr("clothwild.eval.runs.reconstruction_scores", scores)
    monkeypatch.setattr("clothwild.eval.garment_fidelity.garment_fidelity",
                        lambda *a, **k: pytest.fail("the fidelity was measured again"))
    out = tmp_path / "report"
    records, fits = tmp_path / "records.json", tmp_path / "fits_records.json"
    timing = tmp_path / "timing.json"
    assert cli.main(["eval", "report", "--data", f"{tiny_synth}:val", "--recon-limit", "1",
                     "--clothnet-results", str(earlier), "--ablation-results", str(ablations),
                     "--ablation-fidelity", str(in_3d),
                     "--records", str(records), "--baselines-from", str(fits),
                     "--seconds-from", str(timing), "--methods", "clothwild",
                     "-o", str(out)]) == 0
    assert seen == {"what": "report", "limit": 1, "records": str(records),
                    "baselines": str(fits), "methods": ("clothwild",),
                    "seconds": str(timing)}
    text = (out / "RESULTS.md").read_text()
    assert (f"clothwild eval clothnet --data {tiny_synth}:val --one-per-person "
            "--garment-fidelity") in text
    assert (f"clothwild eval reconstruct --data {tiny_synth}:val --limit 1 --methods clothwild"
            f" --records {records} --baselines-from {fits} --seconds-from {timing}") in text
    # and how the seconds' records were made: their run's photos and methods
    assert (f"# the seconds: clothwild eval reconstruct --data {tiny_synth}:val --limit 3 "
            f"--methods clothwild,smplicit_fits --records {timing}") in text
    assert "| pants | 2 | 8.0 | 15.0 | -7.0 +- 0.5 | 100% | 0.60 | 0.60 |" in text
    assert f"These numbers are read from `{earlier}`" in text
    # the variants' garments in 3D, and the command that compared them
    assert "| pants | 2 | 8.0 | 7.0 | +1.0 +- 0.2 | 0% | 0.60 / 0.60 | 0.50 / 0.70 |" in text
    assert (f"# without_regulariser against densepose in 3D: read from {in_3d} "
            f"(--ablation-fidelity); measured there by\nclothwild eval clothnet --data "
            f"{tiny_synth}:val --limit 2 --one-per-person "
            "--weights runs/wr/clothnet.pt --baseline runs/dp/clothnet.pt --garment-fidelity "
            "--existence-threshold 0.5\n") in text
    doc = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert doc["garment_fidelity"] == fidelity and doc["clothnet"]["bcc"] == 0.8


def test_eval_report_refuses_a_3d_comparison_without_the_variants(tiny_synth, tmp_path,
                                                                   capsys):
    """``--ablation-fidelity`` compares two ablation variants: without their scores
    (``--ablation`` or ``--ablation-results``) it is refused before anything runs."""
    out = tmp_path / "report"
    assert main(["eval", "report", "--data", f"{tiny_synth}:val", "--ablation-fidelity",
                 str(tmp_path / "f.txt"), "-o", str(out)]) == 2
    assert "needs --ablation or --ablation-results" in capsys.readouterr().err
    assert not out.exists()


def test_held_out_people_default_to_the_val_split():
    """``train gender-head / code-heads --val DIR`` chooses settings on held-out people:
    without a split it reads ``val``, never the test split the reports score."""
    from clothwild.cli import _eval_source

    assert _eval_source("data/synth", "val", "--val") == ("synthetic", "data/synth", "val")
    assert _eval_source("data/synth:test", "val", "--val")[2] == "test"  # asked for
    assert _eval_source("data/synth") == ("synthetic", "data/synth", "test")
    with pytest.raises(ValueError, match="--val 'a:b:c': expected"):
        _eval_source("a:b:c", "val", "--val")


def test_bench_data_takes_a_split(tmp_path, capsys):
    """``bench reconstruct / batch --data DIR[:SPLIT]`` read that split's photos (test by
    default); a folder without them is named with the split it lacks."""
    from clothwild.cli import _bench_source

    assert _bench_source(None) == (None, "test")
    assert _bench_source("data/synth") == ("data/synth", "test")
    assert _bench_source("data/synth:val") == ("data/synth", "val")
    # bench train-step: a split when given (it was read as part of the folder's name)
    assert _bench_source("data/synth:test", "") == ("data/synth", "test")
    assert _bench_source("data/synth", "") == ("data/synth", "")
    for bad in ("data:", ":val", "a:b:c"):
        with pytest.raises(ValueError, match="DIR\\[:SPLIT\\]"):
            _bench_source(bad)
    (tmp_path / "images" / "val").mkdir(parents=True)
    for name in ("reconstruct", "batch"):
        assert main(["bench", name, "--data", f"{tmp_path}:val", "--n", "1"]) == 2
        err = capsys.readouterr().err
        assert f"{tmp_path / 'images' / 'val'}: " in err and "'val' split" in err, err


def test_abbreviated_options_are_refused(tmp_path, capsys):
    # argparse reads a unique prefix as the whole option; across subcommands with different
    # options that named other options than meant (eval reconstruct's --baselines-from for
    # eval clothnet's --baseline)
    out = tmp_path / "out"
    assert main(["reconstruct-params", "params.json", "-o", str(out), "--res", "32"]) == 2
    assert "unrecognized arguments: --res 32" in capsys.readouterr().err
    assert main(["eval", "reconstruct", "--data", str(tmp_path), "--baseline", "w.pt"]) == 2
    assert "unrecognized arguments: --baseline w.pt" in capsys.readouterr().err
    assert not out.exists()


@pytest.mark.parametrize("option", [["--body-model", "smpl"], ["--cloth-model", "smplicit"]])
def test_eval_reconstruct_refuses_other_models_on_synthetic_data(tmp_path, capsys, option):
    # the synthetic photos are reconstructed with Anny and clothwild's cloth model: these
    # options were ignored there without a word (they choose 3DPW's models)
    assert main(["eval", "reconstruct", "--data", str(tmp_path), *option]) == 2
    assert "--body-model / --cloth-model apply to --data pw3d:DIR" in capsys.readouterr().err
    # eval report (without --pw3d) and eval bodynet likewise ran to the end ignoring them
    out = tmp_path / "report"
    assert main(["eval", "report", "--data", str(tmp_path), "-o", str(out), *option]) == 2
    assert "choose the 3DPW part's models" in capsys.readouterr().err
    assert not out.exists()
    if option[0] == "--body-model":
        assert main(["eval", "bodynet", "--data", str(tmp_path), *option]) == 2
        assert "--body-model and --smpl-dir apply to --data pw3d:DIR" in capsys.readouterr().err


@pytest.mark.parametrize("argv", [
    ["bench", "decode", "--n", "3"],  # reconstruct's / batch's photo count
    ["bench", "reconstruct", "--repeats", "5"],  # decode's
    ["bench", "synth", "--data", "data/synth"],  # the photo benchmarks'
    ["bench", "cloth-model", "--threads", "1"],  # train-step's / reconstruct's
])
def test_bench_refuses_another_benchmarks_option(argv, capsys):
    # each benchmark takes only the options it reads (they were all accepted, and those of
    # another benchmark ignored: `bench decode --n 3` ran the whole decode benchmark)
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert f"unrecognized arguments: {' '.join(argv[2:])}" in err
    # with the usage line of the command it was given to, not the top level's
    assert err.startswith(f"usage: clothwild {argv[0]} {argv[1]} ") and \
        f"clothwild {argv[0]} {argv[1]}: error:" in err


def test_empty_lists_and_paths_are_refused(dirs, tmp_path, capsys):
    """``--garments ,`` / ``--methods ,`` were read as "all", ``-o ''`` wrote into the
    current folder, ``render garments -o x.xyz`` wrote a PNG under another name."""
    out = tmp_path / "o"
    assert main(_args(dirs, out, "--garments", ",")) == 2
    assert "--garments ',': expected a comma-separated list of names" in capsys.readouterr().err
    assert main(["eval", "reconstruct", "--data", str(tmp_path), "--methods", ","]) == 2
    assert "--methods ','" in capsys.readouterr().err
    assert main(["demo", "-o", ""]) == 2
    assert "expected a path, got an empty one" in capsys.readouterr().err
    assert main(["render", "garments", "-o", str(tmp_path / "g.xyz")]) == 2
    assert "expected the path of a .png file" in capsys.readouterr().err
    assert not out.exists() and not (tmp_path / "g.xyz").exists()


def test_a_folder_where_a_file_is_expected_is_named_so(dirs, tmp_path, capsys):
    folder = tmp_path / "params.json"
    folder.mkdir()
    assert main(["reconstruct-params", str(folder), "-o", str(tmp_path / "o")]) == 2
    assert f"{folder}: a folder; expected a parameter file" in capsys.readouterr().err
    empty = tmp_path / "model"
    empty.mkdir()
    assert main(["render", "garments", "-o", str(tmp_path / "g.png"), "--model",
                 str(empty)]) == 2
    assert f"{empty}: no garment decoders" in capsys.readouterr().err


def test_the_top_level_names_resolve_and_nothing_else_leaks():
    import clothwild

    assert dir(clothwild) == sorted(clothwild.__all__)
    for name in clothwild.__all__:
        assert getattr(clothwild, name) is not None, name
    assert issubclass(clothwild.NoPersonError, clothwild.ClothwildError)
    with pytest.raises(AttributeError, match="no attribute 'torch'"):
        clothwild.torch  # noqa: B018


def test_reconstruct_from_params_takes_a_parsed_document(tmp_path):
    import clothwild

    doc = json.loads((Path(__file__).parent.parent / "examples" / "demo_params.json")
                     .read_text())
    cfg = clothwild.ReconConfig(resolution=24)
    a = clothwild.reconstruct_from_params(doc, config=cfg)
    b = clothwild.reconstruct_from_params(
        Path(__file__).parent.parent / "examples" / "demo_params.json", config=cfg)
    assert sorted(a.garments) == sorted(b.garments)
    assert (a.body[0] == b.body[0]).all()
    with pytest.raises(clothwild.ParamsError):
        clothwild.reconstruct_from_params({"format": "nonsense"})


def test_no_smooth_volume_keeps_a_coarse_garment_its_size(tmp_path):
    """``--no-smooth-volume`` (ReconConfig.smooth_volume=False) reaches the decoding: at 32^3
    the release's volume-keeping smoothing inflates the upper cloth (1.39 m wide against
    0.49 m measured on the example), without it the garment keeps its size."""
    params = Path(__file__).parent.parent / "examples" / "demo_params.json"

    def width(*flags: str) -> float:
        out = tmp_path / f"out{len(flags)}"
        assert main(["reconstruct-params", str(params), "-o", str(out), "--resolution", "32",
                     *flags]) == 0
        verts = [line.split()[1:4] for line in (out / "uppercloth.obj").read_text()
                 .splitlines() if line.startswith("v ")]
        return float(np.ptp(np.asarray(verts, dtype=float)[:, 0]))

    release, plain = width(), width("--no-smooth-volume")
    assert release > 1.5 * plain
    assert 0.3 < plain < 0.8  # a torso's width, not a blown-up shell


def test_a_data_loader_workers_error_reads_as_its_own_message():
    """torch re-raises a worker's error with the worker's traceback in its message; the
    command line prints the original message only (it printed ~40 traceback lines)."""
    from torch.utils.data import DataLoader, Dataset

    from clothwild.cli import _error_text
    from clothwild.errors import ImageError

    class Broken(Dataset):
        def __len__(self) -> int:
            return 1

        def __getitem__(self, i: int):
            raise ImageError("/data/00000.jpg: not an image (truncated JPEG)")

    with pytest.raises(ImageError, match="Original Traceback") as caught:
        list(DataLoader(Broken(), num_workers=1))
    assert _error_text(caught.value) == "/data/00000.jpg: not an image (truncated JPEG)"
    assert _error_text(ValueError("plain: message")) == "plain: message"


def test_bench_batch_names_a_broken_photo_of_the_data_by_its_own_path(tmp_path, capsys):
    # the benchmark copies the photos; the error named the temporary copy
    photo = tmp_path / "images" / "test" / "00000.jpg"
    photo.parent.mkdir(parents=True)
    photo.write_bytes(b"\xff\xd8\xff not a whole JPEG")
    assert main(["bench", "batch", "--data", f"{tmp_path}:test", "--n", "1"]) == 2
    err = capsys.readouterr().err
    assert str(photo) in err and "not a recognised image" in err, err
    assert "clothwild-batch-" not in err


def test_version_is_the_packages_and_help_says_what_the_tool_is(capsys):
    import tomllib

    import clothwild

    root = Path(__file__).resolve().parents[1]
    declared = tomllib.loads((root / "pyproject.toml").read_text())["project"]["version"]
    assert clothwild.__version__ == declared
    assert main(["--version"]) == 0
    assert capsys.readouterr().out == f"clothwild {declared}\n"
    assert main(["--help"]) == 0
    out = capsys.readouterr().out
    assert "3D clothed people from one photo (ClothWild, ECCV 2022)" in out
    assert "2 on bad input" in out


def test_main_gives_the_callers_sigterm_handler_back():
    """main() installs its SIGTERM handler for its run only (a process calling it kept
    clothwild's, which raised inside whatever ran later)."""
    import signal

    def mine(signum, frame):
        pass

    before = signal.signal(signal.SIGTERM, mine)
    try:
        assert main(["--version"]) == 0
        assert signal.getsignal(signal.SIGTERM) is mine
    finally:
        signal.signal(signal.SIGTERM, before)


@pytest.mark.parametrize(("argv", "needle"), [
    (["train", "code-heads", "--init", "w.pt", "-o", "o", "--data", "d", "--blend", "5"],
     "--blend: expected a number in [0, 1], got 5"),
    (["train", "code-heads", "--init", "w.pt", "-o", "o", "--data", "d", "--l2", "-1"],
     "--l2: expected a number >= 0, got -1"),
    (["train", "cloth-model", "-o", "o", "--n-garments", "1"],
     "--n-garments: expected an integer >= 2, got 1"),
    (["eval", "clothnet", "--data", "d", "--existence-threshold", "-0.1"],
     "--existence-threshold: expected a number in [0, 1]"),
])
def test_out_of_range_flags_are_named_as_flags(argv, needle, capsys):
    """They were refused by the library's fields (``blend:``, ``TrainConfig.n_garments``)."""
    from clothwild.cli import main

    assert main(argv) == 2
    assert needle in capsys.readouterr().err


def test_a_grid_too_coarse_for_whole_garments_is_warned_of(tmp_path, caplog):
    """``--resolution 32`` made scattered sheets without a word."""
    from clothwild.cli import main

    demo = Path(__file__).resolve().parents[1] / "examples" / "demo_params.json"
    with caplog.at_level("WARNING", logger="clothwild"):
        assert main(["reconstruct-params", str(demo), "-o", str(tmp_path / "a"),
                     "--resolution", "32"]) == 0
    assert "--resolution 32: below 64 the garments break up" in caplog.text
    caplog.clear()
    with caplog.at_level("WARNING", logger="clothwild"):
        assert main(["reconstruct-params", str(demo), "-o", str(tmp_path / "b"),
                     "--resolution", "64"]) == 0
    assert "break up" not in caplog.text
