#!/usr/bin/env python3
"""The thesis' chapter-4 tests (4.2.1) on the full stack, one run at a time.

  thesis_tests.py plan TEST SEED DIR   writes DIR/plan.json (what the run is),
                                       DIR/poses.jsonl (simworld --start-poses),
                                       DIR/referee.txt (petrel-referee --script)
                                       and prints simworld's placing options
  thesis_tests.py judge DIR            reads DIR/plan.json and DIR/record.jsonl
                                       (petrel-record --dump of the run) and
                                       prints one JSON line: passed, reason, times

deploy/launch/thesis-test.sh drives it (docs/thesis-tests.md). TEST is test01
(every foul the nets handle, for us and for them: STOP, the foul, START),
test02 (a dropped ball nobody sees: STOP, DROPPED_BALL, START; the short
dynamic pass) or test03 (a ball nobody sees, only START; the long pass).
Everything a run does follows from its seed: the foul (test01 cycles through
the twelve), the ball, where the robots stand, the world's noise.

Frames: the world frame is cyan's field frame (cyan attacks +x), as simworld's.
"""

import json
import math
import os
import random
import sys

# The field of MSL 2010 (wisdom/field_geometry.h, FieldGeometry and RuleDistances).
HALF_LENGTH = 9.0
HALF_WIDTH = 6.0
PENALTY_MARK = 3.0  # from the goal line
GOAL_AREA_DEPTH = 0.75
GOAL_AREA_WIDTH = 3.5
PENALTY_AREA_DEPTH = 2.25
PENALTY_AREA_WIDTH = 6.5
SET_PIECE_DISTANCE = 3.0  # defenders from the ball: free, goal and corner kicks, throw-ins
KICKOFF_DISTANCE = 2.0  # defenders outside the centre circle
SET_PIECE_TIME = 7.0  # the box's set-piece timer after START
# What a robot sees: the synthetic camera's range (sim/synthetic_camera.h) and
# a margin, so "cannot see the ball" holds for noise and the first steps.
CAMERA_RANGE = 5.0
UNSEEN = CAMERA_RANGE + 0.7
BALL_MOVED = 0.3  # the ball is in play once it moved this far (wisdom's ball_moved_distance)
TEAM = "cyan"
OPPONENT = "magenta"
ROBOTS = 5  # cyan: robot 0 the keeper, 1-4 field players
KEEPER = 0

# Test01's fouls, in the order seeds take them: seed % 12.
FOULS = [(kind, side) for kind in ("KICKOFF", "FREEKICK", "GOALKICK", "THROWIN", "CORNER",
                                   "PENALTY") for side in ("ours", "theirs")]
# Set pieces the team takes with a static pass (taker and receiver); a kick-off
# and a penalty are taken alone (BehaviorFoulTakerAlone, BehaviorPenaltyTaker).
WITH_RECEIVER = {"FREEKICK", "GOALKICK", "THROWIN", "CORNER"}
# Set pieces whose ball the team searches when nobody sees it (FindFoulPosition,
# wisdom's ShouldIFindFoulPosition; free kicks and throw-ins beyond 3.2.2).
SEARCHED = {("KICKOFF", "ours"), ("CORNER", "ours"), ("CORNER", "theirs"), ("GOALKICK", "ours"),
            ("FREEKICK", "ours"), ("FREEKICK", "theirs"), ("THROWIN", "ours"),
            ("THROWIN", "theirs")}

# Referee script times [sim s from the match's start] and how long each phase lasts.
SETUP_S = 15.0  # from the foul (or dropped ball) to START: positions, a search
AFTER_START_S = {"test01": SET_PIECE_TIME + 5.0, "test02": 45.0, "test03": 45.0}


def fail(message):
    print(f"thesis_tests: {message}", file=sys.stderr)
    sys.exit(2)


def ball_spot(kind, side, rng):
    """Where the rules put the ball for a foul (world frame). Throw-in and
    corner spots are 0.5 m inside the lines (as petrel-referee's RestartSpots)."""
    ours = side == "ours"
    s = rng.choice((-1.0, 1.0))
    if kind == "KICKOFF":
        return (0.0, 0.0)
    if kind == "FREEKICK":
        return (rng.uniform(-6.0, 6.0), rng.uniform(-4.5, 4.5))
    if kind == "THROWIN":
        return (rng.uniform(-7.5, 7.5), s * (HALF_WIDTH - 0.5))
    end = 1.0 if ours else -1.0  # a corner at their end, a goal kick at ours, if ours
    if kind == "CORNER":
        return (end * (HALF_LENGTH - 0.5), s * (HALF_WIDTH - 0.5))
    if kind == "GOALKICK":
        return (-end * (HALF_LENGTH - GOAL_AREA_DEPTH), s * 0.5 * GOAL_AREA_WIDTH)
    if kind == "PENALTY":
        return (end * (HALF_LENGTH - PENALTY_MARK), 0.0)
    raise ValueError(kind)


