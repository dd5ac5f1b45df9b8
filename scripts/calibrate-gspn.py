#!/usr/bin/env python3
"""Measures, from recordings of simulated play, the quantities the GSPN models
of Case 1 and Case 2 (docs/analysis-models.md) assume: how long the actions
take, how often they end in success or failure, how long the ball rolls, how
long commitments take to make and to break, and every dynamic pass's time
from its REQUEST to the receiver holding the ball (the measured success curve).

  scripts/calibrate-gspn.py RECORDING... [--json] [--petrel-record BIN]

RECORDING: an MCAP file of petrel-record (read with `petrel-record --dump`),
or the JSON lines such a dump printed (.jsonl, or .jsonl.gz). Times are sim seconds
(NetState/Commitment stamp_ns, GroundTruth sim_time_ns). Sources:
  NetState    the marked places of every running net: an action lasts from
              the first sample in which its place is marked to the first in
              which it is not (NetState is published on change, at most every
              0.2 s: that is the resolution); its outcome is the action its
              net marks next, or "censored" when the net itself stopped.
  GroundTruth who holds the ball (the kick reaching the receiver, the catch
              time) and the ball's speed (rolling time).
  Commitment  the dynamic passes (ShortPass/LongPass REQUEST .. STOPPED) and
              the set-piece passes (StaticPass).
Rates: for an action with competing ends (success, failure, censored), the
rate of an end is (number of such ends) / (total time in the action), the
maximum-likelihood rate of an exponential race; its 95 % interval is the
chi-square (Wilson-Hilferty) one. Proportions carry a Wilson 95 % interval.
"""

import argparse
import gzip
import json
import math
import os
import shutil
import statistics
import subprocess
import sys
from collections import defaultdict

TOPICS = ["*NetState", "*GroundTruth", "*Commitment"]

# (key, net, place, success: next actions, failure: next actions, what it calibrates).
# Next actions not listed in either are "other"; a net that stops is "censored".
ACTIONS = [
    ("attack.CatchBall", "BehaviorBaseAttack", "action.CatchBall",
     ["action.Dribble2Goal"], ["action.Move2DribblePosition", "action.SearchBallAllOver",
                               "action.Move2OppPenaltyArea"],
     "Case 1 InterceptBall s7-s9 (ball under control beside it)"),
    ("attack.Move2DribblePosition", "BehaviorBaseAttack", "action.Move2DribblePosition",
     ["action.CatchBall", "action.Dribble2Goal"], ["action.SearchBallAllOver"],
     "Case 1 InterceptBall s1-s6 (to the ball)"),
    ("attack.Dribble2Goal", "BehaviorBaseAttack", "action.Dribble2Goal",
     ["action.Kick", "action.Dribble2Score", "action.Aim2Score"], ["action.Move2DribblePosition"],
     "Case 1 Dribble2Goal; failure = ball lost (HasBall T1)"),
    ("attack.Dribble2Score", "BehaviorBaseAttack", "action.Dribble2Score",
     ["action.Kick"], ["action.Move2DribblePosition"], "Case 1 Dribble2Score s1"),
    ("attack.Kick", "BehaviorBaseAttack", "action.Kick",
     ["action.Move2DribblePosition"], ["action.Dribble2Goal"], "Case 1 Kick (ball away)"),
    ("taker.TurnAroundBallToPartner", "BehaviorDynamicPassTaker", "action.TurnAroundBallToPartner",
     ["action.Stop"], ["action.Move2Ball"],
     "Case 2 R1TurnToPartner s1; failure = ball lost while turning"),
    ("taker.Stop", "BehaviorDynamicPassTaker", "action.Stop",
     ["action.Kick", "action.MoveAwayFromBall"], ["action.Move2Ball"],
     "taker waits for Ready2Receive"),
    ("taker.Kick", "BehaviorDynamicPassTaker", "action.Kick", ["action.SendPassDone"], [],
     "Case 2 R1Kick (total rate)"),
    ("taker.MoveAwayFromBall", "BehaviorDynamicPassTaker", "action.MoveAwayFromBall",
     ["action.SendPassDone"], [], "Case 2 R1MoveAwayFromBall"),
    ("taker.SendPassDone", "BehaviorDynamicPassTaker", "action.SendPassDone", ["action.Stop#2"], [],
     "Case 2 SendPassDone"),
    ("taker.Move2Ball", "BehaviorDynamicPassTaker", "action.Move2Ball", ["action.CatchBall"], [],
     "Case 2 R1Move2Ball"),
    ("taker.CatchBall", "BehaviorDynamicPassTaker", "action.CatchBall",
     ["action.TurnAroundBallToPartner"], ["action.Move2Ball"], "Case 2 R1CatchBall"),
    ("receiver.Move2DynamicPassReceivePosition", "BehaviorDynamicPassReceiver",
     "action.Move2DynamicPassReceivePosition", ["action.SendReady2Receive"], ["action.Move2Ball"],
     "Case 2 R2Move2ReceivePosition; failure = PassDone before it got there"),
    ("receiver.SendReady2Receive", "BehaviorDynamicPassReceiver", "action.SendReady2Receive",
     ["action.Stop"], [], "Case 2 SendReady2Receive"),
    ("receiver.Stop", "BehaviorDynamicPassReceiver", "action.Stop", ["action.Move2Ball"],
     ["action.Move2DynamicPassReceivePosition"], "receiver waits for PassDone"),
    ("receiver.Move2Ball", "BehaviorDynamicPassReceiver", "action.Move2Ball", ["action.CatchBall"],
     ["action.Move2DynamicPassReceivePosition"], "Case 2 R2Move2Ball (to CloseToBall)"),
    ("receiver.CatchBall", "BehaviorDynamicPassReceiver", "action.CatchBall",
     ["action.SendDynamicPassEnded"], ["action.Move2Ball"], "Case 2 R2CatchBall"),
    ("receiver.SendDynamicPassEnded", "BehaviorDynamicPassReceiver", "action.SendDynamicPassEnded",
     ["action.Stop#2"], [], "Case 2 SendDynamicPassEnded"),
    ("foul.Kick2Foul", "BehaviorFoulTaker", "action.Kick2Foul", [], [], "set-piece kick"),
]

