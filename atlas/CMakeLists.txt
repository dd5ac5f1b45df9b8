# atlas: the robot's device, sensor and action layer. Device interfaces with the
# real drivers (serial boards, OpenCV VideoCapture), omni kinematics (Eigen),
# vision (OpenCV), fusion, navigation, the body, and every primitive action as
# a cortex::PrimitiveAction (so atlas links the decision engine, never its
# analysis). No DDS: the DDS drivers of the same interfaces are
# petrel::atlas_dds (dds/).
petrel_add_library(atlas
  SOURCES
    src/action.cpp
    src/action_context.cpp
    src/action_host.cpp
    src/actions/action_helpers.cpp
    src/actions/attack_actions.cpp
    src/actions/ball_actions.cpp
    src/actions/defend_actions.cpp
    src/actions/register_all.cpp
    src/actions/set_piece_actions.cpp
    src/ball_filter.cpp
    src/body.cpp
    src/camera_model.cpp
    src/cooperative_ball.cpp
    src/field_line_model.cpp
    src/fisheye_camera_model.cpp
    src/navigator.cpp
    src/odometry.cpp
    src/omni_kinematics.cpp
    src/range_calibration.cpp
    src/self_localization.cpp
    src/serial_boards.cpp
    src/serial_port.cpp
    src/serial_protocol.cpp
    src/set_piece_positions.cpp
    src/video_capture_camera.cpp
    src/vision.cpp
  PUBLIC_DEPS petrel::cortex petrel::wisdom Eigen3::Eigen
  PRIVATE_DEPS opencv_core opencv_imgproc opencv_videoio)

if(PETREL_BUILD_TESTS)
  file(GLOB _atlas_tests RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/test
       ${CMAKE_CURRENT_SOURCE_DIR}/test/*_test.cpp)
  foreach(f ${_atlas_tests})
    string(REPLACE "_test.cpp" "" t ${f})
    petrel_add_test(atlas_${t}_test SOURCES test/${t}_test.cpp
                    DEPS petrel::atlas opencv_core opencv_imgproc opencv_videoio
                    LABELS unit TIMEOUT 120)
  endforeach()
endif()

add_subdirectory(dds)
