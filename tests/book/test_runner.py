"""The notebook runner: one list, papermill with quick=True, atomic outputs, failures named."""

from __future__ import annotations

import json
import math
import re
import subprocess
import sys

import jupytext
import nbformat
import pytest

from softgrasp.book import chapter, runner
from softgrasp.cli import main


def _notebook(path, *cells, parameters='quick = False\nresults_dir = "results"'):
    """Write a notebook with a ``parameters`` cell followed by ``cells`` (code sources)."""
    nb = nbformat.v4.new_notebook()
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    params = nbformat.v4.new_code_cell(parameters)
    params.metadata["tags"] = ["parameters"]
    nb.cells = [nbformat.v4.new_markdown_cell("# a throwaway chapter"), params]
    nb.cells += [nbformat.v4.new_code_cell(src) for src in cells]
    jupytext.write(nb, path.with_suffix(".md"), fmt="md:myst")


@pytest.fixture
def book(tmp_path):
    """A notebooks folder with two tiny chapters and an index, and empty output/results folders."""
    nbdir = tmp_path / "notebooks"
    nbdir.mkdir()
    record = ("import json, os, pathlib\n"
              "out = pathlib.Path(results_dir)\n"
              "out.mkdir(parents=True, exist_ok=True)\n"
              "(out / (NAME + '.json')).write_text(json.dumps("
              "{'quick': quick, 'cwd': os.getcwd(), 'results_dir': results_dir}))")
    _notebook(nbdir / "first.md", "NAME = 'first'", record)
    _notebook(nbdir / "second.md", "NAME = 'second'", record, "print('done')")
    (nbdir / "index.txt").write_text("# chapters\nsecond  # runs first\n\nfirst\n")
    return {"notebooks": nbdir, "output": tmp_path / "book" / "notebooks", "results": tmp_path / "results"}


def _run(book, **kwargs):
    return runner.run(notebooks_dir=book["notebooks"], output_dir=book["output"],
                      results_dir=book["results"], progress=False, **kwargs)


def test_quick_run_executes_every_notebook_with_the_parameters(book):
    done = _run(book, quick=True)
    assert [p.name for p in done] == ["second.ipynb", "first.ipynb"]  # index order
    for name in ("first", "second"):
        record = json.loads((book["results"] / f"{name}.json").read_text())
        assert record["quick"] is True
        assert record["cwd"] == str(book["notebooks"])  # notebooks run in their own folder
        assert not record["results_dir"].startswith("/")  # relative: no machine paths in outputs
        executed = nbformat.read(book["output"] / f"{name}.ipynb", as_version=4)
        injected = [c for c in executed.cells if "injected-parameters" in c.metadata.get("tags", [])]
        assert len(injected) == 1 and "hide-cell" in injected[0].metadata["tags"]  # folded in the book
    assert not list(book["output"].glob(".*"))  # no temporary files left


def test_full_run_passes_quick_false(book):
    _run(book, quick=False, only=["first"])
    assert json.loads((book["results"] / "first.json").read_text())["quick"] is False
    assert not (book["output"] / "second.ipynb").exists()


def test_table_of_contents_follows_the_index(book):
    _run(book, quick=True, only=["first"])
    toc = (book["output"].parent / "_toc.yml").read_text()
    chapters = [ln.split("file:")[1].strip() for ln in toc.splitlines() if "file:" in ln]
    assert chapters == ["notebooks/second", "notebooks/first", *runner.BOOK_NOTES]
    assert "root: intro" in toc


def test_failure_names_notebook_and_cell_and_leaves_no_output(book):
    _notebook(book["notebooks"] / "boom.md", "x = 1", "y = x / 0", "print('never')")
    (book["notebooks"] / "index.txt").write_text("first\nboom\nsecond\n")
    with pytest.raises(runner.NotebookFailed) as info:
        _run(book, quick=True)
    message = str(info.value)
    assert "boom" in message and "cell 3" in message  # markdown 0, parameters 1, x = 1 is 2
    assert "ZeroDivisionError" in message and "division by zero" in message
    assert info.value.cell_index == 3 and info.value.ename == "ZeroDivisionError"
    assert (book["output"] / "first.ipynb").exists()  # ran before the failure
    assert not (book["output"] / "boom.ipynb").exists()
    assert not (book["output"] / "second.ipynb").exists()  # the run stopped
    assert not list(book["output"].glob(".*"))  # no half-written temporary file


def test_failure_on_the_command_line_exits_1_with_one_line(book, capsys):
    _notebook(book["notebooks"] / "boom.md", "raise KeyError('missing key')")
    (book["notebooks"] / "index.txt").write_text("boom\n")
    status = main(["run-notebooks", "--quick", "--no-progress", "--notebooks-dir", str(book["notebooks"]),
                   "--output-dir", str(book["output"]), "--results-dir", str(book["results"])])
    err = capsys.readouterr().err
    assert status == 1
    assert "boom" in err and "cell 2" in err and "KeyError" in err and "missing key" in err


