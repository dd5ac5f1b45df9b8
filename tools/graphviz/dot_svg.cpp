#include "petrel/tools/dot_svg.h"

#include <unistd.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace petrel::tools {

std::string DotToSvg(std::string_view dot_text) {
  char path[] = "/tmp/petrel-dot-XXXXXX";
  const int fd = mkstemp(path);
  if (fd < 0) throw std::runtime_error("cannot create a temporary file for dot");
  {
    std::ofstream out(path);
    out << dot_text;
  }
  close(fd);
  const std::string command = std::string("dot -Tsvg '") + path + "' 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) {
    std::remove(path);
    throw std::runtime_error("cannot run dot (is Graphviz installed?)");
  }
  std::string svg;
  std::array<char, 4096> buffer;
  std::size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) svg.append(buffer.data(), n);
  const int status = pclose(pipe);
  std::remove(path);
  if (status != 0) throw std::runtime_error("dot failed: " + svg);
  return svg;
}

}  // namespace petrel::tools
