// pslg_read.cpp: parser of the pakfsi-pslg 1 format (see pslg.hpp).
#include "pslg.hpp"

#include "text_reader.hpp"

namespace pk {

namespace {

constexpr int kPslgVersion = 1;

/// Reads the 'nodes' section.
///   in [inout] reader positioned before the section;  pslg [inout] receives the nodes
void read_nodes(TextReader& in, Pslg& pslg) {
  const long long n = in.keyword_count("nodes");
  pslg.nodes.resize(static_cast<std::size_t>(n));
  for (long long i = 0; i < n; ++i) {
    in.require_line("node line");
    in.expect_fields(3, "<id> <x> <y>");
    in.expect_id(i + 1, "node");
    PslgNode& node = pslg.nodes[static_cast<std::size_t>(i)];
    node.x = in.real(1, "x");
    node.y = in.real(2, "y");
    node.line = in.line();
  }
}

/// Parses field i of the current line as a node id and returns its 0-based index.
///   in [in] reader;  i [in] field index;  n_nodes [in] number of nodes
int node_index(const TextReader& in, std::size_t i, std::size_t n_nodes) {
  const long long id = in.integer(i, "node id");
  if (id < 1 || id > static_cast<long long>(n_nodes))
    in.fail("node index " + std::to_string(id) + " out of range 1.." + std::to_string(n_nodes));
  return static_cast<int>(id - 1);
}

/// Reads the 'segments' section.
///   in [inout] reader;  pslg [inout] receives the segments
void read_segments(TextReader& in, Pslg& pslg) {
  const long long m = in.keyword_count("segments");
  pslg.segments.resize(static_cast<std::size_t>(m));
  for (long long i = 0; i < m; ++i) {
    in.require_line("segment line");
    in.expect_fields(4, "<id> <n1> <n2> <marker>");
    in.expect_id(i + 1, "segment");
    PslgSegment& s = pslg.segments[static_cast<std::size_t>(i)];
    s.a = node_index(in, 1, pslg.nodes.size());
    s.b = node_index(in, 2, pslg.nodes.size());
    s.marker = static_cast<int>(in.integer(3, "marker"));
    if (s.marker < 1) in.fail("segment marker " + std::to_string(s.marker) + " must be >= 1");
    s.line = in.line();
  }
}

/// Reads the 'holes' section.
///   in [inout] reader;  pslg [inout] receives the hole points
void read_holes(TextReader& in, Pslg& pslg) {
  const long long h = in.keyword_count("holes");
  pslg.holes.resize(static_cast<std::size_t>(h));
  for (long long i = 0; i < h; ++i) {
    in.require_line("hole line");
    in.expect_fields(3, "<id> <x> <y>");
    in.expect_id(i + 1, "hole");
    PslgHole& hole = pslg.holes[static_cast<std::size_t>(i)];
    hole.x = in.real(1, "x");
    hole.y = in.real(2, "y");
    hole.line = in.line();
  }
}

/// Reads the 'refine' section.
///   in [inout] reader;  pslg [inout] receives the refine entries
void read_refine(TextReader& in, Pslg& pslg) {
  const long long k = in.keyword_count("refine");
  pslg.refine.resize(static_cast<std::size_t>(k));
  for (long long i = 0; i < k; ++i) {
    in.require_line("refine line");
    in.expect_fields(4, "<marker> <h_k> <r_k> <g_k>");
    RefineEntry& e = pslg.refine[static_cast<std::size_t>(i)];
    e.marker = static_cast<int>(in.integer(0, "marker"));
    e.h = in.real(1, "h_k");
    e.r = in.real(2, "r_k");
    e.g = in.real(3, "g_k");
    e.line = in.line();
  }
}

}  // namespace

Pslg read_pslg(const std::string& path) {
  TextReader in(path);
  Pslg pslg;
  pslg.file = path;
  in.expect_header("pakfsi-pslg", kPslgVersion);
  read_nodes(in, pslg);
  read_segments(in, pslg);
  read_holes(in, pslg);
  pslg.h_global = in.keyword_real("size");
  pslg.size_line = in.line();
  pslg.min_angle_deg = in.keyword_real("min_angle");
  pslg.min_angle_line = in.line();
  read_refine(in, pslg);
  in.expect_end("refine");
  return pslg;
}

}  // namespace pk
