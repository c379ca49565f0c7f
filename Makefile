# rinslib: the two jobs of the README.
#   make book   - create the environment (.venv) from environment.txt and build the book
#   make test   - create the environment if needed and run every test (unit + nbval)
PYTHON ?= python3.11
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed

.PHONY: env book book-strict test clean

$(STAMP): environment.txt pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -q -r environment.txt
	$(PY) -m pip install -q --no-deps --no-build-isolation -e .
	$(PY) -m ipykernel install --sys-prefix --name python3 > /dev/null
	touch $(STAMP)

env: $(STAMP)

book: $(STAMP)
	$(VENV)/bin/jupyter-book build book --keep-going
	@echo "The book is at $(CURDIR)/book/_build/html/index.html"

book-strict: $(STAMP)
	$(VENV)/bin/jupyter-book build book -W -n --keep-going
	@echo "The book is at $(CURDIR)/book/_build/html/index.html"

test: $(STAMP)
	$(PY) -m pytest tests notebooks --nbval -p no:cacheprovider \
		--nbval-sanitize-with tests/nbval_sanitize.cfg

clean:
	rm -rf book/_build
