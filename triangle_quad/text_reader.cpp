// text_reader.cpp: see text_reader.hpp.
#include "text_reader.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "tool_error.hpp"

namespace pk {

namespace {

/// True for the field separators of the formats (space, tab, carriage return).
///   c [in] character
bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

}  // namespace

TextReader::TextReader(const std::string& path) : path_(path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw_input_error(path, 0, "cannot open file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw_input_error(path, 0, "cannot read file");
  text_ = buffer.str();
}

bool TextReader::next_line() {
  while (pos_ < text_.size()) {
    std::size_t end = text_.find('\n', pos_);
    if (end == std::string::npos) end = text_.size();
    std::string_view content(text_.data() + pos_, end - pos_);
    pos_ = end + 1;
    ++line_;
    const std::size_t hash = content.find('#');
    if (hash != std::string_view::npos) content = content.substr(0, hash);
    fields_.clear();
    std::size_t i = 0;
    while (i < content.size()) {
      while (i < content.size() && is_blank(content[i])) ++i;
      const std::size_t start = i;
      while (i < content.size() && !is_blank(content[i])) ++i;
      if (i > start) fields_.push_back(content.substr(start, i - start));
    }
    if (!fields_.empty()) return true;
  }
  fields_.clear();
  return false;
}

void TextReader::require_line(const char* what) {
  if (!next_line()) throw_input_error(path_, line_, std::string("unexpected end of file: missing ") + what);
}

void TextReader::expect_end(const char* after) {
  if (next_line()) fail(std::string("unexpected content after the '") + after + "' section");
}

void TextReader::expect_fields(std::size_t n, const char* form) const {
  if (fields_.size() < n)
    fail("short line: expected " + std::to_string(n) + " fields '" + form + "', found " +
         std::to_string(fields_.size()));
  if (fields_.size() > n)
    fail("garbled line: expected " + std::to_string(n) + " fields '" + form + "', found " +
         std::to_string(fields_.size()));
}

double TextReader::real(std::size_t i, const char* what) const {
  std::string_view f = fields_[i];
  if (!f.empty() && f[0] == '+') f.remove_prefix(1);
  double value = 0.0;
  const auto res = std::from_chars(f.data(), f.data() + f.size(), value);
  if (res.ec == std::errc::result_out_of_range)
    fail(std::string("garbled line: ") + what + " '" + std::string(fields_[i]) + "' is out of range");
  if (res.ec != std::errc() || res.ptr != f.data() + f.size())
    fail(std::string("garbled line: ") + what + " '" + std::string(fields_[i]) + "' is not a number");
  if (!std::isfinite(value))
    fail(std::string("garbled line: ") + what + " '" + std::string(fields_[i]) + "' is not finite");
  return value;
}

long long TextReader::integer(std::size_t i, const char* what) const {
  std::string_view f = fields_[i];
  if (!f.empty() && f[0] == '+') f.remove_prefix(1);
  long long value = 0;
  const auto res = std::from_chars(f.data(), f.data() + f.size(), value);
  if (res.ec != std::errc() || res.ptr != f.data() + f.size() ||
      value > std::numeric_limits<int>::max() || value < std::numeric_limits<int>::min())
    fail(std::string("garbled line: ") + what + " '" + std::string(fields_[i]) + "' is not an integer");
  return value;
}

long long TextReader::keyword_count(const char* keyword) {
  require_line((std::string("'") + keyword + "' line").c_str());
  if (fields_[0] != keyword) fail(std::string("expected '") + keyword + " <count>', found '" + std::string(fields_[0]) + "'");
  expect_fields(2, (std::string(keyword) + " <count>").c_str());
  const long long n = integer(1, "count");
  if (n < 0) fail(std::string("negative ") + keyword + " count");
  return n;
}

double TextReader::keyword_real(const char* keyword) {
  require_line((std::string("'") + keyword + "' line").c_str());
  if (fields_[0] != keyword) fail(std::string("expected '") + keyword + " <value>', found '" + std::string(fields_[0]) + "'");
  expect_fields(2, (std::string(keyword) + " <value>").c_str());
  return real(1, keyword);
}

void TextReader::expect_header(const char* format, int version) {
  if (!next_line()) throw_input_error(path_, line_, std::string("bad header: empty file, expected '") + format + " " + std::to_string(version) + "'");
  if (fields_[0] != format)
    fail(std::string("bad header: expected '") + format + " " + std::to_string(version) + "', found '" + std::string(fields_[0]) + "'");
  if (fields_.size() != 2)
    fail(std::string("bad header: expected '") + format + " <version>'");
  long long v = 0;
  const std::string_view f = fields_[1];
  const auto res = std::from_chars(f.data(), f.data() + f.size(), v);
  if (res.ec != std::errc() || res.ptr != f.data() + f.size() || v != version)
    fail(std::string("bad version: '") + std::string(f) + "', this program reads " + format + " version " + std::to_string(version));
}

void TextReader::expect_id(long long expected, const char* what) const {
  const long long id = integer(0, "id");
  if (id != expected)
    fail(std::string("bad ") + what + " id " + std::to_string(id) + ": ids must be consecutive from 1, expected " + std::to_string(expected));
}

void TextReader::fail(const std::string& message) const { throw_input_error(path_, line_, message); }

}  // namespace pk
