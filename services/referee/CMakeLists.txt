# petrel_referee: the automatic referee of simulated matches (the MSL rules a
# simulator can decide, on ground truth: no MuJoCo) and the RefBox's TCP
# server end; petrel-referee wires them to the bus.
add_library(petrel_referee STATIC src/match_rules.cpp src/auto_referee.cpp src/refbox_server.cpp)
target_include_directories(petrel_referee PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(petrel_referee PUBLIC cxx_std_17)
target_link_libraries(petrel_referee PUBLIC petrel::comms petrel::wisdom petrel_refbox_core
                      PRIVATE nlohmann_json::nlohmann_json)
petrel_set_warnings(petrel_referee)

petrel_add_executable(petrel-referee SOURCES main.cpp
  DEPS petrel_referee petrel_services_common CLI11::CLI11 nlohmann_json::nlohmann_json)

if(PETREL_BUILD_TESTS)
  petrel_add_test(referee_test SOURCES test/match_rules_test.cpp test/auto_referee_test.cpp
                  DEPS petrel_referee LABELS unit)
endif()
