# services/robot: one robot of a team.
#
# petrel_robot_core (petrel::robot_core): the robot's decisions without a body
# or a network: wisdom's world model and predicates, the team's actions (the
# commitment protocol, the synchronism flags) and the nets of
# cortex/nets/team run by cortex (docs/nets.md). No atlas, DDS or simulator.
petrel_add_library(robot_core
  SOURCES
    src/event_relay.cpp
    src/external_action.cpp
    src/robot_core.cpp
    src/robot_predicates.cpp
    src/team_actions.cpp
  PUBLIC_DEPS petrel::cortex petrel::wisdom)

# petrel_robot_body (petrel::robot_body): the seam to atlas, what the body's
# primitive actions read of the decisions (TeamInputsOf).
petrel_add_library(robot_body
  SOURCES src/team_inputs.cpp
  PUBLIC_DEPS petrel::robot_core petrel::atlas_dds)

# petrel-robot: the bus-level robot of today (WorldInfo and the referee on the bus).
# --sim: the whole robot (atlas body, the team's nets) in the simulated world.
petrel_add_executable(petrel-robot SOURCES main.cpp sim_robot.cpp
  DEPS petrel_services_common petrel::robot_body)
target_compile_definitions(petrel-robot PRIVATE
  PETREL_TEAM_NETS_DIR="${PROJECT_SOURCE_DIR}/cortex/nets/team")

if(PETREL_BUILD_TESTS)
  foreach(unit IN ITEMS team_actions robot_core)
    petrel_add_test(robot_${unit}_test SOURCES test/${unit}_test.cpp
                    DEPS petrel::robot_core LABELS unit)
  endforeach()
endif()
