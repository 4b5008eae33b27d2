// mesh_criteria.hpp: refinement criteria for CGAL's 2D Delaunay mesher: a face is bad if its
// smallest angle is below the bound or its longest edge exceeds the size field h at its centroid.
// Models CGAL's MeshingCriteria_2 concept (Quality, Is_bad, is_bad_object()).
#ifndef PAKFSI_MESH_CRITERIA_HPP
#define PAKFSI_MESH_CRITERIA_HPP

#include <CGAL/Mesh_2/Face_badness.h>

#include <cmath>
#include <utility>

#include "size_field.hpp"

namespace pk {

/// Angle-and-size criteria; holds a pointer to the size field, which must outlive it.
template <class Cdt>
class SizeAngleCriteria {
 public:
  /// Quality of a face: first = sin^2 of its smallest angle, second = (longest edge / h)^2.
  /// q1 < q2 means q1 is refined first: oversize faces first (largest first), then worst angle.
  struct Quality : public std::pair<double, double> {
    Quality() : std::pair<double, double>(1.0, 0.0) {}
    /// Makes a quality value.  sine2 [in] sin^2(min angle) [-];  size2 [in] (l_max/h)^2 [-]
    Quality(double sine2, double size2) : std::pair<double, double>(sine2, size2) {}
    /// sin^2 of the smallest angle [-].
    double sine() const { return first; }
    /// Squared ratio of the longest edge to the local size [-].
    double size() const { return second; }
    /// Priority order (see the struct comment).  q [in] the other quality
    bool operator<(const Quality& q) const {
      if (size() > 1.0) return q.size() > 1.0 ? size() > q.size() : true;
      if (q.size() > 1.0) return false;
      return sine() < q.sine();
    }
  };

  /// Functor classifying faces.
  class Is_bad {
   public:
    /// Makes the functor.  sine2_bound [in] sin^2(min angle) [-];  field [in] size field
    Is_bad(double sine2_bound, const SizeField* field) : sine2_bound_(sine2_bound), field_(field) {}

    /// Badness from a stored quality.  q [in] quality
    CGAL::Mesh_2::Face_badness operator()(const Quality& q) const {
      if (q.size() > 1.0) return CGAL::Mesh_2::IMPERATIVELY_BAD;
      return q.sine() < sine2_bound_ ? CGAL::Mesh_2::BAD : CGAL::Mesh_2::NOT_BAD;
    }

    /// Computes the quality of face fh and classifies it.
    ///   fh [in] finite face of the triangulation;  q [out] its quality
    CGAL::Mesh_2::Face_badness operator()(const typename Cdt::Face_handle& fh, Quality& q) const {
      const auto& pa = fh->vertex(0)->point();
      const auto& pb = fh->vertex(1)->point();
      const auto& pc = fh->vertex(2)->point();
      const double ax = pa.x(), ay = pa.y(), bx = pb.x(), by = pb.y(), cx = pc.x(), cy = pc.y();
      const double la = (bx - cx) * (bx - cx) + (by - cy) * (by - cy);
      const double lb = (cx - ax) * (cx - ax) + (cy - ay) * (cy - ay);
      const double lc = (ax - bx) * (ax - bx) + (ay - by) * (ay - by);
      // The two longest edges enclose the smallest angle.
      double l_max = la, l_mid = lb;
      if (l_mid > l_max) std::swap(l_mid, l_max);
      if (lc > l_max) { l_mid = l_max; l_max = lc; }
      else if (lc > l_mid) { l_mid = lc; }
      const double h = field_->at((ax + bx + cx) / 3.0, (ay + by + cy) / 3.0);
      q.second = l_max / (h * h);
      if (q.size() > 1.0) {
        q.first = 1.0;
        return CGAL::Mesh_2::IMPERATIVELY_BAD;
      }
      const double twice_area = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
      q.first = (twice_area * twice_area) / (l_max * l_mid);
      return q.sine() < sine2_bound_ ? CGAL::Mesh_2::BAD : CGAL::Mesh_2::NOT_BAD;
    }

   private:
    double sine2_bound_;
    const SizeField* field_;
  };

  /// Makes the criteria.
  ///   min_angle_deg [in] smallest angle wanted [deg];  field [in] size field (not owned)
  SizeAngleCriteria(double min_angle_deg, const SizeField* field)
      : sine2_bound_(std::pow(std::sin(min_angle_deg * kDegToRad), 2)), field_(field) {}

  /// The classifying functor CGAL's mesher calls.
  Is_bad is_bad_object() const { return Is_bad(sine2_bound_, field_); }

 private:
  static constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
  double sine2_bound_;
  const SizeField* field_;
};

}  // namespace pk

#endif
