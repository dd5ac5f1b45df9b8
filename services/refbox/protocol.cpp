#include "petrel/refbox/protocol.h"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "petrel/wisdom/world_info.h"

namespace petrel::refbox {

NulFramer::NulFramer(std::size_t max_frame_bytes)
    : max_(std::max<std::size_t>(1, max_frame_bytes)) {}

void NulFramer::Reset() {
  partial_.clear();
  discarding_ = false;
}

std::vector<std::string> NulFramer::Feed(std::string_view bytes, std::vector<std::string>* errors) {
  std::vector<std::string> frames;
  while (!bytes.empty()) {
    const std::size_t nul = bytes.find('\0');
    const std::string_view piece = bytes.substr(0, nul);
    if (discarding_) {
      // The rest of an oversized frame: drop it, up to its NUL.
    } else if (partial_.size() + piece.size() <= max_) {
      partial_.append(piece);
    } else {
      ++oversized_;
      if (errors) {
        const std::string_view held = partial_.empty() ? piece : std::string_view(partial_);
        const std::string start = Excerpt(held.substr(0, 60)) + "...";
        errors->push_back("a frame passed " + std::to_string(max_) +
                          " bytes without its NUL (starts " + start +
                          "); dropping it up to its NUL");
      }
      partial_.clear();
      partial_.shrink_to_fit();  // memory stays bounded by the limit, not by the frame
      discarding_ = true;
    }
    if (nul == std::string_view::npos) break;
    if (!discarding_) frames.push_back(std::move(partial_));
    partial_.clear();
    discarding_ = false;
    bytes.remove_prefix(nul + 1);
  }
  return frames;
}

namespace {

bool HasSpaceOrControl(std::string_view s) {
  return std::any_of(s.begin(), s.end(),
                     [](char c) { return static_cast<unsigned char>(c) <= ' ' || c == '\x7f'; });
}

}  // namespace

void TeamAddresses::Add(std::string_view entry) {
  const std::string text(entry);
  const auto eq = entry.find('=');
  if (eq == std::string_view::npos || eq == 0 || eq + 1 == entry.size()) {
    throw std::invalid_argument("--team-address '" + text +
                                "': expected name=address, e.g. cyan=224.16.32.201");
  }
  const std::string name(entry.substr(0, eq));
  const std::string address(entry.substr(eq + 1));
  if (name.size() > wisdom::kMaxNameLength || HasSpaceOrControl(name)) {
    throw std::invalid_argument("--team-address '" + text + "': the team name '" + name +
                                "' must be 1.." + std::to_string(wisdom::kMaxNameLength) +
                                " characters without spaces");
  }
  if (address.size() > 255 || HasSpaceOrControl(address) ||
      address.find('=') != std::string::npos) {
    throw std::invalid_argument("--team-address '" + text +
                                "': the address must be 1..255 characters without spaces or '='");
  }
  if (by_address_.count(address)) {
    throw std::invalid_argument("--team-address '" + text + "': address " + address +
                                " is already team " + by_address_[address] + "'s");
  }
  if (by_name_.count(name)) {
    throw std::invalid_argument("--team-address '" + text + "': team " + name +
                                " already has address " + by_name_[name]);
  }
  by_address_[address] = name;
  by_name_[name] = address;
}

const std::string* TeamAddresses::NameOf(const std::string& address) const {
  const auto it = by_address_.find(address);
  return it == by_address_.end() ? nullptr : &it->second;
}

std::string TeamAddresses::AddressOf(const std::string& name) const {
  const auto it = by_name_.find(name);
  return it == by_name_.end() ? name : it->second;
}

wisdom::RefereeCommand ParseRefBoxFrame(const std::string& frame, const TeamAddresses& teams) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(frame);
  } catch (const nlohmann::json::exception& e) {  // parse_error, and out_of_range for 1e400
    throw std::invalid_argument("not JSON (" + std::string(e.what()) +
                                "); expected an object with a \"command\"");
  }
  if (!j.is_object()) {
    throw std::invalid_argument(std::string("a JSON ") + j.type_name() +
                                ", expected an object with a \"command\"");
  }
  const auto command_it = j.find("command");
  if (command_it == j.end() || !command_it->is_string()) {
    throw std::invalid_argument("no \"command\" string; expected e.g. {\"command\": \"STOP\"}");
  }
  const std::string name = command_it->get<std::string>();
  const auto kind = wisdom::ParseRefereeCommand(name);
  if (!kind) {
    throw std::invalid_argument("unknown command '" + Excerpt(name, 40) +
                                "' (expected a RefBox command, e.g. STOP, START, KICKOFF)");
  }
  wisdom::RefereeCommand command;
  command.command = *kind;
  const auto target_it = j.find("targetTeam");
  if (target_it != j.end() && !target_it->is_null()) {
    if (!target_it->is_string()) {
      throw std::invalid_argument(std::string("targetTeam is a JSON ") + target_it->type_name() +
                                  ", expected a string (a team's address, or empty for both)");
    }
    const std::string target = target_it->get<std::string>();
    if (const std::string* mapped = teams.NameOf(target)) {
      command.target_team = *mapped;
    } else if (target.size() > wisdom::kMaxNameLength) {
      throw std::invalid_argument("targetTeam '" + Excerpt(target, 40) + "' is " +
                                  std::to_string(target.size()) +
                                  " characters and no --team-address maps it; a team name on "
                                  "the bus has at most " +
                                  std::to_string(wisdom::kMaxNameLength));
    } else {
      command.target_team = target;
    }
  }
  if (wisdom::RefereeCommandNamesRobot(*kind)) {
    const auto robot_it = j.find("robotID");
    if (robot_it != j.end()) {
      if (!robot_it->is_number_integer()) {
        throw std::invalid_argument(name + ": robotID " + Excerpt(robot_it->dump(), 40) +
                                    " is not an integer; expected -1.." +
                                    std::to_string(kMaxRobotId));
      }
      // Compared as the widest integer: 1e30 must not wrap into the range.
      const bool is_unsigned = robot_it->is_number_unsigned();
      const auto u = is_unsigned ? robot_it->get<std::uint64_t>() : 0;
      const auto s = is_unsigned ? 0 : robot_it->get<std::int64_t>();
      if ((is_unsigned && u > static_cast<std::uint64_t>(kMaxRobotId)) ||
          (!is_unsigned && (s < kMinRobotId || s > kMaxRobotId))) {
        throw std::invalid_argument(name + ": robotID " + robot_it->dump() + " is outside -1.." +
                                    std::to_string(kMaxRobotId));
      }
      command.robot = is_unsigned ? static_cast<int>(u) : static_cast<int>(s);
    }
  }
  return command;
}

