#include "petrel/wisdom/commitment.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace petrel::wisdom {

const char* CommitmentPhaseName(CommitmentPhase phase) {
  switch (phase) {
    case CommitmentPhase::kIdle: return "Idle";
    case CommitmentPhase::kRequesting: return "Requesting";
    case CommitmentPhase::kAccepted: return "Accepted";
    case CommitmentPhase::kMustCommit: return "MustCommit";
    case CommitmentPhase::kAwaitingCommitted: return "AwaitingCommitted";
    case CommitmentPhase::kCommitted: return "Committed";
    case CommitmentPhase::kRejected: return "Rejected";
    case CommitmentPhase::kPartnerStopped: return "PartnerStopped";
  }
  return "?";
}

Duration CommitmentTimers::RequestLifetime(RelationalBehavior behavior) const {
  switch (behavior) {
    case RelationalBehavior::kStaticPass: return static_pass_request_wait;
    case RelationalBehavior::kShortPass:
    case RelationalBehavior::kLongPass: return 2 * dynamic_pass_request_repeat;
    case RelationalBehavior::kCustom: break;
  }
  return request_wait;
}

Commitment::Commitment(std::string team, int robot, CommitmentTimers timers)
    : team_(std::move(team)), robot_(robot), timers_(timers) {}

CommitmentPhase Commitment::phase() const {
  if (role_ == CommitmentRole::kNone) return CommitmentPhase::kIdle;
  if (partner_stopped_) return CommitmentPhase::kPartnerStopped;
  if (role_ == CommitmentRole::kAccepter && reject_received_) return CommitmentPhase::kRejected;
  if (sent_committed_ && partner_committed_) return CommitmentPhase::kCommitted;
  if (role_ == CommitmentRole::kRequester) {
    if (partner_ < 0) return CommitmentPhase::kRequesting;
    return partner_committed_ ? CommitmentPhase::kMustCommit : CommitmentPhase::kAwaitingCommitted;
  }
  if (sent_committed_) return CommitmentPhase::kAwaitingCommitted;
  return confirm_received_ || partner_committed_ ? CommitmentPhase::kMustCommit
                                                 : CommitmentPhase::kAccepted;
}

bool Commitment::IsAcceptor(int robot) const {
  return std::find(acceptors_.begin(), acceptors_.end(), robot) != acceptors_.end();
}

// Queues one message; the actions, not this, move the protocol timers (a
// late acceptor's automatic REJECT must not restart them).
void Commitment::Send(CommitmentKind kind, int addressee, Time now) {
  CommitmentMessage m;
  m.team = team_;
  m.sender = robot_;
  m.addressee = addressee;
  m.kind = kind;
  m.behavior = behavior_;
  m.custom_behavior = custom_behavior_;
  m.attempt = attempt_;
  m.requester = requester_;
  m.sequence = next_sequence_++;
  m.stamp = now;
  outbox_.push_back(std::move(m));
}

void Commitment::Enter(CommitmentRole role, RelationalBehavior behavior, const std::string& custom,
                       int requester, std::uint32_t attempt, Time now) {
  Reset(now);
  role_ = role;
  behavior_ = behavior;
  custom_behavior_ = custom;
  requester_ = requester;
  attempt_ = attempt;
  partner_ = role == CommitmentRole::kAccepter ? requester : -1;
  attempt_start_ = now;
  last_step_ = now;
}

void Commitment::Reset(Time now) {
  role_ = CommitmentRole::kNone;
  requester_ = -1;
  attempt_ = 0;
  partner_ = -1;
  sent_confirm_ = false;
  sent_committed_ = false;
  acceptors_.clear();
  confirm_received_ = false;
  reject_received_ = false;
  partner_committed_ = false;
  partner_stopped_ = false;
  committed_since_ = Time{0};
  committed_since_set_ = false;
  request_sent_ = Time{0};
  first_accept_ = Time{0};
  last_step_ = now;
  ++epoch_;
}

void Commitment::UpdateCommittedSince(Time now) {
  if (sent_committed_ && partner_committed_ && !committed_since_set_) {
    committed_since_ = now;
    committed_since_set_ = true;
  }
}

