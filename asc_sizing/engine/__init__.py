"""Sizing engine: pure functions, one per equation of the paper (see each module)."""
