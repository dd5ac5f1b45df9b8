#include "feed.h"

namespace petrel::view {

std::shared_ptr<const std::string> SampleMessage(std::string_view topic, std::int64_t t_ns,
                                                 const nlohmann::json& sample) {
  const nlohmann::json j = {{"topic", topic}, {"t_ns", t_ns}, {"sample", sample}};
  return std::make_shared<const std::string>(j.dump());
}

std::shared_ptr<const std::string> ControlMessage(std::string_view type, nlohmann::json fields) {
  fields["type"] = type;
  return std::make_shared<const std::string>(fields.dump());
}

std::string SampleKey(std::string_view topic, const nlohmann::json& sample) {
  std::string key(topic);
  if (!sample.is_object()) return key;
  const auto team = sample.find("team");
  if (team != sample.end() && team->is_string()) key += "/" + team->get<std::string>();
  const auto robot = sample.find("robot");
  if (robot != sample.end() && robot->is_number_integer()) {
    key += "/" + std::to_string(robot->get<int>());
  }
  return key;
}

}  // namespace petrel::view
