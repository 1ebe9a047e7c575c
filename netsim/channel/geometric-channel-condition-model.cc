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
                        ns3::UintegerValue(1 << 20),
                        ns3::MakeUintegerAccessor(&GeometricChannelConditionModel::m_cacheCapacity),
                        ns3::MakeUintegerChecker<std::uint32_t>(1));
  return tid;
}

GeometricChannelConditionModel::GeometricChannelConditionModel()
    : m_cacheResolution(kDefaultGeometryCacheM),
      m_cacheCapacity(1 << 20),
      m_los(ns3::CreateObject<ns3::ChannelCondition>(ns3::ChannelCondition::LOS,
                                                     ns3::ChannelCondition::O2O)),
      m_nlos(ns3::CreateObject<ns3::ChannelCondition>(ns3::ChannelCondition::NLOS,
                                                      ns3::ChannelCondition::O2O)) {}

void GeometricChannelConditionModel::SetEnvironment(Environment environment) {
  m_environment = std::move(environment);
  m_cache.clear();
}

bool GeometricChannelConditionModel::Key::operator==(const Key& o) const {
  return std::equal(q, q + 6, o.q);
}

std::size_t GeometricChannelConditionModel::KeyHash::operator()(const Key& k) const {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a over the six cells
  for (const std::int64_t v : k.q) {
    h ^= static_cast<std::uint64_t>(v);
    h *= 1099511628211ull;
    h ^= h >> 29;
  }
  return static_cast<std::size_t>(h);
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
  if (m_cacheResolution <= 0.0) return Trace(a, b);
  const double inv = 1.0 / m_cacheResolution;
  std::int64_t qa[3] = {std::llround(a.x * inv), std::llround(a.y * inv), std::llround(a.z * inv)};
  std::int64_t qb[3] = {std::llround(b.x * inv), std::llround(b.y * inv), std::llround(b.z * inv)};
  if (std::lexicographical_compare(qb, qb + 3, qa, qa + 3)) std::swap(qa, qb);
  Key key;
  std::copy(qa, qa + 3, key.q);
  std::copy(qb, qb + 3, key.q + 3);
  const auto it = m_cache.find(key);
  if (it != m_cache.end()) {
    ++m_hits;
    return it->second;
  }
  if (m_cache.size() >= m_cacheCapacity) m_cache.clear();
  const bool los = Trace(a, b);
  m_cache.emplace(key, los);
  return los;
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
