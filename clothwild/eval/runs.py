"""The evaluation runs behind ``clothwild eval``, the report's among them, as a Python API.

The CLI parses its options into these settings and calls these functions; a Python user
does the same without it::

    from clothwild.eval.runs import EvalSettings, ReportConfig, make_report

    run = make_report(ReportConfig(data="data/synth:test", out="reports",
                                   recon_limit=500), EvalSettings())
    run.path      # reports/RESULTS.md (results.json and cd.png beside it)

* :class:`EvalSettings`: how the evaluated photos are reconstructed and scored (ClothNet's
  weights, grid resolution, existence threshold, gender views, body and cloth model);
* :func:`clothnet_scores`, :func:`reconstruction_scores`, :func:`pw3d_scores`: the
  ClothNet part (existence, gender, BCC; :func:`clothnet_run` with the options of ``eval
  clothnet``: a data source, garment fidelity, a baseline), the photo pipeline's aligned
  CD and BCC against its baselines on synthetic data or, given ``pw3d:DIR``, the paper's
  CD on 3DPW (through :func:`pw3d_scores`; paper Sec. 6.3, Table 1);
* :func:`bodynet_scores`: the body fit alone (``eval bodynet``), on synthetic data or
  3DPW;
* :class:`ReportConfig` and :func:`make_report`: all of them (and the Table 4 variants),
  written as one report by :func:`clothwild.eval.report.write_report`, with the commands
  that reproduce every number. Every input is checked before the first photo is scored
  (the whole report takes hours), and a report is written whole or not at all.
"""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from clothwild.names import EXISTENCE_THRESHOLD, check_licensed_folders, check_model_choice

__all__ = ["ClothNetRun", "EvalSettings", "ReportConfig", "ReportRun", "bodynet_scores",
           "check_pw3d_bodies", "clothnet_run", "clothnet_scores", "make_report",
           "parse_data_source", "pw3d_scores", "pw3d_source", "reconstruction_scores"]

PathLike = str | os.PathLike[str]


def parse_data_source(text: str, default_split: str = "test", option: str = "--data"
                      ) -> tuple[str, str, str]:
    """``[NAME:]DIR[:SPLIT]`` as ``(NAME, DIR, SPLIT)`` (name ``synthetic`` and split
    ``default_split`` when left out); ``option`` names the input in the error."""
    from clothwild.data import DATASETS

    if isinstance(text, os.PathLike):  # a folder of the default name and split
        text = os.fspath(text)
    if not isinstance(text, str):
        raise ValueError(f"{option}: expected [NAME:]DIR[:SPLIT] (a string), got {text!r:.60}")
    from clothwild.data.files import split_spec

    parts = split_spec(text)  # a Windows drive stays with its folder
    named = len(parts) > 1 and parts[0] in DATASETS
    name = parts.pop(0) if named else "synthetic"
    if not parts or len(parts) > 2 or not all(parts):
        raise ValueError(f"{option} {text!r}: expected [NAME:]DIR[:SPLIT]")
    if (not named and len(parts) == 2 and not os.path.exists(parts[0])
            and os.path.isdir(parts[1])):
        # "nope:DIR" reads as folder "nope", split "DIR": name what was likely meant
        raise ValueError(f"{option} {text!r}: {parts[0]!r} is no data-set name (expected "
                         f"one of {', '.join(DATASETS)}) and no folder")
    return name, parts[0], parts[1] if len(parts) == 2 else default_split


