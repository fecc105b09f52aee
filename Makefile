# slopesim -- every target installs what it needs into .venv on first use.
PYTHON ?= python3
VENV   ?= .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed-stamp
CC     ?= cc
CSTRICT := -std=c99 -Wall -Wextra -Werror -pedantic

.PHONY: all test reproduce derive native check-generated c-check lib examples c-test bench wheel clean help FORCE

help:
	@echo "make reproduce        main job: reproduce the paper's Tables 3-7 and Figures 3-5 into results/"
	@echo "make test             run the test suite (installs into $(VENV))"
	@echo "make derive           regenerate generated/ from derive/ (deterministic), then rebuild the native module"
	@echo "make native           rebuild slopesim/_native*.so in place (after a generated/ or slopesim/csrc/ change)"
	@echo "make wheel            build the platform wheel and sdist into build/dist/"
	@echo "make check-generated  fail if generated/ is stale"
	@echo "make c-check          compile generated C with $(CSTRICT)"
	@echo "make lib              static + shared C library into $(LIBDIR)/ (C compiler and make only;"
	@echo "                      CC=..., CFLAGS=..., PRECISION=float)"
	@echo "make examples         build the C examples (examples/c/) into build/examples/"
	@echo "make c-test           C unit tests, ASan+UBSan, fuzz, float accuracy, valgrind"
	@echo "make bench            side-by-side speed benchmark (docs/PERFORMANCE.md)"

$(STAMP): pyproject.toml setup.py
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e ".[dev]"
	touch $(STAMP)

