// tool_error.cpp: error reporting of the mesh tools (see tool_error.hpp).
#include "tool_error.hpp"

#include <cstdio>

namespace pk {

void throw_input_error(const std::string& file, int line, const std::string& message) {
  std::string where = file;
  if (line > 0) where += ":" + std::to_string(line);
  throw ToolError(kExitBadInput, where + ": " + message);
}

void throw_internal_error(const std::string& message) { throw ToolError(kExitInternal, message); }

void print_error(const std::string& routine, const std::string& message) {
  std::fflush(stdout);
  std::fprintf(stderr, "*ERROR in %s: %s\n", routine.c_str(), message.c_str());
  std::fflush(stderr);
}

void print_warning(const std::string& routine, const std::string& message) {
  std::fprintf(stderr, "*WARNING in %s: %s\n", routine.c_str(), message.c_str());
}

}  // namespace pk
