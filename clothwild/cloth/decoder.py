"""The SMPLicit cloth decoder (REFERENCE.md §3) and its folded, fast evaluation path.

The network maps a query point ``p``, encoded as offsets ``p - v_k`` to ``K`` fixed body
vertices, plus a garment's latent codes ``z_cut`` and ``z_style`` to an unsigned distance
to the cloth surface (paper Sec. 3, "cloth generative model"; SMPLicit, CVPR 2021).
Every layer is weight-normalised (``weight_g``, ``weight_v``, ``bias``; norm over dim 0),
with ReLU between layers and no output activation::

    style = relu(fc1_cloth(relu(fc0_cloth(z_style))))            # (B, 128)
    point = relu(fc1_query(relu(fc0_query(offsets))))            # (B, N, 256)
    x = [style, point, z_cut]                                    # (B, N, 128+256+n_cut)
    d = fc4(relu(fc3(relu(fc2(relu(fc1(relu(fc0(x)))))))))       # (B, N)

For reconstruction one garment is decoded on many points around one body, so everything
but the point is constant. :func:`fold_decoder` exploits it exactly (DESIGN.md,
"Performance"): ``fc0_query`` acts on ``p - v_k`` and collapses to a 3->128 affine map,
and the style branch and the ``z_cut`` columns of ``fc0`` fold into ``fc0``'s bias.
"""

from __future__ import annotations

import functools
import logging
import platform
import threading
from collections.abc import Mapping
from dataclasses import dataclass

import torch
import torch.nn.functional as F
from torch import Tensor, nn

from clothwild.errors import AssetError

__all__ = [
    "ClothDecoder",
    "DecoderWidths",
    "FoldedDecoder",
    "WeightNormConv1d",
    "WeightNormLinear",
    "bf16_matmul_supported",
    "encode_offsets",
    "flush_denormals",
    "fold_decoder",
    "infer_decoder_sizes",
    "onednn_linear_supported",
    "release_network",
    "resolve_kernel",
]

logger = logging.getLogger(__name__)

#: Layer attribute names in forward order (also the checkpoint's key prefixes).
LAYER_NAMES: tuple[str, ...] = (
    "fc0_cloth",
    "fc1_cloth",
    "fc0_query",
    "fc1_query",
    "fc0",
    "fc1",
    "fc2",
    "fc3",
    "fc4",
)

#: Rows per matmul in :class:`FoldedDecoder`, chosen by measurement on the 2-core CPU
#: (4 MiB L2 per core); 16384 rows and more run ~20% slower (the 312-wide activations no
#: longer fit in L2).
_DEFAULT_CHUNK = 4096
#: Rows per matmul through oneDNN, per torch thread (the threads split the rows): a
#: layer's input and output activations of 1024 rows, 128 wide, are 1 MiB together, one
#: core's L2 on the project's Zen 5 CPU. Measured in one process, the settings taking
#: turns: the four bench garments (two workers) 0.58 s best, 0.655 median at 1024 rows,
#: 0.62 / 0.71 at 2048, and a fixed 4096 slower again (0.88-0.92 against 0.73-0.83 s at
#: 2048 in an earlier state); the official SMPLicit widths (312 wide): the four garments
#: 2.06 s best, 2.21 median against 2.35 / 2.42 at 2048 (the bare layer loop 123 against
#: 190 ms on two threads).
_ONEDNN_ROWS_PER_THREAD = 1024


@dataclass(frozen=True)
class DecoderWidths:
    """Hidden widths of :class:`ClothDecoder` (defaults: the official SMPLicit network).

    Attributes:
        cloth: Width of the style branch (``fc0_cloth`` and ``fc1_cloth`` outputs).
        query: Output widths of ``fc0_query`` and ``fc1_query``.
        trunk: Output widths of ``fc0`` .. ``fc3`` (``fc4`` outputs 1).
    """

    cloth: int = 128
    query: tuple[int, int] = (128, 256)
    trunk: tuple[int, int, int, int] = (312, 312, 256, 128)

    def __post_init__(self) -> None:
        """Check that there are 2 query and 4 trunk widths, all positive.

        Raises:
            ValueError: On a wrong count or a non-positive width.
        """
        if len(self.query) != 2 or len(self.trunk) != 4:
            raise ValueError(
                f"DecoderWidths needs 2 query widths and 4 trunk widths, got "
                f"query={self.query}, trunk={self.trunk}"
            )
        widths = (self.cloth, *self.query, *self.trunk)
        if any(int(w) != w or w <= 0 for w in widths):
            raise ValueError(f"DecoderWidths must be positive integers, got {widths}")


