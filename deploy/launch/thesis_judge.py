"""Judges one run of the thesis' tests from its recording (thesis_tests.py).

Everything is measured on the simulator's clock: ground truth carries its sim
time, the robots stamp WorldInfo, NetState and commitment messages with their
clock (the world's), and the referee's commands, stamped by the bridge's wall
clock, are put on the sim clock through the ground truth received around them.

judge(DIR) reads DIR/plan.json and DIR/record.jsonl (petrel-record --dump) and
returns {test, seed, what, passed, reason, checks, times, real_time_factor};
times are sim seconds from START. docs/thesis-tests.md lists the checks.
"""

import bisect
import json
import math
import os

from thesis_tests import (BALL_MOVED, KICKOFF_DISTANCE, KEEPER, SEARCHED, SET_PIECE_DISTANCE,
                          SET_PIECE_TIME, TEAM, WITH_RECEIVER)

NS = 1e-9
# A robot keeps the rule distance with this tolerance (its body centre, the
# truth; the nets aim 0.25 m beyond the distance, atlas kRuleMargin).
DISTANCE_TOLERANCE = 0.05
# The kick of a pass: the free ball rolling at least this fast [m/s].
KICK_SPEED = 1.0


class Run:
    """The recording of a run, by topic, on the sim clock."""

    def __init__(self, path):
        self.truth = []  # (sim_t, ball (x, y), ball velocity, held_by_robot (cyan) or -1, {robot: (x, y)})
        self.truth_rec = []  # (recording t, sim t): to put the referee on the sim clock
        self.referee = []  # (recording t, command, target)
        self.info = {}  # robot -> [(sim_t, sample)]
        self.nets = {}  # robot -> [(sim_t, [net paths])]
        self.commitments = []  # (sim_t, sample)
        with open(path) as f:
            for line in f:
                d = json.loads(line)
                topic, s = d["topic"], d["sample"]
                if topic.endswith("/GroundTruth"):
                    t = s["sim_time_ns"] * NS
                    b = s["ball"]
                    held = b["held_by_robot"] if b["held_by_team"] == TEAM else -1
                    robots = {r["robot"]: tuple(r["pose"][:2]) for r in s["robots"] if r["team"] == TEAM}
                    self.truth.append((t, tuple(b["position"][:2]), tuple(b["velocity"][:2]), held, robots))
                    self.truth_rec.append((d["t"], t))
                elif topic.endswith("/RefereeCommand"):
                    self.referee.append((d["t"], s["command"], s["target_team"]))
                elif topic.endswith("/WorldInfo") and s["team"] == TEAM:
                    self.info.setdefault(s["robot"], []).append((s["stamp_ns"] * NS, s))
                elif topic.endswith("/NetState") and s["team"] == TEAM:
                    self.nets.setdefault(s["robot"], []).append(
                        (s["stamp_ns"] * NS, [n["path"] for n in s["nets"]]))
                elif topic.endswith("/Commitment") and s["team"] == TEAM:
                    self.commitments.append((s["stamp_ns"] * NS, s))
        self.truth.sort(key=lambda x: x[0])
        self.truth_rec.sort()
        self.truth_times = [x[0] for x in self.truth]

    def sim_time(self, rec_t):
        """The sim time of recording time rec_t (interpolated on ground truth)."""
        r = self.truth_rec
        if not r:
            return None
        i = bisect.bisect_left(r, (rec_t, -math.inf))
        if i <= 0:
            return r[0][1] - (r[0][0] - rec_t)
        if i >= len(r):
            return r[-1][1] + (rec_t - r[-1][0])
        (a, sa), (b, sb) = r[i - 1], r[i]
        return sa + (sb - sa) * (rec_t - a) / (b - a) if b > a else sa

    def command_time(self, command, after=-math.inf):
        for rec_t, c, _ in self.referee:
            t = self.sim_time(rec_t)
            if c == command and t is not None and t >= after:
                return t
        return None

    def truth_at(self, t):
        i = bisect.bisect_left(self.truth_times, t)
        return self.truth[min(i, len(self.truth) - 1)] if self.truth else None

    def first_seen(self, after, before=math.inf, robots=None):
        """The first time after `after` a robot (of `robots`) sees the ball itself."""
        best = None
        for robot, samples in self.info.items():
            if robots is not None and robot not in robots:
                continue
            for t, s in samples:
                if after <= t < before and s["ball"]["visible"]:
                    best = t if best is None else min(best, t)
                    break
        return best

    def ran(self, robot, name, after, before):
        """Whether the robot's nets ran net `name` in [after, before): a running
        net's path element is NET or NET#PLACE (the place that runs it)."""
        for t, paths in self.nets.get(robot, []):
            if after <= t < before and any(e.split("#")[0] == name
                                           for p in paths for e in p.split("/")):
                return True
        return False

    def committed(self, behavior, after):
        """The first pair committed to `behavior` after `after`: (t, requester,
        partner), when both sent COMMITTED to each other."""
        sent = {}
        for t, m in sorted(self.commitments, key=lambda x: x[0]):
            if t < after or m["behavior"] != behavior or m["kind"] != "COMMITTED":
                continue
            sent[(m["sender"], m["addressee"], m["attempt"])] = t
            back = sent.get((m["addressee"], m["sender"], m["attempt"]))
            if back is not None:
                r = m["requester"]
                partner = m["addressee"] if m["sender"] == r else m["sender"]
                return max(t, back), r, partner, self.request_time(r, m["attempt"], behavior)
        return None

    def pass_outlook(self, robot, before):
        """The pass choice `robot` published last before `before` (WorldInfo's
        pass_outlook: the pass, the policy and the GSPN's odds), if any."""
        last = None
        for t, s in self.info.get(robot, []):
            if t > before + 1.0:
                break
            o = s.get("pass_outlook")
            if o and o.get("valid"):
                last = {k: o[k] for k in ("choice", "policy", "p_short", "p_long", "taker_cell",
                                          "receiver_cell", "receiver")}
        return last

    def request_time(self, requester, attempt, behavior):
        """When the requester asked for the attempt (its REQUEST), if recorded."""
        for t, m in self.commitments:
            if (m["kind"] == "REQUEST" and m["sender"] == requester and m["attempt"] == attempt
                    and m["behavior"] == behavior):
                return t
        return None

    def ball_moved(self, after, limit=BALL_MOVED):
        """The first time after `after` the ball is `limit` from where it was then."""
        start = self.truth_at(after)
        if start is None:
            return None
        for t, ball, _, _, _ in self.truth[bisect.bisect_left(self.truth_times, after):]:
            if math.dist(ball, start[1]) >= limit:
                return t
        return None

    def held_by(self, robot, after, before=math.inf):
        i = bisect.bisect_left(self.truth_times, after)
        for t, _, _, held, _ in self.truth[i:]:
            if t >= before:
                break
            if held == robot:
                return t
        return None

    def kicked(self, after, before=math.inf):
        """The first time after `after` the free ball rolls faster than KICK_SPEED."""
        i = bisect.bisect_left(self.truth_times, after)
        for t, _, v, held, _ in self.truth[i:]:
            if t >= before:
                break
            if held < 0 and math.hypot(*v) >= KICK_SPEED:
                return t
        return None

    def search_check(self, after, before, field_players):
        """(searchers, reason or None): the right robots searched in [after,
        before): not the keeper, and every field player but the one nearest our
        goal (it stays home, wisdom's ShouldIFindFoulPosition), unless two are
        about as near (0.5 m: the roles rank by estimates, with a margin)."""
        found = self.searchers(after, before, field_players)
        if self.ran(KEEPER, "FindFoulPosition", after - 0.1, before):
            return found, "the keeper searched the ball"
        at = self.truth_at(after)
        own_goal = (-9.0, 0.0)
        by_goal = sorted((math.dist(at[4][r], own_goal), r) for r in field_players if r in at[4])
        home = by_goal[0][1] if by_goal else None
        clear = len(by_goal) < 2 or by_goal[1][0] - by_goal[0][0] > 0.5
        if clear and home in found:
            return found, f"robot {home}, the nearest our goal, searched instead of staying home"
        missing = [r for _, r in by_goal[1:] if r not in found] if clear else []
        if missing:
            return found, f"robot {missing[0]} did not search (FindFoulPosition) the ball nobody saw"
        if not found:
            return found, "nobody saw the ball and nobody searched it (FindFoulPosition)"
        return found, None

    def searchers(self, after, before, field_players):
        """The field players that searched the ball (FindFoulPosition) in
        [after, before); a robot takes the command in the tick it arrives,
        and stamps its net state with that tick's time: 0.1 s of slack."""
        return sorted(r for r in field_players
                      if self.ran(r, "FindFoulPosition", after - 0.1, before))