@dataclass(frozen=True)
class EvalSettings:
    """How an evaluation reconstructs and scores its photos (the ``eval`` options).

    Attributes:
        weights: A ``clothnet.pt`` or release snapshot (``None``: the shipped weights).
        resolution: Decoding grid resolution (``None``: the cloth model's own).
        batch_size: People per ClothNet call (the ClothNet part).
        existence_threshold: Existence score above which ClothNet's garments count as
            present (default the release's 0.25, paper Sec. 3.3).
        gender_tta: Read the gender over several views of the crop
            (:class:`clothwild.net.tta.GenderTTA`); ``False``: the plain crop.
        body_model, cloth_model, smpl_dir, smplicit_dir: The body and cloth models of the
            photo pipeline on 3DPW and of the ClothNet part (synthetic data is Anny's).
    """

    weights: str | None = None
    resolution: int | None = None
    batch_size: int = 8
    existence_threshold: float = EXISTENCE_THRESHOLD
    gender_tta: bool = True
    body_model: str = "anny"
    cloth_model: str = "auto"
    smpl_dir: str | None = None
    smplicit_dir: str | None = None

    def __post_init__(self) -> None:
        from clothwild.recon.pipeline import ReconConfig

        ReconConfig(resolution=self.resolution)  # an integer >= its minimum, or None
        b = self.batch_size
        if isinstance(b, bool) or not isinstance(b, int) or b < 1:
            raise ValueError(f"batch_size: expected a positive integer, got {b!r}")
        check_model_choice(self.existence_threshold, self.body_model, self.cloth_model)
        if not isinstance(self.gender_tta, bool):
            raise ValueError(f"gender_tta: expected True or False, got {self.gender_tta!r}")
        for name in ("weights", "smpl_dir", "smplicit_dir"):
            v = getattr(self, name)
            if v is not None and not isinstance(v, str | os.PathLike):
                raise ValueError(f"{name}: expected a path or None, got {v!r:.60}")
        # the SMPL folder is also 3DPW's ground truth's, read with any body model
        check_licensed_folders(self.body_model, self.cloth_model, self.smpl_dir,
                               self.smplicit_dir, smpl_for_ground_truth=True)

    def views(self) -> Any:
        """The :class:`~clothwild.net.tta.GenderTTA` views (``None``: the plain crop)."""
        from clothwild.net.tta import GenderTTA

        return GenderTTA() if self.gender_tta else None

    def weights_sha256(self, weights: str | None = None) -> str:
        """The SHA-256 of ``weights`` (default :attr:`weights`, else the shipped file)."""
        from clothwild.net.shipped import SHIPPED_CLOTHNET_DIR, WEIGHTS_FILE, clothnet_sha256

        weights = weights or self.weights
        try:
            return clothnet_sha256(weights)
        except OSError as e:
            path = Path(weights) if weights else SHIPPED_CLOTHNET_DIR / WEIGHTS_FILE
            raise FileNotFoundError(f"{path}: expected a readable ClothNet weights file "
                                    f"(--weights; {e})") from e

    def clothnet(self) -> Any:
        """The ClothNet of :attr:`weights`."""
        from clothwild.net.shipped import load_default_clothnet
        from clothwild.train.loop import load_clothnet_weights

        return load_clothnet_weights(self.weights) if self.weights else load_default_clothnet()

    def pipeline(self, pw3d: bool = False) -> Any:
        """The photo pipeline these settings evaluate (``pw3d``: with their body and cloth
        models; synthetic data: Anny's defaults)."""
        from clothwild.photo import Pipeline
        from clothwild.recon.pipeline import ReconConfig

        models = (dict(body_model=self.body_model, cloth_model=self.cloth_model,
                       smpl_dir=self.smpl_dir if self.body_model == "smpl" else None,
                       smplicit_dir=self.smplicit_dir)
                  if pw3d else {})
        if not pw3d:  # the synthetic evaluations score BCC on these meshes
            from clothwild.eval.clothnet import _warn_coarse_grid

            _warn_coarse_grid(None, self.resolution)
        return Pipeline(clothnet=self.weights, recon=ReconConfig(resolution=self.resolution),
                        gender_tta=self.views(),
                        existence_threshold=self.existence_threshold, **models)


def clothnet_scores(net: Any, dataset: Any, name: str, body: Any, assets: Any,
                    settings: EvalSettings, limit: int | None, *, ceiling: bool = True,
                    label_fit_steps: int | None = None, one_per_person: bool = False,
                    weights: str | None = None, progress: bool = True
                    ) -> tuple[Any, dict[str, Any]]:
    """:func:`~clothwild.eval.clothnet.evaluate_clothnet` on the first ``limit`` people.

    Args:
        net, dataset, name, body, assets: The network, the people (of data set ``name``),
            the body model of their DensePose indices, the cloth model that decodes.
        settings: Batch, resolution, gender views, existence threshold.
        limit: People (samples, without ``one_per_person``).
        ceiling: On synthetic Anny data, also the BCC of the true garments (for reference).
        label_fit_steps: Also the BCC of codes fitted to the labels in that many steps.
        one_per_person: Each person's first sample only.
        weights: The file ``net`` came from, whose SHA-256 the scores record (default
            ``settings.weights``).
        progress: Progress bars.

    Returns:
        The :class:`~clothwild.eval.clothnet.ClothNetScores` and their JSON fields.
    """
    from clothwild.eval.clothnet import evaluate_clothnet, ground_truth_bcc
    from clothwild.eval.label_fit import LabelFitConfig

    fit = None if label_fit_steps is None else LabelFitConfig(label_fit_steps)
    scores = evaluate_clothnet(net, dataset, body, assets, batch_size=settings.batch_size,
                               resolution=settings.resolution, limit=limit,
                               progress=progress, label_fit=fit,
                               gender_tta=settings.views(), one_per_person=one_per_person,
                               existence_threshold=settings.existence_threshold)
    doc = scores.as_dict()
    doc["weights_sha256"] = settings.weights_sha256(weights)
    if ceiling and name == "synthetic" and body.name == "anny":
        counts = ground_truth_bcc(dataset, body, limit, one_per_person)
        doc["bcc_ground_truth_garments"] = counts.bcc()
        doc["bcc_ground_truth_per_category"] = counts.accuracy()
    return scores, doc


def check_limit(limit: Any, name: str = "limit") -> None:
    """``limit`` is None (everyone) or a positive integer (a negative one sliced off the
    last people, 0 scored nobody)."""
    if limit is not None and (isinstance(limit, bool) or not isinstance(limit, int)
                              or limit < 1):
        raise ValueError(f"{name}: expected a positive integer or None, got {limit!r}")


