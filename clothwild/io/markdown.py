"""Number formatting shared by the Markdown the project writes (reports, model cards)."""

from __future__ import annotations

from typing import Any

__all__ = ["bcc_rows", "gender_rows", "number", "plus_minus"]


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


def bcc_rows(scores: dict[str, Any], paper: Any, paper_categories: tuple[Any, Any, Any]
             ) -> list[str]:
    """BCC's rows of a ``| metric | ours | paper |`` table. The paper's figures (``paper``
    and its upper / lower / non-cloth ``paper_categories``) average each photo's
    accuracies, as the release's evaluation does, so they sit beside ours averaged the
    same way (``bcc_per_sample``); the accuracy pooled over all points (``bcc``) follows
    without them. Scores made before the per-photo average was recorded show the pooled
    figures alone, saying so; those without its categories, the average alone."""
    def cats(c: dict[str, Any]) -> str:
        return " / ".join(number(c.get(k)) for k in ("upper", "lower", "non_cloth"))

    rows = []
    if scores.get("bcc_per_sample") is not None:
        rows.append(f"| BCC, each photo's accuracies averaged (as the paper) | "
                    f"{number(scores['bcc_per_sample'])}"
                    f"{plus_minus(scores.get('bcc_per_sample_stderr'))} | {paper} |")
        if scores.get("bcc_per_sample_per_category"):  # not in every earlier result
            rows.append(f"| BCC upper / lower / non-cloth, per photo | "
                        f"{cats(scores['bcc_per_sample_per_category'])} | "
                        f"{' / '.join(number(v) for v in paper_categories)} |")
    note = "" if rows else f" (the paper's {paper} averages each photo's; not recorded here)"
    return rows + [
        f"| BCC pooled over all points{note} | {number(scores.get('bcc'))}"
        f"{plus_minus(scores.get('bcc_stderr'))} | |",
        f"| BCC upper / lower / non-cloth, pooled | "
        f"{cats(scores.get('bcc_per_category') or {})} | |"]
