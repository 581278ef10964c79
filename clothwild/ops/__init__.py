"""Geometric operations on numpy arrays (exact point-to-mesh distance and friends)."""
