"""clothwild's own cloth model: the trained decoders shipped with the package.

One file per garment type under ``clothwild/assets/cloth_anny/`` (``{garment}.pt``,
written by :func:`clothwild.cloth.train.train_cloth_model`, ``clothwild train
cloth-model``), plus ``checksums.json`` (SHA-256 of every file) and ``MODEL_CARD.md``.
Each file is a plain dict of tensors, numbers and strings, loaded with
``torch.load(weights_only=True)`` after its checksum is verified: a tampered or
truncated file is refused with an :class:`~clothwild.errors.AssetError` naming it.

Keys of a garment file (format ``clothwild.cloth/1``): ``format``, ``garment``,
``widths``, ``state_dict`` (the decoder, official key names, codes whitened),
``anchor_index`` (K Anny vertex indices), ``lipschitz`` (narrow-band bound),
``shell_half_thickness``, ``controls`` (:class:`~clothwild.cloth.controls.SemanticControls`
state), ``train_config`` (JSON), ``metrics`` (JSON).
"""

from __future__ import annotations

import hashlib
import io
import json
import math
import os
from pathlib import Path
from typing import Any

import numpy as np
import torch

from clothwild.cloth.controls import SemanticControls
from clothwild.cloth.decoder import ClothDecoder, DecoderWidths
from clothwild.errors import AssetError
from clothwild.names import GARMENTS, Garment, check_garment
from clothwild.recon.grid import GridRegion

__all__ = ["CLOTH_MODEL_DIR", "FORMAT", "TrainedClothAssets", "garment_file_bytes",
           "read_checksums", "write_checksums"]

FORMAT = "clothwild.cloth/1"
#: Where the shipped model lives (inside the package).
CLOTH_MODEL_DIR = Path(__file__).resolve().parent.parent / "assets" / "cloth_anny"
CHECKSUMS = "checksums.json"


