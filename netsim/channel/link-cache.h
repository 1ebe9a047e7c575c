#pragma once
/// @file
/// A per-link cache of a geometric answer (LOS, walls crossed): both antenna positions quantized
/// to a grid and ordered, so the key is reciprocal and a moving pair re-traces only when an end
/// changes cell. Bounded: when `capacity` links are held the cache starts again from empty, which
/// keeps memory flat over long runs (links of moving nodes rarely repeat once their ends moved on,
/// so old entries are mostly dead weight).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <utility>

#include <ns3/vector.h>

namespace skyroad {

/// The six grid cells of a link's two ends, the lexicographically smaller end first.
struct QuantizedLinkKey {
  std::int64_t q[6];

  static QuantizedLinkKey Of(const ns3::Vector& a, const ns3::Vector& b, double resolution) {
    const double inv = 1.0 / resolution;
    std::int64_t qa[3] = {std::llround(a.x * inv), std::llround(a.y * inv),
                          std::llround(a.z * inv)};
    std::int64_t qb[3] = {std::llround(b.x * inv), std::llround(b.y * inv),
                          std::llround(b.z * inv)};
    if (std::lexicographical_compare(qb, qb + 3, qa, qa + 3)) std::swap(qa, qb);
    QuantizedLinkKey key;
    std::copy(qa, qa + 3, key.q);
    std::copy(qb, qb + 3, key.q + 3);
    return key;
  }
  bool operator==(const QuantizedLinkKey& o) const { return std::equal(q, q + 6, o.q); }
};

struct QuantizedLinkKeyHash {
  std::size_t operator()(const QuantizedLinkKey& k) const noexcept {
    std::uint64_t h = 1469598103934665603ull;  // FNV-1a over the six cells, with a fold
    for (const std::int64_t v : k.q) {
      h ^= static_cast<std::uint64_t>(v);
      h *= 1099511628211ull;
      h ^= h >> 29;
    }
    return static_cast<std::size_t>(h);
  }
};

template <typename Value>
class LinkCache {
 public:
  /// The answer for link (a, b): from the cache, or `compute()`, kept only when `keep(answer)`.
  /// `resolution` [m] <= 0 turns the cache off: every call computes (and counts neither way).
  template <typename Compute, typename Keep>
  Value Get(const ns3::Vector& a, const ns3::Vector& b, double resolution, std::size_t capacity,
            Compute compute, Keep keep) {
    if (resolution <= 0.0) return compute();
    const QuantizedLinkKey key = QuantizedLinkKey::Of(a, b, resolution);
    const auto it = m_links.find(key);
    if (it != m_links.end()) {
      ++m_hits;
      return it->second;
    }
    ++m_misses;
    const Value answer = compute();
    if (keep(answer)) {
      if (m_links.size() >= capacity) m_links.clear();
      m_links.emplace(key, answer);
    }
    return answer;
  }
  void Clear() { m_links.clear(); }
  std::size_t Size() const { return m_links.size(); }
  std::uint64_t Hits() const { return m_hits; }
  std::uint64_t Misses() const { return m_misses; }

 private:
  std::unordered_map<QuantizedLinkKey, Value, QuantizedLinkKeyHash> m_links;
  std::uint64_t m_hits = 0;
  std::uint64_t m_misses = 0;
};

}  // namespace skyroad
