// petrel-record: every Petrel topic on a domain into an MCAP file, or what a
// recording holds (--info). docs/recording.md.
#include <fnmatch.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <set>
#include <sstream>
#include <stdexcept>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "petrel/comms/recording.h"
#include "petrel/mcap/reader.h"
#include "petrel/services/bus_options.h"
#include "petrel/services/log.h"
#include "petrel/services/message_json.h"
#include "petrel/services/shutdown_signal.h"
#include "recording_writer.h"

namespace petrel::record {
namespace {

using nlohmann::json;

struct RecordOptions {
  std::string out;
  std::string info;
  std::string dump;
  double from_s = 0.0;
  double to_s = 0.0;
  std::vector<std::string> topics;      // short or DDS names; empty: all
  std::vector<std::string> scopes;      // team, referee, devices, sim; empty: all
  std::vector<std::string> partitions;  // globs; empty: all
  std::string compression = "zstd";
  int chunk_kib = 1024;
  int flush_ms = 1000;
  double duration_s = 0.0;
  double progress_s = 5.0;
};

comms::TopicScope ParseScope(const std::string& name) {
  if (name == "team") return comms::TopicScope::kTeam;
  if (name == "referee") return comms::TopicScope::kReferee;
  if (name == "devices") return comms::TopicScope::kDevices;
  if (name == "sim") return comms::TopicScope::kSim;
  throw std::invalid_argument("--scope: unknown scope '" + name +
                              "' (expected team, referee, devices or sim)");
}

mcap::Compression ParseCompression(const std::string& name) {
  if (name == "zstd") return mcap::Compression::kZstd;
  if (name == "lz4") return mcap::Compression::kLz4;
  if (name == "none") return mcap::Compression::kNone;
  throw std::invalid_argument("--compression: '" + name + "' (expected zstd, lz4 or none)");
}

// What the user selected: the writers to read.
comms::WriterFilter Selection(const RecordOptions& o) {
  std::set<comms::TopicId> topics;
  for (const std::string& t : o.topics) topics.insert(comms::FindTopic(t).id);  // throws
  std::set<comms::TopicScope> scopes;
  for (const std::string& s : o.scopes) scopes.insert(ParseScope(s));
  const std::vector<std::string> partitions = o.partitions;
  return [topics, scopes, partitions](const comms::WriterInfo& w) {
    if (!topics.empty() && topics.count(w.topic) == 0) return false;
    if (!scopes.empty() && scopes.count(comms::GetTopicInfo(w.topic).scope) == 0) return false;
    if (partitions.empty()) return true;
    for (const std::string& glob : partitions) {
      if (fnmatch(glob.c_str(), w.partition.c_str(), 0) == 0) return true;
    }
    return false;
  };
}

std::string ProgressText(double elapsed_s, const RecordingWriter& writer) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(1);
  out << elapsed_s << " s, " << writer.messages() << " samples, "
      << static_cast<double>(writer.bytes_written()) / (1024.0 * 1024.0) << " MiB";
  for (const auto& [topic, count] : writer.per_topic()) out << "; " << topic << " " << count;
  return out.str();
}

int Info(const std::string& path) {
  const std::unique_ptr<mcap::Reader> reader = mcap::Reader::Open(path);
  std::cout << mcap::FormatInfo(*reader, path);
  if (reader->truncated()) {
    std::cout << "note: no summary (the recorder did not close the file); read up to the last "
                 "complete chunk\n";
  }
  return 0;
}

// Every message of @p path (topic globs of --topic on the MCAP topic or the
// DDS topic, --from/--to seconds after the first message) as a JSON line:
// t (seconds after the first message), topic, writer, sample.
int Dump(const RecordOptions& o) {
  const std::unique_ptr<mcap::Reader> reader = mcap::Reader::Open(o.dump);
  const std::uint64_t start = reader->info().start_time;
  std::set<std::uint16_t> channels;
  for (const auto& [id, c] : reader->channels()) {
    if (ChannelSelected(c, o.topics)) channels.insert(id);
  }
  const auto at = [&](double s) { return start + static_cast<std::uint64_t>(s * 1e9); };
  reader->ForEach(
      [&](const mcap::Message& m) {
        const mcap::Channel& c = reader->channels().at(m.channel_id);
        nlohmann::ordered_json line{
            {"t", static_cast<double>(m.log_time - start) * 1e-9},
            {"topic", c.topic},
            {"writer", c.metadata.count(kMetaWriterGuid) ? c.metadata.at(kMetaWriterGuid) : ""}};
        try {
          line["sample"] = services::SampleJsonFromCdr(c.metadata.at(kMetaDdsTopic), m.data.data(),
                                                       m.data.size());
        } catch (const std::exception& e) {
          line["error"] = e.what();  // a damaged or foreign message: said, not skipped
        }
        std::cout << line.dump() << "\n";
        return true;
      },
      at(o.from_s), o.to_s > 0 ? at(o.to_s) : UINT64_MAX, &channels);
  std::cout.flush();
  return 0;
}

int Record(const services::BusOptions& bus, const RecordOptions& o,
           services::ShutdownSignal* shutdown) {
  mcap::WriterOptions wo;
  wo.library = "petrel-record";
  wo.compression = ParseCompression(o.compression);
  wo.chunk_bytes = static_cast<std::size_t>(o.chunk_kib) * 1024;
  wo.chunk_max_duration_ns = static_cast<std::int64_t>(o.flush_ms) * 1'000'000;
  const comms::WriterFilter filter = Selection(o);  // bad options fail before the file exists
  RecordingWriter writer(o.out, wo);

  comms::DomainTap::Callbacks callbacks;
  callbacks.on_writer = [&](const comms::WriterInfo& w) {
    writer.AddWriter(w);
    spdlog::info("recording {} from {}", ChannelTopic(w), w.guid);
  };
  callbacks.on_sample = [&](const comms::WireSample& s) { writer.Write(s); };
  callbacks.on_notice = [](const std::string& text) { spdlog::warn("{}", text); };
  auto tap = comms::DomainTap::Create(services::ToParticipantConfig(bus, "petrel-record"), filter,
                                      std::move(callbacks));
  std::cout << json{{"event", "ready"}, {"out", o.out}}.dump() << std::endl;

  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto next_progress = start + std::chrono::duration<double>(o.progress_s);
  auto next_flush = start + std::chrono::milliseconds(o.flush_ms);
  for (;;) {
    if (shutdown->WaitFor(std::chrono::milliseconds(50))) break;
    const auto now = Clock::now();
    const double elapsed = std::chrono::duration<double>(now - start).count();
    if (o.duration_s > 0 && elapsed >= o.duration_s) break;
    // A quiet bus still ends its chunk: a crash loses at most flush_ms.
    if (now >= next_flush) {
      writer.Flush();
      next_flush = now + std::chrono::milliseconds(o.flush_ms);
    }
    if (o.progress_s > 0 && now >= next_progress) {
      spdlog::info("{}", ProgressText(elapsed, writer));
      next_progress = now + std::chrono::duration<double>(o.progress_s);
    }
  }
  tap.reset();  // no sample after this
  writer.Close();
  const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  spdlog::info("{}", ProgressText(elapsed, writer));
  json per_topic = writer.per_topic();
  std::cout << json{{"event", "closed"},
                    {"out", o.out},
                    {"messages", writer.messages()},
                    {"bytes", writer.bytes_written()},
                    {"seconds", elapsed},
                    {"per_topic", per_topic}}
                   .dump()
            << std::endl;
  return 0;
}

}  // namespace
}  // namespace petrel::record

