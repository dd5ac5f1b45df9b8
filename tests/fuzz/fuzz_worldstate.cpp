// The MSLWMD worldstate uplink: whatever WorldInfo the team's robots send
// (any numbers, NaN and infinities included, any bytes in names), the frame
// is one NUL-terminated JSON object that parses back to what BuildWorldState
// built (names not UTF-8 replaced), with the robots listed once each, by number.
#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fuzz_check.h"
#include "petrel/refbox/worldstate.h"

using namespace petrel;

namespace {

double AnyDouble(FuzzedDataProvider& in) {
  // Raw bits: NaN, infinities and denormals as often as anything else.
  const std::uint64_t bits = in.ConsumeIntegral<std::uint64_t>();
  double v;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

wisdom::WorldInfo AnyWorldInfo(FuzzedDataProvider& in) {
  wisdom::WorldInfo w;
  w.team = in.ConsumeRandomLengthString(40);
  w.robot = in.ConsumeIntegral<int>();
  w.stamp = wisdom::Time(wisdom::Duration(in.ConsumeIntegral<std::int64_t>()));
  w.pose = {AnyDouble(in), AnyDouble(in), AnyDouble(in)};
  w.target_pose = {AnyDouble(in), AnyDouble(in), AnyDouble(in)};
  w.velocity = {AnyDouble(in), AnyDouble(in)};
  w.angular_velocity = AnyDouble(in);
  w.battery_level = AnyDouble(in);
  w.has_ball = in.ConsumeBool();
  w.ball.visible = in.ConsumeBool();
  w.ball.position = {AnyDouble(in), AnyDouble(in)};
  w.ball.velocity = {AnyDouble(in), AnyDouble(in)};
  w.ball.confidence = AnyDouble(in);
  w.ball.age = wisdom::Duration(in.ConsumeIntegral<std::int64_t>());
  const int obstacles = in.ConsumeIntegralInRange<int>(0, 8);
  for (int i = 0; i < obstacles; ++i) {
    wisdom::Obstacle o;
    o.position = {AnyDouble(in), AnyDouble(in)};
    o.velocity = {AnyDouble(in), AnyDouble(in)};
    o.radius = AnyDouble(in);
    o.confidence = AnyDouble(in);
    w.obstacles.push_back(o);
  }
  w.role = in.ConsumeRandomLengthString(64);
  w.behavior = in.ConsumeRandomLengthString(64);
  return w;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  const std::string team = in.ConsumeRandomLengthString(40);
  std::vector<refbox::UplinkRobot> robots;
  const int n = in.ConsumeIntegralInRange<int>(0, 6);
  for (int i = 0; i < n; ++i) {
    refbox::UplinkRobot r;
    r.age = std::chrono::milliseconds(in.ConsumeIntegralInRange<int>(-10, 2000));
    r.info = AnyWorldInfo(in);
    robots.push_back(std::move(r));
  }
  std::string frame = refbox::FormatWorldStateFrame(team, robots);
  PETREL_FUZZ_CHECK(!frame.empty() && frame.back() == '\0', "no NUL at the end");
  frame.pop_back();
  PETREL_FUZZ_CHECK(frame.find('\0') == std::string::npos, "a NUL inside the frame");
  const nlohmann::json back = nlohmann::json::parse(frame, nullptr, /*allow_exceptions=*/false);
  PETREL_FUZZ_CHECK(back.is_object(), frame);
  const nlohmann::json built = refbox::BuildWorldState(team, robots);
  // Equal to what was built, once both are written the same way.
  PETREL_FUZZ_CHECK(
      back.dump() == nlohmann::json::parse(
                         built.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace))
                         .dump(),
      frame);
  PETREL_FUZZ_CHECK(back.at("type") == "worldstate", frame);
  std::size_t fresh = 0;
  for (const refbox::UplinkRobot& r : robots) fresh += r.age <= refbox::kUplinkMaxAge ? 1 : 0;
  const nlohmann::json& listed = back.at("robots");
  PETREL_FUZZ_CHECK(listed.size() == fresh, frame);
  for (std::size_t i = 1; i < listed.size(); ++i) {
    PETREL_FUZZ_CHECK(listed[i - 1].at("id").get<int>() <= listed[i].at("id").get<int>(), frame);
  }
  for (const nlohmann::json& o : back.at("obstacles")) {
    for (const char* key : {"radius", "confidence"}) {
      PETREL_FUZZ_CHECK(o.at(key).is_number() && std::isfinite(o.at(key).get<double>()), frame);
    }
  }
  return 0;
}
