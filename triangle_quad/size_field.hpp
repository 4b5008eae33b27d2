// size_field.hpp: the mesh size field of meshgen,
//   h(x) = min( h_global, min_k [ h_k + g_k * max(0, d_k(x) - r_k) ] ),
// d_k(x) = Euclidean distance from x to the union of the input segments carrying marker m_k.
#ifndef PAKFSI_SIZE_FIELD_HPP
#define PAKFSI_SIZE_FIELD_HPP

#include <vector>

#include "box_tree.hpp"
#include "pslg.hpp"

namespace pk {

/// Evaluates h(x) with one box tree per refine entry (distance queries cut off where the entry
/// can no longer lower h).
class SizeField {
 public:
  /// Builds the field from the size and refine entries of pslg (validated: h > 0, r, g >= 0).
  ///   pslg [in] input graph; the segments are copied, pslg may go away afterwards
  explicit SizeField(const Pslg& pslg);

  /// Local size h at point (x, y) [m].
  ///   x, y [in] point [m]
  double at(double x, double y) const;

  /// Smallest size anywhere: min(h_global, min_k h_k) [m].
  double minimum() const { return h_min_; }

 private:
  /// One refine entry with the segments of its marker.
  struct Part {
    double h = 0.0, r = 0.0, g = 0.0;
    std::vector<double> seg;  ///< 4 per segment: ax, ay, bx, by [m]
    BoxTree tree;
  };
  double h_global_ = 0.0;
  double h_min_ = 0.0;
  std::vector<Part> parts_;
};

}  // namespace pk

#endif
