"""Case 2 of the thesis (4.2.2, Figures 28-29, Appendix B), rebuilt from its
text: the dynamic pass at the BehaviorCoordinator level (the commitment
macros replaced by timed transitions for their duration), the receiver and
taker behaviours (A.13, A.14), environment models B.1.1-B.1.16 and action
models B.2.1-B.2.10. Every choice is explained in docs/analysis-models.md.
Writes case2/*.pnml; the two initial markings of 4.2.2 are short_pass.pnml
and long_pass.pnml (scenario nets: places only).

Field positions: X1, X2 across the 12 m width, Y1..Y3 along the 18 m length
(6 m squares); robot 1 also has XY, outside the squares (MoveAwayFromBall).
"""

import argparse
import json
import os
import sys

from pipe2 import Net

CELLS = ["X%dY%d" % (x, y) for y in (1, 2, 3) for x in (1, 2)]
STEP = 3.5 / 6.0  # 1/s: one 6 m square at 3.5 m/s
RUN = "action.BehaviorDynamicPass"

# Every rate of the model by name: the thesis-style guesses (docs/analysis-models.md
# says why each). The nets are written with these; --calibrated replaces some by
# rates measured in simulated play (CALIBRATION below) and prints them as pnet
# --set overrides, so there is one set of nets.
GUESSED = {
    "establish": 2.0,  # macro.CommitmentEstablishment: 0.5 s for request and accept
    "breaking": 2.0,  # macro.CommitmentBreaking: 0.5 s
    "message": 10.0,  # Send* actions: 0.1 s on the team bus
    "reset": 2.0,  # a message predicate reads true for 0.5 s
    "roll_stop": 0.5,  # B.1.1: 2 s of rolling
    "roll_start": 0.05,  # B.1.1: someone else touches the ball
    "drift": 0.3,  # B.1.2: a rolling free ball to a neighbouring square
    "close_lost": 1.0,  # B.1.8/12: no longer close to a rolling ball
    "r1_lose": 0.1,  # B.1.9: robot 1 loses the ball (turning with it)
    "r2_lose": 0.02,  # B.1.13: robot 2 loses the ball it stands with
    "turn_drift": 0.2,  # B.1.10: the heading drifts off the partner after 5 s
    "stop_pass": 1.0 / 20.0,  # B.1.16: the time allotted to a pass
    "r1_catch_still": 1.0, "r1_catch_rolling": 0.25,  # B.2.1
    "r2_catch_still": 1.0, "r2_catch_rolling": 0.25,  # B.2.5
    "kick": 5.0,  # B.2.2: 0.2 s to kick
    "kick_reach": 0.6,  # B.2.2: share of kicks to the square two rows ahead (the receiver's)
    "move_away": 2.0,  # B.2.3
    "turn": 1.0,  # B.2.4
    "receive_step": STEP,  # B.2.6: one square towards the receiving square
    "r1_step": STEP, "r2_step": STEP,  # B.2.10: one square towards the ball
    "r1_close_still": 2.0, "r1_close_rolling": 0.5,  # B.2.10: close to the ball on its square
    "r2_close_still": 2.0, "r2_close_rolling": 0.5,
}
R = dict(GUESSED)  # the rates the nets are built with


def pred(name, value=True):
    return ("predicate." if value else "predicate.NOT_") + name


def pair(net, *names, true=()):
    for name in names:
        net.predicate(name, name in true)


def flip(net, name, rate, predicate, to, reads=(), immediate=False, inputs=(), outputs=()):
    ins = [pred(predicate, not to)] + list(inputs)
    outs = [pred(predicate, to)] + list(outputs)
    if immediate:
        return net.immediate(name, inputs=ins, outputs=outs, reads=reads)
    return net.timed(name, rate, inputs=ins, outputs=outs, reads=reads)


def neighbours(cell):
    x, y = int(cell[1]), int(cell[3])
    out = []
    for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1)):
        if 1 <= x + dx <= 2 and 1 <= y + dy <= 3:
            out.append("X%dY%d" % (x + dx, y + dy))
    return out


def distance(a, b):
    return abs(int(a[1]) - int(b[1])) + abs(int(a[3]) - int(b[3]))


def move(net, name, rate, who, a, b, reads):
    net.timed(name, rate, inputs=[pred(who + a), pred(who + b, False)],
              outputs=[pred(who + a, False), pred(who + b)], reads=reads)