def sha256_file(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def read_checksums(folder: Path) -> dict[str, str]:
    """``{file name: sha256}`` of a model folder (``AssetError`` if missing/malformed)."""
    path = Path(folder) / CHECKSUMS
    try:
        doc = json.loads(path.read_text())
    except FileNotFoundError as err:
        raise AssetError(f"{path}: missing; a cloth model folder needs its checksums") from err
    except (OSError, ValueError) as err:
        raise AssetError(f"{path}: not a JSON checksum file ({err})") from err
    if not isinstance(doc, dict) or not all(
        isinstance(k, str) and isinstance(v, str) and len(v) == 64 for k, v in doc.items()
    ):
        raise AssetError(f"{path}: expected an object of file name -> sha256 hex")
    return doc


def write_checksums(folder: Path) -> dict[str, str]:
    """(Re)write ``checksums.json`` over the garment files (``{garment}.pt``) of a folder,
    atomically (training data and checkpoints in the same folder are not part of it)."""
    from clothwild.io.atomic import atomic_write_bytes

    folder = Path(folder)
    sums = {f"{g}.pt": sha256_file(folder / f"{g}.pt") for g in GARMENTS
            if (folder / f"{g}.pt").exists()}
    atomic_write_bytes(folder / CHECKSUMS, (json.dumps(sums, indent=2) + "\n").encode())
    return sums


def garment_file_bytes(
    garment: str, decoder: ClothDecoder, anchor_index: np.ndarray, lipschitz: float,
    shell_half_thickness: float, controls: SemanticControls, train_config: dict,
    metrics: dict,
) -> bytes:
    """Serialise one garment of the cloth model (module docstring for the keys).

    Raises:
        ValueError: If a tensor of the decoder or the controls, or the Lipschitz bound, is
            not finite (a diverged training): such a file would decode nothing.
    """
    bad = [k for k, v in _tensors(decoder.state_dict()) if not torch.isfinite(v).all()]
    bad += [f"controls.{k}" for k, v in _tensors(controls.state())
            if not torch.isfinite(v).all()]
    if bad or not math.isfinite(lipschitz):
        raise ValueError(f"{garment}: the trained model holds NaN or inf values "
                         f"({', '.join(bad[:4]) or 'its Lipschitz bound'}"
                         f"{', ...' if len(bad) > 4 else ''}); not written")
    w = decoder.widths
    doc = {
        "format": FORMAT,
        "garment": check_garment(garment),
        "widths": {"cloth": w.cloth, "query": list(w.query), "trunk": list(w.trunk)},
        "state_dict": {k: v.detach().clone() for k, v in decoder.state_dict().items()},
        "anchor_index": torch.as_tensor(np.asarray(anchor_index, dtype=np.int64)),
        "lipschitz": float(lipschitz),
        "shell_half_thickness": float(shell_half_thickness),
        "controls": controls.state(),
        "train_config": json.dumps(train_config),
        "metrics": json.dumps(metrics),
    }
    buf = io.BytesIO()
    torch.save(doc, buf)
    return buf.getvalue()


def _tensors(tree: Any, prefix: str = "") -> list[tuple[str, torch.Tensor]]:
    """The floating-point tensors of a nested dict / list, with their dotted keys."""
    if isinstance(tree, torch.Tensor):
        return [(prefix, tree)] if tree.is_floating_point() else []
    if isinstance(tree, dict):
        return [t for k, v in tree.items()
                for t in _tensors(v, f"{prefix}.{k}" if prefix else str(k))]
    if isinstance(tree, list | tuple):
        return [t for i, v in enumerate(tree) for t in _tensors(v, f"{prefix}.{i}")]
    return []


class TrainedClothAssets:
    """The shipped (or a user-trained) clothwild cloth model on the Anny body.

    Args:
        folder: a model folder (default: the one shipped in the package).
        verify: check every file against ``checksums.json`` before loading it.
    """

    name = "clothwild"
    crotch_gap = False
    #: Grid resolutions that differ from the release's. Our shoe shell is 5 mm thick; on
    #: the release's 64^3 shoe grid (4.7-9.6 mm spacing in its 0.3 x 0.6 x 0.5 m box) even
    #: the exact field meshes with holes (Chamfer floor 5.7-7.7 mm measured, against
    #: 2.4 mm at 96^3 and 128^3), so shoes are decoded at 128^3.
    GRID_RESOLUTION: dict[str, int] = {"shoes": 128}

    def __init__(self, folder: str | os.PathLike[str] | None = None, verify: bool = True
                 ) -> None:
        if folder is not None:
            if not isinstance(folder, str | os.PathLike) or not os.fspath(folder):
                raise ValueError(f"folder: expected a cloth model folder or None, got "
                                 f"{folder!r:.60}")
            if not Path(folder).is_dir():
                what = "a file" if Path(folder).exists() else "no such folder"
                raise AssetError(f"{folder}: {what}; expected a cloth model folder "
                                 "({garment}.pt files and checksums.json from `clothwild "
                                 "train cloth-model`)")
        self.folder = Path(folder) if folder is not None else CLOTH_MODEL_DIR
        self.verify = verify
        self._docs: dict[str, dict] = {}
        self._decoders: dict[str, ClothDecoder] = {}
        self._controls: dict[str, SemanticControls] = {}

    def available(self) -> tuple[Garment, ...]:
        """Garment types present in the folder."""
        return tuple(g for g in GARMENTS if (self.folder / f"{g}.pt").exists())

    def _doc(self, garment: str) -> dict:
        g = check_garment(garment)
        if g in self._docs:
            return self._docs[g]
        path = self.folder / f"{g}.pt"
        if not path.exists():
            raise AssetError(f"{path}: no {g} decoder in the cloth model folder {self.folder}")
        if self.verify:
            sums = read_checksums(self.folder)
            if path.name not in sums:
                raise AssetError(f"{path}: not listed in {self.folder / CHECKSUMS}")
            if sha256_file(path) != sums[path.name]:
                raise AssetError(
                    f"{path}: checksum mismatch (the file was modified or damaged); "
                    f"expected sha256 {sums[path.name]}"
                )
        try:
            doc = torch.load(path, map_location="cpu", weights_only=True)
        except Exception as err:
            from clothwild.io.safe_torch import load_error_reason

            raise AssetError(f"{path}: not a clothwild cloth model file "
                             f"({load_error_reason(err)})") from err
        if not isinstance(doc, dict) or doc.get("format") != FORMAT or doc.get("garment") != g:
            raise AssetError(f"{path}: expected format {FORMAT!r} for garment {g!r}")
        self._docs[g] = doc
        return doc

    def decoder(self, garment: Garment) -> ClothDecoder:
        from clothwild.cloth.config import garment_config

        g = check_garment(garment)
        if g not in self._decoders:
            doc = self._doc(g)
            w = doc["widths"]
            cfg = garment_config(g)
            dec = ClothDecoder(cfg.n_z_cut, cfg.n_z_style, cfg.num_anchors,
                               DecoderWidths(int(w["cloth"]), tuple(w["query"]),
                                             tuple(w["trunk"])))
            dec.load_state_dict_checked(doc["state_dict"], source=str(self.folder / f"{g}.pt"))
            self._decoders[g] = dec.eval()
        return self._decoders[g]

    def anchor_index(self, garment: Garment) -> np.ndarray:
        return self._doc(garment)["anchor_index"].numpy()

    def lipschitz(self, garment: Garment) -> float:
        return float(self._doc(garment)["lipschitz"])

    def grid_resolution(self, garment: Garment) -> int | None:
        return self.GRID_RESOLUTION.get(check_garment(garment))

    #: Garments decoded in the grown box of :func:`~clothwild.cloth.garments.
    #: garment_library_box` (their decoders were trained with samples filling it; a coat
    #: trained in the release's box, which ends at mid thigh, put ghost surfaces around
    #: the legs below it).
    GROWN_BOX: tuple[str, ...] = ("coat", "skirts")

    def grid_box(self, garment: Garment, body) -> tuple[np.ndarray, np.ndarray]:
        """The reconstruction box: the release's, grown for knee-length coats and volumed
        skirts (:func:`clothwild.cloth.garments.garment_library_box`)."""
        from clothwild.cloth.config import garment_box
        from clothwild.cloth.garments import garment_library_box

        g = check_garment(garment)
        return (garment_library_box if g in self.GROWN_BOX else garment_box)(g, body)

    #: Shoes: how far the shoe region reaches past the foot (metres): the library's largest
    #: shoe offset (2.1 cm at the toe) plus two grid spacings (the cells marching cubes
    #: reads around the surface); ``bench decode`` and the tests check that the region
    #: loses none of the whole box's surface.
    SHOE_REGION_MARGIN = 0.03
    #: Shoes: the region's top above the ankle joint (the library's ankle boot ends 12 cm
    #: above it).
    SHOE_REGION_TOP = 0.14

    def grid_region(self, garment: Garment, body, grid) -> GridRegion | None:
        """The part of the grid this model's garment can occupy, or None for all of it.

        Shoes only: the release's shoe box (0.3 x ~0.6 x 0.5 m) is mostly empty space,
        and the shoe field saturates 1 cm from the shoe, where the Lipschitz pruning of the
        narrow band certifies almost nothing (half of a 128^3 grid reached the network).
        Our shoes are offsets of the left foot and ankle up to 12 cm above the ankle (
        :func:`clothwild.cloth.garments.make_garment`), so the grid is restricted to the
        box of those body vertices grown by :data:`SHOE_REGION_MARGIN`: the same grid
        points, the same mesh (``clothwild bench decode`` checks it against the full box),
        about a sixth of the points.
        """
        from clothwild.recon.grid import region_for_box

        sel = self._shoe_vertices(garment, body)
        if sel is None:
            return None
        m = self.SHOE_REGION_MARGIN
        return region_for_box(grid, sel.min(0) - m, sel.max(0) + m)

    #: Shoes: the side, in grid points, of the blocks :meth:`grid_mask` keeps or drops.
    SHOE_MASK_BLOCK = 4

    def grid_mask(self, garment: Garment, body, grid) -> np.ndarray | None:
        """``(R, R, R)`` bool: the grid points this model's garment can occupy, or None.

        Shoes only: the points of :meth:`grid_region` within :data:`SHOE_REGION_MARGIN`
        of a foot or ankle vertex, not just their box. The box is mostly air in front of
        the shin and above the toes, where the saturated shoe field defeats the pruning
        (the region's points nearly all reached the network). The mask is built from
        blocks of :data:`SHOE_MASK_BLOCK`^3 points, one KD-tree query per block (a few
        milliseconds): a point ``p`` of a block with centre ``c`` is kept when ``d(c) -
        |p - c|`` is within the margin, ``d(c)`` the centre's distance to the nearest vertex
        (by the triangle inequality every point within the margin is kept; keeping whole
        blocks instead kept 8% more points, and the shoes took 6% more evaluations).
        """
        from scipy.spatial import cKDTree

        sel = self._shoe_vertices(garment, body)
        if sel is None:
            return None
        (lo, hi) = self.grid_region(garment, body, grid)
        b = self.SHOE_MASK_BLOCK
        lo_, n = np.asarray(lo), -(-(np.asarray(hi) - np.asarray(lo)) // b)
        blocks = np.stack(np.meshgrid(*(np.arange(k) for k in n), indexing="ij"), -1)
        centres = grid.index_to_world(lo_ + blocks.reshape(-1, 3) * b + (b - 1) / 2)
        reach = self.SHOE_REGION_MARGIN + 0.5 * (b - 1) * float(np.linalg.norm(grid.spacing))
        d, _ = cKDTree(sel).query(centres, distance_upper_bound=reach * (1 + 1e-9))
        # a point p of a block with centre c is within the margin of a vertex only if
        # d(c) - |p - c| <= margin (the triangle inequality; inf: no vertex within reach)
        local = np.stack(np.meshgrid(*([np.arange(b) - (b - 1) / 2] * 3), indexing="ij"), -1)
        off = np.linalg.norm(local.reshape(-1, 3) * np.asarray(grid.spacing), axis=1)
        near = d[:, None] - off[None, :] <= self.SHOE_REGION_MARGIN * (1 + 1e-9)
        keep = near.reshape(*n, b, b, b).transpose(0, 3, 1, 4, 2, 5).reshape(
            n[0] * b, n[1] * b, n[2] * b)
        mask = np.zeros(grid.shape, dtype=bool)
        size = np.asarray(hi) - lo_
        mask[lo[0]:hi[0], lo[1]:hi[1], lo[2]:hi[2]] = keep[:size[0], :size[1], :size[2]]
        return mask

    def _shoe_vertices(self, garment: Garment, body) -> np.ndarray | None:
        """``(n, 3)`` float64: the left foot and ankle vertices the shoe is built on, or
        None for another garment (or a body without them)."""
        if check_garment(garment) != "shoes":
            return None
        v = body.verts.detach().double().cpu().numpy()[body.surface_index]
        ankle_y = float(body.named_joints["left_ankle"].detach().double()[1])
        sel = v[(v[:, 0] > 0) & (v[:, 1] <= ankle_y + self.SHOE_REGION_TOP)]
        return sel if len(sel) else None

    def controls(self, garment: Garment) -> SemanticControls:
        """The garment's :class:`SemanticControls`."""
        g = check_garment(garment)
        if g not in self._controls:
            self._controls[g] = SemanticControls.from_state(g, self._doc(g)["controls"])
        return self._controls[g]

    def metrics(self, garment: Garment) -> dict:
        return json.loads(self._doc(garment)["metrics"])

    def train_config(self, garment: Garment) -> dict:
        return json.loads(self._doc(garment)["train_config"])
