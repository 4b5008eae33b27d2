// pslg_check.cpp: see pslg_check.hpp.
#include "pslg_check.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <string>

#include "box_tree.hpp"
#include "plane_geometry.hpp"
#include "tool_error.hpp"

namespace pk {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

/// Formats a length for messages with 3 significant digits.
///   v [in] value
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

/// Fails unless sizes, angle bound and refine entries are sensible.
///   pslg [in] input graph
void check_size_entries(const Pslg& pslg) {
  if (!(pslg.h_global > 0.0))
    throw_input_error(pslg.file, pslg.size_line, "degenerate size: h_global = " + num(pslg.h_global) + " must be > 0");
  if (!(pslg.min_angle_deg >= 0.0 && pslg.min_angle_deg <= kMaxMinAngleDeg))
    throw_input_error(pslg.file, pslg.min_angle_line,
                      "min_angle " + num(pslg.min_angle_deg) + " deg out of range 0.." + num(kMaxMinAngleDeg) +
                          " deg (refinement would not terminate above)");
  std::set<int> markers;
  for (const PslgSegment& s : pslg.segments) markers.insert(s.marker);
  for (const RefineEntry& e : pslg.refine) {
    if (!(e.h > 0.0)) throw_input_error(pslg.file, e.line, "degenerate size: h_k = " + num(e.h) + " must be > 0");
    if (!(e.r >= 0.0)) throw_input_error(pslg.file, e.line, "refine radius r_k = " + num(e.r) + " must be >= 0");
    if (!(e.g >= 0.0)) throw_input_error(pslg.file, e.line, "refine growth g_k = " + num(e.g) + " must be >= 0");
    if (markers.count(e.marker) == 0)
      throw_input_error(pslg.file, e.line, "refine marker " + std::to_string(e.marker) + " is carried by no segment");
  }
}

/// Fails if two nodes are closer than tol.
///   pslg [in] input graph;  tol [in] tolerance [m]
void check_nodes_distinct(const Pslg& pslg, double tol) {
  std::vector<Box2> boxes(pslg.nodes.size());
  for (std::size_t i = 0; i < pslg.nodes.size(); ++i)
    boxes[i] = segment_box(pslg.nodes[i].x, pslg.nodes[i].y, pslg.nodes[i].x, pslg.nodes[i].y, 0.0);
  BoxTree tree;
  tree.build(boxes);
  for (std::size_t i = 0; i < pslg.nodes.size(); ++i) {
    const PslgNode& a = pslg.nodes[i];
    tree.for_each_overlap(segment_box(a.x, a.y, a.x, a.y, tol), [&](int j) {
      if (static_cast<std::size_t>(j) >= i) return;
      const PslgNode& b = pslg.nodes[j];
      if (std::hypot(a.x - b.x, a.y - b.y) <= tol)
        throw_input_error(pslg.file, a.line, "duplicate node " + std::to_string(i + 1) + ": same point as node " +
                                                 std::to_string(j + 1) + " (line " + std::to_string(b.line) + ")");
    });
  }
}

/// Fails on a segment whose end points coincide or are closer than tol.
///   pslg [in] input graph;  tol [in] tolerance [m]
void check_segment_lengths(const Pslg& pslg, double tol) {
  for (std::size_t i = 0; i < pslg.segments.size(); ++i) {
    const PslgSegment& s = pslg.segments[i];
    const PslgNode& a = pslg.nodes[s.a];
    const PslgNode& b = pslg.nodes[s.b];
    if (s.a == s.b || std::hypot(a.x - b.x, a.y - b.y) <= tol)
      throw_input_error(pslg.file, s.line, "zero-length segment " + std::to_string(i + 1));
  }
}

/// Fails unless every node is the end point of an even, non-zero number of segments.
///   pslg [in] input graph
void check_boundary_closed(const Pslg& pslg) {
  std::vector<int> degree(pslg.nodes.size(), 0);
  std::vector<int> last_segment(pslg.nodes.size(), -1);
  for (std::size_t i = 0; i < pslg.segments.size(); ++i) {
    ++degree[pslg.segments[i].a];
    ++degree[pslg.segments[i].b];
    last_segment[pslg.segments[i].a] = static_cast<int>(i);
    last_segment[pslg.segments[i].b] = static_cast<int>(i);
  }
  for (std::size_t n = 0; n < pslg.nodes.size(); ++n) {
    if (degree[n] == 0)
      throw_input_error(pslg.file, pslg.nodes[n].line,
                        "node " + std::to_string(n + 1) + " is used by no segment (isolated nodes are not supported)");
    if (degree[n] % 2 != 0) {
      const PslgSegment& s = pslg.segments[last_segment[n]];
      throw_input_error(pslg.file, s.line,
                        "open boundary: node " + std::to_string(n + 1) + " is an end point of " +
                            std::to_string(degree[n]) + " segment(s), an odd number (last: segment " +
                            std::to_string(last_segment[n] + 1) + ")");
    }
  }
}

/// Checks one pair of distinct segments i < j; fails if they cross, touch or overlap.
///   pslg [in] input graph;  i, j [in] 0-based segment indices;  tol [in] tolerance [m]
void check_segment_pair(const Pslg& pslg, int i, int j, double tol) {
  const PslgSegment& s = pslg.segments[i];
  const PslgSegment& t = pslg.segments[j];
  const std::string pair = "segments " + std::to_string(i + 1) + " (line " + std::to_string(s.line) + ") and " +
                           std::to_string(j + 1);
  const int shared = (s.a == t.a || s.a == t.b) + (s.b == t.a || s.b == t.b);
  if (shared == 2) throw_input_error(pslg.file, t.line, pair + " overlap: same end nodes (duplicate segment)");
  const PslgNode& sa = pslg.nodes[s.a];
  const PslgNode& sb = pslg.nodes[s.b];
  const PslgNode& ta = pslg.nodes[t.a];
  const PslgNode& tb = pslg.nodes[t.b];
  if (shared == 1) {
    // Only the far end points can come back onto the other segment (a fold-back overlap).
    const PslgNode& s_far = (s.a == t.a || s.a == t.b) ? sb : sa;
    const PslgNode& t_far = (t.a == s.a || t.a == s.b) ? tb : ta;
    const double d = std::sqrt(std::min(squared_distance_point_segment(s_far.x, s_far.y, ta.x, ta.y, tb.x, tb.y),
                                        squared_distance_point_segment(t_far.x, t_far.y, sa.x, sa.y, sb.x, sb.y)));
    if (d <= tol) throw_input_error(pslg.file, t.line, pair + " overlap (they fold back onto each other)");
    return;
  }
  const Kernel::Segment_2 ks(Kernel::Point_2(sa.x, sa.y), Kernel::Point_2(sb.x, sb.y));
  const Kernel::Segment_2 kt(Kernel::Point_2(ta.x, ta.y), Kernel::Point_2(tb.x, tb.y));
  if (CGAL::do_intersect(ks, kt)) {
    const CGAL::Orientation o_ta = CGAL::orientation(ks.source(), ks.target(), kt.source());
    const CGAL::Orientation o_tb = CGAL::orientation(ks.source(), ks.target(), kt.target());
    const CGAL::Orientation o_sa = CGAL::orientation(kt.source(), kt.target(), ks.source());
    const CGAL::Orientation o_sb = CGAL::orientation(kt.source(), kt.target(), ks.target());
    if (o_ta == CGAL::COLLINEAR && o_tb == CGAL::COLLINEAR)
      throw_input_error(pslg.file, t.line, pair + " overlap (collinear, sharing a piece)");
    if (o_ta == CGAL::COLLINEAR || o_tb == CGAL::COLLINEAR || o_sa == CGAL::COLLINEAR || o_sb == CGAL::COLLINEAR)
      throw_input_error(pslg.file, t.line, pair + " touch (an end point lies on the other segment)");
    throw_input_error(pslg.file, t.line, pair + " cross (self-intersecting boundary)");
  }
  const double d = std::sqrt(std::min({squared_distance_point_segment(sa.x, sa.y, ta.x, ta.y, tb.x, tb.y),
                                       squared_distance_point_segment(sb.x, sb.y, ta.x, ta.y, tb.x, tb.y),
                                       squared_distance_point_segment(ta.x, ta.y, sa.x, sa.y, sb.x, sb.y),
                                       squared_distance_point_segment(tb.x, tb.y, sa.x, sa.y, sb.x, sb.y)}));
  if (d <= tol)
    throw_input_error(pslg.file, t.line, pair + " touch (distance " + num(d) + " <= tolerance " + num(tol) + ")");
}

/// Fails if any two segments cross, touch (other than at a shared end node) or overlap.
///   pslg [in] input graph;  tol [in] tolerance [m]
void check_segments_disjoint(const Pslg& pslg, double tol) {
  std::vector<Box2> boxes(pslg.segments.size());
  for (std::size_t i = 0; i < pslg.segments.size(); ++i) {
    const PslgNode& a = pslg.nodes[pslg.segments[i].a];
    const PslgNode& b = pslg.nodes[pslg.segments[i].b];
    boxes[i] = segment_box(a.x, a.y, b.x, b.y, 0.0);
  }
  BoxTree tree;
  tree.build(boxes);
  std::vector<int> candidates;
  for (std::size_t i = 0; i < pslg.segments.size(); ++i) {
    Box2 q = boxes[i];
    q.xmin -= tol; q.ymin -= tol; q.xmax += tol; q.ymax += tol;
    // Check the candidates in id order, so the message names the first offending pair.
    candidates.clear();
    tree.for_each_overlap(q, [&](int j) {
      if (static_cast<std::size_t>(j) > i) candidates.push_back(j);
    });
    std::sort(candidates.begin(), candidates.end());
    for (int j : candidates) check_segment_pair(pslg, static_cast<int>(i), j, tol);
  }
}

/// Number of segments crossed by the ray from (x, y) in +x direction (half-open rule in y).
///   pslg [in] input graph;  x, y [in] ray origin [m]
int ray_crossings(const Pslg& pslg, double x, double y) {
  int crossings = 0;
  for (const PslgSegment& s : pslg.segments) {
    const PslgNode& a = pslg.nodes[s.a];
    const PslgNode& b = pslg.nodes[s.b];
    if ((a.y > y) == (b.y > y)) continue;
    const double x_cut = a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y);
    if (x_cut > x) ++crossings;
  }
  return crossings;
}

