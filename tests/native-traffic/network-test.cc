// Ten simulated minutes on the embedded grid (400 cars, traffic lights and priority corners) and on
// a clipped OpenStreetMap import (traffic lights, priority and right-before-left junctions, dead
// ends): no two cars ever overlap on a lane, traffic keeps moving, and deadlock recoveries stay
// rare.
#include <gtest/gtest.h>

#include <filesystem>

#include "sumo-bridge/car-demand.h"
#include "tests/native-traffic/native-run.h"

namespace skyroad::test {
namespace {

struct Totals {
  std::size_t overlaps = 0;
  std::size_t steps = 0;
  double speedSum = 0.0;
  std::size_t carSteps = 0;
  std::size_t maxActive = 0;
};

Totals Drive(NativeRun& run, double end) {
  Totals totals;
  run.RunUntil(end, [&](double) {
    const std::size_t overlaps = run.Sim().Overlaps();
    EXPECT_EQ(overlaps, 0u) << run.Sim().DescribeOverlaps();
    totals.overlaps += overlaps;
    ++totals.steps;
    for (const auto& car : run.Sim().Cars()) totals.speedSum += car->speed;
    totals.carSteps += run.Sim().Cars().size();
    totals.maxActive = std::max(totals.maxActive, run.Sim().Cars().size());
  });
  return totals;
}

TEST(NativeNetworks, GridWith400CarsForTenMinutes) {
  const std::string dir = (std::filesystem::temp_directory_path() / "skyroad-native-grid").string();
  std::filesystem::create_directories(dir);
  const std::string pool = SKYROAD_SOURCE_DIR "/sumo-config/default/loops.rou.xml";
  WriteCarDemand(dir + "/cars.rou.xml", ReadRoutePool(pool), CarDemand{400, 0.2, 14.0, false}, 5);
  NativeRun run(SKYROAD_SOURCE_DIR "/sumo-config/default/grid.sumocfg", 5,
                {"--route-files", pool + "," + dir + "/cars.rou.xml"});
  const Totals t = Drive(run, 600.0);
  EXPECT_EQ(t.overlaps, 0u);
  EXPECT_EQ(t.steps, 6000u);
  EXPECT_EQ(run.Sim().DepartedTotal(), 400u);
  EXPECT_EQ(t.maxActive, 400u);
  // Looping routes on 150 m blocks with 42 s greens: a mean speed of a few m/s (limit 13.89 m/s,
  // cars capped at 14 m/s), neither standing nor free-flowing. sumo 1.15 on the same files with
  // carFollowModel="IDM" added to the vType (--seed 5 --end 600 --time-to-teleport 300, summary
  // output): mean speed 5.31 m/s, no teleport; the native model must be within 15 % of that speed.
  const double mean = t.speedSum / static_cast<double>(t.carSteps);
  EXPECT_GT(mean, 5.31 * 0.85);
  EXPECT_LT(mean, 5.31 * 1.15);
  // Each recovery is reported on stderr. Before standing cars that need each other's lane swapped,
  // two of them at a lane's end locked a corner and there were 22 recoveries in the 10 minutes.
  EXPECT_LE(run.Sim().Teleports(), 3u) << "deadlock recoveries";
  std::printf("grid: mean speed %.2f m/s, %zu deadlock recoveries, %zu swaps\n", mean,
              run.Sim().Teleports(), run.Sim().Swaps());
}

TEST(NativeNetworks, OsmImportForTenMinutes) {
  NativeRun run(SKYROAD_NATIVE_DATA "osm-dortmund-clip.sumocfg", 3);
  const Totals t = Drive(run, 600.0);
  EXPECT_EQ(t.overlaps, 0u);
  // sumo 1.15 on the same files (default Krauss cars, --end 600): 152 of 154 inserted, 94 still
  // running at 600 s, 13 teleports, mean trip speed 6.2 m/s. This clip jams; the native model
  // must stay in that range, not free-flow.
  EXPECT_GE(run.Sim().DepartedTotal(), 145u);
  EXPECT_LT(run.Sim().Cars().size(), 110u) << "cars still on the road at 600 s";
  const double mean = t.speedSum / static_cast<double>(t.carSteps);
  EXPECT_GT(mean, 1.5);
  EXPECT_LT(run.Sim().Teleports(), 25u) << "deadlock recoveries";
  std::printf("osm: mean speed %.2f m/s, %zu deadlock recoveries, %zu inserted, %zu cars left\n",
              mean, run.Sim().Teleports(), run.Sim().DepartedTotal(), run.Sim().Cars().size());
}

}  // namespace
}  // namespace skyroad::test
