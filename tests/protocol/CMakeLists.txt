# tests/protocol: the commitment protocol proven by exhaustive check
# (docs/protocol-model-check.md).
#
# - protocol_model_check: the static pass of the committed nets, two robots, a
#   lossy channel and timers: (a) no deadlock but the designed ends, (b) no
#   one-sided relational behaviour once the timers have fired, (c) without loss
#   both commit or neither;
# - protocol_model_check_catches_one_sided: the same check of a deliberately
#   broken receiver (it ignores the taker's STOPPED in BehaviorFoulReceiver) must
#   fail, and on (b).
cmake_language(DEFER CALL petrel_scale_test_timeouts)  # longer under a sanitizer
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(model_check ${CMAKE_CURRENT_SOURCE_DIR}/model-check.sh)

add_test(NAME protocol_model_check COMMAND ${model_check} ${PROJECT_BINARY_DIR})
set_tests_properties(protocol_model_check PROPERTIES LABELS unit TIMEOUT 600
                     ENVIRONMENT "PNET=$<TARGET_FILE:pnet>;PYTHON=${Python3_EXECUTABLE}")

# The exit status is echoed so that the output shows it: the test passes only on
# a failed (b) and exit status 1.
set(broken --compositions lossy --drop ReceiveFoul:event.PartnerStoppedCommitment
           --drop ReceiveFoul:T5)
string(REPLACE ";" " " broken "${broken}")
add_test(NAME protocol_model_check_catches_one_sided
         COMMAND sh -c "\"$0\" \"$1\" ${broken}; echo \"exit status $?\""
                 ${model_check} ${PROJECT_BINARY_DIR}/broken)
set_tests_properties(protocol_model_check_catches_one_sided PROPERTIES LABELS unit TIMEOUT 300
                     ENVIRONMENT "PNET=$<TARGET_FILE:pnet>;PYTHON=${Python3_EXECUTABLE}"
                     PASS_REGULAR_EXPRESSION "\"one_sided_reachable\":true.*exit status 1"
                     FAIL_REGULAR_EXPRESSION "exit status [02]")