class _WeightNormAffine(nn.Module):
    """Weight-normalised affine map ``y = x W^T + b`` with ``W = g * v / ||v||``.

    The norm runs over every dim of ``v`` except dim 0 (one norm per output unit), like
    ``torch.nn.utils.weight_norm(..., dim=0)``. Subclasses fix the stored shapes.
    """

    #: Trailing singleton dims of ``weight_v`` (0 for Linear, 1 for Conv1d with kernel 1).
    _kernel_dims: int = 0

    def __init__(self, in_features: int, out_features: int) -> None:
        """Create the parameters with the default PyTorch initialisation.

        Args:
            in_features: Input width.
            out_features: Output width.
        """
        super().__init__()
        self.in_features = int(in_features)
        self.out_features = int(out_features)
        kernel = (1,) * self._kernel_dims
        v = torch.empty(self.out_features, self.in_features)
        bias = torch.empty(self.out_features)
        if self.in_features > 0:
            nn.init.kaiming_uniform_(v, a=5**0.5)
            bound = 1.0 / self.in_features**0.5
            nn.init.uniform_(bias, -bound, bound)
        else:
            nn.init.zeros_(bias)
        g = torch.linalg.vector_norm(v, dim=1, keepdim=True)
        self.weight_g = nn.Parameter(g.reshape(self.out_features, 1, *kernel))
        self.weight_v = nn.Parameter(v.reshape(self.out_features, self.in_features, *kernel))
        self.bias = nn.Parameter(bias)

    def effective_weight(self, dtype: torch.dtype | None = None) -> Tensor:
        """Return the weight-normalised weight as a plain matrix.

        Args:
            dtype: Compute in this dtype (e.g. ``torch.float64`` for folding); default
                the parameters' dtype.

        Returns:
            ``(out, in)`` tensor ``g * v / ||v||``.
        """
        v = self.weight_v.reshape(self.out_features, self.in_features)
        g = self.weight_g.reshape(self.out_features, 1)
        if dtype is not None:
            v, g = v.to(dtype), g.to(dtype)
        return v * (g / torch.linalg.vector_norm(v, dim=1, keepdim=True))

    def forward(self, x: Tensor) -> Tensor:
        """Apply the layer on the last dim.

        Args:
            x: ``(..., in)`` input.

        Returns:
            ``(..., out)`` output.
        """
        return F.linear(x, self.effective_weight(), self.bias)

    def extra_repr(self) -> str:
        """Return ``in, out`` for ``repr``."""
        return f"{self.in_features}, {self.out_features}"


class WeightNormLinear(_WeightNormAffine):
    """Weight-normalised ``nn.Linear``: ``weight_g`` ``(out, 1)``, ``weight_v`` ``(out, in)``."""

    _kernel_dims = 0


class WeightNormConv1d(_WeightNormAffine):
    """Weight-normalised ``nn.Conv1d`` with kernel size 1, applied channel-last.

    Parameters match the checkpoint: ``weight_g`` ``(out, 1, 1)``, ``weight_v``
    ``(out, in, 1)``. A kernel-1 convolution over ``(B, in, N)`` is the same map as a
    linear layer over ``(B, N, in)``, which is how :meth:`forward` applies it.
    """

    _kernel_dims = 1


