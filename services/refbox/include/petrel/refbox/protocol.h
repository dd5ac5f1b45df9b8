#pragma once
/// @file
/// The MSL referee box's TCP protocol (RoboCup-MSL/RefBox, 2015 with JSON since
/// 2020), both ends: the box is a TCP server (port 28097); every message is a
/// JSON object terminated by a NUL byte, {"command": "FREEKICK", "targetTeam":
/// "224.16.32.201", "robotID": 0}, where targetTeam is a team's multicast
/// address or empty for both teams. Teams send their world state back on the
/// same socket (worldstate.h). The command names are wisdom's
/// (RefereeCommandName / ParseRefereeCommand): one table.
///
/// Used by petrel-refbox (the bridge, a client) and by services/referee (a box).

#include <cstddef>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "petrel/wisdom/referee_command.h"

namespace petrel::refbox {

/// The box's TCP port.
inline constexpr int kDefaultPort = 28097;
/// Default bound of one frame (without its NUL). A command frame is under 100
/// bytes and a team's worldstate a few KiB; anything longer is not a message.
inline constexpr std::size_t kDefaultMaxFrameBytes = 64 * 1024;
/// robotID values the bus can carry (wisdom::RefereeCommand::robot, -1: none).
inline constexpr int kMinRobotId = -1;
inline constexpr int kMaxRobotId = 32767;

/// Splits a TCP byte stream into NUL-terminated frames, with bounded memory.
///
/// Contract: a frame (the bytes before its NUL) of at most max_frame_bytes is
/// returned whole. A longer one is reported once, as one error, when its
/// length passes the bound (so a frame that never ends is reported too); its
/// bytes are then dropped up to and including its NUL, and the next frame is
/// read normally. The framer never holds more than max_frame_bytes bytes,
/// whatever is fed. Not thread-safe.
class NulFramer {
 public:
  /// @p max_frame_bytes >= 1.
  explicit NulFramer(std::size_t max_frame_bytes = kDefaultMaxFrameBytes);

  /// Appends @p bytes; returns every complete frame they finish, in order. For
  /// every frame that passes the bound, appends one sentence to @p errors
  /// (nullable: errors are then only counted) with the frame's first bytes.
  std::vector<std::string> Feed(std::string_view bytes, std::vector<std::string>* errors = nullptr);

  /// Bytes of the unfinished frame held now (<= max_frame_bytes()).
  std::size_t buffered() const { return partial_.size(); }
  /// True while the rest of an oversized frame is being dropped.
  bool discarding() const { return discarding_; }
  /// Oversized frames seen so far.
  std::size_t oversized_frames() const { return oversized_; }
  std::size_t max_frame_bytes() const { return max_; }
  /// Forgets the unfinished frame (a new connection starts clean).
  void Reset();

 private:
  std::size_t max_;
  std::string partial_;
  bool discarding_ = false;
  std::size_t oversized_ = 0;
};

/// Maps the box's targetTeam addresses to team names on the bus (the bridge)
/// and back (a box). Filled from "name=address" entries (--team-address).
class TeamAddresses {
 public:
  /// Adds one "name=address" entry. The name is a team name on the bus (1..31
  /// characters, no spaces or '='); the address is what the box writes in
  /// targetTeam (1..255 characters, no spaces or NUL), usually the team's
  /// multicast IPv4 address. @throws std::invalid_argument saying what was
  /// expected, also if the name or the address is already mapped.
  void Add(std::string_view entry);
  /// The team name of @p address; nullptr if unmapped.
  const std::string* NameOf(const std::string& address) const;
  /// The address of team @p name; @p name itself if unmapped.
  std::string AddressOf(const std::string& name) const;
  bool empty() const { return by_address_.empty(); }

 private:
  std::map<std::string, std::string> by_address_;
  std::map<std::string, std::string> by_name_;
};

/// Turns one RefBox JSON frame (without its NUL) into a command.
///
/// targetTeam (a string; absent or "" for both teams) is mapped through
/// @p teams; an unmapped address is kept as the team name if it fits on the
/// bus (at most 31 characters). robotID is read only for the commands that
/// name a robot (wisdom::RefereeCommandNamesRobot) and must then be an integer
/// in -1..32767; other commands ignore it. Unknown fields are ignored (later
/// boxes may add some).
/// @throws std::invalid_argument naming what is wrong and what was expected
/// (not JSON, not an object, no "command" string, an unknown command, a bad
/// targetTeam or robotID). The message does not repeat the frame.
wisdom::RefereeCommand ParseRefBoxFrame(const std::string& frame, const TeamAddresses& teams);

/// The frame a box sends for @p command (JSON + NUL), with @p target_address
/// as targetTeam ("" for both teams) and robotID the command's robot, or 0
/// when it names none (robot -1), as the box writes it.
/// @throws std::invalid_argument if command.robot is outside -1..32767.
std::string FormatRefBoxFrame(const wisdom::RefereeCommand& command,
                              const std::string& target_address);

/// At most @p max_bytes of @p frame for a message: longer frames keep their
/// start and say how long they were; control bytes are escaped.
std::string Excerpt(std::string_view frame, std::size_t max_bytes = 200);

/// A TCP endpoint given on the command line.
struct HostPort {
  std::string host;  ///< a dotted IPv4 address or a host name, not empty
  int port = 0;      ///< 1..65535
};
/// Parses "host:port" given as option @p option (for the messages).
/// @throws std::invalid_argument with a sentence saying what was expected:
/// a missing ':' or host, a port that is not a decimal number, outside
/// 1..65535 (0 is refused: the box has a fixed port).
HostPort ParseHostPort(std::string_view text, std::string_view option);

}  // namespace petrel::refbox
