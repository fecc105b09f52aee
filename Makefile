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
	@echo "                      CC=..., CFLAGS=..., PRECISION=float)"
	@echo "make examples         build the C examples (examples/c/: ctc_controller, online_gravity_id) into build/examples/"
	@echo "make c-test           C unit tests (API, RLS), ASan+UBSan, fuzz, SIMD accuracy, float accuracy, valgrind, clang"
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
# Only a C compiler and make: no Python.  CC/CFLAGS override for cross builds;
# PRECISION=float builds casadi_real = slopesim_real = float.
PRECISION ?= double
ifeq ($(PRECISION),float)
  REALDEF := -DSLOPESIM_REAL=float -Dcasadi_real=float $(CSTRICT_FLOAT)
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
LIB_OBJ  := $(patsubst %.c,$(LIBDIR)/obj/%.o,$(notdir $(LIB_SRC)))
LIB_CFLAGS := $(CSTRICT) $(CFLAGS) $(REALDEF) -fPIC $(LIB_INC)
vpath %.c slopesim/csrc/api generated

lib: $(LIBDIR)/libslopesim.a $(LIBDIR)/libslopesim.so
	@cp $(LIB_HDR) $(LIBDIR)/
	@echo "lib: $(LIBDIR)/libslopesim.a, $(LIBDIR)/libslopesim.so and headers ($(PRECISION))"

# Rebuild the objects when the compiler or flags change, not only the sources.
LIB_FLAGS_STAMP := $(LIBDIR)/obj/.flags
$(LIB_FLAGS_STAMP): FORCE
	@mkdir -p $(dir $@)
	@echo '$(CC) $(LIB_CFLAGS)' | cmp -s - $@ || echo '$(CC) $(LIB_CFLAGS)' > $@

$(LIBDIR)/obj/%.o: %.c $(LIB_HDR) $(LIB_FLAGS_STAMP)
	@mkdir -p $(dir $@)
	$(CC) $(LIB_CFLAGS) -c $< -o $@

# (a fresh archive: `ar r` into an old one would keep members of sources since removed)
$(LIBDIR)/libslopesim.a: $(LIB_OBJ)
	@rm -f $@
	$(AR) rcs $@ $^

$(LIBDIR)/libslopesim.so: $(LIB_OBJ)
	$(CC) -shared $(CFLAGS) -o $@ $^ -lm

