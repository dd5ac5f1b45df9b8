# petrel-board-emulator: a robot's motor and kicker boards on two pseudo-terminals
# (docs/serial-protocol.md), for testing the real-robot mode without hardware.
# The firmware logic is a library of its own so that it is unit-tested on
# explicit time; the executable adds the ptys, the clock and the log.
add_library(petrel_board_emulator_core STATIC boards.cpp)
target_include_directories(petrel_board_emulator_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(petrel_board_emulator_core PUBLIC cxx_std_17)
target_link_libraries(petrel_board_emulator_core PUBLIC petrel::atlas nlohmann_json::nlohmann_json)
petrel_set_warnings(petrel_board_emulator_core)

petrel_add_executable(petrel-board-emulator SOURCES main.cpp
  DEPS petrel_board_emulator_core petrel_services_log CLI11::CLI11)

if(PETREL_BUILD_TESTS)
  petrel_add_test(board_emulator_unit_test SOURCES test/boards_test.cpp
                  DEPS petrel_board_emulator_core LABELS unit)
  # The emulator as a child process, driven through its ptys by atlas's host
  # drivers (SerialMotorBoard, SerialKickerBoard).
  petrel_add_test(board_emulator_process_test SOURCES test/board_emulator_process_test.cpp
                  DEPS petrel::atlas petrel_test_subprocess nlohmann_json::nlohmann_json
                  LABELS multiprocess TIMEOUT 120)
  add_dependencies(board_emulator_process_test petrel-board-emulator)
endif()
