// quad_convert.hpp: triangle mesh -> quad mesh, every triangle split into 3 quads through its
// centroid and its edge midpoints.
#ifndef PAKFSI_QUAD_CONVERT_HPP
#define PAKFSI_QUAD_CONVERT_HPP

#include <string>

#include "mesh_files.hpp"

namespace pk {

/// Smallest sine of a triangle angle below which tri2quad calls the triangle degenerate.
constexpr double kDegenerateSine = 1.0e-12;

/// Quality figures of a quad mesh.
struct QuadQuality {
  double min_angle_deg = 0.0;     ///< smallest interior corner angle [deg]
  double min_scaled_jacobian = 0.0;  ///< smallest det J / (|e1| |e2|) over all corners [-]
  double max_scaled_jacobian = 0.0;  ///< largest one [-] (1 for a right-angled corner)
};

/// Converts a triangle mesh. Output nodes: the input nodes (same ids, markers), then one midpoint
/// per triangulation edge (numbered in order of first use, triangle by triangle, edges n1n2, n2n3,
/// n3n1; marker of its boundary edge or 0), then one centroid per triangle (marker 0). Triangle t
/// (a, b, c) gives quads (a, m_ab, c_t, m_ca), (b, m_bc, c_t, m_ab), (c, m_ca, c_t, m_bc); each
/// boundary edge (a, b, m) gives (a, mid, m) and (mid, b, m). Fails (bad input) on a clockwise or
/// degenerate triangle, an edge shared by more than two triangles, or a boundary edge that is not
/// an edge of exactly one triangle.
///   tri  [in] triangle mesh;  file [in] its file name (for messages)
QuadMesh convert_to_quads(const TriMesh& tri, const std::string& file);

/// Computes the angle and scaled-Jacobian ranges of a quad mesh.
///   quads [in] quad mesh
QuadQuality quad_quality(const QuadMesh& quads);

}  // namespace pk

#endif
