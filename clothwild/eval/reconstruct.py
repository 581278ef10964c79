"""``clothwild eval reconstruct``: aligned Chamfer distance on the synthetic benchmark.

For the main person of each photo of a synthetic split (full 3D ground truth), the photo
pipeline runs from the person's ground-truth box, and the aligned CD
(:mod:`clothwild.eval.chamfer`) of the clothed result (body and garments merged) against
the ground truth (the posed Anny body and the posed garment meshes the photo was
rendered from; hair left out, as the reconstruction has none) is measured, in the photo
with both cameras, for methods that share the same body fit:

* ``clothwild``: the garments ClothNet predicts, with its codes;
* ``mean_garments``: the same garments with ``z = 0`` (the mean garment of each type);
* ``body_only``: no garments;
* ``smplicit_fits``: codes fitted at test time to the ground-truth parsing with the
  silhouette loss, 200 iterations (:mod:`clothwild.eval.fits`), for the garments the
  parsing shows (the paper's "SMPLicit fits");
* ``smplicit_release_fits`` (a diagnostic, not among the default :data:`METHODS`): the
  codes fitted by SMPLicit's own fitting framework (:mod:`clothwild.eval.release_fits`:
  the release's near-body points, 100 random pixels a step, L1 regulariser, decaying
  learning rate, and the garments it fits: those with 200 pixels to fit), to the same
  ground-truth parsing;
* ``clothwild_true_garments`` (a diagnostic, not among the default :data:`METHODS`):
  ClothNet's codes for the garments the ground-truth parsing shows, the fits' garments,
  instead of those its existence head picks. Against ``clothwild`` it measures what the
  existence errors cost; against ``smplicit_fits`` it compares codes with codes, both
  given the same garments.

Each method's garments are also scored with BCC (:mod:`clothwild.eval.bcc`, the paper's
Table 2 compares it between ClothWild and the fits on MSCOCO): their canonical meshes around the
fitted body's canonical pose, checked against the person's DensePose points
(:func:`clothwild.eval.clothnet.canonical_bcc_counts`); ``body_only`` covers nothing.

**The test set's CD** is the mean over its photos, as the release's 3DPW evaluation
prints it (``np.mean`` of the per-photo distances); the median is reported beside it.
The two can disagree: a photo whose body fit fails scores 100 mm or more for every
method, and how each method's garments fare on those few photos moves the mean far more
than the median. (Reports before stop 26 gave the median alone, under the name CD.)

**Seconds per image** are measured twice: end to end (``s_per_image``: the photo
pipeline from the box, detection and body fit included; each baseline adds its own work to
the shared part), and as the paper measures them (``model_s_per_image``; its Table 3 and
the supplementary's component table "exclude pre-processing stages, such as 3D body pose
estimation, human segmentation, and cloth segmentations"): the network that finds the
codes (ClothNet, or the fits' optimisation) plus decoding, marching cubes, smoothing and
posing, each stage's seconds added up: the garments decode two at a time, one per core, and
both workers' seconds count, so this is closer to CPU time than to wall clock (on a
machine whose two workers slow each other down it can exceed ``s_per_image``).
``mean_garments`` counts ClothNet, which chooses its garments; ``body_only`` has no such
time.

It also scores the shared body fit (BodyNet) on the true COCO-17 keypoints: the 2D error
in pixels and the PA-MPJPE in mm (:mod:`clothwild.eval.keypoints`).

**One photo per person.** The synthetic splits show each person (body and clothes) in
``group_size`` = 4 consecutive samples, with other poses, cameras and scenes. By default
only the first photo of each person is evaluated, so ``limit`` photos are ``limit``
different people and the medians and bootstrap errors rest on independent people
(``one_per_person=False`` takes every photo, as the release's test loop would).

**Records.** A person costs about 20 s here (most of it the fits' 200 steps per garment),
so a few hundred people take hours. With ``records`` every photo's scores are kept in a
JSON file as soon as they exist (:func:`summarise_records` turns them into the result): an
interrupted run resumes where it stopped, and a larger ``limit`` evaluates only the people
past the earlier run's. A ClothNet that differs from an earlier run's only in its code heads
(a refit of the codes, :mod:`clothwild.train.heads`) can take that run's scores of the
methods that read no codes (``baselines``: the fits, body only, mean garments) and run
clothwild alone, about 3 s a person instead of 18 (idle, the 2-core CPU).

**Where the methods differ** (:func:`cd_breakdown`, the result's ``breakdown``): the same
means and clothwild's paired differences on groups of the photos, by the body fit
(BodyNet's PA-MPJPE under or at least :data:`POOR_BODY_FIT_MM`) and by each garment the
person truly wears. A difference over all photos can hide opposite ones in groups (a
garment the codes of one method render worse), and the body fit, shared by all, decides
most of the CD. :func:`bcc_breakdown` (``bcc_breakdown``) does the same for BCC and its
three categories, on all photos and on the same groups.
"""

from __future__ import annotations

import json
import re
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import torch

from clothwild.errors import AssetError
from clothwild.eval.chamfer import aligned_chamfer
from clothwild.render.raster import merge_meshes

__all__ = ["CODE_FREE_METHODS", "DIAGNOSTICS", "MESH_STAGES", "METHODS", "POOR_BODY_FIT_MM",
           "RECORDS_FORMAT", "PhotoMethods", "bcc_breakdown", "cd_breakdown", "check_methods",
           "check_records_file", "decode_around_fit", "evaluate_reconstruction",
           "first_photos", "mean_garment_codes", "method_names", "summarise_records",
           "synthetic_ground_truth", "true_garment_codes", "worn_garments"]

METHODS = ("clothwild", "mean_garments", "body_only", "smplicit_fits")
#: Methods that may be asked for by name but are not run by default (module docstring).
DIAGNOSTICS = ("clothwild_true_garments", "true_codes", "smplicit_release_fits")


#: BodyNet's PA-MPJPE (mm) from which :func:`cd_breakdown` calls a body fit poor.
POOR_BODY_FIT_MM = 100.0


def method_names(methods: Sequence[str], what: str = "methods") -> tuple[str, ...]:
    """``methods`` as a tuple, refusing a single string (``"clothwild"`` read as 'c',
    'l', 'o', ...) with a ``ValueError`` naming ``what``."""
    if isinstance(methods, str):
        raise ValueError(f"{what}: expected a sequence of method names, got the string "
                         f"{methods!r}")
    return tuple(methods)


def check_methods(methods: Sequence[str], what: str = "methods") -> tuple[str, ...]:
    """``methods`` as a tuple, or ``ValueError`` naming ``what`` if one is unknown (or
    none is given); :data:`METHODS` and :data:`DIAGNOSTICS` are known."""
    methods = method_names(methods, what)
    unknown = sorted(set(methods) - set(METHODS) - set(DIAGNOSTICS))
    if unknown or not methods:
        raise ValueError(f"{what}: unknown {unknown}; expected some of "
                         f"{list(METHODS) + list(DIAGNOSTICS)}")
    return methods


def _gt_doc(root: Path, split: str, index: int) -> dict:
    """The per-sample ground-truth JSON of a synthetic split."""
    from clothwild.data.files import read_json

    return read_json(root / "gt" / split / f"{index:08d}.json", "ground truth of a "
                     "synthetic sample (clothwild synth's gt/SPLIT/NNNNNNNN.json)")


