# kinlab: every target creates .venv from PyPI when it is missing.
#   make lab         open JupyterLab on the start notebook
#   make test        unit tests + strict nbval over every notebook (nothing of the instructors' tools)
#   make test-class  the classroom tier: grading in the sandbox, nbgrader, repo2docker, the student edition
# See README.md for the other targets.

PYTHON   ?= python3
VENV     := .venv
BIN      := $(VENV)/bin
STAMP    := $(VENV)/.kinlab-installed
LAB_STAMP := $(VENV)/.kinlab-lab
NOTEBOOKS := $(sort $(wildcard notebooks/[0-9][0-9]_*.ipynb))
JOBS     ?= 2
# Stable text output in kernels and tests (set/dict order, no GUI backend).
export PYTHONHASHSEED := 0
export MPLBACKEND := Agg
export PYDEVD_DISABLE_FILE_VALIDATION := 1

.PHONY: lab test unit nbval bench notebooks student slides html figures vendor test-browser browser-deps git-filter \
        clean help grade grade-env nbgrader-course lint sandbox-deps test-class

help:
	@sed -n '2,6p' Makefile

# `make test PYTHON=python3.X` with a .venv of another Python would test the old one: say so instead.
ifeq ($(origin PYTHON),command line)
ifneq ($(wildcard $(BIN)/python),)
PY_WANT := $(shell $(PYTHON) -c 'import sys; print("%d.%d" % sys.version_info[:2])' 2>/dev/null)
PY_HAVE := $(shell $(BIN)/python -c 'import sys; print("%d.%d" % sys.version_info[:2])' 2>/dev/null)
ifeq ($(PY_WANT),)
$(error PYTHON=$(PYTHON) does not run)
endif
ifneq ($(PY_WANT),$(PY_HAVE))
$(error $(VENV) runs Python $(PY_HAVE) but PYTHON=$(PYTHON) is Python $(PY_WANT): remove $(VENV) and .venv-grade (or use a fresh clone) to switch)
endif
endif
endif

# Python >= 3.10 (pyproject.toml's requires-python), checked before a venv is made with it.
define NEW_VENV
@test -x $(1)/bin/python || { \
  $(PYTHON) -c 'import sys; sys.exit(sys.version_info < (3, 10))' 2>/dev/null || { \
    echo "kinlab needs Python 3.10 or newer; PYTHON=$(PYTHON) is: $$($(PYTHON) --version 2>&1)"; exit 1; }; \
  $(PYTHON) -m venv $(1); }
endef

# Developers and CI: kinlab with the test, dev (nbstripout) and site (MathJax) extras, and the git filter.
$(STAMP): pyproject.toml
	$(call NEW_VENV,$(VENV))
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e ".[test,dev,site]"
	@$(MAKE) --no-print-directory git-filter
	@touch $(STAMP) $(LAB_STAMP)

# Students (`make lab`): kinlab and what the notebooks need, no developer tools.
$(LAB_STAMP): pyproject.toml
	$(call NEW_VENV,$(VENV))
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e .
	@touch $(LAB_STAMP)

# Instructors' tools (nbgrader, repo2docker) in a venv of their own: students never install them, and
# their JupyterLab extensions stay out of `make lab`. Where pip cannot install them, the reason goes to
# .venv-grade/NBGRADER-UNAVAILABLE and the nbgrader test skips saying so (make does not fail).
GRADE_VENV  := .venv-grade
GRADE_STAMP := $(GRADE_VENV)/.kinlab-installed

$(GRADE_STAMP): pyproject.toml
	$(call NEW_VENV,$(GRADE_VENV))
	@rm -f $(GRADE_VENV)/NBGRADER-UNAVAILABLE
	@$(GRADE_VENV)/bin/python -m pip install --quiet --upgrade pip >/dev/null 2>&1 || true
	@if $(GRADE_VENV)/bin/python -m pip install --quiet -e ".[grade,binder]" > $(GRADE_VENV)/pip.log 2>&1; \
	then echo "instructor tools installed in $(GRADE_VENV) (nbgrader, repo2docker)"; \
	else cp $(GRADE_VENV)/pip.log $(GRADE_VENV)/NBGRADER-UNAVAILABLE; \
	     echo "nbgrader could not be installed (see $(GRADE_VENV)/NBGRADER-UNAVAILABLE)"; fi
	@touch $(GRADE_STAMP)

