#pragma once
// Label placement for plots: each label goes beside its point where it overlaps no label placed
// before it, no obstacle (the markers it must not hide) and stays inside the bounds. Greedy, in
// the order given: first the 8 places around the marker, then rings further out (drawn with a
// leader line back to the point), then the free place nearest the point anywhere in the bounds.
// Plain geometry, no Qt, so it is testable without fonts.
#include <vector>

namespace voxlab {

struct LabelBox {
  double x = 0, y = 0, w = 0, h = 0; // top-left corner and size, pixels (y down)
  bool intersects(const LabelBox& o) const { return x < o.x + o.w && o.x < x + w && y < o.y + o.h && o.y < y + h; }
  bool inside(const LabelBox& b) const { return x >= b.x && y >= b.y && x + w <= b.x + b.w && y + h <= b.y + b.h; }
};

struct LabelRequest {
  double x = 0, y = 0; // the point the label names
  double w = 0, h = 0; // the label's size
};

struct LabelPlacement {
  LabelBox box;
  bool leader = false;  // away from its point: draw a line from the point to the box
  bool overlaps = false; // no free place was left anywhere: placed beside its point anyway
};

struct LabelLayoutOptions {
  double markerRadius = 6; // labels start this far from their point
  double gap = 1;          // kept free around every placed label
  int rings = 10;          // rings beyond the first before the search of the whole bounds
};

// Places every label (one placement per request, in order). `obstacles` must not be covered;
// `avoid` (e.g. the markers of points without labels) is only avoided where a place is left
// that also avoids it.
std::vector<LabelPlacement> placeLabels(const std::vector<LabelRequest>& labels, const LabelBox& bounds,
                                        const std::vector<LabelBox>& obstacles, const std::vector<LabelBox>& avoid = {},
                                        const LabelLayoutOptions& options = {});

// A square box of half-size r around (x, y): a marker as an obstacle.
LabelBox markerBox(double x, double y, double r);

} // namespace voxlab
