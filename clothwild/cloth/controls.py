"""Semantic garment controls: garment parameters <-> latent codes.

SMPLicit's latent space has no names; ClothWild's users can only get a garment from a
photo. clothwild's own cloth model is trained with its garments' parameters
(:data:`clothwild.cloth.garments.GARMENT_PARAMETERS`), and learns with the decoder a
small map ``E`` from parameters to codes (:func:`param_encoder`,
:class:`clothwild.cloth.train.TrainConfig` ``lambda_param``). :class:`SemanticControls`
wraps it, in the whitened code space the shipped decoders use, with an approximate
inverse fitted afterwards, so that::

    z = controls.code(sleeve_length=0.3)       # a code for a short-sleeved top
    controls.params(z)                          # {'sleeve_length': 0.31, ...}
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import torch
from torch import Tensor, nn

from clothwild.cloth.garments import GARMENT_PARAMETERS, param_vector
from clothwild.names import check_garment

__all__ = ["SemanticControls", "fit_inverse", "param_encoder"]


def param_encoder(n_params: int, n_code: int, hidden: int = 64) -> nn.Module:
    """The parameters -> code MLP ``E`` (``(.., P) -> (.., D)``)."""
    return nn.Sequential(nn.Linear(n_params, hidden), nn.SiLU(), nn.Linear(hidden, hidden),
                         nn.SiLU(), nn.Linear(hidden, n_code))


def param_decoder(n_code: int, n_params: int, hidden: int = 64) -> nn.Module:
    """The code -> parameters MLP (sigmoid output, parameters are in ``[0, 1]``)."""
    return nn.Sequential(nn.Linear(n_code, hidden), nn.SiLU(), nn.Linear(hidden, hidden),
                         nn.SiLU(), nn.Linear(hidden, n_params), nn.Sigmoid())


def fit_inverse(codes: Tensor, params: Tensor, steps: int = 1500, seed: int = 0,
                weight_decay: float = 1e-4) -> nn.Module:
    """Fit :func:`param_decoder` to ``(code, parameters)`` pairs (full-batch Adam, MSE)."""
    torch.manual_seed(seed)
    net = param_decoder(codes.shape[1], params.shape[1])
    opt = torch.optim.Adam(net.parameters(), lr=3e-3, weight_decay=weight_decay)
    for _ in range(steps):
        loss = ((net(codes) - params) ** 2).mean()
        opt.zero_grad(set_to_none=True)
        loss.backward()
        opt.step()
    return net.eval()


class SemanticControls:
    """Named garment parameters to whitened latent codes and back.

    Args:
        garment: garment type.
        encoder: parameters -> raw code (:func:`param_encoder`).
        inverse: whitened code -> parameters (:func:`param_decoder`).
        mu, sigma: ``(D,)`` whitening of the raw codes (``u = (z - mu) / sigma``).
        n_cut: length of ``z_cut`` (the first ``n_cut`` code entries).
    """

    def __init__(self, garment: str, encoder: nn.Module, inverse: nn.Module, mu: Tensor,
                 sigma: Tensor, n_cut: int) -> None:
        self.garment = check_garment(garment)
        self.names = tuple(GARMENT_PARAMETERS[self.garment])
        self.encoder = encoder.eval()
        self.inverse = inverse.eval()
        self.mu = mu.float()
        self.sigma = sigma.float()
        self.n_cut = int(n_cut)

    @torch.no_grad()
    def code(self, values: Mapping[str, float] | None = None, **kwargs: float) -> Tensor:
        """The whitened code ``(D,)`` of a garment with these parameters (others at their
        defaults); ``ValueError`` on unknown names or values outside ``[0, 1]``."""
        p = param_vector(self.garment, {**(values or {}), **kwargs})
        z = self.encoder(torch.from_numpy(p).float()[None])[0]
        return (z - self.mu) / self.sigma

    def split(self, code: Tensor) -> tuple[Tensor, Tensor]:
        """``(z_cut, z_style)`` of a code."""
        return code[: self.n_cut], code[self.n_cut:]

    @torch.no_grad()
    def params(self, code: Tensor) -> dict[str, float]:
        """Approximate garment parameters of a whitened code."""
        p = self.inverse(torch.as_tensor(code).float()[None])[0]
        return {n: float(v) for n, v in zip(self.names, p, strict=True)}

    def state(self) -> dict:
        """Tensors only (for ``torch.save`` / ``weights_only`` loading)."""
        return {"encoder": self.encoder.state_dict(), "inverse": self.inverse.state_dict(),
                "mu": self.mu, "sigma": self.sigma, "n_cut": self.n_cut}

    @classmethod
    def from_state(cls, garment: str, state: Mapping) -> SemanticControls:
        g = check_garment(garment)
        n_params = len(GARMENT_PARAMETERS[g])
        dim = int(state["mu"].shape[0])
        enc = param_encoder(n_params, dim)
        enc.load_state_dict(state["encoder"])
        inv = param_decoder(dim, n_params)
        inv.load_state_dict(state["inverse"])
        return cls(g, enc, inv, state["mu"], state["sigma"], int(state["n_cut"]))

    def sweep(self, name: str, values: np.ndarray) -> list[Tensor]:
        """Codes along one parameter (others at their defaults)."""
        if name not in self.names:
            raise ValueError(f"unknown {self.garment} parameter {name!r}; "
                             f"expected one of {list(self.names)}")
        return [self.code({name: float(v)}) for v in values]