# ---------------------------------------------------------------- coordinator

def coordinator():
    """Figure 28: the dynamic pass in the role, at the BehaviorCoordinator level."""
    net = Net("DynamicPassCoordinator", columns=4)
    net.place("DynamicPassControl", 1)
    net.place("macro.CommitmentEstablishment")
    net.place(RUN)
    net.place("macro.CommitmentBreaking")
    net.place("PassOver")
    pair(net, "DynamicPassConditionsMet", "GameIsStarted", "DynamicPassEnded", "StopDynamicPass")
    net.immediate("T1", inputs=["DynamicPassControl"], outputs=["macro.CommitmentEstablishment"],
                  reads=[pred("DynamicPassConditionsMet"), pred("GameIsStarted")])
    # The macros' durations: a request and an acceptance over the bus.
    net.timed("CommitmentEstablished", R["establish"], inputs=["macro.CommitmentEstablishment"], outputs=[RUN])
    net.immediate("T2", inputs=[RUN], outputs=["macro.CommitmentBreaking"],
                  reads=[pred("DynamicPassEnded")])
    net.immediate("T3", inputs=[RUN], outputs=["macro.CommitmentBreaking"],
                  reads=[pred("StopDynamicPass")], priority=2)
    net.timed("CommitmentBroken", R["breaking"], inputs=["macro.CommitmentBreaking"], outputs=["PassOver"])
    return net


# ---------------------------------------------------------------- behaviours

def receiver():
    """A.13 BehaviorDynamicPassReceiver (robot 2)."""
    net = Net("BehaviorDynamicPassReceiver", columns=4)
    net.place(RUN)
    net.place("Start", 1)
    for a in ("R2Move2ReceivePosition", "SendReady2Receive", "R2Stop", "R2Move2Ball",
              "R2CatchBall", "SendDynamicPassEnded", "R2Done"):
        net.place("action." + a if a != "R2Done" else "R2Done")
    pair(net, "R2IsAtReceivePosition", "PartnerReady2Receive", "PassDone", "R2CloseToBall",
         "R2HasBall", "DynamicPassEnded")
    chain = [("T0", "Start", "action.R2Move2ReceivePosition", []),
             ("T1", "action.R2Move2ReceivePosition", "action.SendReady2Receive",
              [pred("R2IsAtReceivePosition")]),
             ("T2", "action.SendReady2Receive", "action.R2Stop", [pred("PartnerReady2Receive")]),
             ("T3", "action.R2Stop", "action.R2Move2Ball", [pred("PassDone")]),
             ("T4", "action.R2Move2Ball", "action.R2CatchBall", [pred("R2CloseToBall")]),
             ("T5", "action.R2CatchBall", "action.SendDynamicPassEnded", [pred("R2HasBall")]),
             ("T6", "action.SendDynamicPassEnded", "R2Done", [pred("DynamicPassEnded")]),
             ("T7", "action.R2CatchBall", "action.R2Move2Ball", [pred("R2CloseToBall", False)])]
    for name, a, b, reads in chain:
        net.immediate(name, inputs=[a], outputs=[b], reads=[RUN] + reads)
    return net


