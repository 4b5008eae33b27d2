// quad_convert.cpp: see quad_convert.hpp.
#include "quad_convert.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <unordered_map>

#include "tool_error.hpp"

namespace pk {

namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

/// Key of the undirected edge {a, b}.
///   a, b [in] 0-based node indices
std::uint64_t edge_key(int a, int b) {
  const std::uint64_t lo = static_cast<std::uint32_t>(std::min(a, b));
  const std::uint64_t hi = static_cast<std::uint32_t>(std::max(a, b));
  return (hi << 32) | lo;
}

/// One triangulation edge: its midpoint node and how many triangles use it.
struct EdgeUse {
  int mid = -1;
  int triangles = 0;
};

/// Fails unless triangle t is counter-clockwise and not degenerate.
///   tri [in] mesh;  t [in] 0-based triangle index;  file [in] file name
void check_triangle(const TriMesh& tri, std::size_t t, const std::string& file) {
  const auto& v = tri.triangles[t];
  const double ax = tri.nodes.x[v[0]], ay = tri.nodes.y[v[0]];
  const double bx = tri.nodes.x[v[1]], by = tri.nodes.y[v[1]];
  const double cx = tri.nodes.x[v[2]], cy = tri.nodes.y[v[2]];
  const double twice_area = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
  const double l_max = std::max({(bx - ax) * (bx - ax) + (by - ay) * (by - ay), (cx - bx) * (cx - bx) + (cy - by) * (cy - by),
                                 (ax - cx) * (ax - cx) + (ay - cy) * (ay - cy)});
  const std::string name = "triangle " + std::to_string(t + 1) + " (nodes " + std::to_string(v[0] + 1) + " " +
                           std::to_string(v[1] + 1) + " " + std::to_string(v[2] + 1) + ")";
  if (v[0] == v[1] || v[1] == v[2] || v[2] == v[0] || std::fabs(twice_area) <= kDegenerateSine * l_max)
    throw_input_error(file, 0, name + " is degenerate (zero area)");
  if (twice_area < 0.0) throw_input_error(file, 0, name + " is clockwise");
}

}  // namespace

QuadMesh convert_to_quads(const TriMesh& tri, const std::string& file) {
  const std::size_t n_tri = tri.triangles.size();
  for (std::size_t t = 0; t < n_tri; ++t) check_triangle(tri, t, file);

  QuadMesh quad;
  quad.nodes = tri.nodes;
  std::unordered_map<std::uint64_t, EdgeUse> edges;
  edges.reserve(2 * n_tri + tri.edges.size());
  std::vector<std::array<int, 3>> mids(n_tri);  // midpoint of edge k (v[k], v[k+1]) per triangle
  for (std::size_t t = 0; t < n_tri; ++t) {
    const auto& v = tri.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const int a = v[k], b = v[(k + 1) % 3];
      EdgeUse& use = edges[edge_key(a, b)];
      if (use.mid < 0)
        use.mid = quad.nodes.add(0.5 * (tri.nodes.x[a] + tri.nodes.x[b]), 0.5 * (tri.nodes.y[a] + tri.nodes.y[b]), 0);
      if (++use.triangles > 2)
        throw_input_error(file, 0, "edge " + std::to_string(a + 1) + "-" + std::to_string(b + 1) +
                                       " is shared by more than two triangles (non-manifold mesh)");
      mids[t][k] = use.mid;
    }
  }
  for (std::size_t e = 0; e < tri.edges.size(); ++e) {
    const MarkedEdge& be = tri.edges[e];
    const auto it = edges.find(edge_key(be.a, be.b));
    if (it == edges.end() || it->second.triangles != 1)
      throw_input_error(file, 0, "boundary edge " + std::to_string(e + 1) + " (nodes " + std::to_string(be.a + 1) + " " +
                                     std::to_string(be.b + 1) + ") is not an edge of exactly one triangle");
    const int mid = it->second.mid;
    quad.nodes.marker[mid] = be.marker;
    quad.edges.push_back({be.a, mid, be.marker});
    quad.edges.push_back({mid, be.b, be.marker});
  }
  quad.quads.reserve(3 * n_tri);
  for (std::size_t t = 0; t < n_tri; ++t) {
    const auto& v = tri.triangles[t];
    const double cx = (tri.nodes.x[v[0]] + tri.nodes.x[v[1]] + tri.nodes.x[v[2]]) / 3.0;
    const double cy = (tri.nodes.y[v[0]] + tri.nodes.y[v[1]] + tri.nodes.y[v[2]]) / 3.0;
    const int c = quad.nodes.add(cx, cy, 0);
    for (int k = 0; k < 3; ++k) quad.quads.push_back({v[k], mids[t][k], c, mids[t][(k + 2) % 3]});
  }
  return quad;
}