@dataclass
class ClothNetRun:
    """What :func:`clothnet_run` measured (``clothwild eval clothnet``).

    Attributes:
        name, root, split: The data set, its folder and split.
        scores: The :class:`~clothwild.eval.clothnet.ClothNetScores`.
        doc: Their JSON fields, with ``garment_fidelity``, ``baseline`` and ``paired``
            where asked for (what the command prints as its last line).
        baseline: The baseline weights compared against, if any.
    """

    name: str
    root: str
    split: str
    scores: Any
    doc: dict[str, Any]
    baseline: str | None = None

    def summary(self) -> str:
        """The figures as ``clothwild eval clothnet`` prints them (without the JSON line)."""
        from clothwild.io.markdown import plus_minus

        sc, doc = self.scores, self.doc

        def fmt(v: float | None) -> str:
            return "n/a" if v is None else f"{v:.3f}"

        def signed(v: float | None) -> str:
            return "n/a" if v is None else f"{v:+.3f}"

        lines = [f"{self.name} {self.split} at {self.root}: {sc.people} people "
                 f"({sc.distinct_people} distinct) in {sc.seconds:.1f} s",
                 f"  existence accuracy {fmt(sc.existence_acc)}  ("
                 + ", ".join(f"{g} {fmt(v)}" for g, v in sc.existence_per_garment.items())
                 + ")"]
        gender = f"  gender accuracy    {fmt(sc.gender_acc)} +- {fmt(sc.gender_stderr)}"
        if not (sc.gender_tta_views is None or sc.gender_acc is None
                or sc.gender_acc_plain is None):
            gender += (f"  (averaged over {sc.gender_tta_views} views; the plain crop "
                       f"{fmt(sc.gender_acc_plain)}, paired gain "
                       f"{sc.gender_acc - sc.gender_acc_plain:+.3f} +- "
                       f"{fmt(sc.gender_tta_gain_stderr)})")
        lines.append(gender)
        lines.append(f"  BCC                {fmt(sc.bcc)} +- {fmt(sc.bcc_stderr)}  ("
                     + ", ".join(f"{k} {fmt(v)}" for k, v in sc.bcc_per_category.items())
                     + ")")
        if sc.bcc_per_sample is not None:
            lines.append(f"  BCC per sample     {fmt(sc.bcc_per_sample)} +- "
                         f"{fmt(sc.bcc_per_sample_stderr)}  (each sample's accuracies "
                         "averaged, as the release's evaluation; the line above pools the "
                         "points)")
        if "bcc_ground_truth_garments" in doc:
            lines.append(f"  BCC of the true garments (for reference) "
                         f"{fmt(doc['bcc_ground_truth_garments'])}")
        if sc.label_fit_steps is not None:
            lines.append(f"  BCC with the true existence {fmt(sc.bcc_true_existence)}; codes "
                         f"fitted to the labels ({sc.label_fit_steps} steps) "
                         f"{fmt(sc.bcc_label_fit)} +- {fmt(sc.bcc_label_fit_stderr)}")
        for g, r in doc.get("garment_fidelity", {}).get("garments", {}).items():
            lines.append(f"  {g:<10} garment fidelity ({r['people']} people): ClothNet "
                         f"{r['clothnet_mm']:.1f} mm from the true garment, the mean garment "
                         f"{r['mean_garment_mm']:.1f} ({r['difference_mm']:+.1f}"
                         f"{plus_minus(r['stderr'], 1)}); code spread "
                         f"{fmt(r['code_spread'])}, correlation {fmt(r['code_correlation'])}")
            b = r.get("baseline")
            if b is not None and b["difference_mm"] is not None:
                lines.append(f"  {'':<10} against the baseline ({b['people']} people): "
                             f"{b['clothnet_mm']:.1f} mm against {b['baseline_mm']:.1f} "
                             f"({b['difference_mm']:+.1f}{plus_minus(b['stderr'], 1)}, "
                             f"closer for {100 * b['closer_share']:.0f}%); the baseline's "
                             f"code spread {fmt(b['baseline_code_spread'])}, correlation "
                             f"{fmt(b['baseline_code_correlation'])}")
        if "paired" in doc:
            b, paired = doc["baseline"], doc["paired"]
            lines.append(f"  baseline {self.baseline}: existence {fmt(b['existence_acc'])}, "
                         f"gender {fmt(b['gender_acc'])}, BCC {fmt(b['bcc'])}")
            lines.append(f"  minus the baseline (paired, same people): BCC "
                         f"{signed(paired['bcc_diff'])} +- {fmt(paired['bcc_diff_stderr'])}, "
                         f"gender {signed(paired['gender_diff'])} +- "
                         f"{fmt(paired['gender_diff_stderr'])}, existence "
                         f"{signed(paired['existence_diff'])}")
        return "\n".join(lines)


