// libFuzzer target: SUMO route files as the native traffic model reads them
// (sumo-bridge/native/demand) against a fixed network (tests/data/native/roads.net.xml). A route
// file either reads or throws skyroad::Error naming the file; the demand that reads is driven for
// a few simulated seconds (insertion, car following, arrival).
#include <cstdint>

#include "core/error.h"
#include "sumo-bridge/native/demand.h"
#include "sumo-bridge/native/native-simulation.h"
#include "sumo-bridge/native/road-network.h"
#include "tests/fuzz/fuzz-util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const skyroad::native::RoadNetwork net =
      skyroad::native::ReadRoadNetwork(SKYROAD_SOURCE_DIR "/tests/data/native/roads.net.xml");
  const std::string path = skyroad::fuzz::AsFile(data, size, ".rou.xml");
  try {
    skyroad::native::Demand demand = skyroad::native::ReadDemand({path}, net, 1, 20.0);
    // Bound the work of one input: a flow may legally ask for millions of cars.
    if (demand.departures.size() > 200) return 0;
    skyroad::native::NativeSimulation sim(net, std::move(demand),
                                          skyroad::native::NativeParameters{}, 0.5, 1);
    for (int step = 0; step < 20; ++step) sim.Step(0.5 * step);
  } catch (const skyroad::Error&) {
  }
  return 0;
}
