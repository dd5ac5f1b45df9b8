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

# commitment_bench: static-pass commitment attempts between robot processes in
# network namespaces with packet loss (docs/measurements-robot.md). The suite's
# short run: a few attempts at 30 % loss; it needs root and is skipped (77)
# without it.
if(PETREL_BUILD_TESTS AND PETREL_BUILD_SIM)
  petrel_add_executable(commitment_bench SOURCES commitment_bench.cpp NO_INSTALL
    DEPS petrel::comms petrel_test_subprocess CLI11::CLI11 nlohmann_json::nlohmann_json)
  set_target_properties(commitment_bench PROPERTIES
                        RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin/bench)
  target_compile_definitions(commitment_bench PRIVATE PETREL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(commitment_bench simworld petrel-robot)
  add_test(NAME commitment_bench_smoke
           COMMAND commitment_bench --robots 2 --attempts 3 --loss 30 --domain 156 --json)
  set_tests_properties(commitment_bench_smoke PROPERTIES LABELS multiprocess TIMEOUT 300
                       RUN_SERIAL TRUE SKIP_RETURN_CODE 77
                       RESOURCE_LOCK network_namespaces)
endif()
