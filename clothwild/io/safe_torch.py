"""Reading tensor files without code execution: one place for ``torch.load``'s checks."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import torch

from clothwild.errors import AssetError

__all__ = ["load_tensor_file"]


def load_tensor_file(path: str | os.PathLike[str], what: str) -> Any:
    """``torch.load(path, map_location="cpu", weights_only=True)`` with clear errors.

    Only tensors, containers and numbers are admitted (a pickle that would run code is
    refused by ``weights_only``).

    Args:
        path: The file.
        what: What it should be, for messages (``"ClothNet weights file"``).

    Raises:
        FileNotFoundError: If the file is missing (the message names it and ``what``).
        AssetError: If it is not a readable file of that kind.
    """
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"{path}: no such {what}")
    try:
        return torch.load(path, map_location="cpu", weights_only=True)
    except Exception as err:
        raise AssetError(f"{path}: not a readable {what} ({err})") from err
