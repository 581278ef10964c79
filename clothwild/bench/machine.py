"""How fast this machine multiplies matrices, so that benchmark runs can be compared.

The same benchmark has measured 0.73 s and 1.38 s on this project's "2-core CPU" in two
sessions: the machines behind that name differ (and share their cores with neighbours)
from one session to the next. Every decode benchmark therefore also prints the float32
throughput of the product that dominates the decoders (rows of 128 features times a
128x128 weight, as the folded trunk's layers), measured just before, on the benchmark's
threads: a ratio of two runs' seconds is only meaningful next to the ratio of their
throughputs. The figure is BLAS's (``torch.mm``, what the probe has always measured) on
65,536 rows, whose 32 MiB operands do not fit the caches: it reads memory bandwidth as much
as arithmetic (on the project's Zen 5 CPU BLAS and oneDNN both read about 90 GFLOP/s there).
:func:`onednn_matmul_gflops` measures the decoder's own product: 4096 rows (the folded
decoder's chunk on two threads, in cache) through oneDNN's linear primitive, its kernel on
x86-64 (:func:`clothwild.cloth.decoder.resolve_kernel`): 256-341 GFLOP/s there, where BLAS
reads 87-141 on the same rows.
"""

from __future__ import annotations

import time
from collections.abc import Callable

import torch

__all__ = ["matmul_gflops", "onednn_matmul_gflops"]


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
    _check_sizes(rows, width, repeats)
    out = torch.empty(rows, width)
    return _probe(lambda a, w: torch.mm(a, w, out=out), threads, rows, width, repeats)


def onednn_matmul_gflops(threads: int | None = None, rows: int = 4096, width: int = 128,
                         repeats: int = 20) -> float | None:
    """A ``(rows, width) @ (width, width)`` product through oneDNN's linear primitive
    (``mkldnn::_linear_pointwise``, no fused operation), best of ``repeats``, GFLOP/s;
    ``None`` where this torch has none
    (:func:`clothwild.cloth.decoder.onednn_linear_supported`)."""
    from clothwild.cloth.decoder import onednn_linear_supported

    _check_sizes(rows, width, repeats)
    if not onednn_linear_supported():
        return None

    def product(a: torch.Tensor, w: torch.Tensor) -> torch.Tensor:
        return torch.ops.mkldnn._linear_pointwise(a, w, None, "none", [], "")

    return _probe(product, threads, rows, width, repeats)


def _check_sizes(rows: int, width: int, repeats: int) -> None:
    if min(rows, width, repeats) < 1:
        raise ValueError(f"rows, width and repeats must be positive, got {rows}, {width}, "
                         f"{repeats}")


def _probe(product: Callable[[torch.Tensor, torch.Tensor], object], threads: int | None,
           rows: int, width: int, repeats: int) -> float:
    before = torch.get_num_threads()
    if threads is not None:
        torch.set_num_threads(int(threads))
    try:
        g = torch.Generator().manual_seed(0)
        a = torch.randn(rows, width, generator=g)
        w = torch.randn(width, width, generator=g)
        with torch.inference_mode():
            product(a, w)
            best = float("inf")
            for _ in range(repeats):
                s = time.perf_counter()
                product(a, w)
                best = min(best, time.perf_counter() - s)
    finally:
        torch.set_num_threads(before)
    return 2.0 * rows * width * width / best / 1e9
