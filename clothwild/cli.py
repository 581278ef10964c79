"""The ``clothwild`` command line: parses arguments, then calls the library.

Exit status: 0 on success, 2 on bad input (missing or malformed files, unknown names),
1 on any other failure. Nothing is written when an input is bad.
"""

from __future__ import annotations

import argparse
import json
import logging
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from clothwild.names import EXISTENCE_THRESHOLD, MAX_RESOLUTION, MIN_RESOLUTION

logger = logging.getLogger("clothwild")


def _int_at_least(low: int, expected: str, high: int | None = None) -> Any:
    """An argparse type: an integer >= ``low`` (and <= ``high``; ``expected`` names it in
    the message)."""

    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            value = low - 1
        if value < low or (high is not None and value > high):
            raise argparse.ArgumentTypeError(f"expected {expected}, got {text}")
        return value

    return parse


#: counts, sizes, steps, threads (0 and negatives were read as "the default")
_positive_int = _int_at_least(1, "a positive integer")
#: decoding grids
_resolution = _int_at_least(MIN_RESOLUTION, f"a grid resolution from {MIN_RESOLUTION} to "
                            f"{MAX_RESOLUTION}", MAX_RESOLUTION)
#: seeds and data-loader workers
_non_negative_int = _int_at_least(0, "an integer >= 0")


def _out_path(text: str) -> str:
    """argparse type: an output path (the empty string wrote into the current folder)."""
    if not text.strip():
        raise argparse.ArgumentTypeError("expected a path, got an empty one")
    return text


def _number_in(low: float, high: float = float("inf")) -> Any:
    """argparse type: a finite number in ``[low, high]`` (the flag, not the library's field
    name, in the message)."""
    def parse(text: str) -> float:
        value = _finite_float(text)
        if not low <= value <= high:
            raise argparse.ArgumentTypeError(
                f"expected a number in [{low:g}, {high:g}], got {text}" if high < float("inf")
                else f"expected a number >= {low:g}, got {text}")
        return value

    return parse


def _finite_float(text: str) -> float:
    """argparse type: a finite number (nan and inf refused)."""
    import math

    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text}") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"expected a finite number, got {text}")
    return value


def _add_smooth_volume(parser: argparse.ArgumentParser) -> None:
    """``--[no-]smooth-volume`` (``ReconConfig.smooth_volume``) on a command that decodes
    garments; not given (``None``): the default, or what the parameter file records."""
    parser.add_argument("--smooth-volume", action=argparse.BooleanOptionalAction,
                        default=None,
                        help="--no-smooth-volume: smooth without the release's volume "
                             "constraint, which inflates thin garments on grids coarser than "
                             "128^3 (the mean coat 1.1x its size at --resolution 64, 2.8x at "
                             "32); default: with it (a rebuild, edit or animation: as the "
                             "parameter file records)")


def _add_rebuild_options(parser: argparse.ArgumentParser) -> None:
    """The mesh options of a command that rebuilds a parameter file (reconstruct-params,
    edit, animate): ``--resolution``, ``--[no-]smooth-volume`` and ``--[no-]fast``
    (:func:`_mesh_options`); not given (``None``): as the file records (else the
    defaults)."""
    parser.add_argument("--resolution", type=_resolution, default=None,
                        help="decoding grid resolution (default: as the parameter file "
                             "records, else the cloth model's own)")
    _add_smooth_volume(parser)
    parser.add_argument("--fast", action=argparse.BooleanOptionalAction, default=None,
                        help="bfloat16 decoder (about 2x faster on CPUs with bf16 kernels, "
                             "fp32 elsewhere; meshes move by a few mm at the default 128^3 "
                             "grid, much more on coarse ones: up to 5 cm at --resolution 64); "
                             "--no-fast: float32; default: as the parameter file records "
                             "(else float32)")


class _Parser(argparse.ArgumentParser):
    """argparse's parser without abbreviated options, for every (sub)command: where
    subcommands take different options, an abbreviation can name another option than the
    one meant (``eval reconstruct --baseline W``, ``eval clothnet``'s option, was read as
    ``--baselines-from W``)."""

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        kwargs.setdefault("allow_abbrev", False)
        super().__init__(*args, **kwargs)


def _innermost(parser: argparse.ArgumentParser, args: argparse.Namespace
               ) -> argparse.ArgumentParser:
    """The subcommand's parser ``args`` were parsed by (``bench decode``'s for ``clothwild
    bench decode ...``), so that its errors print its own usage line."""
    while True:
        subs = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
        name = getattr(args, subs[0].dest, None) if subs else None
        if name not in (subs[0].choices if subs else {}):
            return parser
        parser = subs[0].choices[name]


