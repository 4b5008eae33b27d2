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

/// Adds a midside node on every edge and a centre node in every quad of a 4-node mesh. Output
/// nodes: the 4-node mesh's nodes (same ids, markers), then one midpoint per quad edge (numbered
/// in order of first use, quad by quad, edges n1n2, n2n3, n3n4, n4n1; shared by the two quads of
/// the edge; exactly 0.5 (a + b); marker of its boundary edge or 0), then one centre per quad
/// (exactly 0.25 (n1 + n2 + n3 + n4), the bilinear map's centre; marker 0). Quad q keeps its
/// corners n1..n4 and gets midsides 5-8 on n1n2, n2n3, n3n4, n4n1 and its centre as node 9; each
/// boundary edge (a, b, m) becomes (a, b, mid, m). Straight-sided: every 9-node quad is the
/// bilinear image of the reference square.
///   quad [in] 4-node mesh (from convert_to_quads)
QuadMesh9 add_nine_nodes(const QuadMesh& quad);

/// Computes the angle and scaled-Jacobian ranges of a quad mesh.
///   quads [in] quad mesh
QuadQuality quad_quality(const QuadMesh& quads);

}  // namespace pk

#endif
