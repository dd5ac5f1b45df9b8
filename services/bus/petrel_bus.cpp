// petrel-bus: look at and talk on the team bus from a shell. Listens to topics
// as JSON lines, publishes samples written in JSON, relays every topic from one
// domain to another, and checks XML profile files.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <condition_variable>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "petrel/comms/participant.h"
#include "petrel/services/bus_options.h"
#include "petrel/services/log.h"
#include "petrel/services/message_json.h"
#include "petrel/services/shutdown_signal.h"

namespace petrel::services {
namespace {

using nlohmann::json;

// Serializes JSON lines from DDS threads onto stdout.
class LinePrinter {
 public:
  void Print(const json& j) {
    std::lock_guard<std::mutex> lock(mutex_);
    std::cout << j.dump() << std::endl;
  }

 private:
  std::mutex mutex_;
};

std::vector<comms::TopicId> ResolveTopics(const std::vector<std::string>& names) {
  std::vector<comms::TopicId> ids;
  if (names.empty()) {
    for (const auto& t : comms::AllTopics()) ids.push_back(t.id);
  }
  for (const auto& n : names) ids.push_back(comms::FindTopic(n).id);
  return ids;
}

struct ListenOptions {
  std::vector<std::string> topics;
  int count = 0;  // 0: until interrupted
  double timeout_s = 0.0;
  comms::EndpointOptions endpoint;
};

int Listen(const BusOptions& bus, const ListenOptions& options, ShutdownSignal* shutdown) {
  auto participant = comms::Participant::Create(ToParticipantConfig(bus, "petrel-bus/listen"));
  LinePrinter printer;
  std::mutex mutex;
  std::condition_variable cv;
  int received = 0;
  std::vector<std::shared_ptr<void>> readers;
  for (const comms::TopicId id : ResolveTopics(options.topics)) {
    VisitTopicType(id, [&](auto sample) {
      using T = decltype(sample);
      auto reader = participant->CreateReader<T>(options.endpoint);
      const char* name = comms::GetTopicInfo(id).short_name;
      reader->SetListener([&, name](const T& s) {
        printer.Print(json{{"topic", name}, {"sample", s}});
        {
          std::lock_guard<std::mutex> lock(mutex);
          ++received;
        }
        cv.notify_all();
      });
      readers.push_back(std::shared_ptr<comms::Reader<T>>(std::move(reader)));
    });
  }
  printer.Print(json{{"event", "ready"}, {"topics", readers.size()}});
  const auto start = std::chrono::steady_clock::now();
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex);
      cv.wait_for(lock, std::chrono::milliseconds(50),
                  [&] { return options.count > 0 && received >= options.count; });
      if (options.count > 0 && received >= options.count) break;
    }
    if (shutdown->Requested()) break;
    if (options.timeout_s > 0 && std::chrono::steady_clock::now() - start >
                                     std::chrono::duration<double>(options.timeout_s)) {
      spdlog::error("listen: timeout after {} s with {} of {} samples", options.timeout_s, received,
                    options.count);
      return 1;
    }
  }
  // Readers must go before the printer and counters their listeners use.
  readers.clear();
  return 0;
}

struct PublishOptions {
  std::string topic;
  std::string json_text;
  int count = 1;
  double rate_hz = 10.0;
  double linger_s = 0.0;
  int wait_readers = 0;
  bool increment_sequence = false;
  comms::EndpointOptions endpoint;
};

int Publish(const BusOptions& bus, const PublishOptions& options, ShutdownSignal* shutdown) {
  const comms::TopicInfo& info = comms::FindTopic(options.topic);
  json input;
  try {
    input = json::parse(options.json_text.empty() ? "{}" : options.json_text);
  } catch (const json::parse_error& e) {
    throw std::invalid_argument(std::string("--json: not valid JSON: ") + e.what());
  }
  auto participant = comms::Participant::Create(ToParticipantConfig(bus, "petrel-bus/publish"));
  LinePrinter printer;
  return VisitTopicType(info.id, [&](auto sample) {
    using T = decltype(sample);
    sample = input.get<T>();  // throws naming the bad key
    auto writer = participant->CreateWriter<T>(options.endpoint);
    if (options.wait_readers > 0 &&
        !writer->WaitForReaders(options.wait_readers, std::chrono::seconds(20))) {
      spdlog::error("publish: only {} of {} readers matched on {}", writer->matched_readers(),
                    options.wait_readers, info.name);
      return 1;
    }
    printer.Print(json{{"event", "matched"}, {"readers", writer->matched_readers()}});
    const auto period = std::chrono::duration_cast<std::chrono::milliseconds>(
        std::chrono::duration<double>(1.0 / std::max(options.rate_hz, 1e-3)));
    for (int i = 0; i < options.count; ++i) {
      if constexpr (std::is_same_v<T, wisdom::WorldInfo> ||
                    std::is_same_v<T, wisdom::CommitmentMessage> ||
                    std::is_same_v<T, wisdom::RefereeCommand>) {
        if (options.increment_sequence) sample.sequence = static_cast<std::uint64_t>(i + 1);
      }
      writer->Write(sample);
      if (i + 1 < options.count && shutdown->WaitFor(period)) return 0;
    }
    printer.Print(json{{"event", "published"}, {"count", options.count}});
    shutdown->WaitFor(std::chrono::milliseconds(static_cast<long>(options.linger_s * 1000)));
    return 0;
  });
}

