#pragma once
// Helpers for the native-traffic tests: run a .sumocfg with the native provider step by step, and
// read a SUMO fcd-output file.

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>

#include "core/world.h"
#include "sumo-bridge/native/native-simulation.h"
#include "sumo-bridge/native/native-traffic.h"

namespace skyroad::test {

#define SKYROAD_NATIVE_DATA SKYROAD_SOURCE_DIR "/tests/data/native/"

/// A native provider on a World, started on `config`.
struct NativeRun {
  explicit NativeRun(const std::string& config, std::uint64_t seed = 1,
                     std::vector<std::string> extra = {}, native::NativeParameters parameters = {});
  /// Steps from the current time until `end` [s] (exclusive), calling `each(t)` after each step.
  void RunUntil(double end, const std::function<void(double)>& each = {});
  const native::NativeSimulation& Sim() const { return *NativeSimulationOf(*traffic); }

  World world;
  std::unique_ptr<TrafficProvider> traffic;
  double time = 0.0;
};

/// One vehicle state of an fcd-output: (x, y, speed, lane).
struct FcdState {
  double x = 0.0, y = 0.0, speed = 0.0;
  std::string lane;
};
/// (time [ms], id) -> state.
using Fcd = std::map<std::pair<long, std::string>, FcdState>;
Fcd ReadFcd(const std::string& path);

/// Runs the sumo binary on `config` with fcd-output (precision 6) and the extra arguments; returns
/// the fcd file's path. Fails the test if sumo fails.
std::string RunSumoFcd(const std::string& config, const std::string& name,
                       const std::string& extra = "");

}  // namespace skyroad::test
