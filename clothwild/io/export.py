"""Mesh export: OBJ per mesh and one merged GLB scene with a colour per garment type.

Functions return bytes; :func:`write_outputs` writes them atomically. Only this module
(and the rest of ``io/``) touches trimesh's exporters.
"""

from __future__ import annotations

import os
from collections.abc import Iterable
from pathlib import Path

import numpy as np

from clothwild.io.atomic import atomic_write_files
from clothwild.names import GARMENTS

#: RGBA colour per mesh name in the GLB scene.
MESH_COLORS: dict[str, tuple[int, int, int, int]] = {
    "body": (224, 186, 160, 255),
    "uppercloth": (60, 110, 190, 255),
    "coat": (120, 80, 50, 255),
    "pants": (50, 55, 70, 255),
    "skirts": (160, 60, 110, 255),
    "shoes": (30, 30, 30, 255),
}


def obj_bytes(verts: np.ndarray, faces: np.ndarray) -> bytes:
    """Wavefront OBJ text of a triangle mesh (1-based faces, 6 decimals).

    The text is exactly ``"v %.6f %.6f %.6f"`` / ``"f %d %d %d"`` per line; the numbers are
    formatted by numpy array operations (:func:`format_fixed`, :func:`format_ints`), which
    release the GIL, so the preview threads of the photo export run beside it.
    """
    v = np.asarray(verts, dtype=np.float64).reshape(-1, 3)
    f = np.asarray(faces, dtype=np.int64).reshape(-1, 3)
    parts = [b"# clothwild\n"]
    if len(v):
        parts.append(_lines(b"v", format_fixed(v.ravel(), 6), 3))
    if len(f):
        parts.append(_lines(b"f", format_ints((f + 1).ravel()), 3))
    return b"".join(parts)


def _lines(tag: bytes, fields: np.ndarray, per_line: int) -> bytes:
    """``tag f1 f2 ...\n`` per ``per_line`` fields of a ``(N, W)`` uint8 array whose
    fields are right-aligned in ``W`` bytes, padded with zero bytes on the left."""
    n, w = fields.shape
    rows = n // per_line
    cells = fields.reshape(rows, per_line, w)
    space = np.full((rows, 1), ord(" "), dtype=np.uint8)
    pieces = [np.broadcast_to(np.frombuffer(tag, dtype=np.uint8), (rows, len(tag)))]
    for k in range(per_line):
        pieces += [space, cells[:, k]]
    pieces.append(np.full((rows, 1), ord("\n"), dtype=np.uint8))
    flat = np.concatenate(pieces, axis=1).ravel()
    return flat[flat != 0].tobytes()


#: ``(1000,)`` uint32 whose little-endian bytes are the three ASCII digits of ``0..999``
#: and a zero (one 4-byte gather per group instead of a 3-byte row gather)
_DIGITS3 = np.array([list(b"%03d\0" % i) for i in range(1000)], dtype=np.uint8).view("<u4")[:, 0]
_POW10 = np.array([10 ** i for i in range(1, 19)], dtype=np.int64)


