// Speed planning and movement of one car per step, in SUMO's order (MSVehicle::planMoveInternal,
// executeMove): the most restrictive of the leader on the lane, the leaders and speed limits of the
// lanes ahead within the braking look-ahead, stop lines for red and yellow lights and for yielding
// at junctions, and the end of the route; then the Euler position update x += v dt.
#include <algorithm>
#include <cmath>
#include <limits>

#include "sumo-bridge/native/native-simulation.h"

namespace skyroad {
namespace native {

namespace {
constexpr double kEps = 0.001;             // SUMO's NUMERICAL_EPS
constexpr double kPositionEps = 0.1;       // SUMO's POSITION_EPS [m]
constexpr double kStopLineOffset = 1.0;    // SUMO's DIST_TO_STOPLINE_EXPECT_PRIORITY [m]
constexpr double kLookAheadLengths = 5.0;  // SUMO's CRLL_LOOK_AHEAD (car lengths past a junction)
constexpr double kRegisterRange = 80.0;    // [m] cars announce their next junction from this far
}  // namespace

double NativeSimulation::LaneMaxSpeed(const NativeCar& car, int lane) const {
  return std::min(m_net.lanes[static_cast<std::size_t>(lane)].speed * car.speedFactor,
                  TypeOf(car).idm.maxSpeed);
}

int NativeSimulation::NextLink(int lane, const NativeCar& car, std::size_t routeIndex) const {
  const Lane& l = m_net.lanes[static_cast<std::size_t>(lane)];
  if (m_net.edges[static_cast<std::size_t>(l.edge)].internal)
    return l.links.empty() ? -1 : l.links.front();
  if (routeIndex + 1 >= car.route->size()) return -1;
  const int link = m_net.LinkToEdge(lane, (*car.route)[routeIndex + 1]);
  if (link < 0 ||
      !m_net.lanes[static_cast<std::size_t>(m_net.links[static_cast<std::size_t>(link)].to)].cars)
    return -1;
  return link;
}

double NativeSimulation::LeastTravel(const NativeCar& car) const {
  // The leader plans in the same step and may brake at up to its emergency deceleration.
  return std::max(0.0, car.speed - TypeOf(car).idm.emergencyDecel * m_dt) * m_dt;
}

double NativeSimulation::LeaderSpeedOn(const NativeCar& car, int lane, double seen, double v0,
                                       double desired, bool sameLane, double& vHard) const {
  const Idm& idm = IdmOf(car);
  const double minGap = idm.Parameters().minGap;
  double v = std::numeric_limits<double>::max();
  for (const Occupant& o : m_occupants[static_cast<std::size_t>(lane)]) {
    if (o.car == &car) continue;
    if (sameLane) {
      if (o.front <= car.pos) continue;  // behind
      v = std::min(v, idm.FollowSpeed(v0, o.back - car.pos - minGap, o.car->speed, desired));
      vHard = std::min(vHard, std::max(0.0, o.back - car.pos + LeastTravel(*o.car)) / m_dt);
    } else {
      v = std::min(v, idm.FollowSpeed(v0, seen + o.back - minGap, o.car->speed, desired));
      vHard = std::min(vHard, std::max(0.0, seen + o.back + LeastTravel(*o.car)) / m_dt);
    }
    break;  // sorted by back: the first one ahead is the leader
  }
  if (sameLane) return v;
  // Cars on other internal lanes merging into this lane, closer to the merge point than we are.
  for (int feeder : m_feeders[static_cast<std::size_t>(lane)]) {
    const double feederLength = m_net.lanes[static_cast<std::size_t>(feeder)].length;
    for (const Occupant& o : m_occupants[static_cast<std::size_t>(feeder)]) {
      const NativeCar* other = o.car;
      if (other == &car || other->lane != feeder) continue;
      const double remaining = feederLength - other->pos;
      if (remaining > seen || (remaining == seen && other->id > car.id)) continue;
      const double gap = seen - remaining - TypeOf(*other).length - minGap;
      v = std::min(v, idm.FollowSpeed(v0, gap, other->speed, desired));
      vHard = std::min(vHard, std::max(0.0, gap + minGap + LeastTravel(*other)) / m_dt);
    }
  }
  return v;
}

void NativeSimulation::Plan(NativeCar& car) {
  const Idm& idm = IdmOf(car);
  const VehicleType& type = TypeOf(car);
  const double v0 = car.speed;
  const double desired = LaneMaxSpeed(car, car.lane);
  const double maxV = idm.MaxNextSpeed(v0);
  double v = std::min(maxV, desired);
  const double dist = maxV * m_dt + idm.BrakeGap(maxV);
  car.yielding = false;
  int lane = car.lane;
  std::size_t routeIndex = car.routeIndex;
  double seen = m_net.lanes[static_cast<std::size_t>(lane)].length - car.pos;
  double seenNonInternal = 0.0;
  bool hadNonInternal = false;
  bool registered = false;
  bool stopped = false;  // a stop line ends the look-ahead
  // [m] to the stop line of the junction being crossed (negative inside it, on its first lane).
  double entrySeen =
      m_net.edges[static_cast<std::size_t>(m_net.lanes[static_cast<std::size_t>(lane)].edge)]
              .internal
          ? -car.pos
          : seen;
  double vHard = std::numeric_limits<double>::max();  // reaches a leader or a red line
  v = std::min(v, LeaderSpeedOn(car, lane, seen, v0, desired, true, vHard));
  for (int guard = 0; guard < 64; ++guard) {
    const Lane& here = m_net.lanes[static_cast<std::size_t>(lane)];
    const bool internal = m_net.edges[static_cast<std::size_t>(here.edge)].internal;
    if (!internal && routeIndex + 1 >= car.route->size()) {
      // The end of the route: one more step at the arrival speed past the lane's end.
      const double arrivalSpeed = LaneMaxSpeed(car, lane);
      const double toArrival = seen - arrivalSpeed * m_dt;
      v = std::min(v, std::max(kEps, idm.FreeSpeed(v0, toArrival, arrivalSpeed, desired)));
      stopped = true;
      break;
    }
    const int link = NextLink(lane, car, routeIndex);
    if (link < 0) {
      // No connection towards the route from this lane: stop at its end (a lane change is due).
      v = std::min({v, idm.StopSpeed(v0, std::max(0.0, seen - kPositionEps), desired),
                    LaneMaxSpeed(car, lane)});
      stopped = true;
      break;
    }
    const Link& k = m_net.links[static_cast<std::size_t>(link)];
    const int next = k.via >= 0 ? k.via : k.to;
    if (!internal) {
      // Braking for a stop line may still carry the car across it: never into a car beyond it.
      auto guardBeyond = [&] { LeaderSpeedOn(car, next, seen, v0, desired, false, vHard); };
      const char state = LinkState(link);
      const bool red = state == 'r' || state == 'u' || state == 'R';
      const bool yellow = state == 'y' || state == 'Y';
      const bool minor = state == 'g' || state == 'm' || state == '=' || state == 'o';
      const double stopDist = std::max(0.0, seen - (minor ? kPositionEps : kStopLineOffset));
      const double vWait = std::min(v, idm.StopSpeed(v0, stopDist, desired));
      const bool canBrake = seen >= idm.BrakeGap(v0);
      if (red || (yellow && canBrake)) {
        v = vWait;
        guardBeyond();
        if (red) vHard = std::min(vHard, std::max(0.0, seen - kPositionEps) / m_dt);
        stopped = true;
        break;
      }
      const bool waitsInside = k.waitLane >= 0;
      if (canBrake && LinkBlocked(car, link, seen, v, waitsInside ? At::kEntry : At::kStopLine)) {
        v = vWait;
        guardBeyond();
        car.yielding = true;
        Register(car, link, seen, v0, false);
        registered = true;
        stopped = true;
        break;
      }
      // With an internal junction the car announces itself at its waiting point (below).
      if (!registered && !waitsInside) {
        Register(car, link, seen, v, true);
        registered = true;
      }
      entrySeen = seen;
    } else if (const int waitLink = m_waitLinkOfLane[static_cast<std::size_t>(lane)];
               waitLink >= 0) {
      // The waiting point inside the junction at this lane's end (a left turn's internal
      // junction): yield there to the link's foes, SUMO's MSInternalJunction.
      const double stopDist = std::max(0.0, seen - kPositionEps);
      const bool canBrake = stopDist >= idm.BrakeGap(v0);
      if (canBrake && LinkBlocked(car, waitLink, seen, v, At::kWaitingPoint)) {
        v = std::min(v, idm.StopSpeed(v0, stopDist, desired));
        LeaderSpeedOn(car, next, seen, v0, desired, false, vHard);
        car.yielding = true;
        if (!registered) Register(car, waitLink, entrySeen, v0, false);
        registered = true;
        stopped = true;
        break;
      }
      if (!registered) {
        Register(car, waitLink, entrySeen, v, true);
        registered = true;
      }
    }
    const Lane& ahead = m_net.lanes[static_cast<std::size_t>(next)];
    const bool nextInternal = m_net.edges[static_cast<std::size_t>(ahead.edge)].internal;
    if (!nextInternal) hadNonInternal = true;
    if ((v <= 0.0 || seen > dist) && hadNonInternal &&
        seenNonInternal > type.length * kLookAheadLengths) {
      break;
    }
    v = std::min(v, idm.FreeSpeed(v0, seen, LaneMaxSpeed(car, next), desired));
    v = std::min(v, LeaderSpeedOn(car, next, seen, v0, desired, false, vHard));
    if (!nextInternal) {
      ++routeIndex;
      seenNonInternal += ahead.length;
    }
    seen += ahead.length;
    lane = next;
  }
  // Announce the next junction to its foes even when it lies beyond the braking look-ahead.
  if (!registered && !stopped) {
    for (int guard = 0; guard < 16 && seen < kRegisterRange; ++guard) {
      const Lane& here = m_net.lanes[static_cast<std::size_t>(lane)];
      const bool internal = m_net.edges[static_cast<std::size_t>(here.edge)].internal;
      if (!internal && routeIndex + 1 >= car.route->size()) break;
      const int link = NextLink(lane, car, routeIndex);
      if (link < 0) break;
      const Link& k = m_net.links[static_cast<std::size_t>(link)];
      if (!internal) {
        const char state = LinkState(link);
        Register(car, link, seen, std::max(v, v0), state != 'r' && state != 'u' && state != 'R');
        break;
      }
      lane = k.via >= 0 ? k.via : k.to;
      if (!m_net.edges[static_cast<std::size_t>(m_net.lanes[static_cast<std::size_t>(lane)].edge)]
               .internal)
        ++routeIndex;
      seen += m_net.lanes[static_cast<std::size_t>(lane)].length;
    }
  }
  car.nextSpeed = idm.EmergencySpeed(v0, idm.FinalizeSpeed(v0, v, desired), vHard);
}

void NativeSimulation::Move(NativeCar& car, std::vector<NativeCar*>& arrived) {
  car.previousSpeed = car.speed;
  car.speed = car.nextSpeed;
  car.waiting = car.speed < 0.1 ? car.waiting + m_dt : 0.0;
  const double length = TypeOf(car).length;
  car.pos += car.speed * m_dt;
  for (int guard = 0; guard < 64; ++guard) {
    const Lane& here = m_net.lanes[static_cast<std::size_t>(car.lane)];
    const bool internal = m_net.edges[static_cast<std::size_t>(here.edge)].internal;
    if (!internal && car.routeIndex + 1 >= car.route->size()) {
      if (car.pos > here.length - kPositionEps) arrived.push_back(&car);
      break;
    }
    if (car.pos <= here.length) break;
    const int link = NextLink(car.lane, car, car.routeIndex);
    if (link < 0) {
      car.pos = here.length;
      break;
    }
    const Link& k = m_net.links[static_cast<std::size_t>(link)];
    // The lanes behind keep the offset of their start from the new lane's start.
    for (auto& entry : car.behind) entry.second += here.length;
    car.behind.insert(car.behind.begin(), {car.lane, here.length});
    car.pos -= here.length;
    car.lane = k.via >= 0 ? k.via : k.to;
    if (!m_net.edges[static_cast<std::size_t>(m_net.lanes[static_cast<std::size_t>(car.lane)].edge)]
             .internal)
      ++car.routeIndex;
  }
  // Forget lanes the back has left: the back is at pos - length in the current lane's frame.
  while (!car.behind.empty() &&
         car.pos + car.behind.back().second - length >=
             m_net.lanes[static_cast<std::size_t>(car.behind.back().first)].length) {
    car.behind.pop_back();
  }
}

}  // namespace native
}  // namespace skyroad
