add_library(skyroad-netsim STATIC
  awareness-header.cc
  broadcast-app.cc
  broadcast-log.cc
  idle-radio-parking.cc
  mean-power-culling-loss-model.cc
  node-pool.cc
  pruned-wifi-channel.cc
  ns3-scheduler.cc
  rssi-tracker.cc
  vehicle-application.cc
  vehicle-mobility-model.cc
  wave-stack.cc
)
target_include_directories(skyroad-netsim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(skyroad-netsim PUBLIC skyroad-core skyroad-shadowing skyroad-channel
  NS3::core NS3::network NS3::internet NS3::mobility NS3::propagation NS3::wifi NS3::wave NS3::applications)
target_compile_options(skyroad-netsim PRIVATE ${SKYROAD_WARNINGS})
include(shadowing.cmake)
include(channel/channel.cmake)
include(lte.cmake)
add_subdirectory(cv2x)