class ClothDecoder(nn.Module):
    """The SMPLicit network (REFERENCE.md §3): offsets + latents -> unsigned distance.

    Attributes ``fc0_cloth, fc1_cloth`` (style branch, Linear), ``fc0_query, fc1_query``
    (point branch, Conv1d k=1) and ``fc0`` .. ``fc4`` (trunk, Conv1d k=1); the
    ``state_dict`` has the checkpoint's 27 keys, e.g. ``fc0_query.weight_g``.
    """

    def __init__(
        self,
        n_z_cut: int,
        n_z_style: int,
        num_anchors: int,
        widths: DecoderWidths = DecoderWidths(),
    ) -> None:
        """Build the network.

        Args:
            n_z_cut: Size of ``z_cut`` (6; 0 for shoes).
            n_z_style: Size of ``z_style`` (12; 4 for shoes).
            num_anchors: Number ``K`` of body vertices the query is encoded against
                (500; 100 for shoes); the query input is ``3K`` wide.
            widths: Hidden widths (default: official).

        Raises:
            ValueError: If a size is negative or ``n_z_style``/``num_anchors`` is zero.
        """
        super().__init__()
        if n_z_cut < 0 or n_z_style <= 0 or num_anchors <= 0:
            raise ValueError(
                f"need n_z_cut >= 0, n_z_style > 0, num_anchors > 0; got {n_z_cut}, "
                f"{n_z_style}, {num_anchors}"
            )
        self.n_z_cut = int(n_z_cut)
        self.n_z_style = int(n_z_style)
        self.num_anchors = int(num_anchors)
        self.widths = widths
        q0, q1 = widths.query
        t0, t1, t2, t3 = widths.trunk
        self.fc0_cloth = WeightNormLinear(self.n_z_style, widths.cloth)
        self.fc1_cloth = WeightNormLinear(widths.cloth, widths.cloth)
        self.fc0_query = WeightNormConv1d(3 * self.num_anchors, q0)
        self.fc1_query = WeightNormConv1d(q0, q1)
        self.fc0 = WeightNormConv1d(widths.cloth + q1 + self.n_z_cut, t0)
        self.fc1 = WeightNormConv1d(t0, t1)
        self.fc2 = WeightNormConv1d(t1, t2)
        self.fc3 = WeightNormConv1d(t2, t3)
        self.fc4 = WeightNormConv1d(t3, 1)

    @classmethod
    def from_state_dict(
        cls, state_dict: Mapping[str, Tensor], *, source: str = "state_dict"
    ) -> ClothDecoder:
        """Build a decoder sized after a state dict and load it (checked, denormals flushed).

        Args:
            state_dict: The 27 tensors (see :func:`infer_decoder_sizes`).
            source: Name (e.g. file path) quoted in error messages.

        Returns:
            The loaded decoder.

        Raises:
            AssetError: If the keys or shapes are not those of a :class:`ClothDecoder`.
        """
        n_cut, n_style, k, widths = infer_decoder_sizes(state_dict, source=source)
        decoder = cls(n_cut, n_style, k, widths)
        decoder.load_state_dict_checked(state_dict, source=source)
        return decoder

    def forward(self, z_cut: Tensor, z_style: Tensor, offsets: Tensor) -> Tensor:
        """Evaluate unsigned distances.

        Args:
            z_cut: ``(B, n_z_cut)`` cut latent (``(B, 0)`` for shoes).
            z_style: ``(B, n_z_style)`` style latent.
            offsets: ``(B, N, 3K)`` query offsets ``p - v_k``, vertex-major
                ``[v0x, v0y, v0z, v1x, ...]`` (see :func:`encode_offsets`).

        Returns:
            ``(B, N)`` unsigned distances (metres for the official checkpoints).

        Raises:
            ValueError: If the input shapes do not match the network.
        """
        b, n, q = offsets.shape
        if q != 3 * self.num_anchors:
            raise ValueError(f"offsets are {q} wide, expected 3K = {3 * self.num_anchors}")
        if tuple(z_style.shape) != (b, self.n_z_style):
            raise ValueError(
                f"z_style has shape {tuple(z_style.shape)}, expected {(b, self.n_z_style)}"
            )
        if tuple(z_cut.shape) != (b, self.n_z_cut):
            raise ValueError(f"z_cut has shape {tuple(z_cut.shape)}, expected {(b, self.n_z_cut)}")
        style = F.relu(self.fc1_cloth(F.relu(self.fc0_cloth(z_style))))
        point = F.relu(self.fc1_query(F.relu(self.fc0_query(offsets))))
        x = torch.cat(
            [
                style[:, None, :].expand(b, n, style.shape[-1]),
                point,
                z_cut[:, None, :].to(point.dtype).expand(b, n, self.n_z_cut),
            ],
            dim=-1,
        )
        for layer in (self.fc0, self.fc1, self.fc2, self.fc3):
            x = F.relu(layer(x))
        return self.fc4(x)[..., 0]

    def load_state_dict_checked(
        self, state_dict: Mapping[str, Tensor], *, source: str = "state_dict"
    ) -> int:
        """Check keys and shapes, flush denormals, then load strictly.

        Keys saved through ``DataParallel`` (``module.`` prefix) or with the
        parametrisation-based weight norm (``parametrizations.weight.original0/1``) are
        renamed to the plain names first.

        Args:
            state_dict: Mapping from the 27 parameter names to tensors.
            source: Name (e.g. file path) quoted in error messages.

        Returns:
            The number of denormal floats flushed to zero.

        Raises:
            AssetError: On missing or unexpected keys (all listed), a non-tensor or
                non-floating value, a shape mismatch (key, expected and found shape), or
                non-finite values.
        """
        found = _normalise_keys(state_dict, source)
        expected = self.state_dict()
        missing = sorted(set(expected) - set(found))
        unexpected = sorted(set(found) - set(expected))
        if missing or unexpected:
            raise AssetError(
                f"{source}: not a {self._describe()} state dict; missing keys: "
                f"{missing or 'none'}; unexpected keys: {unexpected or 'none'}"
            )
        for key, ref in expected.items():
            value = found[key]
            if not isinstance(value, Tensor) or not value.is_floating_point():
                raise AssetError(
                    f"{source}: key {key!r} holds {type(value).__name__}"
                    f"{'' if not isinstance(value, Tensor) else ' of ' + str(value.dtype)}, "
                    "expected a floating-point tensor"
                )
            if tuple(value.shape) != tuple(ref.shape):
                raise AssetError(
                    f"{source}: key {key!r} has shape {tuple(value.shape)}, expected "
                    f"{tuple(ref.shape)} for a {self._describe()}"
                )
            if not bool(torch.isfinite(value).all()):
                raise AssetError(f"{source}: key {key!r} holds NaN or infinite values")
        clean, flushed = flush_denormals(
            {k: found[k].detach().to(device=v.device, dtype=v.dtype) for k, v in expected.items()}
        )
        self.load_state_dict(clean, strict=True)
        if flushed:
            logger.info("%s: flushed %d denormal floats to zero", source, flushed)
        return flushed

    def _describe(self) -> str:
        """Return a short description of the architecture for messages."""
        return (
            f"ClothDecoder(n_z_cut={self.n_z_cut}, n_z_style={self.n_z_style}, "
            f"K={self.num_anchors}, widths={self.widths})"
        )


def has_module_prefix(state_dict: object, source: str) -> bool:
    """Check that a loaded object is a state dict and say whether to strip ``module.``.

    Every key starts with ``module.`` when the file came from a ``DataParallel`` model
    (the releases' checkpoints); then the prefix is stripped, otherwise names are kept.

    Raises:
        AssetError: If ``state_dict`` is not a mapping with string keys (names ``source``).
    """
    if not isinstance(state_dict, Mapping):
        raise AssetError(
            f"{source}: holds a {type(state_dict).__name__}, expected a state dict (mapping)"
        )
    if not all(isinstance(k, str) for k in state_dict):
        raise AssetError(f"{source}: state dict keys must be strings")
    keys = list(state_dict)
    return bool(keys) and all(k.startswith("module.") for k in keys)


def _normalise_keys(state_dict: Mapping[str, Tensor], source: str) -> dict[str, Tensor]:
    """Rename ``module.`` prefixes and parametrised weight-norm keys to the plain names.

    Args:
        state_dict: Loaded mapping.
        source: Name quoted in error messages.

    Returns:
        A new dict with plain keys.

    Raises:
        AssetError: If ``state_dict`` is not a mapping with string keys.
    """
    strip = has_module_prefix(state_dict, source)
    out: dict[str, Tensor] = {}
    for key, value in state_dict.items():
        name = key[len("module.") :] if strip else key
        name = name.replace(".parametrizations.weight.original0", ".weight_g")
        name = name.replace(".parametrizations.weight.original1", ".weight_v")
        out[name] = value
    return out