def read_gt_meshes(path: Path, keys: list[str]) -> dict[str, np.ndarray]:
    """``{key_verts, key_faces}`` arrays of a synthetic sample's ground-truth mesh archive
    (``gt/SPLIT/NNNNNNNN_meshes.npz``), or a :class:`~clothwild.data.sample.DataError`
    naming the file."""
    from clothwild.data.sample import DataError

    what = "a synthetic sample's ground-truth mesh archive (.npz)"
    try:
        with np.load(path, allow_pickle=False) as archive:
            return {f"{k}_{part}": archive[f"{k}_{part}"] for k in keys
                    for part in ("verts", "faces")}
    except KeyError as err:
        raise DataError(f"{path}: no array {err.args[0].split()[0]!r}; expected "
                        f"{what}") from None
    except ValueError as err:  # not an archive (numpy: "pickled data"), or a bad array
        from clothwild.data.files import npz_error_reason

        raise DataError(f"{path}: {npz_error_reason(err)}; expected {what}") from None
    except (OSError, EOFError) as err:
        raise DataError(f"{path}: cannot read ({err}); expected {what}") from None


def synthetic_ground_truth(root: Path, split: str, index: int, model: Any,
                           doc: dict | None = None
                           ) -> tuple[dict, tuple[np.ndarray, np.ndarray], Any]:
    """``(gt doc, clothed mesh of the main person, its raster camera)`` of a sample
    (``doc``: its ground-truth JSON when already read)."""
    from clothwild.body.model import BodyShape
    from clothwild.render.raster import Camera

    if doc is None:
        doc = _gt_doc(root, split, index)
    person = doc["people"][0]
    names = list(model.shape_names)
    betas = tuple(float(person["betas"][n]) for n in names)
    rest = model.rest(BodyShape(person["gender"], betas))
    pose = torch.tensor(np.asarray(person["pose"]["axis_angle"]).reshape(1, -1),
                        dtype=torch.float32)
    out = model.forward(rest, model.rotations_from_pose(pose),
                        torch.tensor([person["translation"]], dtype=torch.float32))
    parts = [(out.verts[0].detach().double().numpy(), model.faces)]
    keys = [key for g in person["garments"] for key in g["meshes"]]
    meshes = read_gt_meshes(root / doc["meshes"], keys)
    parts += [(meshes[f"{key}_verts"], meshes[f"{key}_faces"]) for key in keys]
    c = doc["camera"]
    cam = Camera("pinhole", int(c["width"]), int(c["height"]), R=np.asarray(c["R"]),
                 t=np.asarray(c["t"]), focal=float(c["focal"]),
                 principal=np.asarray(c["principal"]) + 0.5)
    return doc, merge_meshes(parts)[:2], cam


#: ``format`` of a records file (:func:`evaluate_reconstruction`'s ``records``).
RECORDS_FORMAT = "clothwild.eval.reconstruct.records/1"
#: The photo pipeline's stages from the codes to the posed meshes (its ``timings`` keys).
MESH_STAGES = ("decoding", "marching_cubes", "smoothing", "posing")


def _score_photo(root: Path, split: str, path: Path, doc: dict, pipe: Any, charts: Any,
                 methods: tuple[str, ...], fits: Any, people_dp: Any,
                 dp_index: dict, release_fits: Any = None) -> dict[str, Any]:
    """Everything one photo contributes, as a JSON-serialisable record.

    Returns:
        ``{"index", "person", "result" (False: no box, or the pipeline found no person),
        "bcc_key" (who the BCC counts show, ``None`` without DensePose points), "kp_px",
        "kp_mm", "methods": {name: {"cd_mm", "surface_cd_mm", "seconds", "code_seconds",
        "bcc"}}}``; a method's CD entries are ``None`` when its meshes share too few
        pixels with the ground truth, its ``bcc`` counts ``None`` without DensePose points.
    """
    from clothwild.eval.clothnet import canonical_bcc_counts, decoded_bcc_counts
    from clothwild.eval.keypoints import fit_keypoint_errors
    from clothwild.photo import fit_raster_camera

    index = int(path.stem)
    key = doc["people"][0].get("person_key") if doc["people"] else None
    rec: dict[str, Any] = {"index": index,
                           "person": str(key if key is not None else f"photo {index}"),
                           "result": False, "bcc_key": None, "kp_px": None, "kp_mm": None,
                           "methods": {}}
    doc, gt, gt_cam = synthetic_ground_truth(root, split, index, pipe.body_model, doc)
    box = doc["people"][0]["box"]
    if box is None:
        return rec
    t0 = time.perf_counter()
    try:
        r = pipe.reconstruct(path, bbox=box)
    except AssetError:  # a model file (a ValueError too): every photo would fail alike
        raise
    except ValueError:  # no person found, a box outside the photo
        return rec
    # the first photo loads the models (its "models" stage): not a cost of the photo
    t_full = time.perf_counter() - t0 - r.timings.get("models", 0.0)
    rec["result"] = True
    person = doc["people"][0]
    if charts is not None and r.rig is not None and "keypoints_3d" in person:
        px, mm = fit_keypoint_errors(np.asarray(r.body.vertices), r.rig.world[:, :3, 3],
                                     charts, pipe.body_model.joint_names, r.fit.focal,
                                     r.fit.principal, person)
        rec["kp_px"] = None if px is None else float(px)
        rec["kp_mm"] = None if mm is None else float(mm)
    cam = fit_raster_camera(r.fit, gt_cam.width, gt_cam.height)
    p = PhotoMethods.of(pipe, r, t_full, methods)
    body, base, t_net = p.body, p.base, p.t_net
    preds, cost, code_cost, model_cost, canonical = (p.preds, p.cost, p.code_cost,
                                                     p.model_cost, p.canonical)
    shown = lip = None  # the true parsing and its garments, read once for those that use it
    if {"smplicit_fits", "clothwild_true_garments", "smplicit_release_fits"} & set(methods):
        from clothwild.data.parsing import read_parsing
        from clothwild.eval.fits import garments_in_parsing

        lip = read_parsing(root / "parsing" / split / f"{index + 1}_{person['ann_id']}.png")
        shown = garments_in_parsing(lip)
    if {"smplicit_fits", "smplicit_release_fits"} & set(methods):  # the fits' posed body
        model = pipe.body_model.for_shape(r.fit.shape)
        posed = model.forward(model.rest(r.fit.shape), r.fit.rotations, r.fit.translation)
    if "clothwild_true_garments" in methods:
        if not r.codes:
            raise ValueError("clothwild_true_garments needs ClothNet's codes for every "
                             "garment (PhotoReconstruction.codes); this result has none")
        (preds["clothwild_true_garments"], t_true,
         canonical["clothwild_true_garments"]) = decode_around_fit(
            pipe, r, {g: r.codes[g] for g in shown}, body)
        cost["clothwild_true_garments"] = base + t_true
        code_cost["clothwild_true_garments"] = r.timings.get("clothnet")
        model_cost["clothwild_true_garments"] = t_net + t_true
    if "true_codes" in methods:
        preds["true_codes"], t_known, canonical["true_codes"] = decode_around_fit(
            pipe, r, true_garment_codes(root, split, index, person, pipe.cloth_assets), body)
        cost["true_codes"] = base + t_known
        model_cost["true_codes"] = t_known
    if "smplicit_fits" in methods:
        from clothwild.eval.fits import FitsConfig, fit_garment_codes

        codes, t_fit = fit_garment_codes(model, pipe.cloth_assets, r.fit, posed,
                                         shown, fits or FitsConfig())
        preds["smplicit_fits"], t_mesh, canonical["smplicit_fits"] = decode_around_fit(
            pipe, r, codes, body)
        cost["smplicit_fits"] = base + t_fit + t_mesh
        code_cost["smplicit_fits"] = t_fit
        model_cost["smplicit_fits"] = t_fit + t_mesh
    if "smplicit_release_fits" in methods:
        from clothwild.eval.release_fits import ReleaseFitsConfig, fit_release_codes

        codes, t_fit = fit_release_codes(model, pipe.cloth_assets, r.fit, posed, lip,
                                         release_fits or ReleaseFitsConfig())
        (preds["smplicit_release_fits"], t_mesh,
         canonical["smplicit_release_fits"]) = decode_around_fit(pipe, r, codes, body)
        cost["smplicit_release_fits"] = base + t_fit + t_mesh
        code_cost["smplicit_release_fits"] = t_fit
        model_cost["smplicit_release_fits"] = t_fit + t_mesh
    bcc: dict[str, Any] = {}
    dp_i = dp_index.get((index + 1, person["ann_id"]))
    if dp_i is not None:
        sample = people_dp[dp_i]
        rec["bcc_key"] = rec["person"]
        if "clothwild" in methods and set(r.params["garments"]) <= set(r.canonical):
            # the pipeline's own canonical meshes: what decoding its codes again gives
            bcc["clothwild"] = canonical_bcc_counts(
                pipe.body_model, r.fit.shape,
                {g: r.canonical[g] for g in r.params["garments"]},
                sample.dp_vertex, sample.cloth_label)
        elif "clothwild" in methods:
            codes_cw = {g: (torch.tensor(v["z_cut"]), torch.tensor(v["z_style"]))
                        for g, v in r.params["garments"].items()}
            bcc["clothwild"] = decoded_bcc_counts(
                pipe.body_model, r.fit.shape, codes_cw, pipe.cloth_assets,
                sample.dp_vertex, sample.cloth_label, pipe.config.recon)
        for m, meshes in canonical.items():
            if m in methods:
                bcc[m] = canonical_bcc_counts(pipe.body_model, r.fit.shape, meshes,
                                              sample.dp_vertex, sample.cloth_label)
    rec["methods"] = p.scores(methods, cam, gt, gt_cam, bcc)
    return rec


