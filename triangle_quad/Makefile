# triangle_quad/: the mesh tools meshgen (CGAL constrained Delaunay + refinement) and tri2quad.
#   make -C triangle_quad [PROFILE=debug]   builds $(BIN)/meshgen and $(BIN)/tri2quad
include ../config.mk

OBJDIR   := $(BUILD)/triangle_quad
COMMON   := tool_error text_reader box_tree mesh_files
MESHGEN  := $(COMMON) pslg_read pslg_check size_field mesh_generate meshgen_main
TRI2QUAD := $(COMMON) quad_convert tri2quad_main

.PHONY: all clean
all: $(BIN)/meshgen $(BIN)/tri2quad

$(BIN)/meshgen: $(MESHGEN:%=$(OBJDIR)/%.o) | $(BIN)
	$(CXX) $(CXXFLAGS) -o $@ $^ $(CGAL_LIBS)

$(BIN)/tri2quad: $(TRI2QUAD:%=$(OBJDIR)/%.o) | $(BIN)
	$(CXX) $(CXXFLAGS) -o $@ $^

$(OBJDIR)/%.o: %.cpp | $(OBJDIR)
	$(CXX) $(CXXFLAGS) -MMD -MP -c $< -o $@

$(OBJDIR) $(BIN):
	mkdir -p $@

-include $(wildcard $(OBJDIR)/*.d)

clean:
	rm -rf $(OBJDIR) $(BIN)/meshgen $(BIN)/tri2quad