def flush_denormals(tensors: Mapping[str, Tensor]) -> tuple[dict[str, Tensor], int]:
    """Replace subnormal floats by zero (they make fp32 matmuls ~5x slower on CPUs).

    Args:
        tensors: Name -> tensor (any shape); non-floating tensors pass through.

    Returns:
        ``(new_dict, count)``: copies with subnormals set to ``0`` (sign kept) and the number
        of values flushed.
    """
    out: dict[str, Tensor] = {}
    count = 0
    for name, t in tensors.items():
        if isinstance(t, Tensor) and t.is_floating_point():
            tiny = torch.finfo(t.dtype).tiny
            mask = (t != 0) & (t.abs() < tiny)
            n = int(mask.sum())
            if n:
                t = torch.where(mask, torch.zeros_like(t), t)
                count += n
        out[name] = t
    return out, count


def _flush_tensor(t: Tensor) -> Tensor:
    """Return ``t`` with subnormals set to zero (``(...)`` any shape)."""
    return flush_denormals({"t": t})[0]["t"]


def infer_decoder_sizes(
    state_dict: Mapping[str, Tensor], *, source: str = "state_dict"
) -> tuple[int, int, int, DecoderWidths]:
    """Read ``(n_z_cut, n_z_style, K, widths)`` off a decoder state dict's shapes.

    Args:
        state_dict: Mapping with at least the ``weight_v`` keys of the 9 layers.
        source: Name quoted in error messages.

    Returns:
        ``(n_z_cut, n_z_style, num_anchors, widths)``.

    Raises:
        AssetError: If a ``weight_v`` key is missing or the shapes are inconsistent.
    """
    sd = _normalise_keys(state_dict, source)
    shapes: dict[str, tuple[int, ...]] = {}
    for name in LAYER_NAMES:
        key = f"{name}.weight_v"
        value = sd.get(key)
        if not isinstance(value, Tensor):
            raise AssetError(f"{source}: missing tensor {key!r}; not a ClothDecoder state dict")
        ndim = 2 if name.endswith("_cloth") else 3
        if value.ndim != ndim or (ndim == 3 and value.shape[2] != 1):
            raise AssetError(
                f"{source}: key {key!r} has shape {tuple(value.shape)}, expected a "
                f"{'(out, in)' if ndim == 2 else '(out, in, 1)'} weight"
            )
        shapes[name] = tuple(value.shape[:2])
    cloth, n_style = shapes["fc0_cloth"]
    q0, q3k = shapes["fc0_query"]
    q1 = shapes["fc1_query"][0]
    trunk = tuple(shapes[f"fc{i}"][0] for i in range(4))
    n_cut = shapes["fc0"][1] - cloth - q1
    if q3k % 3 or n_cut < 0:
        raise AssetError(
            f"{source}: inconsistent layer shapes {shapes}; expected fc0_query input 3K and "
            "fc0 input cloth + query + n_z_cut"
        )
    try:
        widths = DecoderWidths(cloth=cloth, query=(q0, q1), trunk=trunk)  # type: ignore[arg-type]
    except ValueError as exc:
        raise AssetError(f"{source}: {exc}") from exc
    return n_cut, n_style, q3k // 3, widths


def encode_offsets(points: Tensor, anchors: Tensor) -> Tensor:
    """Encode query points as offsets to the anchor vertices (the decoder's query input).

    Args:
        points: ``(B, N, 3)`` query points.
        anchors: ``(B, K, 3)`` anchor body vertices.

    Returns:
        ``(B, N, 3K)`` offsets ``p - v_k``, vertex-major ``[v0x, v0y, v0z, v1x, ...]``.

    Raises:
        ValueError: If the shapes do not match.
    """
    if points.ndim != 3 or points.shape[-1] != 3:
        raise ValueError(f"points must be (B, N, 3), got {tuple(points.shape)}")
    if anchors.ndim != 3 or anchors.shape[-1] != 3 or anchors.shape[0] != points.shape[0]:
        raise ValueError(
            f"anchors must be (B, K, 3) with B={points.shape[0]}, got {tuple(anchors.shape)}"
        )
    b, n, _ = points.shape
    k = anchors.shape[1]
    return (points[:, :, None, :] - anchors[:, None, :, :]).reshape(b, n, 3 * k)


def _release_weight(layer: _WeightNormAffine) -> Tensor:
    """The layer's weight in the checkpoint's shape, recomputed per call as
    ``torch.nn.utils.weight_norm``'s hook does (:meth:`~_WeightNormAffine.effective_weight`)."""
    return layer.effective_weight().reshape(layer.weight_v.shape)


def release_network(decoder: ClothDecoder, z_cut: Tensor, z_style: Tensor,
                    offsets: Tensor) -> Tensor:
    """:class:`ClothDecoder`'s function computed as SMPLicit's
    ``Network.forward`` computes it: the query and trunk layers as kernel-1 ``Conv1d`` over
    channels-first ``(B, C, N)`` tensors, the style vector and ``z_cut`` repeated over the
    points and concatenated along the channels, every weight norm recomputed per call.

    The same values as ``decoder(z_cut, z_style, offsets)`` up to float32 rounding (the
    decoder applies those layers channels-last as linear maps). On the project's 2-core AMD
    EPYC with torch 2.13 a 10,000-point chunk takes 189 ms this way against 72 ms
    channels-last at clothwild's trained widths, 282 against 154 ms at the official widths:
    that is the release's cost on this CPU, so the benchmarks' references pay it
    (:mod:`clothwild.recon.reference`, :func:`clothwild.train.losses.dense_reference_loss`).

    Args:
        decoder: the network's parameters.
        z_cut: ``(B, n_z_cut)``; z_style: ``(B, n_z_style)``.
        offsets: ``(B, N, 3K)`` (:func:`encode_offsets`).

    Returns:
        ``(B, N)`` distances.
    """
    b, n, _ = offsets.shape
    x_cloth = torch.relu(F.linear(z_style, _release_weight(decoder.fc0_cloth),
                                  decoder.fc0_cloth.bias))
    x_cloth = torch.relu(F.linear(x_cloth, _release_weight(decoder.fc1_cloth),
                                  decoder.fc1_cloth.bias))
    x = offsets.permute(0, 2, 1)
    for layer in (decoder.fc0_query, decoder.fc1_query):
        x = torch.relu(F.conv1d(x, _release_weight(layer), layer.bias))
    x = torch.cat((x_cloth.unsqueeze(-1).repeat(1, 1, n), x,
                   z_cut.to(x.dtype).unsqueeze(-1).repeat(1, 1, n)), 1)
    for layer in (decoder.fc0, decoder.fc1, decoder.fc2, decoder.fc3):
        x = torch.relu(F.conv1d(x, _release_weight(layer), layer.bias))
    return F.conv1d(x, _release_weight(decoder.fc4), decoder.fc4.bias)[:, 0]


