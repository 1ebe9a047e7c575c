// libFuzzer target: .net.xml files of the native traffic model (sumo-bridge/native/road-network).
// A network either reads or throws skyroad::Error naming the file; a network that reads can be
// driven: lane positions along every lane and a few steps of an empty simulation.
#include <cstdint>

#include "core/error.h"
#include "sumo-bridge/native/demand.h"
#include "sumo-bridge/native/native-simulation.h"
#include "sumo-bridge/native/road-network.h"
#include "tests/fuzz/fuzz-util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = skyroad::fuzz::AsFile(data, size, ".net.xml");
  try {
    skyroad::native::RoadNetwork net = skyroad::native::ReadRoadNetwork(path);
    for (const skyroad::native::Lane& lane : net.lanes) {
      double heading = 0.0;
      lane.PointAt(0.0, &heading);
      lane.PointAt(lane.length * 0.5, &heading);
      lane.PointAt(lane.length, &heading);
    }
    for (const skyroad::native::TrafficLight& light : net.lights) {
      light.PhaseAt(0.0);
      light.PhaseAt(light.cycle * 1.5 + 0.1);
    }
    skyroad::native::NativeSimulation sim(std::move(net), skyroad::native::Demand{},
                                          skyroad::native::NativeParameters{}, 1.0, 1);
    for (int step = 0; step < 3; ++step) sim.Step(step);
  } catch (const skyroad::Error&) {
  }
  return 0;
}
