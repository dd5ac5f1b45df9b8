#pragma once
/// @file
/// The one logging setup of Petrel's executables (docs/architecture.md, "Logs and
/// progress"): spdlog's default logger, on stderr, in one pattern,
///   HH:MM:SS.mmm PROGRAM: LEVEL: MESSAGE
/// at the level of --log-level (or PETREL_LOG_LEVEL), info by default.
/// stdout stays for the program's product (JSON lines, reports), never for logs.
/// The libraries (cortex, wisdom, atlas, comms) do not log: they report through
/// return values, exceptions and callbacks, which the executables log.

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

namespace petrel::services {

/// The values --log-level takes: trace, debug, info, warn, error, off.
const std::vector<std::string>& LogLevelNames();

/// Makes spdlog's default logger the one of @p program (stderr, the pattern
/// above, level info). Call first thing in main(); calling it again renames the
/// logger (e.g. "petrel-robot cyan/3" once the options say which robot) and
/// keeps the level.
void InitLogging(const std::string& program);

/// Adds --log-level LEVEL (environment PETREL_LOG_LEVEL) to @p app; the level
/// applies as soon as the option is parsed, before any subcommand's callback
/// runs. A value that is not a level name is a usage error (CLI11's exit 105).
void AddLogOptions(CLI::App* app);

/// "1h02m", "3m05s", "12.5s": a duration for people to read.
std::string FormatDuration(double seconds);

/// Progress of long work, logged at info on stderr. Work done within
/// @p first says nothing; after that a line at most every @p interval and
/// whenever another tenth of the total is done, with percent and an estimate
/// of the time left (from the mean rate so far) when the total is known.
/// Not thread-safe: one thread reports.
class Progress {
 public:
  /// @p what names the work ("state space", "run"); @p total is the number of
  /// units, 0 when unknown (then counts and rates are logged, no percent).
  explicit Progress(std::string what, std::uint64_t total = 0,
                    std::chrono::milliseconds interval = std::chrono::seconds(5),
                    std::chrono::milliseconds first = std::chrono::seconds(5));
  /// Reports @p done units finished (non-decreasing), logging when due;
  /// @p detail is appended to the line. True if it logged.
  bool Update(std::uint64_t done, const std::string& detail = "");
  /// Logs the last line, done of total and the time taken (nothing if the
  /// work took less than `first`).
  void Finish(std::uint64_t done, const std::string& detail = "");
  /// The line Update would log for @p done after @p elapsed_s seconds.
  std::string Line(std::uint64_t done, double elapsed_s, const std::string& detail) const;
  /// Seconds since construction.
  double Elapsed() const;

 private:
  std::string what_;
  std::uint64_t total_;
  std::chrono::milliseconds interval_;
  std::chrono::milliseconds first_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_;
  int last_tenth_ = 0;
};

}  // namespace petrel::services
