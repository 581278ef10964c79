"""Benchmarks of ClothNet training: backbone forward and the DensePose-based loss.

Run as ``python -m clothwild.train.bench [--threads N] [--batch B]`` (a ``clothwild
bench`` subcommand can wrap :func:`main`). Prints one JSON document:

* ``backbones``: forward time (eval, no grad, best of ``repeats``) of ResNet-50 and
  EfficientNet-Lite0 on a ``(B, 3, 256, 192)`` batch;
* ``loss``: :func:`~clothwild.train.losses.densepose_loss` (fast path) against
  :func:`~clothwild.train.losses.dense_reference_loss` (the release's computation, and
  the same with the collapsed first layer), forward + backward to the codes, on Anny
  bodies with 196 random DensePose points per sample labelled by body part, all five
  garments. Decoders: clothwild's trained cloth model if its files are there, else
  random decoders of its widths (the output says which).

:func:`run_train_step_bench` (``clothwild bench train-step``: :func:`bench_train_step`
through decoders of SMPLicit's widths, then through the shipped cloth model) and
:func:`bench_train_step` time whole ClothNet training
steps (network forward and backward, loss, Adam) of :class:`clothwild.train.loop.Trainer`
with our loss and with the release's dense computation of ``L_dp`` (every query point
decoded with the full network, every query point against every labelled vertex), on the
same batches in the same run.
"""

from __future__ import annotations

import argparse
import json
import os
import time
from collections.abc import Callable

import numpy as np
import torch

from clothwild.names import BODY_PARTS, GARMENTS

__all__ = ["bench_backbones", "bench_loss", "bench_train_step", "main", "run_train_step_bench"]


def _best_of(fn: Callable[[], object], repeats: int) -> float:
    """Best wall time of ``repeats`` calls, seconds (one untimed warm-up call first)."""
    fn()
    best = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def bench_backbones(batch: int = 8, repeats: int = 3) -> dict[str, float]:
    """Forward seconds of both backbones on ``(batch, 3, 256, 192)`` (current threads)."""
    from clothwild.net.backbones import EfficientNetLite0, ResNet50

    x = torch.rand(batch, 3, 256, 192)
    out = {}
    for name, net in (("resnet50", ResNet50()), ("efficientnet_lite0", EfficientNetLite0())):
        net.eval()
        with torch.no_grad():
            out[name] = _best_of(lambda net=net: net(x), repeats)
    return out