# Role-level phases of the dynamic pass (Figure 28): the macros and the pass itself.
# (key, net, places, ended-by transitions: success; anything else ends it as "stopped").
PHASES = [
    ("pass.taker", "RoleAttacker", ["behavior.BehaviorDynamicPassTaker"], ["T13"]),
    ("pass.receiver", "RoleSupporter", ["behavior.BehaviorDynamicPassReceiver"], ["T10"]),
    ("commitment.breaking", None, ["macro.CommitmentBreakingBC", "macro.CommitmentBreakingBC#2"],
     None),
]

ROLL_START = 0.5  # m/s: a free ball faster than this rolls
ROLL_STOP = 0.1  # m/s: ... and has stopped below this
JUMP = 1.0  # m in one GroundTruth step: placed by the referee, not rolled
CATCH_GRACE = 1.0  # s after the commitment's STOPPED in which a catch still counts
RELEASE_WINDOW = 15.0  # s after the release in which the next holder is looked for


def fail(message):
    print("calibrate-gspn: " + message, file=sys.stderr)
    sys.exit(2)


# ---------------------------------------------------------------- reading

def find_petrel_record(explicit):
    if explicit:
        return explicit
    here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    candidates = []
    if os.environ.get("BUILD_DIR"):
        candidates.append(os.path.join(os.environ["BUILD_DIR"], "bin", "petrel-record"))
    candidates += [os.path.join(here, "build", d, "bin", "petrel-record")
                   for d in ("dev", "release", "")]
    for c in candidates:
        if os.access(c, os.X_OK):
            return c
    found = shutil.which("petrel-record")
    if found:
        return found
    fail("petrel-record not found: give --petrel-record BIN or BUILD_DIR (to read .mcap files)")


def read_lines(path, petrel_record):
    """The recording's messages of TOPICS as dicts (topic, sample)."""
    if path.endswith(".mcap"):
        args = [find_petrel_record(petrel_record), "--dump", path]
        for t in TOPICS:
            args += ["--topic", t]
        proc = subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        if proc.returncode != 0:
            fail("%s: petrel-record --dump failed: %s" % (path, proc.stderr.strip()))
        lines = proc.stdout.splitlines()
    else:
        try:
            opener = gzip.open if path.endswith(".gz") else open
            with opener(path, "rt", encoding="utf-8") as f:
                lines = f.read().splitlines()
        except (OSError, UnicodeDecodeError) as e:
            fail("%s: %s" % (path, e))
    out = []
    for number, line in enumerate(lines, 1):
        if not line.strip():
            continue
        try:
            d = json.loads(line)
            topic, sample = d["topic"], d["sample"]
        except (ValueError, KeyError, TypeError):
            fail("%s:%d: not a petrel-record --dump line (JSON with topic and sample)" %
                 (path, number))
        out.append((topic.rsplit("/", 1)[-1], sample))
    return out


