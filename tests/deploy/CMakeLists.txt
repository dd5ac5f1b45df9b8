# A simulated match across hosts: network namespaces for the world, the
# referee's base station, each team's base station (its Discovery Server) and
# each robot, on a "Wi-Fi" bridge dropping 10 % of the packets both ways
# (deploy/launch/multihost-match.sh, docs/deploy.md). Skipped (77) without root.
# Alone: sixteen processes, and the world must keep real time.
add_test(NAME multihost_match
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/multihost-match-test.sh ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/multihost-match-logs)
set_tests_properties(multihost_match PROPERTIES LABELS multihost TIMEOUT 240
                     SKIP_RETURN_CODE 77 RUN_SERIAL TRUE RESOURCE_LOCK network_namespaces)