def test_unknown_only_exits_2_naming_the_flag_and_the_valid_names(capsys):
    with pytest.raises(SystemExit) as info:
        main(["run-notebooks", "--only", "no_such_chapter"])
    err = capsys.readouterr().err
    assert info.value.code == 2
    assert len(err.strip().splitlines()) == 1
    assert "--only" in err and "no_such_chapter" in err
    for name in runner.read_index(runner.NOTEBOOKS_DIR / runner.INDEX_NAME):
        assert name in err


def test_the_runner_does_not_depend_on_the_command_line():
    code = "import sys, softgrasp.book.runner; print('softgrasp.cli' in sys.modules)"
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert proc.stdout.strip() == "False"
    assert not hasattr(runner, "main")


def test_a_chapter_records_the_parameters_it_ran_with(book):
    """Every name of the parameters cell, papermill's injected values over the defaults; not results_dir."""
    _notebook(book["notebooks"] / "saved.md", "from softgrasp.book import results\nseeds = 2 if quick else seeds",
              "results.save_chapter('saved', [], results_dir, globals(), extra={'x': 1})",
              parameters='radius_mm = 54.0  # mm\nseeds = 10\nquick = False\nresults_dir = "results"')
    (book["notebooks"] / "index.txt").write_text("saved\n")
    _run(book, quick=True)
    doc = json.loads((book["results"] / "saved.json").read_text())
    assert doc["provenance"]["parameters"] == {"radius_mm": 54.0, "seeds": 2, "quick": True}
    assert doc["results"] == {"x": 1}


def test_chapter_parameters_name_what_is_missing(tmp_path):
    from softgrasp.book import results

    _notebook(tmp_path / "ch.md", parameters="a = 1\nb = [1, 2]\nquick = False\nresults_dir = 'r'")
    src = tmp_path / "ch.md"
    assert results.chapter_parameters("ch", {"a": 3, "b": [1], "quick": True, "x": 0}, src) == {
        "a": 3, "b": [1], "quick": True}
    with pytest.raises(ValueError, match="missing b"):
        results.chapter_parameters("ch", {"a": 3, "quick": True}, src)
    with pytest.raises(FileNotFoundError, match="source must be"):
        results.chapter_parameters("ch", {}, tmp_path / "nowhere.md")
    results.save_chapter("plain", [], tmp_path / "res", None)  # outside a chapter: nothing to record
    assert json.loads((tmp_path / "res" / "plain.json").read_text())["provenance"]["parameters"] == {}


def test_every_chapter_saves_its_parameters_from_its_namespace():
    for name in runner.read_index(runner.NOTEBOOKS_DIR / runner.INDEX_NAME):
        code = "\n".join(c.source for c in runner.read_source(runner.source_path(runner.NOTEBOOKS_DIR, name)).cells
                         if c.cell_type == "code")
        if "save_chapter" in code:
            assert re.search(rf'save_chapter\(\s*"{name}", [^,]+, results_dir, globals\(\)', code), name


def test_missing_notebook_fails_before_anything_runs(book):
    (book["notebooks"] / "index.txt").write_text("first\nghost\n")
    with pytest.raises(runner.NotebookFailed, match="ghost"):
        _run(book, quick=True)
    assert not book["output"].exists() or not list(book["output"].iterdir())


def test_notebook_without_required_parameters_is_refused(book):
    _notebook(book["notebooks"] / "bare.md", "print(1)", parameters="quick = False")
    (book["notebooks"] / "index.txt").write_text("bare\n")
    with pytest.raises(runner.NotebookFailed, match="results_dir"):
        _run(book, quick=True)


@pytest.mark.parametrize("text, message", [
    ("a\nb\na\n", "listed twice"),
    ("a.ipynb\n", "stem 'a'"),
    ("sub/a\n", "not a notebook stem"),
    ("# nothing\n\n", "lists no notebooks"),
])
def test_bad_index_lines_are_refused(tmp_path, text, message):
    index = tmp_path / "index.txt"
    index.write_text(text)
    with pytest.raises(ValueError, match=message):
        runner.read_index(index)


def test_select_keeps_book_order():
    assert runner.select(["a", "b", "c"], ["c", "a"]) == ["a", "c"]
    assert runner.select(["a", "b"], None) == ["a", "b"]


def test_chapters_are_myst_text_only():
    names = runner.read_index(runner.NOTEBOOKS_DIR / runner.INDEX_NAME)
    for name in names:
        assert runner.source_path(runner.NOTEBOOKS_DIR, name).is_file()
    assert not list(runner.NOTEBOOKS_DIR.glob("*.ipynb"))  # no JSON source is committed


def test_the_repository_index_ends_with_the_scorecard():
    names = runner.read_index(runner.NOTEBOOKS_DIR / runner.INDEX_NAME)
    assert names[-1] == "scorecard"
    assert "table2_optimal_grasp" in names


