// petrel-replay: a recording's samples back on a DDS domain, at 1x, Nx or as
// fast as possible, with the original timing and source timestamps.
// docs/recording.md.

#include <spdlog/spdlog.h>

#include <chrono>
#include <iostream>
#include <map>
#include <set>
#include <stdexcept>
#include <thread>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "petrel/comms/recording.h"
#include "petrel/mcap/reader.h"
#include "petrel/services/bus_options.h"
#include "petrel/services/log.h"
#include "petrel/services/shutdown_signal.h"
#include "recording_writer.h"

namespace petrel::record {
namespace {

using nlohmann::json;

struct ReplayOptions {
  std::string file;
  double rate = 1.0;
  bool fast = false;
  std::vector<std::string> topics;  // MCAP topics, DDS topic names or short names (globs)
  int wait_readers = 0;
  double wait_s = 20.0;
  double linger_s = 1.0;
};

const std::string& Meta(const mcap::Channel& c, const char* key) {
  const auto it = c.metadata.find(key);
  if (it == c.metadata.end()) {
    throw std::invalid_argument("channel " + std::to_string(c.id) + " ('" + c.topic +
                                "') has no '" + key + "' metadata: not a petrel-record recording");
  }
  return it->second;
}

int Replay(const services::BusOptions& bus, const ReplayOptions& o,
           services::ShutdownSignal* shutdown) {
  const std::unique_ptr<mcap::Reader> reader = mcap::Reader::Open(o.file);
  if (reader->truncated()) {
    spdlog::warn("{} has no summary (cut off while recording): replaying its complete chunks",
                 o.file);
  }
  auto publisher =
      comms::WirePublisher::Create(services::ToParticipantConfig(bus, "petrel-replay"));
  std::map<std::uint16_t, int> writers;  // channel -> writer
  std::set<std::uint16_t> channels;
  for (const auto& [id, c] : reader->channels()) {
    if (!ChannelSelected(c, o.topics)) continue;
    const mcap::Schema& schema = reader->schemas().at(c.schema_id);
    writers[id] =
        publisher->AddWriter(Meta(c, kMetaDdsTopic), schema.name, Meta(c, kMetaPartition));
    channels.insert(id);
  }
  if (writers.empty()) throw std::invalid_argument("no channel of " + o.file + " is selected");
  if (o.wait_readers > 0) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(o.wait_s);
    for (const auto& [channel, w] : writers) {
      while (publisher->matched_readers(w) < o.wait_readers) {
        if (std::chrono::steady_clock::now() > until) {
          throw std::runtime_error("--wait-readers: channel '" +
                                   reader->channels().at(channel).topic + "' has " +
                                   std::to_string(publisher->matched_readers(w)) +
                                   " readers after " + std::to_string(o.wait_s) + " s");
        }
        if (shutdown->WaitFor(std::chrono::milliseconds(20))) return 130;
      }
    }
  }
  std::cout << json{{"event", "ready"}, {"channels", writers.size()}}.dump() << std::endl;
  // The summary counts each channel's messages: percent and time left of the
  // replay (a cut-off file has no counts: the count alone).
  std::uint64_t total = 0;
  if (!reader->truncated()) {
    const mcap::Reader::Info info = reader->info();
    for (const std::uint16_t c : channels) {
      const auto it = info.per_channel.find(c);
      if (it != info.per_channel.end()) total += it->second;
    }
  }
  services::Progress progress("samples sent", total);

  using Clock = std::chrono::steady_clock;
  const Clock::time_point wall_start = Clock::now();
  std::uint64_t first_log = 0;
  bool started = false;
  std::uint64_t sent = 0;
  bool interrupted = false;
  reader->ForEach(
      [&](const mcap::Message& m) {
        if (!started) {
          first_log = m.log_time;
          started = true;
        }
        if (!o.fast) {
          const double offset_s = static_cast<double>(m.log_time - first_log) * 1e-9 / o.rate;
          const auto due = wall_start + std::chrono::duration_cast<Clock::duration>(
                                            std::chrono::duration<double>(offset_s));
          while (Clock::now() < due) {
            const auto left =
                std::chrono::duration_cast<std::chrono::milliseconds>(due - Clock::now());
            if (shutdown->WaitFor(std::min(left, std::chrono::milliseconds(50)))) {
              interrupted = true;
              return false;
            }
          }
        } else if (shutdown->Requested()) {
          interrupted = true;
          return false;
        }
        publisher->Write(writers.at(m.channel_id), m.data.data(), m.data.size(),
                         static_cast<std::int64_t>(m.publish_time));
        ++sent;
        progress.Update(sent);
        return true;
      },
      0, UINT64_MAX, &channels);
  // Reliable samples still in flight reach their readers.
  if (!interrupted && o.linger_s > 0) {
    shutdown->WaitFor(std::chrono::milliseconds(static_cast<int>(o.linger_s * 1000)));
  }
  const double wall_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  std::cout << json{{"event", interrupted ? "interrupted" : "done"},
                    {"sent", sent},
                    {"seconds", wall_s}}
                   .dump()
            << std::endl;
  return interrupted ? 130 : 0;
}

}  // namespace
}  // namespace petrel::record

int main(int argc, char** argv) {
  petrel::services::ShutdownSignal shutdown;  // before any DDS thread
  petrel::services::InitLogging("petrel-replay");
  CLI::App app{
      "petrel-replay: publishes a petrel-record recording on a DDS domain again, with its "
      "original timing (or N times faster, or as fast as possible) and source timestamps. "
      "docs/recording.md"};
  petrel::services::BusOptions bus;
  petrel::services::AddBusOptions(&app, &bus, "replay");
  petrel::services::AddLogOptions(&app);
  petrel::record::ReplayOptions o;
  app.add_option("file", o.file, "the MCAP recording")->required();
  app.add_option("--rate", o.rate, "speed: 1 the original timing, 10 ten times faster")
      ->check(CLI::Range(1e-3, 1e6));
  app.add_flag("--fast", o.fast, "as fast as possible (ignores the timing)");
  app.add_option("--topic", o.topics,
                 "replay only these (MCAP topic, DDS topic or short name; globs; repeatable)");
  app.add_option("--wait-readers", o.wait_readers,
                 "before the first sample, wait until every writer has this many readers")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--wait", o.wait_s, "how long --wait-readers waits, seconds")
      ->check(CLI::PositiveNumber);
  app.add_option("--linger", o.linger_s, "seconds to stay after the last sample (reliable repair)")
      ->check(CLI::NonNegativeNumber);
  CLI11_PARSE(app, argc, argv);
  try {
    return petrel::record::Replay(bus, o, &shutdown);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