def clothnet_run(data: str, settings: EvalSettings, limit: int | None = None, *,
                 label_fit_steps: int | None = None, one_per_person: bool = False,
                 garment_fidelity: bool = False, baseline: PathLike | None = None,
                 progress: bool = True) -> ClothNetRun:
    """``clothwild eval clothnet``: ClothNet's existence, gender and BCC on a data set
    (:func:`clothnet_scores`), with the options of the command.

    Args:
        data: ``[NAME:]DIR[:SPLIT]`` (:func:`parse_data_source`; default split test).
        settings: The weights, batch, resolution, gender views, threshold, body and cloth
            models (SMPL's folder for the real data sets' DensePose indices).
        limit: People (samples, without ``one_per_person``).
        label_fit_steps: Also the BCC of codes fitted to the labels in that many steps.
        one_per_person: Each person's first sample only.
        garment_fidelity: Also how far ClothNet's garments lie from the true ones and from
            the mean garment (synthetic data: it needs the true codes); with ``baseline``,
            also the baseline's garments, paired person by person.
        baseline: Other ClothNet weights scored on the same people, and the paired
            differences (``doc["baseline"]``, ``doc["paired"]``; with
            ``garment_fidelity`` each garment's ``"baseline"`` entry too).
        progress: Progress bars.

    Raises:
        FileNotFoundError: If ``baseline`` is no file (checked before anything runs).
        ValueError: If ``garment_fidelity`` is asked for on data without the true codes.
    """
    from clothwild.api import load_body_model, load_cloth_assets
    from clothwild.data import load_dataset
    from clothwild.train.loop import load_clothnet_weights

    name, root, split = parse_data_source(data)
    check_limit(limit)
    if baseline is not None and not Path(baseline).is_file():
        raise FileNotFoundError(f"--baseline: {baseline}: no such weights file")
    if garment_fidelity and name != "synthetic":
        raise ValueError("--garment-fidelity needs the true codes: a synthetic data set")
    body = load_body_model(settings.body_model, smpl_dir=settings.smpl_dir)
    assets = load_cloth_assets(settings.cloth_model, body, smplicit_dir=settings.smplicit_dir)
    net = settings.clothnet()
    base_net = None if baseline is None else load_clothnet_weights(baseline).eval()
    dataset = load_dataset(name, root, split, augment=False)
    scores, doc = clothnet_scores(net, dataset, name, body, assets, settings, limit,
                                  label_fit_steps=label_fit_steps,
                                  one_per_person=one_per_person, progress=progress)
    if settings.weights:  # which file these are (a report matches ablation variants by it)
        doc["weights"] = str(settings.weights)
    if garment_fidelity:
        from clothwild.eval.garment_fidelity import garment_fidelity as fidelity

        doc["garment_fidelity"] = fidelity(net, dataset, body, assets, limit=limit,
                                           progress=progress, baseline=base_net)
    if base_net is not None:
        from clothwild.eval.clothnet import compare_clothnet

        base, doc["baseline"] = clothnet_scores(base_net, dataset, name, body, assets,
                                                settings, limit, ceiling=False,
                                                one_per_person=one_per_person,
                                                weights=str(baseline), progress=progress)
        doc["baseline"]["weights"] = str(baseline)
        doc["paired"] = compare_clothnet(scores, base)
    return ClothNetRun(name, root, split, scores, doc,
                       None if baseline is None else str(baseline))


def reconstruction_scores(data: str, settings: EvalSettings, limit: int | None,
                          methods: Sequence[str] | None = None, *, every_photo: bool = False,
                          records: PathLike | None = None,
                          baselines_from: PathLike | None = None,
                          seconds_from: PathLike | None = None, what: str = "reconstruct",
                          progress: bool = True, pw3d_list: PathLike | None = None,
                          pw3d_pose2pose: PathLike | None = None
                          ) -> tuple[str, dict[str, Any]]:
    """The aligned CD (and BCC) of the photo pipeline and its baselines: on a synthetic
    data folder ``data`` (``DIR[:SPLIT]``;
    :func:`~clothwild.eval.reconstruct.evaluate_reconstruction`), or on 3DPW
    (``pw3d:DIR[:SPLIT]``; :func:`pw3d_scores`, the paper's Table 1).

    Args:
        data: The folder and split (default test).
        settings: The pipeline's settings.
        limit: Photos (people, one photo each, without ``every_photo``).
        methods: Methods to score (default
            :data:`~clothwild.eval.reconstruct.METHODS`; on 3DPW, which has no parsing
            for the fits, :data:`~clothwild.eval.pw3d.PW3D_METHODS`).
        every_photo: Every photo instead of each person's first (synthetic data).
        records, baselines_from, seconds_from: Records to keep and resume; earlier records
            of the code-free methods; a timing run's records for the seconds (the last two
            synthetic data only).
        what: The command named in the error for data without 3D ground truth.
        progress: A progress bar.
        pw3d_list, pw3d_pose2pose: 3DPW only: the release's person list and its Pose2Pose
            bodies (:func:`pw3d_scores`).

    Returns:
        The split and the result (``failures`` counts the photos without a result; where
        every photo failed, the scores are all ``None``).

    Raises:
        ValueError: For data without 3D ground truth, settings that are no
            :class:`EvalSettings`, or an option the data do not take.
    """
    from clothwild.eval.reconstruct import METHODS, check_methods, evaluate_reconstruction

    if not isinstance(settings, EvalSettings):
        raise ValueError(f"settings: expected an EvalSettings, got {settings!r:.60}")
    name, root, split = parse_data_source(data)
    check_limit(limit)
    if name == "pw3d":
        from clothwild.eval.pw3d import PW3D_METHODS, check_pw3d_methods

        for given, flag, why in ((baselines_from, "--baselines-from",
                                  " (its baselines include the fits, which 3DPW cannot run)"),
                                 (seconds_from, "--seconds-from", ""),
                                 (every_photo or None, "--every-photo",
                                  " (3DPW's person-frames are every 25th frame of each "
                                  "sequence)")):
            if given is not None:
                raise ValueError(f"{flag} applies to synthetic data{why}")
        chosen = check_pw3d_methods(methods or PW3D_METHODS)
        check_pw3d_bodies(settings, pw3d_list, pw3d_pose2pose)
        result = pw3d_scores(root, split, settings, chosen, limit, records,
                             pw3d_list=pw3d_list, pw3d_pose2pose=pw3d_pose2pose,
                             progress=progress)
        return split, result
    if pw3d_list is not None or pw3d_pose2pose is not None:
        raise ValueError("--pw3d-list and --pw3d-pose2pose apply to --data pw3d:DIR")
    if name != "synthetic":
        raise ValueError(f"eval {what} needs 3D ground truth: a synthetic data folder or "
                         "3DPW (pw3d:DIR)")
    if settings.body_model != "anny" or settings.cloth_model not in ("auto", "clothwild"):
        # the pipeline here is Anny's (settings.pipeline()): they were ignored
        raise ValueError("--body-model / --cloth-model apply to --data pw3d:DIR: the "
                         "synthetic photos are reconstructed with Anny and clothwild's "
                         "cloth model (their 3D ground truth is Anny's)")
    chosen = check_methods(methods or METHODS, "--methods")
    pipe = settings.pipeline()
    try:
        result = evaluate_reconstruction(root, split, limit, pipe, progress=progress,
                                         methods=tuple(chosen),
                                         one_per_person=not every_photo,
                                         records=records, baselines=baselines_from,
                                         seconds=seconds_from)
    finally:
        pipe.close()
    return split, result


