#pragma once
/// @file
/// Commitment: one robot's side of the commitment protocol (thesis 2.5.1-2.5.3
/// and, for the dynamic pass, 3.4.2), as data. The protocol itself runs in the
/// nets: their primitive actions call the Send* methods here, which append the
/// outgoing message and record the step; the commitment predicates read the
/// replies and the timers. Messages of another attempt than the current one are
/// ignored.
///
/// Static pass (2.5.1): R1 SendRequest -> R2 SendAccept -> R1 SendConfirm
/// (REJECT to the others) -> R2 SendCommitted -> R1 SendCommitted -> both committed.
/// Dynamic pass (3.4.2): no timer while R1 waits for accepts, no CONFIRM: R1
/// SendCommitted to the chosen partner (REJECT to the others in the same step)
/// -> R2 SendCommitted -> both committed.
///
/// N partners (issue 16, the thesis' "more than two robots"): a static-pass R1
/// may CONFIRM several acceptors. R1 is the hub: each partner sends COMMITTED
/// to R1, R1 answers COMMITTED to all once every partner's has come
/// (partner_committed() means all of them), and a STOPPED from any partner is
/// passed on by R1 at once to every other one, so one robot's end is everyone's.
/// A partner knows only R1; the steps and timers of each partner are the
/// two-robot ones. R1 passes to one partner at a time, its target (partner()).

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "petrel/wisdom/clock.h"
#include "petrel/wisdom/commitment_message.h"

namespace petrel::wisdom {

/// The protocol timers (thesis 2.5.1 steps 3, 5, 6 and 7; 3.4.1; 3.4.2).
struct CommitmentTimers {
  /// Steps 1/3: R1 collects ACCEPTs this long (relational behaviours other than
  /// the passes; the dynamic pass has no timer here).
  Duration request_wait = Seconds(1.0);
  /// 3.4.1: the static pass waits longer because the receiver may still be
  /// searching the ball; RequestTimeExpired ends it early when OnlyRobotRunning
  /// or GameIsStarted.
  Duration static_pass_request_wait = Seconds(3.0);
  /// Step 5: R2 waits this long for CONFIRM or REJECT (dynamic: COMMITTED or
  /// REJECT). For a static pass R1 answers only when its collection window
  /// closes, so R2 waits static_pass_request_wait + confirm_wait from the
  /// REQUEST's arrival (Commitment::ConfirmDeadline).
  Duration confirm_wait = Seconds(1.0);
  /// Steps 6 and 7: waiting for the partner's COMMITTED.
  Duration committed_wait = Seconds(1.0);
  /// 3.4.2: R1 of a dynamic pass waits for ACCEPTs with no timer, as long as
  /// its conditions hold; it repeats its REQUEST (same attempt) this often, so
  /// a teammate that becomes ready later, or lost the first, can still answer.
  Duration dynamic_pass_request_repeat = Seconds(1.0);
  /// 3.4.2 has R1 take the first ACCEPT; R1 collects ACCEPTs this long after
  /// the first one and then chooses its partner as the static pass does (the
  /// acceptor nearest the ball), since two teammates whose views differ may
  /// both answer.
  Duration dynamic_pass_accept_window = Seconds(0.1);

  /// How long a teammate keeps a REQUEST for @p behavior that it has not
  /// answered, from its arrival: as long as R1 may still take an ACCEPT for it.
  /// Static pass: static_pass_request_wait (R1's window runs from its send,
  /// which came before the arrival); dynamic pass: two repeat periods (a REQUEST
  /// lives on when one repeat is lost); otherwise request_wait.
  Duration RequestLifetime(RelationalBehavior behavior) const;
};

/// The robot's part in the current attempt.
enum class CommitmentRole : std::uint8_t {
  kNone,       ///< no attempt
  kRequester,  ///< R1: asked for a partner
  kAccepter,   ///< R2: answered a request
};

/// Where the attempt stands, derived from what was sent and received.
enum class CommitmentPhase : std::uint8_t {
  kIdle,        ///< no attempt
  kRequesting,  ///< R1: REQUEST sent, collecting ACCEPTs (steps 1-3)
  kAccepted,    ///< R2: ACCEPT sent, waiting for CONFIRM/REJECT (step 5)
  kMustCommit,  ///< the partner's step came (CONFIRM, or the partner's COMMITTED): send COMMITTED
  kAwaitingCommitted,  ///< COMMITTED or CONFIRM sent, waiting for the partner's COMMITTED (steps 6,
                       ///< 7)
  kCommitted,          ///< both sent COMMITTED and nobody stopped
  kRejected,           ///< R2 got REJECT: terminate the establishment (step 5)
  kPartnerStopped,     ///< the partner sent STOPPED (<Partner>StoppedCommitment, 2.5.3)
};
const char* CommitmentPhaseName(CommitmentPhase phase);

/// A teammate's REQUEST this robot has not answered.
struct PendingRequest {
  CommitmentMessage message;
  Time received{0};
};

/// One robot's commitment state, inbox and outbox. Not thread-safe.
class Commitment {
 public:
  Commitment(std::string team, int robot, CommitmentTimers timers = {});

