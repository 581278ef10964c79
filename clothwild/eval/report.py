"""``clothwild eval report``: the paper's tables on our benchmark, as one Markdown report.

:func:`write_report` runs (or reads) the two evaluations on a synthetic benchmark folder:

* :func:`clothwild.eval.clothnet.evaluate_clothnet` (existence, gender, BCC), and
* :func:`clothwild.eval.reconstruct.evaluate_reconstruction` (aligned CD of clothwild,
  SMPLicit fits, mean garments and body only),

and writes ``RESULTS.md`` (tables with the paper's numbers beside ours, clearly marked as
different benchmarks, running times, the commands and seeds), ``results.json``
(``{"<method>": {"cd_mm": ..., "bcc": ..., "s_per_image": ...}}``) and ``cd.png`` (a bar
chart drawn with Pillow). The paper's ablations (Table 4) need ClothNet trained several
times with other losses (``clothwild train clothnet`` with ``loss_weights`` and
``silhouette``); ``ablations`` passes their scores, :func:`ablation_order` checks the
paper's order on them, and the report says plainly when they were not run or when the
order does not hold. Their trainings take hours, so a report may also take the variants'
scores from an earlier report's ``results.json`` (:func:`read_ablation_results`) and says
so; likewise the shipped ClothNet's own scores (:func:`read_clothnet_results`: half an
hour on the whole test split), checked against the weights' SHA-256 where the earlier
evaluation recorded it.
"""

from __future__ import annotations

import json
import os
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from clothwild.bench import finite
from clothwild.eval.bcc import BCC_CATEGORIES
from clothwild.io.atomic import atomic_write_files
from clothwild.io.markdown import bcc_rows, gender_rows
from clothwild.io.markdown import number as _f
from clothwild.io.markdown import plus_minus as _pm

__all__ = ["ABLATIONS", "ABLATION_KEYS", "CLOTHNET_KEYS", "CONTROLS", "PAIRED_KEYS", "PAPER",
           "ablation_commands", "ablation_notes", "ablation_order", "bar_chart",
           "bcc_breakdown_lines", "breakdown_lines", "fidelity_lines", "pw3d_lines",
           "read_ablation_fidelity", "read_ablation_results", "read_clothnet_results",
           "read_garment_fidelity",
           "regulariser_reading", "write_report"]

#: The paper's figures (REFERENCE.md §5): CD on 3DPW (mm), BCC on MSCOCO, s per image.
PAPER = {
    "cd_mm": {"clothwild": 40.34, "smplicit_fits": 45.66, "pifu": 67.25, "icon": 75.00,
              "bcnet": 118.75, "pifuhd": 137.50},
    "bcc": {"clothwild": 0.846, "smplicit_fits": 0.700, "bcnet": 0.648},
    "bcc_per_category": {"upper": 0.830, "lower": 0.820, "non_cloth": 0.887},
    "existence_acc": 0.848, "gender_acc": 0.918,
    "s_per_image": {"clothwild": 10.21, "smplicit_fits": 105.43},
    "ablation_bcc": {"silhouette": 0.644, "densepose+silhouette": 0.684, "densepose": 0.689,
                     "without_regulariser": 0.381},
}


#: The Table 4 variants: name -> (DensePose loss, silhouette loss, regulariser).
ABLATIONS = {
    "silhouette": (False, True, True),
    "densepose+silhouette": (True, True, True),
    "densepose": (True, False, True),
    "without_regulariser": (True, False, False),
}


#: The method of SMPLicit's own fitting framework (a diagnostic of eval reconstruct).
RELEASE_FITS = "smplicit_release_fits"


#: Control rows of the ablation table (no claim is made on them): name -> label.
CONTROLS = {"mean_garments": "the densepose variant with its codes zeroed (mean garments)"}


#: The keys an ablation entry of ``results.json`` holds (``ablation_<name>``).
ABLATION_KEYS = ("bcc", "bcc_stderr", "code_rms", "existence_acc", "existence_threshold",
                 "gender_acc", "people", "distinct_people", "bcc_paired_stderr", "weights",
                 "trained")


def read_ablation_results(path: str | Path) -> dict[str, dict[str, Any]]:
    """The ablation variants' scores from an earlier report's ``results.json``.

    Args:
        path: A ``results.json`` written by :func:`write_report`.

    Returns:
        Variant (:data:`ABLATIONS` or :data:`CONTROLS` name) -> its entry (the
        :data:`ABLATION_KEYS` it holds), in the file's order.

    Raises:
        ValueError: The file is not JSON, or holds no ablation entry, or an entry of an
            unknown variant or without a numeric ``bcc``; the message names the file.
    """
    path = Path(path)
    try:
        doc = json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, ValueError) as e:
        raise ValueError(f"{path}: expected a report's results.json ({e})") from e
    if not isinstance(doc, dict):
        raise ValueError(f"{path}: expected a JSON object (a report's results.json)")
    out: dict[str, dict[str, Any]] = {}
    for key, entry in doc.items():
        if not key.startswith("ablation_"):
            continue
        name = key.removeprefix("ablation_")
        if name not in ABLATIONS and name not in CONTROLS:
            raise ValueError(f"{path}: {key}: unknown ablation variant (expected one of "
                             f"{', '.join(ABLATIONS | CONTROLS)})")
        bcc = entry.get("bcc") if isinstance(entry, dict) else None
        if not _numeric(bcc):
            raise ValueError(f"{path}: {key}: expected an object with a numeric bcc")
        out[name] = {k: entry[k] for k in ABLATION_KEYS if k in entry}
    if not out:
        raise ValueError(f"{path}: no ablation_* entries (a report run with --ablation)")
    return out


#: The ClothNet evaluation's fields ``results.json`` keeps (``clothnet_eval``): all the
#: report shows, so that a later report can reuse them (:func:`read_clothnet_results`).
CLOTHNET_KEYS = ("bcc", "bcc_stderr", "bcc_per_sample", "bcc_per_sample_stderr",
                 "bcc_per_sample_per_category", "existence_threshold", "existence_acc",
                 "gender_acc", "gender_stderr",
                 "people", "distinct_people", "gender_tta_views", "gender_acc_plain",
                 "gender_tta_gain_stderr", "bcc_per_category", "existence_per_garment",
                 "code_rms", "bcc_ground_truth_garments", "bcc_ground_truth_per_category",
                 "seconds", "weights_sha256")


def _numeric(value: Any) -> bool:
    return not isinstance(value, bool) and isinstance(value, int | float)


def read_clothnet_results(path: str | Path, weights_sha256: str | None = None
                          ) -> dict[str, Any]:
    """The ClothNet evaluation's scores (existence, gender, BCC) from an earlier run.

    Args:
        path: One of: the output of ``clothwild eval clothnet`` (its last line is the JSON
            of the scores), that of ``clothwild eval report`` (its last line holds them
            under ``clothnet``), a report's ``results.json`` (under ``clothnet_eval``), or
            a JSON file of the scores themselves (the shipped ``eval.json``).
        weights_sha256: The SHA-256 of the weights the report is about; scores that
            name other weights (``weights_sha256``, recorded since stop 29) are refused.
            Scores that name none are taken as they are.

    Returns:
        The scores (the :data:`CLOTHNET_KEYS` among :meth:`ClothNetScores.as_dict`'s
        fields and the true garments' BCC; those it holds as null left out).

    Raises:
        ValueError: The file is unreadable or not one of those, lacks a numeric ``bcc``
            or ``existence_acc``, or scored other weights; the message names the file.
    """
    doc = _clothnet_doc(Path(path), weights_sha256)[0]
    return {k: doc[k] for k in CLOTHNET_KEYS if doc.get(k) is not None}


