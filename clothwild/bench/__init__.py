"""The benchmarks (``clothwild bench NAME``): each prints its figures and ends with one JSON line.

:func:`json_line` writes that line as strict JSON: a figure that came out infinite or NaN
(an untrained model's empty meshes, say) is written as ``null``, which every JSON reader
takes, rather than Python's ``Infinity`` / ``NaN``, which strict readers refuse.
"""

from __future__ import annotations

import json
import math
from typing import Any

__all__ = ["json_line"]


def _finite(value: Any) -> Any:
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {k: _finite(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_finite(v) for v in value]
    return value


def json_line(result: Any, sort_keys: bool = False) -> str:
    """``result`` as one line of strict JSON (non-finite numbers as ``null``)."""
    return json.dumps(_finite(result), sort_keys=sort_keys, allow_nan=False)
