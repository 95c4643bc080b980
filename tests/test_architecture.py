"""The package's architecture: no module reaches into another's underscore names; classes and modules stay small.

Scans the source of ``softgrasp/`` with :mod:`ast` (nothing is imported). A name
that starts with one underscore is private to the object or module that defines it:
``self._x`` and ``cls._x`` are fine, ``module._x``, ``other._x`` and
``from module import _x`` are not (dunder names such as ``__name__`` are public).
"""

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "softgrasp"
MAX_CLASS_LINES = 200
MAX_MODULE_LINES = 450

SIZE_CHECKED = tuple(sorted(p.relative_to(PACKAGE).as_posix() for p in PACKAGE.rglob("*.py")))
"""Every module of the package is held to the size limits (paths under softgrasp/)."""

PRIVATE_ACCESS_EXCEPTIONS = {}
"""Modules allowed to use other modules' underscore names for now (path: why); empty is the goal."""


def _modules():
    return sorted(p.relative_to(PACKAGE).as_posix() for p in PACKAGE.rglob("*.py"))


def _private(name: str) -> bool:
    return name.startswith("_") and not (name.startswith("__") and name.endswith("__"))


def private_uses(source: str) -> list[str]:
    """Each use of another object's or module's underscore name in ``source``, as ``"line N: text"``."""
    found = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.ImportFrom):
            names = [a.name for a in node.names if _private(a.name)]
            parts = [p for p in (node.module or "").split(".") if _private(p)]
            found += [f"line {node.lineno}: from {node.module} import {n}" for n in names + parts]
        elif isinstance(node, ast.Import):
            found += [f"line {node.lineno}: import {a.name}" for a in node.names
                      if any(_private(p) for p in a.name.split("."))]
        elif isinstance(node, ast.Attribute) and _private(node.attr):
            owner = node.value
            if isinstance(owner, ast.Name) and owner.id in ("self", "cls"):
                continue
            found.append(f"line {node.lineno}: {ast.unparse(node)}")
    return found


def test_the_scan_finds_what_it_should():
    bad = "from softgrasp.results import _jsonable\nimport softgrasp._x\nm._fmt(1)\nself.base._energy(2)\nsuper()._a\n"
    assert len(private_uses(bad)) == 5
    good = "self._x = 1\ncls._y()\nx.__name__\nfrom softgrasp.results import jsonable\n"
    assert private_uses(good) == []


@pytest.mark.parametrize("module", _modules())
def test_no_module_uses_another_modules_underscore_names(module):
    if module in PRIVATE_ACCESS_EXCEPTIONS:
        pytest.skip(f"known exception: {PRIVATE_ACCESS_EXCEPTIONS[module]}")
    uses = private_uses((PACKAGE / module).read_text(encoding="utf-8"))
    assert not uses, f"softgrasp/{module} uses underscore names of other objects: " + "; ".join(uses)


@pytest.mark.parametrize("module", SIZE_CHECKED)
def test_modules_and_classes_stay_small(module):
    source = (PACKAGE / module).read_text(encoding="utf-8")
    n = len(source.splitlines())
    assert n <= MAX_MODULE_LINES, f"softgrasp/{module} has {n} lines, more than {MAX_MODULE_LINES}"
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.ClassDef):
            first = min([node.lineno] + [d.lineno for d in node.decorator_list])
            size = node.end_lineno - first + 1
            assert size <= MAX_CLASS_LINES, (f"class {node.name} of softgrasp/{module} has {size} lines, "
                                             f"more than {MAX_CLASS_LINES}")
