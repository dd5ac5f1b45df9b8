# petrel_refbox_core: the MSL RefBox protocol (include/petrel/refbox: framing,
# command frames, the worldstate uplink) and referee scripts. services/referee
# (the automatic referee, a box) links it too.
add_library(petrel_refbox_core STATIC protocol.cpp worldstate.cpp referee_script.cpp)
target_include_directories(petrel_refbox_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                                     ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(petrel_refbox_core PUBLIC cxx_std_17)
target_link_libraries(petrel_refbox_core PUBLIC petrel::wisdom nlohmann_json::nlohmann_json
                      PRIVATE petrel::atlas)
petrel_set_warnings(petrel_refbox_core)

petrel_add_executable(petrel-refbox SOURCES main.cpp DEPS petrel_refbox_core petrel_services_common)

if(PETREL_BUILD_TESTS)
  petrel_add_test(refbox_protocol_test SOURCES test/protocol_test.cpp test/worldstate_test.cpp
                  DEPS petrel_refbox_core LABELS unit)
endif()
