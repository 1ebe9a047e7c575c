#pragma once
/// @file
/// The map's buildings as polygon prisms and the 3D link tracer of the deterministic
/// obstacle-shadowing engine (the paper's Sec. "Environment Modeling"): first the 2D candidates
/// from a spatial index, then the elevation profile per building, giving the number of walls N and
/// the distance inside buildings d_obs of a link. No ns-3 here: UAV building avoidance and the ns-3
/// loss model (netsim/obstacle-shadowing-loss-model.h) both use this. Obstacle loss on top of a
/// path-loss model: L = L_PL(d) + N beta + d_obs gamma (Sommer et al., WONS 2011).

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/vec3.h"

namespace skyroad {

/// One building: a footprint polygon (x-y, world frame [m], counter-clockwise or clockwise,
/// possibly concave, not closed: the last vertex differs from the first) extruded from `base` to
/// `roof` [m].
struct Building {
  std::string id;
  std::vector<Eigen::Vector2d> footprint;
  double base = 0.0;  ///< [m]
  double roof = 0.0;  ///< [m]
};

/// What a straight 3D link crosses.
struct LinkTrace {
  int walls = 0;                ///< N: wall and roof crossings
  double insideDistance = 0.0;  ///< d_obs [m]: 3D length of the link inside buildings
  std::vector<std::size_t>
      buildings;  ///< indices (into Environment::Buildings()) of buildings hit, ascending
  /// Set by Environment::TraceWithin() when it stopped early: the counts are then partial (a
  /// lower bound, already above the budget).
  bool exceeded = false;
};

enum class IndexKind;

/// Immutable after construction, cheap to copy (shared state), safe to query from many threads.
///
/// Semantics, exact on the edge cases: the inside of a building is open, so a point on a wall,
/// roof or floor is outside. A link along a wall, through a vertex from outside or touching a
/// corner crosses nothing; a link from a point on a wall into the building crosses that wall; an
/// endpoint strictly inside does not count as a crossing (one endpoint inside a box: N = 1).
/// Each entry into and exit from a prism, through a wall, the roof or the floor, is one crossing.
/// Overlapping buildings count separately. Points within 1e-6 m of a wall count as on it.
class Environment {
 public:
  Environment();
  /// Validates every building (throws Error naming its id: fewer than 3 vertices, non-finite
  /// values, self-intersection, roof not above base) and builds the default index (grid; see
  /// docs/benchmarks/environment.md for the measurement behind the choice). A closing vertex equal
  /// to the first is dropped.
  explicit Environment(std::vector<Building> buildings);
  Environment(std::vector<Building> buildings, IndexKind index);

  const std::vector<Building>& Buildings() const;
  /// Traces the segment a-b through every building (indexed 2D candidates, then the elevation
  /// profile per building).
  LinkTrace Trace(const Vec3& a, const Vec3& b) const;
  /// Trace() that stops as soon as the obstacle term N betaDb + d_obs gammaDbPerM [dB] exceeds
  /// `budgetDb` (then `exceeded` is set and the counts are partial, a lower bound: the term only
  /// grows with each building). Otherwise the result equals Trace()'s. A link is culled, or NLOS,
  /// at its first building(s) instead of after all of them (betaDb = 1, gammaDbPerM = 0,
  /// budgetDb = 0.5: stop at the first wall).
  LinkTrace TraceWithin(const Vec3& a, const Vec3& b, double betaDb, double gammaDbPerM,
                        double budgetDb) const;
  /// Same result as Trace() by looping over every building with a bounding-box test (the usual
  /// implementation in peer simulators): the reference for tests and benchmarks.
  LinkTrace TraceBruteForce(const Vec3& a, const Vec3& b) const;
  /// Indices of buildings whose footprint's bounding box meets the axis-aligned box [lo, hi] (x-y).
  std::vector<std::size_t> BuildingsInBox(const Eigen::Vector2d& lo,
                                          const Eigen::Vector2d& hi) const;
  /// True if p lies inside a building (footprint and base <= z <= roof).
  bool IsInside(const Vec3& p) const;

  /// Bounding box of all footprints [m] (zero box when there are no buildings).
  Eigen::Vector2d BoundsLo() const;
  Eigen::Vector2d BoundsHi() const;
  /// Highest roof [m] (0 without buildings).
  double MaxRoof() const;
  /// Index of the building with `id`, or -1.
  long FindBuilding(const std::string& id) const;

 private:
  struct Impl;
  std::shared_ptr<const Impl> m_impl;
};

}  // namespace skyroad
