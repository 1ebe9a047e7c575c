#include "netsim/channel/geometric-channel-condition-model.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <ns3/double.h>
#include <ns3/mobility-model.h>
#include <ns3/uinteger.h>

#include "netsim/channel/channel-defaults.h"

namespace skyroad {

NS_OBJECT_ENSURE_REGISTERED(GeometricChannelConditionModel);

ns3::TypeId GeometricChannelConditionModel::GetTypeId() {
  static ns3::TypeId tid =
      ns3::TypeId("skyroad::GeometricChannelConditionModel")
          .SetParent<ns3::ChannelConditionModel>()
          .SetGroupName("Propagation")
          .AddConstructor<GeometricChannelConditionModel>()
          .AddAttribute("CacheResolution",
                        "Grid [m] on which both antenna positions are quantized to key the "
                        "per-link cache of the LOS answer; 0 disables the cache (exact).",
                        ns3::DoubleValue(kDefaultGeometryCacheM),
                        ns3::MakeDoubleAccessor(&GeometricChannelConditionModel::m_cacheResolution),
                        ns3::MakeDoubleChecker<double>(0.0))
          .AddAttribute("CacheCapacity", "Links kept in the cache before it is cleared [links]",
                        ns3::UintegerValue(kDefaultLinkCacheCapacity),
                        ns3::MakeUintegerAccessor(&GeometricChannelConditionModel::m_cacheCapacity),
                        ns3::MakeUintegerChecker<std::uint32_t>(1));
  return tid;
}

GeometricChannelConditionModel::GeometricChannelConditionModel()
    : m_cacheResolution(kDefaultGeometryCacheM),
      m_cacheCapacity(kDefaultLinkCacheCapacity),
      m_los(ns3::CreateObject<ns3::ChannelCondition>(ns3::ChannelCondition::LOS,
                                                     ns3::ChannelCondition::O2O)),
      m_nlos(ns3::CreateObject<ns3::ChannelCondition>(ns3::ChannelCondition::NLOS,
                                                      ns3::ChannelCondition::O2O)) {}

void GeometricChannelConditionModel::SetEnvironment(Environment environment) {
  m_environment = std::move(environment);
  m_cache.Clear();
}

bool GeometricChannelConditionModel::Trace(const ns3::Vector& a, const ns3::Vector& b) const {
  const auto start = std::chrono::steady_clock::now();
  // LOS: no wall between the antennas; the trace stops at the first one.
  const bool los =
      m_environment.TraceWithin(Vec3(a.x, a.y, a.z), Vec3(b.x, b.y, b.z), 1.0, 0.0, 0.5).walls == 0;
  m_wallNs +=
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - start)
          .count();
  return los;
}

bool GeometricChannelConditionModel::IsLos(const ns3::Vector& a, const ns3::Vector& b) const {
  ++m_calls;
  return m_cache.Get(
      a, b, m_cacheResolution, m_cacheCapacity, [&] { return Trace(a, b); },
      [](bool) { return true; });
}

ns3::Ptr<ns3::ChannelCondition> GeometricChannelConditionModel::GetChannelCondition(
    ns3::Ptr<const ns3::MobilityModel> a, ns3::Ptr<const ns3::MobilityModel> b) const {
  // Shared immutable answers: the ThreeGpp models only read the condition.
  return IsLos(a->GetPosition(), b->GetPosition()) ? m_los : m_nlos;
}

int64_t GeometricChannelConditionModel::AssignStreams(int64_t /*stream*/) {
  return 0;
}

}  // namespace skyroad
