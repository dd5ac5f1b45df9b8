# robot_reaction_bench: five petrel-robot --sim processes and simworld over DDS:
# the referee's STOP to zero wheel speed, the static pass's handshake
# (docs/measurements-robot.md). It starts processes with the tests' child
# process helper, so it needs the tests' support library.
if(PETREL_BUILD_TESTS AND PETREL_BUILD_SIM)
  petrel_add_executable(robot_reaction_bench SOURCES reaction_bench.cpp NO_INSTALL
    DEPS petrel::comms petrel_test_subprocess petrel_services_log CLI11::CLI11
         nlohmann_json::nlohmann_json)
  set_target_properties(robot_reaction_bench PROPERTIES
                        RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin/bench)
  add_dependencies(robot_reaction_bench simworld petrel-robot)
  # The suite's short run: the bench works end to end (its numbers are docs').
  add_test(NAME robot_reaction_bench_smoke
           COMMAND robot_reaction_bench --cycles 2 --domain 151 --json)
  set_tests_properties(robot_reaction_bench_smoke PROPERTIES LABELS multiprocess TIMEOUT 240
                       RUN_SERIAL TRUE)
endif()

# commitment_bench: commitment attempts between robot processes in network
# namespaces with packet loss, and crashes (docs/measurements-robot.md). The
# suite's short runs: a few static attempts at 30 % loss, two dynamic ones, and
# two crashes (R2 killed after its COMMITTED and after R1's); each exits 1 when
# a bound of the protocol is broken or too few attempts commit. They need root
# and are skipped (77) without it.
if(PETREL_BUILD_TESTS AND PETREL_BUILD_SIM)
  petrel_add_executable(commitment_bench SOURCES commitment_bench.cpp NO_INSTALL
    DEPS petrel::comms petrel_referee petrel_test_subprocess petrel_services_log CLI11::CLI11
         nlohmann_json::nlohmann_json)
  set_target_properties(commitment_bench PROPERTIES
                        RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin/bench)
  target_compile_definitions(commitment_bench PRIVATE PETREL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(commitment_bench simworld petrel-robot)
  add_test(NAME commitment_bench_smoke
           COMMAND commitment_bench --robots 2 --attempts 3 --loss 30 --min-established 0.6
                   --domain 156 --json)
  add_test(NAME commitment_bench_dynamic_smoke
           COMMAND commitment_bench --kind dynamic --robots 2 --attempts 2 --loss 10
                   --min-established 0.5 --domain 156 --json)
  add_test(NAME commitment_bench_crash_smoke
           COMMAND commitment_bench --crash --crash-first 12 --attempts 2 --min-established 1
                   --domain 156 --json)
  set_tests_properties(commitment_bench_smoke commitment_bench_dynamic_smoke
                       commitment_bench_crash_smoke PROPERTIES
                       LABELS multiprocess TIMEOUT 300 RUN_SERIAL TRUE SKIP_RETURN_CODE 77
                       RESOURCE_LOCK network_namespaces)
endif()