class Recording:
    def __init__(self, name, messages):
        self.name = name
        self.netstate = defaultdict(list)  # (team, robot) -> [(t, {path: (net, set(marked), fired)})]
        self.truth = []  # (t, ball xy, ball speed, holder (team, robot) or None, robot speeds)
        self.commitments = []  # samples
        for topic, s in messages:
            try:
                if topic == "NetState":
                    nets = {n["path"]: (n["net"], {m["place"] for m in n["marked"] if m["tokens"]},
                                        list(n["fired"])) for n in s["nets"]}
                    self.netstate[(s["team"], s["robot"])].append((s["stamp_ns"] * 1e-9, nets))
                elif topic == "GroundTruth":
                    b = s["ball"]
                    holder = (b["held_by_team"], b["held_by_robot"]) if b["held_by_robot"] >= 0 \
                        else None
                    speed = math.hypot(b["velocity"][0], b["velocity"][1])
                    robots = {(r["team"], r["robot"]): math.hypot(*r["velocity"][:2])
                              for r in s["robots"]}
                    self.truth.append((s["sim_time_ns"] * 1e-9, b["position"][:2], speed, holder,
                                       robots))
                elif topic == "Commitment":
                    self.commitments.append(s)
            except (KeyError, TypeError, IndexError) as e:
                fail("%s: a %s sample without the field %s" % (name, topic, e))
        for v in self.netstate.values():
            v.sort(key=lambda x: x[0])
        self.truth.sort(key=lambda x: x[0])
        self.commitments.sort(key=lambda s: s["stamp_ns"])
        if not self.netstate:
            fail("%s: no NetState samples (record every team topic)" % name)
        if not self.truth:
            fail("%s: no GroundTruth samples (record the sim topics)" % name)

    def holder_at(self, t):
        """Index of the first GroundTruth sample at or after t."""
        lo, hi = 0, len(self.truth)
        while lo < hi:
            mid = (lo + hi) // 2
            if self.truth[mid][0] < t:
                lo = mid + 1
            else:
                hi = mid
        return lo


# ---------------------------------------------------------------- episodes

def intervals(samples, net, places):
    """Stretches in which one of `places` is marked in a running net named `net`
    (any path; net None: any net): [(path, place, start, end, next_actions, fired, censored)]."""
    out = []
    open_ = {}  # (path, place) -> start
    for i, (t, nets) in enumerate(samples):
        present = set()
        for path, (name, marked, _) in nets.items():
            if net is not None and name != net:
                continue
            for p in places:
                if p in marked:
                    present.add((path, p))
        for key in list(open_):
            if key not in present:
                path, place = key
                running = nets.get(path)
                after = sorted(m for m in running[1] if m.startswith("action.")) if running else []
                fired = running[2] if running else []
                out.append((path, place, open_.pop(key), t, after, fired, running is None))
        for key in present:
            open_.setdefault(key, t)
    return out


def action_episodes(rec):
    """Per ACTIONS key: [(duration, outcome, start, robot)]."""
    result = defaultdict(list)
    for robot, samples in rec.netstate.items():
        for key, net, place, ok, bad, _ in ACTIONS:
            for path, _, start, end, after, _, censored in intervals(samples, net, [place]):
                if censored:
                    outcome = "censored"
                elif any(a in ok for a in after):
                    outcome = "success"
                elif any(a in bad for a in after):
                    outcome = "failure"
                else:
                    outcome = "other"
                result[key].append((end - start, outcome, start, robot))
        for key, net, places, ended in PHASES:
            for path, _, start, end, _, fired, censored in intervals(samples, net, places):
                if net is None and not path.split("/")[-1].startswith("Role"):
                    continue
                if ended is None:  # the macro's duration: however it ended
                    outcome = "success"
                elif any(f in ended for f in fired):
                    outcome = "success"
                else:
                    outcome = "censored" if censored else "failure"
                result[key].append((end - start, outcome, start, robot))
    return result


