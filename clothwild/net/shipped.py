"""clothwild's shipped ClothNet weights (``clothwild/assets/clothnet/``).

The folder holds ``clothnet.pt`` (a :data:`clothwild.train.loop.WEIGHTS_FORMAT` file:
EfficientNet-Lite0 backbone + ClothWild heads, trained by ``clothwild train clothnet``
on clothwild's synthetic data through clothwild's own cloth model, Anny body),
``checksums.json`` (its SHA-256, checked before loading: a modified file is refused),
``config.json`` (the training settings) and ``MODEL_CARD.md`` (data, steps, time,
metrics, how to reproduce).
"""

from __future__ import annotations

import os
from pathlib import Path

from clothwild.cloth.trained import read_checksums, sha256_file
from clothwild.errors import AssetError
from clothwild.net.clothnet import ClothNet

__all__ = ["SHIPPED_CLOTHNET_DIR", "clothnet_sha256", "load_default_clothnet",
           "shipped_clothnet_available"]

#: Where the shipped weights live.
SHIPPED_CLOTHNET_DIR = Path(__file__).resolve().parent.parent / "assets" / "clothnet"
WEIGHTS_FILE = "clothnet.pt"


def shipped_clothnet_available(folder: str | os.PathLike[str] | None = None) -> bool:
    """Whether the folder (default: the shipped one) has ClothNet weights."""
    return (Path(folder or SHIPPED_CLOTHNET_DIR) / WEIGHTS_FILE).is_file()


def clothnet_sha256(weights: str | os.PathLike[str] | None = None) -> str:
    """The SHA-256 of a ClothNet weights file (``None``: the shipped one), which names the
    weights an evaluation used (a new stage ships under the same path).

    Raises:
        OSError: If the file cannot be read.
    """
    return sha256_file(Path(weights) if weights else SHIPPED_CLOTHNET_DIR / WEIGHTS_FILE)


def load_default_clothnet(folder: str | os.PathLike[str] | None = None) -> ClothNet:
    """Load the shipped ClothNet (checksum verified), in eval mode.

    Args:
        folder: A folder of the same layout (default: the shipped one).

    Raises:
        AssetError: If the weights are missing, fail their checksum or do not load.
    """
    folder = Path(folder or SHIPPED_CLOTHNET_DIR)
    path = folder / WEIGHTS_FILE
    if not path.is_file():
        raise AssetError(f"{path}: no ClothNet weights; train some with `clothwild train "
                         "clothnet` and pass --weights, or reinstall clothwild")
    sums = read_checksums(folder)
    if sums.get(WEIGHTS_FILE) != sha256_file(path):
        raise AssetError(f"{path}: checksum mismatch (the file was modified or damaged); "
                         f"expected sha256 {sums.get(WEIGHTS_FILE)}")
    from clothwild.train.loop import load_clothnet_weights

    return load_clothnet_weights(path).eval()