def _build_parser() -> argparse.ArgumentParser:
    from clothwild import __version__

    p = _Parser(prog="clothwild",
                description="3D clothed people from one photo (ClothWild, ECCV 2022): a body "
                            "mesh and a mesh per garment, animatable and editable; offline, "
                            "on the CPU.",
                epilog="Exit status: 0 on success, 2 on bad input (missing or malformed "
                       "files, unknown names; nothing is written), 1 on any other failure. "
                       "'clothwild COMMAND --help' for a command's options.")
    p.add_argument("--version", action="version", version=f"clothwild {__version__}")
    p.add_argument("-v", "--verbose", action="store_true", help="log progress")
    sub = p.add_subparsers(dest="command", required=True)

    ph = sub.add_parser("reconstruct", help="reconstruct the clothed people of a photo")
    ph.add_argument("image", help="a photo (JPEG, PNG, ...), or a folder of photos / a .txt "
                                  "list of paths (batch mode: resumes, writes summary.json)")
    ph.add_argument("-o", "--out", type=_out_path, required=True,
                    help="output folder (one sub-folder per person when there are several)")
    ph.add_argument("--bbox", action="append", default=None, metavar="X,Y,W,H",
                    help="person box in pixels (repeatable; default: the main person)")
    ph.add_argument("--detections", default=None,
                    help="a COCO-style detections JSON (a list of objects with 'bbox' "
                         "[x, y, w, h]; those with a category_id other than 1, a person, "
                         "are left out)")
    ph.add_argument("--min-score", type=_finite_float, default=None, metavar="S",
                    help="with --detections: keep the boxes whose 'score' is S or more "
                         "(a detector's results file holds its weak boxes too; 0.5 is a "
                         "common choice; default: every person box)")
    ph.add_argument("--pose2pose", default=None,
                    help="the release's Pose2Pose result JSON as the body (SMPL backend; "
                         "needs --bbox, the box it was made for)")
    ph.add_argument("--clothnet", default=None,
                    help="ClothNet weights (default: the shipped ones)")
    ph.add_argument("--body-model", choices=["anny", "smpl"], default="anny")
    ph.add_argument("--cloth-model", choices=["auto", "clothwild", "smplicit", "sheets"],
                    default="auto")
    ph.add_argument("--smpl-dir", default=None)
    ph.add_argument("--smplicit-dir", default=None)
    ph.add_argument("--resolution", type=_resolution, default=None,
                    help="decoding grid resolution")
    _add_smooth_volume(ph)
    ph.add_argument("--fast", action="store_true",
                    help="bfloat16 decoder (on CPUs with bf16 kernels; fp32 elsewhere); "
                         "measured at the default 128^3 grid, its meshes drift much further "
                         "on coarse grids (--resolution 64: up to 5 cm)")
    ph.add_argument("--existence-threshold", type=_number_in(0.0, 1.0), default=EXISTENCE_THRESHOLD,
                    help="existence score above which a garment is reconstructed (default "
                         "0.25, the release's; lower it to dress parts the photo does not "
                         "show, e.g. the legs of a portrait, with --keep-unseen-shoes)")
    ph.add_argument("--keep-unseen-shoes", action="store_true",
                    help="reconstruct the shoes ClothNet scores present even when no foot "
                         "is seen in the photo, as the paper (default: only with a foot "
                         "in view; PipelineConfig.shoes_need_seen_feet)")
    ph.add_argument("--no-gender-tta", action="store_true",
                    help="read the gender from the plain crop only, as the paper (default: "
                         "averaged over 6 mirrored and rescaled views, clothwild.net.tta)")

    ed = sub.add_parser("edit", help="edit a reconstruction's params.json and rebuild it")
    ed.add_argument("params", help="a params.json (clothwild.params/1)")
    ed.add_argument("-o", "--out", type=_out_path, required=True, help="output folder")
    ed.add_argument("--gender", choices=["male", "female", "neutral"], default=None)
    ed.add_argument("--shape", action="append", default=[], metavar="NAME=VALUE",
                    help="a shape value (Anny: age, muscle, weight, height, proportions; SMPL: "
                         "beta0 .. beta9)")
    ed.add_argument("--bone", action="append", default=[], metavar="NAME=AX,AY,AZ",
                    help="set a bone's local axis-angle rotation")
    ed.add_argument("--pose-from", default=None, help="take the whole pose of another "
                    "params.json")
    ed.add_argument("--control", action="append", default=[], metavar="GARMENT.NAME=VALUE",
                    help="a semantic control of clothwild's cloth model (the Anny body), e.g. "
                         "uppercloth.sleeve_length=0.9")
    ed.add_argument("--swap", action="append", default=[], metavar="GARMENT=PARAMS.json",
                    help="take a garment from another reconstruction")
    ed.add_argument("--add", action="append", default=[], metavar="GARMENT",
                    help="add a mean garment")
    ed.add_argument("--remove", action="append", default=[], metavar="GARMENT")
    ed.add_argument("--cloth-model", choices=["auto", "clothwild", "smplicit", "sheets"],
                    default="auto")
    ed.add_argument("--smpl-dir", default=None)
    ed.add_argument("--smplicit-dir", default=None)
    _add_rebuild_options(ed)

    an = sub.add_parser("animate", help="pose a reconstruction through a motion: an animated "
                        "rigged motion.glb")
    an.add_argument("params", help="a params.json")
    an.add_argument("--motion", required=True,
                    help="motion JSON: {'fps': 30, 'frames': [pose vector | {'bones': ...}]}")
    an.add_argument("-o", "--out", type=_out_path, required=True, help="output folder")
    an.add_argument("--frames", action="store_true", help="also write OBJs per frame")
    an.add_argument("--cloth-model", choices=["auto", "clothwild", "smplicit", "sheets"],
                    default="auto")
    an.add_argument("--smpl-dir", default=None)
    an.add_argument("--smplicit-dir", default=None)
    _add_rebuild_options(an)

    d = sub.add_parser("demo", help="reconstruct the bundled example photo (scikit-image's "
                       "public-domain astronaut) into a folder")
    d.add_argument("-o", "--out", type=_out_path, default="out/demo", help="output folder")

    r = sub.add_parser("reconstruct-params",
                       help="rebuild a clothed body from a params.json or Pose2Pose JSON")
    r.add_argument("params", help="clothwild.params/1 JSON or the release's Pose2Pose JSON")
    r.add_argument("-o", "--out", type=_out_path, required=True, help="output folder")
    r.add_argument("--garments", default=None,
                   help="comma-separated garments to add with mean codes where the file "
                        "does not describe them (e.g. uppercloth,pants,shoes)")
    r.add_argument("--gender", choices=["male", "female", "neutral"], default=None)
    r.add_argument("--smpl-dir", default=None, help="folder of SMPL_{NEUTRAL,MALE,FEMALE}.pkl")
    r.add_argument("--smplicit-dir", default=None,
                   help="folder of the SMPLicit checkpoints and cluster files")
    r.add_argument("--cloth-model", choices=["auto", "clothwild", "smplicit", "sheets"],
                   default="auto",
                   help="auto: SMPLicit with the SMPL body, clothwild's own model with Anny "
                        "(the analytic sheets where it is not installed)")
    r.add_argument("--dense", action="store_true",
                   help="use the release's dense grid algorithm (slow reference)")
    _add_rebuild_options(r)

    b = sub.add_parser("bench", help="run a benchmark (prints its figures, then one JSON line "
                       "of them; bench cloth-model --write-card names the card after it)")
    # one subcommand each, with only the options it reads (an option of another benchmark
    # is refused by argparse instead of ignored)
    bsub = b.add_subparsers(dest="name", required=True, metavar="NAME")
    bd = bsub.add_parser("decode", help="4 garments + body at 128^3, ours against the "
                         "release's dense algorithm on the same decoders")
    bd.add_argument("--resolution", type=_resolution, default=128)
    bd.add_argument("--skip-reference", action="store_true",
                    help="time only ours (the dense reference takes minutes)")
    bd.add_argument("--fit-steps", type=_positive_int, default=None,
                    help="sheet decoder fitting steps (with --cloth-model sheets)")
    bd.add_argument("--repeats", type=_positive_int, default=3)
    bd.add_argument("--cloth-model", choices=["sheets", "clothwild"], default="clothwild",
                    help="clothwild's trained decoders (default) or the sheet-fitted decoders "
                         "of the official widths")
    bc = bsub.add_parser("cloth-model", help="how well a cloth model represents held-out "
                         "garments (codes fitted, decoded, Chamfer distance)")
    bc.add_argument("--model", default=None,
                    help="a model folder (default: the shipped one)")
    bc.add_argument("--heldout", type=_positive_int, default=None,
                    help="garments per type (default 24)")
    bc.add_argument("--fit-prior", type=_finite_float, default=None,
                    help="weight of the code prior in the fits (default 1e-5)")
    bc.add_argument("--garments", default=None,
                    help="comma-separated types (default: every trained one)")
    bc.add_argument("--compare-widths", action="store_true",
                    help="instead, measure narrow vs official decoder widths")
    bc.add_argument("--write-card", action="store_true",
                    help="write the figures into the model folder's MODEL_CARD.md (and "
                         "bench.json); needs --model")
    bs = bsub.add_parser("synth", help="the synthetic data engine's throughput")
    bs.add_argument("--n", type=_positive_int, default=None,
                    help="samples of the engine run (default 200)")
    bs.add_argument("--workers", type=_positive_int, default=2, help="worker processes")
    bs.add_argument("--group-size", type=_positive_int, default=None,
                    help="samples sharing a person (default: the data default)")
    bt = bsub.add_parser("train-step", help="a ClothNet training step against the release's "
                         "dense loss")
    br = bsub.add_parser("reconstruct", help="the photo pipeline, seconds per person")
    bb = bsub.add_parser("batch", help="a batch of photos with broken ones among them: "
                         "failures reported, memory flat")
    for q, what in ((bt, "its SPLIT (default: val, else train)"),
                    (br, "the photos of its SPLIT (test)"),
                    (bb, "the photos of its SPLIT (test)")):
        q.add_argument("--data", default=None, metavar="DIR[:SPLIT]",
                       help=f"a synthetic data folder (default: render a few samples); {what}")
    br.add_argument("--n", type=_positive_int, default=None, help="photos (default 8)")
    bb.add_argument("--n", type=_positive_int, default=None, help="photos (default 200)")
    bt.add_argument("--batch", type=_positive_int, default=8, help="batch")
    bt.add_argument("--steps", type=_positive_int, default=3, help="timed steps of ours")
    for q in (bt, br):
        q.add_argument("--threads", type=_positive_int, default=None, help="CPU threads")

    t = sub.add_parser("train", help="train a model (cloth-model: the garment decoders; "
                       "clothnet: the image regressor, also under torchrun; gender-head: "
                       "refit a trained ClothNet's gender head on frozen features; "
                       "code-heads: refit its code heads on synthetic true codes, not in "
                       "the paper)")
    # one subcommand each, with only the options it reads: an option of another (say
    # `train cloth-model --lr`) is refused by argparse instead of ignored without a word
    tsub = t.add_subparsers(dest="what", required=True, metavar="WHAT")
    tc = tsub.add_parser("cloth-model", help="train the garment decoders on Anny")
    tn = tsub.add_parser("clothnet", help="train the image regressor (also under torchrun)")
    tg = tsub.add_parser("gender-head", help="refit a trained ClothNet's gender head on "
                         "frozen features")
    th = tsub.add_parser("code-heads", help="refit a trained ClothNet's code heads on "
                         "synthetic true codes (not in the paper)")
    for q in (tc, tn):
        q.add_argument("-o", "--out", type=_out_path, required=True,
                       help="model / run folder (resumes what is there)")
    for q in (tg, th):
        q.add_argument("-o", "--out", type=_out_path, required=True,
                       help="output folder (its clothnet.pt and record are replaced)")
    for q, default in ((tc, "0"), (tn, "the --config file's, else 0")):
        q.add_argument("--seed", type=_non_negative_int, default=None,
                       help=f"seed (default {default})")
    tc.add_argument("--garments", default=",".join(_GARMENTS),
                    help="comma-separated: the decoders to train")
    tc.add_argument("--steps", type=_positive_int, default=None,
                    help="override the training steps (the coat's extension stage in "
                         "proportion)")
    tc.add_argument("--n-garments", type=_int_at_least(2, "an integer >= 2"), default=None,
                    help="override the number of training garments per type (the coat's "
                         "extension stage in proportion)")
    tc.add_argument("--no-extension", action="store_true",
                    help="skip the extension stage (the coat's short sleeves)")
    tc.add_argument("--widths", choices=["narrow", "official"], default="narrow")
    tc.add_argument("--lambda-z", type=_finite_float, default=None,
                    help="override the Gaussian prior weight on the codes")
    tn.add_argument("--steps", type=_positive_int, default=None,
                    help="stop after this many steps")
    tn.add_argument("--config", default=None, help="a .toml or .json settings file")
    tn.add_argument("--data", action="append", default=None, metavar="NAME:DIR[:SPLIT]",
                    help="a training set (synthetic, coco, deepfashion2); repeatable; "
                         "replaces the config's")
    tn.add_argument("--backbone", choices=["efficientnet_lite0", "resnet50"], default=None)
    tn.add_argument("--backbone-weights", default=None, metavar="PTH",
                    help="torchvision's ImageNet resnet50 weights, the release's start for "
                         "--backbone resnet50 (nothing downloads them)")
    tn.add_argument("--no-pretrained", action="store_true",
                    help="start the backbone from random weights")
    tn.add_argument("--epochs", type=_positive_int, default=None)
    tn.add_argument("--batch-size", type=_positive_int, default=None, help="global batch")
    tn.add_argument("--lr", type=_finite_float, default=None)
    tn.add_argument("--precision", choices=["fp32", "bf16", "amp"], default=None)
    tn.add_argument("--device", choices=["auto", "cpu", "cuda"], default=None)
    tn.add_argument("--init", default=None, help="weights to start from")
    tn.add_argument("--body-model", choices=["anny", "smpl"], default=None)
    tn.add_argument("--cloth-model", "--cloth-model-name", dest="cloth_model",
                    choices=["auto", "clothwild", "smplicit"], default=None,
                    help="the frozen cloth model of the loss (--cloth-model-name: its "
                         "earlier name)")
    tn.add_argument("--smpl-dir", default=None)
    tn.add_argument("--smplicit-dir", default=None)
    tn.add_argument("--workers", type=_non_negative_int, default=None,
                    help="data-loader workers (0: in the training process)")
    for q in (tg, th):
        q.add_argument("--init", default=None, help="the trained ClothNet weights")
        q.add_argument("--data", action="append", default=None, metavar="NAME:DIR[:SPLIT]",
                       help="the people to fit on" + (" (synthetic: the true codes)"
                                                      if q is th else ""))
        q.add_argument("--limit", type=_positive_int, default=None,
                       help="use the first N samples of --data")
        q.add_argument("--workers", type=_non_negative_int, default=None,
                       help="data-loader workers for the features (default 1)")
    tg.add_argument("--val", default=None, metavar="[NAME:]DIR[:SPLIT]",
                    help="held-out people for the accuracy before and after (split "
                         "default: val)")
    th.add_argument("--val", default=None, metavar="[NAME:]DIR[:SPLIT]",
                    help="held-out people that choose l2 and score the codes (split "
                         "default: val)")
    th.add_argument("--garments", default=",".join(_GARMENTS),
                    help="comma-separated: the heads to refit")
    th.add_argument("--l2", type=_number_in(0.0), action="append", default=None,
                    help="a candidate ridge penalty (repeatable; default 1e-3 .. 10)")
    th.add_argument("--blend", type=_number_in(0.0, 1.0), default=None,
                    help="weight of the ridge head against the trained one (default 1)")
    for q in (tn, tg, th):
        q.add_argument("--threads", type=_positive_int, default=None, help="CPU threads")

    s = sub.add_parser("synth", help="generate synthetic training data (the synthetic "
                       "loader's COCO-style files plus 3D ground truth); resumes")
    s.add_argument("--n", type=_positive_int, required=True,
                   help="number of samples (indices 0..n-1)")
    s.add_argument("-o", "--out", type=_out_path, required=True, help="data set folder")
    s.add_argument("--seed", type=_non_negative_int, default=0, help="data set seed (>= 0)")
    s.add_argument("--split", choices=["train", "val", "test"], default="train")
    s.add_argument("--workers", type=_positive_int, default=1,
                   help="worker processes (1: this process)")
    s.add_argument("--preview", default=None,
                   help="also write a PNG sheet of the first samples with their overlays")
    s.add_argument("--height", type=_positive_int, default=256)
    s.add_argument("--width", type=_positive_int, default=192)
    s.add_argument("--group-size", type=_positive_int, default=None,
                   help="samples sharing one person (default 4)")

    e = sub.add_parser("eval", help="evaluate a model (prints figures, ends with one JSON "
                       "line)")
    # one subcommand each, with only the options it reads (an option of another is refused
    # by argparse instead of ignored)
    esub = e.add_subparsers(dest="what", required=True, metavar="WHAT")
    evals = {what: esub.add_parser(what, help=text) for what, text in (
        ("clothnet", "existence, gender, BCC"),
        ("reconstruct", "aligned CD of the photo pipeline and its baselines (synthetic "
                        "data, or 3DPW with --data pw3d:DIR:test and the SMPL files)"),
        ("report", "both, written as RESULTS.md + results.json + cd.png into -o"),
        ("bodynet", "the body fit alone, its keypoint errors (synthetic data or 3DPW)"))}

    def eopt(whats: str, *names: str, **options: Any) -> None:
        for what in whats.split():
            evals[what].add_argument(*names, **options)

    every, nets, runs = "clothnet reconstruct report bodynet", "clothnet reconstruct report", \
        "reconstruct report"  # all; those that read ClothNet; those that reconstruct photos

    eopt(every, "--data", "--benchmark", dest="data", required=True,
         metavar="[NAME:]DIR[:SPLIT]",
         help="data set (default name synthetic, split test); --benchmark is the "
              "same")
    eopt(nets, "--weights", default=None,
         help="a clothnet.pt, a training run's checkpoints/last.pt or a release "
              "snapshot (default: the shipped weights)")
    eopt(every, "--limit", type=_positive_int, default=None, help="evaluate the first N people")
    eopt(nets, "--resolution", type=_resolution, default=None,
         help="decoding grid resolution")
    eopt("clothnet report", "--batch-size", type=_positive_int, default=8)
    eopt(runs, "--methods", default=None,
         help="comma-separated methods (default "
              "clothwild,mean_garments,body_only,smplicit_fits; on 3DPW, which has "
              "no parsing for the fits, the first three); also the diagnostics "
              "clothwild_true_garments: ClothNet's codes for the garments the "
              "true parsing shows; true_codes: the true garments with their true "
              "codes, the ceiling given the body fit (synthetic data); "
              "smplicit_release_fits: the codes fitted by SMPLicit's own fitting "
              "framework (the release's settings) to the true parsing")
    eopt(nets, "--existence-threshold", type=_number_in(0.0, 1.0), default=EXISTENCE_THRESHOLD,
         help="existence score above which ClothNet's garments count as present "
              "(reconstructed, scored; default 0.25, the release's; the reports "
              "before 2026-12-24 used 0.5)")
    eopt("report", "--recon-limit", type=_positive_int, default=None,
         help="photos for the reconstruction part (default --limit)")
    eopt(runs, "--every-photo", action="store_true",
         help="evaluate every photo (default: the first photo "
              "of each synthetic person, so that the photos are independent "
              "people; in the report also for the ablation variants)")
    eopt("clothnet", "--one-per-person", action="store_true",
         help="score only the first sample of each synthetic person, so "
              "that --limit counts distinct people (default: every sample)")
    eopt(runs, "--records", default=None, metavar="FILE",
         help="keep each evaluated photo's scores in this JSON "
              "file and reuse those it holds (resume a run, or extend it to a larger "
              "--limit; the settings must match)")
    eopt(runs, "--baselines-from", default=None, metavar="FILE",
         help="take the scores of the methods that read no "
              "ClothNet codes (mean_garments, body_only, smplicit_fits, true_codes) "
              "from an earlier run's records whose ClothNet differs only in its code "
              "heads (each photo's body fit is checked against them); only the "
              "other methods are run")
    eopt(runs, "--seconds-from", default=None, metavar="FILE",
         help="the seconds per image of the methods this "
              "records file scores are its medians (a timing run with the same "
              "settings, on fewer photos of an idle machine), not this run's")
    eopt("report", "-o", "--out", type=_out_path, default="reports", help="output folder")
    eopt("report", "--ablation", action="append", default=[], metavar="NAME=WEIGHTS",
         help="a Table 4 variant's clothnet.pt (NAME: silhouette, "
              "densepose+silhouette, densepose, without_regulariser); repeatable")
    eopt("report", "--ablation-limit", type=_positive_int, default=None,
         help="people for each ablation variant (default --limit)")
    eopt("report", "--ablation-results", default=None, metavar="RESULTS_JSON",
         help="take the ablation variants' scores from an earlier report's "
              "results.json instead of evaluating --ablation weights (their "
              "trainings take hours); the report says where they come from")
    eopt("report", "--ablation-fidelity", action="append", default=[], metavar="FILE",
         help="the output of `eval clothnet --weights A --baseline B "
              "--garment-fidelity`, A and B two ablation variants' weights: their "
              "garments compared in 3D on the synthetic ground truth, a table under "
              "the ablation claims (repeatable: one comparison each)")
    eopt("report", "--clothnet-results", default=None, metavar="FILE",
         help="take the ClothNet part's scores from an earlier `eval "
              "clothnet` (its output) or report (its output or results.json) of "
              "the same weights instead of evaluating them again (half an hour on "
              "the whole test split), and its garment fidelity table where it has "
              "one; the report says where they come from")
    eopt("report", "--pw3d", default=None, metavar="DIR[:SPLIT]",
         help="also the paper's CD on 3DPW (the SMPL files through "
              "--smpl-dir), a section of its own, with the same ClothNet and "
              "--body-model / --cloth-model as the photo pipeline (the release's "
              "SMPL + SMPLicit setup with its snapshot: run eval reconstruct "
              "--data pw3d:DIR on its own)")
    eopt("report", "--pw3d-records", default=None, metavar="FILE",
         help="--records for the 3DPW part")
    eopt("reconstruct report bodynet", "--pw3d-list", default=None, metavar="3DPW_test.json",
         help="3DPW: the release's list of "
              "person-frames "
              "(its preprocessed COCO-style file: boxes, camera-frame SMPL "
              "parameters, every 25th annotation), so that they are the paper's "
              "(default: clothwild's, every 25th frame of each sequence)")
    eopt(runs, "--pw3d-pose2pose", default=None, metavar="3DPW_test_Pose2Pose.json",
         help="3DPW: the release's Pose2Pose bodies of that "
              "list instead of BodyNet, as the release (needs --pw3d-list and "
              "--body-model smpl)")
    eopt("report", "--notes", default=None, metavar="FILE",
         help="Markdown appended to the report under Notes")
    eopt(every, "--threads", type=_positive_int, default=None,
         help="CPU threads of the network and decoding (default: torch's, one per "
              "core; give 1 when another job shares the cores: two jobs that each "
              "use every core slow each other several times over)")
    eopt("clothnet", "--label-fit", type=_positive_int, default=None, metavar="STEPS",
         help="also fit the codes to each person's own labels with the "
              "training loss for STEPS Adam steps and report that BCC, the "
              "ceiling of a regressor of the loss (a diagnostic: it reads the "
              "test labels; 1.5-2 s per person for 60 steps)")
    eopt("clothnet", "--garment-fidelity", action="store_true",
         help="synthetic data: also decode ClothNet's codes, the "
              "true ones and the mean garment's for every garment each person "
              "wears and report how far ClothNet's garments lie from the true ones "
              "against the mean garment, one sample per person (a diagnostic; "
              "about 1.5 s a person)")
    eopt("clothnet", "--baseline", default=None, metavar="WEIGHTS",
         help="also score these weights (a clothnet.pt or release "
              "snapshot) on the same people and report the differences with "
              "their paired bootstrap errors (doubles the time; with "
              "--garment-fidelity, their garments' distances to the true ones too)")
    eopt(nets, "--no-gender-tta", action="store_true",
         help="score the gender of the plain crop only, as the "
              "paper (default: averaged over the photo pipeline's 6 views, with "
              "the plain crop's accuracy beside it)")
    eopt("bodynet", "--fit", action="append", default=[], metavar="KEY=VALUE",
         help="a body fit setting (a FitConfig field, e.g. lr=0.04); "
              "repeatable")
    eopt(every, "--body-model", choices=["anny", "smpl"], default="anny")
    eopt(nets, "--cloth-model", choices=["auto", "clothwild", "smplicit"], default="auto")
    eopt(every, "--smpl-dir", default=None)
    eopt(nets, "--smplicit-dir", default=None)

    v = sub.add_parser("render", help="render pictures")
    v.add_argument("what", choices=["garments"])
    v.add_argument("-o", "--out", type=_out_path, required=True, help="PNG file")
    v.add_argument("--model", default=None, help="cloth model folder (default: shipped)")
    v.add_argument("--resolution", type=_resolution, default=96, help="decoding grid resolution")
    v.add_argument("--samples", type=_positive_int, default=3,
                   help="random latent samples per type")
    v.add_argument("--seed", type=_non_negative_int, default=0)
    return p


