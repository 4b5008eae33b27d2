// mesh_files.hpp: in-memory triangle and quad meshes and their files (pakfsi-trimesh 1,
// pakfsi-quadmesh 1, see docs/mesh_formats.md). Indices are 0-based in memory, 1-based in files.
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

/// Reads a pakfsi-trimesh 1 file (syntax and index ranges checked, geometry not).
///   path [in] file name
TriMesh read_trimesh(const std::string& path);

/// Writes a pakfsi-trimesh 1 file via path.tmp and a rename (nothing at path on failure).
///   mesh [in] the mesh;  path [in] file name
void write_trimesh(const TriMesh& mesh, const std::string& path);

/// Writes a pakfsi-quadmesh 1 file via path.tmp and a rename.
///   mesh [in] the mesh;  path [in] file name
void write_quadmesh(const QuadMesh& mesh, const std::string& path);

}  // namespace pk

#endif
