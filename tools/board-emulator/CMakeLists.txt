# petrel-board-emulator: a robot's motor and kicker boards on two pseudo-terminals
# (docs/serial-protocol.md), for testing the real-robot mode without hardware.
# The firmware logic is a library of its own so that it is unit-tested on
# explicit time; the executable adds the ptys, the clock and the log.
add_library(petrel_board_emulator_core STATIC boards.cpp)
target_include_directories(petrel_board_emulator_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(petrel_board_emulator_core PUBLIC cxx_std_17)
target_link_libraries(petrel_board_emulator_core PUBLIC petrel::atlas nlohmann_json::nlohmann_json)
petrel_set_warnings(petrel_board_emulator_core)

if(PETREL_BUILD_TESTS)
  petrel_add_test(board_emulator_unit_test SOURCES test/boards_test.cpp
                  DEPS petrel_board_emulator_core LABELS unit)
endif()
