// text_reader.hpp: line-oriented reader of the pakfsi mesh formats (pslg, trimesh, quadmesh).
// Whitespace-separated fields; '#' starts a comment (to the end of the line); blank lines are
// skipped. Every error names the file and the line.
#ifndef PAKFSI_TEXT_READER_HPP
#define PAKFSI_TEXT_READER_HPP

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace pk {

/// Reads a whole text file and walks its data lines, splitting each into fields.
class TextReader {
 public:
  /// Opens and reads the file.
  ///   path [in] file name; a missing or unreadable file is a bad-input error (exit 2)
  explicit TextReader(const std::string& path);

  /// Advances to the next data line; returns false at the end of the file.
  bool next_line();
  /// Advances to the next data line; at the end of the file fails with "missing <what>".
  ///   what [in] what was expected, e.g. "'segments' line"
  void require_line(const char* what);
  /// Fails unless no data line is left.
  ///   after [in] name of the last section, for the message
  void expect_end(const char* after);

  /// 1-based number of the current line in the file.
  int line() const { return line_; }
  /// The file name.
  const std::string& file() const { return path_; }
  /// Number of fields of the current line.
  std::size_t field_count() const { return fields_.size(); }
  /// Field i (0-based) of the current line.
  std::string_view field(std::size_t i) const { return fields_[i]; }

  /// Fails unless the current line has exactly n fields ("short line" / "garbled line").
  ///   n    [in] expected number of fields
  ///   form [in] the expected form, e.g. "<id> <x> <y>"
  void expect_fields(std::size_t n, const char* form) const;
  /// Parses field i as a finite decimal number.
  ///   i    [in] field index;  what [in] field name for the message
  double real(std::size_t i, const char* what) const;
  /// Parses field i as an integer that fits into int.
  ///   i    [in] field index;  what [in] field name for the message
  long long integer(std::size_t i, const char* what) const;
  /// Reads a line "<keyword> <count>" and returns the count (>= 0).
  ///   keyword [in] the expected first field, e.g. "nodes"
  long long keyword_count(const char* keyword);
  /// Reads a line "<keyword> <value>" and returns the value (finite real).
  ///   keyword [in] the expected first field, e.g. "size"
  double keyword_real(const char* keyword);
  /// Checks the first data line is "<format> <version>".
  ///   format [in] e.g. "pakfsi-pslg";  version [in] supported version, e.g. 1
  void expect_header(const char* format, int version);
  /// Checks that field 0 of the current line is the consecutive id expected.
  ///   expected [in] the 1-based id that must come next;  what [in] e.g. "node"
  void expect_id(long long expected, const char* what) const;

  /// Throws a bad-input error at the current line.
  ///   message [in] what is wrong
  [[noreturn]] void fail(const std::string& message) const;

 private:
  std::string path_;
  std::string text_;
  std::size_t pos_ = 0;
  int line_ = 0;
  std::vector<std::string_view> fields_;
};

}  // namespace pk

#endif
