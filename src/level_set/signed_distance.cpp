#include "level_set/signed_distance.hpp"

#include <curvesmooth/errors.hpp>

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace curvesmooth {

namespace {
using AabbKernel = CGAL::Simple_cartesian<double>;
using Segment3 = AabbKernel::Segment_3;
using SegmentIterator = std::vector<Segment3>::const_iterator;
using Primitive = CGAL::AABB_segment_primitive<AabbKernel, SegmentIterator>;
using Traits = CGAL::AABB_traits<AabbKernel, Primitive>;
using Tree = CGAL::AABB_tree<Traits>;
}  // namespace

struct SegmentDistance::Tree {
  std::vector<Segment3> segments;  // the tree points into this vector: it must not move
  ::curvesmooth::Tree tree;
};

SegmentDistance::SegmentDistance(const std::vector<Vec2>& a, const std::vector<Vec2>& b)
    : tree_(std::make_unique<Tree>()) {
  tree_->segments.reserve(a.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (a[k].x == b[k].x && a[k].y == b[k].y) continue;
    tree_->segments.emplace_back(AabbKernel::Point_3(a[k].x, a[k].y, 0.0),
                                 AabbKernel::Point_3(b[k].x, b[k].y, 0.0));
  }
  if (!tree_->segments.empty()) {
    tree_->tree.insert(tree_->segments.begin(), tree_->segments.end());
    tree_->tree.build();
    tree_->tree.accelerate_distance_queries();
    // One query now builds the search structure, so later queries from many threads only read.
    tree_->tree.squared_distance(AabbKernel::Point_3(0.0, 0.0, 0.0));
  }
}

SegmentDistance::~SegmentDistance() = default;
SegmentDistance::SegmentDistance(SegmentDistance&&) noexcept = default;
SegmentDistance& SegmentDistance::operator=(SegmentDistance&&) noexcept = default;

bool SegmentDistance::empty() const { return tree_->segments.empty(); }

double SegmentDistance::operator()(Vec2 p) const {
  if (empty()) return std::numeric_limits<double>::infinity();
  return std::sqrt(tree_->tree.squared_distance(AabbKernel::Point_3(p.x, p.y, 0.0)));
}

namespace {
SegmentDistance ring_segments(const std::vector<Polyline>& rings) {
  std::vector<Vec2> a, b;
  for (const Polyline& ring : rings) {
    if (ring.size() < 3) throw InvalidInput("a closed curve needs at least 3 points, got " + std::to_string(ring.size()));
    for (std::size_t k = 0; k < ring.size(); ++k) {
      a.push_back(ring[k]);
      b.push_back(ring[(k + 1) % ring.size()]);
    }
  }
  return SegmentDistance(a, b);
}
}  // namespace

SignedDistance::SignedDistance(const std::vector<Polyline>& rings, double cap)
    : distance_(ring_segments(rings)), rule_(rings), length_(total_length(rings)), cap_(cap) {}

double SignedDistance::operator()(Vec2 p) const {
  const double exact = distance_(p);
  const double d = exact < cap_ ? exact : cap_;  // also a NaN or infinite distance from overflowing coordinates
  return rule_.inside(p) ? -d : d;
}

std::vector<double> SignedDistance::evaluate(const std::vector<Vec2>& points) const {
  std::vector<double> value(points.size());
  const long n = static_cast<long>(points.size());
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) value[i] = (*this)(points[i]);
  return value;
}

}  // namespace curvesmooth