@dataclass
class PhotoMethods:
    """What every benchmark scores from one photo result: the meshes and seconds of
    ``clothwild``, ``body_only`` and (when asked for) ``mean_garments``; the synthetic
    evaluation adds its other methods to the same dicts.

    Attributes:
        body: The posed body mesh ``(verts, faces)``.
        base: The seconds of the photo pipeline without decoding (body only's).
        t_net: ClothNet's seconds.
        preds: Method -> its posed meshes merged ``(verts, faces)``.
        cost: Method -> seconds end to end.
        code_cost: Method -> seconds spent finding the codes.
        model_cost: Method -> seconds as the paper times them (its Table 3 and
            supplementary: from the codes' network to the posed meshes, without the
            pre-processing: detection, body fit, segmentation).
        canonical: Method -> garment -> canonical mesh vertices, for BCC (the photo result
            keeps only posed meshes, so a baseline's codes are decoded again).
    """

    body: tuple[np.ndarray, np.ndarray]
    base: float
    t_net: float
    preds: dict[str, tuple[np.ndarray, np.ndarray]]
    cost: dict[str, float]
    code_cost: dict[str, float | None]
    model_cost: dict[str, float]
    canonical: dict[str, dict]

    @classmethod
    def of(cls, pipe: Any, r: Any, t_full: float, methods: Sequence[str]) -> PhotoMethods:
        """From a photo result ``r`` that took ``t_full`` seconds (models' loading apart)."""
        body = (np.asarray(r.body.vertices), np.asarray(r.body.faces))
        garments = [(np.asarray(m.vertices), np.asarray(m.faces)) for m in r.garments.values()]
        base = t_full - r.timings.get("decoding", 0)
        t_net = r.timings.get("clothnet", 0.0)
        out = cls(body, base, t_net,
                  preds={"clothwild": merge_meshes([body, *garments])[:2], "body_only": body},
                  cost={"clothwild": t_full, "body_only": base},
                  code_cost={"clothwild": r.timings.get("clothnet")},
                  model_cost={"clothwild": t_net + sum(r.timings.get(k, 0.0)
                                                       for k in MESH_STAGES)},
                  canonical={"body_only": {}})
        if "mean_garments" in methods:
            (out.preds["mean_garments"], t_mean,
             out.canonical["mean_garments"]) = decode_around_fit(
                pipe, r, mean_garment_codes(r.params["garments"]), body)
            out.cost["mean_garments"] = base + t_mean
            out.model_cost["mean_garments"] = t_net + t_mean
        return out

    def scores(self, methods: Sequence[str], cam: Any, gt: tuple[np.ndarray, np.ndarray],
               gt_cam: Any, bcc: dict[str, Any] | None = None) -> dict[str, dict[str, Any]]:
        """Each method's record entry: its aligned CD against ``gt`` (``None`` when the
        meshes share too few pixels), seconds and BCC counts (``bcc``: method -> counts)."""
        bcc = bcc or {}
        out = {}
        for m in methods:
            res = aligned_chamfer(self.preds[m], cam, gt, gt_cam)
            code, model = self.code_cost.get(m), self.model_cost.get(m)
            out[m] = {"cd_mm": None if res is None else float(res.cd_mm),
                      "surface_cd_mm": None if res is None else float(res.surface_cd_mm),
                      "seconds": float(self.cost[m]),
                      "code_seconds": None if code is None else float(code),
                      "model_seconds": None if model is None else float(model),
                      "bcc": None if m not in bcc else bcc[m].to_doc()}
        return out


def mean_garment_codes(garments: Sequence[str]) -> dict[str, tuple[torch.Tensor, torch.Tensor]]:
    """``z = 0`` (the mean garment of each type) for ``garments`` (``mean_garments``)."""
    from clothwild.cloth.config import garment_config

    return {g: (torch.zeros(garment_config(g).n_z_cut), torch.zeros(garment_config(g).n_z_style))
            for g in garments}


def decode_around_fit(pipe: Any, r: Any, codes: dict[str, tuple[torch.Tensor, torch.Tensor]],
                       body: tuple[np.ndarray, np.ndarray]
                       ) -> tuple[tuple[np.ndarray, np.ndarray], float, dict[str, np.ndarray]]:
    """A method's garment codes decoded around a photo result's fitted body (with SMPL,
    the fitted gender's own model, as the photo pipeline decodes; the pipeline's model is
    the neutral one).

    Returns:
        ``(posed body and garments merged (vertices, faces), seconds of the decoding,
        garment -> canonical mesh vertices)``.
    """
    from clothwild.recon.pipeline import reconstruct

    t0 = time.perf_counter()
    out = reconstruct(pipe.body_model.for_shape(r.fit.shape), r.fit.shape, r.fit.rotations,
                      codes, pipe.cloth_assets, r.fit.translation, pipe.config.recon)
    seconds = time.perf_counter() - t0
    merged = merge_meshes([body, *[g.posed for g in out.garments.values()]])[:2]
    return merged, seconds, {g: res.canonical[0] for g, res in out.garments.items()}


