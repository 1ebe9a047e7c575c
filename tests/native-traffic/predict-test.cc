// Route-based prediction of native cars (Vehicle::Predict, the same Car as the SUMO providers
// publish): a car at constant speed v covers v h along its route in h seconds, so the position
// predicted at t for horizon h must be the position the car reaches at t + h, also when the
// stretch crosses a junction (a straight one with a speed-limit drop the car does not feel, a
// right turn through its internal lane and a straight crossing at a traffic light on green).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "tests/native-traffic/native-run.h"

namespace skyroad::test {
namespace {

struct PredictionCheck {
  double worst = 0.0;              // [m] largest |predicted - reached|
  std::size_t compared = 0;        // predictions whose time was reached
  std::size_t acrossJunction = 0;  // of those, made on one normal edge for a point on the next
  double speedMin = 1e9, speedMax = 0.0;
};

// Predicts every `every` steps for the horizons [s] and compares with the position reached.
std::map<std::string, PredictionCheck> CheckPredictions(const std::string& config, double end,
                                                        const std::vector<double>& horizons) {
  NativeRun run(SKYROAD_NATIVE_DATA + config);
  std::map<std::string, PredictionCheck> checks;
  // (time [ms], car) -> (predicted position, edge at prediction time)
  std::map<std::pair<long, std::string>, std::vector<std::pair<Vec3, std::string>>> pending;
  run.RunUntil(end, [&](double t) {
    const long now = std::lround(t * 1000);
    for (Vehicle* vehicle : run.world.Vehicles()) {
      const std::string& id = vehicle->Id();
      PredictionCheck& check = checks[id];
      const double speed = vehicle->Speed();
      check.speedMin = std::min(check.speedMin, speed);
      check.speedMax = std::max(check.speedMax, speed);
      const native::NativeCar* car = run.Sim().Find(id);
      const std::string& edge =
          run.Sim()
              .Net()
              .edges[static_cast<std::size_t>(
                  run.Sim().Net().lanes[static_cast<std::size_t>(car->lane)].edge)]
              .id;
      auto due = pending.find({now, id});
      if (due != pending.end()) {
        for (const auto& [predicted, from] : due->second) {
          const double error = (predicted - vehicle->State().position).norm();
          check.worst = std::max(check.worst, error);
          ++check.compared;
          if (from[0] != ':' && edge[0] != ':' && from != edge) ++check.acrossJunction;
        }
        pending.erase(due);
      }
      if (now % 500 == 0) {  // every 0.5 s
        for (double h : horizons) {
          pending[{now + std::lround(h * 1000), id}].emplace_back(vehicle->Predict(h), edge);
        }
      }
    }
  });
  return checks;
}

TEST(NativePrediction, ConstantSpeedAcrossAStraightJunction) {
  // Car c: 10 m/s from 900 m on `fast` (1000 m), through the 0.10 m internal lane :b1_0_0 onto
  // `slow`; 20 s cover 200 m. The internal lane's drawn shape has no length (both points at
  // 1000 m), so the route polyline is 0.10 m shorter than the lane lengths: predictions across the
  // junction lie 0.10 m ahead of the car, others exactly on it.
  const auto checks = CheckPredictions("predict-straight.sumocfg", 20.0, {1.0, 3.0, 8.0});
  const PredictionCheck& c = checks.at("c");
  EXPECT_NEAR(c.speedMin, 10.0, 1e-9);
  EXPECT_NEAR(c.speedMax, 10.0, 1e-9);
  EXPECT_GT(c.acrossJunction, 10u);
  EXPECT_GT(c.compared, 80u);
  EXPECT_LT(c.worst, 0.10 + 1e-6) << "largest prediction error [m]";
  std::printf("straight: %zu predictions (%zu across the junction), worst %.4f m\n", c.compared,
              c.acrossJunction, c.worst);
}

TEST(NativePrediction, ConstantSpeedThroughATurnAndASignalisedCrossing) {
  // From 50 s to 110 s at 6 m/s: c turns right (WC -> :C_9_0, 9.03 m -> CS), s crosses straight
  // (EC -> :C_4_0, 14.40 m -> CW); horizons up to 10 s (60 m) span the whole junction.
  const auto checks = CheckPredictions("predict-turn.sumocfg", 110.0, {1.0, 4.0, 10.0});
  for (const char* id : {"c", "s"}) {
    const PredictionCheck& check = checks.at(id);
    EXPECT_NEAR(check.speedMin, 6.0, 1e-9) << id << " must keep its speed";
    EXPECT_NEAR(check.speedMax, 6.0, 1e-9) << id;
    EXPECT_GT(check.acrossJunction, 10u) << id;
    // The predicted point follows the lane shapes of the route through the junction: the car's
    // own position, up to the net's rounding of lengths to 1 cm (:C_9_0 is 9.03 m long, its drawn
    // arc 2.4749 + 2.0408 + 2.0408 + 2.4749 = 9.0314 m). With the chord between the two edges
    // instead of the turn's arc, the error was 5.9 m.
    EXPECT_LT(check.worst, 0.005) << id << ": largest prediction error [m]";
    std::printf("%s: %zu predictions (%zu across the junction), worst %.4f m\n", id, check.compared,
                check.acrossJunction, check.worst);
  }
}

}  // namespace
}  // namespace skyroad::test
