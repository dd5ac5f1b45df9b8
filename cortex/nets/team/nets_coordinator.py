"""The TeamOrganizer and BehaviorCoordinator nets: the tactics, the roles
(thesis 3.2, tables 1-4, Figures 15-16), and the macros (tables 5, 13, 14;
the commitment protocol of 2.5.1-2.5.3 and 3.4.2)."""

from petri import Net, action, behavior, macro, role

A, B, M, R = action, behavior, macro, role

# The team actions that can fail, by the behaviour that runs each, and the
# event they raise then (services/robot/src/team_actions.cpp). A place running
# one of these behaviours must leave on that event: check_failure_exits().
FAILURE_EVENTS = {
    "BehaviorSendStaticPassAccept": "StaticPassAcceptFailed",
    "BehaviorSendDynamicPassAccept": "DynamicPassAcceptFailed",
    "BehaviorSendConfirm": "ConfirmFailed",
    "BehaviorSendCommitted": "CommittedFailed",
    "BehaviorSendDoingPass": "DoingPassFailed",
}


def _failed(net, place, target):
    """The exit of @p place (a fallible Send behaviour) when its action fails."""
    behaviour = place[len("behavior."):].split("#")[0]
    net.event(FAILURE_EVENTS[behaviour], [place], [target], priority=2)


def check_failure_exits(nets):
    """Every place that runs a fallible team action has an exit on its failure
    event: a failed Send must not leave its net waiting for ever."""
    for net in nets:
        for label, _ in net.places:
            if not label.startswith("behavior."):
                continue
            behaviour = label[len("behavior."):].split("#")[0]
            event = FAILURE_EVENTS.get(behaviour)
            if event is None:
                continue
            exits = [t for t in net.transitions
                     if t["label"].split("#")[0] == "event." + event and label in t["inputs"]]
            assert exits, "%s: %s has no exit on event %s" % (net.name, label, event)

# ---------------------------------------------------------------- TeamOrganizer


# What a robot does while it does not run (thesis 3.2.1: RoleStop, which "should
# only be a primitive action"): two primitive actions of the tactic, side by
# side. Stop(halt=true) stands still in the tick the robot stops (zero wheel
# speed, no ramp); SendStopped leaves any commitment (STOPPED to a partner, a
# no-op without one), so a robot switched off does not hold its partner, or its
# own fixed role, in an attempt. No role net runs meanwhile.
STOPPED = (A("Stop(halt=true)"), A("SendStopped"))


def _stop_while_not_running(net, roles, back):
    """Every role in @p roles to STOPPED on NOT_IsRunning; back to @p back on IsRunning."""
    for r in roles:
        net.t([R(r)], list(STOPPED), ["!IsRunning"])
    net.t(list(STOPPED), [R(back)], ["IsRunning"])


def tactic_base():
    net = Net("TacticBase", "team_organizer", "tactic", "3.2.1, table 1, A.1",
              "The field players' tactic: selects the role (Attacker, Defender, Supporter) "
              "from ShouldIGo / ShouldIDefend / ShouldISupport, starting as Defender, and "
              "stops (the primitive actions Stop(halt=true) and SendStopped, the thesis' "
              "RoleStop) while the robot does not run.",
              ["The initial token is on `role.RoleDefender` (\"starts, for safety reasons, as a "
               "Defender\"); with `NOT_IsRunning` the first tick moves it to the stop actions "
               "before any role starts.",
               "A role is left for another only when the other's predicate holds and its own "
               "does not (`ShouldIGo` and `NOT_ShouldIDefend`, ...): wisdom makes exactly one "
               "true, and the extra literal keeps any valuation from cycling between roles "
               "within a tick.",
               "Priorities (Attacker 3, Defender 2, Supporter 1) order the moves out of a role "
               "for the same reason; `IsRunning` / `NOT_IsRunning` keep them apart from the "
               "moves to the stop actions.",
               "The thesis' RoleStop \"should only be a primitive action\": here it is two, "
               "marked together, `action.Stop(halt=true)` (stands still in the tick the robot "
               "stops) and `action.SendStopped` (STOPPED to a partner, a no-op without one). "
               "While they run no role net runs, and the robot publishes no role."])
    roles = [("RoleAttacker", "ShouldIGo", 3), ("RoleDefender", "ShouldIDefend", 2),
             ("RoleSupporter", "ShouldISupport", 1)]
    net.place(R("RoleDefender"), 1)
    _stop_while_not_running(net, [r for r, _, _ in roles], "RoleDefender")
    for src, src_pred, _ in roles:
        for dst, dst_pred, prio in roles:
            if src != dst:
                net.t([R(src)], [R(dst)], ["IsRunning", dst_pred, "!" + src_pred], priority=prio)
    return net


def tactic_keeper():
    net = Net("TacticKeeper", "team_organizer", "tactic", "(new: the goalkeeper)",
              "The goalkeeper's tactic: RoleKeeper while the robot runs, the stop actions "
              "(as TacticBase) otherwise.",
              ["The thesis keeps the keeper out of its tactic (ShouldIGo and the rankings "
               "exclude it); this one-role tactic gives it the same formalism."])
    net.place(R("RoleKeeper"), 1)
    _stop_while_not_running(net, ["RoleKeeper"], "RoleKeeper")
    return net