def true_garment_codes(root: Path, split: str, index: int, person: dict[str, Any],
                       assets: Any) -> dict[str, tuple[torch.Tensor, torch.Tensor]]:
    """The true codes of the garments a synthetic person wears (``true_codes``).

    Args:
        root, split, index: Where the person's ground truth lies (named in errors).
        person: Its entry in the ground-truth JSON (``garments``: ``type``, ``code``).
        assets: The pipeline's cloth model; the codes are those of clothwild's own.

    Returns:
        Garment -> ``(z_cut, z_style)`` float32.

    Raises:
        ValueError: If the cloth model is not clothwild's, a garment has no code (data
            written without the cloth model's files) or a code of the wrong length.
    """
    from clothwild.cloth.config import garment_config

    path = root / "gt" / split / f"{index:08d}.json"
    if getattr(assets, "name", None) != "clothwild":
        raise ValueError(f"true_codes: {path} holds codes of clothwild's own cloth model; "
                         f"this pipeline decodes with {getattr(assets, 'name', assets)!r}")
    out = {}
    for g in person["garments"]:
        cfg = garment_config(g["type"])
        code = g.get("code")
        n = cfg.n_z_cut + cfg.n_z_style
        if code is None or len(code) != n:
            found = "no code" if code is None else f"a code of {len(code)} values"
            raise ValueError(f"true_codes: {path}: the {g['type']} has {found}, expected {n} "
                             "(data written without the cloth model's files?)")
        z = torch.tensor(code, dtype=torch.float32)
        out[g["type"]] = (z[:cfg.n_z_cut], z[cfg.n_z_cut:])
    return out


def worn_garments(doc: dict[str, Any]) -> tuple[str, ...]:
    """The garment types the main person of a synthetic ground-truth JSON wears."""
    return tuple(g["type"] for g in doc["people"][0]["garments"])


def _photo_groups(scored: list[dict[str, Any]], worn: dict[int, Sequence[str]] | None,
                  poor_fit_mm: float) -> list[tuple[str, list[dict[str, Any]]]]:
    """:func:`cd_breakdown`'s and :func:`bcc_breakdown`'s groups of the records
    ``scored``: the body fit under ``poor_fit_mm`` and at or over it, then (with
    ``worn``) one per garment type in :data:`clothwild.names.GARMENTS` order."""
    from clothwild.names import GARMENTS

    groups = [(f"body fit PA-MPJPE < {poor_fit_mm:g} mm",
               [r for r in scored if r["kp_mm"] is not None and r["kp_mm"] < poor_fit_mm]),
              (f"body fit PA-MPJPE >= {poor_fit_mm:g} mm",
               [r for r in scored if r["kp_mm"] is not None and r["kp_mm"] >= poor_fit_mm])]
    if worn is not None:
        groups += [(f"wearing {g}", [r for r in scored if g in worn.get(r["index"], ())])
                   for g in GARMENTS]
    return groups


def cd_breakdown(records: list[dict[str, Any]], worn: dict[int, Sequence[str]] | None = None,
                 methods: tuple[str, ...] = METHODS,
                 poor_fit_mm: float = POOR_BODY_FIT_MM) -> list[dict[str, Any]]:
    """Each method's mean CD, and clothwild's paired difference from the others, on
    groups of the photos.

    The groups: the body fit under ``poor_fit_mm`` of PA-MPJPE and at or over it (photos
    whose record has a ``kp_mm``), then, with ``worn``, one per garment type that some
    person wears (in :data:`clothwild.names.GARMENTS` order). A group holds the photos
    where every method has a CD, so its means compare like with like.

    Args:
        records: :func:`evaluate_reconstruction`'s per-photo records.
        worn: Photo index -> the garment types its main person wears
            (:func:`worn_garments`); ``None``: the body-fit groups alone.
        methods: The methods, ``clothwild`` among them for the differences.
        poor_fit_mm: The PA-MPJPE that splits the body fits.

    Returns:
        ``[{"group", "people", "cd_mm": {method: mean}, "difference_mm": {method:
        clothwild's mean - its}, "stderr": {method: paired bootstrap error of that
        difference}}]``, the empty groups left out (differences only with ``clothwild``
        among ``methods``).
    """
    from clothwild.eval.chamfer import mean_difference_stderr

    scored = [r for r in records if r["result"]
              and all(r["methods"][m]["cd_mm"] is not None for m in methods)]
    out = []
    for label, group in _photo_groups(scored, worn, poor_fit_mm):
        if not group:
            continue
        cd = {m: np.array([r["methods"][m]["cd_mm"] for r in group]) for m in methods}
        keys = [r["person"] for r in group]
        entry: dict[str, Any] = {"group": label, "people": len(group),
                                 "cd_mm": {m: float(v.mean()) for m, v in cd.items()},
                                 "difference_mm": {}, "stderr": {}}
        if "clothwild" in cd:
            for m in methods:
                if m != "clothwild":
                    entry["difference_mm"][m] = float((cd["clothwild"] - cd[m]).mean())
                    entry["stderr"][m] = mean_difference_stderr(cd["clothwild"], cd[m],
                                                                keys=keys)
        out.append(entry)
    return out


def bcc_breakdown(records: list[dict[str, Any]], worn: dict[int, Sequence[str]] | None = None,
                  methods: tuple[str, ...] = METHODS,
                  poor_fit_mm: float = POOR_BODY_FIT_MM) -> list[dict[str, Any]]:
    """Each method's BCC and its three categories (upper, lower, non-cloth), and
    clothwild's paired difference from the others, on all photos and on
    :func:`cd_breakdown`'s groups.

    BCC averages three accuracies, and a method can gain in one category what it loses
    in another (a garment that hugs the body covers the labelled skin it should not, a
    loose one leaves the labelled cloth uncovered): the categories say which.

    Args:
        records: :func:`evaluate_reconstruction`'s per-photo records.
        worn: Photo index -> the garment types its main person wears
            (:func:`worn_garments`); ``None``: all photos and the body-fit groups.
        methods: The methods, ``clothwild`` among them for the differences.
        poor_fit_mm: The PA-MPJPE that splits the body fits.

    Returns:
        ``[{"group", "people", "bcc": {method: BCC}, "bcc_per_category": {method:
        {category: accuracy}}, "difference": {method: clothwild's BCC - its}, "stderr":
        {method: paired bootstrap error of that difference (people resampled)}}]``, the
        first group ``"all photos"``, the empty groups left out; a photo is in a group when
        it has DensePose points (``bcc_key``) and every method's counts.
    """
    from clothwild.eval.bcc import BCCCounts, bcc_difference_stderr

    scored = [r for r in records if r["result"] and r["bcc_key"] is not None
              and all(r["methods"][m].get("bcc") is not None for m in methods)]
    out = []
    for label, group in [("all photos", scored), *_photo_groups(scored, worn, poor_fit_mm)]:
        if not group:
            continue
        keys = [r["bcc_key"] for r in group]
        counts = {m: [BCCCounts.from_doc(r["methods"][m]["bcc"]) for r in group]
                  for m in methods}
        pooled = {}
        for m in methods:
            pooled[m] = BCCCounts()
            for c in counts[m]:
                pooled[m] += c
        entry: dict[str, Any] = {
            "group": label, "people": len(set(keys)),
            "bcc": {m: pooled[m].bcc() for m in methods},
            "bcc_per_category": {m: pooled[m].accuracy() for m in methods},
            "difference": {}, "stderr": {}}
        if "clothwild" in methods:
            for m in methods:
                if m != "clothwild" and entry["bcc"]["clothwild"] is not None \
                        and entry["bcc"][m] is not None:
                    entry["difference"][m] = entry["bcc"]["clothwild"] - entry["bcc"][m]
                    entry["stderr"][m] = bcc_difference_stderr(counts["clothwild"], counts[m],
                                                               keys=keys)
        out.append(entry)
    return out