def read_garment_fidelity(path: str | Path, weights_sha256: str | None = None
                          ) -> dict[str, Any] | None:
    """The garment fidelity table's numbers from the same earlier run as
    :func:`read_clothnet_results` (``eval clothnet --garment-fidelity`` keeps them beside
    the scores, a report's ``results.json`` and output under ``garment_fidelity``), so a
    report need not decode them again; ``None`` when that run has none.

    Raises:
        ValueError: As :func:`read_clothnet_results`, or the table is not one of
            :func:`clothwild.eval.garment_fidelity.garment_fidelity` (``people``,
            ``resolution``, ``garments``).
    """
    scores, outer = _clothnet_doc(Path(path), weights_sha256)
    fidelity = scores.get("garment_fidelity", outer.get("garment_fidelity"))
    if fidelity is None:
        return None
    if not isinstance(fidelity, dict) or not all(k in fidelity for k in
                                                 ("people", "resolution", "garments")):
        raise ValueError(f"{path}: expected garment_fidelity with people, resolution and "
                         "garments")
    return fidelity


def read_ablation_fidelity(path: str | Path, ablations: dict[str, dict[str, Any]]
                           ) -> dict[str, Any]:
    """Two ablation variants' garments in 3D, from ``clothwild eval clothnet --weights A
    --baseline B --garment-fidelity`` (its output or last JSON line), A and B the
    ``weights`` of two of ``ablations``' entries (:func:`read_ablation_results` or
    :func:`clothwild.eval.ablation.evaluate_ablations` with the weights named).

    Returns:
        ``{"variant", "baseline_variant", "source" (``path``), "people", "resolution",
        "existence_threshold", "garments": {garment:
        the ``"baseline"`` entry of
        :func:`clothwild.eval.garment_fidelity.garment_fidelity`, with the variant's own
        ``code_spread`` and ``code_correlation``}}``.

    Raises:
        ValueError: Naming the file: not such an output (no fidelity with a baseline, no
            weights recorded), or its weights are not two of the variants'.
    """
    scores, outer = _clothnet_doc(Path(path), None)
    fidelity = scores.get("garment_fidelity", outer.get("garment_fidelity"))
    base = scores.get("baseline")
    garments = (fidelity or {}).get("garments") if isinstance(fidelity, dict) else None
    if not isinstance(garments, dict) or not isinstance(base, dict) or not all(
            isinstance(r, dict) and isinstance(r.get("baseline"), dict)
            for r in garments.values()):
        raise ValueError(f"{path}: expected the output of clothwild eval clothnet --weights "
                         "A --baseline B --garment-fidelity (its garments compared with the "
                         "baseline's)")

    def variant(weights: Any, option: str) -> str:
        if not isinstance(weights, str):
            raise ValueError(f"{path}: records no {option} weights (an eval clothnet output "
                             "written before it recorded them)")
        for name, entry in ablations.items():
            if entry.get("weights") and os.path.normpath(str(entry["weights"])) == \
                    os.path.normpath(weights):
                return name
        known = ", ".join(f"{n}={e['weights']}" for n, e in ablations.items()
                          if e.get("weights")) or "none with weights"
        raise ValueError(f"{path}: its {option} weights {weights} are none of the ablation "
                         f"variants' ({known})")

    a, b = variant(scores.get("weights"), "--weights"), variant(base.get("weights"),
                                                                "--baseline")
    if a == b:
        raise ValueError(f"{path}: compares {a} with itself")
    return {"variant": a, "baseline_variant": b, "source": str(path),
            "people": fidelity.get("people"),
            "resolution": fidelity.get("resolution"),
            "existence_threshold": scores.get("existence_threshold"),
            "garments": {g: {**r["baseline"], "code_spread": r.get("code_spread"),
                             "code_correlation": r.get("code_correlation")}
                         for g, r in garments.items()}}


def ablation_fidelity_lines(fid: dict[str, Any]) -> list[str]:
    """Markdown of :func:`read_ablation_fidelity`'s comparison: each garment's distance to
    the true garment for the two variants, person by person, what it found in a sentence,
    and the file it was read from."""
    a, b = fid["variant"], fid["baseline_variant"]
    lines = ["", f"In 3D (synthetic ground truth only; `eval clothnet --garment-fidelity "
             f"--baseline`): {a}'s and {b}'s codes for every garment each of the first "
             f"{fid['people']} test people truly wears, decoded around the true canonical "
             f"body ({fid['resolution']}^3), their distance to the true code's garment "
             "(symmetric surface Chamfer distance, mm), paired over the people:", "",
             f"| garment | people | {a} (mm) | {b} (mm) | {a} - {b} | {a} closer | "
             f"{a}'s code spread / correlation | {b}'s |",
             "|---|---:|---:|---:|---:|---:|---:|---:|"]
    for g, r in fid["garments"].items():
        if r.get("difference_mm") is None:
            continue
        lines.append(
            f"| {g} | {r['people']} | {_f(r['clothnet_mm'], 1)} | {_f(r['baseline_mm'], 1)} "
            f"| {r['difference_mm']:+.1f}{_pm(r.get('stderr'), 1)} | "
            f"{100 * r['closer_share']:.0f}% | {_f(r.get('code_spread'), 2)} / "
            f"{_f(r.get('code_correlation'), 2)} | "
            f"{_f(r.get('baseline_code_spread'), 2)} / "
            f"{_f(r.get('baseline_code_correlation'), 2)} |")
    found = _in_3d(fid, a)
    if found:
        lines += ["", f"In 3D, {a}'s garments are {found}."]
    if fid.get("source"):
        lines += ["", f"Read from `{fid['source']}` (`--ablation-fidelity`)."]
    return lines


def _clothnet_doc(path: Path, weights_sha256: str | None
                  ) -> tuple[dict[str, Any], dict[str, Any]]:
    """:func:`read_clothnet_results`'s reading: (the scores, the document that holds
    them), checked."""
    try:
        text = path.read_text()
    except (OSError, UnicodeDecodeError) as e:
        raise ValueError(f"{path}: expected the output of clothwild eval clothnet or a "
                         f"report's results.json ({e})") from e
    try:
        doc = json.loads(text)
    except ValueError:
        lines = [line for line in text.splitlines() if line.strip()]
        try:
            doc = json.loads(lines[-1]) if lines else None
        except ValueError:
            doc = None
    outer = doc if isinstance(doc, dict) else {}
    if isinstance(doc, dict) and isinstance(doc.get("clothnet_eval"), dict):
        doc = doc["clothnet_eval"]
    elif isinstance(doc, dict) and isinstance(doc.get("clothnet"), dict):
        doc = doc["clothnet"]
    if not isinstance(doc, dict):
        raise ValueError(f"{path}: expected the output of clothwild eval clothnet (a JSON "
                         "object on its last line) or a report's results.json")
    for key in ("bcc", "existence_acc"):
        if not _numeric(doc.get(key)):
            raise ValueError(f"{path}: expected ClothNet scores with a numeric {key}")
    _check_clothnet_fields(doc, path)
    recorded = doc.get("weights_sha256")
    if weights_sha256 is not None and recorded is not None and recorded != weights_sha256:
        raise ValueError(f"{path}: these scores are of other weights (sha256 {recorded}), "
                         f"not of the ones this report is about ({weights_sha256})")
    return doc, outer


#: The kinds of :data:`CLOTHNET_KEYS`' values (each may also be null): counts, per-key
#: figures, the weights' hash; the others are figures.
_CLOTHNET_COUNTS = frozenset({"people", "distinct_people", "gender_tta_views"})
_CLOTHNET_TABLES = frozenset({"bcc_per_category", "bcc_per_sample_per_category",
                              "existence_per_garment", "bcc_ground_truth_per_category"})


