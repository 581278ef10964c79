"""Human parsing images (LIP ids) and looking their label up at DensePose points.

Reading (:func:`read_parsing`), always through the guarded image loader
(:func:`clothwild.io.image.load_image`), which returns RGB:

* **Indexed PNG** (mode ``P``, as SCHP writes): before decoding, the file's palette is
  replaced by the grey ramp ``i -> (i, i, i)`` (and any ``tRNS`` chunk dropped), so the
  decoded grey value *is* the index, whatever colours the palette had.
* **Grey** 8-bit PNG (mode ``L``, as the LIP annotations are): the grey value is the id.
* **RGB** colour-coded parsing: decoded with the PASCAL-VOC / SCHP / LIP colour map
  (:func:`lip_palette`); any other colour is an error.

A colour image whose pixels are all grey holds ids in its three channels, unless they
are only LIP's two grey colours (background and coat). JPEGs, PNGs with transparent
pixels and grey parsings with more than a trace of ids beyond LIP's 0..19 are refused.

Frames (:data:`ParsingFrame`):

* ``"image"``: the PNG has the image's size; pixel ``(x, y)`` is image pixel ``(x, y)``.
* ``"box"``: the PNG covers the raw annotation box stretched to the PNG's size, as the
  LIP crops of COCO persons do (the release maps them back with the box centre and size:
  ``u = (x - c_x) W_p / w + W_p / 2``, ``v = (y - c_y) H_p / h + H_p / 2``).

A point reads the id of the nearest parsing pixel; points off the parsing get ``-1``.
"""

from __future__ import annotations

import functools
import os
import zlib
from typing import Literal

import numpy as np

from clothwild.data.files import require_file
from clothwild.data.labels import LIP_NUM_CLASSES
from clothwild.data.sample import DataError
from clothwild.errors import ImageError
from clothwild.io.image import load_image

__all__ = [
    "ParsingFrame",
    "check_parsing_frame",
    "lip_palette",
    "lookup_parsing",
    "parsing_in_crop",
    "read_parsing",
]

ParsingFrame = Literal["image", "box"]


def check_parsing_frame(frame: str) -> None:
    """``ValueError`` unless ``frame`` is a :data:`ParsingFrame`."""
    if frame not in ("box", "image"):
        raise ValueError(f"parsing_frame={frame!r}; expected 'box' or 'image'")

_PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
_MAX_BYTES = 100_000_000
#: Share of a grey parsing's pixels with ids beyond LIP's above which the file is refused
#: (a trace is kept as unknown ``-1``: PASCAL-style 255 "ignore" borders).
_MAX_UNKNOWN_SHARE = 0.05


def lip_palette(num: int = 256) -> np.ndarray:
    """The PASCAL-VOC colour map that LIP / SCHP parsing PNGs use.

    Index bits ``b0 b1 b2`` go to the top bit of R, G, B, the next three to the next bit,
    and so on.

    Args:
        num: Number of entries.

    Returns:
        ``(num, 3)`` uint8.
    """
    palette = np.zeros((num, 3), dtype=np.uint8)
    for index in range(num):
        lab, bit = index, 7
        rgb = [0, 0, 0]
        while lab and bit >= 0:
            for channel in range(3):
                rgb[channel] |= ((lab >> channel) & 1) << bit
            lab >>= 3
            bit -= 1
        palette[index] = rgb
    return palette


def _png_chunks(data: bytes) -> list[tuple[bytes, bytes]]:
    """Split a PNG into ``(type, body)`` chunks up to ``IEND``.

    Raises:
        ValueError: For a truncated chunk structure.
    """
    chunks: list[tuple[bytes, bytes]] = []
    pos = len(_PNG_SIGNATURE)
    while pos + 8 <= len(data):
        length = int.from_bytes(data[pos : pos + 4], "big")
        ctype = data[pos + 4 : pos + 8]
        end = pos + 12 + length
        if end > len(data):
            raise ValueError(f"chunk {ctype!r} runs past the end of the file")
        chunks.append((ctype, data[pos + 8 : pos + 8 + length]))
        pos = end
        if ctype == b"IEND":
            return chunks
    raise ValueError("no IEND chunk")


def _chunk(ctype: bytes, body: bytes) -> bytes:
    """Encode one PNG chunk with its CRC."""
    crc = zlib.crc32(ctype + body) & 0xFFFFFFFF
    return len(body).to_bytes(4, "big") + ctype + body + crc.to_bytes(4, "big")


