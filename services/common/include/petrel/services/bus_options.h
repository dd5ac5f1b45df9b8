#pragma once
/// @file
/// The bus options every service takes on its command line (and from the
/// environment: PETREL_DOMAIN, PETREL_TEAM, PETREL_ROBOT, PETREL_TRANSPORT,
/// ROS_DISCOVERY_SERVER, PETREL_FAULTS).

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "petrel/comms/participant.h"

namespace petrel::services {

struct BusOptions {
  int domain = 0;
  std::string team = "petrel";
  int robot = 0;
  std::string transport = "loopback";  ///< loopback | shm | udp-loopback | udp | network | profile
  std::string discovery_servers;       ///< host:port[;host:port]: be a Discovery Server client
  std::vector<std::string> faults;     ///< topic=fraction[@delay_ms], repeatable
  std::uint64_t fault_seed = 1;
};

/// Adds --domain, --team, --robot, --transport, --discovery-server, --fault and
/// --fault-seed to @p app, storing into @p options.
void AddBusOptions(CLI::App* app, BusOptions* options);

/// The --transport names, in the order docs/comms.md's table gives them.
const std::vector<std::string>& TransportNames();
/// The names as a sentence for messages: "loopback, shm, ... or profile".
const std::string& TransportNamesText();

/// The transport a --transport name means: one of TransportNames().
/// @throws std::invalid_argument naming the bad value and what was expected.
comms::Transport ParseTransport(const std::string& name);

/// The participant configuration @p options describe, named @p name.
/// @throws std::invalid_argument naming the bad option and what was expected.
comms::ParticipantConfig ToParticipantConfig(const BusOptions& options, const std::string& name);

}  // namespace petrel::services
