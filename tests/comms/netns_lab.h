#pragma once
/// @file
/// NetnsLab: network namespaces made by one of deploy/netns's scripts for the
/// length of a test (up when made, down when destroyed), and the command lines
/// that run a program, or petrel-bus, inside one of them. Needs root; a test
/// skips when ok() is false.

#include <unistd.h>

#include <chrono>
#include <string>
#include <utility>
#include <vector>

#include "petrel/testing/subprocess.h"

namespace petrel::testing {

class NetnsLab {
 public:
  /// Runs `deploy/netns/SCRIPT up NAME UP_ARGS...` (NAME from @p prefix and
  /// this process' id) when this process is root.
  NetnsLab(const std::string& script, const std::string& prefix, std::vector<std::string> up_args)
      : script_(std::string(PETREL_SOURCE_DIR) + "/deploy/netns/" + script),
        name_(prefix + std::to_string(getpid() % 100000)) {
    if (geteuid() != 0) {
      why_not_ = "network namespaces need root";
      return;
    }
    std::vector<std::string> argv = {script_, "up", name_};
    argv.insert(argv.end(), up_args.begin(), up_args.end());
    Subprocess up(argv);
    if (up.Wait(std::chrono::seconds(30)) != 0) {
      why_not_ = "cannot create network namespaces here";
      return;
    }
    ok_ = true;
  }
  ~NetnsLab() {
    if (!ok_) return;
    Subprocess down({script_, "down", name_});
    down.Wait(std::chrono::seconds(30));
  }
  NetnsLab(const NetnsLab&) = delete;
  NetnsLab& operator=(const NetnsLab&) = delete;

  bool ok() const { return ok_; }
  /// Why the lab could not be made (empty when ok()).
  const std::string& why_not() const { return why_not_; }
  const std::string& name() const { return name_; }
  const std::string& script() const { return script_; }

  /// @p argv run inside namespace NAME_@p ns.
  std::vector<std::string> In(const std::string& ns, std::vector<std::string> argv) const {
    argv.insert(argv.begin(), {"ip", "netns", "exec", name_ + "_" + ns});
    return argv;
  }
  /// petrel-bus inside NAME_@p ns on @p domain as robot @p robot of team cyan
  /// over UDP, with @p bus_options (e.g. a Discovery Server) and then @p rest.
  std::vector<std::string> Bus(const std::string& ns, int domain, int robot,
                               const std::vector<std::string>& bus_options,
                               const std::vector<std::string>& rest) const {
    std::vector<std::string> argv = {BinPath("petrel-bus"),
                                     "--domain",
                                     std::to_string(domain),
                                     "--team",
                                     "cyan",
                                     "--robot",
                                     std::to_string(robot),
                                     "--transport",
                                     "udp"};
    argv.insert(argv.end(), bus_options.begin(), bus_options.end());
    argv.insert(argv.end(), rest.begin(), rest.end());
    return In(ns, argv);
  }

 private:
  std::string script_;
  std::string name_;
  std::string why_not_;
  bool ok_ = false;
};

}  // namespace petrel::testing
