# atlas_dds: atlas's device interfaces over DDS (through petrel::comms, never
# Fast DDS directly): one robot's private device partition, which the simulated
# world serves (or a hardware node), and the follower of the world's clock.
petrel_add_library(atlas_dds
  SOURCES src/dds_devices.cpp
  PUBLIC_DEPS petrel::atlas petrel::comms)

if(PETREL_BUILD_TESTS)
  petrel_add_test(atlas_dds_devices_test SOURCES test/dds_devices_test.cpp
                  DEPS petrel::atlas_dds LABELS dds TIMEOUT 120)  # in-process DDS on loopback
endif()
