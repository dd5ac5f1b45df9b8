# Petrel: Petri-net decision making for teams of robots that talk over DDS.
cmake_minimum_required(VERSION 3.22)
project(petrel VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Petri-net behaviours for cooperating robots over DDS")

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(PetrelHelpers)

option(PETREL_BUILD_TESTS "Build the unit, multi-process and scenario tests." ${PROJECT_IS_TOP_LEVEL})
option(PETREL_BUILD_BENCH "Build the benchmarks under bench/." ${PROJECT_IS_TOP_LEVEL})
option(PETREL_WERROR "Treat compiler warnings as errors (on in CI)." OFF)
option(PETREL_BUILD_SIM "Build the MuJoCo world (sim/) and the simulator service." ON)
option(PETREL_FUZZ "Build only the libFuzzer targets of tests/fuzz (clang; ASan + UBSan)." OFF)
set(PETREL_SANITIZE "" CACHE STRING
    "Instrument every target: 'address' (ASan + UBSan) or 'thread' (TSan); scripts/sanitize.sh")
set_property(CACHE PETREL_SANITIZE PROPERTY STRINGS "" address thread)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# Every executable lands in <build>/bin, every library in <build>/lib.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Third-party packages, all from Debian 12 (see scripts/install-deps.sh).
find_package(Threads REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)
find_package(OpenSSL 3 REQUIRED)  # comms checks DDS Security's files
find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc videoio)
find_package(CLI11 CONFIG REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(yaml-cpp REQUIRED)
if(PETREL_BUILD_SIM)
  find_package(mujoco 2.2.2 REQUIRED)
endif()
find_program(FASTDDSGEN_EXECUTABLE fastddsgen REQUIRED)

if(PETREL_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(PETREL_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

# A sanitizer build (scripts/sanitize.sh, docs/hardening.md): our code and the
# tests are instrumented; the Debian libraries (Fast DDS, MuJoCo, OpenCV) are not.
if(PETREL_SANITIZE STREQUAL "address")
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
elseif(PETREL_SANITIZE STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
elseif(NOT PETREL_SANITIZE STREQUAL "")
  message(FATAL_ERROR "PETREL_SANITIZE is '${PETREL_SANITIZE}'; expected address, thread or empty")
endif()

if(PETREL_FUZZ)
  # A build of its own (tests/fuzz/run.sh): every library instrumented for
  # libFuzzer, ASan and UBSan; only what the fuzz targets link is configured.
  include(tests/fuzz/FuzzBuild.cmake)
  return()
endif()

# Libraries, in dependency order: each only links the ones above it.
add_subdirectory(wisdom)   # world model + predicates; no DDS, MuJoCo or OpenCV
add_subdirectory(cortex)   # Petri net engine, and its GSPN/CTMC analysis (cortex/analysis)
add_subdirectory(idl)      # fastddsgen-generated topic types (private to comms)
add_subdirectory(comms)    # the only library that sees Fast DDS
add_subdirectory(atlas)    # devices, sensors, fusion, vision, navigation, actions
if(PETREL_BUILD_SIM)
  add_subdirectory(sim)    # the MuJoCo world
endif()
add_subdirectory(services) # executables that wire the libraries together
add_subdirectory(tools)    # developer tools (pnet, ...)

if(PETREL_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(PETREL_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# Install and export once, at the top level.
install(EXPORT petrelTargets
        NAMESPACE petrel::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/petrel)
export(EXPORT petrelTargets NAMESPACE petrel::
       FILE ${PROJECT_BINARY_DIR}/petrelTargets.cmake)
configure_package_config_file(cmake/petrelConfig.cmake.in
        ${PROJECT_BINARY_DIR}/petrelConfig.cmake
        INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/petrel)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/petrelConfigVersion.cmake
        COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/petrelConfig.cmake
              ${PROJECT_BINARY_DIR}/petrelConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/petrel)
install(DIRECTORY deploy/ DESTINATION ${CMAKE_INSTALL_DATADIR}/petrel/deploy
        USE_SOURCE_PERMISSIONS)
