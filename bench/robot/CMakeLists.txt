# robot_reaction_bench: five petrel-robot --sim processes and simworld over DDS:
# the referee's STOP to zero wheel speed, the static pass's handshake
# (docs/measurements-robot.md). It starts processes with the tests' child
# process helper, so it needs the tests' support library.
if(PETREL_BUILD_TESTS AND PETREL_BUILD_SIM)
  petrel_add_executable(robot_reaction_bench SOURCES reaction_bench.cpp NO_INSTALL
    DEPS petrel::comms petrel_test_subprocess CLI11::CLI11 nlohmann_json::nlohmann_json)
  set_target_properties(robot_reaction_bench PROPERTIES
                        RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin/bench)
  add_dependencies(robot_reaction_bench simworld petrel-robot)
  # The suite's short run: the bench works end to end (its numbers are docs').
  add_test(NAME robot_reaction_bench_smoke
           COMMAND robot_reaction_bench --cycles 2 --domain 151 --json)
  set_tests_properties(robot_reaction_bench_smoke PROPERTIES LABELS multiprocess TIMEOUT 240
                       RUN_SERIAL TRUE)
endif()
