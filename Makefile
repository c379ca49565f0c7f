# rinslib: the two jobs of the README.
#   make book   - create the environment (.venv) from environment.txt and build the book
#   make test   - create the environment if needed and run every test (unit + nbval)
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed

.PHONY: env book test check-book clean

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

# Warnings and cell errors fail the build (-W -n --keep-going), as in CI.
book: $(STAMP)
	$(VENV)/bin/jupyter-book build book -W -n --keep-going
	@echo "The book is at $(CURDIR)/book/_build/html/index.html"

test: $(STAMP)
	$(PY) -m pytest tests notebooks --nbval -p no:cacheprovider \
		--nbval-sanitize-with tests/nbval_sanitize.cfg

# The built book in headless Chromium (system package; see tools/check_book.py).
check-book: $(STAMP)
	$(PY) tools/check_book.py --html book/_build/html

clean:
	rm -rf book/_build
