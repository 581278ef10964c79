"""The benchmarks (``clothwild bench NAME``): each prints its figures and ends with one JSON line.

:func:`json_line` writes that line as strict JSON: a figure that came out infinite or NaN
(an untrained model's empty meshes, say) is written as ``null``, which every JSON reader
takes, rather than Python's ``Infinity`` / ``NaN``, which strict readers refuse.
"""

from __future__ import annotations

import json
import math
from typing import Any

__all__ = ["finite", "json_line"]


def finite(value: Any) -> Any:
    """``value`` (nested dicts, lists, numbers) with every non-finite float as ``None``."""
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {k: finite(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [finite(v) for v in value]
    return value


def json_line(result: Any, sort_keys: bool = False) -> str:
    """``result`` as one line of strict JSON (non-finite numbers as ``null``)."""
    return json.dumps(finite(result), sort_keys=sort_keys, allow_nan=False)