def _check_clothnet_fields(doc: dict[str, Any], path: Path) -> None:
    """``ValueError`` naming the file and the field unless each of :data:`CLOTHNET_KEYS`
    that ``doc`` holds is of its kind, every figure finite (they were read unchecked: a
    string table was an AttributeError, a string figure failed in the report's
    formatting, a NaN passed)."""
    from clothwild.data.files import finite_number as figure

    for key in CLOTHNET_KEYS:
        value = doc.get(key)
        if value is None:
            continue
        if key == "weights_sha256":
            ok, expected = isinstance(value, str), "a string"
        elif key in _CLOTHNET_COUNTS:
            ok = isinstance(value, int) and not isinstance(value, bool) and value >= 0
            expected = "an integer >= 0"
        elif key in _CLOTHNET_TABLES:
            ok = isinstance(value, dict) and all(v is None or figure(v)
                                                 for v in value.values())
            expected = "an object of finite numbers"
        else:
            ok, expected = figure(value), "a finite number"
        if not ok:
            raise ValueError(f"{path}: {key}: expected {expected}, got {value!r:.60}")


def _people_of(entry: dict[str, Any]) -> str:
    """Which people an ablation entry was scored on, in words."""
    n, distinct = entry.get("people"), entry.get("distinct_people")
    if n is None:
        return "the test people"
    if n == distinct:
        return f"the first {n} test people, one sample of each"
    return f"{n} test samples" + (f" ({distinct} distinct people)" if distinct else "")


#: The existence threshold of clothwild's evaluations before 2026-12-24, whose scores do
#: not record one (the default has been the release's 0.25 since).
LEGACY_EXISTENCE_THRESHOLD = 0.5


def scored_threshold(scores: dict[str, Any]) -> float:
    """The existence threshold ``scores`` (an ``eval clothnet`` result) were made at; those
    without the field: :data:`LEGACY_EXISTENCE_THRESHOLD`."""
    t = scores.get("existence_threshold")
    return LEGACY_EXISTENCE_THRESHOLD if t is None else t


def threshold_option(scores: dict[str, Any]) -> str:
    """The ``--existence-threshold`` option that reproduces ``scores``
    (:func:`scored_threshold`), ``""`` at the default."""
    from clothwild.names import EXISTENCE_THRESHOLD

    t = scored_threshold(scores)
    return "" if t == EXISTENCE_THRESHOLD else f" --existence-threshold {t:g}"


def ablation_commands(data: str, ablations: dict[str, dict[str, Any]],
                      source: str | None = None, options: str = "") -> list[str]:
    """The ``eval clothnet`` commands that score each variant alone (of the entries with
    ``weights``), under a comment naming ``source`` when the scores were read from an
    earlier report (:func:`read_ablation_results`); ``options``: the settings this run
    scored them with (``--resolution``, ``--no-gender-tta``, ``--batch-size``), for the
    variants scored here (an earlier report's commands are its own)."""
    options = "" if source else options
    lines = [f"# the ablation variants' scores: read from {source} (--ablation-results); "
             "measured there by"] if source and ablations else []
    for a in ablations.values():
        if not a.get("weights"):
            continue
        n, distinct = a.get("people"), a.get("distinct_people")
        lines.append(f"clothwild eval clothnet --data {data}" + (f" --limit {n}" if n else "")
                     + (" --one-per-person" if n and n == distinct else "")
                     + f" --weights {a['weights']}" + options + threshold_option(a))
    return lines


def ablation_notes(ablations: dict[str, dict[str, Any]],
                   source: str | None = None) -> str:
    """Markdown under the ablation table: the people, how each variant was trained, and
    where reused scores come from."""
    trained = [f"- {v} (`{a['weights']}`): {a.get('trained') or 'no config.json beside it'}"
               for v, a in ablations.items() if a.get("weights")]
    if not trained:
        return ""
    first = next(iter(ablations.values()))
    text = (f"Each variant was evaluated on {_people_of(first)}, its garments present above "
            f"an existence score of {scored_threshold(first):g}; trained as:\n\n")
    text += "\n".join(trained)
    if source:
        text = (f"The variants' scores are read from `{source}`, an earlier report's "
                "results.json (`--ablation-results`); this run did not evaluate their weights "
                "again. " + text)
    return text


#: clothwild's paired comparisons with each other method on the same photos, kept in
#: ``results.json`` beside its own scores (``{method: value}`` each).
PAIRED_KEYS = ("cd_paired_difference_mm", "cd_paired_stderr",
               "cd_median_paired_difference_mm", "cd_median_paired_stderr",
               "cd_paired_photos", "bcc_paired_stderr", "bcc_per_photo_paired_stderr")


def _combined_se(a: float | None, b: float | None) -> float | None:
    """Standard error of the difference of two independent estimates (``None`` if either
    is unknown); a difference beyond twice it is called resolved."""
    return None if a is None or b is None else float(np.hypot(a, b))


def _within_noise(difference: float, se: float | None) -> bool:
    """Whether a difference lies within twice its standard error (``se`` unknown: no)."""
    return se is not None and abs(difference) <= 2 * se


def _verdict(difference: float, se: float | None, better: bool) -> str:
    """A claim's reading: "holds" / "does not hold" beyond twice the standard error,
    "within the noise" inside it, "unresolved (no error)" without one (fewer than two
    people)."""
    if se is None:
        return "unresolved (no error)"
    if _within_noise(difference, se):
        return "within the noise"
    return "holds" if better else "does not hold"


def _paired(pairs: dict[str, Any], a: str, b: str) -> float | None:
    """The paired error of the ``a - b`` difference in ``{a: {b: se}}``, either order."""
    se = (pairs.get(a) or {}).get(b)
    return se if se is not None else (pairs.get(b) or {}).get(a)


def _pair_se(a: dict[str, Any], b: dict[str, Any], name_a: str, name_b: str) -> float | None:
    """The standard error of ``bcc(a) - bcc(b)``: paired (same people) where either entry
    carries it in ``bcc_paired_stderr``, else combined from the two errors."""
    se = _paired({name_a: a.get("bcc_paired_stderr"), name_b: b.get("bcc_paired_stderr")},
                 name_a, name_b)
    return se if se is not None else _combined_se(a.get("bcc_stderr"), b.get("bcc_stderr"))


def _control_reading(ablations: dict[str, dict[str, Any]]) -> list[str]:
    """Which variants the mean-garment control cannot tell apart (BCC within two standard
    errors of the difference, paired where known): their codes did not change what BCC
    sees."""
    ctrl = ablations.get("mean_garments")
    if not ctrl or ctrl.get("bcc") is None:
        return []
    same, other = [], []
    for k, v in ablations.items():
        if k == "mean_garments" or v.get("bcc") is None:
            continue
        both = _pair_se(v, ctrl, k, "mean_garments") or 0.0
        (same if _within_noise(v["bcc"] - ctrl["bcc"], both) else other).append(k)
    out = ["", f"The mean-garment control scores BCC {_f(ctrl['bcc'])}."]
    if same:
        out.append(f"Within the noise of this sample it equals {', '.join(same)}: there the "
                   "predicted codes change nothing BCC measures, so the order of those "
                   "variants says nothing about their losses.")
    if other:
        out.append(f"It differs from {', '.join(other)}.")
    return out


