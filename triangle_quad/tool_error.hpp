// tool_error.hpp: exit codes and the one error type of meshgen and tri2quad.
// An error is thrown as ToolError, unwinds (so nothing half-written survives) and is printed once
// by print_error() in main as the grep-able line "*ERROR in <tool>: <message>".
#ifndef PAKFSI_TOOL_ERROR_HPP
#define PAKFSI_TOOL_ERROR_HPP

#include <stdexcept>
#include <string>

namespace pk {

/// Documented exit codes of the mesh tools.
enum ExitCode : int {
  kExitOk = 0,        ///< success
  kExitInternal = 1,  ///< internal failure (CGAL exception, broken invariant)
  kExitBadInput = 2   ///< bad input file, bad option, unwritable output
};

/// Error carrying its exit code; what() is the message without the "*ERROR in" prefix.
class ToolError : public std::runtime_error {
 public:
  /// Makes an error.
  ///   code    [in] exit code the program will end with (kExitBadInput or kExitInternal)
  ///   message [in] one-line description, e.g. "in.pslg:12: duplicate node 7"
  ToolError(ExitCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
  /// Returns the exit code of this error.
  ExitCode code() const { return code_; }

 private:
  ExitCode code_;
};

/// Throws a bad-input error located at a line of an input file.
///   file    [in] input file name as given on the command line
///   line    [in] 1-based line number in that file (0: no line, e.g. a missing file)
///   message [in] what is wrong
[[noreturn]] void throw_input_error(const std::string& file, int line, const std::string& message);

/// Throws an internal error (exit code 1).
///   message [in] what went wrong
[[noreturn]] void throw_internal_error(const std::string& message);

/// Prints "*ERROR in <routine>: <message>" as one line on stderr.
///   routine [in] program or routine name, e.g. "meshgen"
///   message [in] the message
void print_error(const std::string& routine, const std::string& message);

/// Prints "*WARNING in <routine>: <message>" as one line on stderr.
///   routine [in] program or routine name
///   message [in] the message
void print_warning(const std::string& routine, const std::string& message);

}  // namespace pk

#endif