#: Calls are padded to a multiple of this many rows (see :meth:`FoldedDecoder.forward`).
_ROW_BLOCK = 64
#: Rows a :class:`FoldedDecoder` call is padded to a multiple of: a point's value is the same
#: in any batch, and a batch split at multiples of it gives the values of the whole batch.
ROW_BLOCK = _ROW_BLOCK


def _layer_loop(pts: Tensor, weights: list[Tensor], biases: list[Tensor], w_out: Tensor,
                b_out: Tensor, chunk: int, out: Tensor, first: Tensor, flat: Tensor) -> Tensor:
    """:meth:`FoldedDecoder.forward`'s work: the layers on ``chunk`` rows of ``pts`` at a time.

    ``weights[0]`` ``(3, q)`` and ``biases[0]`` run in float32 into ``first`` ``(chunk, q)``;
    the others, each ``(in, out)``, alternate between the two rows of ``flat`` ``(2, chunk *
    width)`` (in its dtype); ``w_out`` ``(in,)`` and ``b_out`` ``(1,)`` write ``out`` ``(N,)``.
    One ``addmm`` per layer (the bias in the product: 4-5% faster than ``mm`` then ``add_``
    on the 2-core CPU, the same values there), ReLU in place. Written for TorchScript
    (:func:`_compiled_layer_loop`) and run as plain Python where that is unavailable: the
    same operations, the same values.
    """
    n = pts.shape[0]
    for start in range(0, n, chunk):
        x = pts[start:start + chunk]
        m = x.shape[0]
        y0 = first[:m]
        torch.addmm(biases[0], x, weights[0], out=y0)
        x = y0.relu_().to(flat.dtype)
        for i in range(1, len(weights)):
            w = weights[i]
            y = flat[i % 2, : m * w.shape[1]].view(m, w.shape[1])
            torch.addmm(biases[i], x, w, out=y)
            x = y.relu_()
        torch.addmv(b_out, x, w_out, out=out[start:start + m])
    return out


def _onednn_layer_loop(pts: Tensor, weights: list[Tensor], biases: list[Tensor],
                       w_out: Tensor, b_out: Tensor, chunk: int, out: Tensor) -> Tensor:
    """:func:`_layer_loop`'s work through oneDNN's fused linear + ReLU primitive.

    ``weights[i]`` are ``(out, in)`` here (oneDNN's layout); ``weights[0]`` and ``biases[0]``
    run in float32, the others in their dtype; ``w_out`` ``(in,)`` and ``b_out`` ``(1,)``
    write ``out`` ``(N,)``. Each hidden layer is one ``mkldnn::_linear_pointwise`` call with
    the ReLU fused (the op PyTorch's compiler emits for ``relu(linear(x))`` on the CPU).
    Why: on the 2-core AMD EPYC of this project (Zen 5) oneDNN's kernels run these
    products (a few thousand rows, 64-128 wide) two to three times as fast as MKL's
    ``sgemm`` behind ``torch.addmm``, to the same float32 values bit for bit in the
    measurement (:class:`FoldedDecoder`'s ``kernel``).
    Written for TorchScript, like :func:`_layer_loop`.
    """
    n = pts.shape[0]
    for start in range(0, n, chunk):
        x = torch.ops.mkldnn._linear_pointwise(pts[start:start + chunk], weights[0], biases[0],
                                               "relu", [], "")
        x = x.to(weights[1].dtype)
        for i in range(1, len(weights)):
            x = torch.ops.mkldnn._linear_pointwise(x, weights[i], biases[i], "relu", [], "")
        torch.addmv(b_out, x, w_out, out=out[start:start + x.shape[0]])
    return out


_COMPILE_LOCK = threading.Lock()  # the garment workers' first calls come at the same time


def _compiled_layer_loop(kernel: str = "blas"):  # noqa: ANN202 (TorchScript or Python)
    """:func:`_layer_loop` (``kernel="blas"``) or :func:`_onednn_layer_loop` (``"onednn"``)
    compiled by TorchScript, once per process (under a lock).

    Why: a TorchScript call runs without Python's global interpreter lock, the eager loop
    takes it back between every two layers. The pipeline decodes one garment per core in
    threads (``ReconConfig.workers``), and scikit-image's marching cubes holds the lock for
    the whole of its call (25 ms on the pants): an eager decoder on the other core then
    finished one product per marching-cubes call, measured 7x slower while one ran beside
    it, a TorchScript one at its own speed. Falls back to the Python loop (the same values)
    where TorchScript cannot compile it; ``torch.jit.script``'s deprecation warning (torch
    2.13 still runs it, and the project pins torch) is silenced here. Compiling takes 9 ms
    once per process; the calls run it unoptimised (``torch.jit.optimized_execution(False)``,
    a per-thread setting), as fast as the profiling executor's plan and without its 45 ms
    of profiling on the first calls.
    """
    with _COMPILE_LOCK:
        return _compile_layer_loop(kernel)