def taker():
    """A.14 BehaviorDynamicPassTaker (robot 1)."""
    net = Net("BehaviorDynamicPassTaker", columns=4)
    net.place(RUN)
    net.place("Start", 1)
    for a in ("R1TurnToPartner", "R1Stop", "R1Move2Ball", "R1CatchBall", "R1Kick",
              "R1MoveAwayFromBall", "SendPassDone"):
        net.place("action." + a)
    net.place("R1Done")
    pair(net, "R1IsTurnedToPartner", "PartnerReady2Receive", "R1HasBall", "R1CloseToBall",
         "DoingShortPass", "DoingLongPass", "PassDone", "R1AtXY")
    chain = [("T0", "Start", "action.R1TurnToPartner", []),
             ("T1", "action.R1TurnToPartner", "action.R1Stop", [pred("R1IsTurnedToPartner")]),
             ("T2", "action.R1Stop", "action.R1Kick",
              [pred("PartnerReady2Receive"), pred("DoingLongPass"), pred("R1HasBall")]),
             ("T3", "action.R1Stop", "action.R1MoveAwayFromBall",
              [pred("PartnerReady2Receive"), pred("DoingShortPass"), pred("R1HasBall")]),
             ("T4", "action.R1Kick", "action.SendPassDone", [pred("R1HasBall", False)]),
             ("T5", "action.R1MoveAwayFromBall", "action.SendPassDone", [pred("R1AtXY")]),
             ("T6", "action.SendPassDone", "R1Done", [pred("PassDone")]),
             # Losing the ball while turning or waiting: fetch it again.
             ("T7", "action.R1TurnToPartner", "action.R1Move2Ball", [pred("R1HasBall", False)]),
             ("T8", "action.R1Stop", "action.R1Move2Ball", [pred("R1HasBall", False)]),
             ("T9", "action.R1Move2Ball", "action.R1CatchBall", [pred("R1CloseToBall")]),
             ("T10", "action.R1CatchBall", "action.R1TurnToPartner", [pred("R1HasBall")])]
    for name, a, b, reads in chain:
        net.immediate(name, inputs=[a], outputs=[b], reads=[RUN] + reads)
    return net


# ---------------------------------------------------------------- environment (B.1)

def ball_movement():
    """B.1.1: the ball rolls or stops by friction and other agents, unless a robot holds it."""
    net = Net("BallMovement", columns=4)
    pair(net, "BallMoving", "HasBall")
    free = [pred("HasBall", False)]
    flip(net, "T1", R["roll_stop"], "BallMoving", False, reads=free)  # friction
    flip(net, "T2", R["roll_start"], "BallMoving", True, reads=free)  # someone else touches it
    return net


def ball_position():
    """B.1.2: a rolling ball free of robots drifts to a neighbouring square."""
    net = Net("BallPosition", columns=6)
    pair(net, *["Ball" + c for c in CELLS])
    pair(net, "HasBall", "BallMoving")
    k = 0
    for a in CELLS:
        for b in neighbours(a):
            k += 1
            move(net, "T%d" % k, R["drift"], "Ball", a, b, [pred("HasBall", False), pred("BallMoving")])
    return net


def conditions_met():
    """B.1.3: long pass: robot 2 at X1Y3; short pass: robot 1 has the ball."""
    net = Net("DynamicPassConditionsMet", columns=4)
    pair(net, "DynamicPassConditionsMet", "DoingShortPass", "DoingLongPass", "R1HasBall",
         "R2X1Y3")
    flip(net, "T1", 0, "DynamicPassConditionsMet", True, immediate=True,
         reads=[pred("DoingShortPass"), pred("R1HasBall")])
    flip(net, "T2", 0, "DynamicPassConditionsMet", True, immediate=True,
         reads=[pred("DoingLongPass"), pred("R2X1Y3")])
    return net


def resetting(name):
    """B.1.4, B.1.6, B.1.7: a message predicate reads false again after a while."""
    net = Net(name, columns=4)
    pair(net, name)
    flip(net, "T1", R["reset"], name, False)
    return net


def has_ball():
    """B.1.5: HasBall holds while either robot has the ball."""
    net = Net("HasBall", columns=4)
    pair(net, "HasBall", "R1HasBall", "R2HasBall")
    flip(net, "T1", 0, "HasBall", True, immediate=True, reads=[pred("R1HasBall")])
    flip(net, "T2", 0, "HasBall", True, immediate=True, reads=[pred("R2HasBall")])
    flip(net, "T3", 0, "HasBall", False, immediate=True,
         reads=[pred("R1HasBall", False), pred("R2HasBall", False)])
    return net


def close_to_ball(robot):
    """B.1.8, B.1.12: a robot not holding the ball stops being close to a rolling one."""
    net = Net(robot + "CloseToBall", columns=4)
    pair(net, robot + "CloseToBall", robot + "HasBall", "BallMoving")
    flip(net, "T1", R["close_lost"], robot + "CloseToBall", False,
         reads=[pred(robot + "HasBall", False), pred("BallMoving")])
    return net


def robot_has_ball(robot):
    """B.1.9, B.1.13: as Case 1's HasBall: the ball can be lost at any time."""
    net = Net(robot + "HasBall", columns=4)
    pair(net, robot + "HasBall")
    flip(net, "T1", R[robot.lower() + "_lose"], robot + "HasBall", False)
    return net


