// RefBox command frames (the JSON a box sends): any frame either parses to a
// command that fits the bus or throws an invalid_argument of its own (never
// the JSON library's exception); a command that parses formats back to a frame that parses to the
// same command.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "fuzz_check.h"
#include "petrel/refbox/protocol.h"
#include "petrel/wisdom/world_info.h"

using namespace petrel;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const refbox::TeamAddresses teams = [] {
    refbox::TeamAddresses t;
    t.Add("cyan=224.16.32.201");
    t.Add("magenta=224.16.32.202");
    return t;
  }();
  const std::string frame(reinterpret_cast<const char*>(data), size);
  wisdom::RefereeCommand command;
  try {
    command = refbox::ParseRefBoxFrame(frame, teams);
  } catch (const std::invalid_argument& e) {
    // Any other exception (the JSON library's own) is not caught: a finding.
    PETREL_FUZZ_CHECK(std::string(e.what()).size() > 10, e.what());
    return 0;
  }
  PETREL_FUZZ_CHECK(command.target_team.size() <= wisdom::kMaxNameLength, command.target_team);
  PETREL_FUZZ_CHECK(command.robot >= refbox::kMinRobotId && command.robot <= refbox::kMaxRobotId,
                    std::to_string(command.robot));
  std::string again = refbox::FormatRefBoxFrame(command, teams.AddressOf(command.target_team));
  PETREL_FUZZ_CHECK(!again.empty() && again.back() == '\0', again);
  again.pop_back();
  PETREL_FUZZ_CHECK(again.find('\0') == std::string::npos, again);
  wisdom::RefereeCommand back;
  try {
    back = refbox::ParseRefBoxFrame(again, teams);
  } catch (const std::invalid_argument& e) {
    fuzz::Fail("FormatRefBoxFrame() reads back", std::string(e.what()) + " in " + again);
  }
  PETREL_FUZZ_CHECK(back.command == command.command && back.target_team == command.target_team,
                    again);
  if (wisdom::RefereeCommandNamesRobot(command.command)) {
    // A command without robotID (robot -1) is written as robotID 0, as the box does.
    PETREL_FUZZ_CHECK(back.robot == (command.robot < 0 ? 0 : command.robot), again);
  }
  return 0;
}
