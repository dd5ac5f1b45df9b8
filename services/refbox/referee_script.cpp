#include "referee_script.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace petrel::services {

namespace {
[[noreturn]] void Fail(const std::string& file, int line, const std::string& what) {
  throw std::invalid_argument(file + ":" + std::to_string(line) + ": error: " + what);
}
}  // namespace

std::vector<ScriptedCommand> ParseRefereeScript(const std::string& text, const std::string& file) {
  std::vector<ScriptedCommand> out;
  std::istringstream lines(text);
  std::string line;
  int number = 0;
  double last = 0.0;
  while (std::getline(lines, line)) {
    ++number;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::istringstream words(line);
    std::string at, name;
    if (!(words >> at)) continue;  // blank or comment
    char* end = nullptr;
    const double t = std::strtod(at.c_str(), &end);
    if (*end != '\0' || !std::isfinite(t) || t < 0) {
      Fail(file, number, "time '" + at + "' is not a finite number of seconds >= 0");
    }
    if (t < last) {
      Fail(file, number,
           "time " + at +
               " is before the previous command's (times must not "
               "decrease)");
    }
    if (!(words >> name)) Fail(file, number, "missing command after the time");
    const auto kind = wisdom::ParseRefereeCommand(name);
    if (!kind) {
      Fail(file, number,
           "unknown command '" + name +
               "' (expected a RefBox command, e.g. "
               "STOP, START, KICKOFF, FREEKICK, DROP_BALL)");
    }
    ScriptedCommand c;
    c.at_s = t;
    c.line = number;
    c.command.command = *kind;
    // After the command: [team] [robot] in that order, and ball=X,Y anywhere.
    std::vector<std::string> rest;
    for (std::string word; words >> word;) {
      if (word.rfind("ball=", 0) != 0) {
        rest.push_back(word);
        continue;
      }
      if (c.ball_at) Fail(file, number, "a second '" + word + "' (one ball=X,Y per command)");
      const std::string xy = word.substr(5);
      const char* p = xy.c_str();
      const double x = std::strtod(p, &end);
      const bool comma = end != p && *end == ',';
      const double y = comma ? std::strtod(end + 1, &end) : 0.0;
      if (!comma || *end != '\0' || !std::isfinite(x) || !std::isfinite(y)) {
        Fail(file, number,
             "'" + word + "' is not ball=X,Y (two numbers in metres, e.g. ball=8.5,5.5)");
      }
      c.ball_at = wisdom::Vec2{x, y};
    }
    if (!rest.empty()) c.command.target_team = rest[0];
    if (rest.size() >= 2) {
      const std::string& robot = rest[1];
      const long r = std::strtol(robot.c_str(), &end, 10);
      if (*end != '\0' || r < 0 || r > 255) {
        Fail(file, number, "robot '" + robot + "' is not a number in 0..255");
      }
      c.command.robot = static_cast<int>(r);
    }
    if (rest.size() > 2) {
      Fail(file, number,
           "unexpected '" + rest[2] + "' (expected: seconds COMMAND [team] [robot] [ball=X,Y])");
    }
    last = t;
    out.push_back(c);
  }
  return out;
}

std::vector<ScriptedCommand> LoadRefereeScript(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw std::invalid_argument(file + ": error: cannot read the referee script");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return ParseRefereeScript(buffer.str(), file);
}

}  // namespace petrel::services