QuadMesh9 add_nine_nodes(const QuadMesh& quad) {
  const std::size_t n_quad = quad.quads.size();
  QuadMesh9 out;
  out.nodes = quad.nodes;
  std::unordered_map<std::uint64_t, int> mid_of_edge;
  mid_of_edge.reserve(2 * n_quad + quad.edges.size());
  out.quads.resize(n_quad);
  for (std::size_t q = 0; q < n_quad; ++q) {
    const auto& v = quad.quads[q];
    for (int k = 0; k < 4; ++k) {
      out.quads[q][k] = v[k];
      const int a = v[k], b = v[(k + 1) % 4];
      const auto [it, added] = mid_of_edge.try_emplace(edge_key(a, b), -1);
      if (added)
        it->second = out.nodes.add(0.5 * (quad.nodes.x[a] + quad.nodes.x[b]), 0.5 * (quad.nodes.y[a] + quad.nodes.y[b]), 0);
      out.quads[q][4 + k] = it->second;
    }
  }
  for (std::size_t q = 0; q < n_quad; ++q) {
    const auto& v = quad.quads[q];
    const double cx = 0.25 * (quad.nodes.x[v[0]] + quad.nodes.x[v[1]] + quad.nodes.x[v[2]] + quad.nodes.x[v[3]]);
    const double cy = 0.25 * (quad.nodes.y[v[0]] + quad.nodes.y[v[1]] + quad.nodes.y[v[2]] + quad.nodes.y[v[3]]);
    out.quads[q][8] = out.nodes.add(cx, cy, 0);
  }
  out.edges.reserve(quad.edges.size());
  for (const MarkedEdge& be : quad.edges) {
    const auto it = mid_of_edge.find(edge_key(be.a, be.b));
    if (it == mid_of_edge.end()) throw std::logic_error("add_nine_nodes: a boundary edge is no quad edge");
    out.nodes.marker[it->second] = be.marker;
    out.edges.push_back({be.a, be.b, it->second, be.marker});
  }
  return out;
}

QuadQuality quad_quality(const QuadMesh& mesh) {
  QuadQuality q;
  q.min_angle_deg = 360.0;
  q.min_scaled_jacobian = 1.0;
  q.max_scaled_jacobian = -1.0;
  for (const auto& v : mesh.quads) {
    for (int k = 0; k < 4; ++k) {
      const int p = v[k], next = v[(k + 1) % 4], prev = v[(k + 3) % 4];
      const double ux = mesh.nodes.x[next] - mesh.nodes.x[p], uy = mesh.nodes.y[next] - mesh.nodes.y[p];
      const double wx = mesh.nodes.x[prev] - mesh.nodes.x[p], wy = mesh.nodes.y[prev] - mesh.nodes.y[p];
      const double det = ux * wy - uy * wx;
      const double scaled = det / std::sqrt((ux * ux + uy * uy) * (wx * wx + wy * wy));
      double angle = std::atan2(det, ux * wx + uy * wy) * kRadToDeg;
      if (angle < 0.0) angle += 360.0;
      q.min_angle_deg = std::min(q.min_angle_deg, angle);
      q.min_scaled_jacobian = std::min(q.min_scaled_jacobian, scaled);
      q.max_scaled_jacobian = std::max(q.max_scaled_jacobian, scaled);
    }
  }
  return q;
}

}  // namespace pk