def test_quick_runs_default_away_from_the_full_builds_notebooks_and_results():
    (quick_nb, quick_res), (full_nb, full_res) = runner.default_dirs(True), runner.default_dirs(False)
    assert full_res == runner.ROOT / "data" / "results" and full_nb == runner.ROOT / "book" / "notebooks"
    assert not ({quick_nb, quick_res} & {full_nb, full_res})
    assert all(runner.ROOT / "build" in p.parents for p in (quick_nb, quick_res))


def test_chapters_show_their_claims_with_the_one_claims_table():
    for name in runner.read_index(runner.NOTEBOOKS_DIR / runner.INDEX_NAME):
        code = "\n".join(c.source for c in runner.read_source(runner.source_path(runner.NOTEBOOKS_DIR, name)).cells
                         if c.cell_type == "code")
        assert '"our value", "verdict"' not in code, f"{name} builds the claims table by hand: use claims_table"
        assert "softgrasp.report" not in code and "plot_finger" not in code, name


CODE_LINE_MAX = 100
"""Longest code line a chapter may show: the book prints code cells without wrapping."""


def test_chapter_code_lines_fit_the_page():
    too_long = []
    for name in runner.read_index(runner.NOTEBOOKS_DIR / runner.INDEX_NAME):
        cells = runner.read_source(runner.source_path(runner.NOTEBOOKS_DIR, name)).cells
        code = [c for c in cells if c.cell_type == "code"]
        too_long += [f"{name}, code cell {i + 1}: {len(line)} characters: {line.strip()[:40]}..."
                     for i, c in enumerate(code) for line in c.source.splitlines()
                     if len(line) > CODE_LINE_MAX]
    assert not too_long, "\n".join(too_long)


CODE_SHARE_MAX = 0.40
"""Largest share of a chapter's non-blank lines that may sit inside its code cells: chapters are mostly prose."""

CODE_SHARE_PENDING: set = set()
"""Chapters still being thinned below :data:`CODE_SHARE_MAX` (empty is the goal)."""


LINE = 80
"""The width lines are counted in: the book's code box (every shown code line fits it, tests/book/test_book.py)."""


def code_share(text: str) -> tuple[int, int]:
    """``(code, other)`` in lines of :data:`LINE` characters: non-blank lines inside ```` ```{code-cell} ````
    blocks (their option and metadata lines included, the fences themselves not) and non-blank lines outside
    them (front matter included), a line of ``n`` characters counting ``ceil(n / LINE)``. Prose is wrapped at
    100 columns in the sources and code at 80, so counting raw lines would weigh the two differently."""
    code = other = 0
    inside = False
    for line in text.splitlines():
        s = line.strip()
        if not inside and s.startswith("```{code-cell}"):
            inside = True
        elif inside and s == "```":
            inside = False
        elif s:
            n = max(1, math.ceil(len(line.rstrip()) / LINE))
            code, other = (code + n, other) if inside else (code, other + n)
    return code, other


def test_code_share_counts_the_cells_lines_against_the_rest():
    text = "# title\n\nprose\n\n```{code-cell}\n:tags: [parameters]\n\nx = 1\n```\n\n```python\nnot a cell\n```\n"
    assert code_share(text) == (2, 5)  # the tag and x = 1; title, prose and the plain code block
    assert code_share("p" * 100 + "\n```{code-cell}\nx = 1\n```\n") == (1, 2)  # a 100-character line is two


def test_every_chapter_is_mostly_prose():
    over = []
    for name in runner.read_index(runner.NOTEBOOKS_DIR / runner.INDEX_NAME):
        code, other = code_share(runner.source_path(runner.NOTEBOOKS_DIR, name).read_text(encoding="utf-8"))
        share = code / (code + other)
        if name in CODE_SHARE_PENDING:
            continue
        if share > CODE_SHARE_MAX:
            over.append(f"{name}: {code} of {code + other} lines are code ({100 * share:.0f} %)")
    assert not over, "chapters over {:.0f} % code lines: ".format(100 * CODE_SHARE_MAX) + "; ".join(over)


STALE_WORDS = re.compile(r"\b(planned|pending)\b", re.IGNORECASE)
"""Wording that says a chapter or its claims are still to come."""


def test_no_chapter_calls_itself_or_another_chapter_planned_or_pending():
    """Every chapter of the index exists and scores its claims: none is "planned", no claim "stays pending"."""
    stale = []
    for name in runner.read_index(runner.NOTEBOOKS_DIR / runner.INDEX_NAME):
        text = runner.source_path(runner.NOTEBOOKS_DIR, name).read_text(encoding="utf-8")
        stale += [f"{name}, line {i + 1}: {line.strip()[:60]}" for i, line in enumerate(text.splitlines())
                  if STALE_WORDS.search(line)]
    assert not stale, "stale wording: " + "; ".join(stale)


def test_a_chapters_parameters_cell_is_read_by_papermills_own_parser():
    declared = chapter.declared_parameters(chapter.source_path(runner.NOTEBOOKS_DIR, "fig15_pressure_reduction"))
    assert {"quick", "results_dir", "seed", "trials"} <= set(declared)
    assert declared["quick"]["default"] == "False"
