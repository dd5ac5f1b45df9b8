petrel_add_test(refbox_test SOURCES refbox_test.cpp
                DEPS petrel_refbox_core petrel::comms petrel_test_support LABELS multiprocess)
add_dependencies(refbox_test petrel-refbox)

# petrel-record / petrel-replay on a simulated match (domains 23-25); the
# match's processes want the machine's cores: one test at a time.
if(PETREL_BUILD_SIM)
  petrel_add_test(record_replay_test SOURCES record_replay_test.cpp
                  DEPS petrel::mcap petrel_test_subprocess nlohmann_json::nlohmann_json
                  LABELS multiprocess TIMEOUT 240 RESOURCE_LOCK sim_match)
  add_dependencies(record_replay_test petrel-record petrel-replay simworld petrel-robot
                   petrel-refbox)
endif()

# petrel-referee on an empty simulated world over real TCP (domain 30).
if(PETREL_BUILD_SIM)
  petrel_add_test(referee_process_test SOURCES referee_process_test.cpp
                  DEPS petrel_refbox_core petrel::comms petrel_test_subprocess
                       nlohmann_json::nlohmann_json
                  LABELS multiprocess TIMEOUT 180)
  add_dependencies(referee_process_test petrel-referee simworld)
endif()

# DDS Security (docs/security.md, domains 55-57): the PKI made by
# deploy/security/make-pki.sh, petrel-bus with and without credentials, and a
# secured simulated match.
if(PETREL_BUILD_SIM)
  petrel_add_test(security_test SOURCES security_test.cpp
                  DEPS petrel_test_subprocess nlohmann_json::nlohmann_json
                  LABELS security TIMEOUT 240 RESOURCE_LOCK sim_match)
  add_dependencies(security_test petrel-bus simworld petrel-robot petrel-refbox)
endif()
