# comms: the team bus. The only library that includes Fast DDS; its public
# headers show plain C++ types only, and the generated topic types stay private.
petrel_add_library(comms
  SOURCES
    src/conversions.cpp
    src/endpoints.cpp
    src/fault_injection.cpp
    src/participant.cpp
    src/qos.cpp
    src/recording.cpp
    src/security.cpp
    src/team_bus.cpp
    src/topics.cpp
  PUBLIC_DEPS petrel::wisdom
  PRIVATE_DEPS petrel_idl fastrtps fastcdr OpenSSL::Crypto)

if(PETREL_BUILD_TESTS)
  petrel_add_test(comms_fault_injection_test SOURCES test/fault_injection_test.cpp
                  DEPS petrel::comms LABELS unit)
  # conversions.h is private to comms: the test includes comms/src and the
  # generated types.
  petrel_add_test(comms_conversions_test SOURCES test/conversions_test.cpp
                  DEPS petrel::comms petrel_idl fastrtps fastcdr petrel_test_support LABELS unit)
  target_include_directories(comms_conversions_test PRIVATE src)
  petrel_add_test(comms_rejected_samples_test SOURCES test/rejected_samples_test.cpp
                  DEPS petrel::comms petrel_idl fastrtps fastcdr petrel_test_support LABELS dds
                  TIMEOUT 120)
  target_include_directories(comms_rejected_samples_test PRIVATE src)
  petrel_add_test(comms_decode_cdr_test SOURCES test/decode_cdr_test.cpp
                  DEPS petrel::comms LABELS unit)
  petrel_add_test(comms_participant_test SOURCES test/participant_test.cpp
                  DEPS petrel::comms petrel_test_support LABELS dds TIMEOUT 120)
endif()
