"""``clothwild bench reconstruct``: seconds per person of the photo pipeline.

Runs :class:`clothwild.photo.Pipeline` (shipped defaults) on synthetic test photos (a
data folder's ``images/test/``, or ``n`` photos rendered into a temporary folder first),
one warm-up photo first, and reports the median seconds per person of every stage
(loading, detection, ClothNet, BodyNet, decoding, marching cubes, smoothing, posing,
export: the photo colours and the output files made in memory) and end to end. BodyNet's fit runs
beside the decoding (each on one core), so those stages overlap and the stages add up to
more than the end-to-end time. Photos where no person is found are counted as failures,
not timed.
"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

__all__ = ["bench_reconstruct"]


def bench_reconstruct(data: str | None = None, n: int = 8, threads: int | None = None,
                      pipeline_options: dict[str, Any] | None = None,
                      report: Any = print, split: str = "test") -> dict[str, Any]:
    """Time the photo pipeline (see the module docstring) on the photos of ``data``'s
    ``split`` (``None``: ``n + 1`` test photos rendered first), on ``threads`` torch threads
    (``None``: the caller's; restored after it); returns the JSON fields."""
    from clothwild.threads import torch_threads

    with torch_threads(threads):
        return _bench_reconstruct(data, n, pipeline_options, report, split)


def _bench_reconstruct(data: str | None, n: int, pipeline_options: dict[str, Any] | None,
                       report: Any, split: str) -> dict[str, Any]:
    import torch

    from clothwild.photo import Pipeline

    with tempfile.TemporaryDirectory(prefix="clothwild-bench-") as tmp:
        from clothwild.data.files import split_photos

        if data is None:
            from clothwild.synth.engine import generate

            generate(Path(tmp), n + 1, seed=0, split="test", workers=1)
            data, split = tmp, "test"
        photos = split_photos(data, split)
        if len(photos) < 2:
            raise FileNotFoundError(f"{Path(data) / 'images' / split}: {len(photos)} photo "
                                    f"(expected a synthetic data folder with a {split!r} "
                                    "split of 2 or more)")
        photos = photos[: n + 1]
        pipe = Pipeline(**(pipeline_options or {}))
        rows, failures = [], 0
        try:
            for i, photo in enumerate(photos):
                t0 = time.perf_counter()
                try:
                    r = pipe.reconstruct(photo)
                except ValueError as err:  # no person found, or a box the fit refuses
                    failures += 1
                    report(f"{photo.name}: not reconstructed ({err})")
                    continue
                t1 = time.perf_counter()
                r.files()
                r.timings["export"] = time.perf_counter() - t1
                r.timings["end_to_end"] = time.perf_counter() - t0
                if i > 0:  # the first photo warms the models up
                    rows.append(r.timings)
                    report(f"{photo.name}: {r.timings['end_to_end']:.2f} s, garments "
                           f"{', '.join(r.garments) or 'none'}")
        finally:
            pipe.close()
    if not rows:
        raise RuntimeError("no photo was reconstructed")
    stages = ("load", "detection", "clothnet", "bodynet", "decoding", "marching_cubes",
              "smoothing", "posing", "export")
    med = {k: float(np.median([r.get(k, 0.0) for r in rows])) for k in stages}
    return {"median_s_per_person": float(np.median([r["end_to_end"] for r in rows])),
            "median_s_without_export": float(np.median(
                [r["end_to_end"] - r["export"] for r in rows])),
            "stages": med, "people": len(rows), "failures": failures,
            "threads": torch.get_num_threads()}