int Relay(const BusOptions& bus, int to_domain, const std::vector<std::string>& topics,
          ShutdownSignal* shutdown) {
  auto from = comms::Participant::Create(ToParticipantConfig(bus, "petrel-bus/relay-in"));
  BusOptions out_options = bus;
  out_options.domain = to_domain;
  out_options.faults.clear();
  auto to = comms::Participant::Create(ToParticipantConfig(out_options, "petrel-bus/relay-out"));
  std::vector<std::shared_ptr<void>> endpoints;  // writers first: readers use them
  std::vector<std::shared_ptr<void>> readers;
  for (const comms::TopicId id : ResolveTopics(topics)) {
    VisitTopicType(id, [&](auto sample) {
      using T = decltype(sample);
      std::shared_ptr<comms::Writer<T>> writer = to->CreateWriter<T>();
      std::shared_ptr<comms::Reader<T>> reader = from->CreateReader<T>();
      comms::Writer<T>* w = writer.get();
      reader->SetListener([w](const T& s) { w->Write(s); });
      endpoints.push_back(writer);
      readers.push_back(reader);
    });
  }
  std::cout << json{{"event", "ready"}, {"topics", readers.size()}}.dump() << std::endl;
  while (!shutdown->WaitFor(std::chrono::milliseconds(1000))) {
  }
  readers.clear();
  return 0;
}

}  // namespace
}  // namespace petrel::services

int main(int argc, char** argv) {
  using namespace petrel;
  services::ShutdownSignal shutdown;
  services::InitLogging("petrel-bus");
  CLI::App app{"petrel-bus: listen to, publish on and relay the Petrel team bus"};
  services::AddLogOptions(&app);
  app.require_subcommand(1);
  services::BusOptions bus;
  services::AddBusOptions(&app, &bus);

  auto* listen = app.add_subcommand("listen", "print received samples as JSON lines");
  services::ListenOptions listen_options;
  listen->add_option("--topic", listen_options.topics,
                     "topic short name (repeatable; default all)");
  listen->add_option("--count", listen_options.count, "exit after this many samples");
  listen->add_option("--timeout", listen_options.timeout_s, "fail after this many seconds");
  listen->add_option("--device-team", listen_options.endpoint.team, "team of the devices to hear");
  listen->add_option("--device-robot", listen_options.endpoint.robot,
                     "robot of the devices to hear");

  auto* publish = app.add_subcommand("publish", "publish a sample written in JSON");
  services::PublishOptions publish_options;
  publish->add_option("topic", publish_options.topic, "topic short name, e.g. world_info")
      ->required();
  publish->add_option("--json", publish_options.json_text,
                      "the sample; missing keys keep defaults");
  publish->add_option("--count", publish_options.count, "samples to publish")
      ->check(CLI::PositiveNumber);
  publish->add_option("--rate", publish_options.rate_hz, "samples per second");
  publish->add_option("--linger", publish_options.linger_s,
                      "stay this many seconds after the last sample (late joiners)");
  publish->add_option("--wait-readers", publish_options.wait_readers,
                      "wait for this many matched readers before publishing");
  publish->add_flag("--increment-sequence", publish_options.increment_sequence,
                    "set sequence to 1, 2, ... on successive samples");
  publish->add_option("--device-team", publish_options.endpoint.team, "team of the devices");
  publish->add_option("--device-robot", publish_options.endpoint.robot, "robot of the devices");

  auto* relay = app.add_subcommand("relay", "republish every topic on another domain");
  int to_domain = 0;
  std::vector<std::string> relay_topics;
  relay->add_option("--to-domain", to_domain, "the domain to republish on")->required();
  relay->add_option("--topic", relay_topics, "topic short name (repeatable; default all)");

  auto* check = app.add_subcommand("check-profile", "load Fast DDS XML profile files");
  std::vector<std::string> profile_files;
  check->add_option("files", profile_files, "XML files")->required()->check(CLI::ExistingFile);

  auto* topics = app.add_subcommand("topics", "list the topics of the bus");

  CLI11_PARSE(app, argc, argv);
  try {
    if (*listen) return services::Listen(bus, listen_options, &shutdown);
    if (*publish) return services::Publish(bus, publish_options, &shutdown);
    if (*relay) return services::Relay(bus, to_domain, relay_topics, &shutdown);
    if (*check) {
      for (const auto& f : profile_files) {
        comms::LoadXmlProfiles(f);
        std::cout << f << ": ok\n";
      }
      return 0;
    }
    if (*topics) {
      for (const auto& t : comms::AllTopics()) {
        std::cout << t.short_name << "\t" << t.name << "\t"
                  << comms::PartitionFor(t.scope, "<team>", 0) << "\n";
      }
      return 0;
    }
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
  return 0;
}