  //---- inbox -------------------------------------------------------------------
  /// Takes a message received at @p now. Ignored: our own messages, other
  /// teams', those addressed to another robot, and those of another attempt
  /// than the current one. A REQUEST is kept as pending (one per requester,
  /// the newest attempt; a repeat of one already accepted is dropped) for
  /// CommitmentTimers::RequestLifetime. A late ACCEPT, after R1 chose its partner, is
  /// answered with REJECT at once so the latecomer need not time out.
  void Receive(const CommitmentMessage& message, Time now);

  //---- actions (R1) ---------------------------------------------------------------
  /// Step 1: starts a new attempt as R1 and broadcasts REQUEST. Ends any
  /// attempt in progress silently (call SendStopped() first to tell a partner).
  void SendRequest(RelationalBehavior behavior, Time now, const std::string& custom = "");
  /// Step 4 (static pass): CONFIRM to @p partner, REJECT to every other acceptor.
  /// @pre role() == kRequester and @p partner is an acceptor.
  /// @throws std::logic_error otherwise.
  void SendConfirm(int partner, Time now);
  /// Step 4 with N partners: CONFIRM to each of @p partners (the first is the
  /// pass target), REJECT to every other acceptor.
  /// @pre role() == kRequester, no partner chosen yet, @p partners not empty,
  /// each an acceptor and named once. @throws std::logic_error otherwise.
  void SendConfirm(const std::vector<int>& partners, Time now);
  /// R1 with several partners: makes @p partner, one of partners(), the one
  /// the pass goes to (partner()). A local choice: nothing is sent.
  /// @throws std::logic_error if @p partner is not a partner.
  void ChooseTarget(int partner);

  //---- actions (R2) ---------------------------------------------------------------
  /// Step 2: answers a pending request with ACCEPT and enters that attempt as
  /// R2: the newest one for one of @p behaviors (any behaviour when empty), or
  /// that of @p requester when given.
  /// @throws std::logic_error if there is no such pending request.
  void SendAccept(Time now, const std::vector<RelationalBehavior>& behaviors = {},
                  int requester = -1);

  //---- actions (both) ---------------------------------------------------------------
  /// Steps 5-7 (and the dynamic pass's step 4): sends COMMITTED to the partner
  /// (R1: to every partner). R1 in a dynamic pass names the partner here
  /// (@p partner, an acceptor) and REJECT goes to every other acceptor in the
  /// same step; otherwise @p partner is ignored. @throws std::logic_error when
  /// there is no attempt or no partner.
  void SendCommitted(Time now, int partner = -1);
  /// EndCommitment: sends STOPPED to the partner (R1: to every partner; with
  /// no partner yet, broadcasts it to withdraw the request) and ends the
  /// attempt. No-op when idle.
  void SendStopped(Time now);
  /// Ends the attempt without a message (e.g. R2 after a REJECT, R1 after its
  /// request timer expired with no answer).
  void Abandon(Time now);

  //---- the protocol's own clock --------------------------------------------------------
  /// The steps that follow from time alone, once per tick before the outbox
  /// is read: R1 of a dynamic pass, still waiting for ACCEPTs, repeats its
  /// REQUEST every dynamic_pass_request_repeat (the protocol timers do not move).
  void Update(Time now);

  //---- outbox -----------------------------------------------------------------------
  /// The messages the actions produced since the last call, oldest first.
  std::vector<CommitmentMessage> TakeOutgoing();
  const std::vector<CommitmentMessage>& outgoing() const { return outbox_; }

