# bench: benchmarks that span components (each component's own live in <component>/bench).
add_subdirectory(comms)    # comms_latency: team bus vs raw Fast DDS
add_subdirectory(robot)    # robot_reaction_bench: STOP and the handshake over DDS
add_subdirectory(record)   # record_bench: petrel-record keeps every sample
