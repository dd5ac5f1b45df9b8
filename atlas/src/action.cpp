#include "petrel/atlas/action.h"

#include <stdexcept>
#include <string>

#include "petrel/atlas/action_host.h"

namespace petrel::atlas {
namespace {

std::string Where(const cortex::ActionContext& engine) {
  return std::string(engine.net_path()) + ":" + std::string(engine.action_name());
}

ActionHost& HostOf(ActionHost* host) {
  if (host == nullptr) {
    throw std::logic_error("atlas action stepped without a host (register it with RegisterAction)");
  }
  return *host;
}

}  // namespace

const char* ActionStatusName(ActionStatus s) {
  switch (s) {
    case ActionStatus::kRunning: return "running";
    case ActionStatus::kSucceeded: return "succeeded";
    case ActionStatus::kFailed: return "failed";
  }
  return "?";
}

void Action::Start(cortex::ActionContext& engine) {
  if (where_.empty()) where_ = Where(engine);  // an instance serves one place
  status_ = ActionStatus::kRunning;
  failure_reported_ = false;
  note_.clear();
  OnStart(HostOf(host_).context());
}

void Action::Step(cortex::ActionContext& engine) {
  ActionHost& host = HostOf(host_);
  if (where_.empty()) where_ = Where(engine);
  const std::string& where = where_;
  ActionOutput* out = host.RequestFor(*this, where);
  status_ = Act(host.context(), out);
  host.NoteResult(out, status_);
  note_ = out->note;
  if (status_ == ActionStatus::kFailed && !failure_reported_) {
    host.ReportFailure(where, note_);
    failure_reported_ = true;
  }
}

void Action::Stop(cortex::ActionContext& /*engine*/) {
  OnStop(HostOf(host_).context());
}

}  // namespace petrel::atlas
