skyroad_test(channel-test
  SOURCES channel-model-test.cc link-cache-test.cc
  LIBS skyroad-channel)
if(SKYROAD_WITH_SUMO)
  skyroad_test(channel-scenarios-test
    SOURCES ${PROJECT_SOURCE_DIR}/tests/scenarios/command.cc channel-scenarios-test.cc
    LIBS skyroad-scenarios nlohmann_json::nlohmann_json)
  add_dependencies(channel-scenarios-test skyroad)
endif()
