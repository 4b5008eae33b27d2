# tests/verification: compiled helpers of the verification tests and benchmarks (the tests
# themselves are scripts). transfer_bench drives api_f95/mesh/field_transfer for bench/fsi_bench.py;
# it is not a test (no test_ prefix), built here because it links the solver library.
VERIFICATION_PROGRAMS := $(TESTBIN)/transfer_bench
TEST_PROGRAMS += $(VERIFICATION_PROGRAMS)

$(TESTBIN)/transfer_bench: verification/transfer_bench.f90 $(PAKAPI_LIB) $(PAKF77_LIB) $(PKSOLVER_LIB)
	@mkdir -p $(TESTBIN) $(BUILD)/tests/verification
	$(FC) $(F95FLAGS) $(HDF5_CFLAGS) -I$(MODDIR) -J$(BUILD)/tests/verification $< -o $@ \
	  $(PAKAPI_LIB) $(PAKF77_LIB) $(HDF5_FLIBS) $(PKSOLVER_LIBS)
