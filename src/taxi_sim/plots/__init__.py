"""Figures for reports (matplotlib, Agg-safe)."""