void Commitment::Receive(const CommitmentMessage& message, Time now) {
  if (message.team != team_ || message.sender == robot_ || !message.IsFor(robot_)) return;
  const bool this_attempt =
      active() && message.requester == requester_ && message.attempt == attempt_;

  switch (message.kind) {
    case CommitmentKind::kRequest: {
      // A new request from the partner means it left our attempt.
      if (active() && message.sender == partner_ && !this_attempt) partner_stopped_ = true;
      // A repeat of a request this robot already answered is not a new one
      // (a restarted requester counts its attempts from 1 again: only recent
      // answers count).
      const auto answered = answered_.find(message.requester);
      if (this_attempt ||
          (answered != answered_.end() && message.attempt == answered->second.message.attempt &&
           now - answered->second.received <= timers_.RequestLifetime(message.behavior))) {
        return;
      }
      const auto it = pending_.find(message.requester);
      // An older attempt delivered late must not replace the newer one.
      if (it != pending_.end() && it->second.message.attempt > message.attempt &&
          now - it->second.received <= timers_.RequestLifetime(it->second.message.behavior)) {
        return;
      }
      pending_[message.requester] = PendingRequest{message, now};
      return;
    }
    case CommitmentKind::kAccept:
      if (!this_attempt || role_ != CommitmentRole::kRequester) return;
      if (partner_ < 0) {
        if (acceptors_.empty()) first_accept_ = now;
        if (!IsAcceptor(message.sender)) acceptors_.push_back(message.sender);
      } else if (message.sender != partner_) {
        Send(CommitmentKind::kReject, message.sender, now);  // too late: the partner is chosen
      }
      return;
    case CommitmentKind::kConfirm:
      if (this_attempt && role_ == CommitmentRole::kAccepter && message.sender == partner_) {
        confirm_received_ = true;
      }
      return;
    case CommitmentKind::kReject:
      if (this_attempt && role_ == CommitmentRole::kAccepter && message.sender == partner_) {
        reject_received_ = true;
      }
      return;
    case CommitmentKind::kCommitted:
      if (this_attempt && partner_ >= 0 && message.sender == partner_) {
        partner_committed_ = true;
        UpdateCommittedSince(now);
      }
      return;
    case CommitmentKind::kStopped: {
      const auto it = pending_.find(message.requester);
      if (it != pending_.end() && it->second.message.attempt == message.attempt) pending_.erase(it);
      if (!this_attempt) return;
      if (message.sender == partner_) {
        partner_stopped_ = true;
      } else if (role_ == CommitmentRole::kRequester && partner_ < 0) {
        acceptors_.erase(std::remove(acceptors_.begin(), acceptors_.end(), message.sender),
                         acceptors_.end());
      }
      return;
    }
  }
}

void Commitment::SendRequest(RelationalBehavior behavior, Time now, const std::string& custom) {
  Enter(CommitmentRole::kRequester, behavior, custom, robot_, next_attempt_++, now);
  Send(CommitmentKind::kRequest, kBroadcast, now);
  request_sent_ = now;
  last_step_ = now;
}

void Commitment::Update(Time now) {
  if (role_ == CommitmentRole::kRequester && partner_ < 0 && IsDynamicPass(behavior_) &&
      now - request_sent_ >= timers_.dynamic_pass_request_repeat) {
    Send(CommitmentKind::kRequest, kBroadcast, now);
    request_sent_ = now;
  }
}

void Commitment::SendConfirm(int partner, Time now) {
  if (role_ != CommitmentRole::kRequester || partner_ >= 0 || !IsAcceptor(partner)) {
    throw std::logic_error("Commitment::SendConfirm: robot " + std::to_string(partner) +
                           " is not an acceptor of a pending request");
  }
  partner_ = partner;
  sent_confirm_ = true;
  Send(CommitmentKind::kConfirm, partner, now);
  for (int other : acceptors_) {
    if (other != partner) Send(CommitmentKind::kReject, other, now);
  }
  last_step_ = now;
}

