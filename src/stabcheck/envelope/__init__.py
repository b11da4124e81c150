"""Envelopes and uncertainty (docs/envelopes.md §5).

The sweep and uncertainty grammar, grid points, sampling, worst-case search.
"""
