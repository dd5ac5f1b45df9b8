# Multi-process tests of the team bus. They start bin/petrel-bus (and
# `fastdds discovery`), so they depend on it being built.
petrel_add_test(bus_processes_test SOURCES bus_processes_test.cpp
                DEPS petrel::comms petrel_test_support petrel_services_common
                LABELS multiprocess TIMEOUT 180)
add_dependencies(bus_processes_test petrel-bus)

petrel_add_test(lossy_link_test SOURCES lossy_link_test.cpp DEPS petrel_test_support
                LABELS multiprocess TIMEOUT 240 RESOURCE_LOCK network_namespaces)
add_dependencies(lossy_link_test petrel-bus)

petrel_add_test(team_lab_test SOURCES team_lab_test.cpp DEPS petrel_test_support
                LABELS multiprocess TIMEOUT 300 RESOURCE_LOCK network_namespaces)
add_dependencies(team_lab_test petrel-bus)