def median_seconds(records: list[dict[str, Any]], method: str) -> dict[str, Any]:
    """``method``'s median seconds per image over the ``records`` that scored it:
    ``{"s_per_image", "code_s_per_image", "model_s_per_image", "model_s_people"}``.

    ``s_per_image``: end to end; ``code_s_per_image``: the part spent finding the garment
    codes (ClothNet's forward pass, the fits' optimisation; the rest, detection, body fit
    and meshing, is shared; ``None`` for the methods that find none);
    ``model_s_per_image``: the paper's protocol, without pre-processing (absent from
    records of before stop 23; ``model_s_people`` counts the records that have it).
    """
    seconds, code, model = [], [], []
    for r in records:
        e = r["methods"].get(method) if r["result"] else None
        if e is None or e["cd_mm"] is None:
            continue
        seconds.append(e["seconds"])
        if e["code_seconds"] is not None:
            code.append(e["code_seconds"])
        if e.get("model_seconds") is not None:
            model.append(e["model_seconds"])

    def median(v: list[float]) -> float | None:
        return float(np.median(v)) if v else None

    return {"s_per_image": median(seconds), "code_s_per_image": median(code),
            "model_s_per_image": median(model), "model_s_people": len(model)}


def summarise_records(records: list[dict[str, Any]], methods: tuple[str, ...] = METHODS,
                      photos_skipped: int = 0,
                      worn: dict[int, Sequence[str]] | None = None) -> dict[str, Any]:
    """:func:`evaluate_reconstruction`'s result from its per-photo records, in order
    (``worn``: each photo's garments, for :func:`cd_breakdown`'s groups by garment)."""
    from clothwild.eval.bcc import (
        BCCCounts,
        bcc_difference_stderr,
        bcc_stderr,
        per_photo_bcc,
        per_photo_bcc_difference_stderr,
        per_photo_bcc_stderr,
        pool_by_person,
    )
    from clothwild.eval.chamfer import mean_difference_stderr, median_difference_stderr

    person_of = {r["index"]: r["person"] for r in records}
    bcc_keys = [r["bcc_key"] for r in records if r["result"] and r["bcc_key"] is not None]
    bcc_people = {m: [BCCCounts.from_doc(r["methods"][m]["bcc"]) for r in records
                      if r["result"] and r["bcc_key"] is not None] for m in methods}
    rows: dict[str, list[tuple[float, float]]] = {m: [] for m in methods}
    cd_by_photo: dict[str, dict[int, float]] = {m: {} for m in methods}
    for r in records:
        if not r["result"]:
            continue
        for m in methods:
            e = r["methods"][m]
            if e["cd_mm"] is None:
                continue
            rows[m].append((e["cd_mm"], e["surface_cd_mm"]))
            cd_by_photo[m][r["index"]] = e["cd_mm"]
    summary = {}
    # one entry per person (a photo each by default), the units the bootstraps resample
    by_person = {m: pool_by_person(bcc_people[m], bcc_keys) for m in methods}
    for m in methods:
        v = np.asarray(rows[m]) if rows[m] else np.zeros((0, 2))
        # the release's CD is the mean over the photos; the median beside it
        summary[m] = {"cd_mm": float(np.mean(v[:, 0])) if len(v) else None,
                      "cd_median_mm": float(np.median(v[:, 0])) if len(v) else None,
                      "surface_cd_mm": float(np.mean(v[:, 1])) if len(v) else None,
                      "surface_cd_median_mm": float(np.median(v[:, 1])) if len(v) else None,
                      "people": len(v), **median_seconds(records, m)}
        pooled = BCCCounts()
        for c in bcc_people[m]:
            pooled += c
        photo_bcc, photo_cats = per_photo_bcc(bcc_people[m])
        summary[m].update({"bcc": pooled.bcc(), "bcc_stderr": bcc_stderr(by_person[m]),
                           "bcc_per_category": pooled.accuracy(),
                           "bcc_people": len(bcc_people[m]),
                           # the release's average: each photo's accuracy, then the mean
                           "bcc_per_photo": photo_bcc,
                           "bcc_per_photo_stderr": per_photo_bcc_stderr(bcc_people[m],
                                                                        bcc_keys),
                           "bcc_per_photo_per_category": photo_cats})
    if "clothwild" in summary:
        # every method is scored on the same people, in the same order
        summary["clothwild"]["bcc_paired_stderr"] = {
            m: bcc_difference_stderr(by_person["clothwild"], by_person[m])
            for m in methods if m != "clothwild"}
        summary["clothwild"]["bcc_per_photo_paired_stderr"] = {
            m: per_photo_bcc_difference_stderr(bcc_people["clothwild"], bcc_people[m],
                                               bcc_keys)
            for m in methods if m != "clothwild"}
        # the same for the mean and the median CD, on the photos both methods have a
        # result for (the photos of one person drawn together, as for BCC)
        mine = cd_by_photo["clothwild"]
        cd_paired: dict[str, float | None] = {}
        cd_median_paired: dict[str, float | None] = {}
        cd_difference: dict[str, float | None] = {}
        cd_median_difference: dict[str, float | None] = {}
        cd_photos: dict[str, int] = {}
        for m in methods:
            if m != "clothwild":
                common = sorted(set(mine) & set(cd_by_photo[m]))
                pair = (np.array([mine[i] for i in common]),
                        np.array([cd_by_photo[m][i] for i in common]))
                keys = [person_of[i] for i in common]
                cd_paired[m] = mean_difference_stderr(*pair, keys=keys)
                cd_median_paired[m] = median_difference_stderr(*pair, keys=keys)
                cd_difference[m] = float((pair[0] - pair[1]).mean()) if common else None
                cd_median_difference[m] = (float(np.median(pair[0]) - np.median(pair[1]))
                                           if common else None)
                cd_photos[m] = len(common)
        # the differences and their errors on the photos both methods have a CD for: the
        # claims are read on these (each method's own mean may cover other photos)
        summary["clothwild"]["cd_paired_difference_mm"] = cd_difference
        summary["clothwild"]["cd_paired_stderr"] = cd_paired
        summary["clothwild"]["cd_median_paired_difference_mm"] = cd_median_difference
        summary["clothwild"]["cd_median_paired_stderr"] = cd_median_paired
        summary["clothwild"]["cd_paired_photos"] = cd_photos
    kp_px = [r["kp_px"] for r in records if r["kp_px"] is not None]
    kp_mm = [r["kp_mm"] for r in records if r["kp_mm"] is not None]
    bodynet = {"keypoint_px": float(np.median(kp_px)) if kp_px else None,
               "pa_mpjpe_mm": float(np.median(kp_mm)) if kp_mm else None,
               "pa_mpjpe_mean_mm": float(np.mean(kp_mm)) if kp_mm else None,
               "share_over_100mm": float(np.mean(np.asarray(kp_mm) >= 100.0)) if kp_mm
               else None,
               "people": len(kp_mm)}
    return {"methods": summary, "failures": sum(not r["result"] for r in records),
            "people": len(records), "photos_skipped": photos_skipped, "bodynet": bodynet,
            "breakdown": cd_breakdown(records, worn, methods),
            "bcc_breakdown": bcc_breakdown(records, worn, methods)}


