# cpp_assembly: the C solver layer -> $(PKSOLVER_LIB) (COO->CSR, MUMPS under MPI with METIS
# ordering, UMFPACK, MPI worker loop). Usage: make [PROFILE=debug]
include ../config.mk

OBJDIR := $(BUILD)/cpp_assembly
SRCS   := $(wildcard *.c)
OBJS   := $(patsubst %.c,$(OBJDIR)/%.o,$(SRCS))
HDRS   := pakfsi_c.h pk_internal.h

.PHONY: all clean
all: $(PKSOLVER_LIB)

$(PKSOLVER_LIB): $(OBJS)
	@mkdir -p $(LIBDIR)
	rm -f $@
	ar rcs $@ $(OBJS)

$(OBJDIR)/%.o: %.c $(HDRS)
	@mkdir -p $(OBJDIR)
	$(CC) $(CFLAGS) -c $< -o $@

clean:
	rm -f $(OBJS) $(PKSOLVER_LIB)