def turned_to_partner():
    """B.1.10: the robot's heading drifts off its partner after a while."""
    net = Net("R1IsTurnedToPartner", columns=4)
    pair(net, "R1IsTurnedToPartner")
    flip(net, "T1", R["turn_drift"], "R1IsTurnedToPartner", False)
    return net


def positions(robot, extra=()):
    """B.1.11, B.1.15: where a robot is; changed only by its actions."""
    net = Net(robot + "Position", columns=6)
    pair(net, *[robot + c for c in CELLS] + list(extra))
    return net


def at_receive_position():
    """B.1.14: robot 2 is not at the receiving square of the pass being done."""
    net = Net("R2IsAtReceivePosition", columns=4)
    pair(net, "R2IsAtReceivePosition", "DoingShortPass", "DoingLongPass",
         *["R2" + c for c in CELLS])
    for k, (kind, square) in enumerate((("DoingShortPass", "X1Y1"), ("DoingLongPass", "X1Y3")), 1):
        flip(net, "T%d" % k, 0, "R2IsAtReceivePosition", False, immediate=True,
             reads=[pred(kind), pred("R2" + square, False)])
    return net


def stop_dynamic_pass():
    """B.1.16: the time allotted to the pass runs out (20 s on average)."""
    net = Net("StopDynamicPass", columns=4)
    pair(net, "StopDynamicPass", "GameIsStarted")
    flip(net, "T1", R["stop_pass"], "StopDynamicPass", True, reads=[pred("GameIsStarted")])
    return net


# ---------------------------------------------------------------- actions (B.2)

def catch_ball(robot):
    """B.2.1, B.2.5: close to the ball, catch it: fast when it lies still."""
    net = Net(robot + "CatchBall", columns=4)
    net.place("action." + robot + "CatchBall")
    pair(net, robot + "CloseToBall", robot + "HasBall", "BallMoving")
    run = ["action." + robot + "CatchBall", pred(robot + "CloseToBall")]
    r = robot.lower()
    flip(net, "s1", R[r + "_catch_still"], robot + "HasBall", True,
         reads=run + [pred("BallMoving", False)])
    flip(net, "s2", R[r + "_catch_rolling"], robot + "HasBall", True,
         reads=run + [pred("BallMoving")])
    return net


def kick():
    """B.2.2: the ball goes to one of the three squares in front (towards Y3), and rolls."""
    net = Net("R1Kick", columns=6)
    net.place("action.R1Kick")
    pair(net, "R1HasBall", "R1CloseToBall", "BallMoving", *["Ball" + c for c in CELLS])
    k = 0
    for a in CELLS:
        x, y = int(a[1]), int(a[3])
        far = min(y + 2, 3)
        miss = (1.0 - R["kick_reach"]) / 2
        targets = [("s", "X%dY%d" % (x, far), R["kick_reach"]),
                   ("f", "X%dY%d" % (3 - x, far), miss), ("f", "X%dY%d" % (x, min(y + 1, 3)), miss)]
        for kind, b, share in targets:
            k += 1
            ins = [pred("R1HasBall"), pred("R1CloseToBall")]
            outs = [pred("R1HasBall", False), pred("R1CloseToBall", False)]
            if b != a:
                ins += [pred("Ball" + a), pred("Ball" + b, False)]
                outs += [pred("Ball" + a, False), pred("Ball" + b)]
            net.timed("%s%d" % (kind, k), round(R["kick"] * share, 12), inputs=ins, outputs=outs,
                      reads=["action.R1Kick"] + ([] if b != a else [pred("Ball" + a)]))
    # A kicked ball that lay still now rolls.
    net.immediate("T1", inputs=[pred("BallMoving", False)], outputs=[pred("BallMoving")],
                  reads=["action.R1Kick", pred("R1HasBall", False), pred("R1CloseToBall", False)])
    return net


def move_away():
    """B.2.3: robot 1 leaves its square for XY, leaving the ball where it is."""
    net = Net("R1MoveAwayFromBall", columns=6)
    net.place("action.R1MoveAwayFromBall")
    pair(net, "R1AtXY", "R1HasBall", "R1CloseToBall", *["R1" + c for c in CELLS])
    for k, c in enumerate(CELLS, 1):
        net.timed("s%d" % k, R["move_away"], inputs=[pred("R1" + c), pred("R1AtXY", False), pred("R1HasBall"),
                                          pred("R1CloseToBall")],
                  outputs=[pred("R1" + c, False), pred("R1AtXY"), pred("R1HasBall", False),
                           pred("R1CloseToBall", False)],
                  reads=["action.R1MoveAwayFromBall"])
    return net


