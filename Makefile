# pakfsi top-level Makefile: builds every folder into bin/ (programs) and build/<profile>/ (objects).
#   make            build everything (installs missing Debian packages first)
#   make run        build, then run the default scene (inputs/ctc_capillary.dat, or DEFAULT_DECK=...)
#                   and print its summary and a picture of the final state (scripts/scene_report)
#   make test       build, then run the whole test suite (ends with "N passed, N failed, N skipped")
#   make bench      build, then run the benchmarks (bench/)
#   make debug      build with run-time checks (-fcheck=all -finit-real=snan -ffpe-trap=...)
#                   into build/debug/bin; run the tests under it with  make test PROFILE=debug
#   make clean      remove bin/ and build/
include config.mk

# The CTC capillary scene (issue 5) becomes the default once it exists; until then the
# axisymmetric held sphere in a tube (FSI path, ~5 s).
DEFAULT_DECK ?= $(firstword $(wildcard inputs/ctc_capillary.dat) inputs/examples/fsi_sphere_tube.dat)
RUN_OUT      ?= runs/default
SUBDIRS      := pak_f77 cpp_assembly triangle_quad api_f95 tests

.PHONY: all deps run test bench debug clean $(SUBDIRS) dirs
all: deps dirs $(SUBDIRS)

deps:
	@bash scripts/install_deps.sh

# Each profile has its own objects and programs (config.mk: BUILD, BIN).
dirs:
	@mkdir -p $(BUILD) $(BIN)
	@echo $(PROFILE) > $(BIN)/.profile

pak_f77 cpp_assembly triangle_quad: deps dirs
	@$(MAKE) --no-print-directory -C $@ PROFILE=$(PROFILE)
api_f95: pak_f77 cpp_assembly
	@$(MAKE) --no-print-directory -C $@ PROFILE=$(PROFILE)
tests: api_f95 triangle_quad
	@$(MAKE) --no-print-directory -C $@ PROFILE=$(PROFILE)

# The run, then its account (scripts/scene_report: outcome, deformation, volume, wall time, a PNG
# of the final state), also after a failed run that wrote its summary; the exit code is pakfsi's.
run: all
	@mkdir -p $(dir $(RUN_OUT))
	$(BIN)/pakfsi $(DEFAULT_DECK) --out $(RUN_OUT); rc=$$?; \
	  if [ -f $(RUN_OUT)/summary.json ]; then \
	    scripts/scene_report $(RUN_OUT) --deck $(DEFAULT_DECK) || [ $$rc -ne 0 ] || rc=1; fi; \
	  exit $$rc

test: all
	@/usr/bin/python3 tests/run_tests.py --profile $(PROFILE)

bench: all
	@/usr/bin/python3 bench/run_bench.py

debug:
	@$(MAKE) --no-print-directory PROFILE=debug all

clean:
	rm -rf build bin
