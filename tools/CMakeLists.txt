# tools: developer tools built on the libraries (each in its own folder).
add_subdirectory(graphviz)  # dot text to SVG (pnet render, petrel-view)
add_subdirectory(pnet)
add_subdirectory(board-emulator)
