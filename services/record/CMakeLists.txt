# petrel-record and petrel-replay: the bus into MCAP files and back
# (docs/recording.md). recording_writer.* is the one mapping of DDS samples
# onto MCAP records, shared by both and by the view.
add_library(petrel_record_core STATIC recording_writer.cpp)
target_include_directories(petrel_record_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(petrel_record_core PUBLIC cxx_std_17)
target_link_libraries(petrel_record_core PUBLIC petrel::comms petrel::mcap)
petrel_set_warnings(petrel_record_core)

petrel_add_executable(petrel-record SOURCES petrel_record.cpp
                      DEPS petrel_record_core petrel_services_common)
petrel_add_executable(petrel-replay SOURCES petrel_replay.cpp
                      DEPS petrel_record_core petrel_services_common)
