// meshgen_main.cpp: the program meshgen: PSLG file -> quality triangle mesh file.
//   meshgen IN.pslg OUT.tri [--split-boundary] [--max-triangles N] [--quiet] [--help]
// Exit codes: 0 success, 2 bad input (one line "*ERROR in meshgen: <file>:<line>: <what>"),
// 1 internal failure (CGAL).
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <vector>
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>

#include "mesh_files.hpp"
#include "mesh_generate.hpp"
#include "pslg.hpp"
#include "pslg_check.hpp"
#include "size_field.hpp"
#include "tool_error.hpp"

namespace {

constexpr const char* kProgram = "meshgen";
constexpr double kDefaultMaxTriangles = 5.0e6;
constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

/// Command-line options of meshgen.
struct Options {
  std::string input, output;
  bool split_boundary = false;
  bool quiet = false;
  bool help = false;
  double max_triangles = kDefaultMaxTriangles;
};

/// Prints the usage text on stdout.
void print_usage() {
  std::printf(
      "usage: meshgen IN.pslg OUT.tri [--split-boundary] [--max-triangles N] [--quiet] [--help]\n"
      "  Constrained Delaunay quality triangulation (CGAL) of a pakfsi-pslg 1 file into a\n"
      "  pakfsi-trimesh 1 file. Input segments are never split: every input node is a mesh node\n"
      "  (output nodes 1..N, same coordinates) and the mesh boundary edges are the input segments.\n"
      "  The interior is refined until every triangle has all angles >= min_angle and its longest\n"
      "  edge <= h(centroid), h(x) = min(h_global, min_k [h_k + g_k*max(0, d_k(x) - r_k)]),\n"
      "  except where a boundary segment forbids it. Formats: docs/mesh_formats.md.\n"
      "  --split-boundary   first split every segment longer than the local h into equal pieces\n"
      "  --max-triangles N  refuse meshes of more than N triangles (default 5e6)\n"
      "  --quiet            no report line on stdout\n"
      "  --help             this text\n"
      "  exit codes: 0 ok, 2 bad input, 1 internal error\n");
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
    else if (arg == "--split-boundary") opt.split_boundary = true;
    else if (arg == "--max-triangles") {
      if (i + 1 >= argc) throw pk::ToolError(pk::kExitBadInput, "--max-triangles needs a value");
      char* end = nullptr;
      opt.max_triangles = std::strtod(argv[++i], &end);
      if (*end != '\0' || !(opt.max_triangles >= 1.0) || !std::isfinite(opt.max_triangles))
        throw pk::ToolError(pk::kExitBadInput, std::string("bad --max-triangles value '") + argv[i] + "'");
    } else if (arg.size() > 1 && arg[0] == '-') throw pk::ToolError(pk::kExitBadInput, "unknown option '" + arg + "' (see --help)");
    else files.push_back(arg);
  }
  if (opt.help) return opt;
  if (files.size() != 2) throw pk::ToolError(pk::kExitBadInput, "expected IN.pslg OUT.tri (see --help)");
  opt.input = files[0];
  opt.output = files[1];
  return opt;
}

/// Smallest and largest triangle angle of the mesh [deg].
///   mesh [in] triangle mesh;  min_deg, max_deg [out] angle range [deg]
void triangle_angle_range(const pk::TriMesh& mesh, double& min_deg, double& max_deg) {
  double lo = 180.0, hi = 0.0;
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      const int p = t[k], q = t[(k + 1) % 3], r = t[(k + 2) % 3];
      const double ux = mesh.nodes.x[q] - mesh.nodes.x[p], uy = mesh.nodes.y[q] - mesh.nodes.y[p];
      const double vx = mesh.nodes.x[r] - mesh.nodes.x[p], vy = mesh.nodes.y[r] - mesh.nodes.y[p];
      const double angle = std::atan2(ux * vy - uy * vx, ux * vx + uy * vy) * kRadToDeg;
      lo = std::min(lo, angle);
      hi = std::max(hi, angle);
    }
  }
  min_deg = lo;
  max_deg = hi;
}

/// Reads, validates, meshes and writes; returns the exit code.
///   opt [in] options
int run(const Options& opt) {
  const auto start = std::chrono::steady_clock::now();
  pk::Pslg pslg = pk::read_pslg(opt.input);
  pk::validate_pslg(pslg, pk::pslg_tolerance(pslg));
  const pk::SizeField field(pslg);
  if (opt.split_boundary) pk::split_long_segments(pslg, field, opt.max_triangles);
  const pk::TriMesh mesh = pk::generate_trimesh(pslg, field, opt.max_triangles);
  pk::write_trimesh(mesh, opt.output);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!opt.quiet) {
    double min_deg = 0.0, max_deg = 0.0;
    triangle_angle_range(mesh, min_deg, max_deg);
    std::printf("meshgen: %zu triangles, %zu nodes, %zu boundary edges, angles %.1f..%.1f deg, %.2f s\n",
                mesh.triangles.size(), mesh.nodes.size(), mesh.edges.size(), min_deg, max_deg, seconds);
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
    pk::print_error(kProgram, std::string("CGAL or library failure: ") + e.what());
    return pk::kExitInternal;
  }
}