# ---------------------------------------------------------------- roles

RUNNING = ["GameIsStarted", "!FoulSituation", "!DroppedBall"]


def _set_pieces(net, stop, finder_from_dropped=False):
    """The game situations every role shares: a set piece (BehaviorFoulDefend)
    and a dropped ball (BehaviorDroppedBall), each left when it ends."""
    fd, db = B("BehaviorFoulDefend"), B("BehaviorDroppedBall")
    net.t([stop], [fd], ["FoulSituation"])
    net.t([stop], [db], ["DroppedBall", "!FoulSituation"])
    net.t([fd], [stop], ["!FoulSituation"])
    net.t([db], [stop], ["!DroppedBall"])
    if finder_from_dropped:
        ffp = M("FindFoulPosition")
        net.t([db], [ffp], ["DroppedBall", "ShouldIFindFoulPosition"])
        net.goal(True, ffp, [db])
        net.goal(False, ffp, [stop])
    return fd, db


def _dynamic_pass(net, behaviours, relational, establish):
    """Figures 15-16: the dynamic pass beside the individual behaviour.

    DynamicPassControl starts the establishment macro while the game runs (a
    request to accept, or the conditions to ask); a success swaps the individual
    behaviour for the relational one; its end (DynamicPassEnded, StopDynamicPass
    or the partner's StoppedCommitment event) breaks the commitment and the
    individual behaviour resumes. A commitment made while the individual
    behaviour no longer runs (the game stopped meanwhile) is broken at once."""
    ctl, est = net.place("DynamicPassControl", 1), M(establish)
    brk, brk_alone = M("CommitmentBreakingBC"), M("CommitmentBreakingBC#2")
    rel = B(relational)
    net.t([ctl], [est], ["GameIsStarted", "!FoulSituation", "DynamicPassConditionsOK"],
          priority=2)
    net.t([ctl], [est], ["GameIsStarted", "!FoulSituation", "DynamicPassRequest",
                         "DynamicPassAcceptConditionsOK"], priority=1)
    for i, b in enumerate(behaviours):
        net.goal(True, est, [rel], inputs=[b], priority=len(behaviours) - i)
    net.goal(True, est, [brk_alone], inhibitors=behaviours)
    net.goal(False, est, [ctl])
    net.event("PartnerStoppedCommitment", [rel], [brk], priority=3)
    net.t([rel], [brk], ["DynamicPassEnded"], priority=2)
    net.t([rel], [brk], ["!DynamicPassEnded", "StopDynamicPass"], priority=1)
    for reached in (True, False):
        net.goal(reached, brk, [behaviours[0], ctl])
    for reached in (True, False):
        net.goal(reached, brk_alone, [ctl])
    return ctl


def role_attacker():
    net = Net("RoleAttacker", "behavior_coordinator", "role", "3.2.2, 3.4.2, table 2, "
              "Figure 15, A.2",
              "The attacker's behaviours per game situation: BehaviorBaseAttack while the game "
              "runs (BehaviorMove2OppPenaltyArea while the ball is in the opponent goal area), "
              "BehaviorDroppedBall, BehaviorFoulDefend at a set piece and TakeFoul when the "
              "set piece is ours; the dynamic pass beside BehaviorBaseAttack (Figure 15).",
              ["\"Until the game is stopped\" is `NOT_GameIsStarted`: it covers STOP, PARK and "
               "a set piece announced without a STOP, and is the complement of what started "
               "the behaviour, so no valuation cycles within a tick.",
               "While the game does not run the role rests in BehaviorHalt (every role's "
               "first place): the referee's STOP is obeyed in the tick it arrives, at zero "
               "wheel speed, not after a deceleration ramp.",
               "TakeFoul is entered from BehaviorFoulDefend (\"the behaviour to defend against "
               "a foul will be selected. From this point ... ShouldITakeFoul\") and only while "
               "`DynamicPassControl` holds its token (read, not consumed): no dynamic-pass "
               "attempt is being established or broken while the static one starts, since "
               "wisdom keeps one attempt per robot.",
               "TakeFoul is never cut off from here: it ends by itself in every situation "
               "(its commitment must be broken by CommitmentBreakingBC, not dropped).",
               "The dynamic pass starts while the game runs outside set pieces (`GameIsStarted`,"
               " `NOT_FoulSituation`). Besides `DynamicPassRequest` (the thesis' trigger) the "
               "request branch reads `DynamicPassAcceptConditionsOK`, so a request this robot "
               "cannot accept does not restart the macro every other tick.",
               "A commitment reached while BehaviorBaseAttack (or BehaviorMove2OppPenaltyArea) "
               "runs swaps it for BehaviorDynamicPassTaker; one reached when neither runs "
               "(inhibitor arcs) goes to `CommitmentBreakingBC#2`, which breaks it and gives "
               "`DynamicPassControl` back.",
               "Besides `DynamicPassEnded` and `StopDynamicPass`, the event "
               "`PartnerStoppedCommitment` (2.5.3's <Partner>StoppedCommitment) ends the "
               "relational behaviour at once."])
    stop = net.place(B("BehaviorHalt"), 1)
    attack, edge = B("BehaviorBaseAttack"), B("BehaviorMove2OppPenaltyArea")
    fd, _ = _set_pieces(net, stop)
    net.t([stop], [attack], RUNNING + ["!BallInOppGoalArea"])
    net.t([stop], [edge], RUNNING + ["BallInOppGoalArea"])
    net.t([attack], [stop], ["!GameIsStarted"], priority=3)
    net.t([attack], [edge], ["GameIsStarted", "BallInOppGoalArea"], priority=3)
    net.t([edge], [attack], ["GameIsStarted", "!BallInOppGoalArea"], priority=3)
    net.t([edge], [stop], ["!GameIsStarted"], priority=3)
    ctl = _dynamic_pass(net, [attack, edge], "BehaviorDynamicPassTaker",
                        "CommitmentEstablishmentDynamicPassAttacker")
    take = M("TakeFoul")
    net.t([fd, ctl], [take, ctl], ["FoulSituation", "ShouldITakeFoul"])
    net.goal(True, take, [stop])
    net.goal(False, take, [stop])
    return net


