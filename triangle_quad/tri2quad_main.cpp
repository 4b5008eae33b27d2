// tri2quad_main.cpp: the program tri2quad: triangle mesh file -> quad mesh file.
//   tri2quad IN.tri OUT.quad [--nodes 4|9] [--quiet] [--help]
// Exit codes: 0 success, 2 bad input (one line "*ERROR in tri2quad: <file>[:<line>]: <what>"),
// 1 internal failure.
#include <chrono>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "mesh_files.hpp"
#include "quad_convert.hpp"
#include "tool_error.hpp"

namespace {

constexpr const char* kProgram = "tri2quad";

/// Command-line options of tri2quad.
struct Options {
  std::string input, output;
  int nodes_per_quad = 4;  ///< 4: pakfsi-quadmesh 1; 9: pakfsi-quadmesh 2
  bool quiet = false;
  bool help = false;
};

/// Prints the usage text on stdout.
void print_usage() {
  std::printf(
      "usage: tri2quad IN.tri OUT.quad [--nodes 4|9] [--quiet] [--help]\n"
      "  Splits every triangle of a pakfsi-trimesh 1 file into 3 quads through its centroid and\n"
      "  its edge midpoints and writes a pakfsi-quadmesh 1 file. Nodes: the input nodes (same ids\n"
      "  and markers), then the edge midpoints (shared by the two triangles of an edge; marker of\n"
      "  the boundary edge or 0), then the centroids (marker 0). Each boundary edge (a, b, m)\n"
      "  becomes (a, mid, m) and (mid, b, m). Quads are counter-clockwise.\n"
      "  Formats: docs/mesh_formats.md.\n"
      "  --nodes 9 then adds a midpoint on every quad edge and a centre in every quad (numbered\n"
      "            after all nodes above) and writes 9-node quads with 3-node boundary edges\n"
      "            (a, b, mid, m) as a pakfsi-quadmesh 2 file (default 4: pakfsi-quadmesh 1)\n"
      "  --quiet   no report line on stdout\n"
      "  --help    this text\n"
      "  exit codes: 0 ok, 2 bad input, 1 internal error\n");
}

/// Parses the value of --nodes: 4 or 9.
///   text [in] the argument after --nodes
int parse_nodes_per_quad(const std::string& text) {
  if (text == "4") return 4;
  if (text == "9") return 9;
  throw pk::ToolError(pk::kExitBadInput, "--nodes takes 4 or 9, not '" + text + "' (see --help)");
}

/// Parses the command line.
///   argc, argv [in] program arguments
Options parse_options(int argc, char** argv) {
  Options opt;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") opt.help = true;
    else if (arg == "--quiet") opt.quiet = true;
    else if (arg == "--nodes") opt.nodes_per_quad = parse_nodes_per_quad(++i < argc ? argv[i] : "");
    else if (arg.size() > 1 && arg[0] == '-') throw pk::ToolError(pk::kExitBadInput, "unknown option '" + arg + "' (see --help)");
    else files.push_back(arg);
  }
  if (opt.help) return opt;
  if (files.size() != 2) throw pk::ToolError(pk::kExitBadInput, "expected IN.tri OUT.quad (see --help)");
  opt.input = files[0];
  opt.output = files[1];
  return opt;
}

/// Reads, converts and writes; returns the exit code.
///   opt [in] options
int run(const Options& opt) {
  const auto start = std::chrono::steady_clock::now();
  const pk::TriMesh tri = pk::read_trimesh(opt.input);
  const pk::QuadMesh quad = pk::convert_to_quads(tri, opt.input);
  std::size_t n_nodes = quad.nodes.size();
  if (opt.nodes_per_quad == 9) {
    const pk::QuadMesh9 quad9 = pk::add_nine_nodes(quad);
    pk::write_quadmesh9(quad9, opt.output);
    n_nodes = quad9.nodes.size();
  } else {
    pk::write_quadmesh(quad, opt.output);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!opt.quiet) {
    const pk::QuadQuality q = pk::quad_quality(quad);
    std::printf("tri2quad: %zu quads, %zu nodes, min angle %.1f deg, scaled Jacobian %.3f..%.3f, %.2f s\n",
                quad.quads.size(), n_nodes, q.min_angle_deg, q.min_scaled_jacobian, q.max_scaled_jacobian,
                seconds);
  }
  return pk::kExitOk;
}

}  // namespace

/// Entry point: maps every failure to one error line and its exit code.
///   argc, argv [in] program arguments
int main(int argc, char** argv) {
  try {
    const Options opt = parse_options(argc, argv);
    if (opt.help) {
      print_usage();
      return pk::kExitOk;
    }
    return run(opt);
  } catch (const pk::ToolError& e) {
    pk::print_error(kProgram, e.what());
    return e.code();
  } catch (const std::exception& e) {
    pk::print_error(kProgram, std::string("internal failure: ") + e.what());
    return pk::kExitInternal;
  }
}