def _digits(values: np.ndarray, width: int) -> np.ndarray:
    """``(N, width)`` uint8 ASCII digits of non-negative int64 ``values`` below
    ``10^width``, zero-padded on the left with ``0`` digits (three at a time from a
    table: int64 division is slow)."""
    groups = -(-width // 3)
    rest = values.astype(np.int32) if width <= 9 else values.copy()
    out = np.empty((len(values), groups), dtype="<u4")
    for g in range(groups - 1, -1, -1):
        rest, d = np.divmod(rest, 1000)
        out[:, g] = _DIGITS3.take(d)
    chars = out.view(np.uint8).reshape(len(values), groups, 4)[:, :, :3]
    return chars.reshape(len(values), 3 * groups)[:, 3 * groups - width:]


def _strip_leading(digits: np.ndarray, ndig: np.ndarray) -> np.ndarray:
    """``digits`` with the padding zeros in front of each value's ``ndig`` digits set to
    zero bytes."""
    width = digits.shape[1]
    pad = np.arange(width)[None, :] < (width - ndig)[:, None]
    return np.where(pad, np.uint8(0), digits)


def format_ints(values: np.ndarray) -> np.ndarray:
    """``"%d" % v`` of every int64 value, as a ``(N, W)`` uint8 array right-aligned in
    ``W`` bytes, zero bytes on the left (see :func:`obj_bytes`)."""
    v = np.asarray(values, dtype=np.int64).ravel()
    if len(v) == 0:
        return np.zeros((0, 1), dtype=np.uint8)
    if int(v.min()) == np.iinfo(np.int64).min:
        return _python_fields([b"%d" % int(x) for x in v])
    mag = np.abs(v)
    width = len(str(int(mag.max())))
    ndig = _digit_count(mag)
    out = np.zeros((len(v), width + 1), dtype=np.uint8)
    out[:, 1:] = _strip_leading(_digits(mag, width), ndig)
    neg = np.flatnonzero(v < 0)
    out[neg, width - ndig[neg]] = ord("-")
    return out


def _digit_count(mag: np.ndarray) -> np.ndarray:
    """Decimal digits of non-negative int64 values (``0`` has one)."""
    return np.searchsorted(_POW10, mag, side="right") + 1


def format_fixed(values: np.ndarray, decimals: int = 6) -> np.ndarray:
    """``"%.{decimals}f" % v`` of every float64 value, as :func:`format_ints` lays out.

    Each value is scaled to an integer count of ``10^-decimals`` and rounded half to even;
    where that product is within ``1e-7`` of a half-way point (its own rounding error could
    decide the digit) or the value is not finite or too large for int64, the value is
    formatted by Python instead, so the text equals ``%``-formatting for every value.
    """
    v = np.asarray(values, dtype=np.float64).ravel()
    if len(v) == 0:
        return np.zeros((0, 1), dtype=np.uint8)
    scale = 10.0 ** decimals
    with np.errstate(invalid="ignore", over="ignore"):
        scaled = np.abs(v) * scale
        frac = scaled - np.floor(scaled)
        slow = ~np.isfinite(scaled) | (scaled >= 2.0 ** 52) | (np.abs(frac - 0.5) < 1e-7)
    fmt = b"%." + str(decimals).encode() + b"f"
    if slow.all():
        return _python_fields([fmt % float(x) for x in v])
    q = np.rint(np.where(slow, 0.0, scaled)).astype(np.int64)
    ip, fp = np.divmod(q, 10 ** decimals)
    iwidth = len(str(int(ip.max())))
    ndig = _digit_count(ip)
    width = 1 + iwidth + 1 + decimals  # sign, integer digits, point, decimals
    out = np.zeros((len(v), width), dtype=np.uint8)
    out[:, 1:1 + iwidth] = _strip_leading(_digits(ip, iwidth), ndig)
    out[:, 1 + iwidth] = ord(".")
    out[:, 2 + iwidth:] = _digits(fp, decimals)
    neg = np.flatnonzero(np.signbit(v) & ~slow)
    out[neg, iwidth - ndig[neg]] = ord("-")
    idx = np.flatnonzero(slow)
    if len(idx):
        text = [fmt % float(v[i]) for i in idx]
        longest = max(len(t) for t in text)
        if longest > width:
            out = np.concatenate([np.zeros((len(v), longest - width), dtype=np.uint8), out], 1)
            width = longest
        out[idx] = _python_fields(text, width)
    return out


def _python_fields(text: list[bytes], width: int | None = None) -> np.ndarray:
    """Byte strings right-aligned in a zero-padded ``(N, width)`` uint8 array."""
    width = max(max((len(t) for t in text), default=1), width or 1)
    out = np.zeros((len(text), width), dtype=np.uint8)
    for i, t in enumerate(text):
        out[i, width - len(t):] = np.frombuffer(t, dtype=np.uint8)
    return out


def glb_bytes(meshes: dict[str, tuple[np.ndarray, np.ndarray]],
              colors: dict[str, tuple[int, int, int, int]] | None = None) -> bytes:
    """A binary glTF scene holding every non-empty mesh, one node per name.

    ``colors``: RGBA per name, replacing :data:`MESH_COLORS` (one colour per garment
    type by default).
    """
    import trimesh

    scene = trimesh.Scene()
    for name, (v, f) in meshes.items():
        if len(v) == 0 or len(f) == 0:
            continue
        m = trimesh.Trimesh(np.asarray(v, dtype=np.float64), np.asarray(f), process=False)
        color = (colors or {}).get(name) or MESH_COLORS.get(name, (200, 200, 200, 255))
        m.visual = trimesh.visual.ColorVisuals(
            m, vertex_colors=np.tile(np.asarray(color, dtype=np.uint8), (len(v), 1))
        )
        scene.add_geometry(m, node_name=name, geom_name=name)
    return scene.export(file_type="glb")


#: The files of one reconstruction (a photo's, a parameter file's, an edit's). Writing a
#: reconstruction into a folder removes those of an earlier one that it does not write
#: itself (a garment no longer present, a preview of the garments before an edit), so
#: that the folder describes one reconstruction.
RECONSTRUCTION_FILES: tuple[str, ...] = (
    "body.obj", *(f"{g}.obj" for g in GARMENTS), "scene.glb", "viewer.html", "params.json",
    "preview.png")


def write_people(folder: str | os.PathLike[str], people: list[dict[str, bytes]]
                 ) -> list[Path]:
    """Write a photo's reconstructions into ``folder``: one person's files in it, several
    people's into ``person0/``, ``person1/``, ... in one write (all or none,
    :func:`~clothwild.io.atomic.atomic_write_files`), removing in the same write what an
    earlier reconstruction of another number of people left: the top-level files when
    there are several now, the ``personK/`` folders beyond them (or all, for one), so that
    the folder describes this reconstruction alone.

    Returns:
        The written paths.
    """
    import re

    folder = Path(folder)
    if len(people) == 1:
        files = dict(people[0])
        keep = 0
    else:
        files = {f"person{k}/{name}": data for k, person in enumerate(people)
                 for name, data in person.items()}
        keep = len(people)
    # an earlier reconstruction's files that this one does not write go (those it
    # writes are skipped): the top level's, each person's, the persons beyond them
    earlier = list(RECONSTRUCTION_FILES)
    earlier += [f"person{k}/{n}" for k in range(keep) for n in RECONSTRUCTION_FILES]
    if folder.is_dir():  # the personK/ folders of an earlier reconstruction of more
        for old in sorted(folder.glob("person*")):  # people (also ones left empty)
            m = re.fullmatch(r"person(\d+)", old.name)
            if m and old.is_dir() and int(m.group(1)) >= keep:
                earlier += [*(f"{old.name}/{n}" for n in RECONSTRUCTION_FILES), old.name]
    return atomic_write_files(folder, files, remove=earlier)


def write_outputs(folder: str | os.PathLike[str], files: dict[str, bytes],
                  replaces: Iterable[str] = ()) -> list[Path]:
    """Write every ``name -> bytes`` into ``folder``, all or none
    (:func:`~clothwild.io.atomic.atomic_write_files`), removing in the same write the
    files named in ``replaces`` that ``files`` does not hold (e.g.
    :data:`RECONSTRUCTION_FILES`).

    Returns:
        The written paths.
    """
    return atomic_write_files(folder, files, remove=replaces)
