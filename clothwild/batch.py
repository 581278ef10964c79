"""Batch reconstruction of many photos: ``clothwild reconstruct DIR/ -o OUT/``.

:func:`reconstruct_batch` runs :class:`clothwild.photo.Pipeline` over the images of a
folder (sorted, recursively: ``.jpg .jpeg .png .bmp .gif .tif .tiff .webp``) or of a list
file (one path per line, ``#`` comments), one result folder per image
(``OUT/<relative path without suffix>/``, one ``personK/`` sub-folder per box when
several boxes are given). Per image:

* all of its files are made before any is written, then each file is written atomically,
  and a ``done.json`` marker last; a re-run skips images whose marker exists;
* a failure (unreadable image, no person found, ...) is reported with its reason and the
  batch goes on; nothing of a failed image is written.

At the end ``OUT/summary.json`` (atomically) lists every image with its status
(``done``, ``skipped``, ``failed``), reason and seconds, plus the counts; the command exits
non-zero only if something failed.
"""

from __future__ import annotations

import json
import logging
import os
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from clothwild.errors import ClothwildError
from clothwild.io.atomic import atomic_write_text

__all__ = ["IMAGE_SUFFIXES", "BatchSummary", "list_images", "reconstruct_batch"]

logger = logging.getLogger(__name__)

IMAGE_SUFFIXES = (".jpg", ".jpeg", ".png", ".bmp", ".gif", ".tif", ".tiff", ".webp")
DONE = "done.json"


def list_images(source: str | os.PathLike[str]) -> tuple[Path, list[Path]]:
    """``(base folder, image paths)`` of a folder (recursive) or a list file.

    Raises:
        FileNotFoundError: If ``source`` does not exist.
        ValueError: If a list file names a missing file or is not text, or there is no
            image at all.
    """
    src = Path(source)
    kinds = ", ".join(sorted(IMAGE_SUFFIXES))
    if src.is_dir():
        files = sorted(p for p in src.rglob("*")
                       if p.is_file() and p.suffix.lower() in IMAGE_SUFFIXES)
        if not files:
            raise ValueError(f"{src}: no images in this folder or below (expected {kinds})")
        return src, files
    if not src.is_file():
        raise FileNotFoundError(f"{src}: no such folder or list file")
    try:
        text = src.read_text(encoding="utf-8")
    except UnicodeDecodeError:
        raise ValueError(f"{src}: not a text list of image paths (one per line)") from None
    out = []
    for n, line in enumerate(text.splitlines(), start=1):
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        p = Path(line)
        p = p if p.is_absolute() else src.parent / p
        if not p.is_file():
            raise ValueError(f"{src}:{n}: {line!r} is not a file")
        out.append(p)
    if not out:
        raise ValueError(f"{src}: lists no image (expected one path per line; # comments)")
    return src.parent, out


def _result_dir(out: Path, base: Path, image: Path) -> Path:
    try:
        rel = image.resolve().relative_to(base.resolve())
    except ValueError:
        rel = Path(image.name)
    return out / rel.with_suffix("")


@dataclass
class BatchSummary:
    """What a batch did (``summary.json``)."""

    items: list[dict[str, Any]] = field(default_factory=list)

    @property
    def counts(self) -> dict[str, int]:
        out = {"done": 0, "skipped": 0, "failed": 0}
        for it in self.items:
            out[it["status"]] += 1
        return out

    def to_json(self) -> dict[str, Any]:
        return {"format": "clothwild.batch/1", "counts": self.counts, "items": self.items}


def reconstruct_batch(
    pipeline: Any, source: str | os.PathLike[str], out: str | os.PathLike[str],
    boxes: Iterable[Any] | None = None, progress: bool = True,
    report: Callable[[str], None] | None = None,
) -> BatchSummary:
    """Reconstruct every image of ``source`` into ``out`` (see the module docstring).

    Args:
        pipeline: A :class:`clothwild.photo.Pipeline`.
        source: A folder or a list file.
        out: The output folder.
        boxes: Optional person boxes applied to every image (default: the main person).
        progress: Show a progress bar.
        report: Called with one line per failure (default: the log).

    Returns:
        :class:`BatchSummary` (also written to ``out/summary.json``).
    """
    base, images = list_images(source)
    out = Path(out)
    summary = BatchSummary()
    boxes = list(boxes or [])
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=len(images), unit="image", desc="reconstruct", dynamic_ncols=True)
    say = report or (lambda line: logger.warning("%s", line))
    for image in images:
        folder = _result_dir(out, base, image)
        t0 = time.perf_counter()
        item: dict[str, Any] = {"image": str(image), "out": str(folder)}
        if (folder / DONE).is_file():
            item["status"] = "skipped"
        else:
            try:
                results = ([pipeline.reconstruct(image)] if not boxes
                           else [pipeline.reconstruct(image, b) for b in boxes])
                files = [r.files() for r in results]
            except Exception as err:  # noqa: BLE001 - one bad photo must not end a batch
                item.update(status="failed", reason=f"{type(err).__name__}: {err}")
                say(f"failed: {image}: {err}")
                if not isinstance(err, ClothwildError | ValueError | OSError):
                    logger.exception("unexpected error on %s", image)
            else:
                from clothwild.io.export import write_outputs

                for k, f in enumerate(files):
                    write_outputs(folder if len(files) == 1 else folder / f"person{k}", f)
                people = [{"gender": r.gender, "garments": sorted(r.garments),
                           "existence": r.existence} for r in results]
                atomic_write_text(folder / DONE, json.dumps({"people": people}) + "\n")
                item.update(status="done", people=len(results))
        item["seconds"] = round(time.perf_counter() - t0, 3)
        summary.items.append(item)
        if bar is not None:
            bar.update(1)
    if bar is not None:
        bar.close()
    atomic_write_text(out / "summary.json", json.dumps(summary.to_json(), indent=2) + "\n")
    return summary
