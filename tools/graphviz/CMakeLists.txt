# petrel_graphviz: dot text to SVG through Graphviz's `dot`, the one place
# that runs it (pnet render, petrel-view's net drawings). Private, not installed.
add_library(petrel_graphviz STATIC dot_svg.cpp)
target_include_directories(petrel_graphviz PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(petrel_graphviz PUBLIC cxx_std_17)
petrel_set_warnings(petrel_graphviz)
