"""The BehaviorExecutor nets: behaviours that mark primitive actions (thesis 3.3, 3.4;
tables 6-12, 15, 18, 19; Figure 14), the single-action behaviours, and the keeper's."""

from petri import Net, action

A = action


def _toggle(net, a, b, literal):
    """a -> b when `literal` holds, b -> a when it does not (no cycle: complementary)."""
    neg = literal[1:] if literal.startswith("!") else "!" + literal
    net.t([a], [b], [literal])
    net.t([b], [a], [neg])


def _dispatch(net, hub, options):
    """A decision tree as a net: the hub marks the option whose guard holds; the
    option returns to the hub as soon as one literal of its guard fails. The
    guards must be pairwise exclusive (some literal of one is the complement
    of one of the other), so no tick can cycle: an option only leaves when its
    guard is false, and the hub then picks the one option that is true."""
    for i, (place, guard) in enumerate(options):
        for other, guard2 in options[:i]:
            assert any(("!" + l if not l.startswith("!") else l[1:]) in guard2 for l in guard), \
                "%s: guards of %s and %s overlap" % (net.name, place, other)
    for place, guard in options:
        net.t([hub], [place], guard)
    for place, guard in options:
        # Every exit leads to the hub; distinct priorities only state an order.
        for i, literal in enumerate(guard):
            neg = literal[1:] if literal.startswith("!") else "!" + literal
            net.t([place], [hub], [neg], priority=len(guard) - i)


def single(name, act, thesis, purpose):
    """A behaviour that only runs the primitive action `act` (thesis 3.3, "Other Behaviors")."""
    net = Net(name, "behavior_executor", "behaviour", thesis, purpose)
    net.place(A(act), 1)
    return net


def send_once(name, act, event, thesis, purpose, choices=()):
    """A single-action behaviour whose action sends a message or raises a flag
    once: its event takes the token (thesis 3.1.2) to the memory place Sent,
    where the behaviour rests; the net that selected it moves on."""
    net = Net(name, "behavior_executor", "behaviour", thesis, purpose, choices)
    net.place(A(act), 1)
    net.event(event, [A(act)], ["Sent"])
    return net


def move2(name, act, at, thesis, purpose):
    """Figure 14: run the action that drives to a position; at it, Stop; pushed
    away from it (the predicate's hysteresis released), drive again."""
    net = Net(name, "behavior_executor", "behaviour", thesis, purpose,
              ["Figure 14 is lost; rebuilt from its caption and 3.3: `%s` until `%s`, then "
               "`Stop`; `Stop` goes back to `%s` when `%s` turns false again, so the "
               "behaviour keeps its position and can run alone forever." % (act, at, act, at)])
    net.place(A(act), 1)
    _toggle(net, A(act), A("Stop"), at)
    return net


