# pak_f77: fixed-form Fortran 77 element kernels -> $(PAKF77_LIB).
# One routine per file, named after the routine; families in sub-folders.
include ../config.mk

OBJDIR  := $(BUILD)/pak_f77
SOURCES := $(wildcard */*.f)
OBJECTS := $(patsubst %.f,$(OBJDIR)/%.o,$(SOURCES))

.PHONY: all clean
all: $(PAKF77_LIB)

$(PAKF77_LIB): $(OBJECTS)
	@mkdir -p $(dir $@)
	rm -f $@
	ar rcs $@ $^

# Named PRM/IOPT slots and material codes of the solid kernels (one include, solid/SOLPAR.inc).
$(filter $(OBJDIR)/solid/%,$(OBJECTS)): solid/SOLPAR.inc

$(OBJDIR)/%.o: %.f
	@mkdir -p $(dir $@)
	$(FC) $(F77FLAGS) -Isolid -c $< -o $@

clean:
	rm -rf $(OBJDIR) $(PAKF77_LIB)
