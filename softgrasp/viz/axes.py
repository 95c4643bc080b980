"""The one ``ax`` convention of :mod:`softgrasp.viz` (see its docstring)."""

from __future__ import annotations

import matplotlib.pyplot as plt


def axes(ax=None, figsize=(6, 4), projection: str | None = None):
    """``ax`` itself, or with ``ax=None`` the axes of a new ``figsize`` (in) figure."""
    if ax is not None:
        return ax
    return plt.figure(figsize=figsize).add_subplot(projection=projection)
