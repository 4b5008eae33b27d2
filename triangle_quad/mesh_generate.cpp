// mesh_generate.cpp: see mesh_generate.hpp.
#include "mesh_generate.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesher_no_edge_refinement_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <cmath>
#include <cstdio>
#include <list>
#include <utility>

#include "mesh_criteria.hpp"
#include "tool_error.hpp"

namespace pk {

namespace {

/// Vertex payload: 0-based output node index (-1 until numbered).
struct VertexInfo {
  int id = -1;
};

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<VertexInfo, Kernel>;
using Fb = CGAL::Delaunay_mesh_face_base_2<Kernel>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
// The input is validated free of intersections, so CGAL must never construct a crossing point.
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::No_constraint_intersection_tag>;
using Point = Cdt::Point;
using Criteria = SizeAngleCriteria<Cdt>;
using Mesher = CGAL::Delaunay_mesher_no_edge_refinement_2<Cdt, Criteria>;

/// Area of an equilateral triangle of unit edge [-]: triangles per area ~ 1 / (this * h^2).
constexpr double kUnitEquilateralArea = 0.43301270189221932;
/// A face of the estimate is subdivided while its diameter exceeds this many local sizes.
constexpr double kEstimateResolution = 4.0;
/// Depth and work limits of the estimate (beyond them the in-refinement guard still holds).
constexpr int kEstimateMaxDepth = 24;
constexpr long long kEstimateMaxEvaluations = 2000000;
/// Refinement steps between two checks of the triangle count against the limit.
constexpr long long kGuardInterval = 4096;

/// Formats a count for messages.
///   v [in] value
std::string count_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

/// Estimate of the work of the triangle-count estimate: running total and evaluations.
struct Estimate {
  double triangles = 0.0;
  long long evaluations = 0;
  double limit = 0.0;
};

/// Adds to est the expected number of triangles in triangle (p0, p1, p2), subdividing it into four
/// until it is small against the local size; stops early once the limit is passed.
///   field [in] size field;  p [in] 6 coordinates x0 y0 x1 y1 x2 y2 [m];  depth [in] recursion depth
///   est   [inout] running estimate
void estimate_triangles(const SizeField& field, const double p[6], int depth, Estimate& est) {
  if (est.triangles > est.limit || est.evaluations > kEstimateMaxEvaluations) return;
  ++est.evaluations;
  const double cx = (p[0] + p[2] + p[4]) / 3.0, cy = (p[1] + p[3] + p[5]) / 3.0;
  const double h = field.at(cx, cy);
  const double area = 0.5 * std::fabs((p[2] - p[0]) * (p[5] - p[1]) - (p[3] - p[1]) * (p[4] - p[0]));
  const double diameter = std::sqrt(std::max({(p[2] - p[0]) * (p[2] - p[0]) + (p[3] - p[1]) * (p[3] - p[1]),
                                              (p[4] - p[2]) * (p[4] - p[2]) + (p[5] - p[3]) * (p[5] - p[3]),
                                              (p[0] - p[4]) * (p[0] - p[4]) + (p[1] - p[5]) * (p[1] - p[5])}));
  if (diameter <= kEstimateResolution * h || depth >= kEstimateMaxDepth) {
    est.triangles += area / (kUnitEquilateralArea * h * h);
    return;
  }
  const double m01x = 0.5 * (p[0] + p[2]), m01y = 0.5 * (p[1] + p[3]);
  const double m12x = 0.5 * (p[2] + p[4]), m12y = 0.5 * (p[3] + p[5]);
  const double m20x = 0.5 * (p[4] + p[0]), m20y = 0.5 * (p[5] + p[1]);
  const double children[4][6] = {{p[0], p[1], m01x, m01y, m20x, m20y},
                                 {m01x, m01y, p[2], p[3], m12x, m12y},
                                 {m20x, m20y, m12x, m12y, p[4], p[5]},
                                 {m01x, m01y, m12x, m12y, m20x, m20y}};
  for (const auto& child : children) estimate_triangles(field, child, depth + 1, est);
}

/// Inserts the nodes and segments into cdt; returns the vertex handle of every node.
///   pslg [in] validated graph;  cdt [inout] empty triangulation
std::vector<Cdt::Vertex_handle> insert_pslg(const Pslg& pslg, Cdt& cdt) {
  std::vector<std::pair<Point, VertexInfo>> points(pslg.nodes.size());
  for (std::size_t i = 0; i < pslg.nodes.size(); ++i)
    points[i] = {Point(pslg.nodes[i].x, pslg.nodes[i].y), VertexInfo{static_cast<int>(i)}};
  cdt.insert(points.begin(), points.end());
  if (cdt.number_of_vertices() != pslg.nodes.size())
    throw_internal_error("CGAL merged input nodes (" + std::to_string(cdt.number_of_vertices()) + " vertices for " +
                         std::to_string(pslg.nodes.size()) + " nodes)");
  std::vector<Cdt::Vertex_handle> handles(pslg.nodes.size());
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) handles[v->info().id] = v;
  for (const PslgSegment& s : pslg.segments) cdt.insert_constraint(handles[s.a], handles[s.b]);
  return handles;
}

/// Marks the faces to mesh (not reachable from the hole points or from outside without crossing a
/// segment) and checks every segment has the mesh on exactly one side.
///   pslg [in] graph;  handles [in] vertex of each node;  cdt [inout] triangulation to mark
void mark_domain(const Pslg& pslg, const std::vector<Cdt::Vertex_handle>& handles, Cdt& cdt) {
  std::list<Point> seeds;
  for (const PslgHole& h : pslg.holes) seeds.emplace_back(h.x, h.y);
  Mesher::mark_facets(cdt, seeds.begin(), seeds.end(), false);
  for (std::size_t i = 0; i < pslg.segments.size(); ++i) {
    const PslgSegment& s = pslg.segments[i];
    Cdt::Face_handle f;
    int k = 0;
    if (!cdt.is_edge(handles[s.a], handles[s.b], f, k) || !f->is_constrained(k))
      throw_internal_error("segment " + std::to_string(i + 1) + " is missing from the triangulation");
    const bool left = !cdt.is_infinite(f) && f->is_in_domain();
    const Cdt::Face_handle g = f->neighbor(k);
    const bool right = !cdt.is_infinite(g) && g->is_in_domain();
    if (left && right)
      throw_input_error(pslg.file, s.line, "segment " + std::to_string(i + 1) +
                                               " has the mesh on both sides (a hole loop without a hole point?)");
    if (!left && !right)
      throw_input_error(pslg.file, s.line, "segment " + std::to_string(i + 1) +
                                               " has the mesh on neither side (a hole point in a region to mesh?)");
  }
}

/// Refuses a mesh whose estimated triangle count exceeds max_triangles.
///   pslg [in] graph (for the message);  field [in] size field;  cdt [in] marked triangulation
///   max_triangles [in] limit
void check_estimated_size(const Pslg& pslg, const SizeField& field, const Cdt& cdt, double max_triangles) {
  Estimate est;
  est.limit = max_triangles;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!f->is_in_domain()) continue;
    const double p[6] = {f->vertex(0)->point().x(), f->vertex(0)->point().y(), f->vertex(1)->point().x(),
                         f->vertex(1)->point().y(), f->vertex(2)->point().x(), f->vertex(2)->point().y()};
    estimate_triangles(field, p, 0, est);
    if (est.triangles > max_triangles) break;
  }
  if (est.triangles > max_triangles)
    throw_input_error(pslg.file, pslg.size_line,
                      "degenerate size: the size field would give more than " + count_text(est.triangles) +
                          " triangles, above the limit --max-triangles " + count_text(max_triangles) +
                          " (smallest size " + count_text(field.minimum()) + ")");
}

