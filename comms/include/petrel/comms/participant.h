#pragma once
/// @file
/// A Participant is one service's presence on the bus (a robot is a set of
/// services; each may own a participant, and several may share a process). It
/// creates typed writers and readers of the plain C++ message types; no DDS
/// type appears in this interface.

#include <functional>
#include <memory>
#include <string>

#include "petrel/comms/errors.h"
#include "petrel/comms/fault_injection.h"
#include "petrel/comms/reader.h"
#include "petrel/comms/topics.h"
#include "petrel/comms/writer.h"
#include "petrel/wisdom/clock.h"

namespace petrel::comms {

/// Which transports a participant uses.
enum class Transport {
  kLoopback,      ///< UDPv4 on 127.0.0.1 plus shared memory: one host, never leaves it
  kSharedMemory,  ///< shared memory only (same host)
  kUdpLoopback,   ///< UDPv4 on 127.0.0.1 only
  kUdp,           ///< UDPv4 on every interface, no shared memory (hosts, namespaces)
  kNetwork,  ///< Fast DDS's builtin transports (UDPv4 everywhere + shared memory): a team on Wi-Fi
  kProfile,  ///< all participant QoS from the XML profile (FASTRTPS_DEFAULT_PROFILES_FILE)
};

/// How a participant finds the others.
enum class Discovery {
  kSimple,  ///< multicast announcements (plus unicast to 127.0.0.1 for loopback transports)
  kServer,  ///< client of a Fast DDS Discovery Server (`fastdds discovery`), for Wi-Fi
};

/// DDS Security (docs/security.md): one identity of a PKI that
/// deploy/security/make-pki.sh made. An empty directory means no security: the
/// participant talks in the clear, and only to participants without security.
struct SecurityConfig {
  /// Holds ca.pem, governance.p7s and identities/<identity>/{cert.pem, key.pem,
  /// permissions.p7s}.
  std::string directory;
  std::string identity;  ///< e.g. "robot-cyan-1", "referee", "simulator", "tools"
  bool enabled() const { return !directory.empty(); }
};

/// The name make-pki.sh gives robot @p robot of @p team: "robot-<team>-<robot>".
std::string RobotIdentity(const std::string& team, int robot);

/// The files of one identity, as absolute paths.
struct SecurityFiles {
  std::string ca;           ///< identity CA and permissions CA
  std::string governance;   ///< signed governance document
  std::string certificate;  ///< the identity's certificate
  std::string private_key;  ///< its unencrypted private key
  std::string permissions;  ///< its signed permissions document
};

/// The files of @p config's identity, each checked before Fast DDS sees it: the
/// certificates parse and the identity's is signed by the CA and valid now, the
/// key is an unencrypted PEM key of that certificate, both documents are S/MIME
/// signed by the CA, and the permissions grant the certificate's subject.
/// @pre config.enabled().
/// @throws CommsError naming the file, what is wrong and what was expected.
SecurityFiles CheckSecurityFiles(const SecurityConfig& config);

/// What a participant is and how it connects.
struct ParticipantConfig {
  int domain_id = 0;            ///< DDS domain, 0..232
  std::string team = "petrel";  ///< the team's name: its partition
  int robot = 0;                ///< this robot's number in the team, 0..255
  std::string name;             ///< participant name; default "petrel/<team>/<robot>"
  Transport transport = Transport::kLoopback;
  Discovery discovery = Discovery::kSimple;
  /// Discovery servers for Discovery::kServer, "host:port[;host:port...]" as in
  /// ROS_DISCOVERY_SERVER; a host is a dotted IPv4 address or a name resolved
  /// to one when the participant is created. Empty means read
  /// ROS_DISCOVERY_SERVER.
  std::string discovery_servers;
  FaultInjection faults;  ///< loss and delay on received samples
  /// Clock for delay injection; nullptr means the steady clock. Nullable.
  const wisdom::Clock* clock = nullptr;
  SecurityConfig security;  ///< DDS Security; off by default
  /// Robots in the team (numbers 0..team_size-1): a received sample of this
  /// participant's team naming a robot beyond it is dropped (docs/comms.md,
  /// "Checked samples"). 0: unknown; robot numbers are checked against 0..255.
  int team_size = 0;
  /// A received sample of the team's topics (WorldInfo, commitments, net
  /// state: their writers share the team's clock) stamped more than this
  /// ahead of the participant's clock is dropped. Zero: stamps are not
  /// checked, the default, since the steady clocks of two hosts count from
  /// their own boots; a simulated robot, whose team is all on the world's
  /// clock, sets it. The referee's commands (the bridge's clock) are never
  /// checked. Not checked while the clock reads 0 (a simulated robot's clock
  /// before the world's first tick).
  wisdom::Duration max_stamp_lead{0};
  /// Where the participant's diagnostics go (a dropped sample), one line per
  /// call, from Fast DDS's threads. Empty: std::cerr.
  std::function<void(const std::string& line)> log;
};

/// Where an endpoint's partition points. Defaults to the participant's own team
/// and robot; the simulator uses other robots' numbers to serve their devices.
struct EndpointOptions {
  std::string team;  ///< empty: the participant's team
  int robot = -1;    ///< -1: the participant's robot
};

/// One service's participant on the bus.
class Participant {
 public:
  /// Creates the participant. @throws CommsError if DDS refuses (bad domain id,
  /// unusable transport, unknown XML profile) or the config is invalid.
  static std::unique_ptr<Participant> Create(const ParticipantConfig& config);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  /// A writer of T's topic in the partition @p options selects.
  /// @throws CommsError if DDS refuses the endpoint.
  template <typename T>
  std::unique_ptr<Writer<T>> CreateWriter(const EndpointOptions& options = {});

  /// A reader of T's topic in the partition @p options selects, with the
  /// participant's fault injection for that topic applied.
  /// @throws CommsError if DDS refuses the endpoint.
  template <typename T>
  std::unique_ptr<Reader<T>> CreateReader(const EndpointOptions& options = {});

  const ParticipantConfig& config() const;

  class Impl;

 private:
  explicit Participant(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace petrel::comms

namespace petrel::comms {

/// Loads a Fast DDS XML profiles file (as FASTRTPS_DEFAULT_PROFILES_FILE would)
/// so later participants and endpoints can use its profiles.
/// @throws CommsError if the file cannot be read or is not valid profile XML.
void LoadXmlProfiles(const std::string& file);

}  // namespace petrel::comms
