#pragma once
/// @file
/// petrel-view's HTTP and WebSocket server (Boost.Beast on asio): the page's
/// files from the web folder, the field as JSON, the nets' drawings, and one
/// WebSocket (/ws) per client carrying a feed's messages as JSON text.
///
/// Routes: GET /, /<file> (the web folder; names of letters, digits, '.',
/// '-', '_'), /field.json, /nets.json, /net/<Name>.svg, /net/<Name>.json,
/// and /ws (WebSocket upgrade).

#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "feed.h"
#include "net_drawings.h"

namespace petrel::view {

struct ViewServerOptions {
  std::string host = "127.0.0.1";
  int port = 0;         ///< 0: any free port (port() says which)
  std::string web_dir;  ///< the page's files
};

class ViewServer {
 public:
  /// Listens on host:port and serves with two threads. @p feed and @p nets
  /// must outlive the server; call feed->Stop() before destroying it.
  /// @throws std::runtime_error naming host and port if it cannot listen.
  ViewServer(const ViewServerOptions& options, Feed* feed, NetDrawings* nets, nlohmann::json field);
  ~ViewServer();
  ViewServer(const ViewServer&) = delete;
  ViewServer& operator=(const ViewServer&) = delete;

  /// The port it listens on.
  int port() const;
  /// Stops serving: closes the listener and every connection, joins the threads.
  void Stop();

  class Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace petrel::view
