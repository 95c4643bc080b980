# softgrasp: the two commands of the README, and their parts.
#
#   make book   virtual environment + pinned dependencies, vendored browser assets, every
#               notebook executed with full settings, the book in book/_build/html/
#   make test   virtual environment + pinned dependencies, the whole test suite (with the
#               browser tests, which need Debian's chromium: .ci/run installs it)
#   make lab    JupyterLab on the chapters, which open as notebooks (jupytext), widgets live
#   make clean  remove everything the two commands generate (except .venv and data/results)
#
# Works on a fresh clone: the venv is created with $(PYTHON) if missing, and the install
# is redone only when environment.txt or pyproject.toml change (a stamp file in the venv).

PYTHON ?= python3
VENV   ?= .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.softgrasp-installed
VENDOR := book/_static/vendor
PIP    := $(BIN)/python -m pip --disable-pip-version-check
# JupyterLab opens .md chapters as notebooks (jupytext's viewer), set inside the venv only.
LABCONFIG := $(VENV)/etc/jupyter/labconfig/default_setting_overrides.json

.PHONY: book test clean install vendor notebooks html lab

book: html

test: install
	$(BIN)/python -m pytest

install: $(STAMP)

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)

$(STAMP): environment.txt pyproject.toml | $(BIN)/python
	$(PIP) install -r environment.txt
	$(PIP) install --no-deps -e .
	$(BIN)/jupytext-config --settings-file $(LABCONFIG) set-default-viewer markdown myst
	touch $@

# MathJax, RequireJS, the ipywidgets embed manager and plotly.js, served by the book itself (npm pack).
vendor: install
	$(BIN)/python book/_ext/softgrasp_offline.py vendor $(VENDOR)

# Every notebook of notebooks/index.txt, full settings; also writes book/_toc.yml.
notebooks: install
	$(BIN)/softgrasp run-notebooks

# Built from scratch each time: no stale page or asset of an earlier build survives in _build.
html: vendor notebooks
	rm -rf book/_build
	$(BIN)/jupyter-book build -W -n --keep-going book/
	@echo "The book: book/_build/html/index.html"

# Any chapter live: open notebooks/<stem>.md from the file browser and run it top to bottom.
lab: install
	$(BIN)/jupyter lab $(if $(filter 0,$(shell id -u)),--allow-root) notebooks/

clean:
	rm -rf book/_build book/notebooks book/_toc.yml $(VENDOR) build
