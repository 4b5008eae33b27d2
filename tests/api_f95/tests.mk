# tests/api_f95: compiled tests of the API modules (linked with the whole solver).
API_TESTS := $(TESTBIN)/test_mms $(TESTBIN)/test_transfer $(TESTBIN)/test_passage_watch \
  $(TESTBIN)/test_interface_pressure $(TESTBIN)/test_solid_rezone $(TESTBIN)/test_target_smooth
TEST_PROGRAMS += $(API_TESTS)

# api_test_kit.f90 (check reporting) is compiled into every test.
$(TESTBIN)/test_%: api_f95/test_%.f90 api_f95/api_test_kit.f90 $(PAKAPI_LIB) $(PAKF77_LIB) \
    $(PKSOLVER_LIB)
	@mkdir -p $(TESTBIN) $(BUILD)/tests/api_f95
	$(FC) $(F95FLAGS) $(HDF5_CFLAGS) -I$(MODDIR) -J$(BUILD)/tests/api_f95 \
	  api_f95/api_test_kit.f90 $< -o $@ \
	  $(PAKAPI_LIB) $(PAKF77_LIB) $(HDF5_FLIBS) $(PKSOLVER_LIBS)
