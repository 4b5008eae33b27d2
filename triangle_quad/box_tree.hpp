// box_tree.hpp: a static 2D bounding-box hierarchy over items (segments or points) for overlap
// queries and nearest-distance queries with a cut-off. Built once, queried many times, no state
// besides the tree itself.
#ifndef PAKFSI_BOX_TREE_HPP
#define PAKFSI_BOX_TREE_HPP

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

namespace pk {

/// Axis-aligned box [xmin, xmax] x [ymin, ymax] in model units [m].
struct Box2 {
  double xmin = 0.0, ymin = 0.0, xmax = 0.0, ymax = 0.0;
};

/// Squared distance from point (x, y) to box b [m^2] (0 inside).
///   x, y [in] point [m];  b [in] box
inline double squared_distance_to_box(double x, double y, const Box2& b) {
  const double dx = std::max({b.xmin - x, 0.0, x - b.xmax});
  const double dy = std::max({b.ymin - y, 0.0, y - b.ymax});
  return dx * dx + dy * dy;
}

/// True if boxes a and b overlap (closed boxes).
///   a, b [in] boxes
inline bool boxes_overlap(const Box2& a, const Box2& b) {
  return a.xmin <= b.xmax && b.xmin <= a.xmax && a.ymin <= b.ymax && b.ymin <= a.ymax;
}

/// Bounding-box hierarchy over items 0..n-1 given by their boxes.
class BoxTree {
 public:
  /// Builds the tree (median split along the longer axis, up to kLeafSize items per leaf).
  ///   boxes [in] boxes(n): box of item i
  void build(const std::vector<Box2>& boxes);

  /// Calls visit(i) for every item i whose box overlaps query.
  ///   query [in] query box;  visit [in] callable taking the item index (int)
  template <class Visit>
  void for_each_overlap(const Box2& query, Visit&& visit) const {
    if (nodes_.empty()) return;
    std::vector<int> stack{0};
    while (!stack.empty()) {
      const Node& node = nodes_[stack.back()];
      stack.pop_back();
      if (!boxes_overlap(node.box, query)) continue;
      if (node.count > 0) {
        for (int k = node.first; k < node.first + node.count; ++k)
          if (boxes_overlap(item_boxes_[items_[k]], query)) visit(items_[k]);
      } else {
        stack.push_back(node.first);
        stack.push_back(node.first + 1);
      }
    }
  }

  /// Smallest squared distance from (x, y) to the items, or cutoff_sq when none is closer.
  ///   x, y      [in] query point [m]
  ///   cutoff_sq [in] squared search radius [m^2]; items farther away are not examined
  ///   item_sq   [in] callable (int item) -> squared distance from the point to that item [m^2]
  template <class ItemDistance>
  double nearest_squared(double x, double y, double cutoff_sq, ItemDistance&& item_sq) const {
    double best = cutoff_sq;
    if (nodes_.empty()) return best;
    std::vector<int> stack{0};
    while (!stack.empty()) {
      const Node& node = nodes_[stack.back()];
      stack.pop_back();
      if (squared_distance_to_box(x, y, node.box) >= best) continue;
      if (node.count > 0) {
        for (int k = node.first; k < node.first + node.count; ++k) {
          const int item = items_[k];
          if (squared_distance_to_box(x, y, item_boxes_[item]) < best) best = std::min(best, item_sq(item));
        }
      } else {
        const int a = node.first, b = node.first + 1;
        const double da = squared_distance_to_box(x, y, nodes_[a].box);
        const double db = squared_distance_to_box(x, y, nodes_[b].box);
        // Push the nearer child last so it is examined first.
        if (da < db) { stack.push_back(b); stack.push_back(a); }
        else         { stack.push_back(a); stack.push_back(b); }
      }
    }
    return best;
  }

  /// True if the tree holds no item.
  bool empty() const { return nodes_.empty(); }

 private:
  static constexpr int kLeafSize = 4;
  /// A node: leaf if count > 0 (items_[first .. first+count-1]), else children first, first+1.
  struct Node {
    Box2 box;
    int first = 0;
    int count = 0;
  };
  /// Builds the subtree of node for items_[begin, end).
  ///   node [in] index into nodes_;  begin, end [in] item range
  void build_node(int node, int begin, int end);

  std::vector<Node> nodes_;
  std::vector<int> items_;
  std::vector<Box2> item_boxes_;
};

}  // namespace pk

#endif
