// The robot file (petrel-robot --config FILE.yaml): any bytes either parse to
// a robot whose numbers are in their ranges or throw a LoadError naming the input and a line.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_check.h"
#include "service/robot_file.h"

using namespace petrel;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const services::RobotFile r = services::ParseRobotFile(text, fuzz::kInputName, "/robots");
    PETREL_FUZZ_CHECK(!r.team.empty(), "a robot without a team was accepted");
    PETREL_FUZZ_CHECK(r.robot >= 0 && r.robot <= 255, std::to_string(r.robot));
    PETREL_FUZZ_CHECK(r.team_size >= 1 && r.team_size <= 16, std::to_string(r.team_size));
    PETREL_FUZZ_CHECK(r.goalkeeper >= -1 && r.goalkeeper <= 255, std::to_string(r.goalkeeper));
    PETREL_FUZZ_CHECK(std::isfinite(r.control_hz) && r.control_hz > 0,
                      std::to_string(r.control_hz));
    PETREL_FUZZ_CHECK(std::isfinite(r.start_pose.x) && std::isfinite(r.start_pose.y) &&
                          std::isfinite(r.start_pose.theta),
                      "a start pose that is not finite was accepted");
  } catch (const cortex::LoadError& e) {
    fuzz::CheckLoadError(e);
  }
  return 0;
}
