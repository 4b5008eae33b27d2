// mesh_files.cpp: see mesh_files.hpp.
#include "mesh_files.hpp"

#include <charconv>
#include <cstdio>
#include <initializer_list>

#include "text_reader.hpp"
#include "tool_error.hpp"

namespace pk {

namespace {

constexpr int kTrimeshVersion = 1;
constexpr int kQuadmeshVersion = 1;
constexpr int kQuadmesh9Version = 2;

/// Appends printf-formatted text to out.
///   out [inout] text;  fmt [in] printf format;  ... [in] values
template <class... Args>
void append(std::string& out, const char* fmt, Args... args) {
  char buf[160];
  const int n = std::snprintf(buf, sizeof buf, fmt, args...);
  out.append(buf, static_cast<std::size_t>(n));
}

/// Significant digits of written coordinates: 17 makes the text -> double round trip exact.
constexpr int kCoordinateDigits = 17;

/// Appends a space and value with 17 significant digits, as printf's %.17g does (but faster).
///   out [inout] text;  value [in] number
void append_coordinate(std::string& out, double value) {
  char buf[40];
  buf[0] = ' ';
  const auto res = std::to_chars(buf + 1, buf + sizeof buf, value, std::chars_format::general, kCoordinateDigits);
  out.append(buf, static_cast<std::size_t>(res.ptr - buf));
}

/// Appends a space (unless first) and an integer.
///   out [inout] text;  value [in] integer;  first [in] true for the first field of a line
void append_integer(std::string& out, long long value, bool first = false) {
  char buf[24];
  char* p = buf;
  if (!first) *p++ = ' ';
  const auto res = std::to_chars(p, buf + sizeof buf, value);
  out.append(buf, static_cast<std::size_t>(res.ptr - buf));
}

/// Appends one line of integers "v0 v1 ... vn" (the record of a cell or edge).
///   out [inout] text;  values [in] the integers
void append_record(std::string& out, std::initializer_list<long long> values) {
  bool first = true;
  for (long long v : values) {
    append_integer(out, v, first);
    first = false;
  }
  out.push_back('\n');
}

/// Appends the "nodes N" section with 17 significant digits (exact round trip).
///   out [inout] text;  nodes [in] nodes
void append_nodes(std::string& out, const MeshNodes& nodes) {
  append(out, "nodes %zu\n", nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    append_integer(out, static_cast<long long>(i) + 1, true);
    append_coordinate(out, nodes.x[i]);
    append_coordinate(out, nodes.y[i]);
    append_integer(out, nodes.marker[i]);
    out.push_back('\n');
  }
}

/// Appends the "edges E" section.
///   out [inout] text;  edges [in] boundary edges
void append_edges(std::string& out, const std::vector<MarkedEdge>& edges) {
  append(out, "edges %zu\n", edges.size());
  for (std::size_t i = 0; i < edges.size(); ++i)
    append_record(out, {static_cast<long long>(i) + 1, edges[i].a + 1LL, edges[i].b + 1LL, edges[i].marker});
}

/// Writes text to path.tmp, then renames it to path.
///   text [in] file content;  path [in] final file name
void write_atomically(const std::string& text, const std::string& path) {
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw_input_error(path, 0, "cannot open output file '" + tmp + "' for writing");
  const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  const bool closed = std::fclose(f) == 0;
  if (!written || !closed) {
    std::remove(tmp.c_str());
    throw_input_error(path, 0, "cannot write output file '" + tmp + "'");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw_input_error(path, 0, "cannot rename '" + tmp + "' to the output file");
  }
}

/// Parses field i of the current line as a node id; returns its 0-based index.
///   in [in] reader;  i [in] field;  n_nodes [in] number of nodes
int node_index(const TextReader& in, std::size_t i, std::size_t n_nodes) {
  const long long id = in.integer(i, "node id");
  if (id < 1 || id > static_cast<long long>(n_nodes))
    in.fail("node index " + std::to_string(id) + " out of range 1.." + std::to_string(n_nodes));
  return static_cast<int>(id - 1);
}

/// Reads the "nodes N" section of a trimesh or quadmesh file.
///   in [inout] reader;  nodes [out] nodes
void read_nodes(TextReader& in, MeshNodes& nodes) {
  const long long n = in.keyword_count("nodes");
  nodes.x.reserve(static_cast<std::size_t>(n));
  nodes.y.reserve(static_cast<std::size_t>(n));
  nodes.marker.reserve(static_cast<std::size_t>(n));
  for (long long i = 0; i < n; ++i) {
    in.require_line("node line");
    in.expect_fields(4, "<id> <x> <y> <marker>");
    in.expect_id(i + 1, "node");
    const int m = static_cast<int>(in.integer(3, "marker"));
    if (m < 0) in.fail("node marker " + std::to_string(m) + " must be >= 0");
    nodes.add(in.real(1, "x"), in.real(2, "y"), m);
  }
}

/// Reads the "edges E" section.
///   in [inout] reader;  n_nodes [in] number of nodes;  edges [out] boundary edges
void read_edges(TextReader& in, std::size_t n_nodes, std::vector<MarkedEdge>& edges) {
  const long long e = in.keyword_count("edges");
  edges.resize(static_cast<std::size_t>(e));
  for (long long i = 0; i < e; ++i) {
    in.require_line("edge line");
    in.expect_fields(4, "<id> <n1> <n2> <marker>");
    in.expect_id(i + 1, "edge");
    MarkedEdge& edge = edges[static_cast<std::size_t>(i)];
    edge.a = node_index(in, 1, n_nodes);
    edge.b = node_index(in, 2, n_nodes);
    edge.marker = static_cast<int>(in.integer(3, "marker"));
    if (edge.marker < 1) in.fail("edge marker " + std::to_string(edge.marker) + " must be >= 1");
  }
}

}  // namespace

TriMesh read_trimesh(const std::string& path) {
  TextReader in(path);
  TriMesh mesh;
  in.expect_header("pakfsi-trimesh", kTrimeshVersion);
  read_nodes(in, mesh.nodes);
  const long long t = in.keyword_count("triangles");
  mesh.triangles.resize(static_cast<std::size_t>(t));
  for (long long i = 0; i < t; ++i) {
    in.require_line("triangle line");
    in.expect_fields(4, "<id> <n1> <n2> <n3>");
    in.expect_id(i + 1, "triangle");
    for (int k = 0; k < 3; ++k) mesh.triangles[static_cast<std::size_t>(i)][k] = node_index(in, 1 + k, mesh.nodes.size());
  }
  read_edges(in, mesh.nodes.size(), mesh.edges);
  in.expect_end("edges");
  return mesh;
}

void write_trimesh(const TriMesh& mesh, const std::string& path) {
  std::string out;
  out.reserve(64 * (mesh.nodes.size() + mesh.triangles.size() + mesh.edges.size()) + 64);
  append(out, "pakfsi-trimesh %d\n", kTrimeshVersion);
  append_nodes(out, mesh.nodes);
  append(out, "triangles %zu\n", mesh.triangles.size());
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
    append_record(out, {static_cast<long long>(i) + 1, mesh.triangles[i][0] + 1LL, mesh.triangles[i][1] + 1LL,
                        mesh.triangles[i][2] + 1LL});
  append_edges(out, mesh.edges);
  write_atomically(out, path);
}

void write_quadmesh(const QuadMesh& mesh, const std::string& path) {
  std::string out;
  out.reserve(64 * (mesh.nodes.size() + mesh.quads.size() + mesh.edges.size()) + 64);
  append(out, "pakfsi-quadmesh %d\n", kQuadmeshVersion);
  append_nodes(out, mesh.nodes);
  append(out, "quads %zu\n", mesh.quads.size());
  for (std::size_t i = 0; i < mesh.quads.size(); ++i)
    append_record(out, {static_cast<long long>(i) + 1, mesh.quads[i][0] + 1LL, mesh.quads[i][1] + 1LL,
                        mesh.quads[i][2] + 1LL, mesh.quads[i][3] + 1LL});
  append_edges(out, mesh.edges);
  write_atomically(out, path);
}

void write_quadmesh9(const QuadMesh9& mesh, const std::string& path) {
  std::string out;
  out.reserve(64 * mesh.nodes.size() + 96 * mesh.quads.size() + 64 * mesh.edges.size() + 64);
  append(out, "pakfsi-quadmesh %d\n", kQuadmesh9Version);
  append_nodes(out, mesh.nodes);
  append(out, "quads %zu\n", mesh.quads.size());
  for (std::size_t i = 0; i < mesh.quads.size(); ++i) {
    append_integer(out, static_cast<long long>(i) + 1, true);
    for (int v : mesh.quads[i]) append_integer(out, v + 1LL);
    out.push_back('\n');
  }
  append(out, "edges %zu\n", mesh.edges.size());
  for (std::size_t i = 0; i < mesh.edges.size(); ++i) {
    const QuadraticEdge& e = mesh.edges[i];
    append_record(out, {static_cast<long long>(i) + 1, e.a + 1LL, e.b + 1LL, e.mid + 1LL, e.marker});
  }
  write_atomically(out, path);
}

}  // namespace pk
