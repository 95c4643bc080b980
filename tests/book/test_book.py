"""The book: every notebook of the index executed quick, built offline, with its pages.

The slow tests share one quick build of the whole book (the session fixture ``quick_book`` of
tests/conftest.py, which the browser tests read too): every notebook
listed in notebooks/index.txt run with quick=True into a temporary copy of book/, the
browser assets vendored with npm pack, then `jupyter-book build`. A notebook listed in the
index but missing fails the build (and these tests), it is not skipped.
"""

from __future__ import annotations

import importlib.util
import re
from html.parser import HTMLParser
from pathlib import Path

import nbformat
import pytest
import yaml

from softgrasp.book import chapter, runner
from softgrasp.studies import report

BOOK = runner.ROOT / "book"
CODE_BOX = 80
"""Widest line of a code cell or an output: its box at a 1280 px viewport holds 81-83 (book/_static/softgrasp.css)."""
HIDDEN_TAGS = {"remove-input", "remove-cell"}


def _offline_module():
    spec = importlib.util.spec_from_file_location("softgrasp_offline", BOOK / "_ext" / "softgrasp_offline.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


offline = _offline_module()


def _page(html_dir: Path, name: str) -> str:
    path = html_dir / name
    assert path.is_file(), f"the built book has no {name}"
    return path.read_text(encoding="utf-8")


@pytest.mark.slow
def test_table2_page_has_a_figure_from_the_notebook(quick_book):
    page = _page(quick_book, "notebooks/table2_optimal_grasp.html")
    images = re.findall(r'<img[^>]*src="([^"]+)"', page)
    assert images, "the Table 2 page shows no figure"
    assert all((quick_book / "notebooks" / src).resolve().is_file() for src in images)


@pytest.mark.slow
def test_scorecard_page_has_its_table(quick_book):
    page = _page(quick_book, "notebooks/scorecard.html")
    assert 'class="sg-scorecard"' in page
    assert "pending" in page
    assert "Quick run" in page  # the quick build says its numbers are not the full results


@pytest.mark.slow
def test_errata_page_lists_the_four_errata_with_links_to_table2(quick_book):
    page = _page(quick_book, "errata.html")
    for anchor in ("errata-yeoh", "errata-cross", "errata-eta-range", "errata-radius"):
        assert f'id="{anchor}"' in page
    assert 'href="notebooks/table2_optimal_grasp.html' in page


@pytest.mark.slow
def test_chapter_order_follows_the_index(quick_book):
    names = runner.read_index(runner.NOTEBOOKS_DIR / runner.INDEX_NAME)
    page = _page(quick_book, "intro.html")
    linked = []
    for name in re.findall(r'href="notebooks/([A-Za-z0-9_.-]+)\.html"', page):
        if name not in linked:
            linked.append(name)
    assert linked == names


@pytest.mark.slow
def test_the_built_book_loads_nothing_from_the_network(quick_book):
    assert offline.scan(quick_book) == []
    page = _page(quick_book, "errata.html")  # has math: MathJax comes from the book itself
    (mathjax,) = re.findall(r'<script[^>]*src="(_static/vendor/mathjax/[^"?]+)', page)
    assert (quick_book / mathjax).is_file()
    assert "googleapis" not in page and "cdn.jsdelivr" not in page and "unpkg" not in page


def test_scan_finds_network_loads_and_ignores_links_and_comments(tmp_path):
    (tmp_path / "a.html").write_text(
        '<a href="https://doi.org/10.3390/x">the paper</a>'
        '<script src="https://cdn.example/x.js"></script>'
        '<link rel="stylesheet" href="//fonts.example/css">'
        '<img alt="" src="_static/ok.png"><!-- <script src="https://c.example/z.js"></script> -->')
    (tmp_path / "a.css").write_text('/* @import url("https://c.example/a.css"); */\n'
                                    '@import url("https://fonts.example/b.css");\n'
                                    'i { background: url(_static/ok.png) }\n')
    (tmp_path / "a.js").write_text('s = document.createElement("script"); s.src = "https://t.example/g.js";')
    found = offline.scan(tmp_path)
    assert len(found) == 4, found
    assert not any("doi.org" in f or "c.example" in f for f in found)


def _long_code_lines(nb) -> list[tuple[int, str]]:
    """``(cell index, line)`` of every line wider than :data:`CODE_BOX` in a code cell the book shows."""
    out = []
    for i, cell in enumerate(nb.cells):
        hidden = (HIDDEN_TAGS & set(cell.metadata.get("tags", []))
                  or cell.metadata.get("mystnb", {}).get("remove_code_source"))
        if cell.cell_type == "code" and not hidden:
            out += [(i, line) for line in cell.source.splitlines() if len(line) > CODE_BOX]
    return out


class _Boxes(HTMLParser):
    """The text of every ``pre`` inside a ``div.cell_input`` or ``div.cell_output`` of a page."""

    def __init__(self):
        super().__init__()
        self.divs, self.kind, self.text, self.blocks = [], None, [], []

    def handle_starttag(self, tag, attrs):
        if tag == "div":
            classes = (dict(attrs).get("class") or "").split()
            self.divs.append(next((c for c in ("cell_input", "cell_output") if c in classes), None))
        elif tag == "pre":
            self.kind, self.text = next((k for k in reversed(self.divs) if k), None), []

    def handle_endtag(self, tag):
        if tag == "div" and self.divs:
            self.divs.pop()
        elif tag == "pre" and self.kind:
            self.blocks.append((self.kind, "".join(self.text)))
            self.kind = None

    def handle_data(self, data):
        if self.kind:
            self.text.append(data)


def _boxed_lines(page: str) -> list[tuple[str, str]]:
    """``(cell_input | cell_output, line)`` of every line a code cell's or an output's box shows."""
    parser = _Boxes()
    parser.feed(page)
    return [(kind, line) for kind, text in parser.blocks for line in text.splitlines()]


def test_the_box_scan_reads_code_and_output_boxes_only():
    page = ('<div class="cell docutils container"><div class="cell_input docutils container">'
            '<div class="highlight"><pre><span></span><span class="n">x</span> = 1\ny = &quot;a&quot;</pre></div>'
            '</div><div class="cell_output docutils container"><div class="output stream">'
            '<div class="highlight"><pre><span></span>printed line</pre></div></div></div></div>'
            '<div class="highlight"><pre>a markdown code block</pre></div>')
    assert _boxed_lines(page) == [("cell_input", "x = 1"), ("cell_input", 'y = "a"'),
                                  ("cell_output", "printed line")]


@pytest.mark.slow
def test_no_line_of_a_code_cell_or_an_output_is_wider_than_its_box(quick_book):
    wide = [f"{page.stem} {kind}: {len(line)} characters: {line[:60]}"
            for page in sorted((quick_book / "notebooks").glob("*.html"))
            for kind, line in _boxed_lines(page.read_text(encoding="utf-8")) if len(line) > CODE_BOX]
    assert not wide, wide


def test_the_code_line_scan_finds_shown_lines_only():
    long = "x = " + "1 + " * 20 + "1"
    cells = [nbformat.v4.new_code_cell(long), nbformat.v4.new_markdown_cell(long),
             nbformat.v4.new_code_cell(long, metadata={"tags": ["remove-input"]}),
             nbformat.v4.new_code_cell(long, metadata={"tags": ["hide-input"]}),
             nbformat.v4.new_code_cell(long, metadata={"mystnb": {"remove_code_source": True}}),
             nbformat.v4.new_code_cell("x = 1\n" + long[:CODE_BOX])]
    assert _long_code_lines(nbformat.v4.new_notebook(cells=cells)) == [(0, long), (3, long)]


def test_every_shown_code_line_of_the_chapters_fits_its_box():
    assert report.LINE_WIDTH <= CODE_BOX  # printed sentences fit the output's box too
    names = runner.read_index(runner.NOTEBOOKS_DIR / runner.INDEX_NAME)
    found = {name: _long_code_lines(chapter.read_source(chapter.source_path(runner.NOTEBOOKS_DIR, name)))
             for name in names}
    wide = [f"{name} cell {i}: {len(line)} characters" for name, lines in found.items() for i, line in lines]
    assert not wide, wide


def test_config_loads_mathjax_and_widgets_from_the_vendored_folder():
    config = yaml.safe_load((BOOK / "_config.yml").read_text())["sphinx"]["config"]
    vendored = {folder: files for folder, (_, _, _, files) in offline.PACKAGES.items()}
    names = [config["mathjax_path"], *config["nb_ipywidgets_js"]]
    for name in names:
        assert name.startswith(offline.VENDOR_PREFIX), name
        folder, first = name[len(offline.VENDOR_PREFIX):].split("/")[:2]
        assert first in vendored[folder], name
    assert "sphinx_thebe" not in config["extensions"]
