# Whole robots (atlas) against the MuJoCo world (simworld) over real DDS on
# loopback, in lockstep on the sim clock; and simworld as a separate process.
# Each test uses its own DDS domain (110-129) so parallel tests never meet.
cmake_language(DEFER CALL petrel_scale_test_timeouts)  # longer under a sanitizer
foreach(t actions_in_sim set_pieces_in_sim vision)
  petrel_add_test(sim_${t}_test SOURCES ${t}_test.cpp DEPS petrel_simworld_harness
                  LABELS sim TIMEOUT 300)
endforeach()
petrel_add_test(sim_simworld_process_test SOURCES simworld_process_test.cpp
                DEPS petrel::atlas_dds LABELS multiprocess TIMEOUT 120)
add_dependencies(sim_simworld_process_test simworld)
# sim-camera-video's file read back through VideoCaptureCamera and atlas vision.
petrel_add_test(sim_camera_video_test SOURCES sim_camera_video_test.cpp
                DEPS petrel_simworld_atlas petrel_test_subprocess nlohmann_json::nlohmann_json
                LABELS sim TIMEOUT 300)
add_dependencies(sim_camera_video_test sim-camera-video)

# The main demo, short: simworld, three petrel-robot --sim processes per team,
# the automatic referee (two halves of 10 s) and the bridge to it, each its own
# process, on domain 135; paced to real time without the lockstep gate (the
# pacing of simworld --rtf 1).
add_test(NAME sim_match_processes
         COMMAND ${PROJECT_SOURCE_DIR}/deploy/launch/sim-match.sh ${PROJECT_BINARY_DIR} 135 3 10)
set_tests_properties(sim_match_processes PROPERTIES LABELS multiprocess TIMEOUT 300
                     ENVIRONMENT "PETREL_RTF=1;PETREL_LOCKSTEP=0"
                     RUN_SERIAL TRUE)  # eight processes: alone, so the world keeps real time
# The same as fast as the machine allows (simworld --rtf 0 --lockstep), three a
# team, domain 138: every robot keeps 50 ticks per sim second.
add_test(NAME sim_match_lockstep
         COMMAND ${PROJECT_SOURCE_DIR}/tests/sim/lockstep_match_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(sim_match_lockstep PROPERTIES LABELS multiprocess TIMEOUT 300
                     RUN_SERIAL TRUE)

# A short series against the baseline opponent (deploy/launch/match_series.py,
# docs/baseline.md): two 3 v 3 matches, domain 143.
add_test(NAME sim_match_series_baseline
         COMMAND ${PROJECT_SOURCE_DIR}/tests/sim/match_series_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(sim_match_series_baseline PROPERTIES LABELS multiprocess TIMEOUT 300
                     RUN_SERIAL TRUE)

# petrel-robot's real mode on a robot file: the board emulator's ptys, a video
# rendered by the sim's camera model, the referee box over DDS (domain 141);
# and bad samples from a raw writer, which the robot drops and plays on (144).
petrel_add_test(real_robot_mode_test SOURCES real_robot_mode_test.cpp
                DEPS petrel_test_support nlohmann_json::nlohmann_json LABELS multiprocess
                TIMEOUT 180)
add_dependencies(real_robot_mode_test petrel-robot petrel-board-emulator petrel-refbox
                 sim-camera-video petrel-bus)

# simworld --start-poses: a file's placements, and its bad lines refused by file:line.
add_test(NAME simworld_start_poses
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/start_poses_test.sh ${PROJECT_BINARY_DIR}/bin)
set_tests_properties(simworld_start_poses PROPERTIES LABELS sim TIMEOUT 60)