def robot_speeds(rec, episodes, key):
    """Mean true speed of the robot over the episodes of `key` (from GroundTruth)."""
    speeds = []
    for duration, _, start, robot in episodes.get(key, []):
        i = rec.holder_at(start)
        while i < len(rec.truth) and rec.truth[i][0] <= start + duration:
            speeds.append(rec.truth[i][4].get(robot, 0.0))
            i += 1
    return speeds


def ball_rolls(rec):
    """Rolling episodes of a free ball: [(duration, stopped?)]; a hold or a jump censors."""
    rolls = []
    start = None
    prev = None
    for t, pos, speed, holder, _ in rec.truth:
        jump = prev is not None and math.hypot(pos[0] - prev[0], pos[1] - prev[1]) > JUMP
        prev = pos
        if start is None:
            if holder is None and speed > ROLL_START and not jump:
                start = t
            continue
        if holder is not None or jump:
            rolls.append((t - start, False))
            start = None
        elif speed < ROLL_STOP:
            rolls.append((t - start, True))
            start = None
    return rolls


def passes(rec):
    """Every commitment of a pass: its kind, taker, receiver, REQUEST/COMMITTED/STOPPED
    times, the release of the ball by the taker, the next holder, the catch."""
    attempts = {}
    for s in rec.commitments:
        key = (s["team"], s["requester"], s["attempt"], s["behavior"])
        a = attempts.setdefault(key, {"team": s["team"], "behavior": s["behavior"],
                                      "requester": s["requester"], "partner": None,
                                      "request": None, "committed": None, "stopped": None})
        t = s["stamp_ns"] * 1e-9
        if s["kind"] == "REQUEST" and a["request"] is None:
            a["request"] = t
        elif s["kind"] in ("ACCEPT", "COMMITTED") and s["sender"] != s["requester"]:
            a["partner"] = s["sender"]
        if s["kind"] == "COMMITTED" and a["committed"] is None:
            a["committed"] = t
        if s["kind"] == "STOPPED" and a["stopped"] is None:
            a["stopped"] = t
    out = []
    for a in attempts.values():
        if a["committed"] is None or a["partner"] is None or a["request"] is None:
            continue
        kind = {"ShortPass": "short", "LongPass": "long", "StaticPass": "static"}.get(a["behavior"])
        if kind is None:
            continue
        # The long pass is asked for by the receiver; the others by the taker.
        taker, receiver = (a["partner"], a["requester"]) if kind == "long" else \
            (a["requester"], a["partner"])
        taker, receiver = (a["team"], taker), (a["team"], receiver)
        end = a["stopped"] if a["stopped"] is not None else rec.truth[-1][0]
        caught = None
        i = rec.holder_at(a["request"])
        while i < len(rec.truth) and rec.truth[i][0] <= end + CATCH_GRACE:
            if rec.truth[i][3] == receiver:
                caught = rec.truth[i][0]
                break
            i += 1
        # The release: the first moment after the commitment the taker no longer holds a
        # ball it held; the next holder within RELEASE_WINDOW.
        release, next_holder = None, None
        i = rec.holder_at(a["committed"])
        held = False
        while i < len(rec.truth) and rec.truth[i][0] <= end + CATCH_GRACE:
            h = rec.truth[i][3]
            if h == taker:
                held = True
            elif held:
                release = rec.truth[i][0]
                break
            i += 1
        if release is not None:
            while i < len(rec.truth) and rec.truth[i][0] <= release + RELEASE_WINDOW:
                h = rec.truth[i][3]
                if h is not None and h != taker:
                    next_holder = h
                    break
                i += 1
        out.append(dict(recording=rec.name, kind=kind, team=a["team"], taker=taker[1],
                        receiver=receiver[1], t_request=a["request"],
                        t_commit=a["committed"], t_stopped=a["stopped"],
                        t_release=release,
                        next_holder=None if next_holder is None else
                        ("receiver" if next_holder == receiver else
                         "teammate" if next_holder[0] == a["team"] else "opponent"),
                        t_caught=None if caught is None else caught - a["request"]))
    out.sort(key=lambda p: p["t_request"])
    return out


def holds_after_catch(rec, plist):
    """How long each receiver held the ball it caught: [(duration, released?)]."""
    out = []
    for p in plist:
        if p["t_caught"] is None:
            continue
        t0 = p["t_request"] + p["t_caught"]
        i = rec.holder_at(t0)
        who = rec.truth[i][3] if i < len(rec.truth) else None
        while i < len(rec.truth) and rec.truth[i][3] == who:
            i += 1
        if i < len(rec.truth):
            out.append((rec.truth[i][0] - t0, True))
        else:
            out.append((rec.truth[-1][0] - t0, False))
    return out


