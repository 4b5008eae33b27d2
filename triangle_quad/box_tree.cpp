// box_tree.cpp: see box_tree.hpp.
#include "box_tree.hpp"

namespace pk {

void BoxTree::build(const std::vector<Box2>& boxes) {
  item_boxes_ = boxes;
  nodes_.clear();
  items_.resize(boxes.size());
  for (std::size_t i = 0; i < boxes.size(); ++i) items_[i] = static_cast<int>(i);
  if (boxes.empty()) return;
  nodes_.reserve(2 * boxes.size() / kLeafSize + 2);
  nodes_.emplace_back();
  build_node(0, 0, static_cast<int>(boxes.size()));
}

void BoxTree::build_node(int node, int begin, int end) {
  Box2 box = item_boxes_[items_[begin]];
  for (int k = begin + 1; k < end; ++k) {
    const Box2& b = item_boxes_[items_[k]];
    box.xmin = std::min(box.xmin, b.xmin);
    box.ymin = std::min(box.ymin, b.ymin);
    box.xmax = std::max(box.xmax, b.xmax);
    box.ymax = std::max(box.ymax, b.ymax);
  }
  nodes_[node].box = box;
  if (end - begin <= kLeafSize) {
    nodes_[node].first = begin;
    nodes_[node].count = end - begin;
    return;
  }
  const bool split_x = (box.xmax - box.xmin) >= (box.ymax - box.ymin);
  const int mid = begin + (end - begin) / 2;
  std::nth_element(items_.begin() + begin, items_.begin() + mid, items_.begin() + end, [&](int a, int b) {
    const Box2& ba = item_boxes_[a];
    const Box2& bb = item_boxes_[b];
    return split_x ? (ba.xmin + ba.xmax) < (bb.xmin + bb.xmax) : (ba.ymin + ba.ymax) < (bb.ymin + bb.ymax);
  });
  const int left = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  nodes_.emplace_back();
  nodes_[node].first = left;
  nodes_[node].count = 0;
  build_node(left, begin, mid);
  build_node(left + 1, mid, end);
}

}  // namespace pk
