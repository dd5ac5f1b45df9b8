#include "petrel/services/log.h"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <utility>

namespace petrel::services {
namespace {

// The one pattern: time of day, program, level, message. The level is spelt in
// full ("warning", "error") so that a line reads like the classic
// "program: error: ..." diagnostics it replaces.
constexpr const char* kPattern = "%H:%M:%S.%e %n: %^%l%$: %v";

spdlog::level::level_enum ParseLevel(const std::string& name) {
  if (name == "trace") return spdlog::level::trace;
  if (name == "debug") return spdlog::level::debug;
  if (name == "info") return spdlog::level::info;
  if (name == "warn") return spdlog::level::warn;
  if (name == "error") return spdlog::level::err;
  return spdlog::level::off;  // CLI11's IsMember let only the names through
}

}  // namespace

const std::vector<std::string>& LogLevelNames() {
  static const std::vector<std::string> names = {"trace", "debug", "info", "warn", "error", "off"};
  return names;
}

void InitLogging(const std::string& program) {
  // One sink for every logger the program makes: colours only on a terminal.
  static const auto sink = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
  const std::shared_ptr<spdlog::logger> old = spdlog::default_logger();
  auto logger = std::make_shared<spdlog::logger>(program, sink);
  logger->set_pattern(kPattern);
  logger->set_level(old ? old->level() : spdlog::level::info);
  logger->flush_on(spdlog::level::trace);  // a log line is out before a crash
  spdlog::set_default_logger(std::move(logger));
}

void AddLogOptions(CLI::App* app) {
  app->add_option_function<std::string>(
         "--log-level", [](const std::string& level) { spdlog::set_level(ParseLevel(level)); },
         "what goes to the log on stderr: trace, debug, info (default), warn, error or off")
      ->envname("PETREL_LOG_LEVEL")
      ->check(CLI::IsMember(LogLevelNames()));
}

std::string FormatDuration(double seconds) {
  char out[32];
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  if (seconds < 60) {
    std::snprintf(out, sizeof out, "%.1fs", seconds);
  } else if (seconds < 3600) {
    const long s = std::lround(seconds);
    std::snprintf(out, sizeof out, "%ldm%02lds", s / 60, s % 60);
  } else {
    const long m = std::lround(seconds / 60);
    std::snprintf(out, sizeof out, "%ldh%02ldm", m / 60, m % 60);
  }
  return out;
}

Progress::Progress(std::string what, std::uint64_t total, std::chrono::milliseconds interval,
                   std::chrono::milliseconds first)
    : what_(std::move(what)),
      total_(total),
      interval_(interval),
      first_(first),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

double Progress::Elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

std::string Progress::Line(std::uint64_t done, double elapsed_s, const std::string& detail) const {
  std::string line = what_ + ": ";
  char buf[96];
  if (total_ > 0) {
    std::snprintf(buf, sizeof buf, "%.0f%% (%llu of %llu), ",
                  100.0 * static_cast<double>(done) / static_cast<double>(total_),
                  static_cast<unsigned long long>(done), static_cast<unsigned long long>(total_));
  } else {
    std::snprintf(buf, sizeof buf, "%llu done, ", static_cast<unsigned long long>(done));
  }
  line += buf;
  line += FormatDuration(elapsed_s);
  if (total_ > 0 && done > 0 && done < total_) {
    // The mean rate so far: the simplest estimate that needs no model of the work.
    const double left = elapsed_s / static_cast<double>(done) * static_cast<double>(total_ - done);
    line += ", ETA " + FormatDuration(left);
  } else if (total_ == 0 && elapsed_s > 0) {
    std::snprintf(buf, sizeof buf, ", %.0f/s", static_cast<double>(done) / elapsed_s);
    line += buf;
  }
  if (!detail.empty()) line += ", " + detail;
  return line;
}

bool Progress::Update(std::uint64_t done, const std::string& detail) {
  const auto now = std::chrono::steady_clock::now();
  const int tenth =
      total_ > 0 ? static_cast<int>(10 * std::min(done, total_) / total_) : last_tenth_;
  if (now - start_ < first_) return false;  // short work says nothing
  if (now - last_ < interval_ && tenth <= last_tenth_) return false;
  last_ = now;
  last_tenth_ = tenth;
  spdlog::info("{}", Line(done, std::chrono::duration<double>(now - start_).count(), detail));
  return true;
}

void Progress::Finish(std::uint64_t done, const std::string& detail) {
  if (std::chrono::steady_clock::now() - start_ < first_) return;
  spdlog::info("{}", Line(done, Elapsed(), detail));
}

}  // namespace petrel::services
