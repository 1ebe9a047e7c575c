#include "core/environment.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <utility>

#include "core/building-geometry.h"
#include "core/environment-index.h"
#include "core/error.h"

namespace skyroad {

struct Environment::Impl {
  std::vector<Building> buildings;
  std::vector<Box2> boxes;  ///< footprint bounding boxes, inflated by the index margin
  std::unique_ptr<SpatialIndex> index;
  std::unordered_map<std::string, std::size_t> byId;
  Eigen::Vector2d lo = Eigen::Vector2d::Zero();
  Eigen::Vector2d hi = Eigen::Vector2d::Zero();
  double minBase = 0.0;
  double maxRoof = 0.0;
};

namespace {

/// Margin added to bounding boxes [m] so that rounding in the candidate stage never loses a
/// building that TracePrism() would hit.
constexpr double kIndexMargin = 1e-3;

const std::vector<Building>& NoBuildings() {
  static const std::vector<Building> kEmpty;
  return kEmpty;
}

/// Clips the parameter range [t0, t1] of a + t d to the slab lo <= coordinate <= hi.
bool ClipSlab(double a, double d, double lo, double hi, double& t0, double& t1) {
  if (d == 0.0) return a >= lo && a <= hi;
  double s0 = (lo - a) / d, s1 = (hi - a) / d;
  if (s0 > s1) std::swap(s0, s1);
  t0 = std::max(t0, s0);
  t1 = std::min(t1, s1);
  return t0 <= t1;
}

/// True if segment a-b may meet the box (x-y box, z from base to roof).
bool MeetsBox(const Box2& box, double base, double roof, const Vec3& a, const Vec3& d) {
  double t0 = 0.0, t1 = 1.0;
  return ClipSlab(a.z(), d.z(), base - kIndexMargin, roof + kIndexMargin, t0, t1) &&
         ClipSlab(a.x(), d.x(), box.lo.x(), box.hi.x(), t0, t1) &&
         ClipSlab(a.y(), d.y(), box.lo.y(), box.hi.y(), t0, t1);
}

bool Misses(const PrismHit& hit) {
  return hit.walls == 0 && hit.length == 0.0;
}

void AddHit(std::size_t k, const PrismHit& hit, LinkTrace& trace) {
  trace.walls += hit.walls;
  trace.insideDistance += hit.length;
  trace.buildings.push_back(k);
}

}  // namespace

Environment::Environment() : Environment(std::vector<Building>{}) {}

Environment::Environment(std::vector<Building> buildings)
    : Environment(std::move(buildings), IndexKind::kGrid) {}

Environment::Environment(std::vector<Building> buildings, IndexKind index) {
  auto impl = std::make_shared<Impl>();
  impl->boxes.reserve(buildings.size());
  for (std::size_t k = 0; k < buildings.size(); ++k) {
    Building& b = buildings[k];
    b.footprint = NormalizeRing(std::move(b.footprint));
    const std::string problem = FootprintProblem(b);
    if (!problem.empty()) {
      throw Error("building '" + b.id + "' (index " + std::to_string(k) + "): " + problem);
    }
    Box2 box{b.footprint[0], b.footprint[0]};
    for (const auto& p : b.footprint) {
      box.lo = box.lo.cwiseMin(p);
      box.hi = box.hi.cwiseMax(p);
    }
    if (k == 0) {
      impl->lo = box.lo;
      impl->hi = box.hi;
      impl->minBase = b.base;
      impl->maxRoof = b.roof;
    }
    impl->lo = impl->lo.cwiseMin(box.lo);
    impl->hi = impl->hi.cwiseMax(box.hi);
    impl->minBase = std::min(impl->minBase, b.base);
    impl->maxRoof = std::max(impl->maxRoof, b.roof);
    box.lo.array() -= kIndexMargin;
    box.hi.array() += kIndexMargin;
    impl->boxes.push_back(box);
    impl->byId.emplace(b.id, k);
  }
  impl->buildings = std::move(buildings);
  impl->index = MakeSpatialIndex(index, impl->boxes);
  m_impl = std::move(impl);
}

const std::vector<Building>& Environment::Buildings() const {
  return m_impl ? m_impl->buildings : NoBuildings();
}

LinkTrace Environment::Trace(const Vec3& a, const Vec3& b) const {
  return TraceWithin(a, b, 0.0, 0.0, std::numeric_limits<double>::infinity());
}

LinkTrace Environment::TraceWithin(const Vec3& a, const Vec3& b, double betaDb, double gammaDbPerM,
                                   double budgetDb) const {
  LinkTrace trace;
  if (!m_impl || m_impl->buildings.empty()) return trace;
  const Impl& s = *m_impl;
  const Vec3 d = b - a;
  // Only the part of the link between the lowest base and the highest roof can hit anything.
  double t0 = 0.0, t1 = 1.0;
  if (!ClipSlab(a.z(), d.z(), s.minBase - kIndexMargin, s.maxRoof + kIndexMargin, t0, t1)) {
    return trace;
  }
  // Candidates come in the index's walk order, a building possibly several times (once per cell
  // it covers): a per-thread stamp tests each once, and the walk stops as soon as the obstacle
  // term exceeds the budget. The hits are summed in building order at the end, so a full trace
  // gives the same bits whatever the walk order.
  thread_local std::vector<std::uint32_t> stamp;
  thread_local std::uint32_t epoch = 0;
  thread_local std::vector<std::pair<std::size_t, PrismHit>> hits;
  if (stamp.size() < s.buildings.size()) stamp.resize(s.buildings.size(), 0);
  if (++epoch == 0) {  // wrapped: forget every stamp
    std::fill(stamp.begin(), stamp.end(), 0);
    epoch = 1;
  }
  hits.clear();
  int walls = 0;
  double inside = 0.0;
  const Vec3 p0 = a + t0 * d, p1 = a + t1 * d;
  s.index->VisitSegmentCandidates(p0.head<2>(), p1.head<2>(), [&](std::size_t k) {
    if (stamp[k] == epoch) return true;
    stamp[k] = epoch;
    const Building& building = s.buildings[k];
    if (!MeetsBox(s.boxes[k], building.base, building.roof, a, d)) return true;
    const PrismHit hit = TracePrism(building, a, b);
    if (Misses(hit)) return true;
    hits.emplace_back(k, hit);
    walls += hit.walls;
    inside += hit.length;
    if (walls * betaDb + inside * gammaDbPerM > budgetDb) {
      trace.exceeded = true;
      return false;
    }
    return true;
  });
  std::sort(hits.begin(), hits.end(),
            [](const auto& x, const auto& y) { return x.first < y.first; });
  for (const auto& [k, hit] : hits) AddHit(k, hit, trace);
  return trace;
}

LinkTrace Environment::TraceBruteForce(const Vec3& a, const Vec3& b) const {
  LinkTrace trace;
  if (!m_impl) return trace;
  const Vec3 d = b - a;
  for (std::size_t k = 0; k < m_impl->buildings.size(); ++k) {
    const Building& building = m_impl->buildings[k];
    if (!MeetsBox(m_impl->boxes[k], building.base, building.roof, a, d)) continue;
    const PrismHit hit = TracePrism(building, a, b);
    if (!Misses(hit)) AddHit(k, hit, trace);
  }
  return trace;
}

std::vector<std::size_t> Environment::BuildingsInBox(const Eigen::Vector2d& lo,
                                                     const Eigen::Vector2d& hi) const {
  std::vector<std::size_t> out;
  if (!m_impl) return out;
  m_impl->index->BoxCandidates(lo, hi, out);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  // The index boxes carry a margin: keep only exact bounding-box overlaps.
  out.erase(std::remove_if(out.begin(), out.end(),
                           [&](std::size_t k) {
                             const Box2& b = m_impl->boxes[k];
                             return b.lo.x() + kIndexMargin > hi.x() ||
                                    b.hi.x() - kIndexMargin < lo.x() ||
                                    b.lo.y() + kIndexMargin > hi.y() ||
                                    b.hi.y() - kIndexMargin < lo.y();
                           }),
            out.end());
  return out;
}

bool Environment::IsInside(const Vec3& p) const {
  if (!m_impl) return false;
  std::vector<std::size_t> candidates;
  m_impl->index->BoxCandidates(p.head<2>(), p.head<2>(), candidates);
  for (const std::size_t k : candidates) {
    const Building& b = m_impl->buildings[k];
    if (p.z() < b.base || p.z() > b.roof) continue;
    if (LocateInFootprint(b.footprint, p.head<2>()) != Side::kOutside) return true;
  }
  return false;
}

Eigen::Vector2d Environment::BoundsLo() const {
  return m_impl ? m_impl->lo : Eigen::Vector2d::Zero();
}
Eigen::Vector2d Environment::BoundsHi() const {
  return m_impl ? m_impl->hi : Eigen::Vector2d::Zero();
}
double Environment::MaxRoof() const {
  return m_impl ? m_impl->maxRoof : 0.0;
}

long Environment::FindBuilding(const std::string& id) const {
  if (!m_impl) return -1;
  const auto it = m_impl->byId.find(id);
  return it == m_impl->byId.end() ? -1 : static_cast<long>(it->second);
}

}  // namespace skyroad