# ---------------------------------------------------------------- C examples
EXAMPLES := $(EXDIR)/ctc_controller $(EXDIR)/online_gravity_id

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
# code built in double over 2 x 1e5 random states; test_rls.c tests the online gravity
# identification (slopesim_rls.c), double and float, and examples/c/online_gravity_id must
# converge.  Plain -O2, under ASan+UBSan, and valgrind.
C_TEST_DIR := build/c-test
C_TEST_INC := $(LIB_INC) -Itests/c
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
	@# the online gravity identification (slopesim_rls.c): unit tests, sanitizers, the example
	$(CC) $(CSTRICT) -O2 $(C_TEST_INC) tests/c/test_rls.c $(LIB_SRC) -lm -o $(C_TEST_DIR)/test_rls
	$(C_TEST_DIR)/test_rls
	$(CC) $(CSTRICT) $(SAN_FLAGS) $(C_TEST_INC) tests/c/test_rls.c $(LIB_SRC) -lm -o $(C_TEST_DIR)/test_rls_san
	$(C_TEST_DIR)/test_rls_san | tail -1
	$(EXDIR)/online_gravity_id > $(C_TEST_DIR)/online_gravity_id.txt || { cat $(C_TEST_DIR)/online_gravity_id.txt; exit 1; }
	@tail -1 $(C_TEST_DIR)/online_gravity_id.txt
	@# the SIMD kernels: each instruction set (SLOPESIM_SIMD_MAX 1..3, as far as this CPU
	@# goes) against the one-state functions, and the same result bits from every one
	@$(MAKE) --no-print-directory simd-test
	@$(MAKE) --no-print-directory lib PRECISION=float
	$(CC) $(CSTRICT) -O2 -DSLOPESIM_REAL=float -Dcasadi_real=float -Ibuild/lib-float -Itests/c \
	  tests/c/float_accuracy.c build/lib-float/libslopesim.a -lm -o $(C_TEST_DIR)/float_accuracy
	$(C_TEST_DIR)/float_accuracy
	$(CC) $(CSTRICT) -O2 -DSLOPESIM_REAL=float -Dcasadi_real=float -Ibuild/lib-float -Itests/c \
	  tests/c/test_rls.c build/lib-float/libslopesim.a -lm -o $(C_TEST_DIR)/test_rls_float
	$(C_TEST_DIR)/test_rls_float | tail -1
	@command -v valgrind > /dev/null || { \
	  echo "c-test: FAILED: valgrind not found (install it, e.g. apt-get install valgrind)"; exit 1; }
	$(VALGRIND) $(C_TEST_DIR)/test_api > /dev/null
	$(VALGRIND) $(EXDIR)/ctc_controller --quick > /dev/null
	$(VALGRIND) $(C_TEST_DIR)/test_rls > /dev/null
	$(VALGRIND) $(EXDIR)/online_gravity_id --quick > /dev/null
	@if [ -n "$(CLANG)" ]; then \
	  $(CLANG) $(CSTRICT) -O2 $(C_TEST_INC) tests/c/test_api.c $(LIB_SRC) -lm -o $(C_TEST_DIR)/test_api_clang && \
	  $(C_TEST_DIR)/test_api_clang | tail -1 && \
	  $(CLANG) $(CSTRICT) -O2 $(C_TEST_INC) tests/c/test_rls.c $(LIB_SRC) -lm -o $(C_TEST_DIR)/test_rls_clang && \
	  $(C_TEST_DIR)/test_rls_clang | tail -1 && \
	  $(CLANG) $(CSTRICT) -O2 -DSLOPESIM_SIMD_MAX=2 $(C_TEST_INC) tests/c/simd_accuracy.c $(LIB_SRC) -lm \
	    -o $(C_TEST_DIR)/simd_accuracy_clang && $(C_TEST_DIR)/simd_accuracy_clang $(SIMD_STATES) | tail -1; \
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
	  $(C_TEST_DIR)/simd_accuracy_$$lvl $(SIMD_STATES) | tee $(C_TEST_DIR)/simd_accuracy_$$lvl.txt; \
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

# ================================================================ embedded-test (issue 15, groundwork)
# The C library and examples/baremetal/embedded_test.c cross-compiled for bare-metal Cortex-M and
# run under QEMU with semihosting: Cortex-M7 in double (mps2-an500), Cortex-M4F with
# PRECISION=float (mps2-an386).  Needs arm-none-eabi-gcc, libnewlib-arm-none-eabi and
# qemu-system-arm (Debian packages).  Everything goes to build/embedded/<target>/ (not build/lib).
# Per target: the run's output (run.txt, with QEMU -icount shift=0 instruction counts per call --
# instructions, not cycles), its comparison with the host build (compare.txt), code size per
# public function (sizes.txt), -fstack-usage (stack.txt) and the undefined symbols of the library
# objects (undefined.txt: the double helpers and double libm calls a float build still needs).
# examples/baremetal/include/tgmath.h replaces GCC's <tgmath.h>, which does not compile with
# newlib (see that file).  Details and numbers: examples/baremetal/README.md.
EMB_CC      ?= arm-none-eabi-gcc
EMB_AR      ?= arm-none-eabi-ar
EMB_NM      ?= arm-none-eabi-nm
EMB_SIZE    ?= arm-none-eabi-size
EMB_QEMU    ?= qemu-system-arm
EMB_TIMEOUT ?= 120
EMB_DIR     := build/embedded
EMB_EX      := examples/baremetal
EMB_CFLAGS  := $(CSTRICT) -O2 -mthumb -ffunction-sections -fdata-sections -fstack-usage \
               -I$(EMB_EX)/include $(LIB_INC) -I$(EMB_EX) -Itests/c
