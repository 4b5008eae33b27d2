// plane_geometry.hpp: small inline helpers of plane geometry in double precision.
#ifndef PAKFSI_PLANE_GEOMETRY_HPP
#define PAKFSI_PLANE_GEOMETRY_HPP

#include <algorithm>

#include "box_tree.hpp"

namespace pk {

/// Squared distance from point p to segment [a, b] [m^2].
///   px, py [in] point [m];  ax, ay, bx, by [in] segment end points [m]
inline double squared_distance_point_segment(double px, double py, double ax, double ay, double bx, double by) {
  const double ux = bx - ax, uy = by - ay;
  const double wx = px - ax, wy = py - ay;
  const double len2 = ux * ux + uy * uy;
  double t = 0.0;
  if (len2 > 0.0) t = std::clamp((wx * ux + wy * uy) / len2, 0.0, 1.0);
  const double dx = wx - t * ux, dy = wy - t * uy;
  return dx * dx + dy * dy;
}

/// Bounding box of segment [a, b], grown by margin on every side.
///   ax, ay, bx, by [in] end points [m];  margin [in] growth [m]
inline Box2 segment_box(double ax, double ay, double bx, double by, double margin) {
  Box2 box;
  box.xmin = std::min(ax, bx) - margin;
  box.xmax = std::max(ax, bx) + margin;
  box.ymin = std::min(ay, by) - margin;
  box.ymax = std::max(ay, by) + margin;
  return box;
}

}  // namespace pk

#endif
