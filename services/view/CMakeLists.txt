# petrel-view: a live view of a match in the browser (docs/view.md). An HTTP
# and WebSocket server (Boost.Beast, header-only) that serves web/ and sends
# the bus's (or a recording's) samples as JSON.
find_package(Boost 1.74 REQUIRED)
petrel_add_executable(petrel-view
  SOURCES main.cpp feed.cpp live_feed.cpp net_drawings.cpp recording_feed.cpp view_server.cpp
  DEPS petrel_services_common petrel::cortex petrel::mcap petrel_graphviz Boost::headers
       Threads::Threads)
target_compile_definitions(petrel-view PRIVATE
  PETREL_VIEW_WEB_DIR="${CMAKE_CURRENT_SOURCE_DIR}/web"
  PETREL_TEAM_NETS_DIR="${PROJECT_SOURCE_DIR}/cortex/nets/team")
install(DIRECTORY web/ DESTINATION ${CMAKE_INSTALL_DATADIR}/petrel/view)