def base_attack():
    net = Net("BehaviorBaseAttack", "behavior_executor", "behaviour", "3.3, table 6, A.10",
              "The attacker's individual behaviour while the game runs: find the ball, get "
              "behind it, catch it, dribble to the opponent goal and shoot.",
              ["The initial token is on `SearchBallAllOver`; with the ball in sight the first "
               "tick moves it on before any action starts.",
               "`CatchBall` leaves only with the ball (`HasBall`) or when the ball is lost from "
               "sight (the failure post-condition `NOT_SeeBall` of 2.3); it does not return to "
               "`Move2DribblePosition` when the robot leaves the dribble position, because "
               "catching means leaving it.",
               "\"Near the opponent goal\" is `IsNearOppGoal` (new in wisdom: the shooting range "
               "band). The thesis does not say how the robot \"chooses between\" `Dribble2Score` "
               "and `Aim2Score`; the memory places `Dribble2ScoreNext` / `Aim2ScoreNext` make it "
               "alternate, so an approach that failed is not repeated at once.",
               "`Kick` at `ShootingOpportunity` (kicker on) or on reaching the penalty area "
               "(`IsAtOppPenaltyArea`, with or without the kicker: the robot may not enter the "
               "goal area); `Kick` goes back to `Dribble2Goal` if the robot still holds the ball "
               "and neither reason holds any more, and to `Move2DribblePosition` once the ball "
               "has left.",
               "`Kick` also at `ClearanceOpportunity` (beyond 3.3): short of 3 m before their "
               "goal line and outside the shooting range, facing their goal, an opponent at it, "
               "the ball is kicked forward at once; a team that dribbles against a swarm loses "
               "the ball, first in front of its own goal (the baseline opponent, "
               "docs/measurements-sim.md).",
               "A robot that holds the ball (`HasBall`, e.g. it rolled into the drum) "
               "dribbles from wherever it is.",
               "`Move2OppPenaltyArea` (table 6) waits at the edge of the penalty area while the "
               "ball lies in the opponent goal area, as RoleAttacker does one level up, so the "
               "behaviour also runs correctly alone."])
    s, m, c, d = A("SearchBallAllOver"), A("Move2DribblePosition"), A("CatchBall"), A("Dribble2Goal")
    ds, ai, k, w = A("Dribble2Score"), A("Aim2Score"), A("Kick"), A("Move2OppPenaltyArea")
    net.place(s, 1)
    net.place("Dribble2ScoreNext", 1)
    net.place("Aim2ScoreNext")
    net.t([s], [m], ["SeeBall", "!HasBall"])
    net.t([s], [d], ["HasBall"])
    net.t([m], [d], ["HasBall"])
    net.t([m], [s], ["!HasBall", "!SeeBall"])
    net.t([m], [c], ["!HasBall", "SeeBall", "IsAtDribblePosition", "!BallInOppGoalArea"])
    net.t([m], [w], ["!HasBall", "SeeBall", "BallInOppGoalArea"])
    net.t([w], [m], ["!BallInOppGoalArea"])
    net.t([w], [s], ["BallInOppGoalArea", "!SeeBall"])
    net.t([c], [d], ["HasBall"])
    net.t([c], [s], ["!HasBall", "!SeeBall"])
    net.t([c], [w], ["!HasBall", "SeeBall", "BallInOppGoalArea"])
    net.t([d], [m], ["!HasBall"])
    net.t([d], [k], ["HasBall", "IsAtOppPenaltyArea"])
    net.t([d], [k], ["HasBall", "!IsAtOppPenaltyArea", "KickerOn", "ShootingOpportunity"])
    net.t([d], [k], ["HasBall", "!IsAtOppPenaltyArea", "KickerOn", "!ShootingOpportunity",
                     "!IsNearOppGoal", "ClearanceOpportunity"])
    near = ["HasBall", "!IsAtOppPenaltyArea", "KickerOn", "!ShootingOpportunity", "IsNearOppGoal"]
    net.t([d, "Dribble2ScoreNext"], [ds, "Aim2ScoreNext"], near, priority=2)
    net.t([d, "Aim2ScoreNext"], [ai, "Dribble2ScoreNext"], near, priority=1)
    for approach in (ds, ai):
        net.t([approach], [m], ["!HasBall"])
        net.t([approach], [k], ["HasBall", "ShootingOpportunity"])
        net.t([approach], [k], ["HasBall", "!ShootingOpportunity", "IsAtOppPenaltyArea"])
        net.t([approach], [d], ["HasBall", "!ShootingOpportunity", "!IsAtOppPenaltyArea",
                                "!IsNearOppGoal"])
    net.t([k], [m], ["!HasBall"])
    net.t([k], [d], ["HasBall", "!ShootingOpportunity", "!IsAtOppPenaltyArea",
                     "!ClearanceOpportunity"])
    return net


def base_defend():
    net = Net("BehaviorBaseDefend", "behavior_executor", "behaviour", "3.3, table 7, A.11",
              "The defender's individual behaviour while the game runs: cover the goal when "
              "the ball is seen, otherwise go to the defender position and search in front of "
              "the goal.",
              ["`SearchBallDefend` (the trapeze in front of the goal) leaves only when the ball "
               "is seen: it moves the robot off the defender position by design, so "
               "`IsAtDefenderPosition` turning false must not send it back."])
    m, s, c = A("Move2DefenderPosition"), A("SearchBallDefend"), A("CoverGoal")
    net.place(m, 1)
    net.t([m], [c], ["SeeBall"])
    net.t([m], [s], ["!SeeBall", "IsAtDefenderPosition"])
    net.t([s], [c], ["SeeBall"])
    net.t([c], [m], ["!SeeBall"])
    return net


