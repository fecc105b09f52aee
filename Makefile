# slopesim -- every target installs what it needs into .venv on first use.
PYTHON ?= python3
VENV   ?= .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed-stamp
CC     ?= cc
CSTRICT := -std=c99 -Wall -Wextra -Werror -pedantic

.PHONY: all test reproduce derive check-generated c-check clean help

help:
	@echo "make reproduce        main job: reproduce the paper's Tables 3-7 and Figures 3-5 into results/"
	@echo "make test             run the test suite (installs into $(VENV))"
	@echo "make derive           regenerate generated/ from derive/ (deterministic)"
	@echo "make check-generated  fail if generated/ is stale"
	@echo "make c-check          compile generated C with $(CSTRICT)"

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e ".[dev]"
	touch $(STAMP)

test: $(STAMP) check-generated c-check
	$(PY) -m pytest -q

reproduce: $(STAMP)
	$(VENV)/bin/slopesim reproduce --out results

derive: $(STAMP)
	PYTHONHASHSEED=0 $(PY) -m derive generated

check-generated: $(STAMP)
	@rm -rf build/check-generated && mkdir -p build/check-generated
	@PYTHONHASHSEED=0 $(PY) -m derive build/check-generated > /dev/null
	@if diff -r generated build/check-generated > build/check-generated.diff; then \
	  echo "check-generated: generated/ is up to date"; \
	else \
	  echo "check-generated: generated/ is STALE -- run 'make derive' and commit it"; \
	  head -40 build/check-generated.diff; exit 1; \
	fi

c-check:
	@mkdir -p build/c-check
	$(CC) $(CSTRICT) -O2 -c generated/slopesim_arm.c -o build/c-check/slopesim_arm.o
	$(CC) $(CSTRICT) -O2 -c generated/slopesim.c -o build/c-check/slopesim.o
	@echo "c-check: generated C compiles cleanly with $(CSTRICT)"

clean:
	rm -rf build results