def bodynet_scores(data: str, fit: Any = None, limit: int | None = None, *,
                   body_model: str = "anny", smpl_dir: PathLike | None = None,
                   pw3d_list: PathLike | None = None, progress: bool = True
                   ) -> tuple[str, str, dict[str, Any]]:
    """``clothwild eval bodynet``: the body fit alone against 3D ground truth, on a
    synthetic data folder (``DIR[:SPLIT]``, Anny's keypoints;
    :func:`~clothwild.eval.bodynet.evaluate_bodynet`) or on 3DPW (``pw3d:DIR[:SPLIT]``,
    the 24 SMPL joints; :func:`~clothwild.eval.pw3d.evaluate_pw3d_bodynet`), with a
    pipeline of ``body_model`` made and closed here.

    Args:
        data: The data and split (default test).
        fit: The fit's :class:`~clothwild.bodynet.fit.FitConfig` (default: the
            pipeline's).
        limit: People (default: all).
        body_model, smpl_dir: The body model fitted (3DPW only: the synthetic people are
            Anny's).
        pw3d_list: 3DPW only: the release's person list.
        progress: A progress bar.

    Returns:
        ``(data name, split, result)``.

    Raises:
        ValueError: For data without 3D ground truth, or an option the data do not take.
    """
    from clothwild.bodynet.fit import FitConfig
    from clothwild.photo import Pipeline

    config = fit or FitConfig()
    name, root, split = parse_data_source(data)
    check_limit(limit)
    if name == "pw3d":
        from clothwild.eval.pw3d import evaluate_pw3d_bodynet

        with Pipeline(fit=config, body_model=body_model,
                      smpl_dir=smpl_dir if body_model == "smpl" else None) as pipe:
            return name, split, evaluate_pw3d_bodynet(
                root, split, limit, pipe, config, smpl_dir=smpl_dir, release_list=pw3d_list,
                progress=progress)
    if body_model != "anny" or smpl_dir is not None:  # the synthetic people are Anny's:
        raise ValueError("--body-model and --smpl-dir apply to --data pw3d:DIR (the "
                         "synthetic people are Anny's)")  # they were ignored there
    if pw3d_list is not None:
        raise ValueError("--pw3d-list applies to --data pw3d:DIR")
    if name != "synthetic":
        raise ValueError("eval bodynet needs 3D ground truth: a synthetic data folder or "
                         "3DPW (pw3d:DIR)")
    from clothwild.eval.bodynet import evaluate_bodynet

    with Pipeline(fit=config) as pipe:
        return name, split, evaluate_bodynet(root, split, limit, pipe, config,
                                             progress=progress)


def check_pw3d_bodies(settings: EvalSettings, pw3d_list: PathLike | None,
                      pw3d_pose2pose: PathLike | None) -> None:
    """The release's Pose2Pose bodies need its list and the SMPL body model."""
    if pw3d_pose2pose is not None and pw3d_list is None:
        raise ValueError("--pw3d-pose2pose: the release's Pose2Pose bodies are keyed by the "
                         "annotations of its list; give --pw3d-list too")
    if pw3d_pose2pose is not None and settings.body_model != "smpl":
        raise ValueError("--pw3d-pose2pose: the release's Pose2Pose bodies are SMPL's; give "
                         "--body-model smpl")


def pw3d_source(text: str, smpl_dir: PathLike | None, list_path: PathLike | None = None
                ) -> tuple[str, str]:
    """``DIR[:SPLIT]`` of 3DPW as ``(DIR, SPLIT)``, the folder and the SMPL files its
    ground truth needs checked (before a report's hours of synthetic work)."""
    from clothwild.data.files import split_spec
    from clothwild.eval.pw3d import open_pw3d

    parts = split_spec(text) if isinstance(text, str) else []
    root, split = (parts + [""])[:2] if len(parts) in (1, 2) else ("", "")
    if not root or (len(parts) == 2 and not split):
        raise ValueError(f"--pw3d {text!r}: expected DIR[:SPLIT]")
    split = split or "test"
    open_pw3d(root, split, smpl_dir, list_path)
    return root, split


def pw3d_scores(root: PathLike, split: str, settings: EvalSettings,
                methods: Sequence[str] | None = None, limit: int | None = None,
                records: PathLike | None = None, *,
                pw3d_list: PathLike | None = None, pw3d_pose2pose: PathLike | None = None,
                progress: bool = True) -> dict[str, Any]:
    """:func:`clothwild.eval.pw3d.evaluate_pw3d` (the paper's CD against 3DPW's clothed
    templates) with the photo pipeline of ``settings`` and its body and cloth models
    (``methods`` default :data:`~clothwild.eval.pw3d.PW3D_METHODS`)."""
    from clothwild.eval.pw3d import PW3D_METHODS, evaluate_pw3d

    pipe = settings.pipeline(pw3d=True)
    try:
        return evaluate_pw3d(root, split, limit, pipe, smpl_dir=settings.smpl_dir,
                             methods=tuple(methods or PW3D_METHODS), records=records,
                             progress=progress,
                             release_list=pw3d_list, pose2pose=pw3d_pose2pose)
    finally:
        pipe.close()


