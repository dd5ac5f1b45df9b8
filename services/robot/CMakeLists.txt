# services/robot: one robot of a team.
#
# petrel_robot (petrel::robot): the Robot, composed once (robot.h): the world
# model, the team's nets and their executor, the team's actions of the
# commitment protocol, the body (atlas on a device set), the team's network
# and the clock; the vocabulary the nets are checked against; the team's
# network in one process (local_team_network.h). No DDS, no simulator.
petrel_add_library(robot
  SOURCES
    src/event_relay.cpp
    src/local_team_network.cpp
    src/net_state_collector.cpp
    src/robot.cpp
    src/team_actions.cpp
    src/vocabulary.cpp
  PUBLIC_DEPS petrel::atlas petrel::cortex petrel::wisdom)

# What petrel-robot is made of besides the Robot: the robot file, the loop,
# the real and simulated modes. Private to the executable and its tests.
add_library(petrel_robot_service STATIC
  service/pass_choice_file.cpp service/real_mode.cpp service/robot_file.cpp service/robot_loop.cpp
  service/sim_mode.cpp)
target_include_directories(petrel_robot_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(petrel_robot_service PUBLIC cxx_std_17)
target_link_libraries(petrel_robot_service
  PUBLIC petrel::robot petrel::atlas_dds petrel_services_common
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json)
petrel_set_warnings(petrel_robot_service)

petrel_add_executable(petrel-robot SOURCES main.cpp DEPS petrel_robot_service)
target_compile_definitions(petrel-robot PRIVATE
  PETREL_TEAM_NETS_DIR="${PROJECT_SOURCE_DIR}/cortex/nets/team"
  PETREL_PASS_CHOICE_TABLE="${PROJECT_SOURCE_DIR}/cortex/nets/analysis/case2/pass_choice.json")

if(PETREL_BUILD_TESTS)
  petrel_add_test(robot_team_actions_test SOURCES test/team_actions_test.cpp
                  DEPS petrel::robot LABELS unit)
  petrel_add_test(robot_net_state_collector_test SOURCES test/net_state_collector_test.cpp
                  DEPS petrel::robot LABELS unit)
  petrel_add_test(robot_file_test SOURCES test/robot_file_test.cpp
                  DEPS petrel_robot_service LABELS unit)
  petrel_add_test(robot_pass_choice_file_test SOURCES test/pass_choice_file_test.cpp
                  DEPS petrel_robot_service LABELS unit)
endif()