def base_support():
    net = Net("BehaviorBaseSupport", "behavior_executor", "behaviour", "3.3, table 8, A.12",
              "The supporter's individual behaviour while the game runs: search the ball; "
              "follow it at two metres when the attacker holds it (or look for a pass position "
              "when the team wants long passes); otherwise cover the goal following the ball, "
              "and engage it when it comes close to our goal.",
              ["Written as a decision tree (the memory place `Select` marks the one action "
               "whose guard holds; an action returns to `Select` when a literal of its guard "
               "fails). The guards are pairwise exclusive, so no tick can cycle.",
               "\"Cannot locate the ball\" is `NOT_BallPositionKnown` (the team's ball): a "
               "supporter may follow a ball that only a teammate sees. Table 8's "
               "`SearchBallRandomly` is used (the prose says SearchBallAllOver).",
               "\"The ball too close to the team's goal\" is `BallCloseToOwnGoal`; the supporter "
               "then runs `Move2Ball` and, once `CloseToBall`, `CatchBall`."])
    _dispatch(net, net.place("Select", 1), [
        (A("SearchBallRandomly"), ["!BallPositionKnown"]),
        (A("FindPassPosition"), ["BallPositionKnown", "ShouldFindPassPosition"]),
        (A("FollowBallOnDistance"), ["BallPositionKnown", "!ShouldFindPassPosition",
                                     "AttackerHasBall"]),
        (A("CatchBall"), ["BallPositionKnown", "!ShouldFindPassPosition", "!AttackerHasBall",
                          "BallCloseToOwnGoal", "CloseToBall"]),
        (A("Move2Ball"), ["BallPositionKnown", "!ShouldFindPassPosition", "!AttackerHasBall",
                          "BallCloseToOwnGoal", "!CloseToBall"]),
        (A("CoverGoalFollowingBall"), ["BallPositionKnown", "!ShouldFindPassPosition",
                                       "!AttackerHasBall", "!BallCloseToOwnGoal"]),
    ])
    return net


FREE_KICKS = ["OurFreeKick", "OppFreeKick", "OurGoalKick", "OppGoalKick"]
CORNERS = ["OurCornerKick", "OppCornerKick"]
THROW_INS = ["OurThrowIn", "OppThrowIn"]
START_ONLY = ["OurKickOff", "OppKickOff", "OurPenalty", "OppPenalty"]


def foul_defend():
    net = Net("BehaviorFoulDefend", "behavior_executor", "behaviour", "3.3, table 9, A.16",
              "Positions the robot against a set piece, or beside one our team takes without "
              "it: the defend position of the foul type when the ball is seen, the start "
              "position when not (and always at a kickoff).",
              ["From `Stop` the foul type is read once (the referee sends STOP between set "
               "pieces, and a new one restarts the behaviour); inside a type only `SeeBall` "
               "switches between the defend position and `Move2StartPosition` (one "
               "`Move2StartPosition#<type>` place per type, so the switch back knows where to go).",
               "Penalties (not mentioned in 3.3) send the robot to its start position, like the "
               "kickoff: the rules keep every other robot far from the penalty mark. There the "
               "robot stops (`Stop#2`, the Figure 14 pattern with `IsAtStartPosition`).",
               "One priority per set-piece type orders the transitions out of `Stop`; the "
               "types exclude each other in wisdom, so the order never matters."])
    stop = net.place(A("Stop"), 1)
    priority = len(FREE_KICKS + CORNERS + THROW_INS + START_ONLY)
    for types, defend, suffix in ((FREE_KICKS, "Move2FreeKickDefendPosition", "freekick"),
                                  (CORNERS, "Move2CornerKickDefendPosition", "corner"),
                                  (THROW_INS, "Move2ThrowInDefendPosition", "throwin")):
        start = A("Move2StartPosition#" + suffix)
        for kind in types:
            net.t([stop], [A(defend)], [kind, "SeeBall"], priority=priority)
            net.t([stop], [start], [kind, "!SeeBall"], priority=priority)
            priority -= 1
        _toggle(net, A(defend), start, "!SeeBall")
    for kind in START_ONLY:
        net.t([stop], [A("Move2StartPosition")], [kind], priority=priority)
        priority -= 1
    _toggle(net, A("Move2StartPosition"), A("Stop#2"), "IsAtStartPosition")
    return net


def dropped_ball():
    net = Net("BehaviorDroppedBall", "behavior_executor", "behaviour", "3.2.2",
              "Where a robot waits for a dropped ball to be put into play: at the defensive "
              "set-piece position relative to the ball when it sees the ball, at its start "
              "position when not.",
              ["The thesis names the behaviour but not its actions. We use the free-kick "
               "defend position (the rule distance from the ball, between it and our goal, "
               "the attacker nearest) and the start position, as BehaviorFoulDefend does; "
               "the attacker takes the ball after START and the short pass follows."])
    stop = net.place(A("Stop"), 1)
    net.t([stop], [A("Move2FreeKickDefendPosition")], ["SeeBall"])
    net.t([stop], [A("Move2StartPosition")], ["!SeeBall"])
    _toggle(net, A("Move2FreeKickDefendPosition"), A("Move2StartPosition"), "!SeeBall")
    return net


