# tests/cpp_assembly: compiled tests of the C solver layer and of the Fortran<->C bridge.
# Included by tests/Makefile after config.mk. test_solver_mpi.sh (2 MPI ranks) is a script here.
CPPA_DIR    := $(TOP)/tests/cpp_assembly
CPPA_OBJ    := $(BUILD)/tests/cpp_assembly
# c_bridge and pakfsi_kinds are compiled here with F95FLAGS, modules kept in a private folder,
# so that this test does not depend on the state of api_f95's build.
CPPA_MOD    := $(CPPA_OBJ)/mod
CPPA_CFLAGS := $(CFLAGS) -I$(TOP)/cpp_assembly
CPPA_TESTS  := $(TESTBIN)/test_coo_csr $(TESTBIN)/test_solver_stokes $(TESTBIN)/test_c_bridge
TEST_PROGRAMS += $(CPPA_TESTS)

$(CPPA_OBJ)/%.o: $(CPPA_DIR)/%.c $(CPPA_DIR)/test_support.h $(TOP)/cpp_assembly/pakfsi_c.h
	@mkdir -p $(CPPA_OBJ)
	$(CC) $(CPPA_CFLAGS) -c $< -o $@

$(TESTBIN)/test_coo_csr: $(CPPA_OBJ)/test_coo_csr.o $(CPPA_OBJ)/test_support.o $(PKSOLVER_LIB)
	@mkdir -p $(TESTBIN)
	$(FC) -o $@ $(CPPA_OBJ)/test_coo_csr.o $(CPPA_OBJ)/test_support.o $(PKSOLVER_LIBS)

$(TESTBIN)/test_solver_stokes: $(CPPA_OBJ)/test_solver_stokes.o $(CPPA_OBJ)/test_support.o \
                               $(PKSOLVER_LIB)
	@mkdir -p $(TESTBIN)
	$(FC) -o $@ $(CPPA_OBJ)/test_solver_stokes.o $(CPPA_OBJ)/test_support.o $(PKSOLVER_LIBS)

$(CPPA_OBJ)/pakfsi_kinds.o: $(TOP)/api_f95/base/pakfsi_kinds.f90
	@mkdir -p $(CPPA_MOD)
	$(FC) $(F95FLAGS) -J$(CPPA_MOD) -c $< -o $@

$(CPPA_OBJ)/c_bridge.o: $(TOP)/api_f95/solver/c_bridge.f90 $(CPPA_OBJ)/pakfsi_kinds.o
	$(FC) $(F95FLAGS) -J$(CPPA_MOD) -c $< -o $@

$(CPPA_OBJ)/test_c_bridge.o: $(CPPA_DIR)/test_c_bridge.f90 $(CPPA_OBJ)/c_bridge.o
	$(FC) $(F95FLAGS) -J$(CPPA_MOD) -c $< -o $@

$(TESTBIN)/test_c_bridge: $(CPPA_OBJ)/test_c_bridge.o $(CPPA_OBJ)/c_bridge.o \
                          $(CPPA_OBJ)/pakfsi_kinds.o $(PKSOLVER_LIB)
	@mkdir -p $(TESTBIN)
	$(FC) -o $@ $(CPPA_OBJ)/test_c_bridge.o $(CPPA_OBJ)/c_bridge.o $(CPPA_OBJ)/pakfsi_kinds.o \
	  $(PKSOLVER_LIBS)
