#pragma once
/// @file
/// The bus options every service takes on its command line (and from the
/// environment: PETREL_DOMAIN, PETREL_TEAM, PETREL_ROBOT, PETREL_TRANSPORT,
/// ROS_DISCOVERY_SERVER, PETREL_FAULTS, PETREL_SECURITY, PETREL_IDENTITY).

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
  std::string security;  ///< DDS Security: a directory of deploy/security/make-pki.sh ("": none)
  std::string identity;  ///< the identity in it ("": default_identity)
  /// The executable's identity ("referee", "tools", ...); "": the robot's,
  /// comms::RobotIdentity of team and robot.
  std::string default_identity;
};

/// Adds --domain, --team, --robot, --transport, --discovery-server, --fault,
/// --fault-seed, --security and --identity to @p app, storing into @p options;
/// @p default_identity goes into options->default_identity.
void AddBusOptions(CLI::App* app, BusOptions* options, const std::string& default_identity = "");

/// Adds --security DIR (PETREL_SECURITY) and --identity NAME (PETREL_IDENTITY)
/// to @p app; @p default_identity is said in the help ("" : the robot's).
/// AddBusOptions calls it; simworld, which has its own bus options, too.
void AddSecurityOptions(CLI::App* app, std::string* directory, std::string* identity,
                        const std::string& default_identity = "");

/// The security of @p directory's identity @p identity, or @p default_identity
/// when @p identity is empty; disabled when @p directory is empty.
comms::SecurityConfig ToSecurityConfig(const std::string& directory, const std::string& identity,
                                       const std::string& default_identity);

/// The --transport names, in the order docs/comms.md's table gives them.
const std::vector<std::string>& TransportNames();
/// The names as a sentence for messages: "loopback, shm, ... or profile".
const std::string& TransportNamesText();

/// The transport a --transport name means: one of TransportNames().
/// @throws std::invalid_argument naming the bad value and what was expected.
comms::Transport ParseTransport(const std::string& name);

/// A sentence for stderr when @p config combines DDS Security with shared
/// memory alone: Fast DDS 2.9.1 then left some pairs of participants
/// unauthenticated in 2 of 6 secured matches (docs/security.md); empty otherwise.
std::string SecurityTransportWarning(const comms::ParticipantConfig& config);

/// The participant configuration @p options describe, named @p name.
/// Prints SecurityTransportWarning's sentence, if any, on stderr.
/// @throws std::invalid_argument naming the bad option and what was expected.
comms::ParticipantConfig ToParticipantConfig(const BusOptions& options, const std::string& name);

}  // namespace petrel::services