_GARMENTS = ("uppercloth", "coat", "pants", "skirts", "shoes")


def _name_list(text: str, flag: str) -> list[str]:
    """A comma-separated ``flag`` value as its names; none at all is an error (``,`` and
    the empty string were read as "all")."""
    names = [n.strip() for n in text.split(",") if n.strip()]
    if not names:
        raise ValueError(f"{flag} {text!r}: expected a comma-separated list of names")
    return names


def _garment_list(text: str) -> tuple[str, ...]:
    from clothwild.names import check_garment

    return tuple(check_garment(g) for g in _name_list(text, "--garments"))


def _run_train_clothnet(args: argparse.Namespace) -> int:
    from dataclasses import replace

    from clothwild.train.loop import ClothNetTrainConfig, load_train_config, train_clothnet

    config = load_train_config(args.config) if args.config else ClothNetTrainConfig()
    flags = {"backbone": args.backbone, "epochs": args.epochs, "batch_size": args.batch_size,
             "lr": args.lr, "precision": args.precision, "device": args.device,
             "num_workers": args.workers, "threads": args.threads, "init": args.init,
             "body_model": args.body_model, "cloth_model": args.cloth_model,
             "smpl_dir": args.smpl_dir, "smplicit_dir": args.smplicit_dir,
             "seed": args.seed, "max_steps": args.steps,
             "backbone_weights": args.backbone_weights,
             "pretrained": False if args.no_pretrained else None}
    if args.data:
        from clothwild.train.loop import DataSource

        flags["data"] = tuple(DataSource.parse(d) for d in args.data)
    config = replace(config, **{k: v for k, v in flags.items() if v is not None})
    result = train_clothnet(config, args.out, progress=True)
    if not result.main:  # under torchrun the main process reports (and wrote the weights)
        return 0
    terms = ", ".join(f"{k} {v:.4g}" for k, v in result.last.items())
    print(f"trained {result.steps} steps ({result.steps - result.resumed_from} now, "
          f"{result.images_per_s:.2f} images/s); last loss: {terms or 'n/a'}")
    print(f"weights in {Path(args.out) / 'clothnet.pt'}")
    return 0


