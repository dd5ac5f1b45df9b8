# Helpers shared by every folder: one way to declare a library, a test, a tool.

# Warnings are a private build requirement of our own targets (never exported,
# never applied to generated or third-party code).
function(petrel_set_warnings target)
  target_compile_options(${target} PRIVATE
    $<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang>:-Wall -Wextra -Wshadow=local -Wnon-virtual-dtor
        -Wold-style-cast -Woverloaded-virtual -Wimplicit-fallthrough>
    $<$<AND:$<BOOL:${PETREL_WERROR}>,$<COMPILE_LANG_AND_ID:CXX,GNU,Clang>>:-Werror>)
endfunction()

# petrel_add_library(<name> SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# Declares petrel_<name> with the alias petrel::<name>, a public include directory
# <folder>/include and an install/export rule.
function(petrel_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  set(target petrel_${name})
  add_library(${target} ${ARG_SOURCES})
  add_library(petrel::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME petrel_${name})
  target_compile_features(${target} PUBLIC cxx_std_17)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  petrel_set_warnings(${target})
  install(TARGETS ${target} EXPORT petrelTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()

# petrel_add_executable(<name> SOURCES ... [DEPS ...] [NO_INSTALL])
function(petrel_add_executable name)
  cmake_parse_arguments(ARG "NO_INSTALL" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_compile_features(${name} PRIVATE cxx_std_17)
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  petrel_set_warnings(${name})
  if(NOT ARG_NO_INSTALL)
    install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
endfunction()

# petrel_add_test(<name> SOURCES ... [DEPS ...] LABELS <label> [TIMEOUT s] [RESOURCE_LOCK ...])
# One GoogleTest binary; every TEST in it becomes a CTest test.
function(petrel_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;DEPS;LABELS;RESOURCE_LOCK" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  petrel_test_time_factor(factor)
  math(EXPR ARG_TIMEOUT "${ARG_TIMEOUT} * ${factor}")
  add_executable(${name} ${ARG_SOURCES})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin/tests)
  target_compile_features(${name} PRIVATE cxx_std_17)
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gmock GTest::gtest_main)
  petrel_set_warnings(${name})
  target_compile_definitions(${name} PRIVATE
    PETREL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PETREL_BINARY_DIR="${PROJECT_BINARY_DIR}"
    PETREL_BIN_DIR="${PROJECT_BINARY_DIR}/bin")
  # One label per test binary (a list would not survive gtest_discover_tests):
  # unit, dds (in-process DDS), multiprocess, sim, scenario.
  list(LENGTH ARG_LABELS n_labels)
  if(NOT n_labels EQUAL 1)
    message(FATAL_ERROR "petrel_add_test(${name}): give exactly one LABEL")
  endif()
  set(props TIMEOUT ${ARG_TIMEOUT} LABELS ${ARG_LABELS})
  if(ARG_RESOURCE_LOCK)
    list(APPEND props RESOURCE_LOCK "${ARG_RESOURCE_LOCK}")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${props})
endfunction()

# Under a sanitizer every program runs several times slower (docs/hardening.md:
# ASan about 3x, TSan about 5-10x), so the tests' time limits grow with it.
function(petrel_test_time_factor out)
  if(PETREL_SANITIZE STREQUAL "address")
    set(${out} 4 PARENT_SCOPE)
  elseif(PETREL_SANITIZE STREQUAL "thread")
    set(${out} 8 PARENT_SCOPE)
  else()
    set(${out} 1 PARENT_SCOPE)
  endif()
endfunction()

# petrel_scale_test_timeouts(): multiplies the TIMEOUT of every test that
# add_test declared in the current directory by petrel_test_time_factor. A
# directory with such tests schedules it at its top with
# `cmake_language(DEFER CALL petrel_scale_test_timeouts)` (CMake 3.25 cannot set
# another directory's test properties); the GoogleTest tests scale in
# petrel_add_test.
function(petrel_scale_test_timeouts)
  petrel_test_time_factor(factor)
  if(factor EQUAL 1)
    return()
  endif()
  get_property(tests DIRECTORY PROPERTY TESTS)
  foreach(test IN LISTS tests)
    get_test_property(${test} TIMEOUT timeout)
    if(timeout)
      math(EXPR timeout "${timeout} * ${factor}")
      set_tests_properties(${test} PROPERTIES TIMEOUT ${timeout})
    endif()
  endforeach()
endfunction()
