"""``clothwild bench batch``: memory of a long batch against a single photo.

Builds a folder of ``n`` photos (synthetic test photos, one in ``bad_every`` replaced by a
broken file: random bytes, a truncated JPEG, an empty file), runs
:func:`clothwild.batch.reconstruct_batch` over it, and reads the process's peak resident
memory (``ru_maxrss``) after the first photo and at the end: a flat batch keeps the ratio
near 1 (target <= 1.5). Every broken file must be reported, and every good photo
reconstructed -- except those in which the person detector, run on the photo alone before
the batch, finds nobody (heavily truncated or occluded synthetic people; they are reported
as "no person found" and counted apart, since they measure the detector, not the batch).
"""

from __future__ import annotations

import shutil
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

__all__ = ["bench_batch"]


def _peak_mb() -> float:
    """This process's peak resident memory so far, MB (``ru_maxrss``: kilobytes on Linux,
    bytes on macOS; POSIX only)."""
    try:
        import resource
    except ImportError:  # Windows: no getrusage
        raise RuntimeError("bench batch reads the peak memory through the POSIX resource "
                           "module, which this platform lacks") from None
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    return peak / (1024.0 * 1024.0) if sys.platform == "darwin" else peak / 1024.0


def _detect(pipe: Any, copy: str, photo: Path) -> Any:
    """``pipe.detect`` on the benchmark's copy of ``photo``; a photo of the data that is
    itself broken is named by its own path (the error named the temporary copy)."""
    from clothwild.errors import ImageError

    try:
        return pipe.detect(copy)
    except ImageError as err:
        raise ImageError(str(err).replace(copy, str(photo))) from None


def bench_batch(data: str | None = None, n: int = 200, bad_every: int = 10,
                pipeline_options: dict[str, Any] | None = None,
                split: str = "test") -> dict[str, Any]:
    """Run the batch benchmark (see the module docstring) on the photos of ``data``'s
    ``split`` (``None``: ``n`` test photos rendered first); returns the JSON fields."""
    from clothwild.batch import reconstruct_batch
    from clothwild.photo import Pipeline

    rng = np.random.default_rng(0)
    with tempfile.TemporaryDirectory(prefix="clothwild-batch-") as tmp:
        src = Path(tmp) / "in"
        src.mkdir()
        if data is None:
            from clothwild.synth.engine import generate

            generate(Path(tmp) / "data", n, seed=0, split="test", workers=1)
            data, split = str(Path(tmp) / "data"), "test"
        from clothwild.data.files import split_photos

        photos = split_photos(data, split)
        bad = 0
        bad_names: set[str] = set()
        source: dict[str, Path] = {}  # each good copy's photo of --data
        for i in range(n):
            dst = src / f"{i:05d}{photos[i % len(photos)].suffix}"
            if bad_every and i % bad_every == bad_every - 1:
                kind = bad % 3
                raw = photos[i % len(photos)].read_bytes()
                dst.write_bytes([rng.bytes(512), raw[: len(raw) // 3], b""][kind])
                bad += 1
                bad_names.add(str(dst))
            else:
                shutil.copyfile(photos[i % len(photos)], dst)
                source[str(dst)] = photos[i % len(photos)]
        pipe = Pipeline(**(pipeline_options or {}))
        try:
            good = sorted(str(p) for p in src.iterdir() if str(p) not in bad_names)
            findable = {p for p in good if _detect(pipe, p, source[p]) is not None}
            first = next(src.glob("00000.*"))
            one = Path(tmp) / "one"
            (one / "in").mkdir(parents=True)
            shutil.copyfile(first, one / "in" / first.name)
            reconstruct_batch(pipe, one / "in", one / "out", progress=False,
                              report=lambda s: None)
            single = _peak_mb()
            t0 = time.perf_counter()
            summary = reconstruct_batch(pipe, src, Path(tmp) / "out", progress=True,
                                        report=lambda s: None)
            seconds = time.perf_counter() - t0
        finally:
            pipe.close()
        peak = _peak_mb()
    c = summary.counts
    failed = {it["image"] for it in summary.items if it["status"] == "failed"}
    done = {it["image"] for it in summary.items if it["status"] == "done"}
    no_person = {it["image"] for it in summary.items
                 if it["status"] == "failed" and it["reason"].startswith("NoPersonError")}
    # a good photo that failed other than for "no person found" alone is a defect: name it
    unexpected = sorted(
        (Path(it["image"]).name, it["reason"]) for it in summary.items
        if it["status"] == "failed" and it["image"] not in bad_names
        and not (it["image"] in no_person and it["image"] not in findable))
    missed = sorted(Path(p).name for p in findable - done - failed)
    return {"images": n, "bad": bad, "done": c["done"], "failed": c["failed"],
            "unexpected_failures": [f"{name}: {reason}" for name, reason in unexpected]
            + [f"{name}: not reported" for name in missed],
            "peak_rss_single_mb": round(single, 1), "peak_rss_batch_mb": round(peak, 1),
            "rss_ratio": round(peak / single, 3), "seconds": round(seconds, 1),
            "all_bad_reported": bad_names <= failed,
            "no_person": len(no_person), "no_person_alone": len(good) - len(findable),
            "all_good_reconstructed": done == findable and no_person == set(good) - findable}
