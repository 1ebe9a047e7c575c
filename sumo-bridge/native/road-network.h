#pragma once
/// @file
/// A SUMO .net.xml as the native traffic model reads it: edges, lanes with their shapes, the
/// connections between lanes (with the internal junction lanes they drive through), the
/// right-of-way requests of junctions and static traffic-light programs. Positions on a lane are
/// in SUMO's lane-length units (the length attribute), mapped onto the drawn shape proportionally
/// as SUMO does.

#include <string>
#include <unordered_map>
#include <vector>

#include "core/vec3.h"

namespace skyroad {
namespace native {

/// One lane connection. From a normal lane it enters a junction through `via` (its first internal
/// lane) and ends on the normal lane `to`; from an internal lane it leads to the next internal lane
/// or to the normal lane after the junction.
struct Link {
  int from = -1;          ///< lane index
  int via = -1;           ///< first internal lane, -1 when the link leads straight to `to`
  int to = -1;            ///< lane the link ends on (normal lane, or next internal lane)
  int junction = -1;      ///< junction the link crosses (links from normal lanes only)
  int request = -1;       ///< index in the junction's right-of-way requests, -1 if none
  int tls = -1;           ///< traffic light controlling the link, -1 if none
  int tlsIndex = -1;      ///< index of the link in the light's state strings
  char state = 'M';       ///< SUMO link state of the net ('M' major, 'm' minor, '=' equal, ...)
  char dir = 's';         ///< s, l, r, t, L, R
  std::vector<int> foes;  ///< links this link yields to (the junction's response matrix)
  std::vector<int> conflicts;  ///< links whose paths cross or merge with this one (foes matrix)
  double length = 0.0;  ///< [m] through the junction (sum of the internal lanes), 0 without via
  /// With an internal junction (a left turn's waiting point inside the junction): the internal
  /// lane whose end is that point, else -1. The link's foes are then yielded to there, not at the
  /// stop line.
  int waitLane = -1;
  std::vector<int> waitFoeLanes;  ///< internal lanes that must be clear to leave the waiting point
  double lengthAfterWait = 0.0;   ///< [m] from the waiting point to the end of the junction
};

struct Lane {
  std::string id;
  int edge = -1;
  int index = 0;         ///< 0 = rightmost
  double speed = 13.89;  ///< [m/s] speed limit
  double length = 0.0;   ///< [m] SUMO's lane length
  double width = 3.2;    ///< [m]
  bool cars = true;      ///< passenger cars may use it (allow/disallow)
  std::vector<Vec3> shape;
  std::vector<double> cumulative;  ///< [m] arc length of the drawn shape at each point
  std::vector<int> links;          ///< outgoing links, in the file's order

  /// World position [m] and heading [deg, clockwise from north] at lane position `pos` [m].
  Vec3 PointAt(double pos, double* heading) const;
};

struct Edge {
  std::string id;
  bool internal = false;
  std::vector<int> lanes;  ///< by lane index, 0 = rightmost
};

enum class JunctionKind {
  kPriority,
  kTrafficLight,
  kRightBeforeLeft,
  kUnregulated,
  kDeadEnd,
  kInternal
};

struct Junction {
  std::string id;
  JunctionKind kind = JunctionKind::kPriority;
  std::vector<int> internalLanes;       ///< intLanes: position = request index
  std::vector<std::string> responses;   ///< response bit strings by request index
  std::vector<std::string> foeStrings;  ///< foes bit strings by request index
  std::vector<int> requestLinks;        ///< link of each request index (-1 if none)
};

struct TrafficLight {
  std::string id;
  double offset = 0.0;              ///< [s]
  std::vector<double> durations;    ///< [s] per phase
  std::vector<std::string> states;  ///< per phase, one character per controlled link
  double cycle = 0.0;               ///< [s]
  /// The signal character of link `index` at time t [s]: SUMO's program position (t - offset)
  /// modulo the cycle.
  char StateAt(double t, int index) const;
  /// Index of the phase at time t.
  int PhaseAt(double t) const;
};

struct RoadNetwork {
  std::string path;
  std::vector<Edge> edges;
  std::vector<Lane> lanes;
  std::vector<Link> links;
  std::vector<Junction> junctions;
  std::vector<TrafficLight> lights;
  std::unordered_map<std::string, int> edgeIndex;
  std::unordered_map<std::string, int> laneIndex;

  int EdgeOf(const std::string& id) const;  ///< -1 if unknown
  /// The link from `lane` whose end (after internal lanes) is on edge `edge`, -1 if none.
  int LinkToEdge(int lane, int edge) const;
};

/// Reads a .net.xml. Throws Error naming file, line and element for malformed or unsupported input.
RoadNetwork ReadRoadNetwork(const std::string& path);

}  // namespace native
}  // namespace skyroad