@functools.cache
def _compile_layer_loop(kernel: str):  # noqa: ANN202
    import warnings

    loop = {"blas": _layer_loop, "onednn": _onednn_layer_loop}[kernel]
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", DeprecationWarning)
            return torch.jit.script(loop)
    except Exception as err:  # noqa: BLE001 (any compiler failure: run the Python loop)
        logger.warning("TorchScript could not compile the decoder loop (%s); decoding with "
                       "the Python loop", err)
        return loop


_X86 = ("x86_64", "amd64", "i386", "i686", "x86")

#: :class:`FoldedDecoder`'s matrix kernels: ``auto`` (:func:`resolve_kernel`: oneDNN on
#: x86-64 where :func:`onednn_linear_supported`, else BLAS), ``onednn`` or ``blas``.
KERNELS: tuple[str, ...] = ("auto", "onednn", "blas")


def resolve_kernel(kernel: str) -> str:
    """``onednn`` or ``blas`` for a :data:`KERNELS` name (``auto``: oneDNN on x86-64 CPUs
    where :func:`onednn_linear_supported`, where it was measured faster; BLAS elsewhere,
    e.g. on ARM, where it was not measured).

    Raises:
        ValueError: An unknown name, or ``onednn`` where this torch has no oneDNN linear.
    """
    if kernel not in KERNELS:
        raise ValueError(f"kernel must be one of {', '.join(KERNELS)}, got {kernel!r}")
    if kernel == "auto":
        x86 = platform.machine().lower() in _X86
        return "onednn" if x86 and onednn_linear_supported() else "blas"
    if kernel == "onednn" and not onednn_linear_supported():
        raise ValueError("kernel 'onednn': this torch build has no oneDNN linear primitive; "
                         "use 'blas' or 'auto'")
    return kernel


@functools.cache
def onednn_linear_supported() -> bool:
    """Whether this torch runs oneDNN's fused linear + ReLU on the CPU, and right.

    A build without oneDNN (or one whose private ``mkldnn::_linear_pointwise`` op has
    changed) answers False, and the folded decoder multiplies through ``torch.addmm``
    (BLAS). Checked once per process on a small product against ``addmm``.
    """
    try:
        if not torch.backends.mkldnn.is_available():
            return False
        gen = torch.Generator().manual_seed(0)
        x = torch.randn(64, 8, generator=gen)
        w = torch.randn(16, 8, generator=gen)
        b = torch.randn(16, generator=gen)
        with torch.inference_mode():
            got = torch.ops.mkldnn._linear_pointwise(x, w, b, "relu", [], "")
        want = torch.relu(torch.addmm(b, x, w.t()))
        return bool(got.shape == want.shape and torch.allclose(got, want, rtol=1e-5,
                                                               atol=1e-5))
    except (AttributeError, RuntimeError):
        return False


