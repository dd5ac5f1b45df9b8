#include "view_server.h"

#include <spdlog/spdlog.h>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <deque>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <thread>
#include <vector>

namespace petrel::view {
namespace {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;
using Request = http::request<http::string_body>;
using Response = http::response<http::string_body>;

// The request's target as a std::string_view (Beast 1.74 has its own).
std::string_view TargetOf(const Request& req) {
  const auto target = req.target();
  return std::string_view(target.data(), target.size());
}

// Messages waiting for a slow client beyond this many are dropped.
constexpr std::size_t kMaxQueuedMessages = 2000;

struct Context {
  Feed* feed;
  NetDrawings* nets;
  std::string web_dir;
  std::string field_json;
};

std::string_view ContentType(std::string_view name) {
  auto ends = [name](std::string_view ext) {
    return name.size() >= ext.size() && name.substr(name.size() - ext.size()) == ext;
  };
  if (ends(".html")) return "text/html; charset=utf-8";
  if (ends(".js") || ends(".mjs")) return "text/javascript; charset=utf-8";
  if (ends(".css")) return "text/css; charset=utf-8";
  if (ends(".svg")) return "image/svg+xml";
  if (ends(".json")) return "application/json";
  if (ends(".png")) return "image/png";
  return "application/octet-stream";
}

// A file name the web folder may serve: no folders, no "..".
bool IsPlainFileName(std::string_view name) {
  if (name.empty() || name.front() == '.') return false;
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '-' || c == '_';
    if (!ok) return false;
  }
  return true;
}

Response MakeResponse(const Request& req, http::status status, std::string_view type,
                      std::string body) {
  Response res{status, req.version()};
  res.set(http::field::server, "petrel-view");
  res.set(http::field::content_type, beast::string_view(type.data(), type.size()));
  res.set(http::field::cache_control, "no-store");
  res.keep_alive(req.keep_alive());
  res.body() = std::move(body);
  res.prepare_payload();
  return res;
}

Response NotFound(const Request& req, std::string_view what) {
  return MakeResponse(req, http::status::not_found, "text/plain",
                      "not found: " + std::string(what) + "\n");
}

Response Handle(const Context& context, const Request& req) {
  if (req.method() != http::verb::get && req.method() != http::verb::head) {
    return MakeResponse(req, http::status::method_not_allowed, "text/plain", "GET only\n");
  }
  std::string_view target = TargetOf(req);
  target = target.substr(0, target.find('?'));
  if (target == "/field.json")
    return MakeResponse(req, http::status::ok, "application/json", context.field_json);
  if (target == "/nets.json") {
    return MakeResponse(req, http::status::ok, "application/json",
                        nlohmann::json(context.nets->Names()).dump());
  }
  constexpr std::string_view kNet = "/net/";
  if (target.substr(0, kNet.size()) == kNet) {
    std::string_view file = target.substr(kNet.size());
    const auto dot = file.rfind('.');
    if (dot == std::string_view::npos) return NotFound(req, target);
    const std::string name(file.substr(0, dot));
    const std::string_view ext = file.substr(dot);
    try {
      if (ext == ".svg") {
        if (auto svg = context.nets->Svg(name)) {
          return MakeResponse(req, http::status::ok, "image/svg+xml", std::move(*svg));
        }
      } else if (ext == ".json") {
        if (auto places = context.nets->Places(name)) {
          return MakeResponse(req, http::status::ok, "application/json", places->dump());
        }
      }
    } catch (const std::exception& e) {
      spdlog::error("drawing net {}: {}", name, e.what());
      return MakeResponse(req, http::status::internal_server_error, "text/plain",
                          std::string("cannot draw net ") + name + ": " + e.what() + "\n");
    }
    return NotFound(req, "net " + name + " (not in --nets)");
  }
  std::string name = target == "/" ? "index.html" : std::string(target.substr(1));
  if (!IsPlainFileName(name)) return NotFound(req, target);
  std::ifstream file(context.web_dir + "/" + name, std::ios::binary);
  if (!file) return NotFound(req, target);
  std::ostringstream content;
  content << file.rdbuf();
  return MakeResponse(req, http::status::ok, ContentType(name), content.str());
}

// One client's WebSocket: the feed's messages out, control messages in.
class WebSocketSession : public std::enable_shared_from_this<WebSocketSession> {
 public:
  WebSocketSession(tcp::socket&& socket, const Context* context)
      : ws_(std::move(socket)), context_(context) {}

