"""Keep the built book offline: vendor its browser assets, and refuse any network load.

The book must render with no network at all. Three things make that so:

1. :func:`vendor` fetches MathJax 3, RequireJS, the ipywidgets embed manager
   (``@jupyter-widgets/html-manager``, the 1.0.x line that ipywidgets 8 renders
   with) and plotly.js (``plotly.js-dist-min``, for the static grasp explorer)
   with ``npm pack`` from the npm registry, checks each tarball against
   the sha512 pinned in :data:`PACKAGES`, and unpacks the files a page needs
   into ``book/_static/vendor/`` (gitignored). ``_config.yml`` points
   ``mathjax_path`` and MyST-NB's ``nb_ipywidgets_js`` at them.
2. As a Sphinx extension (``sphinx.local_extensions`` in ``_config.yml``) it
   refuses to build when a vendored file that the configuration names is
   missing, and keeps the vendored files out of ``html_js_files`` /
   ``html_css_files`` (jupyter-book adds every ``.js`` and ``.css`` under
   ``_static`` to every page, which would load all of MathJax's components).
3. After an HTML build it runs :func:`scan` over every generated ``.html``,
   ``.js`` and ``.css`` file and fails the build if any of them loads from the
   network: an ``http(s)://`` or protocol-relative URL in the ``src``/``href``
   of a script, link, img, iframe (or other embedded-media tag), a script
   ``.src =`` assignment, or a CSS ``@import``/``url()``. Plain ``<a href>``
   links are fine; so are URLs inside comments.

The widget manager would still fall back to a CDN for a *third-party* widget
module that it does not bundle; softgrasp's notebooks use only the standard
ipywidgets controls, which it bundles.

Command line (run from anywhere)::

    python book/_ext/softgrasp_offline.py vendor [DEST]   # default book/_static/vendor
    python book/_ext/softgrasp_offline.py check HTML_DIR  # exit 1 listing every network load
"""

from __future__ import annotations

import base64
import hashlib
import json
import os
import re
import shutil
import subprocess
import sys
import tarfile
import tempfile
from pathlib import Path

BOOK_DIR = Path(__file__).resolve().parents[1]
VENDOR_DIR = BOOK_DIR / "_static" / "vendor"
VENDOR_PREFIX = "vendor/"

#: vendor folder -> (npm package, version, sha512 integrity of its tarball, paths kept from it)
PACKAGES = {
    "mathjax": ("mathjax", "3.2.2",
                "sha512-Bt+SSVU8eBG27zChVewOicYs7Xsdt40qm4+UpHyX7k0/O9NliPc+x77k1/FEsPsjKPZGJvtRZM1vO+geW0OhGw==",
                ("es5", "LICENSE", "package.json")),
    "requirejs": ("requirejs", "2.3.8",
                  "sha512-7/cTSLOdYkNBNJcDMWf+luFvMriVm7eYxp4BcFCsAX0wF421Vyce5SXP17c+Jd5otXKGNehIonFlyQXSowL6Mw==",
                  ("require.js", "package.json")),
    "html-manager": ("@jupyter-widgets/html-manager", "1.0.15",
                     "sha512-5thBIV6ymNgmPVOHvzx+gGy8ZSKmSazhtGw4/c4xJDVzRhG9PTeQsRjF3FUTopvFi//SABeNz1yp47bCrJ3CQA==",
                     ("dist", "package.json")),
    # The static grasp explorer (notebooks/explore_grasp.md) draws with plotly.js.
    "plotly": ("plotly.js-dist-min", "4.1.2",
               "sha512-VSmS9KVNun16S8qFYYp9LlL/XBby4ueeGqB+K9AqRCVsup8dSpGULap4UyR1f2mz4pV3qjWp1sR5chwLgIKPoQ==",
               ("plotly.min.js", "LICENSE", "package.json")),
}


# --------------------------------------------------------------------------- vendoring

def _installed_version(folder: Path) -> str | None:
    try:
        return json.loads((folder / "package.json").read_text(encoding="utf-8")).get("version")
    except (OSError, ValueError):
        return None


def _sha512(path: Path) -> str:
    digest = hashlib.sha512(path.read_bytes()).digest()
    return "sha512-" + base64.b64encode(digest).decode("ascii")