def _head_refit_data(args: argparse.Namespace, what: str, data_hint: str) -> str:
    """The one ``--data`` of ``train gender-head`` / ``code-heads`` (``--init`` too must be
    given), or ``ValueError`` naming what is missing."""
    if not args.init:
        raise ValueError(f"train {what} needs --init (the trained ClothNet weights)")
    if not args.data or len(args.data) != 1:
        raise ValueError(f"train {what} needs one --data {data_hint}")
    return args.data[0]


def _run_train_gender_head(args: argparse.Namespace) -> int:
    from clothwild.train.heads import GenderHeadConfig, gender_head_run

    data = _head_refit_data(args, "gender-head", "NAME:DIR[:SPLIT] (the people to fit on)")
    config = GenderHeadConfig(limit=args.limit,
                              workers=1 if args.workers is None else args.workers)
    summary = gender_head_run(args.init, data, args.out, config, val=args.val,
                              threads=args.threads)
    print(f"gender head refit on {summary['people']} people: train accuracy "
          f"{summary['train_acc_before']:.3f} -> {summary['train_acc_after']:.3f}"
          + ("" if args.val is None else f"; held-out {summary['val_acc_before']:.3f} -> "
             f"{summary['val_acc_after']:.3f} ({summary['val_people']} people)"))
    print(f"weights in {summary['weights']}")
    return 0


