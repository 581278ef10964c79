"""Torch's intra-op thread count, set for a block and restored after it.

A float32 result of a parallel torch kernel (a matrix product, a reduction) can depend in
its last bits on how many threads computed it. Whatever is computed once and then reused
-- the body model's cached rest shapes and canonical poses, the synthetic data engine's
samples -- is computed with one thread, so that it does not depend on what the caller (or
an earlier caller of a shared model) had set.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager

import torch

__all__ = ["torch_threads"]


@contextmanager
def torch_threads(n: int | None = 1) -> Iterator[None]:
    """Run the block with ``n`` torch intra-op threads, then restore the previous count
    (``None``: the block runs on the caller's count, unchanged)."""
    if n is None:
        yield
        return
    if isinstance(n, bool) or not isinstance(n, int) or n < 1:
        raise ValueError(f"threads: expected a positive integer, got {n!r}")
    saved = torch.get_num_threads()
    if saved == n:
        yield
        return
    torch.set_num_threads(n)
    try:
        yield
    finally:
        torch.set_num_threads(saved)
