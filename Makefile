# slopesim -- every target installs what it needs into .venv on first use.
PYTHON ?= python3
VENV   ?= .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed-stamp
CC     ?= cc
# Every shipped C file compiles cleanly with these, under gcc and clang (make c-check);
# the float build adds CSTRICT_FLOAT.
CSTRICT := -std=c99 -Wall -Wextra -Wpedantic -Wmissing-prototypes -Wredundant-decls -Wshadow \
           -Wstrict-prototypes -Werror
CSTRICT_FLOAT := -Wdouble-promotion -Wfloat-conversion
CLANG  ?= $(shell command -v clang 2> /dev/null)
# The C library: the hand-written API core and the generated kernels and tables.
LIB_SRC  := $(addprefix slopesim/csrc/api/,slopesim_api.c slopesim_rls.c ss_simd_sse2.c ss_simd_avx2.c ss_simd_avx512.c) \
            generated/slopesim_arm.c generated/slopesim_functions.c
LIB_HDR  := $(addprefix slopesim/csrc/api/,slopesim.h ss_core.h ss_simd.h ss_vmath.h) \
            $(addprefix generated/,slopesim_arm.h slopesim_functions.h slopesim_layout.h slopesim_vkernels.h)
LIB_INC  := -Islopesim/csrc/api -Igenerated

.PHONY: all test reproduce derive native check-generated c-check lib examples c-test simd-test bench wheel clean help FORCE

help:
	@echo "make reproduce        main job: reproduce the paper's Tables 3-7 and Figures 3-5 into results/"
	@echo "make test             run the test suite (installs into $(VENV))"
	@echo "make derive           regenerate generated/ from derive/ (deterministic), then rebuild the native module"
	@echo "make native           rebuild slopesim/_native*.so in place (after a generated/ or slopesim/csrc/ change)"
	@echo "make wheel            build the platform wheel and sdist into build/dist/"
	@echo "make check-generated  fail if generated/ is stale"
	@echo "make c-check          compile generated C with $(CSTRICT)"
	@echo "make lib              static + shared C library into $(LIBDIR)/ (C compiler and make only;"
	@echo "                      CC=..., CFLAGS=..., PRECISION=float; TARGET=cortex-m4f|cortex-m7|baremetal:"
	@echo "                      a bare-metal static archive into build/lib-<target>/)"
	@echo "make examples         build the C examples (examples/c/: ctc_controller, online_gravity_id) into build/examples/"
	@echo "make c-test           C unit tests (API, RLS), ASan+UBSan, fuzz, SIMD accuracy, float accuracy, valgrind, clang"
	@echo "make embedded-test    the C tests and a benchmark on Cortex-M7 (double) and M4F (float) under QEMU"
	@echo "make bench            side-by-side speed benchmark (docs/PERFORMANCE.md)"

$(STAMP): pyproject.toml setup.py
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e ".[dev]"
	touch $(STAMP)

