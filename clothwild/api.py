"""The Python API behind ``clothwild reconstruct-params`` (the CLI only parses and calls this)."""

from __future__ import annotations

import logging
import os
from collections.abc import Mapping
from functools import lru_cache
from pathlib import Path
from typing import Any, Literal

import torch

from clothwild.body.model import BodyModel, BodyShape
from clothwild.cloth.assets import ClothAssets, SheetAssets, SMPLicitAssets
from clothwild.cloth.config import garment_config
from clothwild.io.params import GarmentParams, MeshSettings, ReconParams, as_params, zero_garment
from clothwild.names import GENDERS, Garment, check_garment
from clothwild.recon.pipeline import ReconConfig, Reconstruction, reconstruct

logger = logging.getLogger(__name__)

ClothModelName = Literal["auto", "clothwild", "smplicit", "sheets"]
PathLike = str | os.PathLike[str]


@lru_cache(maxsize=1)
def _anny() -> BodyModel:
    from clothwild.body.anny import AnnyBody

    return AnnyBody()


def load_body_model(backend: str, gender: str = "neutral", smpl_dir: PathLike | None = None
                    ) -> BodyModel:
    """The body model of a backend (``anny`` or ``smpl``; SMPL needs the user's files).

    ``gender`` picks SMPL's file (``neutral``, ``male``, ``female``); Anny is one model
    for every gender (a phenotype of the shape), so it only has to be one of those."""
    if gender not in GENDERS:
        raise ValueError(f"gender: expected 'neutral', 'male' or 'female', got {gender!r}")
    if backend == "anny":
        return _anny()
    if backend == "smpl":
        from clothwild.body.smpl import SMPLBody

        return SMPLBody.from_folder(smpl_dir, gender=gender)
    raise ValueError(f"unknown body backend {backend!r}; expected 'anny' or 'smpl'")


def load_cloth_assets(name: ClothModelName, body: BodyModel,
                      smplicit_dir: PathLike | None = None) -> ClothAssets:
    """The cloth model: ``clothwild`` (our trained decoders, Anny body), ``smplicit``
    (official files, SMPL body), ``sheets`` (decoders fitted to analytic sheets), or
    ``auto`` (SMPLicit for the SMPL body; for Anny our own model if it is installed,
    else sheets)."""
    if not isinstance(body, BodyModel):
        raise ValueError(f"body: expected a body model (load_body_model(...)), got {body!r:.60}")
    if name == "auto":
        if body.name == "smpl":
            name = "smplicit"
        else:
            from clothwild.cloth.trained import TrainedClothAssets

            name = "clothwild" if TrainedClothAssets().available() else "sheets"
    if name == "clothwild":
        if body.name == "smpl":
            raise ValueError("clothwild's own cloth model is trained on the Anny body; "
                             "with SMPL use the SMPLicit files")
        from clothwild.cloth.trained import TrainedClothAssets

        return TrainedClothAssets()
    if name == "smplicit":
        if body.name != "smpl":
            raise ValueError("the SMPLicit decoders only work with the SMPL body backend")
        return SMPLicitAssets(smplicit_dir, num_vertices=body.num_verts)
    if name == "sheets":
        return SheetAssets(body)
    raise ValueError(f"unknown cloth model {name!r}; expected auto, clothwild, smplicit or sheets")


def mesh_config(params: ReconParams | Mapping[str, Any] | PathLike, *,
                resolution: int | None = None, fast: bool | None = None,
                smooth_volume: bool | None = None, dense: bool = False) -> ReconConfig:
    """The mesh pipeline settings that rebuild ``params`` as it was made (its recorded
    :class:`~clothwild.io.params.MeshSettings`), with those given here instead (``None``:
    as recorded): a ``resolution``, the bf16 fast mode on or off, the volume-keeping
    smoothing on or off; ``dense``: the release's dense grid instead of the narrow band
    (the slow reference, the same meshes). ``params`` as :func:`reconstruct_from_params`
    takes it (parameters, a parsed document or a file's path)."""
    for name, flag in (("fast", fast), ("smooth_volume", smooth_volume), ("dense", dense)):
        if flag is not None and not isinstance(flag, bool):  # "no" read as on
            raise ValueError(f"{name}: expected True, False or None, got {flag!r}")
    m = as_params(params).mesh
    precision = m.precision if fast is None else "bf16" if fast else "fp32"
    return ReconConfig(field="dense" if dense else "narrow_band",
                       resolution=m.resolution if resolution is None else resolution,
                       precision=precision,
                       smooth_volume=m.smooth_volume if smooth_volume is None
                       else smooth_volume)


