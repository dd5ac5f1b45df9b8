# cortex: the Petri net engine. Nets (PNML in and out), the thesis' execution
# rules over the three levels, reachability analysis. No DDS, MuJoCo, OpenCV or
# linear-algebra library, and no petrel::wisdom: time comes in as std::chrono
# durations. The GSPN/CTMC analysis is a library of its own on top of it
# (analysis/, petrel::cortex_analysis).
petrel_add_library(cortex
  SOURCES
    src/action_args.cpp
    src/action_registry.cpp
    src/compiled_net.cpp
    src/diagnostic.cpp
    src/dot_writer.cpp
    src/hierarchy_executor.cpp
    src/hierarchy_loader.cpp
    src/hierarchy_manifest.cpp
    src/label.cpp
    src/level.cpp
    src/level_prefixes.cpp
    src/marking.cpp
    src/net.cpp
    src/net_library.cpp
    src/net_executor.cpp
    src/net_observer.cpp
    src/net_runtime.cpp
    src/net_statistics_observer.cpp
    src/net_validator.cpp
    src/pnml_iso_reader.cpp
    src/pnml_pipe_reader.cpp
    src/pnml_reader.cpp
    src/pnml_writer.cpp
    src/predicate_registry.cpp
    src/primitive_action.cpp
    src/rate_expression.cpp
    src/reach_liveness.cpp
    src/reachability.cpp
    src/tick_script.cpp
  PRIVATE_DEPS tinyxml2::tinyxml2 yaml-cpp)

if(PETREL_BUILD_TESTS)
  # Test helper: nets from a compact text notation (test/test_nets.h).
  add_library(cortex_test_nets STATIC test/test_nets.cpp)
  target_link_libraries(cortex_test_nets PUBLIC petrel::cortex)
  petrel_set_warnings(cortex_test_nets)

  foreach(unit IN ITEMS
      action_args action_registry dot_writer hierarchy_executor hierarchy_loader hierarchy_manifest label
      level_prefixes
      net net_executor net_statistics_observer net_validator pnml_reader pnml_writer
      predicate_registry rate_expression reachability tick_script)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test/${unit}_test.cpp)
      petrel_add_test(cortex_${unit}_test SOURCES test/${unit}_test.cpp
                      DEPS petrel::cortex cortex_test_nets LABELS unit)
    endif()
  endforeach()
  # Its own binary: it replaces the global operator new to count allocations.
  petrel_add_test(cortex_allocation_test SOURCES test/allocation_test.cpp
                  DEPS petrel::cortex cortex_test_nets LABELS unit)
  petrel_add_test(cortex_reachability_mcc_test SOURCES test/reachability_mcc_test.cpp
                  DEPS petrel::cortex LABELS unit TIMEOUT 300)
endif()

# The GSPN/CTMC analysis (docs/gspn.md): petrel::cortex_analysis.
add_subdirectory(analysis)

if(PETREL_BUILD_BENCH)
  add_subdirectory(bench)
endif()