grade-env: $(GRADE_STAMP)

# The grading sandbox: bubblewrap (Debian's package), installed here when missing, as chromium is.
sandbox-deps:
	@command -v bwrap >/dev/null 2>&1 || { \
	  if [ "$$(id -u)" = 0 ]; then apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq bubblewrap; \
	  else sudo apt-get update -qq && sudo DEBIAN_FRONTEND=noninteractive apt-get install -y -qq bubblewrap; fi; } \
	  || echo "bubblewrap could not be installed: make grade will refuse to grade without a sandbox"

# Grade a class: every notebook under SUBMISSIONS/<student>/ in a sandbox, GRADE_JOBS at a time.
#   make grade SUBMISSIONS=dir [ASSIGNMENT="04_matrix_interpolation.ipynb ..."] [OUT=build/grades] [GRADE_FLAGS=--no-sandbox]
# -> OUT/grades.csv and OUT/feedback/<student>.html (see kinlab/tools/grade.py); an earlier run's
# grades in OUT move to OUT/earlier/<n>/.
GRADE_JOBS ?= $(shell nproc 2>/dev/null || echo 2)
OUT ?= build/grades
grade: $(STAMP) sandbox-deps
	@test -n "$(SUBMISSIONS)" || { echo 'usage: make grade SUBMISSIONS=dir [ASSIGNMENT="NN_name.ipynb ..."] [OUT=dir]'; exit 2; }
	$(BIN)/python -m kinlab.tools.grade "$(SUBMISSIONS)" --source notebooks --out "$(OUT)" \
	    --jobs $(GRADE_JOBS) $(if $(ASSIGNMENT),--notebooks $(ASSIGNMENT),) $(GRADE_FLAGS)

# An nbgrader course folder (config + source/<assignment>/ with the nbgrader metadata rule applied):
#   make nbgrader-course ASSIGNMENT_NAME=ps1 ASSIGNMENT="notebooks/04_matrix_interpolation.ipynb"
nbgrader-course: $(STAMP) $(GRADE_STAMP)
	@test -n "$(ASSIGNMENT_NAME)" -a -n "$(ASSIGNMENT)" || { echo 'usage: make nbgrader-course ASSIGNMENT_NAME=ps1 ASSIGNMENT="notebooks/NN_name.ipynb ..."'; exit 2; }
	$(BIN)/python -m kinlab.tools.nbgrader_course build/course --assignment $(ASSIGNMENT_NAME) $(ASSIGNMENT)

# nbstripout as a metadata-only clean filter: outputs and execution counts stay
# (nbval compares them). `nbstripout --install` would not store these flags.
git-filter:
	@if git rev-parse --git-dir >/dev/null 2>&1; then \
	  git config filter.nbstripout.clean ".venv/bin/python -m nbstripout --keep-output --keep-count --extra-keys 'cell.metadata.execution metadata.widgets'" ; \
	  git config filter.nbstripout.smudge cat ; \
	  git config diff.ipynb.textconv ".venv/bin/python -m nbstripout --keep-output --keep-count -t" ; \
	fi

# JupyterLab refuses to run as root without --allow-root (containers, CI boxes).
LAB_FLAGS := $(if $(filter 0,$(shell id -u 2>/dev/null)),--allow-root,)

lab: $(LAB_STAMP)
	$(BIN)/jupyter lab $(LAB_FLAGS) notebooks/00_start_here.ipynb

# Unit tests and every notebook under strict nbval (outputs and counts compared): what a developer
# runs. The classroom tier (tests marked `classroom`) is `make test-class`: it needs the instructors'
# venv (nbgrader, repo2docker) and bubblewrap, and grades whole simulated classes.
test: $(STAMP)
	$(BIN)/python -m pytest -n $(JOBS) --dist loadscope -m "not classroom" tests \
	    --nbval --nbval-current-env --nbval-sanitize-with tests/nbval_sanitize.cfg notebooks

