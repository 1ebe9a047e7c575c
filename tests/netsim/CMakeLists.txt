skyroad_test(test-netsim
  SOURCES ns3-scheduler-test.cc scheduler-contract-test.cc broadcast-log-test.cc
    mean-power-culling-loss-model-test.cc pruned-wifi-channel-test.cc vehicle-mobility-model-test.cc
    $<$<BOOL:${SKYROAD_WITH_SUMO}>:position-sync-test.cc node-pool-test.cc idle-radio-parking-test.cc>
  LIBS skyroad-netsim skyroad-sumo-bridge PkgConfig::PUGIXML)