def regulariser_reading(ablations: dict[str, dict[str, Any]], holds: bool,
                        fidelity: Sequence[dict[str, Any]] = ()) -> list[str]:
    """Why "without the regulariser clearly worst" fails, read off the variants' own
    figures (the issue asks the report to say so plainly, and why): where the codes
    trained without the regulariser moved far from the prior (code RMS over twice the
    DensePose variant's) and BCC did not fall, the regulariser's harm is not one BCC sees
    on this cloth model; where they did not move, the variant did not test it. Nothing
    when the claim holds or the figures are missing. ``fidelity``
    (:func:`read_ablation_fidelity`'s comparisons): where one compares the variant without
    the regulariser in 3D, what it found is said instead of that BCC cannot."""
    free = ablations.get("without_regulariser") or {}
    ref = next((k for k in ("densepose", "densepose+silhouette", "silhouette")
                if (ablations.get(k) or {}).get("code_rms") is not None), None)
    if holds or ref is None or free.get("code_rms") is None:
        return []
    r_free, r_ref = float(free["code_rms"]), float(ablations[ref]["code_rms"])
    if r_free > 2 * r_ref:
        return ["", f"Why the regulariser's claim does not hold here: without it the "
                f"predicted codes grow to RMS {r_free:.2f}, {r_free / max(r_ref, 1e-12):.1f}x "
                f"{ref}'s {r_ref:.2f}, far from the cloth model's prior at 0, yet BCC does "
                "not fall. In the paper the regulariser keeps the codes where SMPLicit's "
                "decoder still makes garments (its BCC 0.381 without it); clothwild's cloth "
                "model, trained on whitened codes, decodes garments at these codes that "
                "cover the body as well by BCC's measure. What BCC does not measure is "
                "whether they are plausible in 3D" + _regulariser_in_3d(fidelity)]
    return ["", f"Why the regulariser's claim does not hold here: without it the codes stay "
            f"near the others' (RMS {r_free:.2f} against {ref}'s {r_ref:.2f}), so in these "
            "steps the variant did not reach what the regulariser prevents."]


def _regulariser_in_3d(fidelity: Sequence[dict[str, Any]]) -> str:
    """The end of :func:`regulariser_reading`'s sentence on the 3D question: what the first
    comparison of the variant without the regulariser found, else that nothing here
    measured it."""
    fid = next((f for f in fidelity
                if "without_regulariser" in (f["variant"], f["baseline_variant"])), None)
    groups = None if fid is None else _in_3d_groups(fid, "without_regulariser")
    found = None if groups is None else _in_3d_words(fid, "without_regulariser", *groups)
    if not found:
        return (" (the garment fidelity above is of the shipped ClothNet, not of this "
                "variant).")
    worse, better, level = groups
    return ("; measured on the synthetic ground truth (the table below), its garments are "
            f"{found}." + (" So the regulariser matters here too, for the garments' shape "
                           "in 3D, which BCC does not score."
                           if worse and not (better or level) else ""))


def _in_3d_groups(fid: dict[str, Any], subject: str
                  ) -> tuple[list[str], list[str], list[str]]:
    """A :func:`read_ablation_fidelity` comparison's garments, seen from ``subject`` (one
    of its two variants): those farther from the true garments than the other's, closer,
    and level within twice the paired error, each as ``"garment +d +- se mm"``."""
    sign = 1 if fid["variant"] == subject else -1
    worse: list[str] = []
    better: list[str] = []
    level: list[str] = []
    for g, r in fid["garments"].items():
        d, se = r.get("difference_mm"), r.get("stderr")
        if d is None:
            continue
        d = sign * d
        text = f"{g} {d:+.1f}{_pm(se, 1)} mm"
        (level if se is None or _within_noise(d, se) else worse if d > 0 else better
         ).append(text)
    return worse, better, level


def _in_3d(fid: dict[str, Any], subject: str) -> str:
    """What a :func:`read_ablation_fidelity` comparison says of ``subject`` against the
    other variant, garment by garment (:func:`_in_3d_groups`; ``""`` without a figure)."""
    return _in_3d_words(fid, subject, *_in_3d_groups(fid, subject))


def _in_3d_words(fid: dict[str, Any], subject: str, worse: list[str], better: list[str],
                 level: list[str]) -> str:
    """:func:`_in_3d`'s sentence from the groups :func:`_in_3d_groups` made."""
    other = fid["baseline_variant"] if fid["variant"] == subject else fid["variant"]
    found = []
    if worse:
        found.append(f"farther from the true garments than {other}'s beyond twice the "
                     f"error: {', '.join(worse)}")
    if better:
        found.append(f"closer to them than {other}'s beyond twice the error: "
                     f"{', '.join(better)}")
    if level:
        found.append(f"level with {other}'s within the noise: {', '.join(level)}")
    return "; ".join(found)


def ablation_order(bcc: dict[str, float], margin: float = 0.02,
                   stderr: dict[str, float | None] | None = None,
                   paired: dict[str, dict[str, float | None]] | None = None
                   ) -> list[tuple[str, bool, str]]:
    """The paper's claims on the Table 4 variants, each with whether ``bcc`` upholds it.

    Claims (each only when its variants are present): ``densepose >=
    densepose+silhouette``, ``densepose+silhouette > silhouette`` and ``without_regulariser``
    lower than every other variant by at least ``margin`` ("clearly worst").

    Args:
        bcc: Variant name (:data:`ABLATIONS`) -> BCC.
        margin: How much lower "clearly worst" is.
        stderr: Optional variant -> bootstrap standard error of its BCC; a difference
            within two combined standard errors is called unresolved.
        paired: Optional ``{a: {b: se}}``, the paired bootstrap error of ``bcc[a] -
            bcc[b]`` on the same people (:func:`clothwild.eval.clothnet.compare_clothnet`);
            used instead of the combined errors where given (either order), since the
            variants' people are the same and their per-person scores correlate.

    Returns:
        ``[(claim, holds, detail), ...]``; ``detail`` gives the difference (and whether the
        sample resolves it).
    """
    se = stderr or {}
    pairs = paired or {}
    bcc = {k: v for k, v in bcc.items() if k in ABLATIONS}  # controls make no claim

    def detail(a: str, b: str) -> str:
        d = bcc[a] - bcc[b]
        both = _paired(pairs, a, b)
        kind = "paired" if both is not None else "combined"
        if both is None:
            both = _combined_se(se.get(a), se.get(b))
        if both is None:
            return f"difference {d:+.3f}"
        verdict = "within the noise of this sample" if _within_noise(d, both) else "resolved"
        return f"difference {d:+.3f} +- {both:.3f} ({kind}), {verdict}"

    out = []
    have = {k for k in ("densepose", "densepose+silhouette", "silhouette") if k in bcc}
    if {"densepose", "densepose+silhouette"} <= have:
        out.append(("DensePose >= DensePose + silhouette",
                    bcc["densepose"] >= bcc["densepose+silhouette"],
                    detail("densepose", "densepose+silhouette")))
    if {"densepose+silhouette", "silhouette"} <= have:
        out.append(("DensePose + silhouette > silhouette",
                    bcc["densepose+silhouette"] > bcc["silhouette"],
                    detail("densepose+silhouette", "silhouette")))
    elif {"densepose", "silhouette"} <= have:
        out.append(("DensePose > silhouette", bcc["densepose"] > bcc["silhouette"],
                    detail("densepose", "silhouette")))
    others = [k for k in bcc if k != "without_regulariser"]
    if "without_regulariser" in bcc and others:
        lowest = min(others, key=lambda k: bcc[k])
        out.append((f"without the regulariser clearly worst (by >= {margin})",
                    bcc["without_regulariser"] <= bcc[lowest] - margin,
                    detail("without_regulariser", lowest) + f" (against {lowest})"))
    return out