def place_robots(rng, ball, count, min_ball, others=()):
    """count poses on the field, at least min_ball from the ball, 1.2 m from
    each other and from others, none inside a goal area."""
    poses = []
    for _ in range(20000):
        if len(poses) == count:
            return poses
        x = rng.uniform(-HALF_LENGTH + 0.5, HALF_LENGTH - 0.5)
        y = rng.uniform(-HALF_WIDTH + 0.5, HALF_WIDTH - 0.5)
        if abs(x) > HALF_LENGTH - GOAL_AREA_DEPTH - 0.3 and abs(y) < 0.5 * GOAL_AREA_WIDTH + 0.3:
            continue
        if math.dist((x, y), ball) < min_ball:
            continue
        if any(math.dist((x, y), p[:2]) < 1.2 for p in list(poses) + list(others)):
            continue
        poses.append((x, y, rng.uniform(-math.pi, math.pi)))
    raise RuntimeError(f"cannot place {count} robots {min_ball} m from the ball at {ball}")


def to_team_frame(pose, team):
    x, y, th = pose
    if team == TEAM:
        return [x, y, th]
    return [-x, -y, math.atan2(math.sin(th + math.pi), math.cos(th + math.pi))]


def plan(test, seed, out):
    rng = random.Random(f"{test}/{seed}")
    p = {"test": test, "seed": seed, "team": TEAM, "robots": ROBOTS, "keeper": KEEPER,
         "long_passes": test == "test03", "opponents": [],
         # How Test02's attacker chooses its pass: the thesis' test asks for the
         # short one; PETREL_PASS_CHOICE=model|long measures the choice (issue 16).
         "pass_choice": os.environ.get("PETREL_PASS_CHOICE", "short") if test == "test02"
         else "model"}
    t_foul = 1.0
    if test == "test01":
        kind, side = FOULS[seed % len(FOULS)]
        ball = ball_spot(kind, side, rng)
        robots = place_robots(rng, ball, ROBOTS, 1.0)
        target = TEAM if side == "ours" else OPPONENT
        t_start = t_foul + SETUP_S
        lines = [(0.0, "FIRST_HALF"), (0.5, "STOP"),
                 (t_foul, f"{kind} {target} ball={ball[0]:.2f},{ball[1]:.2f}"), (t_start, "START")]
        p.update(foul=kind, side=side)
    elif test == "test02":
        ball = (rng.uniform(-6.0, 6.0), rng.uniform(-4.5, 4.5))
        robots = place_robots(rng, ball, ROBOTS, UNSEEN)
        t_start = t_foul + SETUP_S
        lines = [(0.0, "FIRST_HALF"), (0.5, "STOP"),
                 (t_foul, f"DROP_BALL ball={ball[0]:.2f},{ball[1]:.2f}"), (t_start, "START")]
    elif test == "test03":
        # The long pass wants the attacker's way to the goal blocked (table 17:
        # the attacker accepts when an obstacle stands within 4 m of it on its
        # way): three opponents stand still between the ball and their goal.
        ball = (rng.uniform(-5.0, 3.0), rng.uniform(-4.0, 4.0))
        wall_x = min(ball[0] + rng.uniform(2.0, 3.5), HALF_LENGTH - 1.5)
        gy = ball[1] * (HALF_LENGTH - wall_x) / (HALF_LENGTH - ball[0])  # on the line to the goal
        wall = [(wall_x, gy + dy, math.pi) for dy in (-1.0, 0.0, 1.0)]
        robots = place_robots(rng, ball, ROBOTS, UNSEEN, others=wall)
        p["opponents"] = [list(w) for w in wall]
        t_start = 1.0
        lines = [(0.0, "FIRST_HALF"), (t_start, "START")]
    else:
        fail(f"TEST '{test}' is not one of test01, test02, test03")
    t_end = t_start + AFTER_START_S[test]
    lines += [(t_end, "STOP"), (t_end + 1.0, "END_GAME")]
    p.update(ball=list(ball), start_poses=[list(r) for r in robots], t_foul_s=t_foul,
             t_start_s=t_start, t_end_s=t_end)
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "plan.json"), "w") as f:
        json.dump(p, f, indent=1)
    with open(os.path.join(out, "poses.jsonl"), "w") as f:
        for n, r in enumerate(robots):
            f.write(json.dumps({"team": TEAM, "robot": n, "pose": to_team_frame(r, TEAM)}) + "\n")
        for n, r in enumerate(p["opponents"]):
            f.write(json.dumps({"team": OPPONENT, "robot": n, "pose": to_team_frame(r, OPPONENT)})
                    + "\n")
    with open(os.path.join(out, "referee.txt"), "w") as f:
        f.write(f"# {test}, seed {seed} (deploy/launch/thesis_tests.py)\n")
        for t, command in lines:
            f.write(f"{t:.1f} {command}\n")
    # simworld: cyan's five, then the standing opponents (--robots counts both).
    world = ["--robots", str(ROBOTS + len(p["opponents"])), "--ball", f"{ball[0]:.3f},{ball[1]:.3f}"]
    print(" ".join(world))


def main(argv):
    if len(argv) >= 4 and argv[0] == "plan":
        try:
            seed = int(argv[2])
        except ValueError:
            fail(f"SEED '{argv[2]}' is not a whole number")
        plan(argv[1], seed, argv[3])
    elif len(argv) == 2 and argv[0] == "judge":
        import thesis_judge  # noqa: E402 (beside this file)
        print(json.dumps(thesis_judge.judge(argv[1])))
    else:
        fail("usage: thesis_tests.py plan TEST SEED DIR | judge DIR")


if __name__ == "__main__":
    main(sys.argv[1:])