def find_ball_in_corner():
    net = Net("BehaviorFindBallInCorner", "behavior_executor", "behaviour", "3.3, table 12, A.15",
              "Searches the ball at a corner kick: from the left corner to the right one and "
              "back (the opponent's corners at our corner kick, ours at theirs) until the ball "
              "is seen.",
              ["\"Left\" is +y seen from our goal (wisdom/positions.h). The swing from one corner "
               "to the other reads the arrival at one corner and not being at the other, so no "
               "valuation can swing it back and forth within a tick.",
               "Seeing the ball stops the robot (`Stop`); losing it again restarts the search "
               "at the left corner."])
    stop = net.place(A("Stop"), 1)
    for kind, side, prio in (("OurCornerKick", "Opp", 2), ("OppCornerKick", "Own", 1)):
        left, right = A("Search%sLeftCorner" % side), A("Search%sRightCorner" % side)
        net.t([stop], [left], [kind, "!SeeBall"], priority=prio)
        net.t([left], [right], ["IsAt%sLeftCorner" % side, "!IsAt%sRightCorner" % side])
        net.t([right], [left], ["IsAt%sRightCorner" % side, "!IsAt%sLeftCorner" % side])
        net.t([left], [stop], ["SeeBall"], priority=2)
        net.t([right], [stop], ["SeeBall"], priority=2)
    return net


def search_dropped_ball_points():
    net = Net("BehaviorSearchDroppedBallPoints", "behavior_executor", "behaviour", "3.2.2, table 5",
              "Searches the ball at a dropped ball when nobody knows where it is.",
              ["The rules of 2010 name no dropped-ball points and atlas has no action for "
               "them: the behaviour tours the field with `SearchBallAllOver` until the ball is "
               "seen, then stops (the Figure 14 pattern with `SeeBall`)."])
    s = net.place(A("SearchBallAllOver"), 1)
    _toggle(net, s, A("Stop"), "SeeBall")
    return net


def foul_taker_alone():
    net = Net("BehaviorFoulTakerAlone", "behavior_executor", "behaviour", "3.3, table 10, A.19",
              "Takes our set piece alone when no commitment could be made: to the ball, turn "
              "to the opponent goal, wait for START, catch, kick hard, announce the foul taken.",
              ["\"Facing the goal\" is `IsTurnedToOppGoal` (new in wisdom).",
               "After START the robot goes for the ball from wherever it is (`CatchBall` "
               "drives to it): the set piece must be taken within the box's seven seconds.",
               "Before START, `Stop` goes back to turning or to the ball when the hysteresis "
               "of `IsTurnedToOppGoal` or `CloseToBall` releases.",
               "After `SendFoulTaken` the token rests on `Stop#2` and returns to the initial "
               "place when the game is no longer started, so the behaviour can run alone "
               "(the thesis' A.18/A.17 have such transitions for testing); in the hierarchy "
               "TakeFoul leaves on `OurFoulTaken` first."])
    m, ta, st, c = A("Move2Ball"), A("TurnAroundBallToOppGoal"), A("Stop"), A("CatchBall")
    k, send, done = A("Kick"), A("SendFoulTaken"), A("Stop#2")
    net.place(m, 1)
    net.t([m], [ta], ["CloseToBall", "!GameIsStarted"])
    net.t([m], [c], ["GameIsStarted"])
    net.t([ta], [st], ["IsTurnedToOppGoal", "CloseToBall", "!GameIsStarted"])
    net.t([ta], [m], ["!CloseToBall", "!GameIsStarted"])
    net.t([ta], [c], ["GameIsStarted"])
    net.t([st], [c], ["GameIsStarted"])
    net.t([st], [m], ["!CloseToBall", "!GameIsStarted"])
    net.t([st], [ta], ["CloseToBall", "!IsTurnedToOppGoal", "!GameIsStarted"])
    net.t([c], [k], ["HasBall"])
    net.t([k], [send], ["!HasBall"])
    net.event("FoulTakenSent", [send], [done])
    net.t([done], [m], ["!GameIsStarted"])
    return net