def rule_keeper(plan, run, t_start, field_players, checks):
    """Their set piece: every field player at the rule distance from START
    until the ball is in play (it moved, or the set-piece time ran out)."""
    kind = plan["foul"]
    in_play = run.ball_moved(t_start)
    until = min(in_play if in_play is not None else math.inf, t_start + SET_PIECE_TIME)
    need = KICKOFF_DISTANCE if kind == "KICKOFF" else SET_PIECE_DISTANCE
    i = bisect.bisect_left(run.truth_times, t_start)
    worst = (math.inf, None, None)
    for t, ball, _, _, robots in run.truth[i:]:
        if t > until:
            break
        for r in field_players:
            if r not in robots:
                continue
            d = math.dist(robots[r], ball)
            if kind == "KICKOFF" and robots[r][0] > DISTANCE_TOLERANCE:
                d = min(d, -1.0)  # in their half
            if d < worst[0]:
                worst = (d, r, t)
    checks["closest_s"] = None if worst[1] is None else round(worst[2] - t_start, 2)
    if worst[1] is not None and worst[0] < need - DISTANCE_TOLERANCE:
        where = "in their half" if worst[0] < 0 else f"{worst[0]:.2f} m from the ball"
        return (f"robot {worst[1]} was {where} {worst[2] - t_start:.1f} s after START "
                f"(the rule: {need:.0f} m{', our half' if kind == 'KICKOFF' else ''})")
    checks["kept_distance_m"] = round(worst[0], 2) if worst[1] is not None else None
    return None