def _run_train_code_heads(args: argparse.Namespace) -> int:
    from clothwild.train.heads import CodeHeadConfig, code_heads_run

    data = _head_refit_data(args, "code-heads", "synthetic:DIR[:SPLIT] (the people to fit "
                            "on, written with their garments' codes)")
    defaults = CodeHeadConfig()
    config = CodeHeadConfig(l2=tuple(args.l2) if args.l2 else defaults.l2,
                            blend=defaults.blend if args.blend is None else args.blend,
                            garments=tuple(_name_list(args.garments, "--garments")),
                            limit=args.limit,
                            workers=1 if args.workers is None else args.workers)
    summary = code_heads_run(args.init, data, args.out, config, val=args.val,
                             threads=args.threads)
    for g, e in summary["garments"].items():
        line = f"{g}: {e['train_people']} people, l2 {e['l2']:g}"
        if e["before"] is not None:
            b, a = e["before"], e["after"]
            line += (f"; held-out ({e['val_people']}): code error {b['mse']:.3f} -> "
                     f"{a['mse']:.3f}, correlation {b['correlation']:.2f} -> "
                     f"{a['correlation']:.2f}, spread {b['spread']:.2f} -> {a['spread']:.2f}")
        print(line)
    for g in summary.get("kept", []):  # a refit of nothing read as done
        print(f"{g}: kept as it was (fewer than {config.min_people} of the training people "
              "wear it)")
    print(f"weights in {summary['weights']}")
    return 0


def _eval_source(text: str, default_split: str = "test", option: str = "--data"
                 ) -> tuple[str, str, str]:
    """``[NAME:]DIR[:SPLIT]`` as ``(NAME, DIR, SPLIT)`` (synthetic, ``default_split``)."""
    from clothwild.eval.runs import parse_data_source

    return parse_data_source(text, default_split, option)


def _bench_source(text: str | None, default_split: str | None = "test"
                  ) -> tuple[str | None, str | None]:
    """``bench reconstruct|batch|train-step --data DIR[:SPLIT]`` -> ``(DIR, SPLIT)``
    (``None``: render; split ``default_split``, which may be ``None``: the benchmark's
    choice), read as :func:`_eval_source` reads it; the benchmarks take synthetic data
    only."""
    if text is None:
        return None, default_split
    name, root, split = _eval_source(text, default_split or "")
    if name != "synthetic":
        raise ValueError(f"--data {text!r}: the benchmarks read a synthetic data folder")
    return root, split or default_split


def _gender_tta(args: argparse.Namespace) -> Any:
    """The views the gender is read over (``None`` with ``--no-gender-tta``)."""
    from clothwild.net.tta import GenderTTA

    return None if args.no_gender_tta else GenderTTA()


def _eval_settings(args: argparse.Namespace) -> Any:
    """The ``eval`` options as :class:`clothwild.eval.runs.EvalSettings`."""
    from clothwild.eval.runs import EvalSettings

    # eval reconstruct has no --batch-size: only the ClothNet part batches people
    return EvalSettings(weights=args.weights, resolution=args.resolution,
                        batch_size=getattr(args, "batch_size", EvalSettings.batch_size),
                        existence_threshold=args.existence_threshold,
                        gender_tta=not args.no_gender_tta, body_model=args.body_model,
                        cloth_model=args.cloth_model, smpl_dir=args.smpl_dir,
                        smplicit_dir=args.smplicit_dir)


def _method_list(args: argparse.Namespace) -> list[str] | None:
    """``--methods`` as a list, or ``None`` when not given."""
    if args.methods is None:
        return None
    return _name_list(args.methods, "--methods")


def _run_eval_reconstruct(args: argparse.Namespace) -> int:
    from clothwild.eval.runs import reconstruction_scores
    from clothwild.io.markdown import plus_minus

    name, _, _ = _eval_source(args.data)
    split, result = reconstruction_scores(
        args.data, _eval_settings(args), args.limit, _method_list(args),
        every_photo=args.every_photo, records=args.records,
        baselines_from=args.baselines_from, seconds_from=args.seconds_from,
        pw3d_list=args.pw3d_list, pw3d_pose2pose=args.pw3d_pose2pose)
    if name == "pw3d":
        what = f"3DPW {split}, {result['people']} person-frames ({result['failures']} failed)"
    else:
        what = (f"synthetic {split} split, {result['people']} photos ({result['failures']} "
                f"failed; {result['photos_skipped']} more photos of the people scored "
                "left out: one photo a person)")
    print(f"aligned Chamfer distance (means over the photos, as the release), {what}:")
    for m, r in result["methods"].items():
        cd = "n/a" if r["cd_mm"] is None else f"{r['cd_mm']:.1f} mm"
        md = "n/a" if r["cd_median_mm"] is None else f"{r['cd_median_mm']:.1f} mm"
        sc = "n/a" if r["surface_cd_mm"] is None else f"{r['surface_cd_mm']:.1f} mm"
        sp = "n/a" if r["s_per_image"] is None else f"{r['s_per_image']:.2f} s"
        print(f"  {m:<23} CD {cd:>9} (median {md:>9})   surface CD {sc:>9}   {sp}/image")
    timing = result.get("seconds_source")
    if timing is not None:
        print(f"  seconds of {', '.join(timing['methods'])}: medians of {timing['records']} "
              f"({timing['people']} photos with a result), not this run's")
    for m, r in result["methods"].items():
        if r.get("bcc_per_photo") is not None:
            print(f"  {m:<23} BCC {r['bcc_per_photo']:.3f} per photo, as the release averages "
                  f"it{plus_minus(r.get('bcc_per_photo_stderr'))} (pooled over the points "
                  f"{r['bcc']:.3f}{plus_minus(r.get('bcc_stderr'))})")
    cw = result["methods"].get("clothwild", {})
    for m, d in cw.get("cd_paired_difference_mm", {}).items():
        se = cw["cd_paired_stderr"].get(m)
        if d is not None:
            print(f"  clothwild - {m}: CD {d:+.2f}"
                  + ("" if se is None else f" +- {se:.2f}") + " mm (paired, same photos)")
    fit = result.get("bodynet", {})
    if fit.get("pa_mpjpe_mm") is not None:
        px = fit.get("keypoint_px")
        print(f"  the body fit ({fit['people']} people): PA-MPJPE median "
              f"{fit['pa_mpjpe_mm']:.1f} mm (mean {fit['pa_mpjpe_mean_mm']:.1f}, "
              f"{100 * fit['share_over_100mm']:.0f}% at 100 mm or more)"
              + ("" if px is None else f", 2D keypoints {px:.2f} px"))
    for e in result["breakdown"]:  # the same means on groups of the photos
        means = ", ".join(f"{m} {v:.1f}" for m, v in e["cd_mm"].items())
        diffs = "".join(f"; clothwild - {m} {d:+.1f}{plus_minus(e['stderr'][m], 1)}"
                        for m, d in e["difference_mm"].items())
        n = e["people"]
        print(f"  {e['group']} ({n} photo{'' if n == 1 else 's'}): {means} mm{diffs}")
    for e in result.get("bcc_breakdown", []):  # BCC (upper / lower / non-cloth) likewise
        cats = {m: "/".join(f"{v:.3f}" if v is not None else "n/a" for v in c.values())
                for m, c in e["bcc_per_category"].items()}
        scores = ", ".join(f"{m} {v:.3f} ({cats[m]})" if v is not None else f"{m} n/a"
                           for m, v in e["bcc"].items())
        diffs = "".join(f"; clothwild - {m} {d:+.3f}{plus_minus(e['stderr'][m])}"
                        for m, d in e["difference"].items())
        n = e["people"]
        print(f"  BCC {e['group']} ({n} {'person' if n == 1 else 'people'}): {scores}{diffs}")
    print(_strict_json(result))
    # people counts the photos (3DPW: person-frames) that failed too
    return _no_result_status(result["people"] - result["failures"], result["failures"],
                             args.data)


def _strict_json(doc: object) -> str:
    """An evaluation's final line as strict JSON: a figure that came out NaN or infinite (a
    standard error of one photo, say) as ``null``, as the benchmarks write theirs
    (:func:`clothwild.bench.json_line`); Python's ``NaN`` is refused by strict readers."""
    from clothwild.bench import json_line

    return json_line(doc)


def _no_result_status(scored: int, failed: int, data: str) -> int:
    """Exit status 1, and why on stderr, where every photo of an evaluation failed
    (``failed`` of them, ``scored`` with a result): its scores are all ``n/a``, nothing was
    measured, and a script must not read it as a run that was; 0 otherwise. A records
    file keeps what was tried, as for any run."""
    if failed and not scored:
        print(f"clothwild: error: {data}: none of the {failed} photo"
              f"{'' if failed == 1 else 's'} gave a result (no person box, no person "
              "the detector finds, or too few landmarks to fit): nothing was scored",
              file=sys.stderr)
        return 1
    return 0


