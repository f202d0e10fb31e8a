"""Matplotlib figures of command results (Agg backend, no pyplot)."""