/// Refines the marked triangulation to the criteria, never splitting a segment; stops with a
/// bad-input error if the mesh grows beyond max_triangles.
///   pslg [in] graph;  field [in] size field;  max_triangles [in] limit;  cdt [inout] triangulation
void refine(const Pslg& pslg, const SizeField& field, double max_triangles, Cdt& cdt) {
  Mesher mesher(cdt, Criteria(pslg.min_angle_deg, &field));
  mesher.init(true);
  long long steps = 0;
  while (!mesher.is_refinement_done()) {
    mesher.step_by_step_refine_mesh();
    // In a triangulated domain, triangles ~ 2 * vertices.
    if (++steps % kGuardInterval == 0 && 2.0 * static_cast<double>(cdt.number_of_vertices()) > max_triangles)
      throw_input_error(pslg.file, pslg.size_line,
                        "mesh exceeds --max-triangles " + count_text(max_triangles) + " during refinement");
  }
}

/// Copies the in-domain faces into a TriMesh: input nodes first, then Steiner nodes.
///   pslg [in] graph;  cdt [inout] refined triangulation (Steiner vertices get their ids)
TriMesh extract_mesh(const Pslg& pslg, Cdt& cdt) {
  TriMesh mesh;
  for (const PslgNode& n : pslg.nodes) mesh.nodes.add(n.x, n.y, 0);
  // Node marker: the marker of the first segment through the node.
  for (auto it = pslg.segments.rbegin(); it != pslg.segments.rend(); ++it) {
    mesh.nodes.marker[it->a] = it->marker;
    mesh.nodes.marker[it->b] = it->marker;
  }
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v)
    if (v->info().id < 0) v->info().id = mesh.nodes.add(v->point().x(), v->point().y(), 0);
  std::size_t boundary_edges = 0;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!f->is_in_domain()) continue;
    mesh.triangles.push_back({f->vertex(0)->info().id, f->vertex(1)->info().id, f->vertex(2)->info().id});
    for (int k = 0; k < 3; ++k) {
      const Cdt::Face_handle g = f->neighbor(k);
      if (cdt.is_infinite(g) || !g->is_in_domain()) {
        ++boundary_edges;
        if (!f->is_constrained(k)) throw_internal_error("a mesh boundary edge is not an input segment");
      }
    }
  }
  if (boundary_edges != pslg.segments.size())
    throw_internal_error("the mesh has " + std::to_string(boundary_edges) + " boundary edges for " +
                         std::to_string(pslg.segments.size()) + " segments");
  for (const PslgSegment& s : pslg.segments) mesh.edges.push_back({s.a, s.b, s.marker});
  return mesh;
}

}  // namespace