def _run_eval_bodynet(args: argparse.Namespace) -> int:
    from clothwild.eval.bodynet import fit_config_overrides
    from clothwild.eval.runs import bodynet_scores

    name, split, r = bodynet_scores(args.data, fit_config_overrides(args.fit), args.limit,
                                    body_model=args.body_model, smpl_dir=args.smpl_dir,
                                    pw3d_list=args.pw3d_list)
    if name == "pw3d":  # the fit's PA-MPJPE on the 24 SMPL joints
        fit = ("no fits" if not r["people"] else
               f"PA-MPJPE {r['pa_mpjpe_mm']:.1f} mm (median {r['pa_mpjpe_median_mm']:.1f}, "
               f"{100 * r['share_over_100mm']:.0f}% >= 100 mm) on the 24 SMPL joints")
        print(f"BodyNet fit, 3DPW {split}, true gender: {r['people']} person-frames, "
              f"{r['failures']} without a fit ({r['seconds_per_fit'] or 0:.2f} s per fit): "
              f"{fit}")
    else:
        def line(what: str, s: dict) -> str:
            if not s["people"]:
                return f"  {what:<16} nobody"
            return (f"  {what:<16} {s['people']:>4} people  PA-MPJPE {s['pa_mpjpe_mm']:.1f} "
                    f"mm (median {s['pa_mpjpe_median_mm']:.1f}, "
                    f"{100 * s['share_over_100mm']:.0f}% >= 100 mm)  2D "
                    f"{s['keypoint_px']:.2f} px (median)")

        print(f"BodyNet fit, synthetic {split} split, first photo of each person, true "
              f"gender ({r['failures']} without a fit; {r['seconds_per_fit'] or 0:.2f} s per "
              "fit):")
        print(line("all", r))
        print(line("cut by the frame", r["truncated"]))
        print(line("the others", r["not_truncated"]))
    print(_strict_json(r))
    return _no_result_status(r["people"], r["failures"], args.data)  # people: the fits


def _ablation_weights(items: list[str]) -> dict[str, str]:
    """``--ablation NAME=WEIGHTS`` values -> ``{name: path}`` (each name once; the names
    and files are checked by :func:`clothwild.eval.runs.make_report`)."""
    out: dict[str, str] = {}
    for item in items:
        name, sep, path = item.partition("=")
        if not sep or not name or not path:
            raise ValueError(f"--ablation {item!r}: expected NAME=WEIGHTS")
        if name in out:
            raise ValueError(f"--ablation: {name} given twice")
        out[name] = path
    return out


def _run_eval_report(args: argparse.Namespace) -> int:
    from clothwild.eval.runs import ReportConfig, make_report

    methods = _method_list(args)
    config = ReportConfig(
        data=args.data, out=args.out, limit=args.limit, recon_limit=args.recon_limit,
        ablation_limit=args.ablation_limit,
        methods=None if methods is None else tuple(methods), every_photo=args.every_photo,
        records=args.records, baselines_from=args.baselines_from,
        seconds_from=args.seconds_from, ablations=_ablation_weights(args.ablation),
        ablation_results=args.ablation_results, clothnet_results=args.clothnet_results,
        ablation_fidelity=tuple(args.ablation_fidelity),
        notes=_read_notes(args.notes), pw3d=args.pw3d, pw3d_records=args.pw3d_records,
        pw3d_list=args.pw3d_list, pw3d_pose2pose=args.pw3d_pose2pose)
    run = make_report(config, _eval_settings(args))
    print(f"report in {run.path}")
    print(_strict_json(run.doc))
    return 0


def _read_notes(path: str | None) -> str:
    """``--notes FILE``: its Markdown ("" without one)."""
    if path is None:
        return ""
    try:
        return Path(path).read_text().strip()
    except (OSError, UnicodeDecodeError) as e:
        raise ValueError(f"--notes {path}: expected a readable Markdown file ({e})") from e


def _run_eval(args: argparse.Namespace) -> int:
    if args.threads is None:
        return _run_eval_what(args)
    from clothwild.threads import torch_threads

    with torch_threads(args.threads):
        return _run_eval_what(args)


def _run_eval_what(args: argparse.Namespace) -> int:
    if args.what == "reconstruct":
        return _run_eval_reconstruct(args)
    if args.what == "report":
        return _run_eval_report(args)
    if args.what == "bodynet":
        return _run_eval_bodynet(args)
    from clothwild.eval.runs import clothnet_run

    run = clothnet_run(args.data, _eval_settings(args), args.limit,
                       label_fit_steps=args.label_fit, one_per_person=args.one_per_person,
                       garment_fidelity=args.garment_fidelity, baseline=args.baseline)
    print(run.summary())
    print(_strict_json(run.doc))
    return 0


def _timing_table(timings: dict[str, float]) -> str:
    order = ("load", "models", "detection", "clothnet", "bodynet", "decoding", "marching_cubes",
             "smoothing", "posing", "total", "export")
    rows = [(k, timings[k]) for k in order if k in timings]
    rows += [(k, v) for k, v in timings.items() if k not in order]
    if "total" in timings and "export" in timings:  # the reconstruction, then its files
        rows.append(("end to end", timings["total"] + timings["export"]))
    return "\n".join(f"  {k:<15} {v:7.3f} s" for k, v in rows)


def _run_photo(args: argparse.Namespace) -> int:
    from clothwild.io.image import load_image
    from clothwild.photo import (
        Pipeline,
        PipelineConfig,
        check_box_overlaps_image,
        parse_bbox,
        read_detections,
    )
    from clothwild.recon.pipeline import ReconConfig

    batch = Path(args.image).is_dir() or Path(args.image).suffix.lower() == ".txt"
    t_read = time.perf_counter()
    image = None if batch else load_image(args.image)  # bad images fail before any model
    t_read = time.perf_counter() - t_read
    from clothwild.io.atomic import check_writable_folder

    check_writable_folder(args.out, "-o")  # a file, or under one: before any model
    if batch and (args.detections or args.pose2pose):  # one photo's boxes or body
        raise ValueError(f"{'--detections' if args.detections else '--pose2pose'} applies "
                         "to one photo (its boxes or body), not to a folder or list of them")
    if args.min_score is not None and not args.detections:
        raise ValueError("--min-score applies to the boxes of --detections")
    boxes = [(parse_bbox(b, "--bbox"), f"--bbox {b!r}") for b in args.bbox or []]
    if args.detections:
        boxes += [(b, f"{args.detections}: person box {i}")
                  for i, b in enumerate(read_detections(args.detections, args.min_score))]
    for box, where in boxes if image is not None else ():  # all before the first person
        check_box_overlaps_image(box, image.shape[1], image.shape[0], f"{args.image}: {where}:")
    boxes = [b for b, _ in boxes]
    config = PipelineConfig(
        body_model=args.body_model, cloth_model=args.cloth_model, clothnet=args.clothnet,
        smpl_dir=args.smpl_dir, smplicit_dir=args.smplicit_dir,
        existence_threshold=args.existence_threshold,
        shoes_need_seen_feet=not args.keep_unseen_shoes,
        gender_tta=_gender_tta(args),
        recon=ReconConfig(resolution=args.resolution,
                          precision="bf16" if args.fast else "fp32",
                          smooth_volume=args.smooth_volume is not False))
    pipe = Pipeline(config)
    if batch:
        from clothwild.batch import reconstruct_batch

        try:
            summary = reconstruct_batch(pipe, args.image, args.out, boxes or None,
                                        report=lambda line: print(line, file=sys.stderr))
        finally:
            pipe.close()
        c = summary.counts
        print(f"{c['done']} reconstructed, {c['skipped']} already done, {c['failed']} "
              f"failed; summary in {Path(args.out) / 'summary.json'}")
        return 1 if c["failed"] else 0
    try:
        if args.pose2pose and len(boxes) != 1:
            raise ValueError("--pose2pose needs exactly one --bbox (the box it was made for)")
        from clothwild.bodynet.landmarks import NoPersonError

        try:  # the photo is loaded already: name it here
            results = ([pipe.reconstruct(image)] if not boxes
                       else [pipe.reconstruct(image, b, pose2pose=args.pose2pose)
                             for b in boxes])
        except NoPersonError as err:
            raise NoPersonError(f"{args.image}: {err}") from None
        for key in ("load", "total"):  # the file's decoding, read before any model, counts
            # as Pipeline.reconstruct(path) counts it: the first person's
            results[0].timings[key] = results[0].timings.get(key, 0.0) + t_read
        from clothwild.photo import save_people

        out = Path(args.out)
        save_people(results, out)
        for i, r in enumerate(results):
            folder = out if len(results) == 1 else out / f"person{i}"
            present = ", ".join(f"{g} {s:.2f}" for g, s in r.existence.items())
            print(f"person {i}: {r.gender}; existence {present}")
            print(f"  garments: {', '.join(r.garments) or 'none'}; files in {folder}")
            print(_timing_table(r.timings))
    finally:
        pipe.close()
    return 0