# ---------------------------------------------------------------- statistics

def z975():
    return 1.959963984540054


def chi2_quantile(p, k):
    """Wilson-Hilferty approximation of the chi-square quantile (k degrees of freedom)."""
    if k <= 0:
        return 0.0
    z = statistics.NormalDist().inv_cdf(p)
    h = 2.0 / (9.0 * k)
    return k * max(0.0, 1.0 - h + z * math.sqrt(h)) ** 3


def rate(events, exposure):
    """Exponential rate events/exposure with its 95 % interval."""
    if exposure <= 0:
        return None
    lo = chi2_quantile(0.025, 2 * events) / (2 * exposure) if events else 0.0
    hi = chi2_quantile(0.975, 2 * events + 2) / (2 * exposure)
    return {"rate": events / exposure, "events": events, "exposure_s": exposure,
            "ci95": [lo, hi]}


def proportion(k, n):
    if n == 0:
        return None
    z = z975()
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return {"p": p, "k": k, "n": n, "ci95": [max(0.0, centre - half), min(1.0, centre + half)]}


def describe(values):
    if not values:
        return {"n": 0}
    d = {"n": len(values), "mean": statistics.fmean(values), "median": statistics.median(values),
         "min": min(values), "max": max(values)}
    if len(values) > 1:
        d["sd"] = statistics.stdev(values)
        d["cv"] = d["sd"] / d["mean"] if d["mean"] > 0 else None
        d["mean_ci95"] = [d["mean"] - z975() * d["sd"] / math.sqrt(len(values)),
                          d["mean"] + z975() * d["sd"] / math.sqrt(len(values))]
    return d


def summarize_action(episodes, what):
    exposure = sum(d for d, _, _, _ in episodes)
    counts = defaultdict(int)
    for _, o, _, _ in episodes:
        counts[o] += 1
    ends = [o for o in counts if o != "censored"]
    out = {"what": what, "episodes": len(episodes), "outcomes": dict(counts),
           "duration_s": describe([d for d, _, _, _ in episodes]),
           "success_duration_s": describe([d for d, o, _, _ in episodes if o == "success"]),
           "success_rate": rate(counts["success"], exposure),
           "failure_rate": rate(counts["failure"], exposure),
           "p_success": proportion(counts["success"], sum(counts[o] for o in ends))}
    return out


# ---------------------------------------------------------------- main

def measure(recordings):
    episodes = defaultdict(list)
    rolls, plist, holds, speeds = [], [], [], defaultdict(list)
    for rec in recordings:
        e = action_episodes(rec)
        for k, v in e.items():
            episodes[k] += v
        for key in ("attack.Move2DribblePosition", "attack.Dribble2Goal",
                    "receiver.Move2DynamicPassReceivePosition", "receiver.Move2Ball"):
            speeds[key] += robot_speeds(rec, e, key)
        rolls += ball_rolls(rec)
        p = passes(rec)
        plist += p
        holds += holds_after_catch(rec, [x for x in p if x["kind"] != "static"])
    actions = {}
    for key, _, _, _, _, what in ACTIONS:
        actions[key] = summarize_action(episodes.get(key, []), what)
    for key, _, _, _ in PHASES:
        actions[key] = summarize_action(episodes.get(key, []), "role phase " + key)
    result = {"recordings": [r.name for r in recordings], "time_unit": "sim seconds",
              "netstate_resolution_s": 0.2, "actions": actions}
    result["robot_speed_mps"] = {k: describe(v) for k, v in speeds.items()}
    result["ball_roll"] = {"duration_s": describe([d for d, _ in rolls]),
                           "stop_rate": rate(sum(1 for _, s in rolls if s),
                                             sum(d for d, _ in rolls)),
                           "episodes": len(rolls),
                           "ended_by_robot_or_jump": sum(1 for _, s in rolls if not s)}
    result["receiver_hold_after_catch"] = {
        "duration_s": describe([d for d, _ in holds]),
        "loss_rate": rate(sum(1 for _, r in holds if r), sum(d for d, _ in holds))}
    kinds = {}
    for kind in ("short", "long", "static"):
        ps = [p for p in plist if p["kind"] == kind]
        released = [p for p in ps if p["t_release"] is not None]
        caught = [p["t_caught"] for p in ps if p["t_caught"] is not None]
        kinds[kind] = {
            "committed": len(ps),
            "establishment_s": describe([p["t_commit"] - p["t_request"] for p in ps]),
            "commitment_s": describe([p["t_stopped"] - p["t_request"] for p in ps
                                      if p["t_stopped"] is not None]),
            "released": len(released),
            "release_after_request_s": describe([p["t_release"] - p["t_request"]
                                                 for p in released]),
            "next_holder": {h: sum(1 for p in released if p["next_holder"] == h)
                            for h in ("receiver", "teammate", "opponent", None)},
            "reaches_receiver": proportion(sum(1 for p in released
                                               if p["next_holder"] == "receiver"), len(released)),
            "caught": proportion(len(caught), len(ps)),
            "catch_time_s": describe(caught)}
    result["passes"] = kinds
    # The measured success curve: per committed pass, seconds from REQUEST to the
    # receiver holding the ball (null: not while committed).
    result["pass_runs"] = [{"pass": p["kind"], "t_caught_s": p["t_caught"],
                            "recording": p["recording"], "team": p["team"], "taker": p["taker"],
                            "receiver": p["receiver"], "next_holder": p["next_holder"]}
                           for p in plist]
    return result


