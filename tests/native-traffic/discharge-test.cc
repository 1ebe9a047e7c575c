// Queue discharge at a traffic light against SUMO's own: the signalised crossing of
// tests/data/native/cross.net.xml with the demand of signal.rou.xml or left.rou.xml run by the
// sumo binary with carFollowModel="IDM" (fcd-output with the lane) and by the native model. For
// each green of a link, the cars whose front crosses the stop line (first seen on the link's
// internal lane) during the green and the yellow after it must be within 15 % of SUMO's count for
// that same green (each green, not the mean: a model that loses cars in some greens and gains them
// in others would pass on the mean).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include <pugixml.hpp>

#include "tests/native-traffic/native-run.h"

namespace skyroad::test {
namespace {

constexpr double kEnd = 600.0;  // [s]

// The windows [start, end) during which a traffic-light link is not red (green then yellow), from
// the net's tlLogic (one program, offset 0), every one that opens before kEnd (the last may be cut
// short by the end).
std::vector<std::pair<double, double>> OpenWindows(const std::string& net, int index) {
  pugi::xml_document doc;
  EXPECT_TRUE(doc.load_file(net.c_str()));
  std::vector<std::pair<double, char>> phases;
  double cycle = 0.0;
  for (const pugi::xml_node& phase : doc.document_element().child("tlLogic").children("phase")) {
    phases.emplace_back(phase.attribute("duration").as_double(),
                        phase.attribute("state").as_string()[index]);
    cycle += phases.back().first;
  }
  // Open intervals within one cycle (the program starts with the first phase at t = 0).
  std::vector<std::pair<double, double>> open;
  double t = 0.0;
  for (const auto& [duration, state] : phases) {
    const bool isOpen = std::tolower(state) != 'r';
    if (isOpen && !open.empty() && std::abs(open.back().second - t) < 1e-9) {
      open.back().second += duration;
    } else if (isOpen) {
      open.emplace_back(t, t + duration);
    }
    t += duration;
  }
  std::vector<std::pair<double, double>> windows;
  for (double c = 0.0; c < kEnd; c += cycle) {
    for (const auto& [a, b] : open) {
      if (c + a < kEnd) windows.emplace_back(c + a, c + b);
    }
  }
  return windows;
}

// Cars per window from the times at which cars were first seen on the internal lane.
std::vector<int> PerWindow(const std::vector<std::pair<double, double>>& windows,
                           const std::vector<double>& crossings) {
  std::vector<int> counts(windows.size(), 0);
  for (double t : crossings) {
    for (std::size_t w = 0; w < windows.size(); ++w) {
      if (t >= windows[w].first - 1e-9 && t < windows[w].second - 1e-9) ++counts[w];
    }
  }
  return counts;
}

// Counts, for each internal lane of `links` (its first internal lane -> tl link index), the cars
// crossing the stop line in every green + yellow of that link, by SUMO and by the native model,
// and expects them within `tolerance` (relative) of each other, green by green.
void ExpectDischargeLikeSumo(const std::string& name, const std::map<std::string, int>& links,
                             double tolerance) {
  const std::string config = SKYROAD_NATIVE_DATA + name + ".sumocfg";
  const std::string net = SKYROAD_NATIVE_DATA "cross.net.xml";
  std::map<std::string, std::vector<double>> sumoCrossings, nativeCrossings;
  {
    const Fcd sumo =
        ReadFcd(RunSumoFcd(config, "discharge-" + name, "--end 600 --fcd-output.attributes lane"));
    std::set<std::pair<std::string, std::string>> seen;
    for (const auto& [key, state] : sumo) {  // ordered by time
      if (links.count(state.lane) && seen.insert({key.second, state.lane}).second) {
        sumoCrossings[state.lane].push_back(static_cast<double>(key.first) / 1000.0);
      }
    }
  }
  {
    NativeRun run(config);
    std::set<std::pair<std::string, std::string>> seen;
    run.RunUntil(kEnd, [&](double t) {
      for (const auto& car : run.Sim().Cars()) {
        const std::string& lane = run.Sim().Net().lanes[static_cast<std::size_t>(car->lane)].id;
        if (links.count(lane) && seen.insert({car->id, lane}).second) {
          nativeCrossings[lane].push_back(t);
        }
      }
    });
  }

  for (const auto& [lane, index] : links) {
    const auto windows = OpenWindows(net, index);
    // 600 s of a 90 s cycle with 45 s open per link: 7 windows.
    ASSERT_EQ(windows.size(), 7u) << lane;
    const std::vector<int> sumo = PerWindow(windows, sumoCrossings[lane]);
    const std::vector<int> native = PerWindow(windows, nativeCrossings[lane]);
    // Every crossing falls in an open window (no entry on red, in either model).
    int sumoTotal = 0, nativeTotal = 0, sumoCompared = 0, nativeCompared = 0;
    for (std::size_t w = 0; w < windows.size(); ++w) {
      sumoTotal += sumo[w];
      nativeTotal += native[w];
    }
    EXPECT_EQ(sumoTotal, static_cast<int>(sumoCrossings[lane].size())) << lane << " SUMO on red";
    EXPECT_EQ(nativeTotal, static_cast<int>(nativeCrossings[lane].size())) << lane << " on red";
    for (std::size_t w = 0; w < windows.size(); ++w) {
      if (windows[w].second > kEnd) continue;  // cut short by the end: not compared
      std::printf("%s %s green %.0f-%.0f s: sumo %d, native %d\n", name.c_str(), lane.c_str(),
                  windows[w].first, windows[w].second, sumo[w], native[w]);
      sumoCompared += sumo[w];
      nativeCompared += native[w];
      EXPECT_GE(sumo[w], 3) << lane << " window " << w << ": SUMO discharged too few";
      EXPECT_LE(std::abs(native[w] - sumo[w]), tolerance * sumo[w])
          << name << " " << lane << " green at " << windows[w].first << " s: native " << native[w]
          << ", sumo " << sumo[w];
    }
    std::printf("%s %s: %d cars by sumo, %d native over the full greens\n", name.c_str(),
                lane.c_str(), sumoCompared, nativeCompared);
  }
}

// Two saturated straight approaches (one car every 1.5 s against a capacity of about one every
// 2 s): a 42 s green plus its 3 s yellow discharges about 21 cars. The first green of the north
// approach opens at t = 0, before the first cars (21 s away at 13.89 m/s) arrive.
TEST(NativeDischarge, SaturatedStraightApproachesLikeSumo) {
  // West straight (WC -> CE, tl index 10) and north straight (NC -> CS, index 1).
  ExpectDischargeLikeSumo("signal", {{":C_10_0", 10}, {":C_1_0", 1}}, 0.15);
}

// Permissive left turns from the west (green minor 'g') against the straight flow from the east
// (one car every 12 s), with straight cars behind them on the same lane (both one every 5 s, more
// than the lane discharges): the left turner at the head of the queue drives to its waiting point
// inside the junction, takes a gap, and the last one clears the junction after the yellow. Waiting
// at the stop line instead discharged 5 left turners per green against SUMO's 6.
TEST(NativeDischarge, PermissiveLeftTurnsLikeSumo) {
  // West left (WC -> CN, first internal lane :C_11_0, index 11), west straight (index 10) and
  // east straight (EC -> CW, index 4).
  ExpectDischargeLikeSumo("left", {{":C_11_0", 11}, {":C_10_0", 10}, {":C_4_0", 4}}, 0.15);
}

}  // namespace
}  // namespace skyroad::test