def _pairs(items: list[str], flag: str) -> list[tuple[str, str]]:
    out = []
    for item in items:
        key, sep, value = item.partition("=")
        if not sep or not key or not value:
            raise ValueError(f"{flag} {item!r}: expected KEY=VALUE")
        out.append((key.strip(), value.strip()))
    return out


def _number(text: str, flag: str) -> float:
    """A finite number of a ``NAME=VALUE`` flag (:func:`_finite_float`'s rule)."""
    try:
        return _finite_float(text)
    except argparse.ArgumentTypeError as err:
        raise ValueError(f"{flag}: {err}") from None


def _run_edit(args: argparse.Namespace) -> int:
    from clothwild.api import reconstruct_from_params
    from clothwild.edit import Edit, edit_params
    from clothwild.io.params import load_params
    from clothwild.names import check_garment

    params = load_params(args.params)
    controls: dict[str, dict[str, float]] = {}
    for key, value in _pairs(args.control, "--control"):
        garment, dot, name = key.partition(".")
        if not dot:
            raise ValueError(f"--control {key!r}: expected GARMENT.NAME=VALUE")
        controls.setdefault(garment, {})[name] = _number(value, "--control")
    bones = {}
    for name, value in _pairs(args.bone, "--bone"):
        bones[name] = [_number(v, "--bone") for v in value.split(",")]
    swap = {}
    for g, path in _pairs(args.swap, "--swap"):
        g = check_garment(g)
        swap[g] = load_params(path)
        have = swap[g].garments.get(g)
        if have is None or not have.exists:
            raise ValueError(f"--swap {g}={path}: that reconstruction has no {g}")
    edit = Edit(
        gender=args.gender,
        shape={k: _number(v, "--shape") for k, v in _pairs(args.shape, "--shape")},
        pose_from=args.pose_from, bones=bones, controls=controls, swap=swap,
        add=tuple(args.add), remove=tuple(args.remove))
    new = edit_params(params, edit, smpl_dir=args.smpl_dir, cloth_model=args.cloth_model)
    recon = reconstruct_from_params(new, args.out, cloth_model=args.cloth_model,
                                    smpl_dir=args.smpl_dir, smplicit_dir=args.smplicit_dir,
                                    config=_mesh_options(args, new))
    print(f"edited reconstruction ({', '.join(recon.garments) or 'no garments'}) in "
          f"{args.out}")
    return 0


def _run_animate(args: argparse.Namespace) -> int:
    from clothwild.edit import animate
    from clothwild.io.params import load_params

    files = animate(args.params, args.motion, args.out, frames_obj=args.frames,
                    cloth_model=args.cloth_model, smpl_dir=args.smpl_dir,
                    smplicit_dir=args.smplicit_dir,
                    config=_mesh_options(args, load_params(args.params)))
    doc = json.loads(files["motion.json"])
    print(f"animated {doc['frames']} frame{'' if doc['frames'] == 1 else 's'} at "
          f"{doc['fps']:g} fps: "
          f"{Path(args.out) / 'motion.glb'}")
    return 0


def _run_train(args: argparse.Namespace) -> int:
    if args.what == "clothnet":
        return _run_train_clothnet(args)
    if args.what == "gender-head":
        return _run_train_gender_head(args)
    if args.what == "code-heads":
        return _run_train_code_heads(args)

    from clothwild.api import load_body_model
    from clothwild.cloth.train import cloth_train_config, train_cloth_model

    garments = _garment_list(args.garments)
    configs = {g: cloth_train_config(g, widths=args.widths, seed=args.seed or 0,
                                     steps=args.steps, n_garments=args.n_garments,
                                     extension=not args.no_extension, lambda_z=args.lambda_z)
               for g in garments}
    summary = train_cloth_model(load_body_model("anny"), Path(args.out), garments, configs)
    for g in garments:
        m = summary.get(g)
        if m is None:
            print(f"{g}: {Path(args.out) / f'{g}.pt'} exists, kept (remove it to train {g} "
                  "again)")
            continue
        print(f"{g}: train L1 {m['train_l1_mm']:.2f} mm, Lipschitz {m['lipschitz']:.3g}, "
              f"{m['train_seconds']:.0f} s")
    print(f"model in {args.out}")
    return 0


def _run_render(args: argparse.Namespace) -> int:
    from clothwild.cloth.preview import render_garment_grid

    render_garment_grid(args.out, folder=args.model, resolution=args.resolution,
                        samples=args.samples, seed=args.seed)
    print(f"wrote {args.out}")
    return 0


def _mesh_options(args: argparse.Namespace, params: Any) -> Any:
    """The mesh settings ``params`` records (``clothwild.api.mesh_config``), with those the
    command line gives instead (``--resolution``, ``--[no-]fast``, ``--[no-]smooth-volume``,
    ``--dense``)."""
    from clothwild.api import mesh_config

    return mesh_config(params, resolution=args.resolution, fast=getattr(args, "fast", None),
                       smooth_volume=args.smooth_volume, dense=getattr(args, "dense", False))


def _run_reconstruct(args: argparse.Namespace) -> int:
    from clothwild.api import reconstruct_from_params

    garments = None
    if args.garments is not None:
        garments = _name_list(args.garments, "--garments")
    config = _mesh_options(args, args.params)  # the file is named in its errors
    recon = reconstruct_from_params(
        args.params, args.out, garments=garments, gender=args.gender,
        smpl_dir=args.smpl_dir, smplicit_dir=args.smplicit_dir,
        cloth_model=args.cloth_model, config=config,
    )
    names = ", ".join(g + ("" if len(r.posed[1]) else " (empty)")
                      for g, r in recon.garments.items()) or "no garments"
    print(f"wrote {args.out}: body + {names} "
          f"({recon.timings['total']:.2f} s wall clock; stage seconds summed over the "
          "workers: "
          + ", ".join(f"{k} {v:.3f}" for k, v in recon.timings.items() if k != "total") + ")")
    return 0


def _synth_config(height: int, width: int, group_size: int | None):
    from dataclasses import replace

    from clothwild.synth import RenderConfig, SceneConfig, SynthConfig

    scene = SceneConfig() if group_size is None else replace(SceneConfig(),
                                                             group_size=group_size)
    return SynthConfig(scene=scene, render=RenderConfig(height=height, width=width))


def _run_synth(args: argparse.Namespace) -> int:
    from tqdm import tqdm

    from clothwild.synth import generate

    config = _synth_config(args.height, args.width, args.group_size)
    bars = []  # drawn with the first sample: a refused input shows no bar

    def progress(k: int) -> None:
        if not bars:
            bars.append(tqdm(total=args.n, unit="sample", desc=f"synth {args.split}"))
        bars[0].update(k)

    try:
        summary = generate(args.out, args.n, seed=args.seed, split=args.split,
                           workers=args.workers, config=config, progress=progress,
                           preview=args.preview)
    finally:
        for bar in bars:
            bar.close()
    print(f"wrote {summary.generated} samples ({summary.skipped} already there) to "
          f"{args.out} in {summary.seconds:.1f} s; annotations {summary.annotations}")
    if args.preview:
        print(f"wrote {args.preview}")
    return 0


