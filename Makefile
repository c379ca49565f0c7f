# rinslib: the two jobs of the README.
#   make book   - create the environment (.venv) from environment.txt and build the book
#   make test   - create the environment if needed and run every test (unit + nbval)
# Optional:
#   make lab        - JupyterLab on notebooks/ with the project's kernel, to rerun a chapter
#   make notebooks  - re-execute the chapters in place (NB=04: one chapter), then nbval on them
#   make findings   - regenerate the introduction's findings from the claims scorecard
#   make results    - recompute the stored results whose digest is stale (data/results,
#                     book/_generated; ALL=1 every one, ONLY=name one study; on a Dask
#                     cluster when DASK_SCHEDULER_ADDRESS is set); see CONTRIBUTING.md
#   make test-fast  - the fast tier: the unit tests without the slow and notebook ones
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed

.PHONY: env book test check-book check-report lab notebooks findings clean pdf
.PHONY: results test-fast check-workflows check-repro

$(STAMP): environment.txt pyproject.toml
	@$(PYTHON) -c 'import sys; sys.exit(sys.version_info[:2] < (3, 11))' || \
		{ echo "rinslib needs Python >= 3.11 (set PYTHON=...)"; exit 1; }
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -q -r environment.txt
	$(PY) -m pip install -q --no-deps --no-build-isolation -e .
	$(PY) -m ipykernel install --sys-prefix --name python3 > /dev/null
	touch $(STAMP)

env: $(STAMP)

# Warnings and cell errors fail the build (-W -n --keep-going), as in CI. The chapters are
# executed first into the build's cache, one kernel per CPU (tools/execute_book.py); a chapter
# that fails there runs again in the build, which shows its traceback.
book: $(STAMP)
	-$(PY) tools/execute_book.py book
	$(VENV)/bin/jupyter-book build book -W -n --keep-going
	@echo "The book is at $(CURDIR)/book/_build/html/index.html"

# The test tiers (markers slow and nb, tests/conftest.py): make test runs every test, the
# notebooks under nbval included; make test-fast the unit tier. Both in JOBS=2 (default)
# pytest workers (pytest-xdist), each test file and notebook on one worker in its order;
# JOBS=1: one process.
JOBS ?= 2
XDIST = $(if $(filter-out 1,$(JOBS)),-n $(JOBS) --dist loadfile)
test: $(STAMP)
	$(PY) -m pytest tests notebooks --nbval -p no:cacheprovider \
		--nbval-sanitize-with tests/nbval_sanitize.cfg $(XDIST)

# The built book in headless Chromium (system package; see tools/check_book.py).
check-book: $(STAMP)
	test book/_build/book.pdf -nt book/_build/html/index.html || $(MAKE) pdf
	$(PY) tools/check_book.py --html book/_build/html --require-glossary-links \
		--require-layout --require-pdf

# JupyterLab on notebooks/ with the kernel python3 of .venv (installed above), local only.
# LAB_ARGS adds options, e.g. make lab LAB_ARGS="--no-browser --port 8899".
ROOT_OPT := $(if $(filter 0,$(shell id -u)),--allow-root)
LAB_ARGS ?=
lab: $(STAMP)
	$(VENV)/bin/jupyter lab --notebook-dir=notebooks --ip=127.0.0.1 $(ROOT_OPT) $(LAB_ARGS)

# Re-execute chapters in place exactly as nbval compares them (kernel python3, working
# directory notebooks/), then check them with nbval as make test does.
# NB=04 selects notebooks/04*.ipynb; without NB every chapter (notebook 04 takes long).
NB ?=
NOTEBOOKS = $(sort $(wildcard notebooks/$(NB)*.ipynb))
notebooks: $(STAMP)
	@test -n "$(NOTEBOOKS)" || { echo "no notebook matches notebooks/$(NB)*.ipynb"; exit 2; }
	cd notebooks && for nb in $(notdir $(NOTEBOOKS)); do \
		../$(VENV)/bin/jupyter nbconvert --to notebook --execute --inplace \
			--ExecutePreprocessor.timeout=3600 --ExecutePreprocessor.kernel_name=python3 \
			"$$nb" || exit 1; \
	done
	$(PY) -m pytest $(NOTEBOOKS) --nbval -p no:cacheprovider \
		--nbval-sanitize-with tests/nbval_sanitize.cfg

# The introduction's answer, figure and "Findings at a glance", generated from the claims
# scorecard (the stored studies "scorecard" and "findings"; tests/test_freshness.py fails
# when a digest is stale: run this, or make results, then make notebooks NB=10).
findings: $(STAMP)
	$(PY) -m rinslib.store --all --only scorecard
	$(PY) -m rinslib.store --all --only findings

# The stored results (rinslib.store): every registered study whose digest is stale, on local
# processes, or on the Dask cluster of DASK_SCHEDULER_ADDRESS. ALL=1: every study; ONLY=name
# (or a glob, 'simulate_*'): that study. python -m rinslib.store --list: fresh or stale.
ALL ?=
ONLY ?=
results: $(STAMP)
	$(PY) -m rinslib.store $(if $(ALL),--all) $(foreach n,$(ONLY),--only '$(n)')

# The fast tier (pull requests, the edit-test loop): the tests not marked slow or nb
# (nbval not even loaded).
test-fast: $(STAMP)
	$(PY) -m pytest tests -m "not slow and not nb" -p no:cacheprovider -p no:nbval $(XDIST)

# The GitHub workflows against their schema (offline: the validator's vendored schemas).
CHECK_JSONSCHEMA := check-jsonschema==0.40.0
check-workflows: $(STAMP)
	@test -x $(VENV)/bin/check-jsonschema || $(PY) -m pip install -q $(CHECK_JSONSCHEMA)
	$(VENV)/bin/check-jsonschema --builtin-schema vendor.github-workflows .github/workflows/*.yml

# The whole book as one PDF, book/_build/book.pdf: a single-page HTML build (the executed
# chapters come from the cache of make book), printed by the system Chromium through
# Playwright, the same route as make check-book (which then checks the PDF too).
pdf: $(STAMP)
	$(VENV)/bin/jupyter-book build book --builder singlehtml -W -n --keep-going
	$(PY) tools/check_book.py --html book/_build/singlehtml --print-pdf book/_build/book.pdf

# A sample one-page report (python -m rinslib report) under the same browser check.
check-report: $(STAMP)
	mkdir -p build
	$(PY) -m rinslib report --scheme option5 --hours 2 --out build/report.html --force
	$(PY) tools/check_book.py --page build/report.html --screenshots ''

# The seeded and discrete results of the chapters, rerun small under two OpenBLAS core types
# and two thread counts and compared (seeded draws and discrete outcomes bitwise, other values
# to 1e-9 relative); prints each difference with the command that shows it (about 3 min).
check-repro: $(STAMP)
	$(PY) tools/check_repro.py

clean:
	rm -rf book/_build