/// Fails unless every hole point lies strictly inside a hole loop (an even, non-zero number of
/// loops around it) and off every segment.
///   pslg [in] input graph;  tol [in] tolerance [m]
void check_hole_points(const Pslg& pslg, double tol) {
  for (std::size_t k = 0; k < pslg.holes.size(); ++k) {
    const PslgHole& h = pslg.holes[k];
    const std::string name = "hole point " + std::to_string(k + 1);
    for (std::size_t i = 0; i < pslg.segments.size(); ++i) {
      const PslgNode& a = pslg.nodes[pslg.segments[i].a];
      const PslgNode& b = pslg.nodes[pslg.segments[i].b];
      if (squared_distance_point_segment(h.x, h.y, a.x, a.y, b.x, b.y) <= tol * tol)
        throw_input_error(pslg.file, h.line, name + " lies on segment " + std::to_string(i + 1));
    }
    const int loops = ray_crossings(pslg, h.x, h.y);
    if (loops == 0) throw_input_error(pslg.file, h.line, name + " is outside the domain");
    if (loops % 2 != 0)
      throw_input_error(pslg.file, h.line, name + " is inside the meshed region, inside no hole loop");
  }
}

}  // namespace

double pslg_tolerance(const Pslg& pslg) {
  if (pslg.nodes.empty()) return 0.0;
  double xmin = pslg.nodes[0].x, xmax = xmin, ymin = pslg.nodes[0].y, ymax = ymin;
  for (const PslgNode& n : pslg.nodes) {
    xmin = std::min(xmin, n.x); xmax = std::max(xmax, n.x);
    ymin = std::min(ymin, n.y); ymax = std::max(ymax, n.y);
  }
  return kGeometryRelTol * std::hypot(xmax - xmin, ymax - ymin);
}

void validate_pslg(const Pslg& pslg, double tol) {
  if (pslg.segments.size() < 3 || pslg.nodes.size() < 3)
    throw_input_error(pslg.file, 0, "nothing to mesh: at least 3 nodes and 3 segments are needed");
  check_size_entries(pslg);
  check_nodes_distinct(pslg, tol);
  check_segment_lengths(pslg, tol);
  check_boundary_closed(pslg);
  check_segments_disjoint(pslg, tol);
  check_hole_points(pslg, tol);
}

}  // namespace pk