def _run_bench(args: argparse.Namespace) -> int:
    from clothwild.bench import json_line

    if args.name == "decode":
        from clothwild.bench.decode import DecodeBenchConfig, run_decode_bench

        cfg = DecodeBenchConfig(resolution=args.resolution, reference=not args.skip_reference,
                                repeats=args.repeats, fit_steps=args.fit_steps,
                                cloth_model=args.cloth_model)
        result = run_decode_bench(cfg, report=print)
        print(json_line(result, sort_keys=True))
        return 0
    if args.name == "cloth-model":
        from clothwild.bench.cloth_model import run_cloth_model_bench, run_width_comparison

        if args.compare_widths:
            given = [o for o, v in (("--model", args.model), ("--garments", args.garments),
                                    ("--fit-prior", args.fit_prior),
                                    ("--write-card", args.write_card or None),
                                    ("--heldout", args.heldout))
                     if v is not None]
            if given:  # the comparison trains its own two networks: they were ignored
                raise ValueError(f"--compare-widths takes none of {', '.join(given)}")
            run_width_comparison()
        else:
            garments = None if args.garments is None else _garment_list(args.garments)
            extra = {k: v for k, v in (("fit_prior", args.fit_prior),
                                       ("n_heldout", args.heldout)) if v is not None}
            result = run_cloth_model_bench(args.model, garments=garments,
                                           write_card=args.write_card, **extra)
            if args.write_card:
                print(f"wrote {result['model_card']}")
        return 0
    if args.name == "synth":
        from clothwild.synth.bench import SynthBenchConfig, run_synth_bench

        cfg = SynthBenchConfig(n=args.n or 200, workers=args.workers,
                               synth=_synth_config(256, 192, args.group_size))
        result = run_synth_bench(cfg, report=print)
        print(json_line(result, sort_keys=True))
        return 0
    if args.name == "batch":
        from clothwild.bench.batch import bench_batch

        data, split = _bench_source(args.data)
        result = bench_batch(data, n=args.n or 200, split=split)
        print(f"batch of {result['images']} photos ({result['bad']} broken): "
              f"{result['done']} reconstructed, {result['failed']} reported in "
              f"{result['seconds']:.0f} s; peak RSS {result['peak_rss_single_mb']:.0f} MB "
              f"after one photo, {result['peak_rss_batch_mb']:.0f} MB after all "
              f"({result['rss_ratio']:.2f}x); no person found in {result['no_person']} good "
              f"photos ({result['no_person_alone']} alone); every other good photo "
              f"reconstructed: "
              f"{result['all_good_reconstructed']}, every broken one reported: "
              f"{result['all_bad_reported']}")
        for line in result["unexpected_failures"]:
            print(f"  unexpected failure: {line}")
        print(json_line(result, sort_keys=True))
        return 0
    if args.name == "reconstruct":
        from clothwild.bench.reconstruct import bench_reconstruct

        data, split = _bench_source(args.data)
        result = bench_reconstruct(data, n=args.n or 8, threads=args.threads, split=split)
        print(f"photo pipeline, {result['people']} people, {result['threads']} thread(s): "
              f"median {result['median_s_per_person']:.2f} s per person "
              f"({result['median_s_without_export']:.2f} s without writing outputs)")
        print(_timing_table(result["stages"]))
        print("  (BodyNet's fit runs beside the decoding: those two stages overlap)")
        print(json_line(result, sort_keys=True))
        return 0
    if args.name == "train-step":
        from clothwild.train.bench import run_train_step_bench

        data, split = _bench_source(args.data, None)  # no split: its val split, else train
        result = run_train_step_bench(data, batch=args.batch, steps=args.steps,
                                      threads=args.threads, split=split)
        print(json_line(result, sort_keys=True))
        return 0
    raise ValueError(f"unknown benchmark {args.name!r}")


class _Terminated(KeyboardInterrupt):
    """A SIGTERM, unwound like Ctrl-C."""

    def __init__(self, signum: int) -> None:
        super().__init__(f"signal {signum}")
        self.signum = signum


def _os_error(err: OSError) -> str:
    """``PATH: reason`` for an error of the operating system (its message otherwise)."""
    import errno

    if err.filename is None or not err.strerror:
        return str(err)
    other = f" -> {err.filename2}" if err.filename2 is not None else ""
    hint = {errno.ENOTDIR: " (a file is in the way of a folder)",
            errno.EEXIST: " (expected a folder, found a file)",
            errno.EISDIR: " (expected a file, found a folder)"}.get(err.errno, "")
    return f"{err.filename}{other}: {err.strerror}{hint}"


def _terminate(signum: int, frame: object) -> None:
    """SIGTERM handler: unwind like Ctrl-C so atomic writes remove their temporary files."""
    raise _Terminated(signum)


def _end_by_signal(signum: int) -> None:
    """End the process by ``signum`` with its default action, as Python itself ends on an
    uncaught KeyboardInterrupt: the caller (a shell, a script's ``wait``) sees the process
    was interrupted, so a loop around it stops. Where the signal does not end it (not
    POSIX), it returns and the caller exits with ``128 + signum``."""
    import os
    import signal

    if os.name != "posix":
        return
    sys.stdout.flush()
    sys.stderr.flush()
    signal.signal(signum, signal.SIG_DFL)
    os.kill(os.getpid(), signum)


def _error_text(err: BaseException) -> str:
    """An error's message for the user: a data-loader worker's error carries the worker's
    whole traceback in its message (torch re-raises it so); only the original message is
    kept."""
    text = str(err)
    marker = "\nOriginal Traceback (most recent call last):"
    if marker not in text:
        return text
    lines = text.split(marker, 1)[1].splitlines()
    cls = type(err)
    for i in range(len(lines) - 1, -1, -1):  # the traceback's last "[module.]Name: message"
        for head in (f"{cls.__module__}.{cls.__qualname__}: ", f"{cls.__name__}: "):
            if lines[i].startswith(head):
                return "\n".join([lines[i][len(head):], *lines[i + 1:]]).strip()
    return lines[-1].strip() if lines else text


def run() -> None:
    """The ``clothwild`` program: :func:`main` on ``sys.argv``, then exit with its status;
    interrupted (Ctrl-C, SIGTERM), it ends by that signal once the interrupted work has
    unwound (temporary files removed, workers stopped)."""
    raise SystemExit(main(end_by_signal=True))


def main(argv: Sequence[str] | None = None, *, end_by_signal: bool = False) -> int:
    """Entry point of the ``clothwild`` command: the exit status (0 done, 2 bad input,
    ``128 + signal`` interrupted: 130 for Ctrl-C, 143 for SIGTERM). ``end_by_signal``
    (:func:`run`): interrupted, end the process by the signal instead of returning."""
    import signal
    import threading

    if threading.current_thread() is not threading.main_thread():
        return _main(argv, end_by_signal)
    before = signal.signal(signal.SIGTERM, _terminate)
    try:
        return _main(argv, end_by_signal)
    finally:  # a caller of main() in its own process keeps its handler
        signal.signal(signal.SIGTERM, before)


#: Below this grid the garments of the commands that make meshes break up into sheets and
#: fragments (seen at 32; the evaluations warn below the cloth model's own grid instead).
COARSE_GRID = 64


def _warn_coarse_grid(args: argparse.Namespace) -> None:
    """A warning where ``--resolution`` asks for meshes coarser than :data:`COARSE_GRID`."""
    res = getattr(args, "resolution", None)
    if (args.command in ("reconstruct", "reconstruct-params", "edit", "animate", "render")
            and isinstance(res, int) and res < COARSE_GRID):
        logging.getLogger("clothwild").warning(
            "--resolution %d: below %d the garments break up into sheets and fragments (a "
            "quick look only; the default grids are 128)", res, COARSE_GRID)


def _main(argv: Sequence[str] | None, end_by_signal: bool) -> int:
    """:func:`main` with its SIGTERM handler in place."""
    import signal

    parser = _build_parser()
    try:
        args, extra = parser.parse_known_args(argv)
        if extra:  # refused by the (sub)command they were given to, with its usage line
            _innermost(parser, args).error(f"unrecognized arguments: {' '.join(extra)}")
    except SystemExit as done:  # --help, or a usage error argparse has printed
        return 0 if done.code is None else done.code if isinstance(done.code, int) else 2
    logging.basicConfig(level=logging.INFO if args.verbose else logging.WARNING,
                        format="%(levelname)s %(name)s: %(message)s")
    from clothwild.errors import ClothwildError

    _warn_coarse_grid(args)
    try:
        if args.command == "reconstruct-params":
            return _run_reconstruct(args)
        if args.command == "reconstruct":
            return _run_photo(args)
        if args.command == "edit":
            return _run_edit(args)
        if args.command == "animate":
            return _run_animate(args)
        if args.command == "demo":
            from clothwild.photo import demo_image_path

            return _run_photo(_build_parser().parse_args(
                ["reconstruct", str(demo_image_path()), "-o", args.out]))
        if args.command == "train":
            return _run_train(args)
        if args.command == "eval":
            return _run_eval(args)
        if args.command == "render":
            return _run_render(args)
        if args.command == "synth":
            return _run_synth(args)
        return _run_bench(args)
    except (FileNotFoundError, ClothwildError, ValueError, ImportError,
            FloatingPointError) as err:  # the last: a training whose loss became NaN
        print(f"clothwild: error: {_error_text(err)}", file=sys.stderr)
        return 2
    except OSError as err:  # an output under a regular file, no permission, disk full...
        print(f"clothwild: error: {_os_error(err)}", file=sys.stderr)
        return 2
    except KeyboardInterrupt as err:
        print("clothwild: interrupted", file=sys.stderr)
        signum = err.signum if isinstance(err, _Terminated) else int(signal.SIGINT)
        if end_by_signal:
            _end_by_signal(signum)
        return 128 + signum
