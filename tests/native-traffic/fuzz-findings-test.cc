// Inputs found while writing the fuzz targets of the native model's readers
// (tests/fuzz/native-net-fuzz.cc, native-routes-fuzz.cc), by reading the code they drive (the
// targets' own runs have found nothing yet): each was undefined behaviour
// (a double out of int's range cast to int), an unbounded allocation or loop, or a NaN accepted
// as a time, speed or position. Each now gives one Error naming the file, the line and the element.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "core/error.h"
#include "sumo-bridge/native/demand.h"
#include "sumo-bridge/native/road-network.h"

namespace skyroad::test {
namespace {

namespace fs = std::filesystem;

const std::string kNet = std::string(SKYROAD_SOURCE_DIR) + "/tests/data/native/roads.net.xml";

std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::string Write(const std::string& name, const std::string& text) {
  const fs::path path = fs::temp_directory_path() / ("skyroad-native-fuzz-" + name);
  std::ofstream(path) << text;
  return path.string();
}

// The error of reading the fixture net with `from` replaced by `to`.
std::string NetError(const std::string& from, const std::string& to) {
  std::string text = Slurp(kNet);
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  const std::string path = Write("net.net.xml", text);
  try {
    native::ReadRoadNetwork(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// The error of reading a route file of these elements against the fixture net.
std::string RoutesError(const std::string& elements) {
  static const native::RoadNetwork net = native::ReadRoadNetwork(kNet);
  const std::string path = Write("routes.rou.xml", "<routes>\n" + elements + "\n</routes>\n");
  try {
    native::ReadDemand({path}, net, 1, 86400.0);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

void ExpectNamed(const std::string& message, const std::string& file, const std::string& element,
                 const std::string& reason) {
  EXPECT_TRUE(std::regex_search(message, std::regex(file + ":[0-9]+: <" + element + ">")))
      << message;
  EXPECT_NE(message.find(reason), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

TEST(NativeFuzzFindings, IndicesMustBeIntegersInRange) {
  // 1e300 cast to int was undefined (UBSan: "outside the range of representable values").
  ExpectNamed(NetError("id=\"fast_0\" index=\"0\"", "id=\"fast_0\" index=\"1e300\""), "net.net.xml",
              "lane", "index=\"1e300\" is not an integer in [0, 4096]");
  ExpectNamed(NetError("id=\"fast_0\" index=\"0\"", "id=\"fast_0\" index=\"0.5\""), "net.net.xml",
              "lane", "is not an integer");
  ExpectNamed(NetError("<request index=\"0\"", "<request index=\"nan\""), "net.net.xml", "request",
              "index=\"nan\" is not an integer in [0, 4096]");
  ExpectNamed(NetError("<request index=\"0\"", "<request index=\"-1\""), "net.net.xml", "request",
              "index=\"-1\" is not an integer");
}

TEST(NativeFuzzFindings, LaneNumbersMustBeFinite) {
  ExpectNamed(NetError("speed=\"20.00\" length=\"1000.00\"", "speed=\"inf\" length=\"1000.00\""),
              "net.net.xml", "lane", "speed and length must be > 0 and finite");
  ExpectNamed(
      NetError("shape=\"0.00,198.40 1000.00,198.40\"", "shape=\"nan,198.40 1000.00,198.40\""),
      "net.net.xml", "lane", "shape coordinate nan outside");
  ExpectNamed(NetError("shape=\"0.00,198.40 1000.00,198.40\"", "shape=\"0,1e300 1000.00,198.40\""),
              "net.net.xml", "lane", "outside +-1000000000");
}

TEST(NativeFuzzFindings, RepeatIsBounded) {
  // repeat="1e12" was cast to int (undefined); a large valid one allocated without bound.
  ExpectNamed(RoutesError("<route id=\"r\" edges=\"long\" repeat=\"1e12\"/>"), "routes.rou.xml",
              "route", "repeat=\"1e12\" is not an integer in [0, 100000]");
}

TEST(NativeFuzzFindings, FlowsAreBounded) {
  // Period 1e-6 s over SUMO's default end (24 h): 8.64e10 vehicles, which filled the memory.
  ExpectNamed(RoutesError("<flow id=\"f\" period=\"1e-6\"><route edges=\"long\"/></flow>"),
              "routes.rou.xml", "flow", "more than 1000000 vehicles");
  // vehsPerHour 0: an infinite period; the first departure was at 0 * inf = NaN s.
  ExpectNamed(RoutesError("<flow id=\"f\" vehsPerHour=\"0\"><route edges=\"long\"/></flow>"),
              "routes.rou.xml", "flow", "period must be > 0 and finite");
  // A begin of -1e300 s: t += 1 s never changed t, so the probability loop never ended.
  ExpectNamed(
      RoutesError(
          "<flow id=\"f\" begin=\"-1e300\" probability=\"1e-300\"><route edges=\"long\"/></flow>"),
      "routes.rou.xml", "flow", "begin and end must be times in [0, ");
  ExpectNamed(
      RoutesError("<flow id=\"f\" number=\"1e10\" end=\"10\"><route edges=\"long\"/></flow>"),
      "routes.rou.xml", "flow", "number=\"1e10\" is not an integer in [0, 1000000]");
}

TEST(NativeFuzzFindings, DepartValuesMustBeNumbersInRange) {
  // NaN departure times broke the ordering of the departures; NaN speeds and positions were
  // accepted (every comparison with NaN is false).
  ExpectNamed(RoutesError("<vehicle id=\"v\" depart=\"nan\"><route edges=\"long\"/></vehicle>"),
              "routes.rou.xml", "vehicle", "depart must be a time in [0, ");
  ExpectNamed(RoutesError("<vehicle id=\"v\" depart=\"0\" departSpeed=\"nan\">"
                          "<route edges=\"long\"/></vehicle>"),
              "routes.rou.xml", "vehicle", "departSpeed must be >= 0 and finite");
  ExpectNamed(RoutesError("<vehicle id=\"v\" depart=\"0\" departPos=\"nan\">"
                          "<route edges=\"long\"/></vehicle>"),
              "routes.rou.xml", "vehicle", "departPos outside the first edge");
  ExpectNamed(RoutesError("<vehicle id=\"v\" depart=\"0\" departLane=\"1e10\">"
                          "<route edges=\"long\"/></vehicle>"),
              "routes.rou.xml", "vehicle", "departLane=\"1e10\" is not an integer in [0, 4096]");
}

TEST(NativeFuzzFindings, ValidValuesStillRead) {
  // The bounds leave SUMO's ordinary files alone: a flow of 10 cars, a repeated route, a lane.
  static const native::RoadNetwork net = native::ReadRoadNetwork(kNet);
  const std::string path =
      Write("ok.rou.xml",
            "<routes>\n<route id=\"r\" edges=\"long\" repeat=\"0\"/>\n"
            "<flow id=\"f\" route=\"r\" begin=\"0\" end=\"100\" number=\"10\" departLane=\"0\"/>\n"
            "<vehicle id=\"v\" route=\"r\" depart=\"5\" departSpeed=\"10\" departPos=\"20\"/>\n"
            "</routes>\n");
  const native::Demand demand = native::ReadDemand({path}, net, 1, 86400.0);
  ASSERT_EQ(demand.departures.size(), 11u);  // 10 flow members + 1 vehicle
  // Number with end: period (100 - 0) / 10 = 10 s; members at 0, 10, ..., 90 s.
  EXPECT_DOUBLE_EQ(demand.departures.back().time, 90.0);
}

}  // namespace
}  // namespace skyroad::test