  //---- state ---------------------------------------------------------------------------
  CommitmentRole role() const { return role_; }
  CommitmentPhase phase() const;
  bool active() const { return role_ != CommitmentRole::kNone; }
  /// Every robot of the attempt committed and nobody stopped.
  bool committed() const { return phase() == CommitmentPhase::kCommitted; }
  RelationalBehavior behavior() const { return behavior_; }
  const std::string& custom_behavior() const { return custom_behavior_; }
  /// The partner: R1's chosen robot (with several, the pass target), or R2's
  /// requester; -1 before R1 chose.
  int partner() const { return partner_; }
  /// Every partner: R1's confirmed robots in the order it chose them, or R2's
  /// requester; empty before R1 chose.
  const std::vector<int>& partners() const { return partners_; }
  /// R1 with several partners: the first partner that is not the target
  /// (the receiver the pass may turn to); -1 otherwise.
  int fallback() const;
  bool IsPartner(int robot) const;
  std::uint32_t attempt() const { return attempt_; }
  int requester() const { return requester_; }
  /// When the current attempt began (SendRequest / SendAccept).
  Time attempt_start() const { return attempt_start_; }
  /// When both became committed; meaningful only when committed().
  Time committed_since() const { return committed_since_; }
  /// Time of this robot's last step (the protocol timers run from it).
  Time last_step_time() const { return last_step_; }
  /// R2: when the REQUEST it accepted arrived.
  Time request_received() const { return request_received_; }
  /// R2 (phase kAccepted): until when it waits for CONFIRM / REJECT (static
  /// pass) or COMMITTED / REJECT (dynamic pass). A static-pass R1 collects
  /// ACCEPTs for up to static_pass_request_wait before it answers anyone
  /// (step 3), so R2's wait covers that window too: an ACCEPT sent early must
  /// not give up before R1 even decides.
  Time ConfirmDeadline() const;
  /// Incremented whenever an attempt starts or ends; sync flags raised during
  /// one attempt are scoped to it.
  std::uint64_t epoch() const { return epoch_; }
  /// This robot sent COMMITTED in the current attempt (published as SyncFlag::kCommitted).
  bool sent_committed() const { return sent_committed_; }

  /// R1: robots that accepted the current request, in order of arrival.
  const std::vector<int>& acceptors() const { return acceptors_; }
  /// R1: when the first ACCEPT of the current request arrived; meaningful only
  /// while acceptors() is not empty.
  Time first_accept_time() const { return first_accept_; }
  bool confirm_received() const { return confirm_received_; }
  /// R2: its place in R1's partners, from the CONFIRM (0: the pass target,
  /// 1: the fallback of a static pass of three robots); 0 before the CONFIRM.
  int confirm_rank() const { return confirm_rank_; }
  bool reject_received() const { return reject_received_; }
  /// The partner's COMMITTED came (R1: every partner's).
  bool partner_committed() const { return partner_committed_; }
  /// R1: the partners whose COMMITTED came, in order of arrival.
  const std::vector<int>& committed_partners() const { return committed_partners_; }
  bool partner_stopped() const { return partner_stopped_; }
  /// Marks the partner committed without its message: the world model calls it
  /// when the partner's WorldInfo shows SyncFlag::kCommitted raised in this
  /// attempt (the message was lost but the flag came through).
  void NotePartnerCommittedFlag(Time now);

  /// Pending requests still alive at @p now (newest attempt per requester).
  std::vector<PendingRequest> PendingRequests(Time now) const;
  /// The newest pending request alive at @p now for one of @p behaviors (all
  /// behaviours when empty); nullopt if none.
  std::optional<PendingRequest> NewestPendingRequest(
      Time now, const std::vector<RelationalBehavior>& behaviors = {}) const;

  const CommitmentTimers& timers() const { return timers_; }
  const std::string& team() const { return team_; }
  int robot() const { return robot_; }

 private:
  void Send(CommitmentKind kind, int addressee, Time now, int partner_rank = 0);
  void Enter(CommitmentRole role, RelationalBehavior behavior, const std::string& custom,
             int requester, std::uint32_t attempt, Time now);
  void Reset(Time now);
  void UpdateCommittedSince(Time now);
  bool IsAcceptor(int robot) const;
  void StopFrom(int sender, Time now);

  std::string team_;
  int robot_;
  CommitmentTimers timers_;

  CommitmentRole role_ = CommitmentRole::kNone;
  RelationalBehavior behavior_ = RelationalBehavior::kStaticPass;
  std::string custom_behavior_;
  int requester_ = -1;
  std::uint32_t attempt_ = 0;
  int partner_ = -1;
  std::vector<int> partners_;
  std::vector<int> committed_partners_;
  Time attempt_start_{0};
  Time last_step_{0};
  Time request_received_{0};
  Time committed_since_{0};
  bool committed_since_set_ = false;
  Time request_sent_{0};  // R1: the last REQUEST (first or repeat)
  Time first_accept_{0};
  std::uint64_t epoch_ = 0;

  bool sent_confirm_ = false;
  bool sent_committed_ = false;
  std::vector<int> acceptors_;
  bool confirm_received_ = false;
  int confirm_rank_ = 0;
  bool reject_received_ = false;
  bool partner_committed_ = false;
  bool partner_stopped_ = false;

  std::map<int, PendingRequest> pending_;  // requester -> newest request
  std::map<int, PendingRequest>
      answered_;  // requester -> the request this robot last accepted, when
  std::uint32_t next_attempt_ = 1;
  std::uint64_t next_sequence_ = 1;
  std::vector<CommitmentMessage> outbox_;
};

}  // namespace petrel::wisdom
