"""Evaluation metrics (ClothWild, ECCV 2022, Sec. 6.2; REFERENCE.md §5) and runners."""

from clothwild.eval.bcc import BCC_CATEGORIES, BCCCounts, bcc_counts, bcc_counts_reference

__all__ = ["BCC_CATEGORIES", "BCCCounts", "bcc_counts", "bcc_counts_reference"]