def penalty_taker():
    net = Net("BehaviorPenaltyTaker", "behavior_executor", "behaviour", "3.3, table 11, A.20",
              "Takes our penalty: wait at midfield for START, go to the opponent penalty area "
              "until the ball is seen, to the ball, catch it, turn to the goal, kick, announce "
              "the penalty taken.",
              ["\"Facing the goal\" is `IsTurnedToOppGoal` (new in wisdom); with the ball held "
               "only the goal's bearing counts.",
               "The thesis' SendPenaltTaken / SendPenaltyTaker is `SendPenaltyTaken`.",
               "`Stop#2` after the announcement returns to `Move2Midfield` when the game is no "
               "longer started (running alone; TakeFoul leaves on `PenaltyTaken` first)."])
    mid, st, area, m = A("Move2Midfield"), A("Stop"), A("Move2OppPenaltyArea"), A("Move2Ball")
    c, ta, k = A("CatchBall"), A("TurnAroundBallToOppGoal"), A("Kick")
    send, done = A("SendPenaltyTaken"), A("Stop#2")
    net.place(mid, 1)
    net.t([mid], [st], ["IsAtMidfield", "!GameIsStarted"])
    net.t([mid], [area], ["GameIsStarted"])
    net.t([st], [mid], ["!IsAtMidfield", "!GameIsStarted"])
    net.t([st], [area], ["GameIsStarted"])
    net.t([area], [m], ["SeeBall"])
    net.t([m], [area], ["!SeeBall", "!CloseToBall"])
    net.t([m], [c], ["CloseToBall"])
    net.t([c], [m], ["!CloseToBall", "!HasBall"])
    net.t([c], [ta], ["HasBall"])
    net.t([ta], [k], ["HasBall", "IsTurnedToOppGoal"])
    net.t([ta], [m], ["!HasBall"])
    net.t([k], [send], ["!HasBall"])
    net.event("PenaltyTakenSent", [send], [done])
    net.t([done], [mid], ["!GameIsStarted"])
    return net


def foul_taker():
    net = Net("BehaviorFoulTaker", "behavior_executor", "behaviour", "3.4.1, A.18",
              "The taker's part of the static pass: to the take-foul position facing the "
              "receiver, wait for START and the receiver's Ready2ReceiveFoul (second "
              "synchronism point), then pass straight from the spot or, with the lane to the "
              "receiver blocked, after a dribble that opens it; announce the foul taken.",
              ["`Stop` goes back to `Move2TakeFoulPosition` if the robot is pushed off the "
               "position before START.",
               "Two behaviours for one situation (issue 16, the thesis' future work): when the "
               "set piece starts, the choice place `ChooseFoulPlay` goes to the direct pass "
               "(`CatchBall`, `Kick2Foul`) on `FoulPassLaneClear` and to the pass after a "
               "dribble (`CatchBall#2`, `Dribble2PassLane`, then `Kick2Foul` once "
               "`FoulPassLaneClear` holds) on `NOT_FoulPassLaneClear`. wisdom's predicate "
               "reads the opponents near the line from the ball to the receiver; "
               "Dribble2PassLane carries the ball across that line, away from the nearest "
               "opponent. A lane that never clears leaves the taker holding the ball at "
               "the dribble's end until the set-piece timer breaks the commitment "
               "(StopFoulCommitment) and TakeFoul goes on alone.",
               "Three robots (issue 16): when the taker committed with two receivers "
               "(`static_pass_receivers: 2`, the commitment of N partners), a blocked lane to "
               "the first with a clear lane to the second (`FallbackPassLaneClear`) makes "
               "`PassToFallbackReceiver` turn the pass to the second before the direct pass; "
               "the dribble comes only when both lanes are blocked. With one receiver "
               "`FallbackPassLaneClear` is false and the net is the two-robot one.",
               "A ball lost while dribbling is caught again (`CatchBall#2`).",
               "The thesis' T6 (back to the initial marking, for running alone) is the "
               "transition out of `Stop#2` when the game is no longer started."])
    m, st, c, k = A("Move2TakeFoulPosition"), A("Stop"), A("CatchBall"), A("Kick2Foul")
    c2, dribble = A("CatchBall#2"), A("Dribble2PassLane")
    fallback = A("PassToFallbackReceiver")
    send, done = A("SendFoulTaken"), A("Stop#2")
    choose = "ChooseFoulPlay"
    net.place(m, 1)
    net.t([m], [st], ["IsAtTakeFoulPosition"])
    net.t([st], [m], ["!IsAtTakeFoulPosition", "!GameIsStarted"])
    net.t([st], [choose], ["GameIsStarted", "Ready2ReceiveFoul"])
    net.t([choose], [c], ["FoulPassLaneClear"])
    net.t([choose], [fallback], ["!FoulPassLaneClear", "FallbackPassLaneClear"])
    net.t([choose], [c2], ["!FoulPassLaneClear", "!FallbackPassLaneClear"])
    net.event("FallbackReceiverChosen", [fallback], [c])
    net.event("FallbackReceiverFailed", [fallback], [c2], priority=2)
    net.t([c], [k], ["HasBall"])
    net.t([c2], [dribble], ["HasBall"])
    net.t([dribble], [k], ["HasBall", "FoulPassLaneClear"])
    net.t([dribble], [c2], ["!HasBall"])
    net.t([k], [send], ["!HasBall"])
    net.event("FoulTakenSent", [send], [done])
    net.t([done], [m], ["!GameIsStarted"])
    return net