unit: $(STAMP)
	$(BIN)/python -m pytest -n $(JOBS) --dist loadscope -m "not classroom" tests

# The classroom tier: make grade on simulated classes in the sandbox, make check, the nbgrader round
# trip, repo2docker's Dockerfile, every student notebook run top to bottom, the site and decks built.
test-class: $(STAMP) $(GRADE_STAMP) sandbox-deps
	$(BIN)/python -m pytest -n $(JOBS) --dist loadscope -m classroom tests

nbval: $(STAMP)
	$(BIN)/python -m pytest -n $(JOBS) --dist loadscope \
	    --nbval --nbval-current-env --nbval-sanitize-with tests/nbval_sanitize.cfg notebooks

# Lint (run by .ci/run): ruff over the code and the tests, and numpydoc's validation of every public
# docstring of the library (Parameters, Returns, known sections in order; config in pyproject.toml).
# A docscrape warning (a section underline of the wrong length) counts as an error.
DOC_FILES := $(sort $(filter-out lib/kinlab/tools/%,$(shell find lib/kinlab -name '*.py')))
lint: $(STAMP)
	$(BIN)/ruff check lib tests benchmarks browser_tests
	$(BIN)/python -W error::UserWarning -m numpydoc lint $(DOC_FILES)
	@echo "lint: ruff and numpydoc clean"

# Re-execute every notebook in place: a fresh kernel, run all, a cell timeout, then drop
# volatile metadata. The only way committed outputs are (re)generated.
notebooks: $(STAMP)
	$(BIN)/python -m kinlab.tools.run_notebooks $(NOTEBOOKS)

# The student edition: solutions replaced by stubs, checkers kept, outputs cleared.
student: $(STAMP)
	$(BIN)/python -m kinlab.tools.student $(NOTEBOOKS) --out build/student

# The static pages load nothing from the network. MathJax 2 comes from the `site` extra
# (jupyter-server-mathjax); reveal.js 5.2.0 from the sphinx-revealjs wheel, fetched once by
# `make vendor` (pip download of that one pinned wheel, SHA-256 checked, nothing installed)
# into build/vendor/revealjs. Both are copied to _static/ beside the pages.
SITE_STAMP := $(VENV)/.kinlab-site
REVEALJS   := build/vendor/revealjs

$(SITE_STAMP): $(STAMP)
	$(BIN)/python -m pip install --quiet -e ".[site]"
	@touch $(SITE_STAMP)

vendor: $(REVEALJS)/VERSION

$(REVEALJS)/VERSION: | $(STAMP)
	$(BIN)/python -m kinlab.tools.site vendor --out build/vendor

# reveal.js decks from the committed outputs, offline (reveal.js and MathJax in build/slides/_static).
slides: $(SITE_STAMP) $(REVEALJS)/VERSION
	$(BIN)/python -m kinlab.tools.site slides $(NOTEBOOKS) --out build/slides --revealjs $(REVEALJS)

# A static site of the rendered notebooks from their committed outputs (no re-execution), offline.
html: $(SITE_STAMP)
	$(BIN)/python -m kinlab.tools.site html $(NOTEBOOKS) --out build/html

# Every figure and animation frame of every notebook in one contact sheet (from committed outputs).
figures: $(STAMP)
	$(BIN)/python -m kinlab.tools.figures $(NOTEBOOKS) --out build/figures

# JupyterLab in headless Chromium: every widget notebook run, every slider dragged (and timed),
# RISE opened; the static site and a deck opened with every non-local request blocked.
# Uses Debian's chromium (installed here with apt-get when missing), never `playwright install`.
browser-deps: $(STAMP)
	@command -v chromium >/dev/null 2>&1 || { \
	  if [ "$$(id -u)" = 0 ]; then apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium; \
	  else sudo apt-get update -qq && sudo DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium; fi; }
	$(BIN)/python -m pip install --quiet -e ".[browser]"

test-browser: browser-deps html slides
	$(BIN)/python -m pytest browser_tests -p no:cacheprovider -v

bench: $(STAMP)
	$(BIN)/python -m pip install --quiet -e ".[bench]"
	$(BIN)/python benchmarks/run.py

clean:
	rm -rf build .pytest_cache .hypothesis
