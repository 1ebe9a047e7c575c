#include "tests/native-traffic/native-run.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include <pugixml.hpp>

namespace skyroad::test {

NativeRun::NativeRun(const std::string& config, std::uint64_t seed, std::vector<std::string> extra,
                     native::NativeParameters parameters) {
  TrafficOptions options;
  options.sumoConfig = config;
  options.seed = seed;
  options.extraArguments = std::move(extra);
  traffic = MakeNativeTraffic(world, options, parameters);
  traffic->Start();
}

void NativeRun::RunUntil(double end, const std::function<void(double)>& each) {
  const double dt = traffic->StepLength();
  for (; time < end - 1e-9; time = std::round((time + dt) * 1e6) / 1e6) {
    traffic->AdvanceTo(time);
    if (each) each(time);
  }
}

Fcd ReadFcd(const std::string& path) {
  Fcd fcd;
  pugi::xml_document doc;
  EXPECT_TRUE(doc.load_file(path.c_str())) << path;
  for (const pugi::xml_node& step : doc.document_element().children("timestep")) {
    const long t = std::lround(step.attribute("time").as_double() * 1000);
    for (const pugi::xml_node& v : step.children("vehicle")) {
      fcd[{t, v.attribute("id").as_string()}] =
          FcdState{v.attribute("x").as_double(), v.attribute("y").as_double(),
                   v.attribute("speed").as_double(), v.attribute("lane").as_string()};
    }
  }
  return fcd;
}

std::string RunSumoFcd(const std::string& config, const std::string& name,
                       const std::string& extra) {
  const std::string fcd =
      (std::filesystem::temp_directory_path() / ("skyroad-native-" + name + "-fcd.xml")).string();
  const std::string command = "sumo -c '" + config + "' --fcd-output '" + fcd +
                              "' --precision 6 --no-step-log true " + extra + " >/dev/null 2>&1";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  return fcd;
}

}  // namespace skyroad::test
