"""How fast this machine multiplies matrices, so that benchmark runs can be compared.

The same benchmark has measured 0.73 s and 1.38 s on this project's "2-core CPU" in two
sessions: the machines behind that name differ (and share their cores with neighbours)
from one session to the next. Every decode benchmark therefore also prints the float32
throughput of the product that dominates the decoders (rows of 128 features times a
128x128 weight, as the folded trunk's layers), measured just before, on the benchmark's
threads: a ratio of two runs' seconds is only meaningful next to the ratio of their
throughputs.
"""

from __future__ import annotations

import time

import torch

__all__ = ["matmul_gflops"]


def matmul_gflops(threads: int | None = None, rows: int = 65_536, width: int = 128,
                  repeats: int = 5) -> float:
    """Best of ``repeats`` float32 ``(rows, width) @ (width, width)`` products, GFLOP/s.

    Args:
        threads: torch threads during the measurement (restored after); ``None``: as set.
        rows, width: the product's shape.
        repeats: timed products (after one warm-up).

    Raises:
        ValueError: if a size is not positive.
    """
    if min(rows, width, repeats) < 1:
        raise ValueError(f"rows, width and repeats must be positive, got {rows}, {width}, "
                         f"{repeats}")
    before = torch.get_num_threads()
    if threads is not None:
        torch.set_num_threads(int(threads))
    try:
        g = torch.Generator().manual_seed(0)
        a = torch.randn(rows, width, generator=g)
        w = torch.randn(width, width, generator=g)
        out = torch.empty(rows, width)
        torch.mm(a, w, out=out)
        best = float("inf")
        for _ in range(repeats):
            s = time.perf_counter()
            torch.mm(a, w, out=out)
            best = min(best, time.perf_counter() - s)
    finally:
        torch.set_num_threads(before)
    return 2.0 * rows * width * width / best / 1e9
