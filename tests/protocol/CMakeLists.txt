# tests/protocol: the commitment protocol proven by exhaustive check
# (docs/protocol-model-check.md).
#
# - protocol_model_check: the static pass of the committed nets, two robots, a
#   lossy channel and timers: (a) no deadlock but the designed ends, (b) no
#   one-sided relational behaviour once the timers have fired, (c) without loss
#   both commit or neither;
# - protocol_model_check_catches_one_sided: the same check of a deliberately
#   broken receiver (it ignores the taker's STOPPED in BehaviorFoulReceiver) must
#   fail, and on (b);
# - protocol_model_check_three_robots: the static pass with a fallback receiver
#   (R1 and two receivers), the lossless composition: (a), (c) and the pass to
#   the fallback reachable; complete, about 12 million states, 2-3 minutes,
#   2.5 GB. The lossy composition of three robots (bounded: no referee STOP, no
#   WorldInfo outage, ordered channels) takes about 8 minutes and 4.6 GB, so it
#   is not run here: its command is in the docs;
# - protocol_model_check_three_catches_no_relay: without R1 passing a partner's
#   STOPPED on to the other partner (a deliberately broken wisdom) the lossless
#   composition of three robots must fail on (a); the first million states
#   (breadth first) already hold both deadlocks it has, so the search stops there;
# - protocol_model_check_reductions: the reductions the three-robot compositions
#   need (--reduce) leave the two-robot compositions' ends as they are.
cmake_language(DEFER CALL petrel_scale_test_timeouts)  # longer under a sanitizer
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(model_check ${CMAKE_CURRENT_SOURCE_DIR}/model-check.sh)
set(model_check_env "PNET=$<TARGET_FILE:pnet>;PYTHON=${Python3_EXECUTABLE}")

add_test(NAME protocol_model_check COMMAND ${model_check} ${PROJECT_BINARY_DIR})
set_tests_properties(protocol_model_check PROPERTIES LABELS unit TIMEOUT 600
                     ENVIRONMENT "${model_check_env}")

# The exit status is echoed so that the output shows it: the test passes only on
# a failed (b) and exit status 1.
set(broken --compositions lossy --drop ReceiveFoul:event.PartnerStoppedCommitment
           --drop ReceiveFoul:T5)
string(REPLACE ";" " " broken "${broken}")
add_test(NAME protocol_model_check_catches_one_sided
         COMMAND sh -c "\"$0\" \"$1\" ${broken}; echo \"exit status $?\""
                 ${model_check} ${PROJECT_BINARY_DIR}/broken)
set_tests_properties(protocol_model_check_catches_one_sided PROPERTIES LABELS unit TIMEOUT 300
                     ENVIRONMENT "${model_check_env}"
                     PASS_REGULAR_EXPRESSION "\"one_sided_reachable\":true.*exit status 1"
                     FAIL_REGULAR_EXPRESSION "exit status [02]")

add_test(NAME protocol_model_check_three_robots
         COMMAND ${model_check} ${PROJECT_BINARY_DIR}/three --receivers 2 --compositions noloss)
set_tests_properties(protocol_model_check_three_robots PROPERTIES LABELS unit TIMEOUT 900
                     ENVIRONMENT "${model_check_env}")

set(no_relay --receivers 2 --compositions noloss --no-relay --max-states 1000000)
string(REPLACE ";" " " no_relay "${no_relay}")
add_test(NAME protocol_model_check_three_catches_no_relay
         COMMAND sh -c "\"$0\" \"$1\" ${no_relay}; echo \"exit status $?\""
                 ${model_check} ${PROJECT_BINARY_DIR}/three-broken)
set_tests_properties(protocol_model_check_three_catches_no_relay PROPERTIES LABELS unit
                     TIMEOUT 300 ENVIRONMENT "${model_check_env}"
                     PASS_REGULAR_EXPRESSION "model check: \\(a\\) noloss.*exit status 1"
                     FAIL_REGULAR_EXPRESSION "exit status [02]")

add_test(NAME protocol_model_check_reductions
         COMMAND ${model_check} ${PROJECT_BINARY_DIR}/reductions --check-reduce)
set_tests_properties(protocol_model_check_reductions PROPERTIES LABELS unit TIMEOUT 300
                     ENVIRONMENT "${model_check_env}")
