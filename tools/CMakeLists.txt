# tools: developer tools built on the libraries (each in its own folder).
add_subdirectory(pnet)
add_subdirectory(board-emulator)
