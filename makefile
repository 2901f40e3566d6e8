# immix — exact transport of inelastic Maxwell mixtures.
#   make run    reproduce the paper's figures (installs dependencies, builds)
#   make test   run the test suite (installs dependencies, builds)
#   make bench  benchmarks (ratios measured in one run)
#   make validate  long statistical DSMC validation
# Builds with Debian's PETSc/SLEPc/GSL through pkg-config; PETSC_DIR / SLEPC_DIR are
# honoured when set (their lib/pkgconfig is searched first).

PKGS      := PETSc SLEPc gsl
DEB_PKGS  := pkg-config petsc-dev slepc-dev libgsl-dev gnuplot-nox
PKG_CONFIG_PATH := $(if $(PETSC_DIR),$(PETSC_DIR)/lib/pkgconfig:$(PETSC_DIR)/$(PETSC_ARCH)/lib/pkgconfig:)$(if $(SLEPC_DIR),$(SLEPC_DIR)/lib/pkgconfig:$(SLEPC_DIR)/$(PETSC_ARCH)/lib/pkgconfig:)$(PKG_CONFIG_PATH)
export PKG_CONFIG_PATH
HAVE_PKGS := $(shell pkg-config --exists $(PKGS) 2>/dev/null && echo yes)

ifeq ($(HAVE_PKGS),yes)
CC        := $(shell pkg-config --variable=ccompiler PETSc 2>/dev/null || echo mpicc)
PKG_CFLAGS:= $(shell pkg-config --cflags $(PKGS))
PKG_LIBS  := $(shell pkg-config --libs $(PKGS))
endif
CFLAGS    ?= -O2 -g
CFLAGS    += -std=c99 -D_POSIX_C_SOURCE=200809L -Wall -Wextra -Wno-unused-parameter -Iinclude $(PKG_CFLAGS)
LDLIBS    := $(PKG_LIBS) -lm

LIB_SRC   := $(filter-out src/immix.c,$(wildcard src/*.c))
LIB_OBJ   := $(patsubst src/%.c,build/obj/%.o,$(LIB_SRC))
LIB       := build/libimmix.a
BIN       := bin/immix
TEST_SRC  := $(wildcard tests/test_*.c)
TEST_BIN  := $(patsubst tests/%.c,build/tests/%,$(TEST_SRC))
BENCH_SRC := $(wildcard tests/bench_*.c)
BENCH_BIN := $(patsubst tests/%.c,build/tests/%,$(BENCH_SRC))
HEADERS   := $(wildcard include/immix/*.h)

.PHONY: all deps build run test check bench validate clean
all: build

# Install Debian's packages when something is missing (as root, or through sudo).
deps:
	@if ! pkg-config --exists $(PKGS) 2>/dev/null || ! command -v gnuplot >/dev/null 2>&1; then \
	  echo "immix: installing $(DEB_PKGS) from Debian's archive"; \
	  SUDO=; [ "$$(id -u)" = 0 ] || SUDO=sudo; \
	  $$SUDO apt-get update -q && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -q $(DEB_PKGS) openmpi-bin; \
	fi

build: $(BIN) $(TEST_BIN) $(BENCH_BIN)

build/obj/%.o: src/%.c $(HEADERS)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) -c $< -o $@

$(LIB): $(LIB_OBJ)
	@mkdir -p $(@D)
	ar rcs $@ $^

$(BIN): src/immix.c $(LIB) $(HEADERS)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) $< $(LIB) $(LDLIBS) -o $@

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

bench: deps
	@$(MAKE) --no-print-directory build
	@sh tests/bench.sh

validate: deps
	@$(MAKE) --no-print-directory build
	@sh tests/validate.sh

clean:
	rm -rf build bin