def fits_claims(methods: dict[str, dict[str, Any]], versus: str = "smplicit_fits"
                ) -> list[str]:
    """The paper's claims against the SMPLicit fits (Tables 1-3; the evaluation issue's
    targets), each read off the reconstruction figures: lower CD (the mean over the photos,
    as the release prints it; the medians' reading beside it) and higher BCC, each read on
    the photos both methods have a score for and held when beyond twice the paired
    standard error of the difference (BCC without it: the combined error; no error at
    all: "unresolved"), else "within the noise",
    >= 50x faster (with what finding the codes alone takes, and the bound the shared
    stages put on the ratio). ``versus``: which fits (``smplicit_release_fits``: SMPLicit's
    own fitting framework, :mod:`clothwild.eval.release_fits`)."""
    a, b = methods.get("clothwild"), methods.get(versus)
    if not a or not b:
        return []
    out = []

    def cd_claim(key: str, diff_key: str, se_key: str, what: str) -> str | None:
        if a.get(key) is None or b.get(key) is None:
            return None
        # read on the photos both have a CD for (each method's own mean may cover others:
        # a method that fails on the hard photos must not look better for it)
        d = (a.get(diff_key) or {}).get(versus)
        se = (a.get(se_key) or {}).get(versus)
        n = (a.get("cd_paired_photos") or {}).get(versus)
        if d is None:  # records of before the paired differences: the same photos
            d = a[key] - b[key]
        verdict = _verdict(d, se, better=d < 0)
        on = (f" on the {n} photos both have" if n is not None
              and n < max(a.get("people") or 0, b.get("people") or 0) else "")
        how = (f", difference{on} {d:+.1f} +- {se:.1f} mm (paired SE of the {what}s, same "
               "people)") if se is not None else f", difference{on} {d:+.1f} mm"
        return f"**{verdict}** ({what} {a[key]:.1f} vs {b[key]:.1f} mm{how})"

    # the release's CD is the mean over the photos: the claim is read on it
    mean = cd_claim("cd_mm", "cd_paired_difference_mm", "cd_paired_stderr", "mean")
    if mean is not None:
        out.append(f"- lower CD than the fits: {mean}")
        median = cd_claim("cd_median_mm", "cd_median_paired_difference_mm",
                          "cd_median_paired_stderr", "median")
        if median is not None:
            out.append(f"  - on the medians, which the few photos with a failed body fit "
                       f"sway less: {median}")
    def bcc_claim(key: str) -> str | None:
        if a.get(key) is None or b.get(key) is None:
            return None
        d = a[key] - b[key]
        paired = (a.get(f"{key}_paired_stderr") or {}).get(versus)
        se = paired if paired is not None else _combined_se(a.get(f"{key}_stderr"),
                                                            b.get(f"{key}_stderr"))
        verdict = _verdict(d, se, better=d > 0)
        how = " (paired SE, same people)" if paired is not None else ""
        return (f"**{verdict}** ({a[key]:.3f} vs {b[key]:.3f}, difference "
                f"{d:+.3f}{_pm(se)}{how})")

    # the release's evaluation averages each photo's accuracies: the claim is read on it
    photo, pooled = bcc_claim("bcc_per_photo"), bcc_claim("bcc")
    if photo is not None:
        out.append(f"- higher BCC than the fits, each photo's accuracies averaged as the "
                   f"release's evaluation does: {photo}")
        if pooled is not None:
            out.append(f"  - pooled over all points, where people with many labelled "
                       f"points weigh more: {pooled}")
    elif pooled is not None:
        out.append(f"- higher BCC than the fits: {pooled}")
    if a.get("s_per_image") and b.get("s_per_image"):
        r = b["s_per_image"] / a["s_per_image"]
        paper = PAPER["s_per_image"]
        out.append(f"- at least 50x faster per image: **{'holds' if r >= 50 else 'does not hold'}"
                   f"** ({r:.1f}x; the paper's own figures: "
                   f"{paper['smplicit_fits'] / paper['clothwild']:.1f}x)")
        ca, cb = a.get("code_s_per_image"), b.get("code_s_per_image")
        if ca and cb:
            shared = a["s_per_image"] - ca
            out.append(f"  - finding the garment codes alone (ClothNet's forward pass against "
                       f"the fits' optimisation): {cb / ca:.0f}x ({ca:.3f} vs {cb:.2f} s)")
            if shared > 0:
                out.append(f"  - the stages both methods run (detection, body fit, decoding, "
                           f"meshing, posing: {shared:.2f} s of clothwild's time) bound the "
                           f"end-to-end ratio at {b['s_per_image'] / shared:.1f}x even for a "
                           f"ClothNet that took no time")
        ma, mb = a.get("model_s_per_image"), b.get("model_s_per_image")
        if ma and mb:
            n = min(a.get("model_s_people") or 0, b.get("model_s_people") or 0)
            out.append(f"  - as the paper measures it (pre-processing excluded: the codes' "
                       f"network, decoding, meshing, posing; the stages' seconds added up, "
                       f"both decoding workers' counted): {mb / ma:.1f}x ({ma:.2f} vs "
                       f"{mb:.2f} s" + (f", over the {n} people whose records hold it"
                                        if n and n < (a.get("people") or 0) else "") + ")")
    return out


def breakdown_lines(breakdown: list[dict[str, Any]], versus: str = "smplicit_fits"
                    ) -> list[str]:
    """Markdown of :func:`clothwild.eval.reconstruct.cd_breakdown`: each group's mean CD
    per method and clothwild's paired difference from ``versus``, then the groups where
    that difference lies beyond twice its error."""
    if not breakdown:
        return []
    methods = list(breakdown[0]["cd_mm"])
    lines = _group_table_head(methods, versus)
    ahead, behind = [], []
    for e in breakdown:
        d, se = e["difference_mm"].get(versus), e["stderr"].get(versus)
        diff = "n/a" if d is None else f"{d:+.1f}{_pm(se, 1)}"
        lines.append(f"| {e['group']} | {e['people']} | "
                     + " | ".join(_f(e["cd_mm"][m], 1) for m in methods) + f" | {diff} |")
        if d is not None and se is not None and not _within_noise(d, se):
            (ahead if d < 0 else behind).append(f"{e['group']} ({d:+.1f} +- {se:.1f} mm)")
    if versus not in methods:
        return lines
    return [*lines, "", _beyond_noise(ahead, behind, versus)]


def _group_table_head(methods: list[str], versus: str) -> list[str]:
    """The header rows of a table by group: the groups, their people, a column per method
    and clothwild's difference from ``versus``."""
    return ["| photos | people | " + " | ".join(methods) + f" | clothwild - {versus} |",
            "|---|---:|" + "---:|" * len(methods) + "---:|"]


def _beyond_noise(ahead: list[str], behind: list[str], versus: str) -> str:
    """The sentence under a table by group: where clothwild is ahead of ``versus`` and
    where behind it, beyond twice the error."""
    other = "the fits" if versus == "smplicit_fits" else versus
    said = []
    if ahead:
        said.append(f"clothwild is ahead of {other} beyond twice the error on: "
                    + "; ".join(ahead))
    if behind:
        said.append(("It is behind them" if ahead else f"clothwild is behind {other} beyond "
                     "twice the error") + " on: " + "; ".join(behind))
    return (". ".join(said) if said else
            f"No group's difference from {other} lies beyond twice its error") + "."


