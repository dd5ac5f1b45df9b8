# tests/view: petrel-view in headless Chromium on a short simulated match
# (simworld, two petrel-robot --sim a team, the referee box; domain 136 over
# shared memory). Skipped (77) without chromium, node or
# tests/js/node_modules/puppeteer-core (cd tests/js && npm install).
add_test(NAME view_in_browser
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/view-test.sh ${PROJECT_BINARY_DIR} 136
                 ${CMAKE_CURRENT_BINARY_DIR}/view-screenshot.png)
set_tests_properties(view_in_browser PROPERTIES LABELS multiprocess TIMEOUT 120
                     SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)  # six processes and a browser
