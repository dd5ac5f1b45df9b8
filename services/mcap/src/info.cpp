#include <cstdio>
#include <ctime>
#include <sstream>

#include "petrel/mcap/reader.h"

namespace petrel::mcap {

namespace {
// "2026-12-23T23:18:16.123456789Z (1798...123456789)": log times are Unix ns.
std::string Time(std::uint64_t ns) {
  const std::time_t seconds = static_cast<std::time_t>(ns / 1'000'000'000);
  std::tm tm{};
  gmtime_r(&seconds, &tm);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%S", &tm);
  char out[96];
  std::snprintf(out, sizeof out, "%s.%09lluZ (%llu.%09llu)", date,
                static_cast<unsigned long long>(ns % 1'000'000'000),
                static_cast<unsigned long long>(ns / 1'000'000'000),
                static_cast<unsigned long long>(ns % 1'000'000'000));
  return out;
}
}  // namespace

std::string FormatInfo(const Reader& reader, const std::string& path) {
  const Reader::Info info = reader.info();
  std::ostringstream out;
  const std::uint64_t span = info.end_time - info.start_time;
  const double seconds = static_cast<double>(span) / 1e9;
  char buf[64];
  out << "path: " << path << "\n";
  if (reader.truncated()) {
    out << "truncated: yes (no summary; read up to the last complete chunk)\n";
  }
  out << "library: " << reader.library() << "\n";
  out << "profile: " << reader.profile() << "\n";
  out << "messages: " << info.messages << "\n";
  std::snprintf(buf, sizeof buf, "%.9fs", seconds);
  out << "duration: " << buf << "\n";
  if (info.messages > 0) {
    out << "start: " << Time(info.start_time) << "\n";
    out << "end: " << Time(info.end_time) << "\n";
  }
  out << "compression:\n";
  for (const auto& [name, count] : info.chunks_by_compression) {
    out << "\t" << (name.empty() ? "none" : name) << ": [" << count << "/" << info.chunks
        << " chunks]\n";
  }
  out << "chunks: " << info.chunks << "\n";
  out << "channels:\n";
  for (const auto& [id, channel] : reader.channels()) {
    const auto it = info.per_channel.find(id);
    const std::uint64_t count = it == info.per_channel.end() ? 0 : it->second;
    out << "\t(" << id << ") " << channel.topic << "  " << count << " msgs";
    if (span > 0) {
      std::snprintf(buf, sizeof buf, " (%.2f Hz)", static_cast<double>(count) / seconds);
      out << buf;
    }
    out << " : ";
    const auto schema = reader.schemas().find(channel.schema_id);
    if (schema == reader.schemas().end()) {
      out << "<no schema>";
    } else {
      out << schema->second.name << " [" << schema->second.encoding << "]";
    }
    out << " [" << channel.message_encoding << "]\n";
  }
  return out.str();
}

}  // namespace petrel::mcap