# The editable install builds slopesim/_native*.so in place; rebuild it whenever what it is
# compiled from changes (make derive, an edit in slopesim/csrc/).
NATIVE_DEPS  := $(wildcard generated/*.c generated/*.h slopesim/csrc/*.c slopesim/csrc/*.h \
                  slopesim/csrc/api/*.c slopesim/csrc/api/*.h) setup.py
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

# Each compiler: the library in double and in float, the extension's own C (with Python's and
# NumPy's headers for the glue and the sampling).
C_CHECK_COMPILERS := $(CC) $(CLANG)
c-check: PY_INCLUDES = -I"$$($(PY) -c 'import sysconfig; print(sysconfig.get_paths()["include"])')" \
  -I"$$($(PY) -c 'import numpy; print(numpy.get_include())')"
c-check: $(STAMP)
	@mkdir -p build/c-check
	@set -e; for cc in $(C_CHECK_COMPILERS); do \
	  for src in $(LIB_SRC) slopesim/csrc/ctc_sim.c slopesim/csrc/mc_kernels.c; do \
	    $$cc $(CSTRICT) -O2 $(LIB_INC) -c $$src -o build/c-check/$$(basename $$src .c).o; \
	  done; \
	  for src in $(LIB_SRC); do \
	    $$cc $(CSTRICT) $(CSTRICT_FLOAT) -O2 -DSLOPESIM_REAL=float -Dcasadi_real=float $(LIB_INC) \
	      -c $$src -o build/c-check/$$(basename $$src .c)-float.o; \
	  done; \
	  $$cc $(CSTRICT) -O2 $(LIB_INC) $(PY_INCLUDES) -c slopesim/csrc/mc_sampling.c -o build/c-check/mc_sampling.o; \
	  echo "c-check: the C library (double and float) and slopesim/csrc compile cleanly with $$cc"; \
	done
	@# the extension glue: PyType_Slot stores function pointers as void * (not ISO C), so no -pedantic
	$(CC) -std=c99 -Wall -Wextra -Werror -O2 $(LIB_INC) $(PY_INCLUDES) \
	  -c slopesim/csrc/native.c -o build/c-check/native.o
	@echo "c-check: strict flags: $(CSTRICT) (float: + $(CSTRICT_FLOAT))"

# ---------------------------------------------------------------- C library
# Only a C compiler and make: no Python.  TARGET chooses the machine:
#   host        (default) CC, static + shared library: build/lib/, PRECISION=float build/lib-float/
#   cortex-m7   arm-none-eabi-gcc, FPU with double (fpv5-d16): build/lib-cortex-m7/ (double)
#   cortex-m4f  arm-none-eabi-gcc, single-precision FPU (fpv4-sp-d16): build/lib-cortex-m4f/ (float)
#   baremetal   any other bare-metal core: CROSS_CC and TARGET_FLAGS (its -mcpu/-mfpu/...) given by
#               the user: build/lib-baremetal/
# Bare-metal targets build only a static archive (no -fPIC, no .so) with -fstack-usage (.su files
# beside the objects).  PRECISION=double|float overrides a target's default precision (the folder
# then gets a -float / -double suffix); CFLAGS (default -O2) adds to the target's flags.  Every build
# has -ffunction-sections -fdata-sections, so a firmware linked with --gc-sections keeps only the
# functions it calls (docs/EMBEDDING.md: the size table).
TARGET   ?= host
CROSS_CC ?= arm-none-eabi-gcc
CROSS_AR ?= arm-none-eabi-ar
CPU_FLAGS_cortex-m7  := -mcpu=cortex-m7 -mfpu=fpv5-d16 -mfloat-abi=hard -mthumb
CPU_FLAGS_cortex-m4f := -mcpu=cortex-m4 -mfpu=fpv4-sp-d16 -mfloat-abi=hard -mthumb
PRECISION_cortex-m7  := double
PRECISION_cortex-m4f := float
ifeq ($(TARGET),host)
  TARGET_PRECISION := double
  TARGET_FLAGS     :=
  LIB_CC           := $(CC)
  LIB_AR           := $(or $(AR),ar)
else ifneq ($(CPU_FLAGS_$(TARGET)),)
  TARGET_PRECISION := $(PRECISION_$(TARGET))
  TARGET_FLAGS     := $(CPU_FLAGS_$(TARGET))
else ifeq ($(TARGET),baremetal)
  TARGET_PRECISION := double
  ifeq ($(strip $(TARGET_FLAGS)),)
    $(error TARGET=baremetal needs TARGET_FLAGS, e.g. TARGET_FLAGS="-mcpu=cortex-m33 -mfpu=fpv5-sp-d16 -mfloat-abi=hard -mthumb" PRECISION=float (a single-precision FPU))
  endif
else
  $(error TARGET must be host, cortex-m7, cortex-m4f or baremetal, got '$(TARGET)')
endif
ifneq ($(TARGET),host)
  LIB_CC := $(CROSS_CC)
  LIB_AR := $(CROSS_AR)
endif
PRECISION ?= $(TARGET_PRECISION)
ifeq ($(PRECISION),float)
  REALDEF := -DSLOPESIM_REAL=float -Dcasadi_real=float
  REALWARN := $(CSTRICT_FLOAT)
else ifeq ($(PRECISION),double)
  REALDEF :=
  REALWARN :=
else
  $(error PRECISION must be double or float, got '$(PRECISION)')
endif
ifeq ($(TARGET),host)
  LIBDIR     := build/lib$(if $(filter float,$(PRECISION)),-float)
  EXDIR      := build/examples$(if $(filter float,$(PRECISION)),-float)
  PIC        := -fPIC
  LIB_OUTPUT := $(LIBDIR)/libslopesim.a $(LIBDIR)/libslopesim.so
else
  LIBDIR     := build/lib-$(TARGET)$(if $(filter-out $(TARGET_PRECISION),$(PRECISION)),-$(PRECISION))
  EXDIR      := build/examples-$(TARGET)
  PIC        := -fstack-usage
  LIB_OUTPUT := $(LIBDIR)/libslopesim.a
endif
CFLAGS   ?= -O2
LIB_OBJ  := $(patsubst %.c,$(LIBDIR)/obj/%.o,$(notdir $(LIB_SRC)))
LIB_CFLAGS := $(CSTRICT) $(TARGET_FLAGS) $(CFLAGS) $(REALDEF) $(REALWARN) -ffunction-sections -fdata-sections $(PIC) $(LIB_INC)
vpath %.c slopesim/csrc/api generated

lib: $(LIB_OUTPUT)
	@cp $(LIB_HDR) $(LIBDIR)/
	@echo "lib: $(LIB_OUTPUT) and headers (TARGET=$(TARGET), $(PRECISION))"

# Rebuild the objects when the compiler or flags change, not only the sources.
LIB_FLAGS_STAMP := $(LIBDIR)/obj/.flags
$(LIB_FLAGS_STAMP): FORCE
	@mkdir -p $(dir $@)
	@echo '$(LIB_CC) $(LIB_CFLAGS)' | cmp -s - $@ || echo '$(LIB_CC) $(LIB_CFLAGS)' > $@

$(LIBDIR)/obj/%.o: %.c $(LIB_HDR) $(LIB_FLAGS_STAMP)
	@mkdir -p $(dir $@)
	@command -v $(LIB_CC) > /dev/null || { echo "lib: $(LIB_CC) not found (TARGET=$(TARGET)$(if $(filter-out host,$(TARGET)),; Debian: apt-get install gcc-arm-none-eabi libnewlib-arm-none-eabi))"; exit 1; }
	$(LIB_CC) $(LIB_CFLAGS) -c $< -o $@

# (a fresh archive: `ar r` into an old one would keep members of sources since removed)
$(LIBDIR)/libslopesim.a: $(LIB_OBJ)
	@rm -f $@
	$(LIB_AR) rcs $@ $^

$(LIBDIR)/libslopesim.so: $(LIB_OBJ)
	$(LIB_CC) -shared $(CFLAGS) -o $@ $^ -lm

# ---------------------------------------------------------------- C examples
EXAMPLES := $(EXDIR)/ctc_controller $(EXDIR)/online_gravity_id

examples: $(EXAMPLES)

# (host programs; in a float build their double literals convert implicitly, as user code's
# would, so the library's -Wdouble-promotion -Wfloat-conversion are not applied to them)
$(EXDIR)/%: examples/c/%.c lib
	@[ "$(TARGET)" = host ] || { echo "examples: host programs (printf, clock); TARGET=$(TARGET) has make embedded-test"; exit 1; }
	@mkdir -p $(dir $@)
	$(CC) $(CSTRICT) $(CFLAGS) $(REALDEF) -I$(LIBDIR) $< $(LIBDIR)/libslopesim.a -lm -o $@

# ---------------------------------------------------------------- C tests
# tests/c/: test_api.c unit-tests every public function against reference vectors
# from the Python side -- the CasADi Functions (tests/c/reference_vectors.h) and the
# independent Newton-Euler reference (tests/c/rnea_vectors.h), both written by
# tests/c/export_vectors.py and kept current by tests/test_c_vectors.py -- and the
# error contract; fuzz_api.c feeds FUZZ_INPUTS seeded random/extreme inputs to every function and checks
# the contract on each; float_accuracy.c measures the float library against the same
# code built in double over 2 x 1e5 random states; test_rls.c tests the online gravity
# identification (slopesim_rls.c), double and float, and examples/c/online_gravity_id must
# converge.  Plain -O2, under ASan+UBSan, and valgrind.
C_TEST_DIR := build/c-test
C_TEST_INC := $(LIB_INC) -Itests/c
SAN_FLAGS  := -O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=all
FUZZ_INPUTS ?= 1000000
VALGRIND   := valgrind --error-exitcode=1 --leak-check=full --errors-for-leak-kinds=all -q

# $(call RUN_LAST,command): run it, print its last line; on a failure its whole output and exit 1
# (a plain `command | tail -1` would hide the failure behind tail's status)
RUN_LAST = out=$$($(1) 2>&1) || { echo "$$out"; echo "FAILED: $(1)"; exit 1; }; echo "$$out" | tail -1

c-test: examples
	@mkdir -p $(C_TEST_DIR)
	$(CC) $(CSTRICT) -O2 $(C_TEST_INC) tests/c/test_api.c $(LIB_SRC) -lm -o $(C_TEST_DIR)/test_api
	$(C_TEST_DIR)/test_api
	$(CC) $(CSTRICT) $(SAN_FLAGS) $(C_TEST_INC) tests/c/test_api.c $(LIB_SRC) -lm -o $(C_TEST_DIR)/test_api_san
	$(C_TEST_DIR)/test_api_san
	$(CC) $(CSTRICT) $(SAN_FLAGS) $(C_TEST_INC) tests/c/fuzz_api.c $(LIB_SRC) -lm -o $(C_TEST_DIR)/fuzz_api_san
	$(C_TEST_DIR)/fuzz_api_san $(FUZZ_INPUTS)
	@# the online gravity identification (slopesim_rls.c): unit tests, sanitizers, the example
	$(CC) $(CSTRICT) -O2 $(C_TEST_INC) tests/c/test_rls.c $(LIB_SRC) -lm -o $(C_TEST_DIR)/test_rls
	$(C_TEST_DIR)/test_rls
	$(CC) $(CSTRICT) $(SAN_FLAGS) $(C_TEST_INC) tests/c/test_rls.c $(LIB_SRC) -lm -o $(C_TEST_DIR)/test_rls_san
	@$(call RUN_LAST,$(C_TEST_DIR)/test_rls_san)
	$(EXDIR)/online_gravity_id > $(C_TEST_DIR)/online_gravity_id.txt || { cat $(C_TEST_DIR)/online_gravity_id.txt; exit 1; }
	@tail -1 $(C_TEST_DIR)/online_gravity_id.txt
	@# the SIMD kernels: each instruction set (SLOPESIM_SIMD_MAX 1..3, as far as this CPU
	@# goes) against the one-state functions, and the same result bits from every one
	@$(MAKE) --no-print-directory simd-test
	@$(MAKE) --no-print-directory lib PRECISION=float
	$(CC) $(CSTRICT) -O2 -DSLOPESIM_REAL=float -Dcasadi_real=float -Ibuild/lib-float -Itests/c \
	  tests/c/float_accuracy.c build/lib-float/libslopesim.a -lm -o $(C_TEST_DIR)/float_accuracy
	$(C_TEST_DIR)/float_accuracy
	$(CC) $(CSTRICT) $(CSTRICT_FLOAT) -O2 -DSLOPESIM_REAL=float -Dcasadi_real=float -Ibuild/lib-float -Itests/c \
	  tests/c/test_rls.c build/lib-float/libslopesim.a -lm -o $(C_TEST_DIR)/test_rls_float
	@$(call RUN_LAST,$(C_TEST_DIR)/test_rls_float)
	@# the float RLS state under the sanitizers, and float kernels with a double RLS state
	$(CC) $(CSTRICT) $(CSTRICT_FLOAT) $(SAN_FLAGS) -DSLOPESIM_REAL=float -Dcasadi_real=float $(C_TEST_INC) \
	  tests/c/test_rls.c $(LIB_SRC) -lm -o $(C_TEST_DIR)/test_rls_float_san
	@$(call RUN_LAST,$(C_TEST_DIR)/test_rls_float_san)
	$(CC) $(CSTRICT) $(CSTRICT_FLOAT) -O2 -DSLOPESIM_REAL=float -Dcasadi_real=float -DSLOPESIM_RLS_REAL=double \
	  $(C_TEST_INC) tests/c/test_rls.c $(LIB_SRC) -lm -o $(C_TEST_DIR)/test_rls_float_dstate
	@$(call RUN_LAST,$(C_TEST_DIR)/test_rls_float_dstate)
	@# a float build calls no double function: every undefined symbol of its objects is on the list
	@# (the bare-metal check, with the compiler's helpers: make embedded-test)
	@command -v nm > /dev/null || { echo "c-test: FAILED: nm not found"; exit 1; }
	@u=$$(nm -u build/lib-float/obj/*.o | awk 'NF == 2 {print $$2}' | grep -vE $(FLOAT_ALLOWED_SYMS) | sort -u); \
	  [ -z "$$u" ] || { echo "c-test: FAILED: the float library references" $$u; exit 1; }; \
	  echo "c-test: the float library references only float libm (sinf, cosf, sincosf, atan2f, sqrtf), memcpy, memset and itself"
	@command -v valgrind > /dev/null || { \
	  echo "c-test: FAILED: valgrind not found (install it, e.g. apt-get install valgrind)"; exit 1; }
	$(VALGRIND) $(C_TEST_DIR)/test_api > /dev/null
	$(VALGRIND) $(EXDIR)/ctc_controller --quick > /dev/null
	$(VALGRIND) $(C_TEST_DIR)/test_rls 10000 > /dev/null
	$(VALGRIND) $(EXDIR)/online_gravity_id --quick > /dev/null
	@if [ -n "$(CLANG)" ]; then \
	  $(CLANG) $(CSTRICT) -O2 $(C_TEST_INC) tests/c/test_api.c $(LIB_SRC) -lm -o $(C_TEST_DIR)/test_api_clang && \
	  { $(call RUN_LAST,$(C_TEST_DIR)/test_api_clang); } && \
	  $(CLANG) $(CSTRICT) -O2 $(C_TEST_INC) tests/c/test_rls.c $(LIB_SRC) -lm -o $(C_TEST_DIR)/test_rls_clang && \
	  { $(call RUN_LAST,$(C_TEST_DIR)/test_rls_clang); } && \
	  $(CLANG) $(CSTRICT) -O2 -DSLOPESIM_SIMD_MAX=2 $(C_TEST_INC) tests/c/simd_accuracy.c $(LIB_SRC) -lm \
	    -o $(C_TEST_DIR)/simd_accuracy_clang && { $(call RUN_LAST,$(C_TEST_DIR)/simd_accuracy_clang $(SIMD_STATES)); } || exit 1; \
	else echo "c-test: clang not installed: the clang build is skipped"; fi
	@echo "c-test: all C tests passed (unit, RLS, ASan+UBSan, fuzz, SIMD accuracy, float accuracy, valgrind, clang)"

# tests/c/simd_accuracy.c per instruction set (the digests must agree) and the vector
# sin/cos of ss_vmath.h (tests/c/vmath_accuracy.c) at 2, 4 and 8 lanes.
SIMD_STATES ?= 1000000
VMATH_ARGS  ?= 2000000
simd-test:
	@mkdir -p $(C_TEST_DIR)
	@set -e; rm -f $(C_TEST_DIR)/simd_digests; for lvl in 1 2 3; do \
	  $(CC) $(CSTRICT) -O2 -DSLOPESIM_SIMD_MAX=$$lvl $(C_TEST_INC) tests/c/simd_accuracy.c $(LIB_SRC) -lm \
	    -o $(C_TEST_DIR)/simd_accuracy_$$lvl; \
	  $(C_TEST_DIR)/simd_accuracy_$$lvl $(SIMD_STATES) > $(C_TEST_DIR)/simd_accuracy_$$lvl.txt || \
	    { cat $(C_TEST_DIR)/simd_accuracy_$$lvl.txt; exit 1; }; cat $(C_TEST_DIR)/simd_accuracy_$$lvl.txt; \
	  tail -1 $(C_TEST_DIR)/simd_accuracy_$$lvl.txt | awk '{print $$3}' >> $(C_TEST_DIR)/simd_digests; \
	done; \
	if [ $$(sort -u $(C_TEST_DIR)/simd_digests | wc -l) -ne 1 ]; then \
	  echo "simd-test: FAILED: the instruction sets give different result bits"; exit 1; fi; \
	echo "simd-test: the same result bits from every instruction set this CPU runs"
	$(CC) $(CSTRICT) -ffp-contract=off -O2 -DSS_VW=2 -Islopesim/csrc/api tests/c/vmath_accuracy.c -lm -o $(C_TEST_DIR)/vmath_2
	@out=$$($(C_TEST_DIR)/vmath_2 $(VMATH_ARGS)) || { echo "$$out"; exit 1; }; echo "$$out" | tail -1
	@if grep -q avx2 /proc/cpuinfo 2> /dev/null; then \
	  $(CC) $(CSTRICT) -ffp-contract=off -O2 -DSS_VW=4 -mavx2 -DSS_TEST_NO_FMA -Islopesim/csrc/api tests/c/vmath_accuracy.c -lm -o $(C_TEST_DIR)/vmath_4 && \
	  { out=$$($(C_TEST_DIR)/vmath_4 $(VMATH_ARGS)) || { echo "$$out"; exit 1; }; echo "$$out" | tail -1; }; fi
	@if grep -q avx512f /proc/cpuinfo 2> /dev/null; then \
	  $(CC) $(CSTRICT) -ffp-contract=off -O2 -DSS_VW=8 -mavx512f -DSS_TEST_NO_FMA -Islopesim/csrc/api tests/c/vmath_accuracy.c -lm -o $(C_TEST_DIR)/vmath_8 && \
	  { out=$$($(C_TEST_DIR)/vmath_8 $(VMATH_ARGS)) || { echo "$$out"; exit 1; }; echo "$$out" | tail -1; }; fi

# ---------------------------------------------------------------- benchmark
bench: BENCH_CFLAGS := -std=c99 -O3 -Wall -Wextra -Werror -pedantic
# glibc's vector sin/cos for the hand-written SIMD yardstick (x86-64 Linux)
BENCH_LIBMVEC := $(if $(and $(filter x86_64,$(shell uname -m)),$(filter Linux,$(shell uname -s))),-lmvec)
bench: $(NATIVE_STAMP)
	@mkdir -p build/bench
	$(CC) $(BENCH_CFLAGS) -DBENCH_CFLAGS='"$(BENCH_CFLAGS)"' $(LIB_INC) bench/c_loop.c bench/handwritten.c \
	  bench/handwritten_simd.c $(LIB_SRC) $(BENCH_LIBMVEC) -lm -o build/bench/c_loop
	$(PY) bench/run.py --c-loop build/bench/c_loop --json build/bench/bench.json
	$(PY) bench/sweep.py --json build/bench/sweep.json

clean:
	rm -rf build results slopesim/_native*.so slopesim/_native*.pyd

# ================================================================ embedded-test
# The library cross-built as `make lib TARGET=cortex-m7` (double) and `TARGET=cortex-m4f` (float) and
# tested bare-metal under QEMU with semihosting: Cortex-M7 on mps2-an500, Cortex-M4F on mps2-an386
# (startup code, linker scripts and the harness in examples/baremetal/).  Needs arm-none-eabi-gcc,
# libnewlib-arm-none-eabi and qemu-system-arm (Debian packages; .ci/run installs them).  Per target,
# in build/embedded/<target>/:
#   - the host C tests, run on the target (newlib + librdimon: printf/exit through semihosting):
#     M7 test_api.c (reference vectors, error contract, identities), fuzz_api.c and test_rls.c;
#     M4F fuzz_api.c, test_rls.c and float_accuracy.c (against the library compiled a second time
#     in double, soft-float, in the same image);
#   - embedded_test.c (no C library but libm): results as bit patterns, compared with the host
#     build (compare.txt), instructions per call from QEMU's instruction counter (-icount shift=0:
#     instructions, NOT cycles) and the stack each call touches (painted);
#   - sizes.txt (code per public function linked alone), stack.txt (-fstack-usage), undefined.txt
#     (nm -u of the library objects).  A float target fails if an object references a double
#     helper or a double libm function.
EMB_QEMU    ?= qemu-system-arm
EMB_NM      ?= arm-none-eabi-nm
EMB_SIZE    ?= arm-none-eabi-size
EMB_TIMEOUT ?= 300
EMB_DIR     := build/embedded
EMB_EX      := examples/baremetal
EMB_TESTS_cortex-m7  := test_api fuzz_api:20000 test_rls
EMB_TESTS_cortex-m4f := fuzz_api:20000 test_rls float_accuracy:10000
EMB_MACHINE_cortex-m7  := mps2-an500
EMB_MACHINE_cortex-m4f := mps2-an386
# the comparison with the host (examples/baremetal/compare.c): largest-entry relative error per
# output (IK times |sin q2|) within these bounds, M7 double and M4F float against the host double build
EMB_CMP_cortex-m7  := 1e-15
EMB_CMP_cortex-m4f := 2e-5
# the functions of the size table, in size_probe.c's order (PROBE 1..8; gravity_rls: init + update + predict)
EMB_PUBLIC  := gravity_torque all_terms forward_dynamics gravity_update inverse_kinematics all_terms_batch \
               gravity_rls regressor
# what a float build may reference (everything else -- a double helper, sin, sincos, ... -- fails)
FLOAT_ALLOWED_SYMS := '^(sinf|cosf|sincosf|atan2f|sqrtf|fabsf|memcpy|memset|slopesim_[a-z0-9_]+)$$'
EMB_DOUBLE_SYMS := '^(__aeabi_(d[a-z0-9]+|[a-z0-9]*2d)|sin|cos|tan|atan2|atan|asin|acos|sqrt|fabs|round|fmax|fmin|floor|ceil|exp|log|pow|hypot|fmod)$$'
EMB_QEMU_RUN = timeout $(EMB_TIMEOUT) $(EMB_QEMU) -M $(EMB_MACHINE_$(1)) -nographic -monitor none -serial none \
               -semihosting-config enable=on,target=native

# compiler and linker flags of the test programs of target $(1)
EMB_CFLAGS  = $(CSTRICT) -O2 $(CPU_FLAGS_$(1)) $(if $(filter float,$(PRECISION_$(1))),-DSLOPESIM_REAL=float -Dcasadi_real=float) \
              -ffunction-sections -fdata-sections -Ibuild/lib-$(1) -Itests/c -I$(EMB_EX)
EMB_LDFLAGS = $(CPU_FLAGS_$(1)) -nostartfiles -L$(EMB_EX) -T $(EMB_MACHINE_$(1)).ld -Wl,--gc-sections

.PHONY: embedded-test embedded-host
embedded-host:
	@mkdir -p $(EMB_DIR)/host
	$(CC) $(CSTRICT) -O2 $(LIB_INC) -Itests/c $(EMB_EX)/embedded_test.c $(LIB_SRC) -lm -o $(EMB_DIR)/host/embedded_test
	$(CC) $(CSTRICT) $(CSTRICT_FLOAT) -O2 -DSLOPESIM_REAL=float -Dcasadi_real=float $(LIB_INC) -Itests/c \
	  $(EMB_EX)/embedded_test.c $(LIB_SRC) -lm -o $(EMB_DIR)/host/embedded_test_float
	$(CC) -std=c99 -Wall -Wextra -Werror -O2 $(EMB_EX)/compare.c -lm -o $(EMB_DIR)/host/compare
	$(EMB_DIR)/host/embedded_test > $(EMB_DIR)/host/embedded_test.txt
	$(EMB_DIR)/host/embedded_test_float > $(EMB_DIR)/host/embedded_test_float.txt
	@tail -1 $(EMB_DIR)/host/embedded_test.txt; tail -1 $(EMB_DIR)/host/embedded_test_float.txt

# $(call EMB_TARGET,target): build, run and measure one target (a shell fragment)
define EMB_TARGET
	@command -v $(CROSS_CC) > /dev/null && command -v $(EMB_QEMU) > /dev/null || { \
	  echo "embedded-test: FAILED: needs $(CROSS_CC) and $(EMB_QEMU) (apt-get install gcc-arm-none-eabi" \
	       "libnewlib-arm-none-eabi qemu-system-arm)"; exit 1; }
	@$(MAKE) --no-print-directory lib TARGET=$(1)
	@rm -rf $(EMB_DIR)/$(1) && mkdir -p $(EMB_DIR)/$(1)/obj
	@set -e; for src in startup semihost; do \
	  $(CROSS_CC) $(call EMB_CFLAGS,$(1)) -c $(EMB_EX)/$$src.c -o $(EMB_DIR)/$(1)/obj/$$src.o; done
	@# the host C tests on the target (the harness passes one argument: the size of a run)
	@set -e; for t in $(EMB_TESTS_$(1)); do name=$${t%%:*}; arg=$${t#*:}; [ "$$arg" != "$$t" ] || arg=; \
	  echo "  $(CROSS_CC) [$(1)] tests/c/$$name.c $${arg:+(argument $$arg)}"; \
	  $(CROSS_CC) $(call EMB_CFLAGS,$(1)) -Wno-missing-prototypes -Dmain=test_main -c tests/c/$$name.c -o $(EMB_DIR)/$(1)/obj/$$name.o; \
	  $(CROSS_CC) $(call EMB_CFLAGS,$(1)) $${arg:+-DTEST_ARG=\"$$arg\"} -c $(EMB_EX)/hosted_main.c -o $(EMB_DIR)/$(1)/obj/hosted_main_$$name.o; \
	  $(CROSS_CC) $(call EMB_LDFLAGS,$(1)) $(addprefix $(EMB_DIR)/$(1)/obj/,startup.o semihost.o) $(EMB_DIR)/$(1)/obj/hosted_main_$$name.o \
	    $(EMB_DIR)/$(1)/obj/$$name.o build/lib-$(1)/libslopesim.a -Wl,--start-group -lc -lrdimon -lm -Wl,--end-group \
	    -o $(EMB_DIR)/$(1)/$$name.elf; \
	  echo "embedded-test: running $$name on $(EMB_QEMU) -M $(EMB_MACHINE_$(1))"; \
	  rc=0; $(call EMB_QEMU_RUN,$(1)) -kernel $(EMB_DIR)/$(1)/$$name.elf > $(EMB_DIR)/$(1)/$$name.txt 2>&1 || rc=$$?; \
	  tail -1 $(EMB_DIR)/$(1)/$$name.txt | sed 's|^|  |'; \
	  if [ $$rc -ne 0 ]; then cat $(EMB_DIR)/$(1)/$$name.txt | tail -40; \
	    echo "embedded-test: FAILED: $$name on $(1) exited with $$rc (124: timeout)"; exit 1; fi; \
	done
	@# embedded_test.c: no C library (semihost.c), libm only
	$(CROSS_CC) $(call EMB_CFLAGS,$(1)) -DSLOPESIM_BAREMETAL -c $(EMB_EX)/embedded_test.c -o $(EMB_DIR)/$(1)/obj/embedded_test.o
	$(CROSS_CC) $(call EMB_LDFLAGS,$(1)) --specs=nano.specs --specs=nosys.specs \
	  $(addprefix $(EMB_DIR)/$(1)/obj/,startup.o semihost.o embedded_test.o) build/lib-$(1)/libslopesim.a -lm \
	  -Wl,-Map=$(EMB_DIR)/$(1)/embedded_test.map -o $(EMB_DIR)/$(1)/embedded_test.elf
	@# code size: each public function linked alone (PROBE 1..8) minus the empty program (PROBE 0)
	@set -e; for n in 0 1 2 3 4 5 6 7 8; do \
	  $(CROSS_CC) $(call EMB_CFLAGS,$(1)) -DPROBE=$$n -c $(EMB_EX)/size_probe.c -o $(EMB_DIR)/$(1)/obj/probe_$$n.o; \
	  $(CROSS_CC) $(call EMB_LDFLAGS,$(1)) --specs=nano.specs --specs=nosys.specs $(addprefix $(EMB_DIR)/$(1)/obj/,startup.o semihost.o) \
	    $(EMB_DIR)/$(1)/obj/probe_$$n.o build/lib-$(1)/libslopesim.a -lm -o $(EMB_DIR)/$(1)/probe_$$n.elf; \
	done; \
	base=$$($(EMB_SIZE) -A $(EMB_DIR)/$(1)/probe_0.elf | awk '$$1==".text"{print $$2}'); \
	{ echo "# $(1): code (.text incl. rodata) of one public function linked alone with --gc-sections,"; \
	  echo "# minus the empty program ($$base B): library + libm + compiler helpers it pulls in;"; \
	  echo "# of that, the library's own symbols (slopesim_*) and the rest (libm, helpers, memcpy)"; \
	  printf '%-34s %8s %8s %8s\n' function total library other; \
	  n=1; for f in $(EMB_PUBLIC); do \
	    t=$$($(EMB_SIZE) -A $(EMB_DIR)/$(1)/probe_$$n.elf | awk '$$1==".text"{print $$2}'); \
	    l=$$($(EMB_NM) -S -t d $(EMB_DIR)/$(1)/probe_$$n.elf | awk '$$4 ~ /^slopesim_/ {s += $$2} END {print s + 0}'); \
	    printf '%-34s %6d B %6d B %6d B\n' slopesim_$$f $$((t - base)) $$l $$((t - base - l)); n=$$((n + 1)); done; \
	  echo "# own size of each symbol of the library (arm-none-eabi-nm --size-sort -S), largest last"; \
	  $(EMB_NM) --size-sort -S -t d build/lib-$(1)/libslopesim.a | awk 'NF==4 && $$3 ~ /^[TtRr]$$/ {printf "%-44s %6d B %s\n", $$4, $$2, $$3}'; \
	  echo "# the whole test image"; $(EMB_SIZE) $(EMB_DIR)/$(1)/embedded_test.elf; \
	} > $(EMB_DIR)/$(1)/sizes.txt
	@{ echo "# $(1): -fstack-usage of the library (bytes, per function's own frame; add the callees')"; \
	  cat build/lib-$(1)/obj/*.su | sort -t'	' -k2 -n -r; \
	} > $(EMB_DIR)/$(1)/stack.txt
	@{ echo "# $(1): undefined symbols of the library objects (arm-none-eabi-nm -u)"; \
	  for o in build/lib-$(1)/obj/*.o; do \
	    echo "$$(basename $$o): $$($(EMB_NM) -u $$o | awk '{print $$2}' | tr '\n' ' ')"; done; \
	  echo "# of those, double-precision helpers and double libm functions:"; \
	  for o in build/lib-$(1)/obj/*.o; do \
	    echo "$$(basename $$o): $$($(EMB_NM) -u $$o | awk '{print $$2}' | grep -E $(EMB_DOUBLE_SYMS) | tr '\n' ' ')"; done; \
	} > $(EMB_DIR)/$(1)/undefined.txt
	@command -v $(EMB_NM) > /dev/null || { echo "embedded-test: FAILED: $(EMB_NM) not found"; exit 1; }
	@if [ "$(PRECISION_$(1))" = float ]; then \
	  d=$$(for o in build/lib-$(1)/obj/*.o; do $(EMB_NM) -u $$o | awk '{print $$2}' | grep -vE $(FLOAT_ALLOWED_SYMS) | sed "s|^|$$(basename $$o):|"; done); \
	  if [ -n "$$d" ]; then echo "embedded-test: FAILED: the float library references" $$d; exit 1; fi; \
	  echo "embedded-test: $(1): the float library objects reference only sinf, cosf, atan2f, sqrtf, memcpy, memset and themselves"; fi
	@echo "embedded-test: running embedded_test on $(EMB_QEMU) -M $(EMB_MACHINE_$(1)) -icount shift=0"
	@rc=0; $(call EMB_QEMU_RUN,$(1)) -icount shift=0 -kernel $(EMB_DIR)/$(1)/embedded_test.elf \
	  > $(EMB_DIR)/$(1)/run.txt 2>&1 || rc=$$?; \
	  grep -v '^R ' $(EMB_DIR)/$(1)/run.txt; \
	  if [ $$rc -ne 0 ] || ! grep -q '^PASS' $(EMB_DIR)/$(1)/run.txt; then \
	    echo "embedded-test: FAILED: $(1) exited with $$rc (124: timeout)"; exit 1; fi
	@cd $(EMB_DIR) && { host/compare host/embedded_test.txt $(1)/run.txt $(EMB_CMP_$(1)) > $(1)/compare.txt; rc=$$?; \
	  sed "s|^|  |" $(1)/compare.txt; [ $$rc -eq 0 ] || { echo "embedded-test: FAILED: $(1) against the host"; exit 1; }; }
endef

embedded-test: embedded-host
	$(call EMB_TARGET,cortex-m7)
	$(call EMB_TARGET,cortex-m4f)
	@cd $(EMB_DIR) && { host/compare host/embedded_test_float.txt cortex-m4f/run.txt 2e-5 > cortex-m4f/compare-host-float.txt; \
	  rc=$$?; sed 's|^|  (M4F float vs host float) |' cortex-m4f/compare-host-float.txt; \
	  [ $$rc -eq 0 ] || { echo "embedded-test: FAILED: cortex-m4f against the host float build"; exit 1; }; }
	@echo "embedded-test: both targets ran under QEMU and agree with the host (build/embedded/)"