def reconstruct_from_params(
    params: ReconParams | Mapping[str, Any] | PathLike,
    out: PathLike | None = None,
    *,
    garments: list[str] | None = None,
    gender: str | None = None,
    smpl_dir: PathLike | None = None,
    smplicit_dir: PathLike | None = None,
    cloth_model: ClothModelName = "auto",
    config: ReconConfig | None = None,
) -> Reconstruction:
    """Rebuild a clothed body from a parameter file and optionally write it.

    Args:
        params: a :class:`ReconParams`, a parsed ``clothwild.params/1`` or Pose2Pose
            document (e.g. a photo reconstruction's ``params``), or the path of such a
            JSON file.
        out: folder to write ``body.obj``, one OBJ per garment, ``scene.glb`` and
            ``params.json`` (the parameters of this reconstruction, in the
            ``clothwild.params/1`` format: a folder rebuilt in place keeps its parameter
            file) into.
        garments: garment names to add with zero codes (the mean garments) where the file
            does not describe them (a Pose2Pose JSON describes none).
        gender: overrides the file's gender.
        smpl_dir: folder of the SMPL ``.pkl`` files (SMPL backend).
        smplicit_dir: folder of the SMPLicit checkpoints and cluster files.
        cloth_model: ``auto``, ``clothwild``, ``smplicit`` or ``sheets``.
        config: mesh pipeline settings; ``None``: those the file records (its ``mesh``
            entry: the resolution, precision and smoothing it was made with), else the
            defaults. The written ``params.json`` records the ones used.

    Returns:
        The :class:`Reconstruction` (also written to ``out`` when given).
    """
    if config is not None and not isinstance(config, ReconConfig):
        raise ValueError(f"config: expected a ReconConfig, got {config!r:.60}")
    p = as_params(params)
    if config is None:
        config = mesh_config(p)
    body_p = p.body
    if gender is not None:
        from dataclasses import replace

        body_p = replace(body_p, gender=gender)
    if isinstance(garments, str):
        raise ValueError(f"garments={garments!r}: expected a list of garment names")
    wanted: dict[Garment, GarmentParams] = {
        g: gp for g, gp in p.garments.items() if gp.exists
    }
    added: dict[Garment, GarmentParams] = {}
    for g in garments or []:  # mean garments for names the file does not describe
        if check_garment(g) not in p.garments:
            wanted[g] = added[g] = zero_garment(g)
    model = load_body_model(body_p.backend, body_p.gender, smpl_dir)
    shape = BodyShape(body_p.gender, body_p.betas)
    where = "" if isinstance(params, ReconParams | Mapping) else f"{params}: "
    try:
        model.rest(shape)  # validates the shape before any work
    except ValueError as err:  # the body model's words, without the file's name
        raise ValueError(f"{where}body.betas: {err}") from None
    if body_p.pose is None:
        rotations = model.identity_rotations()
    else:
        if len(body_p.pose) != model.pose_size:
            raise ValueError(
                f"{where}body.pose has {len(body_p.pose)} values; the {model.name} backend "
                f"expects {model.pose_size}"
            )
        rotations = model.rotations_from_pose(torch.tensor([body_p.pose], dtype=torch.float32))
    assets = load_cloth_assets(cloth_model, model, smplicit_dir)
    codes = {}
    for g, gp in wanted.items():
        if gp.controls is not None:
            if not hasattr(assets, "controls"):
                raise ValueError(
                    f"garments.{g}.controls needs clothwild's own cloth model "
                    f"(cloth model {assets.name!r} has no semantic controls; give z_cut "
                    "and z_style instead)"
                )
            code = assets.controls(g).code(gp.controls)
            n_cut = garment_config(g).n_z_cut
            codes[g] = (code[:n_cut], code[n_cut:])
        else:
            codes[g] = (torch.tensor(gp.z_cut, dtype=torch.float32),
                        torch.tensor(gp.z_style, dtype=torch.float32))
    for g in codes:  # fail on missing cloth files before any heavy work
        assets.decoder(g)
        assets.anchor_index(g)
    trans = torch.tensor([body_p.translation], dtype=torch.float32)
    recon = reconstruct(model, shape, rotations, codes, assets, trans, config)
    empty = [g for g, r in recon.garments.items() if not len(r.posed[1])]
    if empty:  # codes far from any garment the decoder knows: no surface at the iso level
        logger.warning("%s: the codes decode to no surface (an empty mesh)",
                       ", ".join(empty))
    if body_p.camera is not None:  # a camera's frame (Pose2Pose, photos): y down
        recon.frame = "y-down"
    # the photo's colours, for the meshes this reconstruction has
    recon.colors = {k: c for k, c in p.colors.items() if k == "body" or k in recon.garments}
    if out is not None:
        import json

        used = ReconParams(body_p, {**p.garments, **added}, p.colors, MeshSettings.of(config))
        recon.save(str(Path(out)), extra={
            "params.json": (json.dumps(used.to_json(), indent=2) + "\n").encode()})
    return recon