def bcc_breakdown_lines(breakdown: list[dict[str, Any]], versus: str = "smplicit_fits"
                        ) -> list[str]:
    """Markdown of :func:`clothwild.eval.reconstruct.bcc_breakdown`: each group's BCC per
    method with its three categories (upper / lower / non-cloth) and clothwild's paired
    difference from ``versus``, then the groups where that difference lies beyond twice
    its error, and each category's difference on the first group (all photos)."""
    if not breakdown:
        return []
    methods = list(breakdown[0]["bcc"])
    lines = _group_table_head(methods, versus)
    ahead, behind = [], []
    for e in breakdown:
        cells = []
        for m in methods:
            cat = " / ".join(_f(e["bcc_per_category"][m].get(k)) for k in BCC_CATEGORIES)
            cells.append(f"{_f(e['bcc'][m])} ({cat})")
        d, se = e["difference"].get(versus), e["stderr"].get(versus)
        diff = "n/a" if d is None else f"{d:+.3f}{_pm(se)}"
        lines.append(f"| {e['group']} | {e['people']} | " + " | ".join(cells) + f" | {diff} |")
        if d is not None and se is not None and not _within_noise(d, se):
            (ahead if d > 0 else behind).append(f"{e['group']} ({d:+.3f} +- {se:.3f})")
    if versus not in methods:
        return lines
    lines += ["", _beyond_noise(ahead, behind, versus)]
    first = breakdown[0]
    if "clothwild" in methods and all(first["bcc_per_category"][m].get(k) is not None
                                      for m in ("clothwild", versus) for k in BCC_CATEGORIES):
        gaps = {k: first["bcc_per_category"]["clothwild"][k]
                - first["bcc_per_category"][versus][k] for k in BCC_CATEGORIES}
        lines[-1] += (f" By category, on {first['group']}: " + ", ".join(
            f"{k.replace('_', '-')} {gaps[k]:+.3f}" for k in BCC_CATEGORIES) + ".")
    return lines


