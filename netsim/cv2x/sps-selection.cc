#include "netsim/cv2x/sps-selection.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "core/error.h"

namespace skyroad {

void SpsParameters::Validate() const {
  if (subchannels < 1 || subchannels > 20) {
    throw Error("C-V2X subchannels " + std::to_string(subchannels) + " outside 1..20");
  }
  if (t1 < 0 || t1 > 4) throw Error("C-V2X T1 " + std::to_string(t1) + " outside 0..4 ms");
  if (t2 < std::max(t1 + 1, 20) || t2 > 100) {
    throw Error("C-V2X T2 " + std::to_string(t2) + " outside max(T1+1, 20)..100 ms");
  }
  if (sensingWindow < 100) throw Error("C-V2X sensing window below 100 ms");
  if (!(raiseStepDb > 0.0)) throw Error("C-V2X RSRP threshold raise must be > 0 dB");
  if (!(minCandidateShare > 0.0 && minCandidateShare <= 1.0)) {
    throw Error("C-V2X minimum candidate share must be in (0, 1]");
  }
  for (int p : allowedPeriods) {
    if (p < 20) throw Error("C-V2X allowed reservation period " + std::to_string(p) + " ms < 20");
  }
}

CounterRange ReselectionCounterRange(int periodMs) {
  if (periodMs >= 100) return {5, 15};
  if (periodMs == 50) return {10, 30};
  if (periodMs == 20) return {25, 75};
  throw Error("C-V2X reservation period " + std::to_string(periodMs) +
              " ms: must be 20, 50 or a multiple of 100");
}

namespace {

/// Marks every candidate index (y, x) whose repetitions y + j P_tx (j < cResel) overlap the
/// reserved resource (subframe t, subchannels [s0, s0 + ls)) with `value` (max kept).
void MarkOverlap(std::vector<double>& blocking, std::int64_t windowStart, int windowLength, int n,
                 int l, int periodTx, int cResel, std::int64_t t, int s0, int ls, double value) {
  // y = t - j P_tx inside [windowStart, windowStart + windowLength).
  for (int j = 0; j < cResel; ++j) {
    const std::int64_t y = t - static_cast<std::int64_t>(j) * periodTx;
    if (y < windowStart) break;
    if (y >= windowStart + windowLength) continue;
    const int row = static_cast<int>(y - windowStart);
    const int xLo = std::max(0, s0 - l + 1);
    const int xHi = std::min(n - l, s0 + ls - 1);
    for (int x = xLo; x <= xHi; ++x) {
      double& b = blocking[static_cast<std::size_t>(row) * (n - l + 1) + x];
      b = std::max(b, value);
    }
  }
}

}  // namespace

SpsSelection SelectSpsResource(const SpsRequest& r, const SpsParameters& p,
                               const std::function<double()>& uniform) {
  const int n = p.subchannels;
  const int l = r.subchannelsNeeded;
  if (l < 1 || l > n) {
    throw Error("C-V2X transmission needs " + std::to_string(l) + " subchannels of " +
                std::to_string(n));
  }
  const int perSubframe = n - l + 1;
  const std::int64_t windowStart = r.now + p.t1;
  const int windowLength = p.t2 - p.t1 + 1;
  const int total = windowLength * perSubframe;
  const int cResel = std::max(1, 10 * r.reselectionCounter);
  const double kInf = std::numeric_limits<double>::infinity();
  // blocking[c]: the highest RSRP of an SCI reservation overlapping candidate c (+inf:
  // unmonitored).
  std::vector<double> blocking(static_cast<std::size_t>(total), -kInf);

  // Step 5: own transmissions, projected by every allowed period.
  for (std::int64_t z : r.ownTransmissions) {
    if (z < r.now - p.sensingWindow || z >= r.now) continue;
    for (int k : p.allowedPeriods) {
      MarkOverlap(blocking, windowStart, windowLength, n, l, r.periodMs, cResel, z + k, 0, n, kInf);
    }
  }
  // Step 6: decoded SCIs of other UEs, projected by their announced period.
  for (const SensedSci& s : r.scis) {
    if (s.periodMs <= 0 || s.subframe < r.now - p.sensingWindow || s.subframe >= r.now) continue;
    const double prx = s.periodMs / 100.0;
    const int q = (prx < 1.0 && r.now - s.subframe <= s.periodMs)
                      ? static_cast<int>(std::lround(1.0 / prx))
                      : 1;
    for (int i = 1; i <= q; ++i) {
      MarkOverlap(blocking, windowStart, windowLength, n, l, r.periodMs, cResel,
                  s.subframe + static_cast<std::int64_t>(i) * s.periodMs, s.firstSubchannel,
                  s.subchannels, s.rsrpDbm);
    }
  }
  // Step 7: raise the threshold until enough candidates remain (or nothing more is gained).
  const int needed = static_cast<int>(std::ceil(p.minCandidateShare * total - 1e-9));
  SpsSelection out;
  out.totalCandidates = total;
  out.thresholdDbm = p.rsrpThresholdDbm;
  double highestFinite = -kInf;
  for (double b : blocking) {
    if (std::isfinite(b)) highestFinite = std::max(highestFinite, b);
  }
  for (;;) {
    out.remaining = static_cast<int>(std::count_if(
        blocking.begin(), blocking.end(), [&](double b) { return !(b > out.thresholdDbm); }));
    if (out.remaining >= needed || !(highestFinite > out.thresholdDbm)) break;
    out.thresholdDbm += p.raiseStepDb;
    ++out.raises;
  }
  if (out.remaining == 0) {
    throw Error("C-V2X resource selection: every candidate is excluded by own transmissions");
  }
  // Step 8: rank by the S-RSSI averaged over the sensing occasions y - j P_step.
  struct Ranked {
    double rssi;
    int index;
  };
  std::vector<Ranked> ranked;
  ranked.reserve(static_cast<std::size_t>(out.remaining));
  const int step = 100;  // P_step [ms]
  for (int c = 0; c < total; ++c) {
    if (blocking[static_cast<std::size_t>(c)] > out.thresholdDbm) continue;
    const std::int64_t y = windowStart + c / perSubframe;
    const int x = c % perSubframe;
    double sum = 0.0;
    int count = 0;
    for (std::int64_t past = y - step; past >= r.now - p.sensingWindow; past -= step) {
      if (past >= r.now) continue;
      for (int k = 0; k < l; ++k) {
        const double v = r.rssi ? r.rssi(past, x + k) : -1.0;
        if (v >= 0.0) {
          sum += v;
          ++count;
        }
      }
    }
    ranked.push_back({count > 0 ? sum / count : 0.0, c});
  }
  for (std::size_t i = ranked.size(); i > 1; --i) {
    const auto j = std::min(i - 1, static_cast<std::size_t>(uniform() * static_cast<double>(i)));
    std::swap(ranked[i - 1], ranked[j]);
  }
  if (p.rankBySrssi) {
    std::stable_sort(ranked.begin(), ranked.end(),
                     [](const Ranked& a, const Ranked& b) { return a.rssi < b.rssi; });
  }
  const std::size_t bestCount =
      std::min(ranked.size(), static_cast<std::size_t>(std::max(needed, 1)));
  out.best.reserve(bestCount);
  for (std::size_t i = 0; i < bestCount; ++i) {
    const int c = ranked[i].index;
    out.best.push_back({windowStart + c / perSubframe, c % perSubframe});
  }
  const auto pick = std::min(bestCount - 1, static_cast<std::size_t>(uniform() * bestCount));
  out.chosen = out.best[pick];
  return out;
}

}  // namespace skyroad