def _records_config(root: Path, split: str, methods: tuple[str, ...], fits: Any,
                    one_per_person: bool, pipe: Any, release_fits: Any = None
                    ) -> dict[str, Any]:
    """What a records file must agree on to be reused.

    The data are named by what made them, not by where they lie: the SHA-256 of the
    split's manifest (``synth_{split}.json``: the generator's seed and settings), so a
    checkout elsewhere, or a split regenerated from the same seed, resumes the same
    records (a regenerated split's renders may differ in the last bits of a pixel on
    another CPU; the people, garments and poses are the seed's). The ClothNet by the
    SHA-256 of its weights file, so records of other weights are never reused under the
    same pipeline settings (``clothnet=None`` names the shipped file, which changes when
    a new stage ships), and by the SHA-256 of its tensors other than the code heads
    (:func:`clothwild.net.shipped.clothnet_sha256_except_codes`), which says whose
    baselines a run may take (``baselines`` of :func:`evaluate_reconstruction`). The
    pipeline's settings are written with ``clothnet=None`` (the hashes name the weights,
    not where their file lies: a weights file moved elsewhere resumes its records).
    """
    from dataclasses import asdict, is_dataclass, replace

    from clothwild.cloth.trained import sha256_file
    from clothwild.eval.fits import FitsConfig
    from clothwild.net.shipped import clothnet_sha256, clothnet_sha256_except_codes
    from clothwild.synth.engine import manifest_path

    manifest = manifest_path(root, split)
    config = getattr(pipe, "config", None)
    weights = getattr(config, "clothnet", None)
    if is_dataclass(config) and weights is not None:
        # the weights are named by their hashes below, not by where their file lies
        config = replace(config, clothnet=None)
    out = {"data": sha256_file(manifest) if manifest.is_file() else str(root.resolve()),
           "split": split, "methods": list(methods), "fits": asdict(fits or FitsConfig()),
           "one_per_person": bool(one_per_person), "pipeline": repr(config),
           "clothnet_sha256": clothnet_sha256(weights),
           _EXCEPT_CODES: clothnet_sha256_except_codes(weights)}
    if "smplicit_release_fits" in methods:  # records without the method keep their form
        from clothwild.eval.release_fits import ReleaseFitsConfig

        out["release_fits"] = asdict(release_fits or ReleaseFitsConfig())
    return out


#: The records config's key for the hash of ClothNet's tensors other than its code heads
#: (absent from records of before stop 32: the full hash pins them there).
_EXCEPT_CODES = "clothnet_sha256_except_codes"
#: The methods that read nothing of ClothNet's codes (the body fit, its gender, the
#: existence decisions, the true parsing and the ground truth's codes only): an earlier
#: run's scores of them serve a run whose ClothNet differs only in its code heads.
CODE_FREE_METHODS = ("mean_garments", "body_only", "smplicit_fits", "true_codes",
                     "smplicit_release_fits")
#: Of those, the methods that do not read ClothNet's existence scores either (the fits and
#: the true codes take the true parsing's garments; body only has none): an earlier run at
#: another existence threshold still scores them the same.
EXISTENCE_FREE_METHODS = ("body_only", "smplicit_fits", "true_codes", "smplicit_release_fits")

_THRESHOLD = re.compile(r"existence_threshold=[^,)]*")
#: Pipeline settings that change no result (``ReconConfig.workers``: the same meshes on any
#: number of workers, tested; ``ReconConfig.kernel``: the decoder's matrix code, values
#: equal to the last bit or so), absent from the settings of older records.
_RESULT_FREE = re.compile(r", (?:workers|kernel)=[^,)]*")
#: Pipeline settings added since older records were written, at the value that is what
#: those records' code did (``ReconConfig.smooth_volume=True``: the release's smoothing,
#: the only one before the setting existed); any other value of them is compared.
_AS_BEFORE = re.compile(r", smooth_volume=True(?=[,)])")


def _comparable(config: dict[str, Any], threshold: bool = True) -> dict[str, Any]:
    """``config`` without the pipeline settings that change no result
    (:data:`_RESULT_FREE`) or that hold what older records did (:data:`_AS_BEFORE`), and
    without its existence threshold unless ``threshold``."""
    pipe = config.get("pipeline")
    if isinstance(pipe, str):
        pipe = _AS_BEFORE.sub("", _RESULT_FREE.sub("", pipe))
        if not threshold:
            pipe = _THRESHOLD.sub("existence_threshold=*", pipe)
    return {**config, "pipeline": pipe}


def _load_records(path: Path, fmt: str = RECORDS_FORMAT, key: str = "photos"
                  ) -> dict[str, Any]:
    """A records file's document (``format`` ``fmt``, its records a list under ``key``)."""
    try:
        doc = json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise ValueError(f"{path}: not a records file of clothwild eval reconstruct "
                         f"({exc})") from exc
    if not isinstance(doc, dict) or doc.get("format") != fmt or not isinstance(
            doc.get(key), list) or not isinstance(doc.get("config", {}), dict):
        raise ValueError(f"{path}: expected a records file (format {fmt!r})")
    for i, record in enumerate(doc[key]):
        _check_record(record, f"{path}: {key}[{i}]")
    return doc


def _check_record(record: Any, where: str) -> None:
    """``ValueError`` naming ``where`` and the field unless ``record`` is a per-photo record
    of :func:`evaluate_reconstruction` (or of the 3DPW evaluation): the fields every
    reader takes, of their types, every figure finite (a record's fields were read
    unchecked: a missing one was a KeyError, a NaN reached the result's JSON)."""
    from clothwild.data.files import finite_number

    def bad(field: str, expected: str, got: Any) -> ValueError:
        return ValueError(f"{where}.{field}: expected {expected}, got {got!r:.60}")

    def figure(value: Any, field: str) -> None:
        if value is not None and not finite_number(value):
            raise bad(field, "a finite number or null", value)

    if not isinstance(record, dict):
        raise ValueError(f"{where}: expected a record (a JSON object), got {record!r:.60}")
    for field, kinds, expected in (("index", int, "an integer >= 0"),
                                   ("person", str, "a string"),
                                   ("result", bool, "true or false"),
                                   ("methods", dict, "an object of the methods' scores")):
        if field not in record:
            raise ValueError(f"{where}: no {field!r}")
        value = record[field]
        if not isinstance(value, kinds) or (field == "index" and (isinstance(value, bool)
                                                                  or value < 0)):
            raise bad(field, expected, value)
    if not (record.get("bcc_key") is None or isinstance(record["bcc_key"], str)):
        raise bad("bcc_key", "a string or null", record["bcc_key"])
    for field in ("kp_px", "kp_mm"):
        figure(record.get(field), field)
    for method, scores in record["methods"].items():
        at = f"methods.{method}"
        if not isinstance(scores, dict):
            raise bad(at, "an object of scores", scores)
        if "cd_mm" not in scores:
            raise ValueError(f"{where}.{at}: no 'cd_mm'")
        for field, value in scores.items():
            if field != "bcc":
                figure(value, f"{at}.{field}")
        counts = scores.get("bcc")
        if counts is None:
            continue
        if not (isinstance(counts, dict) and all(
                isinstance(counts.get(part), dict) and all(
                    isinstance(n, int) and not isinstance(n, bool) and n >= 0
                    for n in counts[part].values()) for part in ("correct", "total"))):
            raise bad(f"{at}.bcc", "{'correct': {...}, 'total': {...}} of counts >= 0",
                      counts)


def _write_records(path: Path, config: dict[str, Any], done: dict[int, dict[str, Any]],
                   fmt: str = RECORDS_FORMAT, key: str = "photos") -> None:
    """Rewrite a records file (atomically) with every record of ``done``, in order."""
    from clothwild.io.atomic import atomic_write_text

    atomic_write_text(path, json.dumps({"format": fmt, "config": config,
                                        key: [done[i] for i in sorted(done)]}))


