# tests/scripts: the compiled unit test of the deck-parameter expression evaluator (the scripts'
# tests are the executable test_* scripts of this folder). Linked with the whole API like
# tests/api_f95.
SCRIPTS_TESTS := $(TESTBIN)/test_deck_expressions
TEST_PROGRAMS += $(SCRIPTS_TESTS)

$(TESTBIN)/test_deck_expressions: scripts/test_deck_expressions.f90 $(PAKAPI_LIB) $(PAKF77_LIB) $(PKSOLVER_LIB)
	@mkdir -p $(TESTBIN) $(BUILD)/tests/scripts
	$(FC) $(F95FLAGS) $(HDF5_CFLAGS) -I$(MODDIR) -J$(BUILD)/tests/scripts $< -o $@ \
	  $(PAKAPI_LIB) $(PAKF77_LIB) $(HDF5_FLIBS) $(PKSOLVER_LIBS)