  void Run(Request req) {
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_.async_accept(req,
                     beast::bind_front_handler(&WebSocketSession::OnAccept, shared_from_this()));
  }

 private:
  void OnAccept(beast::error_code ec) {
    if (ec) return;
    try {
      peer_ = beast::get_lowest_layer(ws_).socket().remote_endpoint().port();
    } catch (const std::exception&) {
    }
    std::weak_ptr<WebSocketSession> weak = shared_from_this();
    auto executor = ws_.get_executor();
    subscription_ =
        context_->feed->Subscribe([weak, executor](std::shared_ptr<const std::string> text) {
          net::post(executor, [weak, text = std::move(text)]() mutable {
            if (auto self = weak.lock()) self->Queue(std::move(text));
          });
        });
    DoRead();
  }

  void Queue(std::shared_ptr<const std::string> text) {
    if (closed_) return;
    if (queue_.size() >= kMaxQueuedMessages) {
      ++dropped_;
      return;
    }
    queue_.push_back(std::move(text));
    if (queue_.size() == 1) DoWrite();
  }

  void DoWrite() {
    ws_.text(true);
    ws_.async_write(net::buffer(*queue_.front()),
                    beast::bind_front_handler(&WebSocketSession::OnWrite, shared_from_this()));
  }

  void OnWrite(beast::error_code ec, std::size_t) {
    if (ec || closed_) {
      Close(/*writing=*/false);
      return;
    }
    queue_.pop_front();
    if (!queue_.empty()) DoWrite();
  }

  void DoRead() {
    ws_.async_read(buffer_,
                   beast::bind_front_handler(&WebSocketSession::OnRead, shared_from_this()));
  }

  void OnRead(beast::error_code ec, std::size_t) {
    if (ec) {  // closed by the client, or the connection broke
      Close(/*writing=*/!queue_.empty());
      return;
    }
    const std::string text = beast::buffers_to_string(buffer_.data());
    buffer_.consume(buffer_.size());
    HandleClientMessage(text);
    DoRead();
  }

  // A malformed message is answered with an error and logged once per client.
  void HandleClientMessage(const std::string& text) {
    try {
      const nlohmann::json message = nlohmann::json::parse(text);
      if (!message.is_object() || !message.contains("type") || !message["type"].is_string()) {
        throw std::invalid_argument("expected a JSON object with a string \"type\"");
      }
      if (subscription_) subscription_->OnControl(message);
    } catch (const std::exception& e) {
      const std::string what = std::string("bad message: ") + e.what();
      if (!logged_bad_message_) {
        logged_bad_message_ = true;
        spdlog::warn("client :{}: {} (later bad messages of this client are not logged)", peer_,
                     what);
      }
      Queue(ControlMessage("error", {{"message", what}}));
    }
  }

  // Stops the stream. While a write is in flight (@p writing) its message,
  // the queue's front, stays until the write ends.
  void Close(bool writing) {
    closed_ = true;
    queue_.erase(writing ? std::next(queue_.begin()) : queue_.begin(), queue_.end());
    subscription_.reset();
    if (dropped_ > 0) {
      spdlog::warn("client :{}: {} messages dropped (it read too slowly)", peer_, dropped_);
      dropped_ = 0;
    }
  }