def _said(differ: list[str], config: dict[str, Any], theirs: dict[str, Any]) -> str:
    """``differ`` (:func:`_differences`' keys) for a message: each text setting (a
    pipeline's settings are one text) with its first setting that differs, this run's
    then the file's."""
    import re

    out = []
    for k in differ:
        a, b = config.get(k), theirs.get(k)
        if isinstance(a, str) and isinstance(b, str):
            pa, pb = ([x for x in re.split(r", |\(|\)", t) if x] for t in (a, b))
            i = next((j for j, (x, y) in enumerate(zip(pa, pb, strict=False)) if x != y),
                     min(len(pa), len(pb)))
            out.append(f"{k}: {pa[i] if i < len(pa) else 'nothing more'!r} here, "
                       f"{pb[i] if i < len(pb) else 'nothing more'!r} in the file")
        else:
            out.append(k)
    return "; ".join(out)


#: Records-config keys that only runs scoring one method have (``release_fits``: the
#: settings of ``smplicit_release_fits``), so that older records keep their form.
_METHOD_SETTINGS = ("release_fits",)


def _differences(config: dict[str, Any], theirs: dict[str, Any],
                 ignore: set[str] | frozenset[str] = frozenset()) -> list[str]:
    """The settings (keys) in which two records configs differ, ``ignore`` aside; the
    settings of a method only one of the two runs scores (:data:`_METHOD_SETTINGS`) are
    compared only where both runs have them."""
    keys = (set(config) | set(theirs)) - set(ignore)
    keys -= {k for k in _METHOD_SETTINGS if k not in config or k not in theirs}
    return sorted(k for k in keys if config.get(k) != theirs.get(k))


def check_records_file(path: Path | None) -> None:
    """``ValueError`` unless a records file can be written at ``path`` (``None``: none is
    kept): checked before the first photo's minute, not after it."""
    if path is not None:
        from clothwild.io.atomic import check_writable_folder

        check_writable_folder(path.parent, f"records {path}:")


def _read_records(path: Path, config: dict[str, Any]) -> dict[int, dict[str, Any]]:
    """The records of an earlier run with the same ``config`` (none if no file)."""
    if not path.exists():
        return {}
    doc = _load_records(path)
    theirs = doc.get("config", {})
    # records of before the except-codes hash: their full hash pins those tensors as well;
    # settings that change no result (absent from older records) are not compared
    differ = _differences(_comparable(config), _comparable(theirs),
                          {_EXCEPT_CODES} - set(theirs))
    if differ:
        said = _said(differ, _comparable(config), _comparable(theirs))
        raise ValueError(f"{path}: written by a run with other settings ({said}); give "
                         "another records file to start afresh")
    return {int(r["index"]): r for r in doc["photos"]}


def _read_baselines(path: Path, config: dict[str, Any], methods: tuple[str, ...]
                    ) -> tuple[dict[int, dict[str, Any]], tuple[str, ...]]:
    """The records of ``path`` whose code-free methods a run with ``config`` may take.

    Returns:
        ``({photo index: record}, the methods taken)``: those of :data:`CODE_FREE_METHODS`
        that both runs score.

    Raises:
        ValueError: If the file is no records file, its run differs in anything but its
            methods, ClothNet's code heads and the existence threshold (then only
            :data:`EXISTENCE_FREE_METHODS` are taken), or it holds none of the methods.
    """
    if not path.is_file():
        raise ValueError(f"{path}: no such records file (baselines)")
    doc = _load_records(path)
    theirs = doc.get("config", {})
    if _EXCEPT_CODES not in theirs:
        raise ValueError(f"{path}: its records do not name the ClothNet's tensors other "
                         f"than the code heads ({_EXCEPT_CODES}; written by an older clothwild), "
                         "so its baselines cannot be shown to fit these weights")
    ignore = {"methods", "clothnet_sha256"}
    differ = _differences(_comparable(config), _comparable(theirs), ignore)
    usable = CODE_FREE_METHODS
    if differ == ["pipeline"] and not _differences(_comparable(config, False),
                                                   _comparable(theirs, False), ignore):
        usable = EXISTENCE_FREE_METHODS  # another threshold: mean garments run again
        differ = []
    if differ:
        raise ValueError(f"{path}: its run differs in more than the ClothNet's code heads "
                         f"({_said(differ, _comparable(config), _comparable(theirs))}); its "
                         "baselines do not apply")
    taken = tuple(m for m in methods
                  if m in usable and m in theirs.get("methods", ()))
    if not taken:
        wanted = [m for m in methods if m in CODE_FREE_METHODS]
        raise ValueError(f"{path}: scores none of {wanted} (it has {theirs.get('methods')})")
    return {int(r["index"]): r for r in doc["photos"]}, taken


def _read_seconds(path: Path, config: dict[str, Any], methods: tuple[str, ...]
                  ) -> dict[str, Any]:
    """The seconds per image of ``methods`` in the records of ``path``, a run with the same
    settings as ``config`` but for its methods and its number of photos (a timing run on
    an idle machine), as ``seconds_source``: ``{"records", "methods" (those taken), "run_methods"
    (that run's), "photos", "people" (those with a result), "seconds": {method:
    median_seconds(...)}}``.

    Raises:
        ValueError: If the file is no records file, its run differs in anything else, or
            it scores none of ``methods``.
    """
    if not path.is_file():
        raise ValueError(f"{path}: no such records file (seconds)")
    doc = _load_records(path)
    theirs = doc.get("config", {})
    differ = _differences(_comparable(config), _comparable(theirs),
                          {"methods"} | ({_EXCEPT_CODES} - set(theirs)))
    if differ:
        said = _said(differ, _comparable(config), _comparable(theirs))
        raise ValueError(f"{path}: written by a run with other settings ({said}); its "
                         "seconds are not those of this run's methods")
    taken = tuple(m for m in methods if m in theirs.get("methods", ()))
    if not taken:
        raise ValueError(f"{path}: times none of {list(methods)} (it has "
                         f"{theirs.get('methods')})")
    photos = doc["photos"]
    return {"records": str(path), "methods": list(taken),
            "run_methods": list(theirs.get("methods", ())), "photos": len(photos),
            "people": sum(1 for r in photos if r["result"]),
            "seconds": {m: median_seconds(photos, m) for m in taken}}


def _merge_baselines(rec: dict[str, Any], base: dict[str, Any], taken: tuple[str, ...],
                     source: Path) -> dict[str, Any]:
    """``rec`` with ``base``'s scores of the methods ``taken``, after checking that both
    runs saw the same photo: the same outcome, DensePose key and body fit (its keypoint
    errors, to 1%: the fit's float sums follow the torch threads it runs on, which depend
    on how many garments are decoded beside it, so a run that dresses the person
    otherwise (another existence threshold) moves the fit by up to a few parts in 10^3
    after its 120 steps; another body differs by far more)."""
    for key in ("result", "bcc_key"):
        if rec[key] != base[key]:
            raise ValueError(f"{source}: photo {rec['index']}: {key} {base[key]!r} there, "
                             f"{rec[key]!r} here; its baselines are of another run")
    for key in ("kp_px", "kp_mm"):
        a, b = rec[key], base[key]
        if (a is None) != (b is None) or (a is not None and not np.isclose(a, b, rtol=1e-2,
                                                                            atol=1e-6)):
            raise ValueError(f"{source}: photo {rec['index']}: the body fit differs ({key} "
                             f"{b} there, {a} here); its baselines are of another body fit")
    if not rec["result"]:  # no scores on either side
        return rec
    return dict(rec, methods={**rec["methods"], **{m: base["methods"][m] for m in taken}})


