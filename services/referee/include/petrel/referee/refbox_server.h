#pragma once
/// @file
/// The box's end of the MSL RefBox protocol: a TCP server (port 28097) that
/// teams' bridges connect to. It sends every command frame to every client
/// and reads what they send back: their worldstate frames (NUL-terminated
/// JSON, "type": "worldstate"), counted per client. POSIX sockets, polled from
/// the caller's loop (no threads).

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "petrel/refbox/protocol.h"

namespace petrel::referee {

/// What one client sent.
struct RefBoxClientStats {
  std::string peer;               ///< "address:port"
  std::string team;               ///< teamName of its last worldstate ("" before one)
  std::uint64_t worldstates = 0;  ///< well-formed worldstate frames
  std::uint64_t bad_frames = 0;   ///< frames that were not a worldstate (reported once)
  bool connected = true;
};

class RefBoxServer {
 public:
  /// Listens on @p bind_address (dotted IPv4, "0.0.0.0" for every interface)
  /// and @p port (0: an ephemeral port, see port()).
  /// @throws std::runtime_error naming the address and the system's reason.
  RefBoxServer(const std::string& bind_address, int port);
  ~RefBoxServer();
  RefBoxServer(const RefBoxServer&) = delete;
  RefBoxServer& operator=(const RefBoxServer&) = delete;

  /// The port it listens on.
  int port() const { return port_; }

  /// Accepts new clients and reads what clients sent, waiting at most
  /// @p timeout_ms for something to happen. Problems of a client (a bad
  /// frame, a reset) are appended to @p messages once per client and kind
  /// (nullable); a client that closes is dropped.
  void Poll(int timeout_ms, std::vector<std::string>* messages);

  /// Sends @p frame (a whole frame, NUL included) to every connected client;
  /// a client whose socket fails is dropped. @return clients it reached.
  int Broadcast(const std::string& frame);

  /// Clients connected now.
  int clients() const;
  /// Every client seen, in the order they connected.
  const std::vector<RefBoxClientStats>& client_stats() const { return stats_; }

 private:
  struct Client {
    int fd = -1;
    std::size_t stats = 0;  // index into stats_
    refbox::NulFramer framer;
    bool reported_bad = false;
  };
  void Accept(std::vector<std::string>* messages);
  bool Read(Client* client, std::vector<std::string>* messages);  // false: drop it
  void Drop(std::size_t index);

  int listen_fd_ = -1;
  int port_ = 0;
  std::vector<Client> clients_;
  std::vector<RefBoxClientStats> stats_;
};

}  // namespace petrel::referee
