# The two commands of the README: `make book` and `make test`. Both create .venv with the
# pinned requirements on first use, so a fresh machine needs nothing but Python 3.11.
SHELL := /bin/bash
PYTHON ?= python3.11
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed
# The axe-core the accessibility audits run (tests/book/builtsite.py: axe_js), installed from
# the npm registry into the venv, so the tests read it offline. Not the axe bundled in
# axe-playwright-python (4.12.1), whose colour-contrast rule is 3-4 times slower (its Color
# class; fixed upstream, dequelabs/axe-core PR #5323).
AXE_CORE := 4.14.1
AXE_JS := $(VENV)/axe/node_modules/axe-core/axe.min.js
# Sphinx: warnings are errors (-W), every reference must resolve (-n), and all problems are
# reported before failing (--keep-going). A crashing cell is an error, so it fails too.
JB_FLAGS := -W -n --keep-going
JOBS ?= 2

.PHONY: book test lint clean clean-notebooks check-notebooks record-notebooks lab bench venv pdf

venv: $(STAMP) $(AXE_JS)

# The requirements are installed by uv, the installer pinned here: it resolves, unpacks and
# byte-compiles them in parallel (19 s with its cache, where pip took 78 s). Compiled at
# install, since a process run with PYTHONDONTWRITEBYTECODE (as CI's are) would otherwise
# compile every module it imports, each time.
UV := uv==0.13.15

$(STAMP): requirements.txt pyproject.toml
	@command -v $(PYTHON) >/dev/null 2>&1 || { echo "need $(PYTHON) (set PYTHON=...)"; exit 1; }
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet $(UV)
	$(VENV)/bin/uv pip install --quiet --compile-bytecode --python $(PY) -r requirements.txt
	touch $(STAMP)

# axe-core $(AXE_CORE) (above), reinstalled when the Makefile (its version) changes
$(AXE_JS): Makefile
	@command -v npm >/dev/null 2>&1 || { echo "need npm (Node.js) to install axe-core"; exit 1; }
	npm install --silent --no-save --no-audit --no-fund --prefix $(VENV)/axe axe-core@$(AXE_CORE)
	touch $(AXE_JS)

# the notebooks are executed two at a time into _build/.jupyter_cache (bookkit.execute),
# then the HTML is built from that cache
book: $(STAMP)
	$(PY) -m bookkit.execute .
	$(VENV)/bin/jupyter-book build . --builder html $(JB_FLAGS)

test: $(STAMP) $(AXE_JS)
	$(PY) -m pytest -n $(JOBS) --dist loadfile --no-loadscope-reorder -rfEs --durations=15 $(PYTEST_ARGS)

lint: $(STAMP)
	$(VENV)/bin/ruff check .

check-notebooks: $(STAMP)
	$(PY) -m bookkit.notebooks --check book

clean-notebooks: $(STAMP)
	$(PY) -m bookkit.notebooks book

# re-run notebooks and store them, recording the outputs of nbval-check-output cells
record-notebooks: $(STAMP)
	$(PY) -m bookkit.notebooks --execute $(or $(NB),book)

# JupyterLab with jupyterlab-myst (MyST directives render as in the book), pinned in
# requirements-lab.txt, which the CI venv does not install
lab: $(STAMP)
	$(VENV)/bin/uv pip install --quiet --python $(PY) -r requirements-lab.txt
	$(VENV)/bin/jupyter lab book/

# one table: clean build, rebuilds, make test, slowest notebooks, package ratios
# (BENCH_ARGS=--record writes it into benchmarks/README.md)
bench: $(STAMP)
	$(PY) benchmarks/bench_build.py $(BENCH_ARGS)

clean:
	rm -rf _build

# the student edition in _student/: exercise solutions removed, answer cells with checkers
# added, HTML built with the same flags; other values e.g. STUDENT_ARGS="--set 5.3:eps=0.2".
# With ROSTER=roster.csv (and SECRET=file or $$BOOKKIT_COURSE_SECRET) every student also
# gets their own numbers: _student/students/<id>/, table _student/variants.csv
.PHONY: student grade
student: $(STAMP)
	$(PY) -m $(if $(ROSTER),bookkit.grading.handout --roster "$(ROSTER)" $(if $(SECRET),\
	--secret-file "$(SECRET)"),bookkit.student) --jb-flags="$(JB_FLAGS)" $(STUDENT_ARGS)

# grade the notebooks handed in: make grade SUBMISSIONS=folder ROSTER=roster.csv
# [SECRET=file] [GRADES=_grades] [GRADE_ARGS="--scheduler tcp://host:8786"]
grade: $(STAMP)
	@test -n "$(SUBMISSIONS)" -a -n "$(ROSTER)" || { echo "usage: make grade \
	SUBMISSIONS=folder ROSTER=roster.csv [SECRET=file] [GRADES=_grades]"; exit 2; }
	$(PY) -m bookkit.grading "$(SUBMISSIONS)" --roster "$(ROSTER)" $(if $(SECRET),\
	--secret-file "$(SECRET)") --out "$(or $(GRADES),_grades)" $(GRADE_ARGS)

# the book and the student edition as one PDF each (_build/pdf/book.pdf, _student/_build/pdf/
# book.pdf): a single-page build from the execution caches of `make book` / `make student`,
# printed by Debian's Chromium (bookkit.pdf); run those two first
pdf: $(STAMP)
	$(PY) -m bookkit.pdf . $(if $(wildcard _student/_config.yml),_student) --jb-flags="$(JB_FLAGS)"
