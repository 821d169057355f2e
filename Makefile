# kinlab: every target creates .venv from PyPI when it is missing.
#   make lab    open JupyterLab on the start notebook
#   make test   unit tests + strict nbval over every notebook
# See README.md for the other targets.

PYTHON   ?= python3
VENV     := .venv
BIN      := $(VENV)/bin
STAMP    := $(VENV)/.kinlab-installed
NOTEBOOKS := $(sort $(wildcard notebooks/[0-9][0-9]_*.ipynb))
JOBS     ?= 2
# Stable text output in kernels and tests (set/dict order, no GUI backend).
export PYTHONHASHSEED := 0
export MPLBACKEND := Agg
export PYDEVD_DISABLE_FILE_VALIDATION := 1

.PHONY: lab test unit nbval bench notebooks git-filter clean help

help:
	@sed -n '2,5p' Makefile

$(STAMP): pyproject.toml
	@test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e ".[test,dev]"
	@$(MAKE) --no-print-directory git-filter
	@touch $(STAMP)

# nbstripout as a metadata-only clean filter: outputs and execution counts stay
# (nbval compares them). `nbstripout --install` would not store these flags.
git-filter:
	@if git rev-parse --git-dir >/dev/null 2>&1; then \
	  git config filter.nbstripout.clean ".venv/bin/python -m nbstripout --keep-output --keep-count" ; \
	  git config filter.nbstripout.smudge cat ; \
	  git config diff.ipynb.textconv ".venv/bin/python -m nbstripout --keep-output --keep-count -t" ; \
	fi

lab: $(STAMP)
	$(BIN)/jupyter lab notebooks/00_start_here.ipynb

# Unit tests and every notebook under strict nbval (outputs and counts compared).
test: $(STAMP)
	$(BIN)/python -m pytest -n $(JOBS) --dist loadscope tests \
	    --nbval --nbval-current-env --nbval-sanitize-with tests/nbval_sanitize.cfg notebooks

unit: $(STAMP)
	$(BIN)/python -m pytest -n $(JOBS) --dist loadscope tests

nbval: $(STAMP)
	$(BIN)/python -m pytest -n $(JOBS) --dist loadscope \
	    --nbval --nbval-current-env --nbval-sanitize-with tests/nbval_sanitize.cfg notebooks

# Re-execute every notebook in place: a fresh kernel, run all, a cell timeout, then drop
# volatile metadata. The only way committed outputs are (re)generated.
notebooks: $(STAMP)
	$(BIN)/python -m kinlab.tools.run_notebooks $(NOTEBOOKS)

bench: $(STAMP)
	$(BIN)/python -m pip install --quiet -e ".[bench]"
	$(BIN)/python benchmarks/run.py

clean:
	rm -rf build .pytest_cache .hypothesis
