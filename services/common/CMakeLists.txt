# Helpers shared by the services: JSON of every message, the bus options.
# A private static library of the executables; not installed.

# The one logging setup (spdlog on stderr, --log-level) and progress lines, of
# every executable, the tools and benches too: no DDS in it.
add_library(petrel_services_log STATIC src/log.cpp)
target_include_directories(petrel_services_log PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(petrel_services_log PUBLIC cxx_std_17)
target_link_libraries(petrel_services_log PUBLIC spdlog::spdlog CLI11::CLI11)
petrel_set_warnings(petrel_services_log)

add_library(petrel_services_common STATIC src/bus_options.cpp src/message_json.cpp
            src/shutdown_signal.cpp)
target_include_directories(petrel_services_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(petrel_services_common PUBLIC cxx_std_17)
target_link_libraries(petrel_services_common PUBLIC petrel::comms petrel_services_log
                      nlohmann_json::nlohmann_json CLI11::CLI11)
petrel_set_warnings(petrel_services_common)

if(PETREL_BUILD_TESTS)
  petrel_add_test(services_message_json_test SOURCES test/message_json_test.cpp
                  DEPS petrel_services_common petrel_test_support LABELS unit)
  petrel_add_test(services_log_test SOURCES test/log_test.cpp DEPS petrel_services_log
                  LABELS unit)
endif()