void split_long_segments(Pslg& pslg, const SizeField& field, double max_nodes) {
  // Sample h along a segment at this many points per current piece (and at least this many).
  constexpr int kSamplesPerPiece = 2;
  constexpr int kMinSamples = 16;
  constexpr int kMaxPasses = 6;
  constexpr double kLengthSlack = 1.0e-9;  // a segment of length h (up to round-off) stays whole
  std::vector<PslgSegment> pieces;
  for (const PslgSegment& s : pslg.segments) {
    const double ax = pslg.nodes[s.a].x, ay = pslg.nodes[s.a].y;
    const double bx = pslg.nodes[s.b].x, by = pslg.nodes[s.b].y;
    const double length = std::hypot(bx - ax, by - ay);
    long long n = 1;
    for (int pass = 0; pass < kMaxPasses; ++pass) {
      const long long samples = std::max<long long>(kMinSamples, kSamplesPerPiece * n);
      double h_min = field.at(ax, ay);
      for (long long k = 1; k <= samples; ++k) {
        const double t = static_cast<double>(k) / static_cast<double>(samples);
        h_min = std::min(h_min, field.at(ax + t * (bx - ax), ay + t * (by - ay)));
      }
      const double pieces_needed = std::ceil(length / h_min - kLengthSlack);
      if (pieces_needed > max_nodes)
        throw_input_error(pslg.file, s.line, "degenerate size: splitting this segment would need " +
                                                 count_text(pieces_needed) + " pieces, above --max-triangles");
      const long long n_new = std::max<long long>(1, static_cast<long long>(pieces_needed));
      if (n_new <= n) break;
      n = n_new;
    }
    int prev = s.a;
    for (long long k = 1; k < n; ++k) {
      const double t = static_cast<double>(k) / static_cast<double>(n);
      PslgNode node;
      node.x = ax + t * (bx - ax);
      node.y = ay + t * (by - ay);
      node.line = s.line;
      pslg.nodes.push_back(node);
      const int id = static_cast<int>(pslg.nodes.size()) - 1;
      pieces.push_back({prev, id, s.marker, s.line});
      prev = id;
    }
    pieces.push_back({prev, s.b, s.marker, s.line});
    if (static_cast<double>(pslg.nodes.size()) > max_nodes)
      throw_input_error(pslg.file, s.line, "degenerate size: the split boundary would exceed --max-triangles nodes");
  }
  pslg.segments = std::move(pieces);
}

TriMesh generate_trimesh(const Pslg& pslg, const SizeField& field, double max_triangles) {
  Cdt cdt;
  const std::vector<Cdt::Vertex_handle> handles = insert_pslg(pslg, cdt);
  mark_domain(pslg, handles, cdt);
  check_estimated_size(pslg, field, cdt, max_triangles);
  refine(pslg, field, max_triangles, cdt);
  return extract_mesh(pslg, cdt);
}

}  // namespace pk