def role_defender():
    net = Net("RoleDefender", "behavior_coordinator", "role", "3.2.2, table 3, A.3",
              "The defender's behaviours per game situation: BehaviorBaseDefend while the game "
              "runs, BehaviorDroppedBall and BehaviorFoulDefend otherwise, and FindFoulPosition "
              "when the robot is chosen to look for the ball.",
              ["A found ball (`GOAL_REACHED`) returns to the behaviour the search started "
               "from; `GOAL_NOT_REACHED` (not found before START or STOP) to BehaviorHalt.",
               "There are two FindFoulPosition places (`macro.FindFoulPosition` from the "
               "dropped ball, `#2` from a set piece) so each knows where to return.",
               "ReceiveFoul (issue 16: a static pass of three robots) is entered when "
               "wisdom makes this defender the second receiver (`ShouldIReceiveFoul`: "
               "`static_pass_receivers: 2` and the defender that does not guard the goal); "
               "with one receiver it never is, and the defender runs BehaviorFoulDefend."])
    stop = net.place(B("BehaviorHalt"), 1)
    fd, _ = _set_pieces(net, stop, finder_from_dropped=True)
    net.t([stop], [B("BehaviorBaseDefend")], RUNNING)
    net.t([B("BehaviorBaseDefend")], [stop], ["!GameIsStarted"])
    receive, ffp = M("ReceiveFoul"), M("FindFoulPosition#2")
    net.t([fd], [receive], ["FoulSituation", "ShouldIReceiveFoul", "!GameIsStarted"], priority=2)
    net.t([fd], [ffp], ["FoulSituation", "ShouldIFindFoulPosition"], priority=1)
    net.goal(True, ffp, [fd])
    net.goal(False, ffp, [stop])
    net.goal(True, receive, [stop])
    net.goal(False, receive, [stop])
    return net


def role_supporter():
    net = Net("RoleSupporter", "behavior_coordinator", "role", "3.2.2, 3.4.2, table 4, "
              "Figure 16, A.4",
              "The supporter's behaviours: RoleDefender's, with BehaviorBaseSupport while the "
              "game runs, ReceiveFoul when it is to receive our set piece, and the dynamic "
              "pass beside BehaviorBaseSupport (Figure 16).",
              ["ReceiveFoul is entered only before START (`NOT_GameIsStarted`): after it the "
               "taker has stopped waiting for an answer (RequestTimeExpired at GameIsStarted), "
               "and an attempt could only fail; it also needs `DynamicPassControl` (see "
               "RoleAttacker).",
               "`ShouldIReceiveFoul` takes priority over `ShouldIFindFoulPosition`; wisdom "
               "never makes both true (the receiver is ranked second to a known ball).",
               "The dynamic-pass structure is RoleAttacker's with BehaviorBaseSupport, "
               "BehaviorDynamicPassReceiver and CommitmentEstablishmentDynamicPassSupporter."])
    stop = net.place(B("BehaviorHalt"), 1)
    support = B("BehaviorBaseSupport")
    fd, _ = _set_pieces(net, stop, finder_from_dropped=True)
    net.t([stop], [support], RUNNING)
    net.t([support], [stop], ["!GameIsStarted"], priority=2)
    ctl = _dynamic_pass(net, [support], "BehaviorDynamicPassReceiver",
                        "CommitmentEstablishmentDynamicPassSupporter")
    receive, ffp = M("ReceiveFoul"), M("FindFoulPosition#2")
    net.t([fd, ctl], [receive, ctl], ["FoulSituation", "ShouldIReceiveFoul", "!GameIsStarted"],
          priority=2)
    net.t([fd], [ffp], ["FoulSituation", "ShouldIFindFoulPosition"], priority=1)
    net.goal(True, ffp, [fd])
    net.goal(False, ffp, [stop])
    net.goal(True, receive, [stop])
    net.goal(False, receive, [stop])
    return net


