# simworld: the MuJoCo world as a service on the bus (sim + comms). The world
# server is a library too, for the multi-robot tests and benchmarks; the
# benchmark mode links atlas only to run vision on the rendered frames.
add_library(petrel_simworld_server STATIC world_server.cpp team_frame.cpp start_poses.cpp)
target_include_directories(petrel_simworld_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(petrel_simworld_server PUBLIC cxx_std_17)
target_link_libraries(petrel_simworld_server PUBLIC petrel::sim petrel::comms PRIVATE spdlog::spdlog)
petrel_set_warnings(petrel_simworld_server)

# The sim's spec as atlas needs it (no DDS).
add_library(petrel_simworld_atlas STATIC sim_to_atlas.cpp)
target_include_directories(petrel_simworld_atlas PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(petrel_simworld_atlas PUBLIC petrel::sim petrel::atlas)
petrel_set_warnings(petrel_simworld_atlas)

# The world and whole robots in one process, in lockstep (tests, benchmarks).
add_library(petrel_simworld_harness STATIC lockstep_harness.cpp)
target_link_libraries(petrel_simworld_harness PUBLIC petrel_simworld_server petrel_simworld_atlas
                      petrel::atlas_dds petrel::robot)
petrel_set_warnings(petrel_simworld_harness)

petrel_add_executable(simworld SOURCES main.cpp
  DEPS petrel_simworld_server petrel_simworld_atlas petrel_services_common CLI11::CLI11 nlohmann_json::nlohmann_json spdlog::spdlog)

# Localization and ball-tracking error of a robot driving for a minute.
petrel_add_executable(sim_drive_bench SOURCES drive_bench.cpp NO_INSTALL
  DEPS petrel_simworld_harness petrel_services_log CLI11::CLI11 nlohmann_json::nlohmann_json)

# A robot's rendered camera as an MJPG AVI, to stand in for a camera read
# through OpenCV VideoCapture (atlas::VideoCaptureCamera) in the real mode.
petrel_add_executable(sim-camera-video SOURCES sim_camera_video.cpp
  DEPS petrel::sim petrel_services_log opencv_core opencv_imgproc opencv_videoio CLI11::CLI11
       nlohmann_json::nlohmann_json)