def foul_receiver():
    net = Net("BehaviorFoulReceiver", "behavior_executor", "behaviour", "3.4.1, table 15, A.17",
              "The receiver's part of the static pass: to the receive position, announce "
              "Ready2Receive (first synchronism point), wait for OurFoulTaken (second), then "
              "to the ball.",
              ["Table 15 lists TakeFoul's behaviours by mistake; the actions are those of the "
               "prose: `Move2ReceiveFoulPosition`, `SendReady2Receive`, `Stop`, `Move2Ball`.",
               "`Stop` goes back to the receive position if the robot is pushed off it before "
               "the foul is taken (and announces Ready2Receive again: the flag is idempotent).",
               "The thesis' T4 (back to the initial marking) leaves `Move2Ball` when "
               "`OurFoulTaken` turns false. In the hierarchy ReceiveFoul ends the relational "
               "behaviour at `OurFoulTaken` in the same tick, so `Move2Ball` only runs alone; "
               "the receiver then gets the ball as the new attacker."])
    m, send, st, ball = (A("Move2ReceiveFoulPosition"), A("SendReady2Receive"), A("Stop"),
                         A("Move2Ball"))
    net.place(m, 1)
    net.t([m], [send], ["IsAtReceiveFoulPosition"])
    net.event("Ready2ReceiveSent", [send], [st])
    net.t([st], [ball], ["OurFoulTaken"])
    net.t([st], [m], ["!IsAtReceiveFoulPosition", "!OurFoulTaken"])
    net.t([ball], [m], ["!OurFoulTaken"])
    return net


def dynamic_pass_receiver():
    net = Net("BehaviorDynamicPassReceiver", "behavior_executor", "behaviour",
              "3.4.2, table 18, A.13",
              "The receiver's part of a dynamic pass: to the receive position (in front of the "
              "attacker for a short pass, where it stands for a long one), announce "
              "Ready2Receive, wait for PassDone, to the ball, catch it, announce the pass ended.",
              ["The receive position depends on the pass (DoingShortPass / DoingLongPass); the "
               "action and `IsAtDynamicPassReceivePosition` read the pass kind themselves, so "
               "the net needs no branch on it.",
               "Once the partner announced `PassDone` the receiver goes for the ball from "
               "wherever it is: a receiver pushed off its position after Ready2Receive (the "
               "passer moves away from the ball towards it) must not wait for the position "
               "again while the ball lies free.",
               "`CatchBall` goes back to `Move2Ball` when the ball is out of reach again "
               "(`NOT_CloseToBall` and not held).",
               "`Stop#2` returns to the initial place when `DynamicPassEnded` turns false (a "
               "later attempt), for running alone; RoleSupporter leaves at `DynamicPassEnded`."])
    m, send, st = A("Move2DynamicPassReceivePosition"), A("SendReady2Receive"), A("Stop")
    ball, c, ended, done = A("Move2Ball"), A("CatchBall"), A("SendDynamicPassEnded"), A("Stop#2")
    net.place(m, 1)
    net.t([m], [ball], ["PassDone"], priority=2)
    net.t([m], [send], ["IsAtDynamicPassReceivePosition", "!PassDone"], priority=1)
    net.event("Ready2ReceiveSent", [send], [st])
    net.t([st], [ball], ["PassDone"])
    net.t([st], [m], ["!IsAtDynamicPassReceivePosition", "!PassDone"])
    net.t([ball], [c], ["CloseToBall"], priority=2)
    net.t([ball], [m], ["!PassDone"], priority=1)
    net.t([c], [ball], ["!CloseToBall", "!HasBall"])
    net.t([c], [ended], ["HasBall"])
    net.event("DynamicPassEndedSent", [ended], [done])
    net.t([done], [m], ["!DynamicPassEnded"])
    return net


