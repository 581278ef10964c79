"""Where clothwild looks for user-supplied assets and keeps its caches.

Order, for every asset kind: an explicit path (flag, config, argument), then an
environment variable, then a folder under :func:`clothwild_home`. Nothing is ever
downloaded.

=====================  ==========================  =====================================
asset                  environment variable        default
=====================  ==========================  =====================================
everything             ``CLOTHWILD_HOME``          ``~/.cache/clothwild``
Anny model cache       ``CLOTHWILD_ANNY_CACHE``    ``$CLOTHWILD_HOME/anny``
SMPL ``.pkl`` files    ``CLOTHWILD_SMPL_DIR``      ``$CLOTHWILD_HOME/smpl``
SMPLicit files         ``CLOTHWILD_SMPLICIT_DIR``  ``$CLOTHWILD_HOME/smplicit``
=====================  ==========================  =====================================

The Anny cache is per user (not per checkout) so that its ~80 s first build happens
once per machine and fresh clones, CI included, reuse it.
"""

from __future__ import annotations

import os
from pathlib import Path

__all__ = ["clothwild_home", "anny_cache_dir", "asset_dir", "configure_anny_cache"]


def clothwild_home() -> Path:
    """Root of clothwild's per-user data (``CLOTHWILD_HOME`` or ``~/.cache/clothwild``)."""
    env = os.environ.get("CLOTHWILD_HOME")
    return Path(env).expanduser() if env else Path.home() / ".cache" / "clothwild"


def anny_cache_dir() -> Path:
    """Folder for Anny's compiled model cache."""
    env = os.environ.get("CLOTHWILD_ANNY_CACHE")
    return Path(env).expanduser() if env else clothwild_home() / "anny"


def asset_dir(kind: str, explicit: str | os.PathLike[str] | None = None) -> Path:
    """Folder of a user-supplied asset kind (``smpl`` or ``smplicit``).

    Args:
        kind: ``smpl`` or ``smplicit``.
        explicit: a path given by the caller; wins when not ``None``.
    """
    if explicit is not None:
        return Path(explicit).expanduser()
    env = os.environ.get(f"CLOTHWILD_{kind.upper()}_DIR")
    return Path(env).expanduser() if env else clothwild_home() / kind


def configure_anny_cache() -> Path:
    """Point Anny at clothwild's cache folder (unless ``ANNY_CACHE_DIR`` is set) and return it.

    Called right before an Anny model is built, never at import time.
    """
    from clothwild.ops.warp_init import init_warp

    init_warp()  # before Anny's import starts Warp, so it starts quietly
    from anny import paths as anny_paths

    path = Path(os.environ["ANNY_CACHE_DIR"]) if "ANNY_CACHE_DIR" in os.environ else (
        anny_cache_dir()
    )
    path.mkdir(parents=True, exist_ok=True)
    anny_paths.set_anny_cache_path(path)
    return path