def role_keeper():
    net = Net("RoleKeeper", "behavior_coordinator", "role", "(new: the goalkeeper)",
              "The goalkeeper's behaviours: BehaviorKeepGoal while the game runs, its start "
              "position (on the goal line) while a set piece or dropped ball is announced, "
              "BehaviorHalt when the game is stopped.",
              ["An announced set piece is the play state between STOP and START: neither "
               "`GameIsStarted` nor `GameIsStopped`."])
    stop, keep, start = B("BehaviorHalt"), B("BehaviorKeepGoal"), B("BehaviorMove2StartPosition")
    net.place(stop, 1)
    net.t([stop], [keep], ["GameIsStarted"])
    net.t([keep], [stop], ["!GameIsStarted"])
    net.t([stop], [start], ["!GameIsStarted", "!GameIsStopped"])
    net.t([start], [stop], ["GameIsStarted"], priority=2)
    net.t([start], [stop], ["GameIsStopped"], priority=1)
    return net

# ---------------------------------------------------------------- macros


def _macro(name, thesis, purpose, choices=()):
    net = Net(name, "behavior_coordinator", "macro", thesis, purpose, choices)
    net.place("GOAL_REACHED")
    net.place("GOAL_NOT_REACHED")
    return net


def find_foul_position():
    net = _macro("FindFoulPosition", "3.2.2, table 5, A.7",
                 "Searches the ball in a set piece nobody sees it in, by set-piece type: our "
                 "kickoff at midfield, a corner in the corners, a dropped ball at the dropped-ball "
                 "points, our goal kick in our penalty area, our penalty in theirs, a free kick "
                 "or a throw-in all over the field. Reached when the ball is found, not reached "
                 "at START or STOP.",
                 ["The goal is reached at `BallPositionKnown` (the robot or a teammate found "
                  "it): wisdom's ShouldIFindFoulPosition turns false as soon as anyone knows the "
                  "ball, and the role must then place the robot relative to it.",
                  "Free kicks and throw-ins are searched too, all over the field "
                  "(BehaviorSearchDroppedBallPoints), unlike 3.2.2 (\"almost always a robot "
                  "sees the ball\"): the thesis' Test01 places the robots anywhere, and a "
                  "team that waits for a ball nobody sees lets the set-piece time run out "
                  "(docs/thesis-tests.md). So is our penalty (towards the opponent penalty "
                  "area, BehaviorMove2OppPenaltyArea, which stops once the robot sees the "
                  "ball): with the ball unseen no robot is ranked to it, so nobody would take "
                  "it. Their kick-off, goal kick and penalty are not: the start positions keep "
                  "the rule distances from a ball whose spot is known.",
                  "One priority per type orders the choice (they exclude each other); the "
                  "exits (found, START, STOP: the three priorities above the searches') come "
                  "before it, so a ball known at once ends the macro without a search."])
    stop = net.place(B("BehaviorStop"), 1)
    searches = [("OurKickOff", B("BehaviorMove2Midfield")),
                ("OurCornerKick", B("BehaviorFindBallInCorner")),
                ("OppCornerKick", B("BehaviorFindBallInCorner")),
                ("DroppedBall", B("BehaviorSearchDroppedBallPoints")),
                ("OurGoalKick", B("BehaviorMove2OwnPenaltyArea")),
                ("OurFreeKick", B("BehaviorSearchDroppedBallPoints")),
                ("OppFreeKick", B("BehaviorSearchDroppedBallPoints")),
                ("OurThrowIn", B("BehaviorSearchDroppedBallPoints")),
                ("OppThrowIn", B("BehaviorSearchDroppedBallPoints")),
                ("OurPenalty", B("BehaviorMove2OppPenaltyArea"))]
    for i, (kind, b) in enumerate(searches):
        net.t([stop], [b], [kind], priority=len(searches) - i)
    places = [stop]
    for _, b in searches:
        if b not in places:
            places.append(b)
    # The exits come before every search (above its priorities).
    top = len(searches)
    for p in places:
        net.t([p], ["GOAL_REACHED"], ["BallPositionKnown"], priority=top + 3)
        net.t([p], ["GOAL_NOT_REACHED"], ["!BallPositionKnown", "GameIsStarted"], priority=top + 2)
        net.t([p], ["GOAL_NOT_REACHED"], ["!BallPositionKnown", "GameIsStopped"], priority=top + 1)
    return net


