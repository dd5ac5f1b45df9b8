#include "petrel/cortex/tick_script.h"

#include <cctype>
#include <fstream>
#include <sstream>

#include "petrel/cortex/diagnostic.h"

namespace petrel::cortex {
namespace {

bool IsName(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_')) return false;
  }
  return true;
}

}  // namespace

TickScript ParseTickScript(std::string_view text, const std::string& file) {
  TickScript script;
  script.file = file;
  std::vector<Diagnostic> errors;
  std::istringstream in{std::string(text)};
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    // A comment starts with '#' at the start of a token, so `?action.Stop#2`
    // can name a place with an instance suffix.
    for (std::size_t i = 0; i < line.size(); ++i) {
      if (line[i] == '#' && (i == 0 || std::isspace(static_cast<unsigned char>(line[i - 1])))) {
        line.resize(i);
        break;
      }
    }
    std::istringstream tokens(line);
    std::string token;
    ScriptTick tick;
    tick.line = number;
    bool any = false;
    while (tokens >> token) {
      any = true;
      if (token == "-") continue;
      if (token[0] == '!') {
        if (!IsName(token.substr(1))) {
          errors.push_back(MakeError(file, number, "bad event '" + token + "'", "!EventName"));
        }
        tick.events.push_back(token.substr(1));
        continue;
      }
      if (token[0] == '*') {
        int n = 0;
        try {
          std::size_t used = 0;
          n = std::stoi(token.substr(1), &used);
          if (used + 1 != token.size()) n = 0;
        } catch (const std::exception&) {
          n = 0;
        }
        if (n < 1) {
          errors.push_back(
              MakeError(file, number, "bad repeat count '" + token + "'", "*N with N >= 1"));
        }
        tick.repeat = n < 1 ? 1 : n;
        continue;
      }
      if (token[0] == '?') {
        const bool negated = token.size() > 1 && token[1] == '!';
        const std::string label = token.substr(negated ? 2 : 1);
        if (label.empty()) {
          errors.push_back(
              MakeError(file, number, "empty check '" + token + "'", "?place or ?!place"));
        }
        (negated ? tick.expect_unmarked : tick.expect_marked).push_back(label);
        continue;
      }
      const std::size_t eq = token.find('=');
      if (eq != std::string::npos) {
        const std::string name = token.substr(0, eq);
        const std::string value = token.substr(eq + 1);
        const bool is_true = value == "1" || value == "true";
        const bool is_false = value == "0" || value == "false";
        if (!IsName(name) || !(is_true || is_false)) {
          errors.push_back(MakeError(file, number, "bad predicate value '" + token + "'",
                                     "Name=1, Name=0, Name=true or Name=false"));
        }
        tick.predicates.emplace_back(name, is_true);
        continue;
      }
      errors.push_back(MakeError(file, number, "unknown token '" + token + "'",
                                 "Name=1|0, !Event, *N, ?place, ?!place or -"));
    }
    if (any) script.ticks.push_back(std::move(tick));
  }
  if (!errors.empty()) throw LoadError(std::move(errors));
  return script;
}

TickScript ReadTickScript(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw LoadError({MakeError(path, 0, "cannot open file", "a readable tick script")});
  std::ostringstream text;
  text << in.rdbuf();
  return ParseTickScript(text.str(), path);
}

}  // namespace petrel::cortex