  websocket::stream<beast::tcp_stream> ws_;
  const Context* context_;
  beast::flat_buffer buffer_;
  std::deque<std::shared_ptr<const std::string>> queue_;
  std::unique_ptr<FeedSubscription> subscription_;
  bool closed_ = false;
  bool logged_bad_message_ = false;
  std::size_t dropped_ = 0;
  unsigned short peer_ = 0;
};

// One HTTP connection: requests answered in turn, or upgraded to /ws.
class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket&& socket, const Context* context)
      : stream_(std::move(socket)), context_(context) {}

  void Run() {
    net::dispatch(stream_.get_executor(),
                  beast::bind_front_handler(&HttpSession::DoRead, shared_from_this()));
  }

 private:
  void DoRead() {
    request_ = {};
    stream_.expires_after(std::chrono::seconds(30));
    http::async_read(stream_, buffer_, request_,
                     beast::bind_front_handler(&HttpSession::OnRead, shared_from_this()));
  }

  void OnRead(beast::error_code ec, std::size_t) {
    if (ec == http::error::end_of_stream) {
      stream_.socket().shutdown(tcp::socket::shutdown_send, ec);
      return;
    }
    if (ec) return;
    if (websocket::is_upgrade(request_)) {
      std::string_view target = TargetOf(request_);
      if (target.substr(0, target.find('?')) == "/ws") {
        stream_.expires_never();
        std::make_shared<WebSocketSession>(stream_.release_socket(), context_)
            ->Run(std::move(request_));
        return;
      }
    }
    auto response = std::make_shared<Response>(Handle(*context_, request_));
    if (request_.method() == http::verb::head) response->body().clear();
    http::async_write(
        stream_, *response,
        [self = shared_from_this(), response](beast::error_code write_ec, std::size_t) {
          if (write_ec) return;
          if (!response->keep_alive()) {
            beast::error_code ignored;
            self->stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
            return;
          }
          self->DoRead();
        });
  }

  beast::tcp_stream stream_;
  const Context* context_;
  beast::flat_buffer buffer_;
  Request request_;
};

}  // namespace

class ViewServer::Impl {
 public:
  Impl(const ViewServerOptions& options, Feed* feed, NetDrawings* nets, nlohmann::json field)
      : context_{feed, nets, options.web_dir, field.dump()}, acceptor_(ioc_) {
    beast::error_code ec;
    tcp::resolver resolver(ioc_);
    const auto found =
        resolver.resolve(options.host, std::to_string(options.port), tcp::resolver::passive, ec);
    if (ec || found.empty()) {
      throw std::runtime_error("--host: cannot resolve '" + options.host + "': " + ec.message());
    }
    const tcp::endpoint endpoint = found.begin()->endpoint();
    acceptor_.open(endpoint.protocol(), ec);
    if (!ec) acceptor_.set_option(net::socket_base::reuse_address(true), ec);
    if (!ec) acceptor_.bind(endpoint, ec);
    if (!ec) acceptor_.listen(net::socket_base::max_listen_connections, ec);
    if (ec) {
      throw std::runtime_error("cannot listen on " + options.host + ":" +
                               std::to_string(options.port) + ": " + ec.message());
    }
    port_ = acceptor_.local_endpoint().port();
    DoAccept();
    for (int i = 0; i < 2; ++i) threads_.emplace_back([this] { ioc_.run(); });
  }

  ~Impl() { Stop(); }

  void Stop() {
    if (stopped_) return;
    stopped_ = true;
    ioc_.stop();
    for (auto& t : threads_) t.join();
    threads_.clear();
  }

  int port() const { return port_; }

 private:
  void DoAccept() {
    acceptor_.async_accept(net::make_strand(ioc_), [this](beast::error_code ec, tcp::socket s) {
      if (!ec) std::make_shared<HttpSession>(std::move(s), &context_)->Run();
      if (acceptor_.is_open()) DoAccept();
    });
  }

  Context context_;
  net::io_context ioc_;
  tcp::acceptor acceptor_;
  std::vector<std::thread> threads_;
  int port_ = 0;
  bool stopped_ = false;
};

ViewServer::ViewServer(const ViewServerOptions& options, Feed* feed, NetDrawings* nets,
                       nlohmann::json field)
    : impl_(std::make_unique<Impl>(options, feed, nets, std::move(field))) {}
ViewServer::~ViewServer() = default;
int ViewServer::port() const {
  return impl_->port();
}
void ViewServer::Stop() {
  impl_->Stop();
}

}  // namespace petrel::view