def take_foul():
    net = _macro("TakeFoul", "3.4.1, table 13, A.9",
                 "The taker's side of our set piece: BehaviorPenaltyTaker at a penalty; "
                 "otherwise a static-pass commitment, then the relational BehaviorFoulTaker or, "
                 "if the commitment fails, BehaviorFoulTakerAlone; the commitment is broken by "
                 "CommitmentBreakingBC, and BehaviorSendFoulFinished announces the end.",
                 ["Two CommitmentBreakingBC places remember why the commitment is broken: "
                  "`macro.CommitmentBreakingBC` after success (OurFoulTaken: then "
                  "BehaviorSendFoulFinished), `#2` after failure (StopFoulCommitment or the "
                  "partner's StoppedCommitment event: then BehaviorFoulTakerAlone, \"the "
                  "individual behavior is performed instead\"). Both of its outcomes lead on.",
                  "`OurFoulTaken` (priority 3) comes before the partner's STOPPED (2): once "
                  "the kick is out the partner ends the commitment too, and its STOPPED may "
                  "arrive in the tick the flag does; the foul was taken, a success.",
                  "BehaviorSendFoulFinished runs SendFoulTaken again (the flag is idempotent "
                  "within the episode) and its event `FoulTakenSent` ends the macro; if "
                  "`OurFoulTaken` is gone first (a STOP), the macro ends not reached.",
                  "Outcome: reached when the foul (or penalty) was taken, not reached when it "
                  "ended otherwise (time, STOP)."])
    stop = net.place(B("BehaviorStop"), 1)
    penalty, request = B("BehaviorPenaltyTaker"), M("CommitmentEstablishmentStaticPass_Request")
    taker, alone = B("BehaviorFoulTaker"), B("BehaviorFoulTakerAlone")
    brk, brk_fail = M("CommitmentBreakingBC"), M("CommitmentBreakingBC#2")
    finished = B("BehaviorSendFoulFinished")
    net.t([stop], [penalty], ["OurPenalty"])
    net.t([stop], [request], ["!OurPenalty"])
    net.t([penalty], ["GOAL_REACHED"], ["PenaltyTaken"])
    net.t([penalty], ["GOAL_NOT_REACHED"], ["!PenaltyTaken", "GameIsStopped"])
    net.goal(True, request, [taker])
    net.goal(False, request, [alone])
    net.t([taker], [brk], ["OurFoulTaken"], priority=3)
    net.event("PartnerStoppedCommitment", [taker], [brk_fail], priority=2)
    net.t([taker], [brk_fail], ["!OurFoulTaken", "StopFoulCommitment"], priority=1)
    for reached in (True, False):
        net.goal(reached, brk, [finished])
    for reached in (True, False):
        net.goal(reached, brk_fail, [alone])
    net.event("FoulTakenSent", [finished], ["GOAL_REACHED"], priority=2)
    net.t([finished], ["GOAL_NOT_REACHED"], ["!OurFoulTaken"], priority=1)
    net.t([alone], ["GOAL_REACHED"], ["OurFoulTaken"], priority=3)
    net.t([alone], ["GOAL_NOT_REACHED"], ["!OurFoulTaken", "FoulTimeExpiring"], priority=2)
    net.t([alone], ["GOAL_NOT_REACHED"], ["!OurFoulTaken", "GameIsStopped"], priority=1)
    return net


def receive_foul():
    net = _macro("ReceiveFoul", "3.4.1, table 14, A.8",
                 "The receiver's side of our set piece: BehaviorStop at a penalty; otherwise a "
                 "static-pass commitment, then the relational BehaviorFoulReceiver or, if the "
                 "commitment fails, BehaviorFoulDefend (until START or STOP); broken by "
                 "CommitmentBreakingBC, ended by BehaviorSendFoulFinished.",
                 ["At a penalty the robot stands on a second BehaviorStop place until "
                  "`OurPenalty` ends (reached).",
                  "As in TakeFoul, two CommitmentBreakingBC places remember success and "
                  "failure; failure leads to BehaviorFoulDefend, which ends at GameIsStarted "
                  "or GameIsStopped as 3.4.1 says.",
                  "`OurFoulTaken` (priority 3) comes before the taker's STOPPED (2): the "
                  "taker breaks the commitment right after its kick, so its STOPPED and the "
                  "FoulTaken flag can arrive in one tick; the foul was taken, a success."])
    stop = net.place(B("BehaviorStop"), 1)
    wait, accept = B("BehaviorStop#2"), M("CommitmentEstablishmentStaticPass_Accept")
    receiver, defend = B("BehaviorFoulReceiver"), B("BehaviorFoulDefend")
    brk, brk_fail = M("CommitmentBreakingBC"), M("CommitmentBreakingBC#2")
    finished = B("BehaviorSendFoulFinished")
    net.t([stop], [wait], ["OurPenalty"])
    net.t([stop], [accept], ["!OurPenalty"])
    net.t([wait], ["GOAL_REACHED"], ["!OurPenalty"])
    net.goal(True, accept, [receiver])
    net.goal(False, accept, [defend])
    net.t([receiver], [brk], ["OurFoulTaken"], priority=3)
    net.event("PartnerStoppedCommitment", [receiver], [brk_fail], priority=2)
    net.t([receiver], [brk_fail], ["!OurFoulTaken", "StopFoulCommitment"], priority=1)
    for reached in (True, False):
        net.goal(reached, brk, [finished])
    for reached in (True, False):
        net.goal(reached, brk_fail, [defend])
    net.event("FoulTakenSent", [finished], ["GOAL_REACHED"], priority=2)
    net.t([finished], ["GOAL_NOT_REACHED"], ["!OurFoulTaken"], priority=1)
    net.t([defend], ["GOAL_NOT_REACHED"], ["GameIsStarted"], priority=2)
    net.t([defend], ["GOAL_NOT_REACHED"], ["GameIsStopped"], priority=1)
    return net