def judge(run_dir):
    with open(os.path.join(run_dir, "plan.json")) as f:
        plan = json.load(f)
    test = plan["test"]
    what = test if test != "test01" else f"{plan['foul'].lower()} {plan['side']}"
    out = {"test": test, "seed": plan["seed"], "what": what, "passed": False, "reason": "",
           "checks": {}, "times": {}, "game_s": plan["t_end_s"] + 1.0}
    rtf = None
    try:
        with open(os.path.join(run_dir, "simworld.jsonl")) as f:
            for line in f:
                if line.startswith("{"):  # stdout: JSON lines only (logs go to simworld.log)
                    d = json.loads(line)
                    if d.get("event") == "summary":
                        # While the robots ran: in lockstep the world runs on
                        # alone, unpaced, once they have left.
                        gone_t, gone_wall = d.get("robots_gone_t_s", -1), d.get("robots_gone_wall_s", 0)
                        rtf = (gone_t / gone_wall if gone_t > 0 and gone_wall > 0
                               else d.get("real_time_factor"))
    except OSError:
        pass
    out["real_time_factor"] = rtf
    path = os.path.join(run_dir, "record.jsonl")
    if not os.path.exists(path) or os.path.getsize(path) == 0:
        out["reason"] = "no recording (see run.log)"
        return out
    run = Run(path)
    checks, times = out["checks"], out["times"]
    field_players = [r for r in range(plan["robots"]) if r != KEEPER]
    t_start = run.command_time("START")
    if t_start is None:
        out["reason"] = "START never reached the bus"
        return out

    def rel(t):
        return None if t is None else round(t - t_start, 2)

    def failed(reason):
        out["reason"] = reason
        return out

    if test == "test01":
        kind, side = plan["foul"], plan["side"]
        t_foul = run.command_time(kind)
        if t_foul is None:
            return failed(f"{kind} never reached the bus")
        seen = run.first_seen(t_foul, t_foul + 0.5)
        checks["seen_at_foul"] = seen is not None
        if seen is None and (kind, side) in SEARCHED:
            checks["searchers"], reason = run.search_check(t_foul, t_start + 0.5, field_players)
            if reason:
                return failed(reason)
            found = run.first_seen(t_foul)
            times["found_s"] = rel(found)
            if found is None or found > t_start:
                return failed("the ball was searched but not found before START")
        if side == "theirs":
            reason = rule_keeper(plan, run, t_start, field_players, checks)
            if reason:
                return failed(reason)
        else:
            played = run.ball_moved(t_start)
            times["played_s"] = rel(played)
            if kind in WITH_RECEIVER:
                pair = run.committed("StaticPass", t_foul)
                if pair is None:
                    return failed("no taker/receiver pair committed to the static pass")
                times["commit_s"] = rel(pair[0])
                checks["taker"], checks["receiver"] = pair[1], pair[2]
                caught = run.held_by(pair[2], t_start)
                times["received_s"] = rel(caught)
            if played is None or played > t_start + SET_PIECE_TIME:
                return failed(f"the ball was not played within the set-piece time "
                              f"({SET_PIECE_TIME:.0f} s after START)")
    else:
        t_set = run.command_time("DROP_BALL") if test == "test02" else t_start
        if t_set is None:
            return failed("DROP_BALL never reached the bus")
        seen = run.first_seen(t_set, t_set + 0.5)
        checks["seen_at_start"] = seen is not None
        if test == "test02":
            if seen is None:
                checks["searchers"], reason = run.search_check(t_set, t_start + 0.5, field_players)
                if reason:
                    return failed(reason)
        found = run.first_seen(t_set)
        times["found_s"] = rel(found)
        if found is None:
            return failed("the ball was never found")
        # Test02's attacker chooses its pass (issue 16): always the short one
        # (the thesis' test), or by the GSPN's odds or always the long one for
        # the measurement of the choice; the first committed pass is judged.
        choice = plan.get("pass_choice", "short")
        out["pass_choice"] = choice
        kinds = ["ShortPass"] if test == "test02" and choice == "short" else \
            ["ShortPass", "LongPass"] if test == "test02" else ["LongPass"]
        pairs = [(run.committed(k, t_start), k) for k in kinds]
        pairs = [(p, k) for p, k in pairs if p is not None]
        if not pairs:
            return failed("no %s pass was committed" % " or ".join(
                k[:-len("Pass")].lower() for k in kinds))
        pair, behavior = min(pairs, key=lambda pk: pk[0][0])
        out["pass"] = behavior[:-len("Pass")].lower()
        t_commit, a, b, t_request = pair
        outlook = run.pass_outlook(a, t_commit)
        if outlook is not None:
            out["pass_outlook"] = outlook
        times["request_s"] = rel(t_request)
        # The taker is the one of the two nearer the ball when they committed.
        at = run.truth_at(t_commit)
        near = lambda r: math.dist(at[4].get(r, (math.inf, math.inf)), at[1])  # noqa: E731
        taker, receiver = (a, b) if near(a) <= near(b) else (b, a)
        checks["taker"], checks["receiver"] = taker, receiver
        times["commit_s"] = rel(t_commit)
        if out["pass"] == "long":
            kick = run.kicked(t_commit)
            times["kick_s"] = rel(kick)
            if kick is None:
                return failed(f"the long pass was committed but robot {taker} never kicked")
        caught = run.held_by(receiver, t_commit)
        times["caught_s"] = rel(caught)
        if caught is None:
            return failed(f"the {out['pass']} pass was committed but receiver {receiver} "
                          f"never had the ball")
    out["passed"] = True
    return out
