"""The paper's ablations (ClothWild, ECCV 2022, Sec. 6.4, Table 4) on one set of people.

Each variant is a ClothNet trained with another loss (``configs/ablations/*.toml``:
DensePose, DensePose + silhouette, silhouette, DensePose without the regulariser).
:func:`evaluate_ablations` scores every variant with
:func:`clothwild.eval.clothnet.evaluate_clothnet` on the *same* people, by default one
sample of each synthetic person (the splits show a person in several consecutive samples,
which add little), adds the control ("mean garments": the DensePose variant with its code
heads zeroed, what the codes add to the mean garment), and gives each pair of runs the
paired bootstrap error of its BCC difference
(:func:`clothwild.eval.clothnet.compare_clothnet`). Paired errors matter here: the
variants share their people, so most of each run's own error cancels in a difference.
:func:`clothwild.eval.report.ablation_order` then checks the paper's order.
"""

from __future__ import annotations

import copy
import json
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from torch.utils.data import Subset

from clothwild.body.model import BodyModel
from clothwild.cloth.assets import ClothAssets
from clothwild.data.sample import Sample
from clothwild.eval.clothnet import (
    compare_clothnet,
    evaluate_clothnet,
    first_sample_per_person,
    with_mean_garments,
)
from clothwild.names import EXISTENCE_THRESHOLD
from clothwild.net.clothnet import ClothNet
from clothwild.net.tta import GenderTTA

__all__ = ["CONTROL_OF", "evaluate_ablations", "training_summary"]

#: The control row and the variant it is made from.
CONTROL_OF = {"mean_garments": "densepose"}


def evaluate_ablations(
    variants: Mapping[str, ClothNet], dataset: Sequence[Sample], body: BodyModel,
    assets: ClothAssets, *, limit: int | None = None, one_per_person: bool = True,
    batch_size: int = 8, resolution: int | None = None,
    gender_tta: GenderTTA | None = GenderTTA(), progress: bool = False,
    existence_threshold: float = EXISTENCE_THRESHOLD,
) -> dict[str, dict[str, Any]]:
    """Score the Table 4 variants (and the mean-garment control) on the same people.

    Args:
        variants: Variant name (:data:`clothwild.eval.report.ABLATIONS`) -> its network
            (not modified: the control zeroes a copy).
        dataset: The test people.
        body: The body model of the DensePose vertex indices.
        assets: The cloth model the codes are decoded with.
        limit: The first ``limit`` people (samples, without ``one_per_person``).
        one_per_person: One sample of each synthetic person.
        batch_size: People per network call.
        resolution: Decoding grid resolution (``None``: the cloth model's own).
        gender_tta: The gender views (``None``: the plain crop).
        progress: Progress bars.
        existence_threshold: Existence score above which a garment counts as present
            (each variant's existence decisions, and the garments its BCC decodes).

    Returns:
        Name -> :meth:`~clothwild.eval.clothnet.ClothNetScores.as_dict` plus
        ``bcc_paired_stderr``: ``{other name: paired standard error of bcc - bcc(other)}``;
        the control ``mean_garments`` is included when ``densepose`` is a variant.
    """
    nets = dict(variants)
    for control, source in CONTROL_OF.items():
        if source in nets:
            nets[control] = with_mean_garments(copy.deepcopy(nets[source]))
    if one_per_person:  # the people once, not once per run
        dataset = Subset(dataset, first_sample_per_person(dataset, limit))
        limit = None
    runs = {name: evaluate_clothnet(net, dataset, body, assets, batch_size=batch_size,
                                    resolution=resolution, limit=limit, progress=progress,
                                    gender_tta=gender_tta,
                                    existence_threshold=existence_threshold)
            for name, net in nets.items()}
    docs = {}
    for a, run in runs.items():
        docs[a] = run.as_dict()
        docs[a]["bcc_paired_stderr"] = {b: compare_clothnet(run, runs[b])["bcc_diff_stderr"]
                                        for b in runs if b != a}
    return docs


def training_summary(weights: str | Path) -> str | None:
    """How a ``clothnet.pt`` was trained, in one line, from the ``config.json`` of its run
    folder (``None`` if there is none or it is unreadable)."""
    cfg_path = Path(weights).parent / "config.json"
    try:
        cfg = json.loads(cfg_path.read_text())
    except (OSError, ValueError):
        return None
    if not isinstance(cfg, dict):
        return None
    data = ", ".join(f"{d.get('name')}:{d.get('split')}" for d in cfg.get("data", [])
                     if isinstance(d, dict))
    steps = cfg.get("max_steps") or f"{cfg.get('epochs')} epochs"
    start = cfg.get("init") or ("ImageNet backbone" if cfg.get("pretrained") else "random")
    return (f"{steps} steps of batch {cfg.get('batch_size')} on {data} from {start}, lr "
            f"{cfg.get('lr')} (x{cfg.get('lr_decay')} after epoch "
            f"{cfg.get('lr_decay_epochs')}), seed {cfg.get('seed')}, loss weights "
            f"{cfg.get('loss_weights') or 'default'}, silhouette {bool(cfg.get('silhouette'))}")
