"""The package's architecture, read from its source with :mod:`ast` (nothing is imported).

- **Floors.** Dependencies flow one way, from the foundations up: :data:`FLOORS` assigns every
  module a floor; a module imports only modules of its floor or below, and the import graph has
  no circle.
- **No import inside a function** of a package module (no lazy import to dodge a circle).
- **Underscore names are private** to the object or module that defines them: ``self._x`` and
  ``cls._x`` are fine, ``module._x``, ``other._x`` and ``from module import _x`` are not.
- **One definition of each constant**: an UPPER_CASE name is assigned at module level in one module.
- **Docstrings**: every public function and method that takes parameters documents them in a
  numpydoc ``Parameters`` section.
- **Sizes**: no class over 200 lines, no module over 400.
- **Tests mirror the package**: every module is imported by a test in the folder of its
  subpackage (``tests/finger/`` for ``softgrasp/finger/``; ``tests/`` for the foundations).
"""

import ast
from collections import defaultdict
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "softgrasp"
TESTS = ROOT / "tests"
MAX_CLASS_LINES = 200
MAX_MODULE_LINES = 400

FLOORS = {
    "softgrasp.validate": 0, "softgrasp.paper": 0, "softgrasp.verdict": 0, "softgrasp.parallel": 0,
    "softgrasp.store": 0, "softgrasp.ranges": 0, "softgrasp.fingerprint": 0,
    "softgrasp.finger": 1, "softgrasp.grasp": 1,
    "softgrasp.fem": 2, "softgrasp.rig": 2,
    "softgrasp.studies": 3,
    "softgrasp.viz": 4,
    "softgrasp.explore": 5, "softgrasp.book": 5,
    "softgrasp.cli": 6,
    "softgrasp": 7, "softgrasp.__main__": 7,
}
"""The floor of each foundation module and subpackage (its modules share it): the one-way order."""

DOCSTRINGS_PENDING: set = set()
"""Modules whose public functions are still being given numpydoc Parameters sections (empty is the goal)."""

TWINS_PENDING: set = set()
"""Constants of the 2D and the 3D finite-element models being folded into one definition (empty is the goal)."""

SIZE_PENDING = set()
"""Modules still being split below the size limit (empty is the goal)."""


def modules() -> dict[str, Path]:
    """Every module of the package by dotted name (``softgrasp.finger.model``; packages by their name)."""
    out = {}
    for p in sorted(PACKAGE.rglob("*.py")):
        parts = p.relative_to(ROOT).with_suffix("").parts
        name = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
        out[name] = p
    return out


MODULES = modules()


def floor(name: str) -> int:
    """The floor of a dotted module name: its own entry, or its subpackage's."""
    for key in sorted(FLOORS, key=len, reverse=True):
        if name == key or name.startswith(key + "."):
            return FLOORS[key]
    raise KeyError(f"{name} has no floor in FLOORS")


def resolve(node: ast.ImportFrom | ast.Import, here: str) -> list[str]:
    """The package modules an import statement of module ``here`` brings in."""
    out = []
    if isinstance(node, ast.Import):
        names = [a.name for a in node.names]
    else:
        base = node.module or ""
        if node.level:
            pkg = here.split(".")[: len(here.split(".")) - node.level + (1 if MODULES[here].name == "__init__.py" else 0)]
            base = ".".join(pkg + ([base] if base else []))
        names = [f"{base}.{a.name}" if f"{base}.{a.name}" in MODULES else base for a in node.names]
    for n in names:
        while n and n not in MODULES:
            n = n.rpartition(".")[0]
        if n.startswith("softgrasp"):
            out.append(n)
    return out


def imports(name: str) -> list[tuple[int, str, bool]]:
    """``(line, imported module, inside a function)`` for every package import of module ``name``."""
    tree = ast.parse(MODULES[name].read_text(encoding="utf-8"))
    out = []

    def walk(node, in_function):
        for child in ast.iter_child_nodes(node):
            inner = in_function or isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef))
            if isinstance(child, (ast.Import, ast.ImportFrom)):
                out.extend((child.lineno, m, in_function) for m in resolve(child, name))
            walk(child, inner)

    walk(tree, False)
    return out


GRAPH = {name: sorted({m for _, m, _ in imports(name) if m != name}) for name in MODULES}


