#include "petrel/wisdom/commitment.h"

#include <algorithm>
#include <cstddef>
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

bool Commitment::IsPartner(int robot) const {
  return std::find(partners_.begin(), partners_.end(), robot) != partners_.end();
}

int Commitment::fallback() const {
  if (role_ != CommitmentRole::kRequester) return -1;
  for (int p : partners_) {
    if (p != partner_) return p;
  }
  return -1;
}

// Queues one message; the actions, not this, move the protocol timers (a
// late acceptor's automatic REJECT must not restart them).
void Commitment::Send(CommitmentKind kind, int addressee, Time now, int partner_rank) {
  CommitmentMessage m;
  m.team = team_;
  m.sender = robot_;
  m.addressee = addressee;
  m.kind = kind;
  m.behavior = behavior_;
  m.custom_behavior = custom_behavior_;
  m.attempt = attempt_;
  m.requester = requester_;
  m.partner_rank = partner_rank;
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
  if (partner_ >= 0) partners_.push_back(partner_);
  attempt_start_ = now;
  last_step_ = now;
}

void Commitment::Reset(Time now) {
  role_ = CommitmentRole::kNone;
  requester_ = -1;
  attempt_ = 0;
  partner_ = -1;
  partners_.clear();
  committed_partners_.clear();
  sent_confirm_ = false;
  sent_committed_ = false;
  acceptors_.clear();
  confirm_received_ = false;
  confirm_rank_ = 0;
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
      // A new request from a partner means it left our attempt.
      if (active() && IsPartner(message.sender) && !this_attempt) StopFrom(message.sender, now);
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
      if (!this_attempt && message.requester == robot_ && message.attempt < next_attempt_) {
        // An answer to an attempt of ours that is over (it ended, or R1 chose
        // its partners and finished, before the ACCEPT came): say no, or the
        // acceptor waits for its confirm deadline.
        CommitmentMessage no = message;
        no.sender = robot_;
        no.addressee = message.sender;
        no.kind = CommitmentKind::kReject;
        no.partner_rank = 0;
        no.sequence = next_sequence_++;
        no.stamp = now;
        outbox_.push_back(std::move(no));
        return;
      }
      if (!this_attempt || role_ != CommitmentRole::kRequester) return;
      if (partner_ < 0) {
        if (acceptors_.empty()) first_accept_ = now;
        if (!IsAcceptor(message.sender)) acceptors_.push_back(message.sender);
      } else if (!IsPartner(message.sender)) {
        Send(CommitmentKind::kReject, message.sender, now);  // too late: the partner is chosen
      }
      return;
    case CommitmentKind::kConfirm:
      if (this_attempt && role_ == CommitmentRole::kAccepter && message.sender == partner_) {
        confirm_received_ = true;
        confirm_rank_ = message.partner_rank;
      }
      return;
    case CommitmentKind::kReject:
      if (this_attempt && role_ == CommitmentRole::kAccepter && message.sender == partner_) {
        reject_received_ = true;
      }
      return;
    case CommitmentKind::kCommitted:
      if (this_attempt && IsPartner(message.sender)) {
        if (std::find(committed_partners_.begin(), committed_partners_.end(), message.sender) ==
            committed_partners_.end()) {
          committed_partners_.push_back(message.sender);
        }
        partner_committed_ = committed_partners_.size() == partners_.size();
        UpdateCommittedSince(now);
      }
      return;
    case CommitmentKind::kStopped: {
      const auto it = pending_.find(message.requester);
      if (it != pending_.end() && it->second.message.attempt == message.attempt) pending_.erase(it);
      if (!this_attempt) return;
      if (IsPartner(message.sender)) {
        StopFrom(message.sender, now);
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
  SendConfirm(std::vector<int>{partner}, now);
}

void Commitment::SendConfirm(const std::vector<int>& partners, Time now) {
  if (role_ != CommitmentRole::kRequester || partner_ >= 0) {
    throw std::logic_error("Commitment::SendConfirm: not a requester choosing its partners");
  }
  if (partners.empty()) throw std::logic_error("Commitment::SendConfirm: no partner named");
  for (std::size_t i = 0; i < partners.size(); ++i) {
    if (!IsAcceptor(partners[i]) ||
        std::find(partners.begin(), partners.begin() + static_cast<std::ptrdiff_t>(i),
                  partners[i]) != partners.begin() + static_cast<std::ptrdiff_t>(i)) {
      throw std::logic_error("Commitment::SendConfirm: robot " + std::to_string(partners[i]) +
                             " is not an acceptor of a pending request, or is named twice");
    }
  }
  partners_ = partners;
  partner_ = partners.front();
  sent_confirm_ = true;
  for (std::size_t i = 0; i < partners_.size(); ++i) {
    Send(CommitmentKind::kConfirm, partners_[i], now, static_cast<int>(i));
  }
  for (int other : acceptors_) {
    if (!IsPartner(other)) Send(CommitmentKind::kReject, other, now);
  }
  last_step_ = now;
}

void Commitment::ChooseTarget(int partner) {
  if (!IsPartner(partner)) {
    throw std::logic_error("Commitment::ChooseTarget: robot " + std::to_string(partner) +
                           " is not a partner");
  }
  partner_ = partner;
}

// A partner left: with several partners R1 tells the others at once, since
// they know only R1 (one robot's end is everyone's).
void Commitment::StopFrom(int sender, Time now) {
  if (partner_stopped_) return;
  partner_stopped_ = true;
  if (role_ != CommitmentRole::kRequester) return;
  for (int p : partners_) {
    if (p != sender) Send(CommitmentKind::kStopped, p, now);
  }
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
    partners_ = {partner};
    Send(CommitmentKind::kCommitted, partner_, now);
    for (int other : acceptors_) {
      if (other != partner_) Send(CommitmentKind::kReject, other, now);
    }
  } else {
    for (int p : partners_) Send(CommitmentKind::kCommitted, p, now);
  }
  sent_committed_ = true;
  last_step_ = now;
  UpdateCommittedSince(now);
}

void Commitment::SendStopped(Time now) {
  if (!active()) return;
  if (partners_.empty()) Send(CommitmentKind::kStopped, kBroadcast, now);
  for (int p : partners_) Send(CommitmentKind::kStopped, p, now);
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
