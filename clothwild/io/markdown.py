"""Number formatting shared by the Markdown the project writes (reports, model cards)."""

from __future__ import annotations

from typing import Any

__all__ = ["gender_rows", "number", "plus_minus"]


def number(v: Any, digits: int = 3) -> str:
    """``v`` with ``digits`` decimals, or ``n/a`` for a figure that was not measured."""
    return "n/a" if v is None else f"{v:.{digits}f}"


def plus_minus(se: Any, digits: int = 3) -> str:
    """`` +- se`` (``digits`` decimals) after a figure, or nothing without a standard
    error."""
    return "" if se is None else f" +- {se:.{digits}f}"


def gender_rows(scores: dict[str, Any], paper: Any) -> list[str]:
    """The gender accuracy row of a ``| metric | ours | paper |`` table, saying over how many
    views it was read (``gender_tta_views``, :mod:`clothwild.net.tta`), and then the plain
    crop's row (``gender_acc_plain``) when it was."""
    views = scores.get("gender_tta_views")
    how = "" if views is None else f" ({views} views, `clothwild.net.tta`)"
    rows = [f"| gender accuracy{how} | {number(scores.get('gender_acc'))}"
            f"{plus_minus(scores.get('gender_stderr'))} | {paper} |"]
    if views is not None:
        rows.append(f"| gender accuracy, the plain crop only (as the paper) | "
                    f"{number(scores.get('gender_acc_plain'))} | |")
    return rows
