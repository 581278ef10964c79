"""Multi-process training helpers: process group set-up and batch norm across processes.

``clothwild train clothnet`` runs under ``torchrun`` (one process per GPU, or several
CPU processes): :func:`init_distributed` reads the ``torchrun`` environment
(``RANK``, ``WORLD_SIZE``, ``LOCAL_RANK``, ``MASTER_ADDR``, ``MASTER_PORT``) and joins the
group (``nccl`` on CUDA, ``gloo`` on CPU).

Batch statistics: with ``DistributedDataParallel`` a plain ``BatchNorm2d`` normalises
each process's slice of the batch on its own, so training differs from one process with
the same global batch. PyTorch's ``SyncBatchNorm`` fixes that only for CUDA modules;
:class:`GlobalBatchNorm2d` does the same on any backend by summing ``(sum x, sum x^2,
count)`` over the processes with the differentiable ``all_reduce`` of
:mod:`torch.distributed.nn` (its backward sums the gradients of those statistics, which
is exactly the single-process gradient). :func:`convert_batchnorm` swaps it in.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from typing import Any

import torch
import torch.distributed as dist
from torch import Tensor, nn

__all__ = ["DistInfo", "GlobalBatchNorm2d", "all_reduce_sum", "convert_batchnorm",
           "init_distributed"]


@dataclass(frozen=True)
class DistInfo:
    """Where this process stands in the group.

    Attributes:
        rank: This process (0 is the one that logs and writes checkpoints).
        world_size: Processes in the group (1: not distributed).
        local_rank: Index on this machine (its GPU).
    """

    rank: int = 0
    world_size: int = 1
    local_rank: int = 0

    @property
    def distributed(self) -> bool:
        """Whether more than one process trains."""
        return self.world_size > 1

    @property
    def main(self) -> bool:
        """Whether this is rank 0."""
        return self.rank == 0


def init_distributed(device: torch.device) -> DistInfo:
    """Join the ``torchrun`` process group if the environment describes one.

    Args:
        device: This process's device (``nccl`` for CUDA, else ``gloo``).

    Returns:
        :class:`DistInfo` (``world_size`` 1 without ``torchrun``).

    Raises:
        ValueError: If ``RANK`` / ``WORLD_SIZE`` are malformed.
    """
    world = int(os.environ.get("WORLD_SIZE", "1"))
    if world <= 1:
        return DistInfo()
    try:
        rank, local = int(os.environ["RANK"]), int(os.environ.get("LOCAL_RANK", "0"))
    except (KeyError, ValueError) as err:
        raise ValueError(f"WORLD_SIZE={world} but RANK is missing or malformed ({err})") from err
    if not dist.is_initialized():
        dist.init_process_group("nccl" if device.type == "cuda" else "gloo")
    return DistInfo(rank, world, local)


def all_reduce_sum(value: Tensor, info: DistInfo) -> Tensor:
    """The sum of ``value`` over the processes (``value`` itself when not distributed)."""
    if not info.distributed:
        return value
    out = value.detach().clone()
    dist.all_reduce(out)
    return out


class _AllReduceSum(torch.autograd.Function):
    """The group's sum of ``x``, differentiable: each process's output is the sum over
    all processes, so its input's gradient is the group's sum of the output gradients.
    (``torch.distributed.nn.functional.all_reduce`` does the same, deprecated, with a warning
    every run.)"""

    @staticmethod
    def forward(ctx: Any, x: Tensor) -> Tensor:
        out = x.clone()
        dist.all_reduce(out)
        return out

    @staticmethod
    def backward(ctx: Any, grad: Tensor) -> Tensor:
        grad = grad.clone()
        dist.all_reduce(grad)
        return grad


class GlobalBatchNorm2d(nn.BatchNorm2d):
    """``BatchNorm2d`` whose training statistics span all processes of the group.

    Same parameters, buffers and state-dict keys as ``nn.BatchNorm2d``; outside training,
    or without an initialised process group, it is exactly ``BatchNorm2d``.
    """

    def forward(self, x: Tensor) -> Tensor:
        """Normalise ``(N, C, H, W)`` with the group's batch statistics in training."""
        if not (self.training and dist.is_available() and dist.is_initialized()
                and dist.get_world_size() > 1):
            return super().forward(x)
        c = x.shape[1]
        xf = x.float()
        count = torch.full((1,), float(x.numel() // c), dtype=torch.float32, device=x.device)
        stats = _AllReduceSum.apply(
            torch.cat([xf.sum((0, 2, 3)), xf.square().sum((0, 2, 3)), count]))
        n = stats[-1]
        mean = stats[:c] / n
        var = (stats[c:2 * c] / n - mean.square()).clamp_min(0.0)
        if self.track_running_stats and self.running_mean is not None:
            with torch.no_grad():
                m = self.momentum if self.momentum is not None else 0.1
                self.num_batches_tracked += 1
                unbiased = var * (n / (n - 1).clamp_min(1.0))
                self.running_mean.mul_(1 - m).add_(m * mean.to(self.running_mean.dtype))
                self.running_var.mul_(1 - m).add_(m * unbiased.to(self.running_var.dtype))
        y = (xf - mean[None, :, None, None]) * torch.rsqrt(var + self.eps)[None, :, None, None]
        if self.affine:
            y = y * self.weight[None, :, None, None] + self.bias[None, :, None, None]
        return y.to(x.dtype)


def convert_batchnorm(module: nn.Module) -> nn.Module:
    """Replace every ``nn.BatchNorm2d`` in ``module`` by :class:`GlobalBatchNorm2d`.

    Parameter and buffer values are copied over; returns ``module``.
    """
    for name, child in module.named_children():
        if type(child) is nn.BatchNorm2d:
            new = GlobalBatchNorm2d(child.num_features, child.eps, child.momentum,
                                    child.affine, child.track_running_stats)
            new.load_state_dict(child.state_dict())
            new.train(child.training)
            setattr(module, name, new)
        else:
            convert_batchnorm(child)
    return module
