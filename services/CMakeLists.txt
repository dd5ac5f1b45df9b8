# services: the executables that wire the libraries into processes.
# One folder per service, each with its own CMakeLists.txt.
add_subdirectory(common)   # shared helpers of the services (not installed as a library)
add_subdirectory(mcap)     # petrel::mcap: MCAP recording files (no DDS; zstd, lz4)
add_subdirectory(bus)      # petrel-bus: listen, publish, relay on the bus from a shell
add_subdirectory(record)   # petrel-record, petrel-replay: the bus into MCAP files and back
add_subdirectory(refbox)   # petrel-refbox: referee scripts and the MSL RefBox on the bus
add_subdirectory(referee)  # petrel-referee: the automatic referee of simulated matches (a RefBox)
add_subdirectory(robot)    # petrel-robot: one robot of a team, one process
add_subdirectory(view)     # petrel-view: a live view of a match in the browser
if(PETREL_BUILD_SIM)
  add_subdirectory(simworld) # simworld: the MuJoCo world as a service (sim + comms)
endif()