def fidelity_lines(fidelity: dict[str, Any] | None, source: str | None = None) -> list[str]:
    """Markdown of :func:`clothwild.eval.garment_fidelity.garment_fidelity` (none without
    a result); ``source``: the earlier run's output it was read from, said under it."""
    if not fidelity or not fidelity.get("garments"):
        return []
    lines = [
        "## Garment fidelity (synthetic only; a diagnostic, not in the paper)",
        "",
        f"The first {fidelity['people']} test people, one sample each: ClothNet's codes and "
        "the mean garment's (z = 0) for every garment the person truly wears, decoded around "
        f"the true canonical body ({fidelity['resolution']}^3) and measured against the true "
        "code's garment (symmetric surface Chamfer distance, mm; "
        "`clothwild/eval/garment_fidelity.py`). Code spread: the standard deviation of "
        "ClothNet's codes over the people relative to the true codes', and their "
        "correlation, both averaged over the code's dimensions.",
        "",
        "| garment | people | ClothNet (mm) | mean garment (mm) | ClothNet - mean garment "
        "| ClothNet closer | code spread | code correlation |",
        "|---|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for g, r in fidelity["garments"].items():
        lines.append(f"| {g} | {r['people']} | {_f(r['clothnet_mm'], 1)} | "
                     f"{_f(r['mean_garment_mm'], 1)} | {r['difference_mm']:+.1f}"
                     f"{_pm(r.get('stderr'), 1)} | {100 * r['closer_share']:.0f}% | "
                     f"{_f(r.get('code_spread'), 2)} | {_f(r.get('code_correlation'), 2)} |")
    if source:
        lines += ["", f"These numbers are read from `{source}` (`--clothnet-results`), the run "
                  "that measured the ClothNet scores; this run did not decode them again."]
    return [*lines, ""]


def bar_chart(values: dict[str, float], title: str, unit: str, size: tuple[int, int] = (520, 260)
              ) -> np.ndarray:
    """A horizontal bar chart (uint8 RGB) of ``name -> value``."""
    from PIL import Image, ImageDraw, ImageFont

    w, h = size
    img = Image.new("RGB", size, (255, 255, 255))
    d = ImageDraw.Draw(img)
    font = ImageFont.load_default()
    d.text((10, 6), title, fill=(0, 0, 0), font=font)
    items = [(k, v) for k, v in values.items() if v is not None]
    if not items:
        return np.asarray(img)
    top, left, right = 30, 130, w - 70
    row = (h - top - 10) / len(items)
    vmax = max(v for _, v in items) or 1.0
    for i, (k, v) in enumerate(items):
        y0 = top + i * row + 3
        y1 = top + (i + 1) * row - 3
        d.text((10, (y0 + y1) / 2 - 5), k, fill=(0, 0, 0), font=font)
        x1 = left + (right - left) * v / vmax
        d.rectangle([left, y0, x1, y1], fill=(70, 110, 190) if k == "clothwild"
                    else (160, 160, 160))
        d.text((x1 + 4, (y0 + y1) / 2 - 5), f"{v:.1f} {unit}", fill=(0, 0, 0), font=font)
    return np.asarray(img)


def pw3d_lines(pw3d: dict[str, Any]) -> list[str]:
    """The report's 3DPW section: the paper's own benchmark, its CD column beside ours."""
    methods = pw3d["methods"]
    lines = [
        "## On 3DPW: aligned Chamfer distance (the paper's Table 1 benchmark)",
        "",
        f"{pw3d.get('people')} person-frames of 3DPW's {pw3d.get('split', 'test')} split "
        f"({pw3d.get('failures')} without a result; "
        + ("the release's list, `--pw3d-list`" if pw3d.get("release_list") else
           "every 25th frame of each sequence, each person valid there: clothwild's list, "
           "where the release takes every 25th entry of its own preprocessed file, so the "
           "person-frames differ") + "). The ground truth is the "
        "release's: each actor's registered clothed template posed with the frame's true "
        "SMPL pose, recentred on the neutral SMPL body (`clothwild/eval/pw3d.py`). The CD "
        "is the paper's, so the paper's column is the same measurement.",
        "",
        "| method | CD (mm) | median CD (mm) | surface CD (mm) | s / image (this CPU, median) "
        "| paper CD on 3DPW (mm) |",
        "|---|---:|---:|---:|---:|---:|",
    ]
    for m, r in methods.items():
        lines.append(f"| {m} | {_f(r.get('cd_mm'), 1)} | {_f(r.get('cd_median_mm'), 1)} | "
                     f"{_f(r.get('surface_cd_mm'), 1)} | {_f(r.get('s_per_image'), 2)} | "
                     f"{_f(PAPER['cd_mm'].get(m), 2)} |")
    cw = methods.get("clothwild", {})
    diffs = [f"- clothwild - {m}: {d:+.1f}{_pm(cw.get('cd_paired_stderr', {}).get(m), 1)} mm "
             "(paired, same person-frames)"
             for m, d in (cw.get("cd_paired_difference_mm") or {}).items() if d is not None]
    if diffs:
        lines += ["", *diffs]
    body = pw3d.get("bodynet") or {}
    if body.get("people"):
        lines += ["", f"The body fit (BodyNet) against the true SMPL bodies ({body['people']} "
                  f"person-frames): PA-MPJPE {_f(body.get('pa_mpjpe_mm'), 1)} mm (median; mean "
                  f"{_f(body.get('pa_mpjpe_mean_mm'), 1)} mm) on the 24 SMPL joints, not the "
                  "literature's 14 Human3.6M-regressed joints."]
    return [*lines, ""]


def write_report(out: str | Path, clothnet_scores: dict[str, Any],
                 recon: dict[str, Any], commands: list[str],
                 ablations: dict[str, dict[str, Any]] | None = None, notes: str = "",
                 ablation_notes: str = "", clothnet_source: str | None = None,
                 fidelity: dict[str, Any] | None = None,
                 fidelity_source: str | None = None,
                 pw3d: dict[str, Any] | None = None,
                 ablation_fidelity: Sequence[dict[str, Any]] = ()) -> Path:
    """Write ``RESULTS.md``, ``results.json`` and ``cd.png`` into ``out``.

    Args:
        out: Folder.
        clothnet_scores: :meth:`ClothNetScores.as_dict` of the shipped ClothNet.
        recon: :func:`evaluate_reconstruction`'s result.
        commands: The commands that produced the numbers.
        ablations: Optional variant (:data:`ABLATIONS` names) -> its
            :meth:`ClothNetScores.as_dict` (``bcc``, ``existence_acc``, ``gender_acc``),
            optionally with ``weights`` (its path) and ``trained`` (how, one line); kept in
            ``results.json`` under :data:`ABLATION_KEYS`.
        notes: Extra Markdown.
        ablation_notes: Markdown under the ablation table (how the variants were
            trained).
        clothnet_source: Where ``clothnet_scores`` were read from
            (:func:`read_clothnet_results`), said under the ClothNet table; ``None``: this
            run measured them.
        fidelity: :func:`clothwild.eval.garment_fidelity.garment_fidelity`'s result, a
            table of its own (kept in ``results.json`` as ``garment_fidelity``).
        fidelity_source: Where ``fidelity`` was read from (:func:`read_garment_fidelity`),
            said under its table; ``None``: this run measured it.
        pw3d: :func:`clothwild.eval.pw3d.evaluate_pw3d`'s result, when the user has 3DPW:
            a section of its own beside the paper's 3DPW column (kept in
            ``results.json`` as ``pw3d``).
        ablation_fidelity: :func:`read_ablation_fidelity`'s comparisons of two variants'
            garments in 3D, each a table under the ablation claims (kept in
            ``results.json`` as ``variants_in_3d``, a list).

    Returns:
        The ``RESULTS.md`` path.
    """
    from clothwild.render.raster import png_bytes

    out = Path(out)
    methods = recon["methods"]
    # every method's BCC on the same photos (its own codes, the shared body fit); the
    # ClothNet evaluation (more people, the true bodies) under its own key
    results = {m: {"cd_mm": r.get("cd_mm"), "cd_median_mm": r.get("cd_median_mm"),
                   "surface_cd_mm": r.get("surface_cd_mm"),
                   "surface_cd_median_mm": r.get("surface_cd_median_mm"),
                   "s_per_image": r.get("s_per_image"),
                   "code_s_per_image": r.get("code_s_per_image"),
                   "model_s_per_image": r.get("model_s_per_image"), "people": r.get("people"),
                   "bcc": r.get("bcc"), "bcc_stderr": r.get("bcc_stderr"),
                   "bcc_per_photo": r.get("bcc_per_photo"),
                   "bcc_per_photo_stderr": r.get("bcc_per_photo_stderr")}
               for m, r in methods.items()}
    # the paired differences the claims are read on, and the claims as the report says
    # them, so that results.json alone can reproduce the verdicts
    for key in PAIRED_KEYS:
        if key in methods.get("clothwild", {}):
            results["clothwild"][key] = methods["clothwild"][key]
    results["claims"] = fits_claims(methods)
    if RELEASE_FITS in methods:
        results["claims_release_fits"] = fits_claims(methods, RELEASE_FITS)
    results["clothnet_eval"] = {k: clothnet_scores.get(k) for k in CLOTHNET_KEYS}
    if recon.get("seconds_source"):  # the seconds per image of a timing run of their own
        results["seconds_source"] = {k: recon["seconds_source"].get(k)
                                     for k in ("records", "methods", "photos", "people")}
    if recon.get("breakdown"):
        results["cd_breakdown"] = recon["breakdown"]
    if recon.get("bcc_breakdown"):
        results["bcc_breakdown"] = recon["bcc_breakdown"]
    if fidelity:
        results["garment_fidelity"] = fidelity
    if ablation_fidelity:  # not "ablation_...": those keys are the variants' own
        results["variants_in_3d"] = list(ablation_fidelity)
    for name, v in (ablations or {}).items():
        results[f"ablation_{name}"] = {k: v.get(k) for k in ABLATION_KEYS}
    if pw3d is not None:
        results["pw3d"] = {
            **{m: {k: r.get(k) for k in ("cd_mm", "cd_median_mm", "surface_cd_mm",
                                         "s_per_image", "model_s_per_image", "people")}
               for m, r in pw3d["methods"].items()},
            "bodynet": pw3d.get("bodynet"), "person_frames": pw3d.get("people"),
            "failures": pw3d.get("failures")}
    # strict JSON: a figure without a value (NaN, infinite) is null, not Python's NaN
    files = {"results.json": (json.dumps(finite(results), indent=2, allow_nan=False)
                              + "\n").encode(),
             "cd.png": png_bytes(bar_chart({m: r.get("cd_mm") for m, r in methods.items()},
                                           "mean aligned CD on the synthetic test split "
                                           "(lower is better)", "mm"))}
    p = PAPER
    lines = [
        "# clothwild results",
        "",
        "Our numbers are measured on clothwild's **synthetic** benchmark (held-out bodies,",
        "garments and scenes with exact 3D ground truth); the paper's on 3DPW (CD) and",
        "MSCOCO (BCC, existence, gender). They are different benchmarks: the columns sit",
        "side by side for orientation, not as a like-for-like comparison.",
        "",
        "## Reconstruction: aligned Chamfer distance (Tables 1-3 analogue)",
        "",
        f"{recon.get('people')} test photos ({recon.get('failures')} without a result"
        + (f"; one photo per person: {recon['photos_skipped']} photos of people already "
           "evaluated were skipped" if recon.get("photos_skipped") else "") + "); CD as",
        "the paper (rasterised face-centroid pairs, similarity alignment, mean of both",
        "directed nearest-vertex distances), and the same with point-to-surface distances.",
        "Each is the mean over the photos, as the release's evaluation prints it; the",
        "median CD beside it is less swayed by the few photos whose body fit fails.",
        "",
        "BCC: each method's garment codes decoded around the fitted body's canonical pose",
        "and scored on the same people's DensePose points (+- bootstrap standard error);",
        "per photo: each photo's accuracy per category averaged over the photos, as the",
        "release's evaluation averages it (the paper's figures); pooled: over all points.",
        "",
        "| method | CD (mm) | median CD (mm) | surface CD (mm) | BCC per photo | BCC pooled "
        "| s / image (this CPU, median) | of it, finding the codes | without pre-processing "
        "| paper CD on 3DPW (mm) | paper BCC (MSCOCO) "
        "| paper s / image (GPU, without pre-processing) |",
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for m, r in methods.items():
        lines.append(f"| {m} | {_f(r.get('cd_mm'), 1)} | {_f(r.get('cd_median_mm'), 1)} | "
                     f"{_f(r.get('surface_cd_mm'), 1)} | "
                     f"{_f(r.get('bcc_per_photo'))}{_pm(r.get('bcc_per_photo_stderr'))} | "
                     f"{_f(r.get('bcc'))}{_pm(r.get('bcc_stderr'))} | "
                     f"{_f(r.get('s_per_image'), 2)} | {_f(r.get('code_s_per_image'), 3)} | "
                     f"{_f(r.get('model_s_per_image'), 2)} | {_f(p['cd_mm'].get(m), 2)} | "
                     f"{_f(p['bcc'].get(m))} | {_f(p['s_per_image'].get(m), 2)} |")
    timing = recon.get("seconds_source")
    if timing is not None:
        lines += ["", f"Seconds per image (the three s / image columns and the speed claims "
                  f"below) of {', '.join(timing['methods'])}: the medians of a run of their "
                  f"own on {timing['people']} of these photos (`{timing['records']}`, its "
                  "command below), measured apart from the run that scored them."]
    claims = fits_claims(methods)
    if claims:
        lines += ["", "ClothWild against the SMPLicit fits (the paper's claim):", "", *claims]
    claims = fits_claims(methods, RELEASE_FITS)
    if claims:
        lines += ["", f"The same against SMPLicit's own fitting framework ({RELEASE_FITS}: "
                  "the release's near-body points, 100 random pixels a step, L1 "
                  "regulariser and decaying learning rate, the garments it fits; "
                  "`clothwild.eval.release_fits`):", "", *claims]
    body = recon.get("bodynet") or {}
    if body.get("people"):
        lines += [
            "",
            f"The body fit all methods share (BodyNet), on the same photos' true COCO-17 "
            f"keypoints ({body['people']} people, medians): "
            f"{_f(body.get('keypoint_px'), 1)} px 2D error, "
            f"PA-MPJPE {_f(body.get('pa_mpjpe_mm'), 1)} mm"
            + (f" (mean {_f(body['pa_mpjpe_mean_mm'], 1)} mm; "
               f"{100 * body['share_over_100mm']:.0f}% of the people at 100 mm or more)"
               if body.get("pa_mpjpe_mean_mm") is not None
               and body.get("share_over_100mm") is not None else "") + ".",
        ]
    parts = breakdown_lines(recon.get("breakdown") or [])
    if parts:
        lines += ["", "The same means on groups of the photos: by the body fit (BodyNet's "
                  "PA-MPJPE) and by each garment the person truly wears (a person is in "
                  "every group of a garment they wear); mm, with clothwild's paired "
                  "difference from the fits and its bootstrap error:", "", *parts]
    parts = bcc_breakdown_lines(recon.get("bcc_breakdown") or [])
    if parts:
        lines += ["", "BCC on the same photos and groups, with its three categories "
                  "(upper / lower / non-cloth: the accuracy on the DensePose points the true "
                  "parsing labels upper cloth or coat, pants or skirt, and neither); "
                  "clothwild's paired difference from the fits and its bootstrap error:",
                  "", *parts]
    lines += ["", "![CD](cd.png)", ""]
    if pw3d is not None:
        lines += pw3d_lines(pw3d)
    lines += [
        "## ClothNet: existence, gender, body-cloth correspondence",
        "",
        f"{clothnet_scores.get('people')} test people"
        + (f" ({clothnet_scores['distinct_people']} distinct: the synthetic splits show each "
           "person in several samples; the standard errors resample people, not samples)"
           if clothnet_scores.get("distinct_people") not in (None, clothnet_scores.get("people"))
           else "") + ".",
        "",
        "| metric | clothwild (synthetic) | paper (MSCOCO) |",
        "|---|---:|---:|",
        f"| existence accuracy | {_f(clothnet_scores.get('existence_acc'))} | "
        f"{p['existence_acc']} |",
        *gender_rows(clothnet_scores, p["gender_acc"]),
        *bcc_rows(clothnet_scores, p["bcc"]["clothwild"],
                  tuple(p["bcc_per_category"][c] for c in ("upper", "lower", "non_cloth"))),
    ]
    if clothnet_scores.get("existence_threshold") is not None:
        lines.append(f"| existence threshold of these decisions | "
                     f"{clothnet_scores['existence_threshold']:g} | 0.25 |")
    elif clothnet_scores.get("existence_acc") is not None:  # scores of before 2026-12-24
        lines.append(f"| existence threshold of these decisions | "
                     f"{LEGACY_EXISTENCE_THRESHOLD:g} (not recorded: the default before "
                     "2026-12-24) | 0.25 |")
    lines.append("")
    if clothnet_scores.get("bcc_ground_truth_garments") is not None:
        gt = clothnet_scores.get("bcc_ground_truth_per_category", {})
        lines += [
            f"The true garments themselves score BCC "
            f"{_f(clothnet_scores['bcc_ground_truth_garments'])} here (upper "
            f"{_f(gt.get('upper'))}, lower {_f(gt.get('lower'))}, non-cloth "
            f"{_f(gt.get('non_cloth'))}): our garments are often looser than the metric's "
            "3 cm coverage radius (wide tops, coats, flared skirts). A network can score "
            "more: the DensePose loss asks for garment points within the same 3 cm of the "
            "labelled skin, so its garments may hug the body more than the true ones do; "
            "BCC alone does not say which garments are more faithful (the aligned CD above "
            "does).",
            "",
        ]
    if clothnet_source:
        sha = clothnet_scores.get("weights_sha256")
        lines += [f"These scores are read from `{clothnet_source}` (`--clothnet-results`), an "
                  "earlier evaluation; this run did not evaluate ClothNet again"
                  + (f" (the weights' sha256 {sha[:12]}..., checked)." if sha else
                     " (it does not record which weights it scored: not checked)."), ""]
    lines += fidelity_lines(fidelity, fidelity_source)
    lines += [
        "## Ablations (Table 4 analogue)",
        "",
    ]
    if ablations:
        mark = {True: "yes", False: "no"}
        lines += ["| DensePose | silhouette | regulariser | BCC (ours) | existence | gender "
                  "| code RMS | BCC (paper, MSCOCO) |", "|---|---|---|---:|---:|---:|---:|---:|"]
        for k, v in ablations.items():
            flags = ABLATIONS.get(k)
            cols = (" | ".join(mark[f] for f in flags) if flags
                    else f"{CONTROLS.get(k, k)} | |")
            lines.append(f"| {cols} | {_f(v.get('bcc'))}{_pm(v.get('bcc_stderr'))} | "
                         f"{_f(v.get('existence_acc'))} | "
                         f"{_f(v.get('gender_acc'))} | {_f(v.get('code_rms'))} | "
                         f"{_f(p['ablation_bcc'].get(k))} |")
        claims = ablation_order({k: v["bcc"] for k, v in ablations.items()
                                 if v.get("bcc") is not None},
                                stderr={k: v.get("bcc_stderr") for k, v in ablations.items()},
                                paired={k: v.get("bcc_paired_stderr") or {}
                                        for k, v in ablations.items()})
        lines += ["", "BCC +- its bootstrap standard error over the people; code RMS: the root "
                  "mean square of the predicted latent codes (0: the mean garment). "
                  + ("The paper's claims on these numbers:" if claims else
                     "None of the paper's claims compares these variants alone (each "
                     "needs two of them)."), ""]
        lines += [f"- {c}: **{'holds' if ok else 'does not hold'}** ({d})"
                  for c, ok, d in claims]
        lines += _control_reading(ablations)
        lines += regulariser_reading(ablations, all(
            ok for c, ok, _ in claims if c.startswith("without the regulariser")),
            ablation_fidelity)
        for fid in ablation_fidelity:
            lines += ablation_fidelity_lines(fid)
        if ablation_notes:
            lines += ["", ablation_notes]
    else:
        lines += ["Not run for this report: each variant is a full ClothNet training on the",
                  "same data and steps (`clothwild train clothnet --config ...` with",
                  "`loss_weights` and `silhouette`); pass them with `--ablation NAME=WEIGHTS`.",
                  "The paper's order: DensePose 0.689 >= DensePose + silhouette 0.684 >",
                  "silhouette 0.644; without the regulariser 0.381."]
    lines += ["", "## Commands", "", "```sh", *commands, "```"]
    if notes:
        lines += ["", "## Notes", "", notes]
    files["RESULTS.md"] = ("\n".join(lines) + "\n").encode()
    atomic_write_files(out, files)  # the three or none
    return out / "RESULTS.md"