def fmt(v, digits=3):
    return "-" if v is None else ("%.*g" % (digits, v))


def print_text(r):
    print("recordings: %s (times in sim seconds; NetState resolution %.1f s)" %
          (", ".join(r["recordings"]), r["netstate_resolution_s"]))
    print("%-42s %4s %7s %7s %6s %9s %9s  outcomes" % ("action", "n", "mean", "median", "p_ok",
                                                        "rate_ok", "rate_fail"))
    for key, a in r["actions"].items():
        d = a["duration_s"]
        if d["n"] == 0:
            continue
        print("%-42s %4d %7s %7s %6s %9s %9s  %s" % (
            key, d["n"], fmt(d.get("mean")), fmt(d.get("median")),
            fmt(a["p_success"]["p"] if a["p_success"] else None),
            fmt(a["success_rate"]["rate"] if a["success_rate"] else None),
            fmt(a["failure_rate"]["rate"] if a["failure_rate"] else None),
            " ".join("%s=%d" % kv for kv in sorted(a["outcomes"].items()))))
    for key, d in r["robot_speed_mps"].items():
        print("speed during %-30s n=%d mean %s m/s" % (key, d["n"], fmt(d.get("mean"))))
    b = r["ball_roll"]
    print("ball rolling: %d episodes, mean %s s, median %s s, stop rate %s/s (%d ended by a robot "
          "or a placement)" % (b["episodes"], fmt(b["duration_s"].get("mean")),
                               fmt(b["duration_s"].get("median")),
                               fmt(b["stop_rate"]["rate"] if b["stop_rate"] else None),
                               b["ended_by_robot_or_jump"]))
    h = r["receiver_hold_after_catch"]
    print("receiver holds the caught ball: n=%d mean %s s" % (h["duration_s"]["n"],
                                                             fmt(h["duration_s"].get("mean"))))
    for kind, p in r["passes"].items():
        print("%s passes: %d committed, establishment mean %s s, %d released, next holder %s, "
              "caught %s (catch time mean %s s, median %s s)" % (
                  kind, p["committed"], fmt(p["establishment_s"].get("mean")), p["released"],
                  p["next_holder"], "%d/%d" % (p["caught"]["k"], p["caught"]["n"])
                  if p["caught"] else "-", fmt(p["catch_time_s"].get("mean")),
                  fmt(p["catch_time_s"].get("median"))))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("recordings", nargs="+", metavar="RECORDING",
                    help=".mcap (petrel-record) or .jsonl (its --dump)")
    ap.add_argument("--json", action="store_true", help="print the measurements as JSON")
    ap.add_argument("--petrel-record", help="the petrel-record binary (for .mcap)")
    args = ap.parse_args()
    recs = []
    for path in args.recordings:
        messages = read_lines(path, args.petrel_record)
        recs.append(Recording(os.path.basename(path), messages))
    result = measure(recs)
    if args.json:
        json.dump(result, sys.stdout, indent=1, sort_keys=False)
        print()
    else:
        print_text(result)


if __name__ == "__main__":
    main()
