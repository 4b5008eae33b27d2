# tests/tools: outputs (json_writer, csv_writer, results_hdf5), numdiff, golden driver, test runner.
# Included by tests/Makefile after config.mk. Compiles the three output modules (and pakfsi_kinds,
# output_status) with F95FLAGS + HDF5_CFLAGS (objects in $(BUILD)/tests/tools, modules in
# $(MODDIR)) and builds
#   $(TESTBIN)/tools_write_outputs  writer driven by tests/tools/test_outputs.py (not a test itself)
#   $(TESTBIN)/test_output_errors   checks the stat/message of every misuse of the three modules
TOOLS_SRC     := $(TOP)/tests/tools
TOOLS_OBJ     := $(BUILD)/tests/tools
TOOLS_MODULES := pakfsi_kinds output_status json_writer csv_writer results_hdf5
TOOLS_MOD_OBJS := $(addprefix $(TOOLS_OBJ)/,$(addsuffix .o,$(TOOLS_MODULES)))
TOOLS_FFLAGS  := $(F95FLAGS) $(HDF5_CFLAGS) -I$(MODDIR)

TEST_PROGRAMS += $(TESTBIN)/tools_write_outputs $(TESTBIN)/test_output_errors

$(TOOLS_OBJ) $(MODDIR) $(TESTBIN):
	@mkdir -p $@

$(TOOLS_OBJ)/pakfsi_kinds.o: $(TOP)/api_f95/base/pakfsi_kinds.f90 | $(TOOLS_OBJ) $(MODDIR)
	$(FC) $(TOOLS_FFLAGS) -J$(MODDIR) -c $< -o $@
$(TOOLS_OBJ)/%.o: $(TOP)/api_f95/output/%.f90 | $(TOOLS_OBJ) $(MODDIR)
	$(FC) $(TOOLS_FFLAGS) -J$(MODDIR) -c $< -o $@

$(TOOLS_OBJ)/json_writer.o $(TOOLS_OBJ)/csv_writer.o $(TOOLS_OBJ)/results_hdf5.o: \
  $(TOOLS_OBJ)/pakfsi_kinds.o $(TOOLS_OBJ)/output_status.o

$(TESTBIN)/tools_write_outputs: $(TOOLS_SRC)/write_outputs.f90 $(TOOLS_MOD_OBJS) | $(TESTBIN)
	$(FC) $(TOOLS_FFLAGS) -J$(TOOLS_OBJ) $< $(TOOLS_MOD_OBJS) $(HDF5_FLIBS) -o $@

$(TESTBIN)/test_output_errors: $(TOOLS_SRC)/output_errors.f90 $(TOOLS_MOD_OBJS) | $(TESTBIN)
	$(FC) $(TOOLS_FFLAGS) -J$(TOOLS_OBJ) $< $(TOOLS_MOD_OBJS) $(HDF5_FLIBS) -o $@