@dataclass(frozen=True)
class ReportConfig:
    """What :func:`make_report` evaluates and where it writes (the ``eval report`` options).

    Attributes:
        data: The synthetic benchmark, ``DIR[:SPLIT]`` (default split test).
        out: Output folder (``RESULTS.md``, ``results.json``, ``cd.png``).
        limit: People of the ClothNet part (``None``: all).
        recon_limit: Photos of the reconstruction part (default ``limit``).
        ablation_limit: People of each ablation variant (default ``limit``).
        methods: Reconstruction methods (default
            :data:`~clothwild.eval.reconstruct.METHODS`).
        every_photo: Every photo instead of each person's first (also for the variants).
        records, baselines_from, seconds_from: As :func:`reconstruction_scores`.
        ablations: Table 4 variant (:data:`~clothwild.eval.report.ABLATIONS` names) -> its
            ``clothnet.pt``, scored on the same people.
        ablation_results: An earlier report's ``results.json`` to read the variants'
            scores from instead (their trainings take hours).
        clothnet_results: An earlier ``eval clothnet`` output or report of the same
            weights to read the ClothNet part (and its garment fidelity) from.
        ablation_fidelity: ``eval clothnet --weights A --baseline B --garment-fidelity``
            outputs, A and B two of the variants' weights in each: their garments
            compared in 3D (:func:`~clothwild.eval.report.read_ablation_fidelity`), a
            table each under the ablation claims.
        notes: Markdown appended under Notes.
        pw3d: 3DPW's ``DIR[:SPLIT]``: also the paper's CD there, a section of its own (of
            the ``methods`` 3DPW runs; all of its own where none are).
        pw3d_records, pw3d_list, pw3d_pose2pose: The 3DPW part's records, the release's
            list of person-frames, the release's Pose2Pose bodies.
    """

    data: str
    out: PathLike = "reports"
    limit: int | None = None
    recon_limit: int | None = None
    ablation_limit: int | None = None
    methods: tuple[str, ...] | None = None
    every_photo: bool = False
    records: str | None = None
    baselines_from: str | None = None
    seconds_from: str | None = None
    ablations: Mapping[str, PathLike] = field(default_factory=dict)
    ablation_results: str | None = None
    clothnet_results: str | None = None
    ablation_fidelity: tuple[str, ...] = ()
    notes: str = ""
    pw3d: str | None = None
    pw3d_records: str | None = None
    pw3d_list: str | None = None
    pw3d_pose2pose: str | None = None

    def __post_init__(self) -> None:
        if not str(self.out):
            raise ValueError("ReportConfig.out: expected a folder, got an empty path")
        for name in ("limit", "recon_limit", "ablation_limit"):
            check_limit(getattr(self, name), f"ReportConfig.{name}")
        if isinstance(self.methods, str):
            raise ValueError(f"ReportConfig.methods: expected a tuple of names, got the "
                             f"string {self.methods!r}")
        if isinstance(self.ablation_fidelity, str):
            raise ValueError(f"ReportConfig.ablation_fidelity: expected a tuple of files, "
                             f"got the string {self.ablation_fidelity!r}")


@dataclass(frozen=True)
class ReportRun:
    """A written report: its ``RESULTS.md`` and the numbers in it.

    Attributes:
        path: ``RESULTS.md``.
        doc: ``{"clothnet", "reconstruct", "ablations", "garment_fidelity", "pw3d",
            "variants_in_3d"}``: the ClothNet scores, the reconstruction result, the
            variants' scores, the garment fidelity table, the 3DPW result and the
            variants' comparisons in 3D, a list (``None`` where not run).
    """

    path: Path
    doc: dict[str, Any]


def _check_ablations(ablations: Mapping[str, PathLike]) -> dict[str, Path]:
    """The variants' weights, each name one of Table 4's and each file there."""
    from clothwild.eval.report import ABLATIONS

    out: dict[str, Path] = {}
    for name, path in ablations.items():
        if name not in ABLATIONS:
            raise ValueError(f"--ablation {name!r}: expected one of {', '.join(ABLATIONS)}")
        if not Path(path).is_file():
            raise FileNotFoundError(f"--ablation {name}: {path}: no such weights file")
        out[name] = Path(path)
    return out


