#pragma once
/// @file
/// Graphviz drawings as SVG: the one place that runs `dot -Tsvg`.

#include <string>
#include <string_view>

namespace petrel::tools {

/// The SVG that `dot -Tsvg` makes of @p dot_text (Graphviz must be on PATH).
/// Each node of the drawing is a `<g class="node">` whose `<title>` is the
/// node's name in @p dot_text. Safe to call from several threads at once.
/// @throws std::runtime_error if dot cannot be run or fails (with its output).
std::string DotToSvg(std::string_view dot_text);

}  // namespace petrel::tools