def _labels_by_part(part: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """Plausible cloth labels per vertex from coarse body parts (short sleeves, pants)."""
    name = np.asarray(BODY_PARTS)[part]
    lab = np.zeros(len(part), dtype=np.int64)
    lab[np.isin(name, ["torso", "upper_arm"])] = 1
    lab[np.isin(name, ["upper_leg", "lower_leg"])] = 3
    lab[name == "foot"] = 5
    lab[rng.random(len(part)) < 0.1] = -1
    return lab


def bench_loss(
    batch: int = 4, repeats: int = 2, seed: int = 0, widths: str = "narrow"
) -> dict[str, object]:
    """Fast vs dense DensePose loss (forward + backward) on Anny bodies.

    ``widths``: ``narrow`` (clothwild's model) or ``official`` (SMPLicit's network), for
    the random decoders used when the trained model is absent.
    """
    from clothwild.body.anny import AnnyBody
    from clothwild.cloth.anchors import anny_anchor_indices
    from clothwild.cloth.config import garment_config
    from clothwild.cloth.decoder import ClothDecoder, DecoderWidths
    from clothwild.cloth.train import NARROW_WIDTHS, sample_body_shape
    from clothwild.cloth.trained import TrainedClothAssets
    from clothwild.train.labels import vertex_cloth_labels
    from clothwild.train.losses import (
        canonical_batch,
        dense_reference_loss,
        densepose_loss,
        garment_query_points,
        nearest_labelled_vertex,
    )

    rng = np.random.default_rng(seed)
    model = AnnyBody()
    assets = TrainedClothAssets()
    trained = set(assets.available()) == set(GARMENTS) and widths == "narrow"
    size = NARROW_WIDTHS if widths == "narrow" else DecoderWidths()
    torch.manual_seed(seed)
    decoders = {}
    for g in GARMENTS:
        cfg = garment_config(g)
        dec = assets.decoder(g) if trained else ClothDecoder(
            cfg.n_z_cut, cfg.n_z_style, cfg.num_anchors, size)
        decoders[g] = dec.eval().requires_grad_(False)
    shapes = [sample_body_shape(rng) for _ in range(batch)]
    bodies = {g: canonical_batch(model, shapes, g, assets.anchor_index(g) if trained
                                 else anny_anchor_indices(model, g)) for g in GARMENTS}
    surface = np.nonzero(model.surface_mask)[0]
    vertex = rng.choice(surface, (batch, 196))
    per_vertex = _labels_by_part(model.part_labels, rng)
    cloth = torch.as_tensor(per_vertex[vertex])
    labels = vertex_cloth_labels(torch.as_tensor(vertex), cloth,
                                 torch.ones(batch, 196, dtype=torch.bool), model.num_verts)
    z_cut = {g: torch.zeros(batch, garment_config(g).n_z_cut, requires_grad=True)
             for g in GARMENTS}
    z_style = {g: (0.3 * torch.randn(batch, garment_config(g).n_z_style)).requires_grad_(True)
               for g in GARMENTS}
    leaves = [*z_cut.values(), *z_style.values()]

    def run(fn: Callable[..., dict], **kw) -> dict:
        out = fn(z_cut, z_style, decoders, bodies, labels, **kw)
        torch.autograd.grad(sum(v.sum() for v in out.values()), leaves, allow_unused=True)
        return out

    fast = run(densepose_loss)
    dense = run(dense_reference_loss)
    diff = max(float((fast[g] - dense[g]).detach().abs().max()) for g in GARMENTS)
    near, total = 0, 0
    for g in GARMENTS:
        q = garment_query_points(g, bodies[g], _release_cfg(g))
        d, _ = nearest_labelled_vertex(q.points, bodies[g].verts, labels, _release_cfg(g).min_dist)
        near += int((d < _release_cfg(g).tau).sum())
        total += d.numel()
    return {
        "decoders": "trained clothwild model" if trained else f"random, {widths} widths",
        "batch": batch,
        "fast_s": _best_of(lambda: run(densepose_loss), repeats),
        "dense_release_s": _best_of(lambda: run(dense_reference_loss), 1),
        "dense_collapsed_s": _best_of(lambda: run(dense_reference_loss, collapsed=True), 1),
        "max_abs_diff": diff,
        "near_fraction": near / total,
    }


def run_train_step_bench(data: str | None = None, batch: int = 8, steps: int = 3,
                         threads: int | None = None, split: str | None = None,
                         report: Callable[[str], None] = print, reference_steps: int = 2
                         ) -> dict[str, object]:
    """``clothwild bench train-step``: :func:`bench_train_step` through decoders of
    SMPLicit's widths (the release's loss network), then through the shipped cloth model;
    reports each and returns the first's figures with the second's images per second and
    ratio under ``shipped_model`` (the JSON line's fields)."""
    runs = {}
    for kind in ("official", "shipped"):
        r = bench_train_step(data, batch=batch, steps=steps, reference_steps=reference_steps,
                             threads=threads, decoders=kind, split=split)
        runs[kind] = r
        what = ("decoders of SMPLicit's widths (the release's loss network)"
                if kind == "official" else "clothwild's shipped cloth model")
        report(f"ClothNet training step, batch {r['batch']}, {r['threads']} thread(s), "
               f"{r['backbone']}, {what}:")
        report(f"  ours       {r['ours_step_s']:.2f} s/step  {r['ours_img_s']:.2f} images/s")
        report(f"  reference  {r['reference_step_s']:.2f} s/step  "
               f"{r['reference_img_s']:.2f} images/s  (the release's dense L_dp)")
        report(f"  ratio      {r['ratio']:.1f}x   (L_dp ours {r['dp_fast']:.6f}, "
               f"reference {r['dp_reference']:.6f})")
    result = dict(runs["official"])
    result["shipped_model"] = {k: runs["shipped"][k] for k in
                               ("ours_img_s", "reference_img_s", "ratio")}
    return result


def bench_train_step(data: str | None = None, batch: int = 8, steps: int = 3,
                     reference_steps: int = 2, threads: int | None = None,
                     backbone: str = "efficientnet_lite0",
                     decoders: str = "official", split: str | None = None
                     ) -> dict[str, object]:
    """Training images per second, ours vs the release's dense loss (see the module doc).

    ``decoders``: ``official`` runs both losses through decoders of SMPLicit's
    architecture and widths (random weights: the release's loss network, whose cost does
    not depend on the weights); ``shipped`` through clothwild's own trained (narrower)
    cloth model, the one the shipped ClothNet was trained with.

    Args:
        data: A synthetic data set folder (its ``split``; without one its ``val`` split,
            else ``train``); ``None`` renders ``2 * batch`` samples into a temporary folder
            first.
        batch: Training batch.
        steps: Timed steps of ours (after one warm-up step).
        reference_steps: Timed steps of the reference (after one warm-up step).
        threads: CPU threads (``None``: the caller's; restored after the benchmark).
        backbone: ClothNet backbone.
        decoders: ``official`` or ``shipped`` (above).
        split: The split of ``data`` (see ``data``).

    Returns:
        The figures (the JSON line's fields).

    Raises:
        ValueError: For ``batch``, ``steps`` or ``reference_steps`` below 1, a ``data`` that
            is no folder's path, or other ``decoders`` (before any work).
    """
    from clothwild.threads import torch_threads

    for name, value in (("batch", batch), ("steps", steps),
                        ("reference_steps", reference_steps)):
        if isinstance(value, bool) or not isinstance(value, int) or value < 1:
            raise ValueError(f"{name}: expected a positive integer, got {value!r}")
    if data is not None and (not isinstance(data, str | os.PathLike) or not os.fspath(data)):
        raise ValueError(f"data: expected a synthetic data folder or None, got {data!r}")
    if decoders not in ("official", "shipped"):
        raise ValueError(f"decoders: expected 'official' or 'shipped', got {decoders!r}")
    with torch_threads(threads):
        return _bench_train_step(data, batch, steps, reference_steps, threads, backbone,
                                 decoders, split)


def _bench_train_step(data: str | None, batch: int, steps: int, reference_steps: int,
                      threads: int | None, backbone: str, decoders: str, split: str | None
                      ) -> dict[str, object]:
    import tempfile
    from pathlib import Path

    from clothwild.train.distributed import DistInfo
    from clothwild.train.loop import ClothNetTrainConfig, DataSource, Trainer
    from clothwild.train.losses import clothwild_loss

    with tempfile.TemporaryDirectory(prefix="clothwild-bench-") as tmp:
        if data is None:
            from clothwild.synth.engine import generate

            generate(Path(tmp) / "data", 2 * batch, seed=0, split="val", workers=1)
            root, split = Path(tmp) / "data", "val"
        else:
            root = Path(data)
            if split is None:
                split = "val" if (root / "annotations" / "person_keypoints_val.json").is_file() \
                    else "train"
        n = max(steps, reference_steps) + 1
        config = ClothNetTrainConfig(data=(DataSource("synthetic", str(root), split),),
                                     batch_size=batch, backbone=backbone, threads=threads)
        trainer = Trainer(config, Path(tmp) / "run", info=DistInfo())
        if decoders == "official":
            from clothwild.cloth.config import garment_config
            from clothwild.cloth.decoder import ClothDecoder, DecoderWidths

            torch.manual_seed(0)
            trainer.decoders = {
                g: ClothDecoder(garment_config(g).n_z_cut, garment_config(g).n_z_style,
                                garment_config(g).num_anchors, DecoderWidths())
                .eval().requires_grad_(False) for g in GARMENTS}
        elif decoders != "shipped":
            raise ValueError(f"decoders={decoders!r}; expected 'official' or 'shipped'")
        batches, it = [], iter(trainer._loader(0, 0))
        while len(batches) < n:
            try:
                batches.append(next(it))
            except StopIteration:
                it = iter(trainer._loader(len(batches), 0))

        # the two computations agree on a batch (no step in between)
        b = batches[0]
        with torch.no_grad():
            out = trainer.net(b["image"].contiguous(memory_format=torch.channels_last))
            bodies = trainer._bodies(b)
            fast = clothwild_loss(out, b, trainer.decoders, bodies, trainer.loss_config)
            dense = clothwild_loss(out, b, trainer.decoders, bodies, trainer.loss_config,
                                   dense_reference=True)
        diff = abs(float(fast.dp) - float(dense.dp))

        def timed(k: int, reference: bool) -> float:
            trainer.dense_reference = reference
            trainer.train_step(batches[0])  # warm-up
            t0 = time.perf_counter()
            for i in range(k):
                trainer.train_step(batches[1 + i])
            return (time.perf_counter() - t0) / k

        ours = timed(steps, False)
        ref = timed(reference_steps, True)
    return {"ours_img_s": batch / ours, "reference_img_s": batch / ref, "ratio": ref / ours,
            "ours_step_s": ours, "reference_step_s": ref, "batch": batch,
            "threads": torch.get_num_threads(), "backbone": backbone, "decoders": decoders,
            "dp_fast": float(fast.dp), "dp_reference": float(dense.dp), "dp_abs_diff": diff}


def _release_cfg(garment: str):
    from clothwild.train.losses import RELEASE_GARMENT_LOSS

    return RELEASE_GARMENT_LOSS[garment]  # type: ignore[index]


def main(argv: list[str] | None = None) -> dict[str, object]:
    """Run the benchmarks and print a JSON document (see the module docstring)."""
    parser = argparse.ArgumentParser(prog="python -m clothwild.train.bench")
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--batch", type=int, default=8, help="backbone batch")
    parser.add_argument("--loss-batch", type=int, default=4)
    parser.add_argument("--skip", choices=["backbones", "loss"], default=None)
    parser.add_argument("--widths", choices=["narrow", "official"], default="narrow")
    args = parser.parse_args(argv)
    torch.set_num_threads(args.threads)
    report: dict[str, object] = {"threads": args.threads}
    if args.skip != "backbones":
        report["backbones"] = {"batch": args.batch, **bench_backbones(args.batch)}
    if args.skip != "loss":
        report["loss"] = bench_loss(args.loss_batch, widths=args.widths)
    print(json.dumps(report, indent=2))
    return report


if __name__ == "__main__":
    main()
