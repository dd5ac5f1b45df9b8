# record_bench: does petrel-record keep every sample of ten robots publishing
# WorldInfo at 30 Hz, commitment and referee traffic? (docs/recording.md) The
# suite's short run: 10 s; the documented run: 10 minutes.
if(PETREL_BUILD_TESTS)
  petrel_add_executable(record_bench SOURCES record_bench.cpp NO_INSTALL
    DEPS petrel::comms petrel::mcap petrel_test_subprocess petrel_services_log CLI11::CLI11
         nlohmann_json::nlohmann_json)
  set_target_properties(record_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin/bench)
  add_dependencies(record_bench petrel-record)
  add_test(NAME record_bench_smoke COMMAND record_bench --duration 10 --domain 152)
  set_tests_properties(record_bench_smoke PROPERTIES LABELS multiprocess TIMEOUT 120)
endif()