def static_request():
    net = _macro("CommitmentEstablishmentStaticPass_Request", "2.5.1 steps 1, 3, 4, 6; 3.4.1",
                 "R1's side of the static-pass commitment: REQUEST, wait for ACCEPTs until the "
                 "request timer expires (3 s, or at once when OnlyRobotRunning or the game "
                 "starts), CONFIRM the chosen partner (REJECT the others), wait for its "
                 "COMMITTED (1 s), answer COMMITTED. Reached when both are committed.",
                 ["The waiting states are BehaviorStop places: the taker stands while the "
                  "receiver answers (3.4.1).",
                  "As step 3 says, R1 decides when the timer expires, collecting every "
                  "acceptor; `RequestTimeExpired` already includes the early ends of 3.4.1.",
                  "R1 withdraws an unanswered request with STOPPED (broadcast) rather than "
                  "silently, so a robot whose ACCEPT was lost stops waiting at once.",
                  "While waiting for COMMITTED: the partner's STOPPED first (priority 4), then "
                  "the referee's STOP (3), then its COMMITTED (2), then the timer (1).",
                  "A STOP while R1 waits for ACCEPTs or for COMMITTED withdraws the attempt "
                  "with STOPPED at once: a set piece that was stopped is no pass to wait for.",
                  "A Send action that fails (no acceptor left to confirm, say) raises its "
                  "`...Failed` event, which withdraws the attempt like a timer."])
    send = net.place(B("BehaviorSendStaticPassRequest"), 1)
    wait_accept, confirm = B("BehaviorStop"), B("BehaviorSendConfirm")
    wait_committed, committed = B("BehaviorStop#2"), B("BehaviorSendCommitted")
    stopped, abandon = B("BehaviorSendStopped"), B("BehaviorAbandonCommitment")
    net.event("StaticPassRequestSent", [send], [wait_accept])
    net.t([wait_accept], [stopped], ["GameIsStopped"], priority=2)
    net.t([wait_accept], [confirm], ["RequestTimeExpired", "AcceptReceived"])
    net.t([wait_accept], [stopped], ["RequestTimeExpired", "!AcceptReceived"])
    net.event("ConfirmSent", [confirm], [wait_committed])
    _failed(net, confirm, stopped)
    net.t([wait_committed], [abandon], ["PartnerStoppedCommitment"], priority=4)
    net.t([wait_committed], [stopped], ["!PartnerStoppedCommitment", "GameIsStopped"], priority=3)
    net.t([wait_committed], [committed], ["CommittedReceived"], priority=2)
    net.t([wait_committed], [stopped], ["CommittedTimeExpired"], priority=1)
    net.event("CommittedSent", [committed], ["GOAL_REACHED"])
    _failed(net, committed, stopped)
    net.event("StoppedSent", [stopped], ["GOAL_NOT_REACHED"])
    net.event("CommitmentAbandoned", [abandon], ["GOAL_NOT_REACHED"])
    return net


def static_accept():
    net = _macro("CommitmentEstablishmentStaticPass_Accept", "2.5.1 steps 2, 5, 7; 3.4.1",
                 "R2's side of the static-pass commitment: wait for the request, ACCEPT, wait "
                 "for CONFIRM or REJECT (1 s), send COMMITTED, wait for R1's COMMITTED (1 s). "
                 "Reached when both are committed (\"R2 advances to the state R1Committed\").",
                 ["Step 2 has no timer in the thesis; R2 stops waiting for a request when the "
                  "game starts or stops (R1 stops waiting at START too) or when it is the only "
                  "robot running.",
                  "While waiting for CONFIRM or REJECT, R1's STOPPED (it withdrew its "
                  "request: no acceptor reached it in time) ends the attempt silently first "
                  "(priority 5): the confirm timer runs only while an answer may still come.",
                  "A STOP while R2 waits for CONFIRM ends the attempt with STOPPED at once "
                  "(as on R1's side). While R2 waits for R1's COMMITTED it does not: R1 may be "
                  "committed already, its COMMITTED (or STOPPED) on the way, and leaving would "
                  "end the attempt for R2 alone (docs/protocol-model-check.md); R2 stands "
                  "meanwhile, ReceiveFoul breaks the commitment at once when it is made, and "
                  "the timer ends the wait if nothing comes. A failed Send (`...Failed`) ends "
                  "it as a timer.",
                  "A REJECT ends the attempt silently; a timer that expires ends it with "
                  "STOPPED to R1 (step 7: \"sends the messages to R1 that the commitment "
                  "wasn't successful\", and at step 5 too, so R1 need not time out)."])
    wait_request = net.place(B("BehaviorStop"), 1)
    accept, wait_confirm = B("BehaviorSendStaticPassAccept"), B("BehaviorStop#2")
    committed, wait_committed = B("BehaviorSendCommitted"), B("BehaviorStop#3")
    stopped, abandon = B("BehaviorSendStopped"), B("BehaviorAbandonCommitment")
    net.t([wait_request], [accept], ["StaticPassRequest"], priority=4)
    net.t([wait_request], ["GOAL_NOT_REACHED"], ["!StaticPassRequest", "GameIsStarted"],
          priority=3)
    net.t([wait_request], ["GOAL_NOT_REACHED"], ["!StaticPassRequest", "GameIsStopped"],
          priority=2)
    net.t([wait_request], ["GOAL_NOT_REACHED"], ["!StaticPassRequest", "OnlyRobotRunning"],
          priority=1)
    net.event("StaticPassAcceptSent", [accept], [wait_confirm])
    _failed(net, accept, stopped)
    net.t([wait_confirm], [abandon], ["PartnerStoppedCommitment"], priority=5)
    net.t([wait_confirm], [abandon], ["RejectReceived"], priority=4)
    net.t([wait_confirm], [stopped], ["!PartnerStoppedCommitment", "!RejectReceived",
                                      "GameIsStopped"], priority=3)
    net.t([wait_confirm], [committed], ["ConfirmReceived"], priority=2)
    net.t([wait_confirm], [stopped], ["ConfirmTimeExpired"], priority=1)
    net.event("CommittedSent", [committed], [wait_committed])
    _failed(net, committed, stopped)
    net.t([wait_committed], [abandon], ["PartnerStoppedCommitment"], priority=4)
    net.t([wait_committed], ["GOAL_REACHED"], ["CommittedReceived"], priority=2)
    net.t([wait_committed], [stopped], ["CommittedTimeExpired"], priority=1)
    net.event("StoppedSent", [stopped], ["GOAL_NOT_REACHED"])
    net.event("CommitmentAbandoned", [abandon], ["GOAL_NOT_REACHED"])
    return net