EMB_LDFLAGS := -nostartfiles --specs=nano.specs --specs=nosys.specs -L$(EMB_EX) -Wl,--gc-sections
EMB_FLAGS_cortex-m7  := -mcpu=cortex-m7 -mfpu=fpv5-d16 -mfloat-abi=hard
EMB_FLAGS_cortex-m4f := -mcpu=cortex-m4 -mfpu=fpv4-sp-d16 -mfloat-abi=hard -DSLOPESIM_REAL=float \
                        -Dcasadi_real=float $(CSTRICT_FLOAT)
EMB_MACHINE_cortex-m7  := mps2-an500
EMB_MACHINE_cortex-m4f := mps2-an386
# the comparison with the host (examples/baremetal/compare.c): the largest-entry relative error per
# output (IK times |sin q2|) must be within these bounds; the ulp differences are reported.
# M7 double and M4F float against the host double build; M4F also against the host float build.
EMB_CMP_cortex-m7  := 1e-15
EMB_CMP_cortex-m4f := 2e-5
EMB_PUBLIC  := gravity_torque all_terms forward_dynamics gravity_update inverse_kinematics
EMB_DOUBLE_SYMS := '^(__aeabi_(d[a-z0-9]+|[a-z0-9]*2d)|sin|cos|tan|atan2|atan|asin|acos|sqrt|fabs|round|fmax|fmin|floor|ceil|exp|log|pow|hypot|fmod)$$'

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
	@command -v $(EMB_CC) > /dev/null && command -v $(EMB_QEMU) > /dev/null || { \
	  echo "embedded-test: FAILED: needs $(EMB_CC) and $(EMB_QEMU) (apt-get install gcc-arm-none-eabi" \
	       "libnewlib-arm-none-eabi qemu-system-arm)"; exit 1; }
	@rm -rf $(EMB_DIR)/$(1) && mkdir -p $(EMB_DIR)/$(1)/obj
	@set -e; for src in $(LIB_SRC) $(EMB_EX)/startup.c $(EMB_EX)/semihost.c $(EMB_EX)/embedded_test.c; do \
	  echo "  $(EMB_CC) [$(1)] $$src"; \
	  $(EMB_CC) $(EMB_CFLAGS) $(EMB_FLAGS_$(1)) -DSLOPESIM_BAREMETAL -c $$src -o $(EMB_DIR)/$(1)/obj/$$(basename $$src .c).o; \
	done
	$(EMB_AR) rcs $(EMB_DIR)/$(1)/libslopesim.a $(patsubst %.c,$(EMB_DIR)/$(1)/obj/%.o,$(notdir $(LIB_SRC)))
	$(EMB_CC) $(EMB_FLAGS_$(1)) -mthumb $(EMB_LDFLAGS) -T $(EMB_MACHINE_$(1)).ld \
	  $(addprefix $(EMB_DIR)/$(1)/obj/,startup.o semihost.o embedded_test.o) $(EMB_DIR)/$(1)/libslopesim.a -lm \
	  -Wl,-Map=$(EMB_DIR)/$(1)/embedded_test.map -o $(EMB_DIR)/$(1)/embedded_test.elf
	@# code size: each public function linked alone (PROBE 1..5) minus the empty program (PROBE 0)
	@set -e; for n in 0 1 2 3 4 5; do \
	  $(EMB_CC) $(EMB_CFLAGS) $(EMB_FLAGS_$(1)) -DPROBE=$$n $(EMB_LDFLAGS) -T $(EMB_MACHINE_$(1)).ld \
	    $(EMB_EX)/size_probe.c $(addprefix $(EMB_DIR)/$(1)/obj/,startup.o semihost.o) $(EMB_DIR)/$(1)/libslopesim.a -lm \
	    -o $(EMB_DIR)/$(1)/probe_$$n.elf; \
	done; rm -f size_probe.su; \
	base=$$($(EMB_SIZE) -A $(EMB_DIR)/$(1)/probe_0.elf | awk '$$1==".text"{print $$2}'); \
	{ echo "# $(1): code (.text incl. rodata) of one public function linked alone with --gc-sections,"; \
	  echo "# minus the empty program ($$base B): library + libm + compiler helpers it pulls in;"; \
	  echo "# of that, the library's own symbols (slopesim_*) and the rest (libm, helpers, memcpy)"; \
	  printf '%-28s %8s %8s %8s\n' function total library other; \
	  n=1; for f in $(EMB_PUBLIC); do \
	    t=$$($(EMB_SIZE) -A $(EMB_DIR)/$(1)/probe_$$n.elf | awk '$$1==".text"{print $$2}'); \
	    l=$$($(EMB_NM) -S -t d $(EMB_DIR)/$(1)/probe_$$n.elf | awk '$$4 ~ /^slopesim_/ {s += $$2} END {print s + 0}'); \
	    printf '%-28s %6d B %6d B %6d B\n' slopesim_$$f $$((t - base)) $$l $$((t - base - l)); n=$$((n + 1)); done; \
	  echo "# own size of each symbol of the library (arm-none-eabi-nm --size-sort -S), largest last"; \
	  $(EMB_NM) --size-sort -S -t d $(EMB_DIR)/$(1)/libslopesim.a | awk 'NF==4 && $$3 ~ /^[TtRr]$$/ {printf "%-44s %6d B %s\n", $$4, $$2, $$3}'; \
	  echo "# the whole test image"; $(EMB_SIZE) $(EMB_DIR)/$(1)/embedded_test.elf; \
	} > $(EMB_DIR)/$(1)/sizes.txt
	@{ echo "# $(1): -fstack-usage of the library (bytes, per function's own frame; add the callees')"; \
	  cat $(EMB_DIR)/$(1)/obj/*.su | grep -v -e startup.c -e semihost.c -e embedded_test.c | sort -t'	' -k2 -n -r; \
	} > $(EMB_DIR)/$(1)/stack.txt
	@{ echo "# $(1): undefined symbols of the library objects (arm-none-eabi-nm -u)"; \
	  for o in $(patsubst %.c,$(EMB_DIR)/$(1)/obj/%.o,$(notdir $(LIB_SRC))); do \
	    echo "$$(basename $$o): $$($(EMB_NM) -u $$o | awk '{print $$2}' | tr '\n' ' ')"; done; \
	  echo "# of those, double-precision helpers and double libm functions:"; \
	  for o in $(patsubst %.c,$(EMB_DIR)/$(1)/obj/%.o,$(notdir $(LIB_SRC))); do \
	    echo "$$(basename $$o): $$($(EMB_NM) -u $$o | awk '{print $$2}' | grep -E $(EMB_DOUBLE_SYMS) | tr '\n' ' ')"; done; \
	} > $(EMB_DIR)/$(1)/undefined.txt
	@echo "embedded-test: running $(1) on $(EMB_QEMU) -M $(EMB_MACHINE_$(1)) -icount shift=0"
	@timeout $(EMB_TIMEOUT) $(EMB_QEMU) -M $(EMB_MACHINE_$(1)) -nographic -monitor none -serial none \
	  -semihosting-config enable=on,target=native -icount shift=0 \
	  -kernel $(EMB_DIR)/$(1)/embedded_test.elf > $(EMB_DIR)/$(1)/run.txt 2>&1; rc=$$?; \
	  grep -v '^R ' $(EMB_DIR)/$(1)/run.txt; \
	  if [ $$rc -ne 0 ] || ! grep -q '^PASS' $(EMB_DIR)/$(1)/run.txt; then \
	    echo "embedded-test: FAILED: $(1) exited with $$rc (124: timeout)"; exit 1; fi
	@cd $(EMB_DIR) && { host/compare host/embedded_test.txt $(1)/run.txt $(EMB_CMP_$(1)) > $(1)/compare.txt; rc=$$?; \
	  sed "s|^|  |" $(1)/compare.txt; [ $$rc -eq 0 ] || { echo "embedded-test: FAILED: $(1) against the host"; exit 1; }; }
endef

embedded-test: embedded-host
	$(call EMB_TARGET,cortex-m7)
	$(call EMB_TARGET,cortex-m4f)
	@cd $(EMB_DIR) && host/compare host/embedded_test_float.txt cortex-m4f/run.txt 2e-5 \
	  | tee cortex-m4f/compare-host-float.txt | sed 's|^|  (M4F float vs host float) |'
	@echo "embedded-test: both targets ran under QEMU and agree with the host (build/embedded/)"