# The editable install builds slopesim/_native*.so in place; rebuild it whenever what it is
# compiled from changes (make derive, an edit in slopesim/csrc/).
NATIVE_DEPS  := $(wildcard generated/*.c generated/*.h slopesim/csrc/*.c slopesim/csrc/*.h) setup.py
NATIVE_STAMP := build/native.stamp
$(NATIVE_STAMP): $(STAMP) $(NATIVE_DEPS)
	@mkdir -p build
	$(PY) setup.py --quiet build_ext --inplace --build-temp build/native-tmp
	@touch $@

native: $(NATIVE_STAMP)

test: $(NATIVE_STAMP) check-generated c-check
	$(PY) -m pytest -q

reproduce: $(NATIVE_STAMP)
	$(VENV)/bin/slopesim reproduce --out results

derive: $(STAMP)
	PYTHONHASHSEED=0 $(PY) -m derive generated
	@$(MAKE) --no-print-directory native

wheel: $(STAMP)
	rm -rf build/dist
	$(PY) -m pip wheel --quiet --no-deps --wheel-dir build/dist .
	$(PY) -m build --sdist --outdir build/dist . > /dev/null 2>&1 || echo "wheel: sdist skipped ('build' not installed)"
	@ls build/dist

check-generated: $(STAMP)
	@rm -rf build/check-generated && mkdir -p build/check-generated
	@PYTHONHASHSEED=0 $(PY) -m derive build/check-generated > /dev/null
	@if diff -r -x __pycache__ generated build/check-generated > build/check-generated.diff; then \
	  echo "check-generated: generated/ is up to date"; \
	else \
	  echo "check-generated: generated/ is STALE -- run 'make derive' and commit it"; \
	  head -40 build/check-generated.diff; exit 1; \
	fi

# Python's and NumPy's headers (the extension glue and the sampling need them)
c-check: PY_INCLUDES = -I"$$($(PY) -c 'import sysconfig; print(sysconfig.get_paths()["include"])')" \
  -I"$$($(PY) -c 'import numpy; print(numpy.get_include())')"
c-check: $(STAMP)
	@mkdir -p build/c-check
	$(CC) $(CSTRICT) -O2 -c generated/slopesim_arm.c -o build/c-check/slopesim_arm.o
	$(CC) $(CSTRICT) -O2 -c generated/slopesim.c -o build/c-check/slopesim.o
	$(CC) $(CSTRICT) -O2 -Igenerated -c slopesim/csrc/ctc_sim.c -o build/c-check/ctc_sim.o
	$(CC) $(CSTRICT) -O2 -Igenerated -c slopesim/csrc/mc_kernels.c -o build/c-check/mc_kernels.o
	@# the sampling includes NumPy's numpy/random/distributions.h (and so Python.h)
	$(CC) $(CSTRICT) -O2 -Igenerated $(PY_INCLUDES) -c slopesim/csrc/mc_sampling.c -o build/c-check/mc_sampling.o
	@# the extension glue: PyType_Slot stores function pointers as void * (not ISO C), so no -pedantic
	$(CC) -std=c99 -Wall -Wextra -Werror -O2 -Igenerated $(PY_INCLUDES) \
	  -c slopesim/csrc/native.c -o build/c-check/native.o
	@echo "c-check: generated C and slopesim/csrc compile cleanly with $(CSTRICT)"

# ---------------------------------------------------------------- C library
# Only a C compiler and make: no Python.  CC/CFLAGS override for cross builds;
# PRECISION=float builds casadi_real = slopesim_real = float.
PRECISION ?= double
ifeq ($(PRECISION),float)
  REALDEF := -DSLOPESIM_REAL=float -Dcasadi_real=float
  LIBDIR  := build/lib-float
  EXDIR   := build/examples-float
else ifeq ($(PRECISION),double)
  REALDEF :=
  LIBDIR  := build/lib
  EXDIR   := build/examples
else
  $(error PRECISION must be double or float, got '$(PRECISION)')
endif
CFLAGS   ?= -O2
AR       ?= ar
LIB_SRC  := generated/slopesim_arm.c generated/slopesim.c
LIB_HDR  := generated/slopesim.h generated/slopesim_arm.h generated/slopesim_layout.h
LIB_OBJ  := $(patsubst generated/%.c,$(LIBDIR)/obj/%.o,$(LIB_SRC))
LIB_CFLAGS := $(CSTRICT) $(CFLAGS) $(REALDEF) -fPIC -Igenerated

lib: $(LIBDIR)/libslopesim.a $(LIBDIR)/libslopesim.so
	@cp $(LIB_HDR) $(LIBDIR)/
	@echo "lib: $(LIBDIR)/libslopesim.a, $(LIBDIR)/libslopesim.so and headers ($(PRECISION))"

# Rebuild the objects when the compiler or flags change, not only the sources.
LIB_FLAGS_STAMP := $(LIBDIR)/obj/.flags
$(LIB_FLAGS_STAMP): FORCE
	@mkdir -p $(dir $@)
	@echo '$(CC) $(LIB_CFLAGS)' | cmp -s - $@ || echo '$(CC) $(LIB_CFLAGS)' > $@

$(LIBDIR)/obj/%.o: generated/%.c $(LIB_HDR) $(LIB_FLAGS_STAMP)
	@mkdir -p $(dir $@)
	$(CC) $(LIB_CFLAGS) -c $< -o $@

$(LIBDIR)/libslopesim.a: $(LIB_OBJ)
	$(AR) rcs $@ $^

$(LIBDIR)/libslopesim.so: $(LIB_OBJ)
	$(CC) -shared $(CFLAGS) -o $@ $^ -lm

# ---------------------------------------------------------------- C examples
EXAMPLES := $(EXDIR)/ctc_controller

examples: $(EXAMPLES)

$(EXDIR)/%: examples/c/%.c lib
	@mkdir -p $(dir $@)
	$(CC) $(CSTRICT) $(CFLAGS) $(REALDEF) -I$(LIBDIR) $< $(LIBDIR)/libslopesim.a -lm -o $@

# ---------------------------------------------------------------- C tests
# tests/c/: test_api.c unit-tests every public function against reference vectors
# from the Python side -- the CasADi Functions (tests/c/reference_vectors.h) and the
# independent Newton-Euler reference (tests/c/rnea_vectors.h), both written by
# tests/c/export_vectors.py and kept current by tests/test_c_vectors.py -- and the
# error contract; fuzz_api.c feeds FUZZ_INPUTS seeded random/extreme inputs to every function and checks
# the contract on each; float_accuracy.c measures the float library against the same
# code built in double over 2 x 1e5 random states.  Plain -O2, under ASan+UBSan, and valgrind.
C_TEST_DIR := build/c-test
C_TEST_INC := -Igenerated -Itests/c
SAN_FLAGS  := -O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=all
FUZZ_INPUTS ?= 1000000
VALGRIND   := valgrind --error-exitcode=1 --leak-check=full --errors-for-leak-kinds=all -q

c-test: examples
	@mkdir -p $(C_TEST_DIR)
	$(CC) $(CSTRICT) -O2 $(C_TEST_INC) tests/c/test_api.c $(LIB_SRC) -lm -o $(C_TEST_DIR)/test_api
	$(C_TEST_DIR)/test_api
	$(CC) $(CSTRICT) $(SAN_FLAGS) $(C_TEST_INC) tests/c/test_api.c $(LIB_SRC) -lm -o $(C_TEST_DIR)/test_api_san
	$(C_TEST_DIR)/test_api_san
	$(CC) $(CSTRICT) $(SAN_FLAGS) $(C_TEST_INC) tests/c/fuzz_api.c $(LIB_SRC) -lm -o $(C_TEST_DIR)/fuzz_api_san
	$(C_TEST_DIR)/fuzz_api_san $(FUZZ_INPUTS)
	@$(MAKE) --no-print-directory lib PRECISION=float
	$(CC) $(CSTRICT) -O2 -DSLOPESIM_REAL=float -Dcasadi_real=float -Ibuild/lib-float -Itests/c \
	  tests/c/float_accuracy.c build/lib-float/libslopesim.a -lm -o $(C_TEST_DIR)/float_accuracy
	$(C_TEST_DIR)/float_accuracy
	@command -v valgrind > /dev/null || { \
	  echo "c-test: FAILED: valgrind not found (install it, e.g. apt-get install valgrind)"; exit 1; }
	$(VALGRIND) $(C_TEST_DIR)/test_api > /dev/null
	$(VALGRIND) $(EXDIR)/ctc_controller --quick > /dev/null
	@echo "c-test: all C tests passed (unit, ASan+UBSan, fuzz, float accuracy, valgrind)"

# ---------------------------------------------------------------- benchmark
bench: BENCH_CFLAGS := -std=c99 -O3 -Wall -Wextra -Werror -pedantic
bench: $(NATIVE_STAMP)
	@mkdir -p build/bench
	$(CC) $(BENCH_CFLAGS) -DBENCH_CFLAGS='"$(BENCH_CFLAGS)"' -Igenerated bench/c_loop.c bench/handwritten.c $(LIB_SRC) -lm -o build/bench/c_loop
	$(PY) bench/run.py --c-loop build/bench/c_loop --json build/bench/bench.json

clean:
	rm -rf build results slopesim/_native*.so slopesim/_native*.pyd