def dynamic_pass_taker():
    net = Net("BehaviorDynamicPassTaker", "behavior_executor", "behaviour",
              "3.4.2, table 19, A.14",
              "The passer's part of a dynamic pass: turn to the partner, wait for its "
              "Ready2Receive, then kick to it (long pass) or leave the ball behind with "
              "MoveAwayFromBall (short pass), and announce PassDone; a ball lost while waiting "
              "is caught again first.",
              ["`MoveAwayFromBall` ends when the ball is out of reach (`NOT_CloseToBall`), "
               "`Kick` when the ball has left (`NOT_HasBall`).",
               "`Stop#2` returns to the initial place when `PassDone` turns false (a later "
               "attempt), for running alone; the role leaves at `DynamicPassEnded` or "
               "`StopDynamicPass`."])
    ta, st, ball, c = A("TurnAroundBallToPartner"), A("Stop"), A("Move2Ball"), A("CatchBall")
    k, away, send, done = A("Kick"), A("MoveAwayFromBall"), A("SendPassDone"), A("Stop#2")
    net.place(ta, 1)
    net.t([ta], [st], ["HasBall", "IsTurnedToPartner"])
    net.t([ta], [ball], ["!HasBall"])
    net.t([st], [ta], ["HasBall", "!IsTurnedToPartner", "!PartnerReady2Receive"])
    net.t([st], [ball], ["!HasBall"])
    net.t([st], [k], ["HasBall", "PartnerReady2Receive", "DoingLongPass"], priority=2)
    net.t([st], [away], ["HasBall", "PartnerReady2Receive", "DoingShortPass"], priority=1)
    net.t([ball], [c], ["CloseToBall"])
    net.t([c], [ball], ["!CloseToBall", "!HasBall"])
    net.t([c], [ta], ["HasBall"])
    net.t([k], [send], ["!HasBall"])
    net.t([away], [send], ["!CloseToBall"])
    net.event("PassDoneSent", [send], [done])
    net.t([done], [ta], ["!PassDone"])
    return net


def keep_goal():
    net = Net("BehaviorKeepGoal", "behavior_executor", "behaviour", "(new: the goalkeeper)",
              "The goalkeeper's behaviour while the game runs: on its line when nobody knows "
              "the ball, covering the goal otherwise, and clearing a ball that comes within "
              "reach (catch it, kick it away).",
              ["Not in the thesis, which keeps the keeper out of its roles; a five-robot team "
               "needs one. A decision tree like BehaviorBaseSupport's over `HasBall`, "
               "`BallPositionKnown` and `CloseToBall`, with the atlas actions that exist "
               "(`Move2StartPosition` is the keeper's place on the goal line).",
               "Holding the ball, the keeper kicks at once, whichever way it faces: turning "
               "first to the opponent goal (`TurnAroundBallToOppGoal`) lost the ball in front "
               "of the goal to the baseline's swarm (docs/measurements-sim.md).",
               "A ball rolling at the goal mouth (`BallShotAtOwnGoal`) is intercepted "
               "(`InterceptBall`: the earliest point of its path the keeper reaches first, "
               "then caught): `CoverGoal` keeps the ball as an obstacle to drive around, so "
               "a keeper that only covered stepped aside from the shots it stood in front of "
               "and deflected them in."])
    _dispatch(net, net.place("Select", 1), [
        (A("Kick"), ["HasBall"]),
        (A("Move2StartPosition"), ["!HasBall", "!BallPositionKnown"]),
        (A("InterceptBall"), ["!HasBall", "BallPositionKnown", "BallShotAtOwnGoal"]),
        (A("CoverGoal"), ["!HasBall", "BallPositionKnown", "!BallShotAtOwnGoal", "!CloseToBall"]),
        (A("CatchBall"), ["!HasBall", "BallPositionKnown", "!BallShotAtOwnGoal", "CloseToBall"]),
    ])
    return net


