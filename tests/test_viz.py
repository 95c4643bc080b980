"""The presentation layer: the value formatter, the HTML table builder, every drawing function."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
import pytest  # noqa: E402

from softgrasp import verdict  # noqa: E402
from softgrasp.viz import tables  # noqa: E402

# ----------------------------------------------------------------------------- tables


@pytest.mark.parametrize("value, unit, digits, text", [
    (None, "deg", 6, "—"),
    ("", "", 6, "—"),
    (91.6543219, "deg", 6, "91.6543 deg"),
    (91.6543219, "deg", 3, "91.7 deg"),
    (np.float64(5.03e-3), "m^3", 3, "0.00503 m^3"),
    ([47.34, 136.82], "deg", 6, "47.34, 136.82 deg"),
    (np.array([1.0, 2.5]), "", 6, "1, 2.5"),
    ({"a": 1.23456789, "b": [1, 2]}, "", 3, "a = 1.23; b = 1, 2"),
    ("smallest", "-", 6, "smallest"),
    (True, "", 6, "yes"),
    (np.bool_(False), "", 6, "no"),
    (3, "N", 6, "3 N"),
    (np.int64(7), "-", 6, "7"),
    (float("nan"), "", 6, "nan"),
])
def test_the_formatter_cases(value, unit, digits, text):
    assert tables.format_value(value, unit, digits) == text


def test_the_table_builder_escapes_everything_but_raw_cells():
    page = tables.html_table(["a<b", "c"], [["<script>", 1.234567891], [tables.Cell("<i>x</i>", raw=True), None]],
                             caption="x & y", digits=3)
    assert "a&lt;b" in page and "&lt;script&gt;" in page and "<script>" not in page
    assert "<caption>x &amp; y</caption>" in page
    assert "<td>1.23</td>" in page and "<td><i>x</i></td>" in page and "<td>—</td>" in page
    assert page.count("<tr>") == 3 and page.count("<th>") == 2


def test_styles_are_attributes_and_every_verdict_has_a_colour():
    assert set(tables.VERDICT_COLOURS) == set(verdict.VERDICTS)
    cell = tables.verdict_cell("differs").html()
    fg, bg = tables.VERDICT_COLOURS["differs"]
    assert cell.startswith(f'<td style="color:{fg};background:{bg};') and cell.endswith(">differs</td>")
    assert tables.verdict_cell("no such verdict").style == tables.verdict_cell("pending").style


def test_the_claims_table_shows_value_unit_verdict_and_assumption():
    claims = [verdict.compare("t2-alpha", 91.71234, 91.65, rel_tol=1e-3, unit="deg", reason="GA"),
              verdict.judge("x", ours="larger", agrees=True, basis="construction", assumption="inextensible",
                            note="a <note>")]
    page = tables.claims_table(claims).data
    assert [h in page for h in tables.CLAIM_COLUMNS] == [True] * 5
    assert "<td>91.71 deg</td>" in page  # four significant figures by default
    assert ">reproduced</td>" in page and ">consistent</td>" in page
    assert "a &lt;note&gt; (assumption: inextensible)" in page
    assert page.count("<tr>") == 3
