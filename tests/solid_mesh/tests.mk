# tests/solid_mesh: test_solid_meshes, the structured solid meshes of api_f95/solid/solid_meshes.f90
# (rectangles, O-grid disks, half disks). Built from the few api_f95 modules it needs, with the
# stand-in c_bridge of tests/deck (pk_abort only), so it needs neither MPI nor the C layer and
# does not depend on the rest of libpakapi. Objects and modules go to $(BUILD)/tests/solid_mesh.
SOLID_MESH_TEST_OBJDIR := $(BUILD)/tests/solid_mesh
SOLID_MESH_TEST_SOURCES := $(TOP)/api_f95/base/pakfsi_kinds.f90 $(TOP)/api_f95/model/material_laws.f90 \
  $(TOP)/api_f95/model/model_types.f90 \
  $(TOP)/api_f95/mesh/mesh_types.f90 $(TOP)/tests/deck/c_bridge_standin.f90 \
  $(TOP)/api_f95/base/error_handling.f90 $(TOP)/api_f95/solid/solid_meshes.f90 \
  $(TOP)/tests/solid_mesh/test_solid_meshes.f90

TEST_PROGRAMS += $(TESTBIN)/test_solid_meshes

# The sources are compiled in the order above (module dependencies) in one rule.
$(TESTBIN)/test_solid_meshes: $(SOLID_MESH_TEST_SOURCES)
	@mkdir -p $(SOLID_MESH_TEST_OBJDIR) $(TESTBIN)
	$(FC) $(F95FLAGS) -J$(SOLID_MESH_TEST_OBJDIR) -I$(SOLID_MESH_TEST_OBJDIR) \
	  $(SOLID_MESH_TEST_SOURCES) -o $@
