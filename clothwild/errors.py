"""The project's own exception types (all subclasses of ``ValueError`` or ``OSError``)."""

from __future__ import annotations


class ClothwildError(Exception):
    """Base class of every error clothwild raises on purpose."""


class AssetError(ClothwildError, ValueError):
    """A model or asset file exists but is not what was expected (wrong keys, shapes, format)."""


class UnsafePickleError(AssetError):
    """A pickle asked for a global that the restricted unpickler does not admit."""


class ParamsError(ClothwildError, ValueError):
    """A parameter file (``params.json``, Pose2Pose JSON) is malformed."""


class ImageError(ClothwildError, ValueError):
    """An image (file, bytes or array) is unreadable, corrupt, too large or of the wrong shape."""
