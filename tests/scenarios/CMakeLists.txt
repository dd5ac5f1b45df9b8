# tests/scenarios: whole-hierarchy scenarios in one process. Several robots
# (robot::Robot, the composition petrel-robot runs) on kinematic bodies with
# ideal devices, talking through the in-memory team network with seeded loss,
# under a scripted referee. Deterministic: a manual clock, a seeded generator,
# no threads. DDS between processes is tests/comms'.
add_library(petrel_scenario_support STATIC
  scenario_world.cpp scenario_match.cpp)
target_include_directories(petrel_scenario_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(petrel_scenario_support PUBLIC cxx_std_17)
target_compile_definitions(petrel_scenario_support PRIVATE PETREL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(petrel_scenario_support PUBLIC petrel::robot)
petrel_set_warnings(petrel_scenario_support)

petrel_add_test(team_scenarios_test SOURCES team_scenarios_test.cpp message_loss_scenarios_test.cpp
                DEPS petrel_scenario_support LABELS scenario TIMEOUT 600)

# The baseline opponent's nets (cortex/nets/baseline) on the same robots.
petrel_add_test(baseline_scenarios_test SOURCES baseline_scenarios_test.cpp
                DEPS petrel_scenario_support LABELS scenario TIMEOUT 300)

# One whole robot on a kinematic body (the Robot's own tests).
petrel_add_test(robot_test SOURCES robot_test.cpp
                DEPS petrel_scenario_support LABELS unit)
target_compile_definitions(robot_test PRIVATE PETREL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
