# immix — exact transport of inelastic Maxwell mixtures.
#   make run    reproduce the paper's figures (installs dependencies, builds)
#   make test   run the test suite (installs dependencies, builds)
#   make bench  benchmarks (ratios measured in one run)
#   make bench-mpi  2 MPI ranks against 1 on one DSMC problem (a few minutes)
#   make validate  long statistical DSMC validation
#   make experiment  the decisive experiment: wave decays against NS and Boltzmann responses (docs/dsmc_spatial.md 6d)
#   make mutate  mutation testing: 74 planted bugs, the score of the tests (tests/mutate/README.md)
# Builds with Debian's PETSc/SLEPc/GSL through pkg-config; PETSC_DIR / SLEPC_DIR are
# honoured when set (their lib/pkgconfig is searched first).

PKGS      := PETSc SLEPc gsl
# MPI's own pkg-config name (Debian's PETSc.pc lacks MPI's include path)
MPI_PC    := $(firstword $(shell for p in ompi-c mpich mpi; do pkg-config --exists $$p 2>/dev/null && echo $$p; done))
DEB_PKGS  := pkg-config petsc-dev slepc-dev libgsl-dev gnuplot-nox python3-numpy python3-matplotlib
PKG_CONFIG_PATH := $(if $(PETSC_DIR),$(PETSC_DIR)/lib/pkgconfig:$(PETSC_DIR)/$(PETSC_ARCH)/lib/pkgconfig:)$(if $(SLEPC_DIR),$(SLEPC_DIR)/lib/pkgconfig:$(SLEPC_DIR)/$(PETSC_ARCH)/lib/pkgconfig:)$(PKG_CONFIG_PATH)
export PKG_CONFIG_PATH
HAVE_PKGS := $(shell pkg-config --exists $(PKGS) 2>/dev/null && echo yes)

ifeq ($(HAVE_PKGS),yes)
CC        := $(shell pkg-config --variable=ccompiler PETSc 2>/dev/null || echo mpicc)
PKG_CFLAGS:= $(shell pkg-config --cflags $(PKGS))
PKG_LIBS  := $(shell pkg-config --libs $(PKGS))
endif
CFLAGS    ?= -O2 -g
CFLAGS    += -std=c99 -D_POSIX_C_SOURCE=200809L -fPIC -Wall -Wextra -Wno-unused-parameter -Iinclude -Isrc $(PKG_CFLAGS)
LDLIBS    := $(PKG_LIBS) -lm

# The library: one folder per layer (data flow core -> collision -> hcs -> {transport,
# spectrum}; dsmc beside them; compare above both).  The program src/app/ uses the public API only.
LAYERS    := core collision hcs transport spectrum dsmc compare interface
LIB_SRC   := $(foreach l,$(LAYERS),$(wildcard src/$(l)/*.c))
LIB_OBJ   := $(patsubst src/%.c,build/obj/%.o,$(LIB_SRC))
APP_SRC   := $(wildcard src/app/*.c)
APP_OBJ   := $(patsubst src/%.c,build/obj/%.o,$(APP_SRC))
VERSION   := 0.2.0
SOVERSION := 0
LIB       := build/lib/libimmix.a
SHLIB     := build/lib/libimmix.so.$(VERSION)
BIN       := bin/immix
TEST_SRC  := $(wildcard tests/test_*.c)
TEST_BIN  := $(patsubst tests/%.c,build/tests/%,$(TEST_SRC))
BENCH_SRC := $(wildcard tests/bench_*.c)
BENCH_BIN := $(patsubst tests/%.c,build/tests/%,$(BENCH_SRC))
HEADERS   := $(wildcard include/*.h include/immix/*.h) $(wildcard src/*/*.h)
PREFIX    ?= /usr/local
# the Python module goes where Debian's python3 reads it: /usr/lib/python3/dist-packages for
# PREFIX=/usr, PREFIX/lib/python3.X/dist-packages otherwise (on sys.path for /usr/local)
PYVER     := $(shell /usr/bin/python3 -c 'import sys; print("%d.%d" % sys.version_info[:2])' 2>/dev/null || echo 3)
PYDIR     ?= $(if $(filter /usr,$(PREFIX)),$(PREFIX)/lib/python3/dist-packages,$(PREFIX)/lib/python$(PYVER)/dist-packages)

.PHONY: all deps build lib run test check bench bench-mpi validate experiment install clean
all: build

# Install Debian's packages when something is missing (as root, or through sudo).
deps:
	@if ! pkg-config --exists $(PKGS) 2>/dev/null || ! command -v gnuplot >/dev/null 2>&1 || ! /usr/bin/python3 -c "import numpy, matplotlib" >/dev/null 2>&1; then \
	  echo "immix: installing $(DEB_PKGS) from Debian's archive"; \
	  SUDO=; [ "$$(id -u)" = 0 ] || SUDO=sudo; \
	  $$SUDO apt-get update -q && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -q $(DEB_PKGS) openmpi-bin; \
	fi

build: lib $(BIN) $(TEST_BIN) $(BENCH_BIN)
lib: $(LIB) $(SHLIB)

build/obj/%.o: src/%.c $(HEADERS)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) -c $< -o $@

