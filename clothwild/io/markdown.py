"""Number formatting shared by the Markdown the project writes (reports, model cards)."""

from __future__ import annotations

from typing import Any

__all__ = ["number", "plus_minus"]


def number(v: Any, digits: int = 3) -> str:
    """``v`` with ``digits`` decimals, or ``n/a`` for a figure that was not measured."""
    return "n/a" if v is None else f"{v:.{digits}f}"


def plus_minus(se: Any) -> str:
    """`` +- se`` (3 decimals) after a figure, or nothing without a standard error."""
    return "" if se is None else f" +- {se:.3f}"
