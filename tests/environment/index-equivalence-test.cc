// The indexed tracer gives exactly the brute-force result (every building looped over) on 100 000
// random links, over the Dortmund residential buildings and over a generated city; and the
// tracer's d_obs agrees with dense sampling of IsInside() along links (an independent check of
// the prism geometry).
#include <unistd.h>

#include <random>

#include <gtest/gtest.h>

#include "core/building-generator.h"
#include "core/environment-index.h"
#include "core/environment.h"
#include "core/poly-loader.h"
#include "core/random-streams.h"
#include "tests/environment/osm-poly.h"

namespace skyroad {
namespace {

/// Random links of four kinds over the buildings' bounds: ground-to-air, ground-to-ground, random
/// 3D, and links between footprint vertices (the edge cases: through vertices, along walls).
std::vector<std::pair<Vec3, Vec3>> RandomLinks(const Environment& env, int count,
                                               std::uint64_t seed) {
  auto rng = MakeStream(seed, "index-equivalence");
  const Eigen::Vector2d lo = env.BoundsLo().array() - 20.0, hi = env.BoundsHi().array() + 20.0;
  auto ground = [&](double z) {
    return Vec3(UniformReal(rng, lo.x(), hi.x()), UniformReal(rng, lo.y(), hi.y()), z);
  };
  const auto& buildings = env.Buildings();
  auto vertex = [&](double z) {
    const auto& b = buildings[static_cast<std::size_t>(UniformReal(rng, 0, buildings.size()))];
    const auto& p = b.footprint[static_cast<std::size_t>(UniformReal(rng, 0, b.footprint.size()))];
    return Vec3(p.x(), p.y(), z);
  };
  std::vector<std::pair<Vec3, Vec3>> links;
  for (int k = 0; k < count; ++k) {
    switch (k % 4) {
      case 0:
        links.emplace_back(ground(1.5), ground(UniformReal(rng, 30, 150)));
        break;
      case 1:
        links.emplace_back(ground(1.5), ground(1.5));
        break;
      case 2:
        links.emplace_back(ground(UniformReal(rng, 0, 40)), ground(UniformReal(rng, 0, 40)));
        break;
      default:
        links.emplace_back(vertex(UniformReal(rng, 0, 20)), vertex(UniformReal(rng, 0, 20)));
        break;
    }
  }
  return links;
}

void ExpectIndexedEqualsBruteForce(const std::vector<Building>& buildings, std::uint64_t seed) {
  const Environment grid(buildings, IndexKind::kGrid);
  const Environment rtree(buildings, IndexKind::kRtree);
  const auto links = RandomLinks(grid, 100000, seed);
  long hits = 0, mismatches = 0;
  for (const auto& [a, b] : links) {
    const LinkTrace reference = grid.TraceBruteForce(a, b);
    hits += reference.walls > 0;
    for (const Environment* env : {&grid, &rtree}) {
      const LinkTrace t = env->Trace(a, b);
      if (t.walls != reference.walls || t.insideDistance != reference.insideDistance ||
          t.buildings != reference.buildings) {
        if (++mismatches <= 5) {
          ADD_FAILURE() << "link " << a.transpose() << " -> " << b.transpose()
                        << ": indexed N = " << t.walls << ", d_obs = " << t.insideDistance
                        << "; brute force N = " << reference.walls
                        << ", d_obs = " << reference.insideDistance;
        }
      }
    }
  }
  EXPECT_EQ(mismatches, 0);
  // The links must exercise the tracer: a good share of them hit something.
  EXPECT_GT(hits, 20000);
}

TEST(IndexEquivalence, DortmundResidentialOsm) {
  const std::string poly = skyroad::testing::ResidentialPoly();
  if (poly.empty())
    GTEST_SKIP() << "no " << skyroad::testing::ResidentialOsm() << " (../shared absent)";
  const PolyLoad load = LoadPolyFile(poly);
  ASSERT_EQ(load.buildings.size(), 254u);
  ExpectIndexedEqualsBruteForce(load.buildings, 11);
}

TEST(IndexEquivalence, ClippedDortmundOsmFixture) {
  const std::string poly = skyroad::testing::ClippedResidentialPoly();
  ASSERT_FALSE(poly.empty());
  const PolyLoad load = LoadPolyFile(poly);
  ASSERT_EQ(load.buildings.size(), 89u);
  ExpectIndexedEqualsBruteForce(load.buildings, 11);
}

TEST(IndexEquivalence, GeneratedCity) {
  CityParameters p;
  p.columns = 40;
  p.rows = 30;
  ExpectIndexedEqualsBruteForce(GenerateCity(p), 12);
}

// A trace with a budget (the culling's, and the LOS check's that stops at the first wall)
// decides as the full trace does, whatever order the index walks the buildings in: exceeded
// exactly when N beta + d_obs gamma of the whole link is above the budget, else the full answer.
TEST(IndexEquivalence, BudgetedTraceDecidesAsTheFullTrace) {
  CityParameters p;
  p.columns = 40;
  p.rows = 30;
  for (const IndexKind kind : {IndexKind::kGrid, IndexKind::kRtree}) {
    const Environment env(GenerateCity(p), kind);
    long exceeded = 0, within = 0;
    for (const auto& [a, b] : RandomLinks(env, 20000, 13)) {
      const LinkTrace full = env.TraceBruteForce(a, b);
      const double loss = full.walls * 9.0 + full.insideDistance * 0.4;
      for (const double budget : {0.5, 20.0, 60.0}) {
        const LinkTrace t = env.TraceWithin(a, b, 9.0, 0.4, budget);
        ASSERT_EQ(t.exceeded, loss > budget) << a.transpose() << " -> " << b.transpose();
        if (t.exceeded) {
          ASSERT_GT(t.walls * 9.0 + t.insideDistance * 0.4, budget);
          ASSERT_LE(t.walls, full.walls);
          ++exceeded;
        } else {
          ASSERT_EQ(t.walls, full.walls);
          ASSERT_EQ(t.insideDistance, full.insideDistance);
          ASSERT_EQ(t.buildings, full.buildings);
          ++within;
        }
      }
    }
    EXPECT_GT(exceeded, 5000);
    EXPECT_GT(within, 5000);
  }
}

TEST(IndexEquivalence, InsideDistanceMatchesDenseSampling) {
  CityParameters p;
  p.columns = 6;
  p.rows = 6;
  const Environment env(GenerateCity(p));
  const auto links = RandomLinks(env, 400, 13);
  constexpr int kSamples = 20000;
  for (std::size_t k = 0; k < links.size(); ++k) {
    // Links between footprint vertices often run along walls, where IsInside() (closed) and the
    // tracer (open: on a wall is outside) differ by definition; the hand-made cases cover them.
    if (k % 4 == 3) continue;
    const auto& [a, b] = links[k];
    int inside = 0;
    for (int s = 0; s < kSamples; ++s) inside += env.IsInside(a + (s + 0.5) / kSamples * (b - a));
    const double length = (b - a).norm();
    const LinkTrace t = env.Trace(a, b);
    // Each crossing displaces the sampled length by at most one sample spacing.
    EXPECT_NEAR(t.insideDistance, length * inside / kSamples, (t.walls + 1) * length / kSamples)
        << a.transpose() << " -> " << b.transpose();
    EXPECT_EQ(t.walls % 2 == 1, env.IsInside(a) != env.IsInside(b))
        << a.transpose() << " -> " << b.transpose();
  }
}

}  // namespace
}  // namespace skyroad
