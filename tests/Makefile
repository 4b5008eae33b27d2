# Builds the compiled test programs into $(TESTBIN). Each test area adds its programs in its own
# fragment tests/<area>/tests.mk (appending to TEST_PROGRAMS and giving their rules).
include ../config.mk
.DEFAULT_GOAL := all
TEST_PROGRAMS :=
include $(wildcard */tests.mk)

.PHONY: all
all: $(TEST_PROGRAMS)