def turn_to_partner():
    """B.2.4: turning with the ball at the drum takes about 1 s."""
    net = Net("R1TurnToPartner", columns=4)
    net.place("action.R1TurnToPartner")
    pair(net, "R1IsTurnedToPartner")
    flip(net, "s1", R["turn"], "R1IsTurnedToPartner", True, reads=["action.R1TurnToPartner"])
    return net


def move_to_receive():
    """B.2.6: robot 2 walks square by square to the receiving square of the pass."""
    net = Net("R2Move2ReceivePosition", columns=6)
    net.place("action.R2Move2ReceivePosition")
    pair(net, "R2IsAtReceivePosition", "DoingShortPass", "DoingLongPass",
         *["R2" + c for c in CELLS])
    k = 0
    for kind, goal in (("DoingShortPass", "X1Y1"), ("DoingLongPass", "X1Y3")):
        for a in CELLS:
            for b in neighbours(a):
                if distance(b, goal) < distance(a, goal):
                    k += 1
                    move(net, "s%d" % k, R["receive_step"], "R2", a, b,
                         ["action.R2Move2ReceivePosition", pred(kind)])
        k += 1
        flip(net, "T%d" % k, 0, "R2IsAtReceivePosition", True, immediate=True,
             reads=["action.R2Move2ReceivePosition", pred(kind), pred("R2" + goal)])
    return net


def send(name, predicate):
    """B.2.7-B.2.9: a message action sets its predicate after the send delay."""
    net = Net(name, columns=4)
    net.place("action." + name)
    pair(net, predicate)
    flip(net, "s1", R["message"], predicate, True, reads=["action." + name])
    return net


def move_to_ball(robot, squares):
    """B.2.10 RXMove2Ball, one copy per robot: towards the ball's square, then
    close to the ball, sooner when it lies still."""
    net = Net(robot + "Move2Ball", columns=6)
    net.place("action." + robot + "Move2Ball")
    pair(net, robot + "CloseToBall", "BallMoving", *["Ball" + c for c in CELLS],
         *[robot + c for c in squares])
    run = "action." + robot + "Move2Ball"
    k = 0
    for ball in CELLS:
        for a in CELLS:
            if a == ball:
                continue
            for b in neighbours(a):
                if distance(b, ball) < distance(a, ball):
                    k += 1
                    move(net, "s%d" % k, R[robot.lower() + "_step"], robot, a, b,
                         [run, pred("Ball" + ball)])
                    break  # one path per pair of squares
    for ball in CELLS:
        for still, rate in ((True, R[robot.lower() + "_close_still"]),
                            (False, R[robot.lower() + "_close_rolling"])):
            k += 1
            flip(net, "s%d" % k, rate, robot + "CloseToBall", True,
                 reads=[run, pred("Ball" + ball), pred(robot + ball), pred("BallMoving", not still)])
    return net


def scenario(name, true):
    """The initial predicates of 4.2.2 (the other predicates start false)."""
    net = Net(name, columns=6)
    for p in true:
        net.place("predicate." + p, 1)
    return net


SHORT = ["BallX2Y1", "R1X2Y2", "R2X1Y3", "DoingShortPass", "DynamicPassConditionsMet",
         "GameIsStarted", "HasBall", "R1HasBall", "R1CloseToBall", "SeeBall"]
LONG = ["BallX1Y1", "R1X1Y1", "R2X1Y3", "DoingLongPass", "DynamicPassConditionsMet",
        "GameIsStarted", "HasBall", "R1HasBall", "R1CloseToBall", "SeeBall"]

