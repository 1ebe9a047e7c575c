#include "core/environment-index.h"

#include <algorithm>
#include <cmath>

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/box.hpp>
#include <boost/geometry/geometries/point.hpp>
#include <boost/geometry/geometries/segment.hpp>
#include <boost/geometry/index/rtree.hpp>

namespace skyroad {
namespace {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;

class GridIndex final : public SpatialIndex {
 public:
  explicit GridIndex(const std::vector<Box2>& boxes) {
    if (boxes.empty()) return;
    m_lo = boxes[0].lo;
    Eigen::Vector2d hi = boxes[0].hi;
    for (const auto& b : boxes) {
      m_lo = m_lo.cwiseMin(b.lo);
      hi = hi.cwiseMax(b.hi);
    }
    const Eigen::Vector2d extent = (hi - m_lo).cwiseMax(1.0);
    // About one building per cell, cells between 5 m and 500 m, at most 4 million cells.
    m_cell = std::clamp(std::sqrt(extent.x() * extent.y() / boxes.size()), 5.0, 500.0);
    while ((extent.x() / m_cell + 1) * (extent.y() / m_cell + 1) > 4e6) m_cell *= 2.0;
    m_nx = static_cast<int>(extent.x() / m_cell) + 1;
    m_ny = static_cast<int>(extent.y() / m_cell) + 1;
    std::vector<std::size_t> counts(static_cast<std::size_t>(m_nx) * m_ny + 1, 0);
    auto each = [&](const Box2& b, auto&& f) {
      const int i0 = ClampX(b.lo.x()), i1 = ClampX(b.hi.x());
      const int j0 = ClampY(b.lo.y()), j1 = ClampY(b.hi.y());
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) f(static_cast<std::size_t>(j) * m_nx + i);
    };
    for (const auto& b : boxes) each(b, [&](std::size_t c) { ++counts[c + 1]; });
    for (std::size_t c = 1; c < counts.size(); ++c) counts[c] += counts[c - 1];
    m_start = counts;
    m_items.resize(counts.back());
    for (std::size_t k = 0; k < boxes.size(); ++k) {
      each(boxes[k], [&](std::size_t c) { m_items[counts[c]++] = k; });
    }
  }

  void VisitSegmentCandidates(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1,
                              const std::function<bool(std::size_t)>& visit) const override {
    WalkCells(p0, p1, [&](std::size_t cell) {
      for (std::size_t i = m_start[cell]; i < m_start[cell + 1]; ++i) {
        if (!visit(m_items[i])) return false;
      }
      return true;
    });
  }

  void BoxCandidates(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                     std::vector<std::size_t>& out) const override {
    if (m_nx == 0 || hi.x() < lo.x() || hi.y() < lo.y()) return;
    for (int j = ClampY(lo.y()); j <= ClampY(hi.y()); ++j) {
      for (int i = ClampX(lo.x()); i <= ClampX(hi.x()); ++i) {
        const std::size_t cell = static_cast<std::size_t>(j) * m_nx + i;
        out.insert(out.end(), m_items.begin() + m_start[cell], m_items.begin() + m_start[cell + 1]);
      }
    }
  }

 private:
  /// Calls `cellFn(cell)` for the cells segment p0-p1 may touch, column by column along its major
  /// axis, until it returns false. In each column (row) it takes the cells that the segment's
  /// extent there covers, widened by a margin: conservative, no ray-walking corner cases.
  template <typename CellFn>
  void WalkCells(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1, CellFn&& cellFn) const {
    if (m_nx == 0) return;
    const bool alongX = std::abs(p1.x() - p0.x()) >= std::abs(p1.y() - p0.y());
    const int axis = alongX ? 0 : 1;
    const int other = 1 - axis;
    Eigen::Vector2d a = p0, b = p1;
    if (a[axis] > b[axis]) std::swap(a, b);
    const double span = b[axis] - a[axis];
    const double slope = span > 0.0 ? (b[other] - a[other]) / span : 0.0;
    const int c0 = Clamp(a[axis], axis), c1 = Clamp(b[axis], axis);
    constexpr double kMargin = 1e-6;
    for (int c = c0; c <= c1; ++c) {
      const double s0 = std::max(a[axis], m_lo[axis] + c * m_cell);
      const double s1 = std::min(b[axis], m_lo[axis] + (c + 1) * m_cell);
      double o0 = a[other] + (s0 - a[axis]) * slope;
      double o1 = a[other] + (std::max(s0, s1) - a[axis]) * slope;
      if (c == c0) o0 = a[other];
      if (c == c1) o1 = b[other];
      if (o0 > o1) std::swap(o0, o1);
      const int r0 = Clamp(o0 - kMargin, other), r1 = Clamp(o1 + kMargin, other);
      for (int r = r0; r <= r1; ++r) {
        const std::size_t cell = alongX ? static_cast<std::size_t>(r) * m_nx + c
                                        : static_cast<std::size_t>(c) * m_nx + r;
        if (!cellFn(cell)) return;
      }
    }
  }

  int Clamp(double v, int axis) const {
    const int n = axis == 0 ? m_nx : m_ny;
    const double c = std::floor((v - m_lo[axis]) / m_cell);
    if (!(c >= 0.0)) return 0;  // also catches NaN
    return c >= n - 1 ? n - 1 : static_cast<int>(c);
  }
  int ClampX(double x) const { return Clamp(x, 0); }
  int ClampY(double y) const { return Clamp(y, 1); }

  Eigen::Vector2d m_lo = Eigen::Vector2d::Zero();
  double m_cell = 1.0;
  int m_nx = 0;
  int m_ny = 0;
  std::vector<std::size_t> m_start;  ///< CSR offsets into m_items, one per cell + 1
  std::vector<std::size_t> m_items;
};

class RtreeIndex final : public SpatialIndex {
 public:
  using Point = bg::model::point<double, 2, bg::cs::cartesian>;
  using Box = bg::model::box<Point>;
  using Segment = bg::model::segment<Point>;
  using Value = std::pair<Box, std::size_t>;

  explicit RtreeIndex(const std::vector<Box2>& boxes) {
    std::vector<Value> values;
    values.reserve(boxes.size());
    for (std::size_t k = 0; k < boxes.size(); ++k) {
      values.emplace_back(
          Box(Point(boxes[k].lo.x(), boxes[k].lo.y()), Point(boxes[k].hi.x(), boxes[k].hi.y())), k);
    }
    m_tree = Tree(values.begin(), values.end());  // packing (bulk) construction
  }

  void VisitSegmentCandidates(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1,
                              const std::function<bool(std::size_t)>& visit) const override {
    const Segment s(Point(p0.x(), p0.y()), Point(p1.x(), p1.y()));
    for (auto it = m_tree.qbegin(bgi::intersects(s)); it != m_tree.qend(); ++it) {
      if (!visit(it->second)) return;
    }
  }

  void BoxCandidates(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                     std::vector<std::size_t>& out) const override {
    const Box b(Point(lo.x(), lo.y()), Point(hi.x(), hi.y()));
    for (auto it = m_tree.qbegin(bgi::intersects(b)); it != m_tree.qend(); ++it) {
      out.push_back(it->second);
    }
  }

 private:
  using Tree = bgi::rtree<Value, bgi::rstar<16>>;
  Tree m_tree;
};

}  // namespace

std::unique_ptr<SpatialIndex> MakeSpatialIndex(IndexKind kind, const std::vector<Box2>& boxes) {
  if (kind == IndexKind::kRtree) return std::make_unique<RtreeIndex>(boxes);
  return std::make_unique<GridIndex>(boxes);
}

}  // namespace skyroad