SEND_BEHAVIOURS = [
    # (behaviour, action, event, thesis, purpose)
    ("BehaviorSendFoulFinished", "SendFoulTaken", "FoulTakenSent", "3.4.1, tables 13-14",
     "Announces the end of the static pass to the team (raises FoulTaken) after the "
     "commitment was broken, so every teammate leaves the set piece even if it missed the "
     "taker's announcement."),
    ("BehaviorSendStaticPassRequest", "SendStaticPassRequest", "StaticPassRequestSent",
     "2.5.1 step 1", "R1 asks the team for a static-pass partner (broadcast REQUEST)."),
    ("BehaviorSendStaticPassAccept", "SendStaticPassAccept", "StaticPassAcceptSent",
     "2.5.1 step 2", "R2 answers the static-pass request with ACCEPT."),
    ("BehaviorSendShortPassRequest", "SendShortPassRequest", "ShortPassRequestSent",
     "3.4.2, table 16", "The attacker asks for a short-pass partner (REQUEST)."),
    ("BehaviorSendLongPassRequest", "SendLongPassRequest", "LongPassRequestSent",
     "3.4.2, table 17", "The supporter asks the attacker for a long pass (REQUEST)."),
    ("BehaviorSendDynamicPassAccept", "SendDynamicPassAccept", "DynamicPassAcceptSent",
     "3.4.2", "R2 answers the pending dynamic-pass request with ACCEPT."),
    ("BehaviorSendConfirm", "SendConfirm", "ConfirmSent", "2.5.1 step 4",
     "R1 confirms the chosen partner (CONFIRM) and rejects the other candidates (REJECT)."),
    ("BehaviorSendCommitted", "SendCommitted", "CommittedSent", "2.5.1 steps 5-6, 3.4.2",
     "Sends COMMITTED to the partner; in a dynamic pass R1 chooses the partner here and "
     "rejects the others in the same step."),
    ("BehaviorSendStopped", "SendStopped", "StoppedSent", "2.5.2-2.5.3",
     "EndCommitment<Me>: sends STOPPED to the partner (broadcast while there is none, "
     "withdrawing a request) and ends the attempt."),
    ("BehaviorAbandonCommitment", "AbandonCommitment", "CommitmentAbandoned", "2.5.1 step 5",
     "Ends the attempt without a message (the partner already knows: it rejected or stopped)."),
    ("BehaviorSendDoingPass", "SendDoingPass", "DoingPassSent", "3.4.2",
     "The last action of a dynamic-pass commitment: announces which pass is performed "
     "(raises DoingShortPass or DoingLongPass, from the commitment's behaviour)."),
]


def all_nets():
    nets = [base_attack(), base_defend(), base_support(), foul_defend(), dropped_ball(),
            find_ball_in_corner(), search_dropped_ball_points(), foul_taker_alone(),
            penalty_taker(), foul_taker(), foul_receiver(), dynamic_pass_receiver(),
            dynamic_pass_taker(), keep_goal()]
    nets += [
        move2("BehaviorMove2OppPenaltyArea", "Move2OppPenaltyArea", "IsAtOppPenaltyArea",
              "3.2.2, 3.3, Figure 14",
              "Waits at the edge of the opponent penalty area (the attacker while the ball is "
              "in the opponent goal area)."),
        move2("BehaviorMove2Midfield", "Move2Midfield", "IsAtMidfield", "3.2.2, Figure 14",
              "Goes to the centre spot, in our half (FindFoulPosition at our kickoff)."),
        move2("BehaviorMove2OwnPenaltyArea", "Move2OwnPenaltyArea", "IsAtOwnPenaltyArea",
              "3.2.2, table 5, Figure 14",
              "Goes into our penalty area (FindFoulPosition at our goal kick)."),
        move2("BehaviorMove2StartPosition", "Move2StartPosition", "IsAtStartPosition",
              "3.3, Figure 14",
              "Goes to the robot's start position (the goalkeeper at set pieces)."),
        single("BehaviorStop", "Stop", "3.2.2, 3.3",
               "Stands still (the initial behaviour of every role and macro; waiting states "
               "of the static-pass commitment)."),
        single("BehaviorHalt", "Stop(halt=true)", "3.2.1 (new)",
               "Stands still at once: zero wheel speed from its first tick, without the "
               "deceleration ramp (the referee's STOP: the keeper while the game "
               "is stopped)."),
    ]
    for name, act, event, thesis, purpose in SEND_BEHAVIOURS:
        nets.append(send_once(name, act, event, thesis, purpose))
    return nets
