# tests/nets: the team's Petri nets (cortex/nets/team, docs/nets.md).
#
# - team_nets_generated: regenerating the nets and docs/nets.md gives the committed files;
# - team_nets_test: reachability with open predicates, no tick that can cycle, and the
#   vocabulary of both manifests against the real registries (wisdom, atlas, the team);
# - team_nets_check: `pnet check` of both manifests;
# - team_net_run_<net>: `pnet run` of every net alone with its tick script in scripts/.
# - team_net_reach_<net>: `pnet reach --open-predicates` of every net, its verdict checked
#   by check_reach.py;
# - team_nets_figures: every net has its SVG in docs/figures/nets.
# The baseline opponent's nets (cortex/nets/baseline, docs/baseline.md):
# baseline_nets_generated, baseline_nets_check and baseline_net_reach_<net>
# likewise; team_nets_test covers them too.
cmake_language(DEFER CALL petrel_scale_test_timeouts)  # longer under a sanitizer
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(team_nets ${PROJECT_SOURCE_DIR}/cortex/nets/team)
set(baseline_nets ${PROJECT_SOURCE_DIR}/cortex/nets/baseline)

add_test(NAME team_nets_generated
         COMMAND ${Python3_EXECUTABLE} ${team_nets}/generate.py --check --root ${PROJECT_SOURCE_DIR})
set_tests_properties(team_nets_generated PROPERTIES LABELS unit)

petrel_add_test(team_nets_test SOURCES team_nets_test.cpp
                DEPS petrel::robot LABELS unit TIMEOUT 300)

add_test(NAME team_nets_check
         COMMAND $<TARGET_FILE:pnet> check ${team_nets}/robot.yaml ${team_nets}/keeper.yaml)
set_tests_properties(team_nets_check PROPERTIES LABELS unit FAIL_REGULAR_EXPRESSION "warning")

# Every script runs its net alone: scripts/<Net>.script, at the level below.
set(run_levels
  TacticBase:team_organizer TacticKeeper:team_organizer
  RoleAttacker:behavior_coordinator RoleDefender:behavior_coordinator
  RoleSupporter:behavior_coordinator
  RoleKeeper:behavior_coordinator FindFoulPosition:behavior_coordinator
  TakeFoul:behavior_coordinator ReceiveFoul:behavior_coordinator
  CommitmentEstablishmentStaticPass_Request:behavior_coordinator
  CommitmentEstablishmentStaticPass_Accept:behavior_coordinator
  CommitmentEstablishmentDynamicPassAttacker:behavior_coordinator
  CommitmentEstablishmentDynamicPassSupporter:behavior_coordinator
  CommitmentBreakingBC:behavior_coordinator)
file(GLOB run_scripts RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/scripts
     ${CMAKE_CURRENT_SOURCE_DIR}/scripts/*.script)
foreach(script IN LISTS run_scripts)
  string(REPLACE ".script" "" net ${script})
  string(REGEX REPLACE "_[0-9]+$" "" net_file ${net})  # Net_2.script: a second script of Net
  set(level behavior_executor)
  foreach(entry IN LISTS run_levels)
    string(REPLACE ":" ";" pair ${entry})
    list(GET pair 0 name)
    if(name STREQUAL net_file)
      list(GET pair 1 level)
    endif()
  endforeach()
  add_test(NAME team_net_run_${net}
           COMMAND $<TARGET_FILE:pnet> run ${team_nets}/${net_file}.pnml --level ${level}
                   --script ${CMAKE_CURRENT_SOURCE_DIR}/scripts/${script})
  set_tests_properties(team_net_run_${net} PROPERTIES LABELS unit)
endforeach()
foreach(manifest robot keeper)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/scripts/manifests/${manifest}.script)
    add_test(NAME team_net_run_manifest_${manifest}
             COMMAND $<TARGET_FILE:pnet> run ${team_nets}/${manifest}.yaml
                     --script ${CMAKE_CURRENT_SOURCE_DIR}/scripts/manifests/${manifest}.script)
    set_tests_properties(team_net_run_manifest_${manifest} PROPERTIES LABELS unit)
  endif()
endforeach()

# Every net has its figure in docs/figures/nets (scripts/render-nets.sh renders them).
find_program(DOT_EXECUTABLE dot)
if(DOT_EXECUTABLE)
  add_test(NAME team_nets_figures
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/render-nets.sh ${PROJECT_BINARY_DIR} --check)
  set_tests_properties(team_nets_figures PROPERTIES LABELS unit)
endif()

# `pnet reach --open-predicates` on every net: safe, complete, no dead
# transition, every place marked, deadlocks only where docs/nets.md says.
file(GLOB team_net_files ${team_nets}/*.pnml)
foreach(net_path IN LISTS team_net_files)
  get_filename_component(net ${net_path} NAME_WE)
  add_test(NAME team_net_reach_${net}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_reach.py
                   $<TARGET_FILE:pnet> ${net_path})
  set_tests_properties(team_net_reach_${net} PROPERTIES LABELS unit)
endforeach()

# The baseline opponent's nets: generated, accepted by `pnet check`, and each
# net's reachability verdict.
add_test(NAME baseline_nets_generated
         COMMAND ${Python3_EXECUTABLE} ${baseline_nets}/generate.py --check
                 --root ${PROJECT_SOURCE_DIR})
set_tests_properties(baseline_nets_generated PROPERTIES LABELS unit)
add_test(NAME baseline_nets_check
         COMMAND $<TARGET_FILE:pnet> check ${baseline_nets}/robot.yaml ${baseline_nets}/keeper.yaml)
set_tests_properties(baseline_nets_check PROPERTIES LABELS unit FAIL_REGULAR_EXPRESSION "warning")
file(GLOB baseline_net_files ${baseline_nets}/*.pnml)
foreach(net_path IN LISTS baseline_net_files)
  get_filename_component(net ${net_path} NAME_WE)
  add_test(NAME baseline_net_reach_${net}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_reach.py
                   $<TARGET_FILE:pnet> ${net_path})
  set_tests_properties(baseline_net_reach_${net} PROPERTIES LABELS unit)
endforeach()
