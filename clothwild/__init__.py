"""clothwild: ClothWild (ECCV 2022) 3D clothed human reconstruction, fast and offline.

The top-level names are imported lazily so that ``import clothwild`` stays cheap.
"""

from __future__ import annotations

from typing import Any

__version__ = "0.1.0"
__all__ = ["reconstruct_from_params", "ReconConfig", "Reconstruction", "__version__"]


def __getattr__(name: str) -> Any:
    if name == "reconstruct_from_params":
        from clothwild.api import reconstruct_from_params

        return reconstruct_from_params
    if name in ("ReconConfig", "Reconstruction"):
        from clothwild.recon import pipeline

        return getattr(pipeline, name)
    raise AttributeError(f"module 'clothwild' has no attribute {name!r}")