def dynamic_establishment(name, request, thesis, role, requested, accepted, choice=False):
    net = _macro(name, thesis,
                 "The %s's dynamic-pass commitment (3.4.2): it asks for a %s pass when its "
                 "conditions hold, or accepts a pending %s-pass request. No timer while R1 "
                 "waits for ACCEPTs (it waits while its conditions hold), no CONFIRM: R1 "
                 "sends COMMITTED to the chosen partner and REJECT to the others in one step; "
                 "R2 answers COMMITTED; the last action announces the pass (DoingShortPass / "
                 "DoingLongPass). Runs beside the individual behaviour." %
                 (role, requested, accepted),
                 ["The wait states are memory places, not behaviours: the individual "
                  "behaviour keeps running beside the macro (Figures 15-16), and only the "
                  "single-action Send behaviours run next to it, for a tick or two.",
                  "R1 waits for ACCEPTs while its conditions hold, repeating its REQUEST "
                  "every `dynamic_pass_request_repeat` (wisdom; a receiver keeps it two "
                  "repeats long); it withdraws (STOPPED, broadcast) when its conditions go, "
                  "even with ACCEPTs in hand.",
                  "`AcceptsCollected`: R1 takes ACCEPTs for `dynamic_pass_accept_window` "
                  "(0.1 s) after the first, then chooses its partner as the static pass does "
                  "(the acceptor nearest the ball) rather than the first to answer.",
                  "A Send action that fails raises its `...Failed` event: the attempt ends "
                  "with STOPPED.",
                  "Waiting for COMMITTED (R1, step 6) or for COMMITTED/REJECT (R2, step 5): "
                  "the partner's STOPPED or a REJECT first, then `StopDynamicPass` (game "
                  "stopped, set piece, partner gone), then the partner's COMMITTED, then the "
                  "1 s timer.",
                  "The Attacker's and the Supporter's macros are the same net but for the "
                  "request (3.4.2: \"the macros are the same\")."] +
                 (["The Attacker chooses its pass (issue 16, the thesis' future work: more "
                   "than one behaviour per situation): the choice place `ChoosePass` goes to "
                   "the short-pass request on `ShortPassMoreLikely` and to the long-pass "
                   "request on `NOT_ShortPassMoreLikely`. wisdom sets the predicate from the "
                   "GSPN of Case 2 solved ahead of time for the taker's and the receiver's "
                   "squares (docs/gspn.md, \"The pass choice at run time\"), or from the "
                   "robot's fixed policy."] if choice else []))
    start = net.place("Start", 1)
    send_req, wait_accept = B("Behavior" + request), "WaitAccept"
    send_reqs = [send_req]
    commit1, wait_commit1 = B("BehaviorSendCommitted"), "WaitCommitted"
    accept, wait_commit2 = B("BehaviorSendDynamicPassAccept"), "WaitCommittedR2"
    commit2, doing = B("BehaviorSendCommitted#2"), B("BehaviorSendDoingPass")
    stopped, abandon = B("BehaviorSendStopped"), B("BehaviorAbandonCommitment")
    if choice:
        choose, send_long = "ChoosePass", B("BehaviorSendLongPassRequest")
        net.t([start], [choose], ["DynamicPassConditionsOK"], priority=2)
        net.t([choose], [send_req], ["ShortPassMoreLikely"])
        net.t([choose], [send_long], ["!ShortPassMoreLikely"])
        send_reqs.append(send_long)
    else:
        net.t([start], [send_req], ["DynamicPassConditionsOK"], priority=2)
    net.t([start], [accept], ["DynamicPassRequest", "DynamicPassAcceptConditionsOK"], priority=1)
    net.t([start], ["GOAL_NOT_REACHED"], ["!DynamicPassConditionsOK",
                                          "!DynamicPassAcceptConditionsOK"])
    for send in send_reqs:
        sent = send[len("behavior.Behavior"):].replace("Send", "") + "Sent"
        net.event(sent, [send], [wait_accept])
    net.t([wait_accept], [stopped], ["!DynamicPassConditionsOK"], priority=2)
    net.t([wait_accept], [commit1], ["AcceptsCollected", "DynamicPassConditionsOK"])
    net.event("CommittedSent", [commit1], [wait_commit1])
    _failed(net, commit1, stopped)
    net.t([wait_commit1], [abandon], ["PartnerStoppedCommitment"], priority=4)
    net.t([wait_commit1], [stopped], ["!PartnerStoppedCommitment", "StopDynamicPass"], priority=3)
    net.t([wait_commit1], [doing], ["CommittedReceived", "!StopDynamicPass"], priority=2)
    net.t([wait_commit1], [stopped], ["CommittedTimeExpired"], priority=1)
    net.event("DynamicPassAcceptSent", [accept], [wait_commit2])
    _failed(net, accept, stopped)
    net.t([wait_commit2], [abandon], ["RejectReceived"], priority=4)
    net.t([wait_commit2], [stopped], ["!RejectReceived", "StopDynamicPass"], priority=3)
    net.t([wait_commit2], [commit2], ["CommittedReceived", "!StopDynamicPass"], priority=2)
    net.t([wait_commit2], [stopped], ["ConfirmTimeExpired"], priority=1)
    net.event("CommittedSent", [commit2], [doing])
    _failed(net, commit2, stopped)
    net.event("DoingPassSent", [doing], ["GOAL_REACHED"])
    _failed(net, doing, stopped)
    net.event("StoppedSent", [stopped], ["GOAL_NOT_REACHED"])
    net.event("CommitmentAbandoned", [abandon], ["GOAL_NOT_REACHED"])
    return net