def first_photos(root: str | Path, split: str, limit: int | None = None,
                 one_per_person: bool = True) -> tuple[list[tuple[Path, dict]], int]:
    """The photos an evaluation takes from a synthetic split, in order.

    Args:
        root: The data folder.
        split: Its split.
        limit: At most this many photos.
        one_per_person: Only the first photo of each person (``person_key``).

    Returns:
        ``([(photo path, its ground-truth document)], photos skipped)``, the skipped ones
        being the later photos of people already taken, before the ``limit``-th photo.

    Raises:
        FileNotFoundError: If the folder or its split is missing or has no photos.
    """
    from clothwild.data.files import split_photos

    root = Path(root)
    images = split_photos(root, split)
    out: list[tuple[Path, dict]] = []
    seen: set[str] = set()
    skipped = 0
    for path in images:
        if limit is not None and len(out) >= limit:
            break
        doc = _gt_doc(root, split, int(path.stem))
        key = doc["people"][0].get("person_key") if doc["people"] else None
        if one_per_person and key is not None:
            if key in seen:
                skipped += 1
                continue
            seen.add(key)
        out.append((path, doc))
    return out, skipped


def evaluate_reconstruction(root: str | Path, split: str = "test", limit: int | None = None,
                            pipeline: Any = None, progress: bool = False,
                            methods: tuple[str, ...] = METHODS, fits: Any = None,
                            one_per_person: bool = True,
                            records: str | Path | None = None,
                            baselines: str | Path | None = None,
                            seconds: str | Path | None = None,
                            release_fits: Any = None) -> dict[str, Any]:
    """Aligned CD of the methods on a synthetic split (see the module docstring).

    Args:
        fits: The ``smplicit_fits``' settings (:class:`clothwild.eval.fits.FitsConfig`,
            ``None``: its defaults); ``release_fits`` those of ``smplicit_release_fits``
            (:class:`clothwild.eval.release_fits.ReleaseFitsConfig`).
        records: A JSON file that keeps every evaluated photo's record (rewritten
            atomically after each photo). Photos it already holds are not evaluated again,
            so an interrupted run resumes and a larger ``limit`` only evaluates the photos
            past the earlier one's; it must come from a run with the same data (the split's
            manifest, wherever the folder lies), split, methods, fits, photo choice,
            pipeline settings and ClothNet weights (their SHA-256) (else ``ValueError``;
            also for a file whose folder cannot be written, before the first photo).
            The seconds of reused records are those of the run that made them.
        baselines: An earlier run's records file whose run differs from this one at most
            in its methods and in ClothNet's code heads (the SHA-256 of the other tensors,
            the data, split, fits, photo choice and pipeline settings agree; else
            ``ValueError``). The scores of :data:`CODE_FREE_METHODS`, which read nothing
            of the codes, are taken from it for the photos it holds, after checking that
            each photo's outcome and body fit are the same; only the other methods are
            run there. A code-head variant is scored against the SMPLicit fits at the cost
            of clothwild alone (the fits' ~14 s a person are not spent again). The seconds
            of the taken methods are the earlier run's.
        seconds: A records file of a run with the same settings but for its methods and
            its photos (a timing run, for instance of clothwild and the fits on the first
            100 photos of an idle machine, where ``records`` came from a long run beside
            other jobs): the seconds per image of the methods it scores are its medians
            instead of this run's, and ``seconds_source`` (:func:`_read_seconds`) says so.

    Returns:
        ``{"methods": {name: {"cd_mm", "cd_median_mm", "surface_cd_mm",
        "surface_cd_median_mm", "people", "s_per_image", "code_s_per_image", "bcc",
        "bcc_stderr", "bcc_per_category", "bcc_per_photo", "bcc_per_photo_stderr",
        "bcc_per_photo_per_category"}}, "failures": int, "people": int (photos
        evaluated), "photos_skipped": int (photos of a person already evaluated),
        "bodynet": {"keypoint_px", "pa_mpjpe_mm", "pa_mpjpe_mean_mm",
        "share_over_100mm", "people"}, "breakdown": [...], "bcc_breakdown": [...]}``
        (``cd_mm`` and
        ``surface_cd_mm``: means over the photos, as the release's evaluation prints its CD;
        ``*_median_mm``: medians; times and keypoint errors: medians; ``clothwild`` also
        carries ``cd_paired_difference_mm`` (its mean CD minus each other method's, on the
        photos both have), ``cd_paired_stderr`` and ``cd_median_paired_stderr``, the paired
        errors of its differences from each other method, and ``bcc_paired_stderr`` /
        ``bcc_per_photo_paired_stderr`` those of its BCC's; ``bcc``: pooled over the
        points, ``bcc_per_photo``: each photo's accuracies averaged, as the release's
        evaluation averages them (:mod:`clothwild.eval.bcc`); a person whose meshes share fewer
        than 32 pixels counts as a failure of that method, as the release skips such photos;
        ``bodynet``: the fit's COCO-17 keypoint errors, :mod:`clothwild.eval.keypoints`;
        ``code_s_per_image``: the seconds spent finding the garment codes, ClothNet's
        forward pass for ``clothwild`` and the optimisation for ``smplicit_fits``, ``None``
        for the methods that find none; ``breakdown``: :func:`cd_breakdown` by body fit and
        by garment worn; ``bcc_breakdown``: :func:`bcc_breakdown`, the same groups for BCC
        and its categories). :func:`summarise_records` makes it from the records.
    """
    from clothwild.data import load_dataset
    from clothwild.photo import Pipeline
    from clothwild.synth.charts import build_body_charts

    if pipeline is None:  # one made here is closed here
        with Pipeline() as own:
            return evaluate_reconstruction(root, split, limit, own, progress, methods, fits,
                                           one_per_person, records, baselines, seconds,
                                           release_fits)
    root = Path(root)
    methods = check_methods(methods)
    photos, skipped = first_photos(root, split, limit, one_per_person)
    pipe = pipeline
    records_path = None if records is None else Path(records)
    check_records_file(records_path)
    # hashing the data and the weights is only needed to match records
    config = (None if records is None and baselines is None and seconds is None
              else _records_config(root, split, methods, fits, one_per_person, pipe,
                                   release_fits))
    timing = None if seconds is None else _read_seconds(Path(seconds), config, methods)
    done = {} if records_path is None else _read_records(records_path, config)
    base: dict[int, dict[str, Any]] = {}
    taken: tuple[str, ...] = ()
    if baselines is not None:
        base, taken = _read_baselines(Path(baselines), config, methods)
    charts = None
    people_dp = dp_index = None
    scored: list[dict[str, Any]] = []
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=len(photos), unit="photo", desc="eval reconstruct")
    for path, doc in photos:
        index = int(path.stem)
        rec = done.get(index)
        if rec is None:
            if people_dp is None:  # loaded when a photo needs them, not for reused records
                charts = (build_body_charts(pipe.body_model)
                          if pipe.body_model.name == "anny" else None)
                people_dp = load_dataset("synthetic", root, split, augment=False)
                dp_index = {(int(r.meta["image_id"]), r.meta["ann_id"]): i
                            for i, r in enumerate(people_dp.records)}
            if index in base:
                rec = _merge_baselines(
                    _score_photo(root, split, path, doc, pipe, charts,
                                 tuple(m for m in methods if m not in taken), fits,
                                 people_dp, dp_index, release_fits),
                    base[index], taken, Path(baselines))
            else:
                rec = _score_photo(root, split, path, doc, pipe, charts, methods, fits,
                                   people_dp, dp_index, release_fits)
            done[index] = rec
            if records_path is not None:
                _write_records(records_path, config, done)
        scored.append(rec)
        if bar is not None:
            bar.update(1)
    if bar is not None:
        bar.close()
    worn = {int(path.stem): worn_garments(doc) for path, doc in photos}
    result = summarise_records(scored, methods, skipped, worn)
    if timing is not None:
        for m, t in timing["seconds"].items():
            result["methods"][m].update(t)
        result["seconds_source"] = timing
    return result
