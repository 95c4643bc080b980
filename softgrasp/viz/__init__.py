"""The presentation layer: every drawing and table of the chapters and the scorecard.

- :mod:`softgrasp.viz.tables` one value formatter, one HTML table builder, the claims table

Nothing here computes a result that a chapter reports: the numbers come from the
models; this package only draws and formats them.
"""

from softgrasp.viz import tables
from softgrasp.viz.tables import claims_table, format_value, html_table, table

__all__ = ["tables", "claims_table", "format_value", "html_table", "table"]