def _grey_ramp_palette(data: bytes, name: str) -> tuple[bytes, int, int]:
    """Rewrite an indexed PNG's palette to ``i -> (i, i, i)``; other PNGs unchanged.

    Returns:
        ``(png bytes, colour type, bit depth)``; ``(-1, -1)`` for non-PNG data.

    Raises:
        DataError: For a PNG whose chunk structure is broken.
    """
    if not data.startswith(_PNG_SIGNATURE):
        return data, -1, -1
    try:
        chunks = _png_chunks(data)
    except ValueError as exc:
        raise DataError(f"{name}: corrupt PNG ({exc}); expected a parsing PNG") from exc
    if not chunks or chunks[0][0] != b"IHDR" or len(chunks[0][1]) < 10:
        raise DataError(f"{name}: PNG without a valid IHDR; expected a parsing PNG")
    bit_depth, colour_type = chunks[0][1][8], chunks[0][1][9]
    if colour_type != 3:
        return data, colour_type, bit_depth
    out = [_PNG_SIGNATURE]
    for ctype, body in chunks:
        if ctype == b"tRNS":
            continue
        if ctype == b"PLTE":
            body = bytes(v for i in range(len(body) // 3) for v in (i, i, i))
        out.append(_chunk(ctype, body))
    return b"".join(out), colour_type, bit_depth


@functools.lru_cache(maxsize=1)
def _palette_codes() -> tuple[np.ndarray, np.ndarray]:
    """The LIP palette as sorted ``0xRRGGBB`` codes and the index of each."""
    palette = lip_palette().astype(np.int64)
    codes = (palette[:, 0] << 16) | (palette[:, 1] << 8) | palette[:, 2]
    order = np.argsort(codes)
    return codes[order], order


def _decode_colours(rgb: np.ndarray, name: str) -> np.ndarray:
    """Map RGB colours of the LIP palette back to ids.

    Raises:
        DataError: For a colour outside the palette.
    """
    sorted_codes, order = _palette_codes()
    pix = rgb.astype(np.int64)
    pix_codes = (pix[..., 0] << 16) | (pix[..., 1] << 8) | pix[..., 2]
    pos = np.clip(np.searchsorted(sorted_codes, pix_codes), 0, len(sorted_codes) - 1)
    found = sorted_codes[pos] == pix_codes
    if not found.all():
        bad = tuple(int(v) for v in rgb[~found][0])
        raise DataError(
            f"{name}: colour {bad} is not in the LIP/VOC palette; expected an indexed, "
            "grey (id) or LIP-palette-coloured parsing PNG"
        )
    return order[pos].astype(np.int64)


def read_parsing(path: str | os.PathLike[str]) -> np.ndarray:
    """Read a parsing image as an id map (see the module docstring for the formats).

    Args:
        path: The parsing file (PNG; other lossless formats work when grey or coloured).

    Returns:
        ``(H, W)`` int64 ids.

    Raises:
        DataFileNotFoundError: If the file is missing.
        DataError: If it is not a readable parsing image.
    """
    p = require_file(path, "parsing PNG (LIP ids)")
    name = str(p)
    try:
        if p.stat().st_size > _MAX_BYTES:
            raise DataError(f"{name}: larger than {_MAX_BYTES} bytes; expected a parsing PNG")
        data = p.read_bytes()
    except OSError as exc:
        raise DataError(f"{name}: cannot read ({exc}); expected a parsing PNG") from exc
    if data.startswith(b"\xff\xd8"):
        raise DataError(f"{name}: a JPEG; expected a lossless parsing image (PNG): JPEG "
                        "alters the ids at every label edge")
    data, colour_type, bit_depth = _grey_ramp_palette(data, name)
    if colour_type in (0, 4) and bit_depth != 8:
        raise DataError(f"{name}: {bit_depth}-bit grey PNG; expected 8-bit ids (or an indexed PNG)")
    if colour_type in (4, 6) and _has_transparency(data):
        raise DataError(f"{name}: a PNG with transparent pixels; expected an opaque parsing "
                        "PNG (the loader would blend the ids or colours with white)")
    try:
        rgb = load_image(data, max_bytes=_MAX_BYTES)
    except ImageError as exc:
        raise DataError(f"{name}: {exc}") from exc
    grey = (rgb[..., 0] == rgb[..., 1]).all() and (rgb[..., 1] == rgb[..., 2]).all()
    # grey and indexed PNGs (through the grey ramp) hold ids; a colour image whose pixels
    # are all grey holds ids in three channels, unless its greys are only LIP's two grey
    # colours, background (0, 0, 0) and coat (128, 128, 128), which as ids would be
    # background and the unknown 128
    lip_greys = grey and bool(np.isin(rgb[..., 0], (0, 128)).all())
    if colour_type in (0, 3, 4) or (grey and not lip_greys):
        ids = rgb[..., 0].astype(np.int64)
        unknown = ids >= LIP_NUM_CLASSES
        if unknown.mean() > _MAX_UNKNOWN_SHARE:
            raise DataError(f"{name}: {100 * unknown.mean():.0f}% of the pixels hold ids "
                            f"{LIP_NUM_CLASSES}-{int(ids.max())}; expected LIP ids "
                            f"0..{LIP_NUM_CLASSES - 1} (is it a visualisation with scaled "
                            "grey values?)")
        return ids
    return _decode_colours(rgb, name)


def _has_transparency(data: bytes) -> bool:
    """Whether a PNG with an alpha channel has any pixel that is not opaque."""
    import io

    from PIL import Image

    with Image.open(io.BytesIO(data)) as im:
        alpha = np.asarray(im.getchannel("A"))
    return bool((alpha < 255).any())


def lookup_parsing(
    parsing: np.ndarray,
    points: np.ndarray,
    frame: ParsingFrame,
    box: np.ndarray | None = None,
) -> np.ndarray:
    """The parsing id at image points (nearest pixel; ``-1`` off the parsing).

    Args:
        parsing: ``(H_p, W_p)`` ids from :func:`read_parsing`.
        points: ``(N, 2)`` image pixel coordinates.
        frame: ``"image"`` or ``"box"`` (see the module docstring).
        box: ``(4,)`` raw annotation ``xywh``; required for ``"box"``.

    Returns:
        ``(N,)`` int64.

    Raises:
        ValueError: For an unknown frame or a missing / empty box.
    """
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 2)
    h_p, w_p = parsing.shape
    if frame == "box":
        if box is None:
            raise ValueError("lookup_parsing: frame 'box' needs the annotation box")
        x, y, w, h = (float(v) for v in np.asarray(box).reshape(4))
        if w <= 0 or h <= 0:
            raise ValueError(f"lookup_parsing: empty box {box!r}")
        u = (pts[:, 0] - (x + w / 2)) * w_p / w + w_p / 2
        v = (pts[:, 1] - (y + h / 2)) * h_p / h + h_p / 2
    elif frame == "image":
        u, v = pts[:, 0], pts[:, 1]
    else:
        raise ValueError(f"lookup_parsing: frame {frame!r}; expected 'image' or 'box'")
    col, row = np.rint(u).astype(np.int64), np.rint(v).astype(np.int64)
    inside = (col >= 0) & (col < w_p) & (row >= 0) & (row < h_p)
    out = np.full(pts.shape[0], -1, dtype=np.int64)
    out[inside] = parsing[row[inside], col[inside]]
    return out


def parsing_in_crop(
    parsing: np.ndarray,
    frame: ParsingFrame,
    crop_to_image: np.ndarray,
    out_hw: tuple[int, int],
    box: np.ndarray | None = None,
) -> np.ndarray:
    """The parsing id under every pixel centre of a crop (nearest parsing pixel).

    Crop pixel ``[i, j]`` (centre ``(x, y) = (j, i)``) reads the parsing at image point
    ``crop_to_image @ (j, i, 1)``, as :func:`lookup_parsing` reads a DensePose point.

    Args:
        parsing: ``(H_p, W_p)`` ids from :func:`read_parsing`.
        frame: ``"image"`` or ``"box"``.
        crop_to_image: ``(2, 3)`` affine from crop pixels to image pixels.
        out_hw: The crop's ``(H, W)``.
        box: ``(4,)`` raw annotation ``xywh``; required for ``"box"``.

    Returns:
        ``(H, W)`` int64 ids, ``-1`` where the crop pixel is off the parsing.
    """
    h, w = (int(v) for v in out_hw)
    rows, cols = np.mgrid[0:h, 0:w]
    pts = np.stack([cols.ravel(), rows.ravel()], axis=1).astype(np.float64)
    a = np.asarray(crop_to_image, dtype=np.float64).reshape(2, 3)
    image_pts = pts @ a[:, :2].T + a[:, 2]
    return lookup_parsing(parsing, image_pts, frame, box).reshape(h, w)
