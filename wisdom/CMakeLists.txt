# wisdom: the world model a robot decides from, and the message types of the team.
# Depends on nothing but the standard library and Eigen: no DDS, MuJoCo or OpenCV.
petrel_add_library(wisdom
  SOURCES
    src/clock.cpp
    src/messages.cpp
    src/referee_state.cpp
    src/commitment.cpp
    src/world_model.cpp
    src/positions.cpp
    src/roles.cpp
    src/predicate_helpers.cpp
    src/predicates_roles.cpp
    src/predicates_set_pieces.cpp
    src/predicates_ball.cpp
    src/predicates_positions.cpp
    src/pass_choice.cpp
    src/predicates_pass.cpp
    src/predicates_commitment.cpp
    src/predicate_table.cpp
  PUBLIC_DEPS Threads::Threads)

if(PETREL_BUILD_TESTS)
  petrel_add_test(wisdom_messages_test SOURCES test/messages_test.cpp DEPS petrel::wisdom
                  LABELS unit)
  # One binary per unit, named after the source it tests.
  foreach(unit IN ITEMS referee_state commitment commitment_scenario world_model hysteresis
                        predicates_roles predicates_set_pieces predicates_ball
                        predicates_positions predicates_pass predicates_commitment pass_choice
                        predicate_table)
    petrel_add_test(wisdom_${unit}_test SOURCES test/${unit}_test.cpp DEPS petrel::wisdom
                    LABELS unit)
  endforeach()
endif()