def circles(graph: dict[str, list[str]]) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan)."""
    index, low, stack, on, out, counter = {}, {}, [], set(), [], [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in graph.get(v, ()):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in graph:
        if v not in index:
            visit(v)
    return out


def test_the_circle_finder_finds_circles():
    assert circles({"a": ["b"], "b": ["a"], "c": ["a"]}) == [["a", "b"]]
    assert circles({"a": ["b"], "b": [], "c": ["a"]}) == []


def test_no_circles():
    assert circles(GRAPH) == [], f"import circles: {circles(GRAPH)}"


def test_every_module_has_a_floor():
    for name in MODULES:
        floor(name)


@pytest.mark.parametrize("name", sorted(MODULES))
def test_no_import_from_a_floor_above(name):
    up = [f"line {line}: {m} (floor {floor(m)})" for line, m, _ in imports(name) if floor(m) > floor(name)]
    assert not up, f"{name} (floor {floor(name)}) imports from above: " + "; ".join(up)


@pytest.mark.parametrize("name", sorted(MODULES))
def test_no_package_import_inside_a_function(name):
    lazy = [f"line {line}: {m}" for line, m, inside in imports(name) if inside]
    assert not lazy, f"{name} imports package modules inside functions: " + "; ".join(lazy)


# ----------------------------------------------------------------------------- private names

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
    bad = "from softgrasp.book.results import _jsonable\nimport softgrasp._x\nm._fmt(1)\nself.base._energy(2)\nsuper()._a\n"
    assert len(private_uses(bad)) == 5
    good = "self._x = 1\ncls._y()\nx.__name__\nfrom softgrasp.store import jsonable\n"
    assert private_uses(good) == []


@pytest.mark.parametrize("name", sorted(MODULES))
def test_no_module_uses_another_modules_underscore_names(name):
    uses = private_uses(MODULES[name].read_text(encoding="utf-8"))
    assert not uses, f"{name} uses underscore names of other objects: " + "; ".join(uses)


# ----------------------------------------------------------------------------- constants, docstrings, sizes

def constants(name: str) -> list[tuple[str, int]]:
    """Module-level UPPER_CASE assignments of module ``name``: ``(constant, line)``."""
    out = []
    for node in ast.parse(MODULES[name].read_text(encoding="utf-8")).body:
        targets = node.targets if isinstance(node, ast.Assign) else [node.target] if isinstance(node, ast.AnnAssign) else []
        for t in targets:
            for n in ([t] if isinstance(t, ast.Name) else getattr(t, "elts", [])):
                if isinstance(n, ast.Name) and n.id.isupper() and not n.id.startswith("_"):
                    out.append((n.id, node.lineno))
    return out


def test_each_constant_is_defined_once():
    where = defaultdict(list)
    for name in MODULES:
        for const, line in constants(name):
            where[const].append(f"{name}:{line}")
    twice = {c: w for c, w in where.items() if len(w) > 1 and c not in TWINS_PENDING}
    assert not twice, f"constants defined more than once: {twice}"


def public_functions(name: str):
    """``(qualified name, node)`` of every public module-level function and public method of a public class."""
    tree = ast.parse(MODULES[name].read_text(encoding="utf-8"))
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)) and not node.name.startswith("_"):
            yield node.name, node
        elif isinstance(node, ast.ClassDef) and not node.name.startswith("_"):
            for item in node.body:
                if isinstance(item, (ast.FunctionDef, ast.AsyncFunctionDef)) and not item.name.startswith("_"):
                    if any(isinstance(d, ast.Name) and d.id == "property" for d in item.decorator_list):
                        continue
                    yield f"{node.name}.{item.name}", item


def takes_parameters(node) -> bool:
    a = node.args
    names = [x.arg for x in a.posonlyargs + a.args + a.kwonlyargs] + ([a.vararg.arg] if a.vararg else []) + (
        [a.kwarg.arg] if a.kwarg else [])
    return any(n not in ("self", "cls") for n in names)


def has_parameters_section(doc: str | None) -> bool:
    lines = [ln.strip() for ln in (doc or "").splitlines()]
    return any(a == "Parameters" and set(b) == {"-"} for a, b in zip(lines, lines[1:]))


def test_the_docstring_check_reads_numpydoc():
    assert has_parameters_section("Do it.\n\n    Parameters\n    ----------\n    x : float\n")
    assert not has_parameters_section("Do it with ``x`` (m).")


@pytest.mark.parametrize("name", sorted(MODULES))
def test_public_functions_document_their_parameters(name):
    if name in DOCSTRINGS_PENDING:
        pytest.xfail("numpydoc Parameters sections pending")
    missing = [q for q, node in public_functions(name)
               if takes_parameters(node) and not has_parameters_section(ast.get_docstring(node))]
    assert not missing, f"{name}: no numpydoc Parameters section in {', '.join(missing)}"


@pytest.mark.parametrize("name", sorted(MODULES))
def test_modules_and_classes_stay_small(name):
    if name in SIZE_PENDING:
        pytest.xfail("being split below the size limit")
    source = MODULES[name].read_text(encoding="utf-8")
    n = len(source.splitlines())
    assert n <= MAX_MODULE_LINES, f"{name} has {n} lines, more than {MAX_MODULE_LINES}"
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.ClassDef):
            first = min([node.lineno] + [d.lineno for d in node.decorator_list])
            size = node.end_lineno - first + 1
            assert size <= MAX_CLASS_LINES, f"class {node.name} of {name} has {size} lines, more than {MAX_CLASS_LINES}"


# ----------------------------------------------------------------------------- tests mirror the package

def modules_imported_by_tests(folder: Path) -> set[str]:
    """The package modules the test files directly in ``folder`` import."""
    out = set()
    for p in folder.glob("test_*.py"):
        for node in ast.walk(ast.parse(p.read_text(encoding="utf-8"))):
            if isinstance(node, ast.ImportFrom) and (node.module or "").startswith("softgrasp"):
                out |= {f"{node.module}.{a.name}" if f"{node.module}.{a.name}" in MODULES else node.module
                        for a in node.names}
            elif isinstance(node, ast.Import):
                out |= {a.name for a in node.names if a.name.startswith("softgrasp")}
    return out


def test_every_module_has_direct_tests_where_its_subpackage_is_tested():
    missing = []
    for name in MODULES:
        parts = name.split(".")
        if name in ("softgrasp", "softgrasp.__main__") or (len(parts) == 2 and (PACKAGE / parts[1]).is_dir()):
            continue  # the package and the subpackages' __init__ hold no code
        folder = TESTS / parts[1] if len(parts) > 2 else TESTS
        if name not in modules_imported_by_tests(folder):
            missing.append(f"{name} (no test in {folder.relative_to(ROOT)}/ imports it)")
    assert not missing, "modules without direct tests: " + "; ".join(missing)