class FoldedDecoder(nn.Module):
    """One garment's decoder folded for one body: canonical points -> distances.

    Exactly the network of :class:`ClothDecoder` for fixed ``z_cut``, ``z_style`` and
    anchors (up to float32 rounding), built by :func:`fold_decoder`:

    * ``fc0_query`` on ``p - v_k`` becomes the 3->128 affine map
      ``(sum_k W_k) p + (b - sum_k W_k v_k)``;
    * the style branch and the ``z_cut`` columns of ``fc0`` are folded into its bias, so
      ``fc0`` only sees the 256-wide point feature;
    * weight norms are precomputed; weights are stored transposed and contiguous
      (``(in, out)``) for ``torch.addmm``.

    Buffers ``w{i}`` ``(in, out)`` and ``b{i}`` ``(out,)`` for the 7 layers, ``i = 0..6``:
    collapsed ``fc0_query``, ``fc1_query``, reduced ``fc0``, ``fc1``, ``fc2``, ``fc3``,
    ``fc4``.

    ``kernel`` names the matrix products' code on the CPU: ``onednn`` (oneDNN's linear
    primitive with the ReLU fused, :func:`_onednn_layer_loop`) or ``blas`` (``torch.addmm``,
    MKL's ``sgemm`` in the pinned torch). Both compute every value as float32 dot products
    over the layer's inputs, and a point's value never depends on the batch it came in
    (for either kernel; tested), so the narrow band reproduces the dense grid whichever is
    used; the two may differ from each other in a value's last bit. Measured on the
    project's 2-core AMD EPYC (Zen 5), 200,000 points through clothwild's decoder widths:
    oneDNN 87-141 ms against MKL's 202-218 ms on two threads, 158 against 342 ms on one,
    equal bit for bit there. On other devices (CUDA) the products are ``addmm``'s.
    """

    def __init__(self, weights: list[Tensor], biases: list[Tensor],
                 chunk_size: int | None = None, kernel: str = "auto") -> None:
        """Store the folded layers.

        Args:
            weights: 7 matrices, each ``(out, in)``, float32.
            biases: 7 vectors ``(out,)``, float32.
            chunk_size: Rows evaluated at once (bounds memory); ``None``: the kernel's
                own (BLAS 4096; oneDNN 1024 a torch thread of the calling thread).
            kernel: ``auto`` (:func:`resolve_kernel`: ``onednn`` on x86-64 where this torch
                has it, else ``blas``), ``onednn`` or ``blas`` (:data:`KERNELS`).

        Raises:
            ValueError: If the layer list is not 7 chained affine maps from 3 to 1.
        """
        super().__init__()
        if len(weights) != 7 or len(biases) != 7:
            raise ValueError("FoldedDecoder needs 7 layers")
        if weights[0].shape[1] != 3 or weights[-1].shape[0] != 1:
            raise ValueError("FoldedDecoder maps 3 -> 1")
        for i, (w, b) in enumerate(zip(weights, biases, strict=True)):
            if b.shape != (w.shape[0],) or (i and w.shape[1] != weights[i - 1].shape[0]):
                raise ValueError(f"FoldedDecoder layer {i} shapes do not chain")
            self.register_buffer(f"w{i}", _flush_tensor(w.t().contiguous()))
            self.register_buffer(f"b{i}", _flush_tensor(b.contiguous()))
        self.chunk_size = None if chunk_size is None else int(chunk_size)
        if self.chunk_size is not None and self.chunk_size <= 0:
            raise ValueError(f"chunk_size must be positive, got {chunk_size}")
        #: ``onednn`` or ``blas``, resolved from the constructor's ``kernel``.
        self.kernel = resolve_kernel(kernel)

    def _layers(self) -> list[tuple[Tensor, Tensor]]:
        """Return the 7 ``(W^T (in, out), b (out,))`` pairs in order."""
        return [(getattr(self, f"w{i}"), getattr(self, f"b{i}")) for i in range(7)]

    def _onednn_weights(self, weights: list[Tensor]) -> list[Tensor]:
        """``weights`` (``(in, out)``) as oneDNN takes them, ``(out, in)`` contiguous; kept
        while the buffers are the same tensors, unmodified (a ``.to()`` or an in-place
        change makes them again)."""
        key = [(id(w), w._version) for w in weights]
        cached = self.__dict__.get("_onednn_cache")
        if cached is None or cached[0] != key:
            cached = (key, [w.t().contiguous() for w in weights])
            self.__dict__["_onednn_cache"] = cached
        return cached[1]

    def forward(self, points: Tensor) -> Tensor:
        """Evaluate distances at canonical points.

        Args:
            points: ``(N, 3)`` points (any float dtype; computed in the buffers' dtype).

        Returns:
            ``(N,)`` unsigned distances, float32 (the buffers' dtype), created under
            ``torch.inference_mode()`` (no autograd; use :class:`ClothDecoder` to train).

        Raises:
            ValueError: If ``points`` is not ``(N, 3)``.
        """
        if points.ndim != 2 or points.shape[1] != 3:
            raise ValueError(f"points must be (N, 3), got {tuple(points.shape)}")
        layers = self._layers()
        w_first, (w_last, b_last) = layers[0][0], layers[-1]
        n = points.shape[0]
        # the first (3 -> 128) layer always runs in float32: coordinates would lose
        # millimetres in bfloat16
        pts = points.to(device=w_last.device, dtype=torch.float32)
        if n % _ROW_BLOCK:
            # BLAS handles a matrix's last rows with other kernels when their count is not a
            # multiple of its block, and their rounding differs in the last bit: pad every
            # call to whole blocks so that a point's value never depends on how the points
            # were batched (the narrow band then reproduces the dense grid bit for bit).
            pad = pts.new_zeros(n + _ROW_BLOCK - n % _ROW_BLOCK, 3)
            pad[:n] = pts
            return self.forward(pad)[:n].clone()
        onednn = self.kernel == "onednn" and w_last.device.type == "cpu"
        chunk = self.chunk_size or (_ONEDNN_ROWS_PER_THREAD * torch.get_num_threads()
                                    if onednn else _DEFAULT_CHUNK)
        rows = max(1, min(n, chunk))
        width = max(w.shape[1] for w, _ in layers[1:-1])
        dtype = w_last.dtype
        with torch.inference_mode():
            out = torch.empty(n, dtype=dtype, device=w_last.device)
            # the graph run as compiled: the profiling executor would re-optimise it on the
            # first calls (45 ms in a fresh process) for no gain on these plain products;
            # the setting is the calling thread's own
            with torch.jit.optimized_execution(False):
                if onednn:
                    _compiled_layer_loop("onednn")(
                        pts, self._onednn_weights([w for w, _ in layers[:-1]]),
                        [b for _, b in layers[:-1]], w_last[:, 0], b_last, chunk, out)
                else:
                    first = torch.empty(rows, w_first.shape[1], dtype=torch.float32,
                                        device=w_last.device)
                    # Two ping-pong activation buffers, allocated once per call: allocating
                    # per chunk page-faults ~25% of the time away on the CPU (freed blocks
                    # go back to the OS).
                    flat = torch.empty(2, rows * width, dtype=dtype, device=w_last.device)
                    _compiled_layer_loop("blas")(
                        pts, [w for w, _ in layers[:-1]], [b for _, b in layers[:-1]],
                        w_last[:, 0], b_last, chunk, out, first, flat)
        return out if dtype == torch.float32 else out.float()


@functools.cache
def bf16_matmul_supported() -> bool:
    """Whether this CPU multiplies bfloat16 matrices natively (faster than float32).

    On x86 that takes the ``avx512_bf16`` instructions (Cooper Lake, Zen 4 and later) or
    AMX (Sapphire Rapids and later). oneDNN reports bf16 support on any AVX-512 CPU
    (``torch.ops.mkldnn._is_mkldnn_bf16_supported``), but without those instructions it
    converts to float32 around each product, and the ``bf16`` fast mode is *slower* than
    float32. Measured, 2 threads, a 4096x128 by 128x128 product:

    * AMD EPYC (Zen 3, AVX2 only): 50 ms in bf16 against 17 ms in fp32
      (``clothwild bench decode``'s bf16 mode 21.6 s against 0.87 s);
    * Intel Xeon with AVX-512 but neither ``avx512_bf16`` nor AMX (Ice Lake class):
      5.6 ms against 1.5 ms (``bench decode``: 1.81 s against 1.11 s).

    On other architectures (ARM) the oneDNN answer stands. The mesh pipeline asks this
    before using bf16; the answer, a property of the machine, is computed once per process.
    """
    cpu = getattr(torch, "cpu", None)
    native = [getattr(cpu, n, None) for n in ("_is_avx512_bf16_supported",
                                              "_is_amx_tile_supported")]
    if platform.machine().lower() in _X86:
        if not any(f is not None for f in native):  # a torch without the CPU queries
            return False
        if not any(bool(f()) for f in native if f is not None):
            return False
    try:
        return bool(torch.ops.mkldnn._is_mkldnn_bf16_supported())
    except (AttributeError, RuntimeError):  # a build without oneDNN
        return False