void Commitment::SendAccept(Time now, const std::vector<RelationalBehavior>& behaviors,
                            int requester) {
  std::optional<PendingRequest> request;
  if (requester < 0) {
    request = NewestPendingRequest(now, behaviors);
  } else {
    const auto it = pending_.find(requester);
    if (it != pending_.end() &&
        now - it->second.received <= timers_.RequestLifetime(it->second.message.behavior) &&
        (behaviors.empty() || std::find(behaviors.begin(), behaviors.end(),
                                        it->second.message.behavior) != behaviors.end())) {
      request = it->second;
    }
  }
  if (!request) throw std::logic_error("Commitment::SendAccept: no pending request to accept");
  const CommitmentMessage& m = request->message;
  Enter(CommitmentRole::kAccepter, m.behavior, m.custom_behavior, m.requester, m.attempt, now);
  request_received_ = request->received;
  pending_.erase(m.requester);
  answered_[m.requester] = PendingRequest{m, now};
  Send(CommitmentKind::kAccept, m.requester, now);
  last_step_ = now;
}

Time Commitment::ConfirmDeadline() const {
  if (behavior_ == RelationalBehavior::kStaticPass) {
    return std::max(last_step_ + timers_.confirm_wait,
                    request_received_ + timers_.static_pass_request_wait + timers_.confirm_wait);
  }
  return last_step_ + timers_.confirm_wait;
}

void Commitment::SendCommitted(Time now, int partner) {
  if (!active()) throw std::logic_error("Commitment::SendCommitted: no attempt in progress");
  if (role_ == CommitmentRole::kRequester && partner_ < 0) {
    if (!IsAcceptor(partner)) {
      throw std::logic_error("Commitment::SendCommitted: robot " + std::to_string(partner) +
                             " is not an acceptor");
    }
    partner_ = partner;
    Send(CommitmentKind::kCommitted, partner_, now);
    for (int other : acceptors_) {
      if (other != partner_) Send(CommitmentKind::kReject, other, now);
    }
  } else {
    Send(CommitmentKind::kCommitted, partner_, now);
  }
  sent_committed_ = true;
  last_step_ = now;
  UpdateCommittedSince(now);
}

void Commitment::SendStopped(Time now) {
  if (!active()) return;
  Send(CommitmentKind::kStopped, partner_ >= 0 ? partner_ : kBroadcast, now);
  Reset(now);
}

void Commitment::Abandon(Time now) {
  if (active()) Reset(now);
}

void Commitment::NotePartnerCommittedFlag(Time now) {
  // Only R2 after its own COMMITTED: R1 sends COMMITTED to its partner only,
  // and R2 sent COMMITTED only after R1 chose it, so R1's raised flag can only
  // mean this attempt. R1 cannot tell which attempt an acceptor's flag is for.
  if (role_ != CommitmentRole::kAccepter || !sent_committed_ || partner_committed_ ||
      partner_stopped_) {
    return;
  }
  partner_committed_ = true;
  UpdateCommittedSince(now);
}

std::vector<CommitmentMessage> Commitment::TakeOutgoing() {
  std::vector<CommitmentMessage> out;
  out.swap(outbox_);
  return out;
}

std::vector<PendingRequest> Commitment::PendingRequests(Time now) const {
  std::vector<PendingRequest> out;
  for (const auto& [requester, request] : pending_) {
    if (now - request.received <= timers_.RequestLifetime(request.message.behavior)) {
      out.push_back(request);
    }
  }
  return out;
}

std::optional<PendingRequest> Commitment::NewestPendingRequest(
    Time now, const std::vector<RelationalBehavior>& behaviors) const {
  std::optional<PendingRequest> best;
  for (const PendingRequest& r : PendingRequests(now)) {
    if (!behaviors.empty() &&
        std::find(behaviors.begin(), behaviors.end(), r.message.behavior) == behaviors.end()) {
      continue;
    }
    if (!best || r.received > best->received) best = r;
  }
  return best;
}

}  // namespace petrel::wisdom
