# A simulated match across hosts: network namespaces for the world, the
# referee's base station, each team's base station (its Discovery Server) and
# each robot, on a "Wi-Fi" bridge dropping 10 % of the packets both ways
# (deploy/launch/multihost-match.sh, docs/deploy.md). Skipped (77) without root.
# Alone: sixteen processes, and the world must keep real time.
cmake_language(DEFER CALL petrel_scale_test_timeouts)  # longer under a sanitizer
add_test(NAME multihost_match
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/multihost-match-test.sh ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/multihost-match-logs)
set_tests_properties(multihost_match PROPERTIES LABELS multihost TIMEOUT 240
                     SKIP_RETURN_CODE 77 RUN_SERIAL TRUE RESOURCE_LOCK network_namespaces)

# The thesis' tests (deploy/launch/thesis-test.sh, docs/thesis-tests.md), a
# few seeds each (about 2.5 minutes in all): Test01 six of the twelve fouls
# (seeds 3-8: their free kick, both goal kicks and throw-ins, our corner),
# Test02 and Test03 two seeds. Alone: five robots and the world in lockstep.
# Faster than real time, but not under a sanitizer (its processes are slower).
petrel_test_time_factor(time_factor)
if(time_factor EQUAL 1)
  set(min_rtf 1)
else()
  set(min_rtf 0)
endif()
foreach(spec "test01;6;3;5;139" "test02;2;1;1;140" "test03;2;1;1;142")
  list(GET spec 0 name)
  list(GET spec 1 seeds)
  list(GET spec 2 first)
  list(GET spec 3 need)
  list(GET spec 4 domain)
  add_test(NAME thesis_${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/thesis-test-short.sh ${PROJECT_BINARY_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/thesis-${name}-logs ${domain} ${name} ${seeds}
                   ${first} ${need} ${min_rtf})
  set_tests_properties(thesis_${name} PROPERTIES LABELS "thesis;multiprocess" TIMEOUT 400
                       RUN_SERIAL TRUE)
endforeach()
