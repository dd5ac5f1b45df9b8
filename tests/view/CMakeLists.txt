# tests/view: petrel-view in headless Chromium on a short simulated match
# (simworld, two petrel-robot --sim a team, the referee box, petrel-record;
# domain 136 over shared memory), then on the match's recording. Skipped (77)
# without chromium, node or tests/js/node_modules/puppeteer-core
# (cd tests/js && npm ci). The executables are built with their targets:
# petrel-view simworld petrel-robot petrel-refbox petrel-record.
cmake_language(DEFER CALL petrel_scale_test_timeouts)  # longer under a sanitizer
add_test(NAME view_in_browser
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/view-test.sh ${PROJECT_BINARY_DIR} 136
                 ${CMAKE_CURRENT_BINARY_DIR}/view-screenshot.png)
set_tests_properties(view_in_browser PROPERTIES LABELS multiprocess TIMEOUT 120
                     SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)  # six processes and a browser

# petrel-view --mcap in headless Chromium on a 10 s recording in JSON
# (view_write_recording): play, speed, seek, pause, the marking.
petrel_add_executable(view_write_recording SOURCES write_recording.cpp
                      DEPS petrel::mcap petrel_services_common NO_INSTALL)
set_target_properties(view_write_recording PROPERTIES
                      RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin/tests)
add_test(NAME view_recording_in_browser
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/view-recording-test.sh ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/view-recording-screenshot.png)
set_tests_properties(view_recording_in_browser PROPERTIES LABELS multiprocess TIMEOUT 60
                     SKIP_RETURN_CODE 77)