def build():
    """Every net of Case 2, with the rates in R."""
    return [coordinator(), receiver(), taker(), ball_movement(), ball_position(),
            conditions_met(), resetting("DynamicPassEnded"), has_ball(),
            resetting("PartnerReady2Receive"), resetting("PassDone"), close_to_ball("R1"),
            robot_has_ball("R1"), turned_to_partner(), positions("R1", ["R1AtXY"]),
            close_to_ball("R2"), robot_has_ball("R2"), at_receive_position(),
            positions("R2"), stop_dynamic_pass(), catch_ball("R1"), kick(), move_away(),
            turn_to_partner(), catch_ball("R2"), move_to_receive(),
            send("SendDynamicPassEnded", "DynamicPassEnded"), send("SendPassDone", "PassDone"),
            send("SendReady2Receive", "PartnerReady2Receive"), move_to_ball("R1", CELLS),
            move_to_ball("R2", CELLS)]


# ---------------------------------------------------------------- calibration

def _action(m, key, what="success"):
    """(rate, mean duration, n) of an action of scripts/calibrate-gspn.py's JSON: the
    exponential rate of its successes (or failures) per second spent in it."""
    a = m["actions"][key]
    r = a[what + "_rate"]
    d = a["duration_s"]
    if not r or d["n"] == 0:
        return None
    return r["rate"], d.get("mean"), d["n"]


def _mean(m, key, squares=1):
    """`squares`/(mean duration) of an action: the model's path of `squares` steps
    takes the measured time."""
    d = m["actions"][key]["duration_s"]
    if d["n"] == 0 or not d["mean"]:
        return None
    return squares / d["mean"], d["mean"], d["n"]


def _passes(m, field):
    both = [m["passes"][k] for k in ("short", "long")]
    n = sum(p[field]["n"] for p in both)
    if n == 0:
        return None
    mean = sum(p[field]["mean"] * p[field]["n"] for p in both if p[field]["n"]) / n
    return 1.0 / mean, mean, n


def _reach(m):
    """The long pass's kick reaching its receiver; the set pieces' kicks when no
    long pass was measured (then marked as such in the table)."""
    for kind in ("long", "static"):
        r = m["passes"][kind]["reaches_receiver"]
        if r and r["n"]:
            return r["p"], None, r["n"], kind
    return None


def _roll(m):
    r = m["ball_roll"]["stop_rate"]
    d = m["ball_roll"]["duration_s"]
    return (r["rate"], d.get("mean"), d["n"]) if r and d["n"] else None


# (rate name, quantity as measured, how the rate follows from it)
CALIBRATION = [
    ("establish", "commitment establishment (REQUEST to COMMITTED)", lambda m: _passes(
        m, "establishment_s"), "1 / mean"),
    ("breaking", "commitment breaking (macro.CommitmentBreakingBC)",
     lambda m: _mean(m, "commitment.breaking"), "1 / mean"),
    ("stop_pass", "pass stopped (RoleAttacker T14 or partner STOPPED)",
     lambda m: _action(m, "pass.taker", "failure"), "stops / time in the pass"),
    ("turn", "TurnAroundBallToPartner to IsTurnedToPartner",
     lambda m: _action(m, "taker.TurnAroundBallToPartner"), "successes / time turning"),
    ("r1_lose", "ball lost while turning (TurnAroundBallToPartner to Move2Ball)",
     lambda m: _action(m, "taker.TurnAroundBallToPartner", "failure"), "losses / time turning"),
    ("move_away", "taker MoveAwayFromBall", lambda m: _mean(m, "taker.MoveAwayFromBall"),
     "1 / mean"),
    ("kick", "taker Kick (ball away)", lambda m: _mean(m, "taker.Kick"), "1 / mean"),
    ("kick_reach", "kick: next holder is the receiver", _reach, "fraction"),
    ("message", "Send* (SendReady2Receive, SendPassDone, SendDynamicPassEnded)",
     lambda m: _mean(m, "receiver.SendReady2Receive"), "1 / mean"),
    ("receive_step", "Move2DynamicPassReceivePosition (short pass: 2 squares in the model)",
     lambda m: _mean(m, "receiver.Move2DynamicPassReceivePosition", 2), "2 / mean"),
    ("r2_step", "receiver Move2Ball (1 square + close in the model)",
     lambda m: _mean(m, "receiver.Move2Ball", 2), "2 / mean (half each)"),
    ("r2_close_still", "receiver Move2Ball (as above)",
     lambda m: _mean(m, "receiver.Move2Ball", 2), "2 / mean"),
    ("r2_close_rolling", "receiver Move2Ball (as above)",
     lambda m: _mean(m, "receiver.Move2Ball", 2), "2 / mean"),
    ("r2_catch_still", "receiver CatchBall to HasBall",
     lambda m: _action(m, "receiver.CatchBall"), "catches / time catching"),
    ("r2_catch_rolling", "receiver CatchBall to HasBall (not split by ball speed)",
     lambda m: _action(m, "receiver.CatchBall"), "catches / time catching"),
    ("r1_catch_still", "attacker CatchBall to HasBall (BehaviorBaseAttack)",
     lambda m: _action(m, "attack.CatchBall"), "catches / time catching"),
    ("r1_catch_rolling", "attacker CatchBall to HasBall (not split by ball speed)",
     lambda m: _action(m, "attack.CatchBall"), "catches / time catching"),
    ("roll_stop", "free ball rolling (> 0.5 m/s) until < 0.1 m/s", _roll,
     "stops / rolling time"),
    ("r2_lose", "receiver holds the caught ball",
     lambda m: (lambda h: (h["loss_rate"]["rate"], h["duration_s"].get("mean"),
                           h["duration_s"]["n"]) if h["loss_rate"] and h["duration_s"]["n"]
                else None)(m["receiver_hold_after_catch"]), "releases / time held"),
]


