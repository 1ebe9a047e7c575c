// Hand-computed link traces through box and concave buildings, the edge cases of the contract,
// and bad-polygon reporting.
#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/building-generator.h"
#include "core/environment.h"
#include "core/error.h"

namespace skyroad {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::IsEmpty;

// One box building: x 0..10 (width 10 m), y 0..20, roof 15 m.
Environment OneBox() {
  return Environment({MakeBoxBuilding("box", 0, 0, 10, 20, 0, 15)});
}

// An L-shape: a 20 x 20 square without its upper right 10 x 10 quarter; (10, 10) is reflex.
Building LShape() {
  Building b;
  b.id = "L";
  b.footprint = {{0, 0}, {20, 0}, {20, 10}, {10, 10}, {10, 20}, {0, 20}};
  b.roof = 12;
  return b;
}

void ExpectTrace(const Environment& env, const Vec3& a, const Vec3& b, int walls, double inside) {
  for (const auto& t : {env.Trace(a, b), env.Trace(b, a), env.TraceBruteForce(a, b)}) {
    EXPECT_EQ(t.walls, walls) << "link " << a.transpose() << " -> " << b.transpose();
    EXPECT_NEAR(t.insideDistance, inside, 1e-9)
        << "link " << a.transpose() << " -> " << b.transpose();
  }
}

TEST(LinkTracer, ThroughOneBoxCrossesTwoWallsAndItsWidth) {
  const auto env = OneBox();
  ExpectTrace(env, {-5, 10, 1.5}, {15, 10, 1.5}, 2, 10.0);
  EXPECT_THAT(env.Trace({-5, 10, 1.5}, {15, 10, 1.5}).buildings, ElementsAre(0u));
}

TEST(LinkTracer, TraceWithinStopsOnceTheObstacleTermExceedsItsBudget) {
  // Three boxes 10 m wide, 10 m apart, on the x axis; a link at 5 m height through all of them:
  // N = 6 walls, d_obs = 30 m, term 6 * 9 + 30 * 0.4 = 66 dB with the paper's beta and gamma.
  const Environment env({MakeBoxBuilding("a", 0, -5, 10, 5, 0, 15),
                         MakeBoxBuilding("b", 20, -5, 30, 5, 0, 15),
                         MakeBoxBuilding("c", 40, -5, 50, 5, 0, 15)});
  const Vec3 from(-5, 0, 5), to(55, 0, 5);
  const LinkTrace full = env.Trace(from, to);
  ASSERT_EQ(full.walls, 6);
  ASSERT_NEAR(full.insideDistance, 30.0, 1e-9);
  EXPECT_FALSE(full.exceeded);
  // A budget above 66 dB: the full result.
  const LinkTrace within = env.TraceWithin(from, to, 9.0, 0.4, 66.5);
  EXPECT_FALSE(within.exceeded);
  EXPECT_EQ(within.walls, 6);
  EXPECT_NEAR(within.insideDistance, 30.0, 1e-9);
  EXPECT_EQ(within.buildings, full.buildings);
  // 30 dB: one building gives 22 dB, two 44 dB > 30: it stops after the second.
  const LinkTrace cut = env.TraceWithin(from, to, 9.0, 0.4, 30.0);
  EXPECT_TRUE(cut.exceeded);
  EXPECT_EQ(cut.walls, 4);
  EXPECT_NEAR(cut.insideDistance, 20.0, 1e-9);
  EXPECT_EQ(cut.buildings.size(), 2u);
  // The LOS question (beta 1, gamma 0, budget 0.5) ends at the first wall.
  const LinkTrace los = env.TraceWithin(from, to, 1.0, 0.0, 0.5);
  EXPECT_TRUE(los.exceeded);
  EXPECT_EQ(los.walls, 2);
  // A clear link is never exceeded, whatever the budget.
  EXPECT_FALSE(env.TraceWithin(Vec3(-5, 20, 5), Vec3(55, 20, 5), 9.0, 0.4, 0.0).exceeded);
}

TEST(LinkTracer, OverTheRoofCrossesNothing) {
  const auto env = OneBox();
  ExpectTrace(env, {-5, 10, 20}, {15, 10, 16}, 0, 0.0);
  EXPECT_THAT(env.Trace({-5, 10, 20}, {15, 10, 16}).buildings, IsEmpty());
  ExpectTrace(env, {-5, 10, 15}, {15, 10, 15}, 0, 0.0);  // along the roof plane
}

TEST(LinkTracer, OneEndpointInsideCrossesOneWall) {
  const auto env = OneBox();
  ExpectTrace(env, {5, 10, 1.5}, {15, 10, 1.5}, 1, 5.0);
  ExpectTrace(env, {2, 3, 1}, {8, 17, 14}, 0, std::sqrt(36.0 + 196.0 + 169.0));  // both inside
}

TEST(LinkTracer, SlantedLinkEntersThroughWallLeavesThroughRoof) {
  // z = 5 + (x + 5): enters the wall x = 0 at z = 10, leaves the roof z = 15 at x = 5.
  ExpectTrace(OneBox(), {-5, 10, 5}, {15, 10, 25}, 2, 5.0 * std::sqrt(2.0));
}

TEST(LinkTracer, VerticalLinks) {
  ExpectTrace(OneBox(), {5, 10, 5}, {5, 10, 30}, 1, 10.0);  // inside to above: through the roof
  Environment raised({MakeBoxBuilding("raised", 0, 0, 10, 20, 2, 15)});
  ExpectTrace(raised, {5, 10, 0}, {5, 10, 30}, 2, 13.0);  // floor and roof
  ExpectTrace(raised, {0, 10, 0}, {0, 10, 30}, 0, 0.0);   // inside a wall plane
}

TEST(LinkTracer, BelowAnElevatedBuildingCrossesNothing) {
  Environment raised({MakeBoxBuilding("bridge", 0, 0, 10, 20, 5, 15)});
  ExpectTrace(raised, {-5, 10, 2}, {15, 10, 2}, 0, 0.0);
}

TEST(LinkTracer, AlongAWallCrossesNothing) {
  const auto env = OneBox();
  ExpectTrace(env, {0, -5, 5}, {0, 25, 5}, 0, 0.0);
  ExpectTrace(env, {10, 5, 5}, {10, 15, 5}, 0, 0.0);  // on the wall, shorter than it
}

TEST(LinkTracer, TouchingACornerCrossesNothing) {
  ExpectTrace(OneBox(), {5, -5, 5}, {15, 5, 5}, 0, 0.0);  // through (10, 0) only
}

TEST(LinkTracer, ThroughTwoOppositeVertices) {
  ExpectTrace(OneBox(), {-5, -10, 5}, {15, 30, 5}, 2, std::sqrt(500.0));
}

TEST(LinkTracer, EndpointOnAWall) {
  const auto env = OneBox();
  ExpectTrace(env, {0, 10, 5}, {5, 10, 5}, 1, 5.0);    // from the wall inwards: crosses it
  ExpectTrace(env, {0, 10, 5}, {-5, 10, 5}, 0, 0.0);   // from the wall outwards
  ExpectTrace(env, {0, 10, 5}, {10, 10, 5}, 2, 10.0);  // wall to wall
}

TEST(LinkTracer, ConcaveFootprint) {
  Environment env({LShape()});
  ExpectTrace(env, {-5, 15, 2}, {25, 15, 2}, 2, 10.0);  // upper arm only
  ExpectTrace(env, {-5, 5, 2}, {25, 5, 2}, 2, 20.0);    // lower arm, whole width
  ExpectTrace(env, {-5, 10, 2}, {25, 10, 2}, 2,
              10.0);  // along the inner edge beyond the reflex vertex
  // Through (0, 20), the reflex vertex (10, 10) and (20, 0): inside all along.
  ExpectTrace(env, {-5, 25, 2}, {25, -5, 2}, 2, 20.0 * std::sqrt(2.0));
  // In the notch: outside.
  ExpectTrace(env, {15, 15, 2}, {25, 25, 2}, 0, 0.0);
  // A U-shape crossed through both arms.
  Building u;
  u.id = "U";
  u.footprint = {{0, 0}, {30, 0}, {30, 20}, {20, 20}, {20, 10}, {10, 10}, {10, 20}, {0, 20}};
  u.roof = 10;
  ExpectTrace(Environment({u}), {-5, 15, 1}, {35, 15, 1}, 4, 20.0);
}

TEST(LinkTracer, SeveralBuildingsAreListedAscending) {
  Environment env({MakeBoxBuilding("a", 0, 0, 10, 10, 0, 10),
                   MakeBoxBuilding("b", 20, 0, 25, 10, 0, 10),
                   MakeBoxBuilding("c", 0, 50, 10, 60, 0, 10)});
  const auto t = env.Trace({30, 5, 1}, {-5, 5, 1});
  EXPECT_EQ(t.walls, 4);
  EXPECT_NEAR(t.insideDistance, 15.0, 1e-12);
  EXPECT_THAT(t.buildings, ElementsAre(0u, 1u));
}

TEST(Environment, IsInsideAndBuildingsInBox) {
  Environment env({LShape(), MakeBoxBuilding("far", 100, 100, 110, 110, 0, 5)});
  EXPECT_TRUE(env.IsInside({5, 15, 3}));
  EXPECT_FALSE(env.IsInside({15, 15, 3}));  // notch
  EXPECT_FALSE(env.IsInside({5, 15, 13}));  // above the roof
  EXPECT_TRUE(env.IsInside({0, 5, 0}));     // on the wall and floor (closed)
  EXPECT_THAT(env.BuildingsInBox({-1, -1}, {1, 1}), ElementsAre(0u));
  EXPECT_THAT(env.BuildingsInBox({21, 21}, {99, 99}), IsEmpty());
  EXPECT_THAT(env.BuildingsInBox({0, 0}, {200, 200}), ElementsAre(0u, 1u));
  EXPECT_EQ(env.FindBuilding("far"), 1);
  EXPECT_EQ(env.FindBuilding("none"), -1);
  EXPECT_DOUBLE_EQ(env.MaxRoof(), 12.0);
}

TEST(Environment, EmptyHasNothing) {
  Environment env;
  EXPECT_EQ(env.Trace({0, 0, 0}, {10, 0, 0}).walls, 0);
  EXPECT_FALSE(env.IsInside({0, 0, 0}));
  EXPECT_THAT(env.BuildingsInBox({0, 0}, {1, 1}), IsEmpty());
}

std::string ErrorOf(std::vector<Building> buildings) {
  try {
    Environment env(std::move(buildings));
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Environment, BadPolygonsAreReportedWithTheirId) {
  Building two;
  two.id = "two-points";
  two.footprint = {{0, 0}, {1, 0}, {0, 0}};
  two.roof = 3;
  EXPECT_THAT(ErrorOf({two}), HasSubstr("two-points"));
  EXPECT_THAT(ErrorOf({two}), HasSubstr("fewer than 3"));
  Building bowtie;
  bowtie.id = "bowtie";
  bowtie.footprint = {{0, 0}, {10, 10}, {10, 0}, {0, 10}};
  bowtie.roof = 3;
  EXPECT_THAT(ErrorOf({bowtie}), HasSubstr("bowtie"));
  EXPECT_THAT(ErrorOf({bowtie}), HasSubstr("self-intersecting"));
  Building nan = MakeBoxBuilding("nan", 0, 0, 1, 1, 0, 3);
  nan.footprint[2].x() = std::nan("");
  EXPECT_THAT(ErrorOf({MakeBoxBuilding("ok", 5, 5, 6, 6, 0, 3), nan}), HasSubstr("'nan'"));
  EXPECT_THAT(ErrorOf({MakeBoxBuilding("flat", 0, 0, 1, 1, 3, 3)}), HasSubstr("flat"));
  // A closed ring (last vertex = first) is accepted.
  Building closed = MakeBoxBuilding("closed", 0, 0, 1, 1, 0, 3);
  closed.footprint.push_back(closed.footprint.front());
  EXPECT_EQ(ErrorOf({closed}), "");
}

}  // namespace
}  // namespace skyroad
