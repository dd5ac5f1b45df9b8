#!/usr/bin/env python3
"""Writes the baseline opponent's Petri nets (docs/baseline.md) as PIPE2 PNML
files beside this script: a team that is not ours, to measure ours against.
Every field player runs to the ball, dribbles it into shooting range and shoots
at the goal; the keeper stays on its goal line and clears what comes close.
Both obey the referee like the team: they halt on STOP, keep the rule distance
at the other team's set pieces and at a dropped ball (the team's
BehaviorFoulDefend and BehaviorDroppedBall), and take their own set pieces by
going to the ball after START.

    python3 cortex/nets/baseline/generate.py           # rewrite the files
    python3 cortex/nets/baseline/generate.py --check   # exit 1 if a file differs

The nets are built with the team's builder (cortex/nets/team/petri.py) and
use only atlas's primitive actions and wisdom's predicates; the manifests
(robot.yaml, keeper.yaml) resolve the behaviours they share with the team
(BehaviorHalt, BehaviorFoulDefend, BehaviorDroppedBall,
BehaviorMove2StartPosition) in cortex/nets/team; a baseline robot that does not
run stops as the team's do (the tactics' Stop and SendStopped actions). The test
`baseline_nets_generated` runs --check.
"""

import argparse
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "team"))

from nets_coordinator import _stop_while_not_running  # noqa: E402
from nets_executor import _dispatch  # noqa: E402
from petri import Net, action, behavior, role, write_or_check  # noqa: E402

A, B, R = action, behavior, role
ROOT = os.path.normpath(os.path.join(HERE, "..", "..", ".."))
GENERATOR = "cortex/nets/baseline/generate.py"
BASELINE = "(baseline opponent)"


def tactic(name, role_net, purpose):
    """One role while the robot runs, the team's stop actions otherwise (as TacticKeeper)."""
    net = Net(name, "team_organizer", "tactic", BASELINE, purpose)
    net.place(R(role_net), 1)
    _stop_while_not_running(net, [role_net], role_net)
    return net


def role_striker():
    """The field player's game situations. The game runs for it once START
    came and the set piece is not the opponent's: its own kick-off or free kick
    is taken by running to the ball like any other ball. The opponent's set
    piece keeps it at the rule distance until wisdom says the set piece ended
    (OppFoulTaken or the timer): FoulSituation stays true until then."""
    net = Net("RoleBaselineStriker", "behavior_coordinator", "role", BASELINE,
              "The baseline field player: BehaviorBaselineStrike while the game runs (its own "
              "set pieces after START included), BehaviorFoulDefend while a set piece is set "
              "up and through the opponent's until it is taken, BehaviorDroppedBall at a "
              "dropped ball, BehaviorHalt when stopped.")
    halt = net.place(B("BehaviorHalt"), 1)
    strike, defend, dropped = (B("BehaviorBaselineStrike"), B("BehaviorFoulDefend"),
                               B("BehaviorDroppedBall"))
    net.t([halt], [strike], ["GameIsStarted", "!OppFoul"])
    net.t([halt], [defend], ["FoulSituation", "!GameIsStarted"])
    net.t([halt], [defend], ["FoulSituation", "GameIsStarted", "OppFoul"])
    net.t([halt], [dropped], ["DroppedBall", "!GameIsStarted", "!FoulSituation"])
    net.t([strike], [halt], ["!GameIsStarted"], priority=2)
    net.t([strike], [halt], ["GameIsStarted", "OppFoul"], priority=1)
    net.t([defend], [halt], ["!FoulSituation"], priority=2)
    net.t([defend], [halt], ["FoulSituation", "GameIsStarted", "!OppFoul"], priority=1)
    net.t([dropped], [halt], ["!DroppedBall"])
    return net


def role_keeper():
    net = Net("RoleBaselineKeeper", "behavior_coordinator", "role", BASELINE,
              "The baseline keeper: BehaviorBaselineKeeper while the game runs, the start "
              "position on the goal line while a set piece or dropped ball is announced, "
              "BehaviorHalt when stopped.")
    halt, keep, start = (B("BehaviorHalt"), B("BehaviorBaselineKeeper"),
                         B("BehaviorMove2StartPosition"))
    net.place(halt, 1)
    net.t([halt], [keep], ["GameIsStarted"])
    net.t([keep], [halt], ["!GameIsStarted"])
    net.t([halt], [start], ["!GameIsStarted", "!GameIsStopped"])
    net.t([start], [halt], ["GameIsStarted"], priority=2)
    net.t([start], [halt], ["GameIsStopped"], priority=1)
    return net


def strike():
    net = Net("BehaviorBaselineStrike", "behavior_executor", "behaviour", BASELINE,
              "Every baseline field player: search the ball while nobody in the team knows it, "
              "else run onto it (CatchBall drives to it), dribble it towards the opponent goal "
              "until within shooting range, turn to the goal and shoot.")
    _dispatch(net, net.place("Select", 1), [
        (A("SearchBallAllOver"), ["!BallPositionKnown", "!HasBall"]),
        (A("CatchBall"), ["BallPositionKnown", "!HasBall"]),
        (A("Dribble2Goal"), ["HasBall", "!IsNearOppGoal"]),
        (A("TurnAroundBallToOppGoal"), ["HasBall", "IsNearOppGoal", "!IsTurnedToOppGoal"]),
        (A("Kick"), ["HasBall", "IsNearOppGoal", "IsTurnedToOppGoal"]),
    ])
    return net


def keeper():
    net = Net("BehaviorBaselineKeeper", "behavior_executor", "behaviour", BASELINE,
              "The baseline keeper: stands on its goal line (its start position) and only "
              "leaves it for a ball within reach, which it catches and kicks away.")
    _dispatch(net, net.place("Select", 1), [
        (A("Kick"), ["HasBall"]),
        (A("CatchBall"), ["!HasBall", "CloseToBall"]),
        (A("Move2StartPosition"), ["!HasBall", "!CloseToBall"]),
    ])
    return net


def all_nets():
    return [
        tactic("TacticBaseline", "RoleBaselineStriker",
               "The baseline field players' tactic: RoleBaselineStriker for all of them while "
               "the robot runs (no roles, no passes), the stop actions otherwise."),
        tactic("TacticBaselineKeeper", "RoleBaselineKeeper",
               "The baseline keeper's tactic: RoleBaselineKeeper while the robot runs, "
               "the stop actions otherwise."),
        role_striker(), role_keeper(), strike(), keeper(),
    ]


def outputs():
    """Every generated file: name in this directory -> text."""
    return {net.name + ".pnml": net.pnml(GENERATOR) for net in all_nets()}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--check", action="store_true",
                        help="compare with the files on disk instead of writing them")
    parser.add_argument("--root", default=ROOT, help="repository root (default: %(default)s)")
    args = parser.parse_args()
    files = {os.path.join("cortex", "nets", "baseline", name): text
             for name, text in outputs().items()}
    return write_or_check(files, args.root, os.path.join("cortex", "nets", "baseline"),
                          GENERATOR, args.check)

if __name__ == "__main__":
    sys.exit(main())