def calibrate(measured):
    """The rates measured (rate name -> value) and the table rows that say how."""
    rates, rows = {}, []
    for name, quantity, get, how in CALIBRATION:
        got = get(measured)
        if got is None:
            rows.append((name, quantity, GUESSED[name], None, 0, None, how))
            continue
        value, mean, n = got[0], got[1], got[2]
        if len(got) > 3 and got[3] != "long":
            quantity += " (proxy: %s passes)" % got[3]
        rates[name] = value
        rows.append((name, quantity, GUESSED[name], mean, n, value, how))
    return rates, rows


def overrides(rates):
    """pnet --set arguments that turn the nets built with GUESSED into those built
    with `rates` (every timed transition whose rate differs)."""
    R.clear()
    R.update(GUESSED)
    base = {(n.id, t["id"]): t["rate"] for n in build() for t in n.transitions if t["timed"]}
    R.update(rates)
    out = []
    for net in build():
        for t in net.transitions:
            if t["timed"] and t["rate"] != base[(net.id, t["id"])]:
                out.append("%s:%s.rate=%.6g" % (net.id, t["id"], t["rate"]))
    R.clear()
    R.update(GUESSED)
    return out


def _g(v):
    return "-" if v is None else "%.3g" % v


def main():
    ap = argparse.ArgumentParser(description="Writes the Case 2 nets (case2/*.pnml); with "
                                 "--calibrated, prints pnet --set overrides instead.")
    ap.add_argument("--calibrated", metavar="FILE.json",
                    help="scripts/calibrate-gspn.py --json output: print one pnet --set "
                    "override a line (the calibrated variant of the nets)")
    ap.add_argument("--table", action="store_true",
                    help="with --calibrated: print the markdown table of guessed and measured "
                    "rates instead")
    args = ap.parse_args()
    if args.calibrated:
        try:
            with open(args.calibrated, encoding="utf-8") as f:
                measured = json.load(f)
            rates, rows = calibrate(measured)
        except (OSError, ValueError, KeyError, TypeError) as e:
            sys.exit("case2.py: %s: not calibrate-gspn.py --json output (%s: %s)" %
                     (args.calibrated, type(e).__name__, e))
        if args.table:
            print("| rate | quantity measured | guessed [1/s] | measured mean [s] | n | "
                  "calibrated | how |")
            print("| --- | --- | --- | --- | --- | --- | --- |")
            for name, quantity, guess, mean, n, value, how in rows:
                print("| %s | %s | %s | %s | %d | %s | %s |" % (name, quantity, _g(guess),
                                                             _g(mean), n, _g(value), how))
        else:
            for line in overrides(rates):
                print(line)
        return
    here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "case2")
    os.makedirs(os.path.join(here, "scenarios"), exist_ok=True)
    for net in build():
        net.write(os.path.join(here, net.id + ".pnml"))
    scenario("short_pass", SHORT).write(os.path.join(here, "scenarios", "short_pass.pnml"))
    scenario("long_pass", LONG).write(os.path.join(here, "scenarios", "long_pass.pnml"))


if __name__ == "__main__":
    main()