$(LIB): $(LIB_OBJ)
	@mkdir -p $(@D)
	rm -f $@ && ar rcs $@ $^

$(SHLIB): $(LIB_OBJ)
	@mkdir -p $(@D)
	$(CC) -shared -Wl,-soname,libimmix.so.$(SOVERSION) $^ $(LDLIBS) -o $@
	ln -sf libimmix.so.$(VERSION) build/lib/libimmix.so.$(SOVERSION)
	ln -sf libimmix.so.$(SOVERSION) build/lib/libimmix.so

$(BIN): $(APP_OBJ) $(LIB)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) $(APP_OBJ) $(LIB) $(LDLIBS) -o $@

build/tests/%: tests/%.c $(wildcard tests/*.h) $(LIB) $(HEADERS)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) -Itests $< $(LIB) $(LDLIBS) -o $@

# The targets a newcomer types: each brings its dependencies and builds first.
run: deps
	@$(MAKE) --no-print-directory build
	@sh scripts/run-paper.sh

test: deps
	@$(MAKE) --no-print-directory build
	@sh tests/run.sh

check: build
	@sh tests/run.sh

# make bench: the benchmark programs (tests/bench.sh), then this commit's program against the
# commit before (tests/bench_compare.sh; BENCH_BASE=rev picks another, BENCH_ROUNDS the rounds)
bench: deps
	@$(MAKE) --no-print-directory build
	@sh tests/bench.sh; rc=$$?; sh tests/bench_compare.sh || rc=1; exit $$rc

# 2 MPI ranks against 1 on a run of about 35 s per rank-1 run (tests/bench_mpi.sh; run it on
# an otherwise idle machine: the speed-up measures the cores left free by other jobs)
bench-mpi: deps
	@$(MAKE) --no-print-directory build
	@sh tests/bench_mpi.sh

validate: deps
	@$(MAKE) --no-print-directory build
	@sh tests/validate.sh

# the decisive experiment (docs/dsmc_spatial.md sect. 6d: measured instability lengths, waves in
# boxes below them, 4 seeds, fit-window family, NS and Boltzmann responses; CPU time in
# build/experiment/cost.log); the single runs of options/experiments/: sh scripts/experiment.sh NAME|all
experiment: deps
	@$(MAKE) --no-print-directory build
	@sh scripts/experiment.sh

# make install PREFIX=...: headers, libimmix.a, libimmix.so (soname libimmix.so.$(SOVERSION)),
# the immix program, pkg-config's immix.pc (Requires: PETSc SLEPc gsl and MPI's C flags) and the
# Python module in PYDIR (it finds PREFIX/lib/libimmix.so from there).
install: lib $(BIN)
	install -d $(DESTDIR)$(PREFIX)/include/immix $(DESTDIR)$(PREFIX)/lib/pkgconfig $(DESTDIR)$(PREFIX)/bin $(DESTDIR)$(PYDIR)/immix
	install -m 644 python/immix/*.py $(DESTDIR)$(PYDIR)/immix/
	install -m 644 include/immix.h $(DESTDIR)$(PREFIX)/include/
	install -m 644 include/immix/*.h $(DESTDIR)$(PREFIX)/include/immix/
	install -m 644 $(LIB) $(DESTDIR)$(PREFIX)/lib/
	install -m 755 $(SHLIB) $(DESTDIR)$(PREFIX)/lib/
	ln -sf libimmix.so.$(VERSION) $(DESTDIR)$(PREFIX)/lib/libimmix.so.$(SOVERSION)
	ln -sf libimmix.so.$(SOVERSION) $(DESTDIR)$(PREFIX)/lib/libimmix.so
	install -m 755 $(BIN) $(DESTDIR)$(PREFIX)/bin/
	sed -e 's|@PREFIX@|$(PREFIX)|' -e 's|@VERSION@|$(VERSION)|' -e 's|@MPI@|$(MPI_PC)|' src/immix.pc.in > $(DESTDIR)$(PREFIX)/lib/pkgconfig/immix.pc

clean:
	rm -rf build bin

# ---------------------------------------------------------------- sanitizer build
# make sanitize: the library, the program and the tests with AddressSanitizer (LeakSanitizer
# included) and UndefinedBehaviorSanitizer into build-san/ and bin-san/ (the normal build/
# and bin/ are not touched), then tests/run.sh against them.  Any finding fails the run;
# tests/lsan.supp suppresses only the leaks of MPI/PETSc/OpenMPI start-up (not immix code).
SAN_FLAGS := -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
SAN_OBJ   := $(patsubst src/%.c,build-san/obj/%.o,$(LIB_SRC))
SAN_AOBJ  := $(patsubst src/%.c,build-san/obj/%.o,$(APP_SRC))
SAN_LIB   := build-san/lib/libimmix.a
SAN_BIN   := bin-san/immix
SAN_TESTS := $(patsubst tests/%.c,build-san/tests/%,$(TEST_SRC))
# fast_unwind_on_malloc=0: full allocation stacks through MPI's frame-pointer-less code (the
# suppressions match on them); disable_dlclose keeps OpenMPI's components' symbols for LSan.
# Reports go to build-san/reports/ (log_path), one file per process with a finding, so that a
# finding fails the run even where a test only looks at the output (CLI tests, mpiexec ranks).
SAN_LOG   := $(CURDIR)/build-san/reports
SAN_ENV   := ASAN_OPTIONS=detect_leaks=1:exitcode=99:fast_unwind_on_malloc=0:log_path=$(SAN_LOG)/asan \
             OMPI_MCA_mca_base_component_disable_dlclose=1 \
             LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp:print_suppressions=0:exitcode=98 \
             UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:exitcode=97:log_path=$(SAN_LOG)/ubsan \
             IMMIX_BIN=$(SAN_BIN) IMMIX_TESTS=build-san/tests
.PHONY: sanitize sanitize-unit sanitize-build sanitize-clean
sanitize: sanitize-build
	@rm -rf $(SAN_LOG) && mkdir -p $(SAN_LOG)
	@$(SAN_ENV) sh tests/run.sh; rc=$$?; n=$$(ls $(SAN_LOG) | wc -l); \
	  if [ $$n -gt 0 ]; then echo "make sanitize: $$n sanitizer report(s) in build-san/reports:"; \
	    for f in $(SAN_LOG)/*; do echo "== $$f"; grep -E 'ERROR|leak of|runtime error|#[0-9]+ .* in (Immix|main|Test|[A-Z][A-Za-z]+ )' $$f | head -n 12; done; fi; \
	  echo "make sanitize: $$n sanitizer report(s)"; [ $$rc -eq 0 ] && [ $$n -eq 0 ]

# make sanitize-unit: the same for the C test programs only (no CLI start-ups): a few
# minutes, run by .ci/run after make test
sanitize-unit: sanitize-build
	@rm -rf $(SAN_LOG) && mkdir -p $(SAN_LOG)
	@$(SAN_ENV) IMMIX_CLI=no sh tests/run.sh; rc=$$?; n=$$(ls $(SAN_LOG) | wc -l); \
	  if [ $$n -gt 0 ]; then for f in $(SAN_LOG)/*; do echo "== $$f"; head -n 30 $$f; done; fi; \
	  echo "make sanitize-unit: $$n sanitizer report(s)"; [ $$rc -eq 0 ] && [ $$n -eq 0 ]

sanitize-build: $(SAN_LIB) $(SAN_BIN) $(SAN_TESTS)

build-san/obj/%.o: src/%.c $(HEADERS)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) $(SAN_FLAGS) -c $< -o $@

$(SAN_LIB): $(SAN_OBJ)
	@mkdir -p $(@D)
	rm -f $@ && ar rcs $@ $^

$(SAN_BIN): $(SAN_AOBJ) $(SAN_LIB)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) $(SAN_FLAGS) $(SAN_AOBJ) $(SAN_LIB) $(LDLIBS) -o $@

build-san/tests/%: tests/%.c $(wildcard tests/*.h) $(SAN_LIB) $(HEADERS)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) $(SAN_FLAGS) -Itests $< $(SAN_LIB) $(LDLIBS) -o $@

sanitize-clean:
	rm -rf build-san bin-san

# ---- fuzz (issue 10): make fuzz runs the seeded fuzz of tests/fuzz.sh over 1e5 parameter
# sets (make test runs 3000 of them inside tests/cli_edges.sh); FUZZ_SEED=N picks the seed.
.PHONY: fuzz
FUZZ_SETS ?= 100000
FUZZ_SEED ?= 20261215
fuzz: build
	@sh tests/fuzz.sh $(FUZZ_SETS) $(FUZZ_SEED)

# ---- mutation testing (issue 21): make mutate applies each mutant of tests/mutate/mutants.txt in a
# scratch copy of the tree, rebuilds, runs the tests mapped to its file (tests/mutate/map.txt) and
# prints the score and the survivors (tests/mutate/README.md: run time, survivors' reasons).
# Not part of make test.  MUTATE_ONLY=REGEX selects mutants, MUTATE_CHECK=1 only checks patterns.
.PHONY: mutate
mutate: build
	@sh scripts/mutate.sh
