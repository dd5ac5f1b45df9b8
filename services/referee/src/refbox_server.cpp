#include "petrel/referee/refbox_server.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace petrel::referee {
namespace {

std::runtime_error SystemError(const std::string& what) {
  return std::runtime_error(what + ": " + std::strerror(errno));
}

}  // namespace

RefBoxServer::RefBoxServer(const std::string& bind_address, int port) {
  if (port < 0 || port > 65535) {
    throw std::runtime_error("RefBox server: port " + std::to_string(port) +
                             " (expected 0..65535, 0 for any free port)");
  }
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  if (inet_pton(AF_INET, bind_address.c_str(), &addr.sin_addr) != 1) {
    throw std::runtime_error("RefBox server: bind address '" + bind_address +
                             "' (expected a dotted IPv4 address, 0.0.0.0 for every interface)");
  }
  listen_fd_ = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  if (listen_fd_ < 0) throw SystemError("RefBox server: socket");
  const int one = 1;
  setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  if (bind(listen_fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 ||
      listen(listen_fd_, 8) != 0) {
    const auto e =
        SystemError("RefBox server: cannot listen on " + bind_address + ":" + std::to_string(port));
    close(listen_fd_);
    throw e;
  }
  socklen_t len = sizeof addr;
  getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&addr), &len);
  port_ = ntohs(addr.sin_port);
}

RefBoxServer::~RefBoxServer() {
  for (Client& c : clients_) close(c.fd);
  if (listen_fd_ >= 0) close(listen_fd_);
}

int RefBoxServer::clients() const {
  return static_cast<int>(clients_.size());
}

void RefBoxServer::Accept(std::vector<std::string>* messages) {
  for (;;) {
    sockaddr_in peer{};
    socklen_t len = sizeof peer;
    const int fd =
        accept4(listen_fd_, reinterpret_cast<sockaddr*>(&peer), &len, SOCK_CLOEXEC | SOCK_NONBLOCK);
    if (fd < 0) return;  // EAGAIN: nobody else waits
    const int one = 1;
    setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    char text[INET_ADDRSTRLEN] = {};
    inet_ntop(AF_INET, &peer.sin_addr, text, sizeof text);
    RefBoxClientStats s;
    s.peer = std::string(text) + ":" + std::to_string(ntohs(peer.sin_port));
    stats_.push_back(s);
    Client c;
    c.fd = fd;
    c.stats = stats_.size() - 1;
    clients_.push_back(std::move(c));
    if (messages) messages->push_back("client " + s.peer + " connected");
  }
}

bool RefBoxServer::Read(Client* client, std::vector<std::string>* messages) {
  RefBoxClientStats& s = stats_[client->stats];
  char buffer[8192];
  for (;;) {
    const ssize_t n = read(client->fd, buffer, sizeof buffer);
    if (n == 0) return false;
    if (n < 0) {
      if (errno == EAGAIN || errno == EWOULDBLOCK) return true;
      if (errno == EINTR) continue;
      if (messages) messages->push_back("client " + s.peer + ": " + std::strerror(errno));
      return false;
    }
    std::vector<std::string> errors;
    const std::vector<std::string> frames =
        client->framer.Feed(std::string_view(buffer, static_cast<std::size_t>(n)), &errors);
    s.bad_frames += errors.size();  // oversized ones
    for (const std::string& frame : frames) {
      nlohmann::json j = nlohmann::json::parse(frame, nullptr, false);
      if (j.is_object() && j.value("type", "") == "worldstate" && j.contains("teamName") &&
          j["teamName"].is_string()) {
        ++s.worldstates;
        s.team = j["teamName"].get<std::string>();
        continue;
      }
      ++s.bad_frames;
      errors.push_back("a frame that is not a worldstate: " + refbox::Excerpt(frame));
    }
    if (!errors.empty() && !client->reported_bad && messages) {
      client->reported_bad = true;
      messages->push_back("client " + s.peer + " sent " + errors.front() +
                          " (further bad frames of this client are only counted)");
    }
  }
}

void RefBoxServer::Drop(std::size_t index) {
  stats_[clients_[index].stats].connected = false;
  close(clients_[index].fd);
  clients_.erase(clients_.begin() + static_cast<std::ptrdiff_t>(index));
}

void RefBoxServer::Poll(int timeout_ms, std::vector<std::string>* messages) {
  std::vector<pollfd> fds;
  fds.push_back({listen_fd_, POLLIN, 0});
  for (const Client& c : clients_) fds.push_back({c.fd, POLLIN, 0});
  if (poll(fds.data(), fds.size(), timeout_ms) <= 0) return;
  // Clients first (indices match fds[1..]), then new ones.
  for (std::size_t i = clients_.size(); i-- > 0;) {
    if (fds[i + 1].revents == 0) continue;
    if (!Read(&clients_[i], messages)) {
      if (messages) messages->push_back("client " + stats_[clients_[i].stats].peer + " left");
      Drop(i);
    }
  }
  if (fds[0].revents & POLLIN) Accept(messages);
}

int RefBoxServer::Broadcast(const std::string& frame) {
  int reached = 0;
  for (std::size_t i = clients_.size(); i-- > 0;) {
    std::size_t sent = 0;
    bool failed = false;
    while (sent < frame.size()) {
      const ssize_t n =
          send(clients_[i].fd, frame.data() + sent, frame.size() - sent, MSG_NOSIGNAL);
      if (n > 0) {
        sent += static_cast<std::size_t>(n);
      } else if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) {
        pollfd p{clients_[i].fd, POLLOUT, 0};
        if (poll(&p, 1, 1000) <= 0) {  // a client that reads nothing for 1 s is gone
          failed = true;
          break;
        }
      } else {
        failed = true;
        break;
      }
    }
    if (failed) {
      Drop(i);
    } else {
      ++reached;
    }
  }
  return reached;
}

}  // namespace petrel::referee
