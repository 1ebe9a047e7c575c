#pragma once
/// @file
/// 2D spatial indices over building bounding boxes: the candidate stage of the link tracer.
/// Two are kept so that the choice is measured (bench/environment/link-trace-bench.cc): a uniform
/// grid walked column by column along the segment, and a Boost.Geometry R*-tree.

#include <cstddef>
#include <functional>
#include <memory>
#include <vector>

#include <Eigen/Core>

namespace skyroad {

/// An axis-aligned box in the x-y plane [m].
struct Box2 {
  Eigen::Vector2d lo;
  Eigen::Vector2d hi;
};

enum class IndexKind {
  kGrid,   ///< uniform grid, cell ~ sqrt(map area / buildings), segment walked column by column
  kRtree,  ///< boost::geometry::index::rtree, R* split, 16 entries per node
};

class SpatialIndex {
 public:
  virtual ~SpatialIndex() = default;
  /// Calls `visit` with the indices of boxes that may meet segment p0-p1 (a superset: every box
  /// the segment meets, possibly more, possibly repeated, in no set order) until it returns false:
  /// a trace that stops at its first wall stops the walk there too. The grid walks the segment's
  /// cells in order.
  virtual void VisitSegmentCandidates(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1,
                                      const std::function<bool(std::size_t)>& visit) const = 0;
  /// Appends to `out` the indices of boxes meeting [lo, hi] (possibly repeated).
  virtual void BoxCandidates(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                             std::vector<std::size_t>& out) const = 0;
};

/// Builds an index over `boxes` (already inflated by the caller's tolerance).
std::unique_ptr<SpatialIndex> MakeSpatialIndex(IndexKind kind, const std::vector<Box2>& boxes);

}  // namespace skyroad