@torch.no_grad()
def fold_decoder(
    decoder: ClothDecoder,
    z_cut: Tensor,
    z_style: Tensor,
    anchors: Tensor,
    *,
    chunk_size: int | None = None,
    precision: str = "fp32",
    kernel: str = "auto",
) -> FoldedDecoder:
    """Fold a decoder, one garment's latents and the anchor vertices into a 3->1 MLP.

    Sums over the anchors and over the folded inputs are accumulated in float64 and the
    result cast to float32.

    Args:
        decoder: The network.
        z_cut: ``(n_z_cut,)`` cut latent (``(0,)`` for shoes); a tensor or array.
        z_style: ``(n_z_style,)`` style latent.
        anchors: ``(K, 3)`` anchor vertex positions on the canonical body, in the order
            of the decoder's query input.
        chunk_size: Rows per matmul in :meth:`FoldedDecoder.forward` (``None``: the
            kernel's own, :class:`FoldedDecoder`).
        precision: ``fp32`` (exact, the default) or ``bf16``: an opt-in fast mode that runs
            every layer after the first in bfloat16 (on the project's Zen 5 CPU, 200k
            points: 45 ms against fp32's 77 ms through oneDNN and 168 ms through BLAS, two
            threads; values move by up to a few tenths of a millimetre, so meshes are
            no longer the release's). Outputs are float32 either way. This function does
            what it is asked; whether bf16 is worth it on this CPU is
            :func:`bf16_matmul_supported`'s question.
        kernel: the matrix products' code, :class:`FoldedDecoder`'s ``kernel``
            (:data:`KERNELS`; ``auto``: oneDNN on x86-64 where this torch has it).

    Returns:
        A :class:`FoldedDecoder` with ``folded(points (N, 3)) == decoder(z_cut[None],
        z_style[None], encode_offsets(points[None], anchors[None]))[0]`` up to rounding.

    Raises:
        ValueError: If a shape does not match the decoder.
    """
    k = decoder.num_anchors
    z_cut, z_style, anchors = (torch.as_tensor(t) for t in (z_cut, z_style, anchors))
    if tuple(z_cut.shape) != (decoder.n_z_cut,):
        raise ValueError(f"z_cut has shape {tuple(z_cut.shape)}, expected ({decoder.n_z_cut},)")
    if tuple(z_style.shape) != (decoder.n_z_style,):
        raise ValueError(
            f"z_style has shape {tuple(z_style.shape)}, expected ({decoder.n_z_style},)"
        )
    if tuple(anchors.shape) != (k, 3):
        raise ValueError(f"anchors have shape {tuple(anchors.shape)}, expected ({k}, 3)")
    f64 = torch.float64
    device = decoder.fc0.bias.device

    def eff(layer: _WeightNormAffine) -> tuple[Tensor, Tensor]:
        return layer.effective_weight(f64), layer.bias.detach().to(f64)

    # (a) fc0_query on p - v_k: W x + b = (sum_k W_k) p + (b - sum_k W_k v_k).
    wq0, bq0 = eff(decoder.fc0_query)
    wq0 = wq0.reshape(wq0.shape[0], k, 3)
    v = anchors.detach().to(device=device, dtype=f64)
    w_p = wq0.sum(dim=1)  # (q0, 3)
    b_p = bq0 - torch.einsum("okc,kc->o", wq0, v)
    # (b) style branch and z_cut columns fold into fc0's bias.
    w0c, b0c = eff(decoder.fc0_cloth)
    w1c, b1c = eff(decoder.fc1_cloth)
    style = torch.relu(w1c @ torch.relu(w0c @ z_style.detach().to(device, f64) + b0c) + b1c)
    w0, b0 = eff(decoder.fc0)
    c = decoder.widths.cloth
    q1 = decoder.widths.query[1]
    b0 = b0 + w0[:, :c] @ style + w0[:, c + q1 :] @ z_cut.detach().to(device, f64)
    w0 = w0[:, c : c + q1]
    weights = [w_p, eff(decoder.fc1_query)[0], w0]
    biases = [b_p, eff(decoder.fc1_query)[1], b0]
    for layer in (decoder.fc1, decoder.fc2, decoder.fc3, decoder.fc4):
        w, b = eff(layer)
        weights.append(w)
        biases.append(b)
    if precision not in ("fp32", "bf16"):
        raise ValueError(f"precision must be 'fp32' or 'bf16', got {precision!r}")
    dtype = decoder.fc0.bias.dtype
    folded = FoldedDecoder([w.to(dtype) for w in weights], [b.to(dtype) for b in biases],
                           chunk_size, kernel)
    if precision == "bf16":  # opt-in fast mode: every layer but the first in bfloat16
        for i in range(1, 7):
            setattr(folded, f"w{i}", getattr(folded, f"w{i}").to(torch.bfloat16))
            setattr(folded, f"b{i}", getattr(folded, f"b{i}").to(torch.bfloat16))
    return folded
