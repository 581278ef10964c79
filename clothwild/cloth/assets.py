"""Cloth models: where a garment's decoder and anchor vertices come from.

* :class:`SMPLicitAssets`: the official SMPLicit checkpoints and cluster files
  (user-supplied, SMPL body only).
* :class:`SheetAssets`: decoders of the official architecture fitted to analytic garment
  sheets (:mod:`clothwild.cloth.sheets`) on whichever body model is in use; the embedded
  default until clothwild's own trained cloth model ships.
"""

from __future__ import annotations

import logging
import os
from typing import Protocol

import numpy as np

from clothwild.body.model import BodyModel
from clothwild.cloth.decoder import ClothDecoder
from clothwild.names import Garment, check_garment

logger = logging.getLogger(__name__)


class ClothAssets(Protocol):
    """What the reconstruction needs from a cloth model.

    A model may also define, each optional (:func:`clothwild.recon.pipeline.decode_garment`
    looks them up):

    * ``grid_box(garment, body) -> (b_min, b_max)``, to replace the release's
      reconstruction box (:func:`clothwild.cloth.config.garment_box`);
    * ``grid_region(garment, body, grid) -> GridRegion | None``, the index sub-box of the
      grid its garment can occupy, and ``grid_mask(garment, body, grid) -> (R, R, R) bool |
      None``, the points themselves: no other grid point reaches the network (they hold
      the outside value), so they must hold the whole surface
      (:class:`clothwild.cloth.trained.TrainedClothAssets` restricts its shoes so).
    """

    name: str
    #: apply the release's forced gap between the legs of pants (SMPLicit heuristic)
    crotch_gap: bool

    def decoder(self, garment: Garment) -> ClothDecoder:
        """The garment's decoder."""
        ...

    def anchor_index(self, garment: Garment) -> np.ndarray:
        """``(K,)`` anchor vertex indices on the body model."""
        ...

    def lipschitz(self, garment: Garment) -> float:
        """The Lipschitz bound the narrow band may prune this garment's field with."""
        ...

    def grid_resolution(self, garment: Garment) -> int | None:
        """The model's own grid resolution for a garment, or ``None`` for the release's
        (:class:`~clothwild.cloth.config.GarmentConfig` ``resolution``)."""
        ...


class SMPLicitAssets:
    """The official SMPLicit files from a user folder (``$CLOTHWILD_SMPLICIT_DIR``).

    Args:
        folder: explicit folder, else the environment variable, else
            ``$CLOTHWILD_HOME/smplicit``.
        num_vertices: vertex count of the SMPL body the cluster indices refer to.
    """

    name = "smplicit"
    crotch_gap = True
    #: DESIGN.md measured a needed bound <= 0.46 on the official decoders' grids; 0.6
    #: keeps headroom (the narrow band's closure pass repairs rare excesses).
    LIPSCHITZ = 0.6

    def __init__(self, folder: str | os.PathLike[str] | None = None,
                 num_vertices: int = 6890) -> None:
        from clothwild.paths import asset_dir

        self.folder = asset_dir("smplicit", folder)
        self.num_vertices = num_vertices
        self._decoders: dict[str, ClothDecoder] = {}
        self._anchors: dict[str, np.ndarray] = {}

    def decoder(self, garment: Garment) -> ClothDecoder:
        from clothwild.cloth.smplicit import load_smplicit_decoder

        g = check_garment(garment)
        if g not in self._decoders:
            self._decoders[g] = load_smplicit_decoder(self.folder, g).eval()
        return self._decoders[g]

    def lipschitz(self, garment: Garment) -> float:
        return self.LIPSCHITZ

    def grid_resolution(self, garment: Garment) -> int | None:
        return None

    def anchor_index(self, garment: Garment) -> np.ndarray:
        from clothwild.cloth.smplicit import load_smplicit_anchors

        g = check_garment(garment)
        if g not in self._anchors:
            self._anchors[g] = load_smplicit_anchors(self.folder, g, self.num_vertices)
        return self._anchors[g]


class SheetAssets:
    """Sheet-fitted decoders on a body model (fitted once, then cached on disk).

    Args:
        body: the body model the sheets are built on.
        fit: optimisation settings of the fit.
    """

    name = "sheets"
    crotch_gap = False

    def __init__(self, body: BodyModel, fit: object | None = None) -> None:
        from clothwild.cloth.sheets import FitConfig

        self.body = body
        self.fit = fit if fit is not None else FitConfig()
        self._decoders: dict[str, ClothDecoder] = {}
        self._anchors: dict[str, np.ndarray] = {}
        self._lipschitz: dict[str, float] = {}

    def lipschitz(self, garment: Garment) -> float:
        g = check_garment(garment)
        self.decoder(g)
        return self._lipschitz[g]

    def grid_resolution(self, garment: Garment) -> int | None:
        return None

    def anchor_index(self, garment: Garment) -> np.ndarray:
        from clothwild.cloth.anchors import anny_anchor_indices

        g = check_garment(garment)
        if g not in self._anchors:
            if self.body.name == "smpl":
                raise ValueError(
                    "sheet decoders need anchor vertices; with the SMPL body use the "
                    "SMPLicit cluster files (cloth model 'smplicit')"
                )
            self._anchors[g] = anny_anchor_indices(self.body, g)
        return self._anchors[g]

    def decoder(self, garment: Garment) -> ClothDecoder:
        from clothwild.cloth.sheets import cached_sheet_decoder

        g = check_garment(garment)
        if g not in self._decoders:
            dec, lip, cached = cached_sheet_decoder(
                self.body, g, self.anchor_index(g), self.fit
            )
            if not cached:
                logger.info("fitted the %s sheet decoder (cached for next time)", g)
            self._decoders[g] = dec
            self._lipschitz[g] = lip
        return self._decoders[g]
