"""A restricted unpickler for the licensed asset files users bring (SMPLicit clusters, SMPL).

Pickles can run arbitrary code: every global a pickle names is imported and may be called.
:func:`restricted_load` resolves globals only through an explicit allow-list that maps
``(module, name)`` to the object to hand back, so nothing is imported on the pickle's
behalf and anything else raises :class:`~clothwild.errors.UnsafePickleError` naming the
file and the refused global (for example ``os.system``).

Ready-made allow-lists:

* :data:`NUMPY_ARRAY_GLOBALS` -- plain numpy arrays, dtypes and scalars, for pickles written
  by numpy 1.x (``numpy.core.*``) as well as numpy 2.x (``numpy._core.*``).

:func:`load_npy_object_array` reads a ``.npy`` file whose dtype is ``object`` (what
``np.save`` writes for ragged data, such as the SMPLicit cluster files) without
``allow_pickle=True``: the header is parsed with :mod:`numpy.lib.format` and the pickled
payload goes through :func:`restricted_load` with :data:`NUMPY_ARRAY_GLOBALS`.
"""

from __future__ import annotations

import io
import logging
import os
import pickle
from collections.abc import Mapping
from typing import IO, Any

import numpy as np
from numpy.lib import format as npy_format

from clothwild.errors import AssetError, UnsafePickleError

__all__ = [
    "NUMPY_ARRAY_GLOBALS",
    "load_npy_object_array",
    "restricted_load",
]

logger = logging.getLogger(__name__)

AllowList = Mapping[tuple[str, str], object]


def _numpy_internals() -> dict[str, object]:
    """Return numpy's pickle helpers (``_reconstruct``, ``scalar``, ``_frombuffer``).

    Returns:
        A dict from helper name to the function of the installed numpy (1.x or 2.x).
    """
    try:  # numpy >= 2
        from numpy._core import multiarray, numeric  # type: ignore[attr-defined]
    except ImportError:  # pragma: no cover - numpy 1.x
        from numpy.core import multiarray, numeric  # type: ignore[no-redef]
    helpers: dict[str, object] = {
        "_reconstruct": multiarray._reconstruct,
        "scalar": multiarray.scalar,
    }
    frombuffer = getattr(numeric, "_frombuffer", None)
    if frombuffer is not None:
        helpers["_frombuffer"] = frombuffer
    return helpers


def _latin1_encode(text: str, encoding: str = "utf-8", errors: str = "strict") -> bytes:
    """Stand-in for ``_codecs.encode`` that only performs the latin-1 encoding.

    Python 3 writes ``bytes`` under pickle protocols 0-2 as ``_codecs.encode(text,
    "latin1")``; numpy arrays pickled that way need it. Other codecs (some decompress) are
    refused.

    Args:
        text: The string to encode.
        encoding: Must be ``latin1`` / ``latin-1``.
        errors: Error handler (``strict``).

    Returns:
        The encoded bytes.

    Raises:
        UnsafePickleError: For any other encoding.
    """
    if not isinstance(text, str) or encoding.lower().replace("-", "").replace("_", "") not in (
        "latin1",
        "iso88591",
    ):
        raise UnsafePickleError(f"refusing _codecs.encode with encoding {encoding!r}")
    return text.encode("latin1", errors)


def _numpy_allow_list() -> dict[tuple[str, str], object]:
    """Build :data:`NUMPY_ARRAY_GLOBALS` for both numpy module layouts.

    Returns:
        The allow-list mapping ``(module, name)`` to the object to return.
    """
    helpers = _numpy_internals()
    allowed: dict[tuple[str, str], object] = {
        ("numpy", "ndarray"): np.ndarray,
        ("numpy", "dtype"): np.dtype,
        ("_codecs", "encode"): _latin1_encode,
    }
    for core in ("numpy.core", "numpy._core"):
        allowed[(f"{core}.multiarray", "_reconstruct")] = helpers["_reconstruct"]
        allowed[(f"{core}.multiarray", "scalar")] = helpers["scalar"]
        if "_frombuffer" in helpers:
            # numpy >= 1.16 with pickle protocol 5 reduces contiguous arrays to this.
            allowed[(f"{core}.numeric", "_frombuffer")] = helpers["_frombuffer"]
    return allowed


#: Globals needed to unpickle plain numpy arrays (any numeric or object dtype), dtypes and
#: numpy scalars, written by numpy 1.x or 2.x under any pickle protocol (``_codecs.encode``,
#: used for ``bytes`` under protocols 0-2, is admitted for latin-1 only). Combine with
#: ``|`` to extend it.
NUMPY_ARRAY_GLOBALS: Mapping[tuple[str, str], object] = _numpy_allow_list()


class _RestrictedUnpickler(pickle.Unpickler):
    """An unpickler whose globals come only from an allow-list."""

    def __init__(self, file: IO[bytes], allowed: AllowList, source: str) -> None:
        """Set up the unpickler.

        Args:
            file: Binary stream positioned at the pickle.
            allowed: ``(module, name)`` -> object to return for that global.
            source: File name (or description) used in error messages.
        """
        # latin1 lets numpy arrays pickled under Python 2 load (their raw data are ``str``).
        super().__init__(file, encoding="latin1")
        self._allowed = allowed
        self._source = source

    def find_class(self, module: str, name: str) -> Any:
        """Return the allowed object for ``module.name`` or refuse it.

        Args:
            module: Module named by the pickle.
            name: Global name named by the pickle.

        Returns:
            The object the allow-list maps ``(module, name)`` to.

        Raises:
            UnsafePickleError: If the global is not in the allow-list.
        """
        key = (module, name)
        if key in self._allowed:
            return self._allowed[key]
        raise UnsafePickleError(
            f"{self._source}: refusing to unpickle global {module}.{name}; this file is "
            "not a plain data file of the expected kind (it may be corrupt or malicious)"
        )

    def persistent_load(self, pid: Any) -> Any:
        """Refuse persistent ids (they would need caller-specific resolution).

        Args:
            pid: The persistent id stored in the pickle.

        Raises:
            UnsafePickleError: Always.
        """
        raise UnsafePickleError(f"{self._source}: refusing to unpickle persistent id {pid!r}")


