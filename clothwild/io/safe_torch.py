"""Reading tensor files without code execution: one place for ``torch.load``'s checks."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import torch

from clothwild.errors import AssetError

__all__ = ["load_error_reason", "load_tensor_file"]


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
        found = "a folder, not a file" if path.is_dir() else "no such file"
        raise FileNotFoundError(f"{path}: {found}; expected the {what}")
    try:
        return torch.load(path, map_location="cpu", weights_only=True)
    except Exception as err:
        raise AssetError(f"{path}: not a readable {what} ({load_error_reason(err)})") from err


def load_error_reason(err: BaseException) -> str:
    """Why ``torch.load(weights_only=True)`` refused a file, in one line: the unpickler's
    own reason where it gave one (``Trying to load unsupported GLOBAL posix.system ...``),
    without torch's advice around it to re-run with ``weights_only=False`` (which would
    run the file's code) or to file an issue; otherwise the first line of the error. At
    most 200 characters."""
    text = str(err).strip()
    if isinstance(err, KeyError | EOFError) or text.strip("'").isdigit():
        # torch's legacy reader on bytes of another kind: a KeyError of the number it read
        # where its magic number should be, or the end of the file
        return ("not a torch file (neither torch.save's zip format nor its legacy format; "
                f"{type(err).__name__} {text[:40]})")
    if not text.startswith("Weights only load failed"):
        return text.splitlines()[0][:200] if text else type(err).__name__
    advice = ("Weights only load failed", "Please file an issue", "Check the documentation",
              "weights_only", "safe_globals")
    lines = [line.replace("WeightsUnpickler error:", "").strip() for line in text.splitlines()]
    reason = " ".join(line for line in lines
                      if line and not any(a in line for a in advice)) or "not a tensor file"
    return (f"refused by the weights-only reader: {reason[:200]} (only tensors, containers "
            "and numbers are read; nothing in the file is run)")
