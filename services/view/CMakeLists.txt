# petrel-view: a match in the browser, live or recorded (docs/view.md). An
# HTTP and WebSocket server (Boost.Beast, header-only) that serves web/ and
# sends the bus's (or a recording's) samples as JSON.
find_package(Boost 1.74 REQUIRED)
# Everything but main(), for the executable and its unit test. Private.
add_library(petrel_view_core STATIC
  feed.cpp live_feed.cpp net_drawings.cpp recording_feed.cpp view_server.cpp)
target_include_directories(petrel_view_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(petrel_view_core PUBLIC cxx_std_17)
target_link_libraries(petrel_view_core
  PUBLIC petrel_services_common petrel::cortex petrel::mcap
  PRIVATE petrel_graphviz Boost::headers Threads::Threads)
petrel_set_warnings(petrel_view_core)

petrel_add_executable(petrel-view SOURCES main.cpp DEPS petrel_view_core)
target_compile_definitions(petrel-view PRIVATE
  PETREL_VIEW_WEB_DIR="${CMAKE_CURRENT_SOURCE_DIR}/web"
  PETREL_TEAM_NETS_DIR="${PROJECT_SOURCE_DIR}/cortex/nets/team")
install(DIRECTORY web/ DESTINATION ${CMAKE_INSTALL_DATADIR}/petrel/view)

if(PETREL_BUILD_TESTS)
  petrel_add_test(view_test SOURCES test/view_test.cpp DEPS petrel_view_core LABELS unit)
endif()