def commitment_breaking():
    net = _macro("CommitmentBreakingBC", "2.5.2-2.5.3, Figures 5-6",
                 "The commitment managers of one robot (Figure 6): from `Committed`, "
                 "EndCommitment<Me> sends STOPPED to the partner (its "
                 "<Me>StoppedCommitment); <Partner>StoppedCommitment or NotCommitted<Partner> "
                 "end it without waiting. Reached when this robot ended the commitment and "
                 "told the partner; not reached when the partner had left first.",
                 ["`PartnerStoppedCommitment` (priority 4): the partner's STOPPED came, it "
                  "knows: AbandonCommitment (silent).",
                  "`EndCommitmentMe` (3): SendStopped, reached.",
                  "`NotCommittedPartner` without a STOPPED (1; the partner is silent, not "
                  "running or lowered its Committed flag): SendStopped anyway (a lost STOPPED "
                  "or a partner coming back must not keep it waiting), not reached.",
                  "None of these (2; a parent broke off an establishment before both were "
                  "committed): SendStopped withdraws it, reached.",
                  "The macro never waits: the guards cover every valuation, so the robot is "
                  "out of the attempt (and its role no longer fixed) one tick after the "
                  "parent asked."])
    committed = net.place("Committed", 1)
    stopped, stopped_alone = B("BehaviorSendStopped"), B("BehaviorSendStopped#2")
    abandon = B("BehaviorAbandonCommitment")
    net.t([committed], [abandon], ["PartnerStoppedCommitment"], priority=4)
    net.t([committed], [stopped], ["!PartnerStoppedCommitment", "EndCommitmentMe"], priority=3)
    net.t([committed], [stopped], ["!PartnerStoppedCommitment", "!EndCommitmentMe",
                                   "!NotCommittedPartner"], priority=2)
    net.t([committed], [stopped_alone], ["!PartnerStoppedCommitment", "!EndCommitmentMe",
                                         "NotCommittedPartner"], priority=1)
    net.event("StoppedSent", [stopped], ["GOAL_REACHED"])
    net.event("StoppedSent", [stopped_alone], ["GOAL_NOT_REACHED"])
    net.event("CommitmentAbandoned", [abandon], ["GOAL_NOT_REACHED"])
    return net


def all_nets():
    nets = _all_nets()
    check_failure_exits(nets)
    return nets


def _all_nets():
    return [tactic_base(), tactic_keeper(), role_attacker(), role_defender(), role_supporter(),
            role_keeper(), find_foul_position(), take_foul(), receive_foul(),
            static_request(), static_accept(),
            dynamic_establishment("CommitmentEstablishmentDynamicPassAttacker",
                                  "SendShortPassRequest", "3.4.2, table 16, A.5", "attacker",
                                  "short or a long", "long", choice=True),
            dynamic_establishment("CommitmentEstablishmentDynamicPassSupporter",
                                  "SendLongPassRequest", "3.4.2, table 17, A.6", "supporter",
                                  "long", "short"),
            commitment_breaking()]