def _npm_pack(spec: str, workdir: Path) -> Path:
    npm = shutil.which("npm")
    if npm is None:
        raise RuntimeError("npm is needed to vendor the book's scripts (MathJax, RequireJS, the widget "
                           "manager); install Node.js and npm")
    proc = subprocess.run([npm, "pack", "--json", "--silent", spec], cwd=workdir,
                          capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(f"npm pack {spec} failed:\n{proc.stderr.strip()}")
    return workdir / json.loads(proc.stdout)[0]["filename"]


def _unpack(tarball: Path, keep: tuple[str, ...], dest: Path) -> None:
    """Extract ``package/<keep...>`` of an npm tarball into ``dest`` (as ``dest/<keep...>``)."""
    with tarfile.open(tarball, "r:gz") as tar:
        members = []
        for m in tar.getmembers():
            rel = m.name.split("/", 1)[1] if "/" in m.name else ""
            if (m.isfile() or m.isdir()) and any(rel == k or rel.startswith(k + "/") for k in keep):
                m.name = rel
                members.append(m)
        kwargs = {"filter": "data"} if hasattr(tarfile, "data_filter") else {}
        tar.extractall(dest, members=members, **kwargs)


def npm_fetch(name: str, version: str, integrity: str, workdir) -> Path:
    """``npm pack name@version`` into ``workdir``, checked against its pinned sha512 ``integrity``."""
    tarball = _npm_pack(f"{name}@{version}", Path(workdir))
    got = _sha512(tarball)
    if got != integrity:
        raise RuntimeError(f"{name}@{version}: the registry's tarball has {got}, expected {integrity}")
    return tarball


def unpack(tarball, keep: tuple[str, ...], dest) -> None:
    """Extract ``package/<keep...>`` of an npm tarball into ``dest`` (as ``dest/<keep...>``)."""
    _unpack(Path(tarball), keep, Path(dest))


def vendor(dest=VENDOR_DIR, quiet: bool = False) -> Path:
    """Fetch the pinned packages into ``dest`` unless the right versions are already there.

    Each package is unpacked into a temporary folder and renamed into place, so
    an interrupted run never leaves a half-vendored package that looks complete.
    """
    dest = Path(dest)
    dest.mkdir(parents=True, exist_ok=True)
    for folder, (name, version, integrity, keep) in PACKAGES.items():
        target = dest / folder
        if _installed_version(target) == version:
            continue
        with tempfile.TemporaryDirectory(dir=dest, prefix=f".{folder}.") as tmp:
            tmp = Path(tmp)
            tarball = npm_fetch(name, version, integrity, tmp)
            unpacked = tmp / "unpacked"
            _unpack(tarball, keep, unpacked)
            if target.exists():
                shutil.rmtree(target)
            os.replace(unpacked, target)
        if not quiet:
            print(f"vendored {name}@{version} into {target}")
    return dest


# --------------------------------------------------------------------------- scanning

_URL = r"""\\?["']?\s*(?P<url>(?:https?:)?//[^\s"'\\)>]+)"""
_PATTERNS = (
    ("tag", re.compile(r"<(?:script|link|img|iframe|frame|embed|object|source|track|audio|video|input)\b"
                       r"[^>]*?\s(?:src|href|data|srcset|poster)\s*=\s*" + _URL, re.I)),
    ("script src", re.compile(r"\.src\s*=\s*" + _URL)),
    ("@import", re.compile(r"@import\s+(?:url\(\s*)?" + _URL, re.I)),
    ("url()", re.compile(r"url\(\s*" + _URL, re.I)),
)


def _in_comment(text: str, pos: int) -> bool:
    """Whether ``pos`` lies inside a ``/* */`` or ``<!-- -->`` comment that is open there."""
    for start, end in (("/*", "*/"), ("<!--", "-->")):
        if text.rfind(start, 0, pos) > text.rfind(end, 0, pos):
            return True
    return False


def scan(root) -> list[str]:
    """Every network load in the ``.html``, ``.js`` and ``.css`` files under ``root``.

    Returns ``"path:line: kind: snippet"`` strings; empty means the site is offline.
    """
    root = Path(root)
    found = []
    for path in sorted(p for p in root.rglob("*") if p.suffix in (".html", ".js", ".css") and p.is_file()):
        text = path.read_text(encoding="utf-8", errors="replace")
        seen = set()  # one report per URL occurrence (``@import url(...)`` matches two patterns)
        for kind, pattern in _PATTERNS:
            for m in pattern.finditer(text):
                if m.start("url") in seen or _in_comment(text, m.start()):
                    continue
                seen.add(m.start("url"))
                line = text.count("\n", 0, m.start()) + 1
                found.append(f"{path.relative_to(root)}:{line}: {kind}: {m.group(0)[:160]}")
    return found


# --------------------------------------------------------------------------- Sphinx extension

def _static_dirs(app) -> list[Path]:
    return [Path(app.confdir, p) for p in app.config.html_static_path]


def _vendored_names(config) -> list[str]:
    """The vendored files the configuration loads (MathJax, the widget scripts)."""
    names = [config.mathjax_path] + list(getattr(config, "nb_ipywidgets_js", {}) or {})
    return [n for n in names if n and n.startswith(VENDOR_PREFIX)]


def _on_config_inited(app, config) -> None:
    from sphinx.errors import ExtensionError

    config.html_js_files = [f for f in config.html_js_files if not _asset_name(f).startswith(VENDOR_PREFIX)]
    config.html_css_files = [f for f in config.html_css_files if not _asset_name(f).startswith(VENDOR_PREFIX)]
    for name in ("mathjax_path",):
        if re.match(r"(?:https?:)?//", getattr(config, name) or ""):
            raise ExtensionError(f"{name} points at the network ({getattr(config, name)}); use a vendored copy")
    for name in getattr(config, "nb_ipywidgets_js", {}) or {}:
        if re.match(r"(?:https?:)?//", name):
            raise ExtensionError(f"nb_ipywidgets_js loads {name} from the network; use a vendored copy")
    missing = [n for n in _vendored_names(config)
               if not any((d / n).is_file() for d in _static_dirs(app))]
    if missing:
        raise ExtensionError(f"the vendored scripts {', '.join(missing)} are missing from _static/; "
                             "run `python book/_ext/softgrasp_offline.py vendor` (or `make book`)")


def _asset_name(entry) -> str:
    return entry[0] if isinstance(entry, (tuple, list)) else str(entry)


def _on_build_finished(app, exception) -> None:
    from sphinx.errors import ExtensionError

    if exception is not None or app.builder is None or app.builder.format != "html":
        return
    found = scan(app.outdir)
    if found:
        listing = "\n  ".join(found[:20]) + (f"\n  ... and {len(found) - 20} more" if len(found) > 20 else "")
        raise ExtensionError(f"the built book loads {len(found)} resource(s) from the network:\n  {listing}")


#: Where the ipywidgets embed manager fetches its icon fonts: its vendored folder. The manager
#: takes its asset path from its RequireJS module's URL, which without a ``paths`` entry is
#: ``<page folder>/@jupyter-widgets/html-manager/dist/`` (404s); its icon fonts (a finished
#: progress bar's tick, say) are asked for as ``<page folder>/@jupyter-widgets/<hash>.woff2``.
#: RequireJS reads a global ``require`` object defined before it loads as its configuration;
#: this script (first on every page) defines one that maps both names to the vendored
#: ``dist`` folder, and the later asset-path hook too.
WIDGETS_ASSETS_JS = (
    "(function () { var dist = new URL((document.documentElement.dataset.content_root || '') + "
    "'_static/vendor/html-manager/dist/', window.location.href).href;"
    " window.__jupyter_widgets_assets_path__ = dist;"
    " if (typeof window.require === 'undefined') {"
    " window.require = {paths: {'@jupyter-widgets/html-manager/dist': dist.slice(0, -1),"
    " '@jupyter-widgets': dist.slice(0, -1)}}; } })();"
)


def setup(app):
    app.add_js_file(None, body=WIDGETS_ASSETS_JS, priority=1)
    # jupyter-book always passes ``comments_config`` for sphinx_comments, which _config.yml
    # leaves out (it loads hypothesis/utterances from the network); declare the value so that
    # Sphinx does not warn about an unknown override.
    if "comments_config" not in app.config:
        app.add_config_value("comments_config", {}, "html")
    app.connect("config-inited", _on_config_inited, priority=900)
    app.connect("build-finished", _on_build_finished)
    return {"version": "1.0", "parallel_read_safe": True, "parallel_write_safe": True}


# --------------------------------------------------------------------------- command line

def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if not argv or argv[0] not in ("vendor", "check") or (argv[0] == "check" and len(argv) != 2):
        sys.stderr.write("usage: softgrasp_offline.py vendor [DEST] | check HTML_DIR\n")
        return 2
    if argv[0] == "vendor":
        try:
            vendor(argv[1] if len(argv) > 1 else VENDOR_DIR)
        except RuntimeError as exc:
            sys.stderr.write(f"softgrasp_offline: error: {exc}\n")
            return 1
        return 0
    found = scan(argv[1])
    for line in found:
        print(line)
    print(f"{len(found)} network load(s) in {argv[1]}")
    return 1 if found else 0


if __name__ == "__main__":
    raise SystemExit(main())
