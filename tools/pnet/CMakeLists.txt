# pnet: check, analyse, draw and run Petri nets from the command line.
petrel_add_executable(pnet
  SOURCES
    main.cpp
    check_command.cpp
    convert_command.cpp
    reach_command.cpp
    render_command.cpp
    run_command.cpp
    trace_observer.cpp
    gspn_options.cpp
    solve_command.cpp
    sensitivity_command.cpp
    simulate_command.cpp
    progress.cpp
  DEPS petrel::cortex petrel::cortex_analysis petrel_graphviz petrel_services_log CLI11::CLI11
       nlohmann_json::nlohmann_json)

if(PETREL_BUILD_TESTS)
  petrel_add_test(pnet_test SOURCES test/pnet_test.cpp DEPS nlohmann_json::nlohmann_json
                  LABELS unit TIMEOUT 300)
  add_dependencies(pnet_test pnet)
endif()
