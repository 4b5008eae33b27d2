// size_field.cpp: see size_field.hpp.
#include "size_field.hpp"

#include <cmath>

#include "plane_geometry.hpp"

namespace pk {

SizeField::SizeField(const Pslg& pslg) : h_global_(pslg.h_global), h_min_(pslg.h_global) {
  for (const RefineEntry& e : pslg.refine) {
    Part part;
    part.h = e.h;
    part.r = e.r;
    part.g = e.g;
    std::vector<Box2> boxes;
    for (const PslgSegment& s : pslg.segments) {
      if (s.marker != e.marker) continue;
      const PslgNode& a = pslg.nodes[s.a];
      const PslgNode& b = pslg.nodes[s.b];
      part.seg.insert(part.seg.end(), {a.x, a.y, b.x, b.y});
      boxes.push_back(segment_box(a.x, a.y, b.x, b.y, 0.0));
    }
    part.tree.build(boxes);
    h_min_ = std::min(h_min_, e.h);
    parts_.push_back(std::move(part));
  }
}

double SizeField::at(double x, double y) const {
  double h = h_global_;
  for (const Part& p : parts_) {
    if (p.h >= h) continue;
    if (p.g == 0.0 || p.tree.empty()) {
      // Without growth the entry's size holds everywhere (d_k does not matter).
      if (p.g == 0.0) h = p.h;
      continue;
    }
    // Beyond this distance the entry gives a size >= the current h: no need to look farther.
    const double d_cut = p.r + (h - p.h) / p.g;
    const double d2 = p.tree.nearest_squared(x, y, d_cut * d_cut, [&](int i) {
      const double* s = &p.seg[4 * static_cast<std::size_t>(i)];
      return squared_distance_point_segment(x, y, s[0], s[1], s[2], s[3]);
    });
    const double d = std::sqrt(d2);
    if (d < d_cut) h = std::min(h, p.h + p.g * std::max(0.0, d - p.r));
  }
  return h;
}

}  // namespace pk