def _commands(config: ReportConfig, settings: EvalSettings, clothnet_doc: dict[str, Any],
              recon: dict[str, Any], methods: tuple[str, ...], fidelity_read: bool,
              pw3d_src: tuple[str, str] | None, ablations: dict[str, dict[str, Any]],
              in_3d: Sequence[dict[str, Any]] = ()) -> list[str]:
    """The commands that reproduce each number of the report, in the order it was made."""
    from clothwild.eval.report import ablation_commands, threshold_option

    lim = f" --limit {config.limit}" if config.limit else ""
    rlim = config.recon_limit or config.limit
    # the settings every command ran with (a run read back keeps its own command)
    weights = (f" --weights {settings.weights}" if settings.weights else "") \
        + (f" --resolution {settings.resolution}" if settings.resolution else "") \
        + ("" if settings.gender_tta else " --no-gender-tta")
    batch = (f" --batch-size {settings.batch_size}"
             if settings.batch_size != EvalSettings.batch_size else "")
    commands = ([f"# the ClothNet scores: read from {config.clothnet_results} "
                 "(--clothnet-results); measured there by"] if config.clothnet_results
                else [])
    # a run read back says which people it scored (one sample each) and what it measured
    single = (config.clothnet_results is not None and clothnet_doc.get("people") is not None
              and clothnet_doc.get("people") == clothnet_doc.get("distinct_people"))
    chosen = threshold_option({"existence_threshold": settings.existence_threshold})
    commands += [f"clothwild eval clothnet --data {config.data}{lim}{weights}{batch}"
                 + (" --one-per-person" if single else "")
                 + (" --garment-fidelity" if fidelity_read else "")
                 + threshold_option(clothnet_doc),
                 f"clothwild eval reconstruct --data {config.data}"
                 + (f" --limit {rlim}" if rlim else "") + weights + chosen
                 + (f" --methods {','.join(methods)}" if config.methods else "")
                 + (" --every-photo" if config.every_photo else "")
                 + (f" --records {config.records}" if config.records else "")
                 + (f" --baselines-from {config.baselines_from}" if config.baselines_from
                    else "")
                 + (f" --seconds-from {config.seconds_from}" if config.seconds_from else ""),
                 *_synth_command(config.data)]
    timing = recon.get("seconds_source")
    if timing is not None:  # the run that made the seconds' records
        commands.insert(-1, f"# the seconds: clothwild eval reconstruct --data {config.data} "
                            f"--limit {timing['photos']}{weights}{chosen}"
                            f" --methods {','.join(timing['run_methods'])}"
                            f" --records {timing['records']}")
    if pw3d_src is not None:
        from clothwild.eval.pw3d import PW3D_METHODS

        chosen_pw3d = _pw3d_methods(config, methods)
        options = (("--methods", None if chosen_pw3d == PW3D_METHODS
                    else ",".join(chosen_pw3d)),
                   ("--smpl-dir", settings.smpl_dir),
                   ("--smplicit-dir", settings.smplicit_dir),
                   ("--body-model", None if settings.body_model == "anny"
                    else settings.body_model),
                   ("--cloth-model", None if settings.cloth_model == "auto"
                    else settings.cloth_model),
                   ("--pw3d-list", config.pw3d_list), ("--pw3d-pose2pose",
                                                        config.pw3d_pose2pose),
                   ("--records", config.pw3d_records))
        commands.append(f"clothwild eval reconstruct --data pw3d:{pw3d_src[0]}:{pw3d_src[1]}"
                        + (f" --limit {rlim}" if rlim else "") + weights
                        + "".join(f" {flag} {value}" for flag, value in options if value))
    commands += ablation_commands(config.data, ablations, config.ablation_results,
                                  options=weights.replace(
                                      f" --weights {settings.weights}", "") + batch)
    for fid in in_3d:  # two variants' garments in 3D, an eval of its own each
        a, b = (ablations[fid[k]]["weights"] for k in ("variant", "baseline_variant"))
        commands += [f"# {fid['variant']} against {fid['baseline_variant']} in 3D: read from "
                     f"{fid['source']} (--ablation-fidelity); measured there by",
                     f"clothwild eval clothnet --data {config.data} --limit "
                     f"{fid['people']} --one-per-person --weights {a} --baseline {b} "
                     "--garment-fidelity" + threshold_option(fid)]
    return commands


def _pw3d_methods(config: ReportConfig, methods: tuple[str, ...]) -> tuple[str, ...]:
    """The 3DPW part's methods: those of ``--methods`` that 3DPW runs (it has no cloth
    parsing for SMPLicit's fits, no true codes for the diagnostics), else all of
    :data:`~clothwild.eval.pw3d.PW3D_METHODS`."""
    from clothwild.eval.pw3d import PW3D_METHODS

    chosen = tuple(m for m in methods if m in PW3D_METHODS) if config.methods else ()
    return chosen or PW3D_METHODS


def _synth_command(data: str) -> list[str]:
    """The comment that says how a synthetic split was made (its manifest's seed and
    split, its photo count), or nothing for other data or a folder without a manifest."""
    import json

    name, root, split = parse_data_source(data)
    manifest = Path(root) / f"synth_{split}.json"
    if name != "synthetic" or not manifest.is_file():
        return []
    try:
        doc = json.loads(manifest.read_text())
        seed = int(doc["seed"])
    except (OSError, ValueError, KeyError, TypeError):
        return []
    from clothwild.data.files import split_photos

    try:
        n = len(split_photos(root, split))
    except FileNotFoundError:
        return []
    return [f"# the synthetic {split} split ({root}) was made by: clothwild synth --n {n} "
            f"-o DIR --seed {seed} --split {split} (render settings: its synth_{split}.json)"]


