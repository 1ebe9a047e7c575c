#pragma once
/// @file
/// IEEE 802.11p (ns-3's mainline WAVE module, OCB mode, 10 MHz channel at 5.9 GHz) with IPv4 on a
/// set of nodes, and its channel: the vehicular chain of a channel preset
/// (netsim/channel/channel-registry.h).

#include <string>

#include <ns3/net-device-container.h>
#include <ns3/node-container.h>
#include <ns3/propagation-loss-model.h>

#include "netsim/channel/channel-defaults.h"
#include "netsim/channel/channel-preset.h"

namespace skyroad {

struct WaveParameters {
  double txPowerDbm = 20.0;                       ///< [dBm] transmit power
  std::string dataMode = "OfdmRate6MbpsBW10MHz";  ///< ns-3 WifiMode for data and broadcast frames
  double frequencyHz = 5.9e9;                     ///< [Hz] carrier (channel 178)
  std::string channel = kDefaultChannelPreset;    ///< channel preset name (--channel)
  ChannelOptions channelOptions;                  ///< its options, with the buildings (not owned)
  /// Schedule only the receptions a PHY processes (PrunedYansWifiChannel, byte-identical results);
  /// false: ns-3's YansWifiChannel, which schedules one at every PHY for every frame.
  bool prunedChannel = true;
};

/// The vehicular loss chain of the preset `parameters.channel` at the carrier (Error naming
/// --channel for an unknown preset).
ns3::Ptr<ns3::PropagationLossModel> MakeV2vLossModel(const WaveParameters& parameters);

/// Installs 802.11p devices on a channel with `loss` (constant-speed propagation delay), an IPv4
/// stack (10.0.0.0/8, one subnet), and returns the devices. Assigns random streams from `stream`.
ns3::NetDeviceContainer InstallWave(const ns3::NodeContainer& nodes,
                                    const WaveParameters& parameters,
                                    ns3::Ptr<ns3::PropagationLossModel> loss, std::int64_t stream);

}  // namespace skyroad