std::string FormatRefBoxFrame(const wisdom::RefereeCommand& command,
                              const std::string& target_address) {
  if (command.robot < kMinRobotId || command.robot > kMaxRobotId) {
    throw std::invalid_argument("robot " + std::to_string(command.robot) + " is outside -1.." +
                                std::to_string(kMaxRobotId));
  }
  const nlohmann::json j = {{"command", wisdom::RefereeCommandName(command.command)},
                            {"targetTeam", target_address},
                            {"robotID", command.robot < 0 ? 0 : command.robot}};
  return j.dump() + '\0';
}

std::string Excerpt(std::string_view frame, std::size_t max_bytes) {
  std::string out;
  for (const char c : frame.substr(0, max_bytes)) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02x", u);
      out += escaped;
    } else {
      out += c;
    }
  }
  if (frame.size() > max_bytes) {
    out += "... (" + std::to_string(frame.size()) + " bytes)";
  }
  return out;
}

HostPort ParseHostPort(std::string_view text, std::string_view option) {
  const std::string where = std::string(option) + " '" + std::string(text) + "'";
  const auto colon = text.rfind(':');
  if (colon == std::string_view::npos) {
    throw std::invalid_argument(
        where + ": expected host:port, e.g. 192.168.1.10:" + std::to_string(kDefaultPort));
  }
  HostPort out;
  out.host = std::string(text.substr(0, colon));
  const std::string_view port = text.substr(colon + 1);
  if (out.host.empty()) {
    throw std::invalid_argument(where + ": the host is missing; expected host:port");
  }
  if (port.empty()) {
    throw std::invalid_argument(where + ": the port is missing; expected host:port, e.g. " +
                                out.host + ":" + std::to_string(kDefaultPort));
  }
  if (port.size() > 5 ||
      !std::all_of(port.begin(), port.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    throw std::invalid_argument(where + ": port '" + std::string(port) +
                                "' is not a number in 1..65535");
  }
  out.port = std::stoi(std::string(port));
  if (out.port < 1 || out.port > 65535) {
    throw std::invalid_argument(where + ": port " + std::string(port) + " is outside 1..65535");
  }
  return out;
}

}  // namespace petrel::refbox