def make_report(config: ReportConfig, settings: EvalSettings | None = None, *,
                progress: bool = True, warn: Any = None) -> ReportRun:
    """Evaluate (or read back) every part of the report and write it (``eval report``).

    The ClothNet part (existence, gender, BCC; :func:`clothnet_scores`) and its garment
    fidelity table, the Table 4 variants (:func:`~clothwild.eval.ablation.evaluate_ablations`),
    the photo pipeline against its baselines (:func:`reconstruction_scores`) and, given
    ``config.pw3d``, the paper's CD on 3DPW; then
    :func:`~clothwild.eval.report.write_report` with the commands that reproduce them.

    Args:
        config: What to evaluate and where to write.
        settings: How (default :class:`EvalSettings`).
        progress: Progress bars.
        warn: Called with a line when a part cannot be made (default: standard error).

    Returns:
        The :class:`ReportRun`.

    Raises:
        ValueError, FileNotFoundError, AssetError: for bad inputs, all before the first
            photo is evaluated; nothing is written then.
    """
    import sys

    from clothwild.api import load_body_model, load_cloth_assets
    from clothwild.data import load_dataset
    from clothwild.eval.ablation import evaluate_ablations, training_summary
    from clothwild.eval.garment_fidelity import garment_fidelity, has_true_codes
    from clothwild.eval.reconstruct import METHODS, check_methods
    from clothwild.eval.report import (
        ablation_notes,
        read_ablation_fidelity,
        read_ablation_results,
        read_clothnet_results,
        read_garment_fidelity,
        write_report,
    )
    from clothwild.io.atomic import check_writable_folder
    from clothwild.train.loop import load_clothnet_weights

    settings = settings or EvalSettings()
    warn = warn or (lambda line: print(line, file=sys.stderr))
    check_writable_folder(config.out, "-o")  # before hours of evaluation, not after
    name, root, split = parse_data_source(config.data)
    if name != "synthetic":
        raise ValueError("eval report needs 3D ground truth: a synthetic data folder "
                         "(3DPW's CD joins it through --pw3d DIR)")
    if config.pw3d_records is not None and config.pw3d is None:
        raise ValueError("--pw3d-records applies with --pw3d")
    methods = check_methods(config.methods or METHODS, "--methods")
    if config.pw3d is None and (config.pw3d_list or config.pw3d_pose2pose):
        raise ValueError("--pw3d-list and --pw3d-pose2pose apply with --pw3d")
    if config.pw3d is None and (settings.body_model != "anny"
                                or settings.cloth_model not in ("auto", "clothwild")):
        # the synthetic parts run Anny and clothwild's cloth model: they were ignored there
        raise ValueError("--body-model / --cloth-model choose the 3DPW part's models "
                         "(--pw3d DIR): the synthetic parts are Anny's")
    check_pw3d_bodies(settings, config.pw3d_list, config.pw3d_pose2pose)
    pw3d_src = (None if config.pw3d is None
                else pw3d_source(config.pw3d, settings.smpl_dir, config.pw3d_list))
    variants = _check_ablations(config.ablations)
    if variants and config.ablation_results:
        raise ValueError("--ablation and --ablation-results: give one of them")
    reused = (read_ablation_results(config.ablation_results) if config.ablation_results
              else None)
    if config.ablation_fidelity and not (variants or reused):
        raise ValueError("--ablation-fidelity compares ablation variants: it needs "
                         "--ablation or --ablation-results")
    named = reused if reused is not None else {v: {"weights": str(p)}
                                               for v, p in variants.items()}
    # read and matched to the variants before hours of evaluation
    in_3d = [read_ablation_fidelity(f, named) for f in config.ablation_fidelity]
    doc = fidelity = None
    if config.clothnet_results is not None:  # and its garment fidelity, where it has one
        sha = settings.weights_sha256()
        doc = read_clothnet_results(config.clothnet_results, sha)
        fidelity = read_garment_fidelity(config.clothnet_results, sha)
    fidelity_read = fidelity is not None
    body = load_body_model("anny")
    assets = load_cloth_assets("auto", body)
    dataset = load_dataset(name, root, split, augment=False)
    net = settings.clothnet()
    if doc is None:
        _, doc = clothnet_scores(net, dataset, name, body, assets, settings, config.limit,
                                 progress=progress)
    if fidelity is None and has_true_codes(dataset):  # else: that run's, or none
        fidelity = garment_fidelity(net, dataset, body, assets, limit=config.limit,
                                    progress=progress)
    elif fidelity is None:
        warn(f"{root}: written without the garments' codes: no garment fidelity table")
    if reused is None:
        ablations = evaluate_ablations(
            {v: load_clothnet_weights(p) for v, p in variants.items()}, dataset, body,
            assets, limit=config.ablation_limit or config.limit,
            one_per_person=not config.every_photo, batch_size=settings.batch_size,
            resolution=settings.resolution, gender_tta=settings.views(), progress=progress,
            existence_threshold=settings.existence_threshold)
        for v, p in variants.items():
            ablations[v].update(weights=str(p), trained=training_summary(p))
    else:
        ablations = reused
    rlim = config.recon_limit or config.limit
    # the synthetic part on Anny's models (the settings' own choose the 3DPW part's)
    synthetic = replace(settings, body_model="anny", cloth_model="auto")
    _, recon = reconstruction_scores(config.data, synthetic, rlim, methods,
                                     every_photo=config.every_photo, records=config.records,
                                     baselines_from=config.baselines_from,
                                     seconds_from=config.seconds_from, what="report",
                                     progress=progress)
    pw3d = None
    if pw3d_src is not None:
        pw3d = pw3d_scores(*pw3d_src, settings, _pw3d_methods(config, methods), rlim,
                           config.pw3d_records,
                           pw3d_list=config.pw3d_list, pw3d_pose2pose=config.pw3d_pose2pose,
                           progress=progress)
    commands = _commands(config, settings, doc, recon, methods, fidelity_read, pw3d_src,
                         ablations, in_3d)
    path = write_report(config.out, doc, recon, commands, ablations=ablations or None,
                        notes=config.notes,
                        ablation_notes=ablation_notes(ablations, config.ablation_results),
                        clothnet_source=config.clothnet_results, fidelity=fidelity,
                        fidelity_source=config.clothnet_results if fidelity_read else None,
                        pw3d=pw3d, ablation_fidelity=in_3d)
    return ReportRun(path, {"clothnet": doc, "reconstruct": recon, "ablations": ablations,
                            "garment_fidelity": fidelity, "pw3d": pw3d,
                            "variants_in_3d": in_3d or None})
