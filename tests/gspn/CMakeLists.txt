# tests/gspn: the calibration of the GSPN models from recordings (docs/measurements-gspn.md).
# gspn_calibrate: scripts/calibrate-gspn.py on a real excerpt of a simulated match
# (data/: `petrel-record --dump` of NetState, GroundTruth and Commitment, 10.5 s with
# three short dynamic passes), pass-curve.py on its result, and the calibrated
# Case 2 overrides accepted by pnet.
cmake_language(DEFER CALL petrel_scale_test_timeouts)  # longer under a sanitizer
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME gspn_calibrate
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/calibrate_test.py
                 --root ${PROJECT_SOURCE_DIR} --pnet $<TARGET_FILE:pnet>)
set_tests_properties(gspn_calibrate PROPERTIES LABELS unit TIMEOUT 120)
