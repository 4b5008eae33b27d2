// mesh_files.hpp: in-memory triangle and quad meshes and their files (pakfsi-trimesh 1,
// pakfsi-quadmesh 1 with 4-node quads, pakfsi-quadmesh 2 with 9-node quads, see
// docs/mesh_formats.md). Indices are 0-based in memory, 1-based in files.
#ifndef PAKFSI_MESH_FILES_HPP
#define PAKFSI_MESH_FILES_HPP

#include <array>
#include <string>
#include <vector>

namespace pk {

/// A boundary edge from node a to node b (0-based) with its boundary-part marker.
struct MarkedEdge {
  int a = 0, b = 0;
  int marker = 0;
};

/// Nodes with coordinates [m] and markers (0 interior).
struct MeshNodes {
  std::vector<double> x, y;
  std::vector<int> marker;
  /// Number of nodes.
  std::size_t size() const { return x.size(); }
  /// Appends a node.  px, py [in] coordinates [m];  m [in] marker;  returns its 0-based index
  int add(double px, double py, int m) {
    x.push_back(px);
    y.push_back(py);
    marker.push_back(m);
    return static_cast<int>(x.size()) - 1;
  }
};

/// A triangle mesh: counter-clockwise triangles, boundary edges in input order.
struct TriMesh {
  MeshNodes nodes;
  std::vector<std::array<int, 3>> triangles;
  std::vector<MarkedEdge> edges;
};

/// A quad mesh: counter-clockwise quads, boundary edges in input order.
struct QuadMesh {
  MeshNodes nodes;
  std::vector<std::array<int, 4>> quads;
  std::vector<MarkedEdge> edges;
};

/// A boundary edge of a 9-node quad mesh: end nodes a, b, midside node mid (0-based), marker.
struct QuadraticEdge {
  int a = 0, b = 0, mid = 0;
  int marker = 0;
};

/// A 9-node quad mesh: corners counter-clockwise (1-4), midsides on 1-2, 2-3, 3-4, 4-1 (5-8),
/// centre (9), the order of SHP9Q and VTK's biquadratic quad; boundary edges in input order.
struct QuadMesh9 {
  MeshNodes nodes;
  std::vector<std::array<int, 9>> quads;
  std::vector<QuadraticEdge> edges;
};

/// Reads a pakfsi-trimesh 1 file (syntax and index ranges checked, geometry not).
///   path [in] file name
TriMesh read_trimesh(const std::string& path);

/// Writes a pakfsi-trimesh 1 file via path.tmp and a rename (nothing at path on failure).
///   mesh [in] the mesh;  path [in] file name
void write_trimesh(const TriMesh& mesh, const std::string& path);

/// Writes a pakfsi-quadmesh 1 file via path.tmp and a rename.
///   mesh [in] the mesh;  path [in] file name
void write_quadmesh(const QuadMesh& mesh, const std::string& path);

/// Writes a pakfsi-quadmesh 2 file (9-node quads, 3-node edges) via path.tmp and a rename.
///   mesh [in] the mesh;  path [in] file name
void write_quadmesh9(const QuadMesh9& mesh, const std::string& path);

}  // namespace pk

#endif