int main(int argc, char** argv) {
  petrel::services::ShutdownSignal shutdown;  // before any DDS thread
  petrel::services::InitLogging("petrel-record");
  CLI::App app{
      "petrel-record: records every Petrel topic on a DDS domain (both teams, the referee, the "
      "devices, the simulator) into an MCAP file: CDR as received, OMG IDL schemas, chunked, "
      "indexed. SIGINT closes the file. docs/recording.md"};
  petrel::services::BusOptions bus;
  petrel::services::AddBusOptions(&app, &bus, "tools");
  petrel::services::AddLogOptions(&app);
  petrel::record::RecordOptions o;
  app.add_option("--out,-o", o.out, "the MCAP file to write");
  app.add_option("--info", o.info, "print what a recording holds (like `mcap info`) and exit");
  app.add_option("--dump", o.dump,
                 "print a recording's messages as JSON lines (t, topic, writer, sample) and exit; "
                 "with --topic (globs on MCAP or DDS topics), --from, --to");
  app.add_option("--from", o.from_s, "--dump: from this many seconds after the first message");
  app.add_option("--to", o.to_s, "--dump: up to this many seconds after the first message");
  app.add_option("--topic", o.topics, "record only these topics (short or DDS names; repeatable)");
  app.add_option("--scope", o.scopes, "record only these scopes: team, referee, devices, sim");
  app.add_option("--partition", o.partitions,
                 "record only writers whose partition matches this glob (repeatable), e.g. "
                 "'petrel/team/*'");
  app.add_option("--compression", o.compression, "chunk compression: zstd, lz4 or none");
  app.add_option("--chunk-kib", o.chunk_kib, "close a chunk at this many KiB (uncompressed)")
      ->check(CLI::Range(1, 1 << 20));
  app.add_option("--flush-ms", o.flush_ms,
                 "close a chunk at least this often: what a crash can lose")
      ->check(CLI::Range(10, 600000));
  app.add_option("--duration", o.duration_s, "stop after this many seconds (0: at SIGINT)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--progress", o.progress_s,
                 "seconds between progress lines in the log (stderr, info; 0: none)")
      ->check(CLI::NonNegativeNumber);
  CLI11_PARSE(app, argc, argv);
  try {
    if (!o.info.empty()) return petrel::record::Info(o.info);
    if (!o.dump.empty()) return petrel::record::Dump(o);
    if (o.out.empty()) throw std::invalid_argument("--out FILE.mcap is required (or --info FILE)");
    return petrel::record::Record(bus, o, &shutdown);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
