#include "petrel/atlas/action_host.h"

#include <algorithm>

namespace petrel::atlas {

void ActionHost::BeginTick() {
  commanded_ = false;
  commander_.clear();
  commander_status_ = ActionStatus::kSucceeded;
}

ActionOutput* ActionHost::RequestFor(const Action& /*action*/, std::string_view where) {
  if (!commanded_) {
    commanded_ = true;
    commander_.assign(where);
    command_ = ActionOutput{};
    return &command_;
  }
  std::string conflict = std::string(where) + " and " + commander_ +
                         " wanted the body in the same tick; " + commander_ + " commanded";
  if (std::find(conflicts_.begin(), conflicts_.end(), conflict) == conflicts_.end()) {
    conflicts_.push_back(std::move(conflict));
  }
  scratch_ = ActionOutput{};
  return &scratch_;
}

void ActionHost::ReportFailure(std::string_view where, const std::string& note) {
  failures_.push_back(std::string(where) + ": " + (note.empty() ? "failed" : note));
}

}  // namespace petrel::atlas
