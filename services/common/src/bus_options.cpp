#include "petrel/services/bus_options.h"

#include <spdlog/spdlog.h>

#include <iostream>
#include <sstream>
#include <stdexcept>

namespace petrel::services {

void AddBusOptions(CLI::App* app, BusOptions* options, const std::string& default_identity) {
  options->default_identity = default_identity;
  app->add_option("--domain", options->domain, "DDS domain id (0..232)")
      ->envname("PETREL_DOMAIN")
      ->check(CLI::Range(0, 232));
  app->add_option("--team", options->team, "team name: the team's partition")
      ->envname("PETREL_TEAM");
  app->add_option("--robot", options->robot, "this robot's number in the team (0..255)")
      ->envname("PETREL_ROBOT")
      ->check(CLI::Range(0, 255));
  app->add_option("--transport", options->transport,
                  "loopback (UDP on 127.0.0.1 + shared memory), shm, udp-loopback, udp (every "
                  "interface, no shared memory), network (every interface + shared memory), "
                  "profile (all from FASTRTPS_DEFAULT_PROFILES_FILE)")
      ->envname("PETREL_TRANSPORT")
      ->check(CLI::IsMember(TransportNames()));
  app->add_option("--discovery-server", options->discovery_servers,
                  "be a client of these Fast DDS Discovery Servers, host:port[;host:port]")
      ->envname("ROS_DISCOVERY_SERVER");
  app->add_option("--fault", options->faults,
                  "inject loss/delay on received samples: topic=fraction[@delay_ms] "
                  "(topic '*' for all), repeatable");
  app->add_option("--fault-seed", options->fault_seed, "seed of the injected loss");
  AddSecurityOptions(app, &options->security, &options->identity, default_identity);
}

void AddSecurityOptions(CLI::App* app, std::string* directory, std::string* identity,
                        const std::string& default_identity) {
  app->add_option("--security", *directory,
                  "DDS Security: a directory made by deploy/security/make-pki.sh "
                  "(docs/security.md); without it the bus is unauthenticated and in the clear")
      ->envname("PETREL_SECURITY");
  app->add_option(
         "--identity", *identity,
         "--security: the identity to be, a name in DIR/identities (default: " +
             (default_identity.empty() ? std::string("robot-TEAM-ROBOT") : default_identity) + ")")
      ->envname("PETREL_IDENTITY");
}

comms::SecurityConfig ToSecurityConfig(const std::string& directory, const std::string& identity,
                                       const std::string& default_identity) {
  comms::SecurityConfig security;
  if (directory.empty()) return security;
  security.directory = directory;
  security.identity = identity.empty() ? default_identity : identity;
  return security;
}

namespace {
const std::vector<std::pair<std::string, comms::Transport>>& Transports() {
  static const std::vector<std::pair<std::string, comms::Transport>> kTransports = {
      {"loopback", comms::Transport::kLoopback},        {"shm", comms::Transport::kSharedMemory},
      {"udp-loopback", comms::Transport::kUdpLoopback}, {"udp", comms::Transport::kUdp},
      {"network", comms::Transport::kNetwork},          {"profile", comms::Transport::kProfile}};
  return kTransports;
}
}  // namespace

const std::vector<std::string>& TransportNames() {
  static const std::vector<std::string> kNames = [] {
    std::vector<std::string> out;
    for (const auto& [name, transport] : Transports()) out.push_back(name);
    return out;
  }();
  return kNames;
}

const std::string& TransportNamesText() {
  static const std::string kText = [] {
    const std::vector<std::string>& n = TransportNames();
    std::string out;
    for (std::size_t i = 0; i < n.size(); ++i) {
      out += (i == 0 ? "" : i + 1 == n.size() ? " or " : ", ") + n[i];
    }
    return out;
  }();
  return kText;
}

comms::Transport ParseTransport(const std::string& name) {
  for (const auto& [known, transport] : Transports()) {
    if (name == known) return transport;
  }
  throw std::invalid_argument("--transport " + name + ": expected " + TransportNamesText());
}

comms::ParticipantConfig ToParticipantConfig(const BusOptions& options, const std::string& name) {
  comms::ParticipantConfig config;
  config.domain_id = options.domain;
  config.team = options.team;
  config.robot = options.robot;
  config.name = name;
  config.transport = ParseTransport(options.transport);
  if (!options.discovery_servers.empty()) {
    config.discovery = comms::Discovery::kServer;
    config.discovery_servers = options.discovery_servers;
  }
  config.security = ToSecurityConfig(options.security, options.identity,
                                     options.default_identity.empty()
                                         ? comms::RobotIdentity(options.team, options.robot)
                                         : options.default_identity);
  if (const std::string w = SecurityTransportWarning(config); !w.empty()) {
    spdlog::warn("participant {}: {}", name, w);
  }
  config.faults.seed = options.fault_seed;
  for (const std::string& spec : options.faults) {
    // The topic must exist: a misspelt topic would silently inject nothing.
    const auto eq = spec.find('=');
    const std::string topic = spec.substr(0, eq);
    if (topic != "*") comms::FindTopic(topic);
    config.faults.AddFromString(spec);
  }
  return config;
}

std::string SecurityTransportWarning(const comms::ParticipantConfig& config) {
  if (config.security.directory.empty() || config.transport != comms::Transport::kSharedMemory) {
    return "";
  }
  return "DDS Security over shared memory alone is unreliable in Fast DDS 2.9.1 (some pairs of "
         "participants may stay unauthenticated and never hear each other); use --transport "
         "loopback or udp-loopback (docs/security.md)";
}

}  // namespace petrel::services