def restricted_load(
    fileobj_or_bytes: IO[bytes] | bytes | bytearray | memoryview,
    allowed: AllowList,
    *,
    source: str,
) -> object:
    """Unpickle data whose globals are restricted to an allow-list.

    Args:
        fileobj_or_bytes: A binary file object positioned at the pickle, or the pickle bytes.
        allowed: Maps ``(module, name)`` to the object to return for that global, e.g.
            :data:`NUMPY_ARRAY_GLOBALS`. Nothing outside it is imported or called.
        source: The file name (or a description) quoted in error messages.

    Returns:
        The unpickled object.

    Raises:
        UnsafePickleError: If the pickle names a global outside ``allowed``.
        AssetError: If the data are not a valid pickle (truncated, corrupt), or if
            rebuilding an allowed object fails.
    """
    if isinstance(fileobj_or_bytes, bytes | bytearray | memoryview):
        stream: IO[bytes] = io.BytesIO(bytes(fileobj_or_bytes))
    else:
        stream = fileobj_or_bytes
    try:
        return _RestrictedUnpickler(stream, allowed, source).load()
    except UnsafePickleError as exc:
        if str(exc).startswith(f"{source}:"):
            raise
        raise UnsafePickleError(f"{source}: {exc}") from exc
    except (
        pickle.UnpicklingError,
        EOFError,
        ValueError,
        TypeError,
        AttributeError,
        IndexError,
        KeyError,
        MemoryError,
        UnicodeDecodeError,
    ) as exc:
        raise AssetError(f"{source}: not a valid pickle of the expected kind ({exc})") from exc


def _read_npy_header(stream: IO[bytes], source: str) -> tuple[tuple[int, ...], bool, np.dtype]:
    """Parse a ``.npy`` header.

    Args:
        stream: Binary stream positioned at the start of the file.
        source: File name for error messages.

    Returns:
        ``(shape, fortran_order, dtype)``.

    Raises:
        AssetError: If the magic string or header is invalid.
    """
    try:
        version = npy_format.read_magic(stream)
        if version == (1, 0):
            shape, fortran, dtype = npy_format.read_array_header_1_0(stream)
        elif version == (2, 0):
            shape, fortran, dtype = npy_format.read_array_header_2_0(stream)
        else:
            private = getattr(npy_format, "_read_array_header", None)
            if private is None:
                raise ValueError(f"unsupported .npy format version {version}")
            shape, fortran, dtype = private(stream, version)
    except (ValueError, EOFError, SyntaxError) as exc:
        raise AssetError(f"{source}: not a valid .npy file ({exc})") from exc
    return tuple(shape), bool(fortran), np.dtype(dtype)


def load_npy_object_array(path: str | os.PathLike[str]) -> np.ndarray:
    """Read a ``.npy`` file, unpickling an object-dtype payload through the safe path.

    This replaces ``np.load(path, allow_pickle=True)``: the header is parsed with
    :mod:`numpy.lib.format`, and for ``dtype=object`` the pickled payload is loaded with
    :func:`restricted_load` and :data:`NUMPY_ARRAY_GLOBALS` (so elements may be numbers,
    strings, lists, tuples, dicts and numpy arrays, nothing else). Files with a plain
    numeric dtype are read with ``np.load(..., allow_pickle=False)``.

    Args:
        path: The ``.npy`` file.

    Returns:
        The stored array, with the shape recorded in the header, e.g. ``(M,)`` of dtype
        object for the SMPLicit cluster files.

    Raises:
        FileNotFoundError: If ``path`` does not exist.
        UnsafePickleError: If the payload names a global that is not a numpy array part.
        AssetError: If the file is not a valid ``.npy`` file or its payload does not match
            its header.
    """
    path_str = os.fspath(path)
    if not os.path.isfile(path_str):
        found = "a folder, not a file" if os.path.isdir(path_str) else "no such file"
        raise FileNotFoundError(f"{path_str}: {found} (expected a .npy array file)")
    with open(path_str, "rb") as stream:
        shape, _fortran, dtype = _read_npy_header(stream, path_str)
        if not dtype.hasobject:
            stream.seek(0)
            try:
                return np.load(stream, allow_pickle=False)
            except (ValueError, EOFError, OSError) as exc:
                raise AssetError(f"{path_str}: not a valid .npy file ({exc})") from exc
        array = restricted_load(stream, NUMPY_ARRAY_GLOBALS, source=path_str)
    if not isinstance(array, np.ndarray):
        raise AssetError(f"{path_str}: payload is a {type(array).__name__}, expected a numpy array")
    if tuple(array.shape) != shape:
        raise AssetError(
            f"{path_str}: payload has shape {tuple(array.shape)} but the header says {shape}"
        )
    logger.debug("loaded object array %s with shape %s", path_str, shape)
    return array
