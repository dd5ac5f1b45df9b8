#!/usr/bin/env python3
"""The report of a simulated match (deploy/launch/sim-match.sh): the score and
what every robot did, from the JSON lines petrel-referee (referee.jsonl, when
the automatic referee refereed), simworld and the robots wrote.
Exit status 1 if the match did not run as a match: a robot that did not follow
the game to its end, did not hear its whole team, never played a role, or whose
team actions failed; or nobody ever had the ball; or (--min-commitments N) a
team established fewer than N commitments. Writes LOG_DIR/report.json: the
run's real-time factor, the CPU of simworld and the robots, their ticks per
sim second, ok, the score (refereed matches), and per team its commitments
made (passes tried: both ends count one), passes completed (a receiver got the
ball: the robots' passes_received), kicks and seconds with the ball
(deploy/launch/match_series.py adds them up).
Usage: match_report.py LOG_DIR PER_TEAM [--min-commitments N]"""
import argparse
import json
import pathlib
import sys

parser = argparse.ArgumentParser(description="the report of a simulated match")
parser.add_argument("logs", type=pathlib.Path, help="the match's logs folder")
parser.add_argument("per_team", type=int, help="robots per team")
parser.add_argument("--min-commitments", type=int, default=0,
                    help="fail if a team established fewer commitments than this")
args = parser.parse_args()
logs = args.logs
per_team = args.per_team


# The referee's commands that set up a restart (the START after one puts the
# ball in play).
RESTARTS = {"KICKOFF", "FREEKICK", "GOALKICK", "THROWIN", "CORNER", "PENALTY", "DROP_BALL"}


def lines(path):
    out = []
    for raw in path.read_text().splitlines():
        raw = raw.strip()
        if raw.startswith("{"):
            out.append(json.loads(raw))
    return out


world = lines(logs / "simworld.jsonl")
summary = [e for e in world if e.get("event") == "summary"]
referee_log = logs / "referee.jsonl"
refereed = referee_log.exists()
numbers = {"score": None, "teams": {}}
if refereed:
    calls = lines(referee_log)
    ref = [e for e in calls if e.get("event") == "summary"]
    if not ref:
        print("  WRONG: petrel-referee wrote no summary")
        ref_ok = False
    else:
        r = ref[-1]
        ref_ok = r["finished"]
        if not str(r.get("refereed", "")).startswith("script "):
            numbers["score"] = r["score"]
        # The restarts (a set piece and the START that put the ball in play), and
        # for each goal the restart it followed: where a team's goals come from.
        restarts = []
        set_piece = None
        for e in calls:
            if e.get("event") != "call":
                continue
            if e["command"] in RESTARTS:
                set_piece = (e["command"], e.get("target") or "both")
            elif e["command"] == "START" and set_piece:
                restarts.append({"command": set_piece[0], "team": set_piece[1],
                                 "t_s": e["t_s"]})
        goals = []
        for g in r["goals"]:
            before = [x for x in restarts if x["t_s"] <= g["t_s"]]
            last = before[-1] if before else None
            goals.append({"team": g["team"], "t_s": g["t_s"], "given": g["given"],
                          "restart": last["command"] if last else None,
                          "restart_team": last["team"] if last else None,
                          "after_s": round(g["t_s"] - last["t_s"], 2) if last else None})
        numbers["restarts"] = [{"command": x["command"], "team": x["team"]} for x in restarts]
        numbers["goals"] = goals
        if str(r.get("refereed", "")).startswith("script "):
            print(f"match: refereed by petrel-referee playing the {r['refereed']}: no score "
                  "kept, set pieces as the script gives them")
        else:
            print("match: score " + ", ".join(f"{t} {n}" for t, n in r["score"].items()) +
                  "".join(f"\n  goal {g['team']} at {g['t_s']:.1f} s" +
                          (f", {g['after_s']:.1f} s after {g['restart_team']}'s "
                           f"{g['restart']}" if g["restart"] else "") +
                          ("" if g["given"] else " (not given: no pass after a dropped ball)")
                          for g in goals))
            pieces = ", ".join(f"{p['command']} {p['team'] or 'both'} x{p['count']}"
                               for p in r["set_pieces"])
            print(f"match: refereed by petrel-referee: {pieces}; the ball left the field "
                  f"{r['outs']} times, was stuck {r['stuck']} times; set pieces played in time "
                  f"{r['played_in_time']}, released by the timer {r['timer_expired']}")
        for c in r["clients"]:
            print(f"  bridge {c['peer']}: {c['worldstates']} worldstate frames"
                  + (f" of {c['team']}" if c["team"] else "")
                  + (f", {c['bad_frames']} bad" if c["bad_frames"] else ""))
        if not ref_ok:
            print("  WRONG: the referee did not see the match to its end")
else:
    ref_ok = True
    print("match: refereed by a script: no score kept")

ok = bool(summary) and ref_ok
anyone_had_ball = False
cpu = []
if not summary:
    print("  WRONG: simworld wrote no summary")
for team in ("cyan", "magenta"):
    had_ball = False
    passes = 0
    received = kicks = 0
    ball_s = 0.0
    for robot in range(per_team):
        path = logs / f"{team}-{robot}.jsonl"
        s = [e for e in lines(path) if e.get("event") == "summary"]
        if not s:
            print(f"  {team:7s} {robot}: WRONG: no summary")
            ok = False
            continue
        s = s[-1]
        roles = {k: v for k, v in s["role_s"].items() if v > 0.5}
        top = sorted(s["behavior_s"].items(), key=lambda kv: -kv[1])[:3]
        heard = sorted(s["teammates_heard"])
        problems = []
        if not s["game_over"]:
            problems.append("did not see the end of the game")
        if heard != [r for r in range(per_team) if r != robot]:
            problems.append(f"heard {heard}")
        if not roles:  # a stopped robot runs no role
            problems.append("never played")
        if s["action_failures"]:
            problems.append(f"team actions failed: {s['action_failures'][:2]}")
        ok &= not problems
        had_ball |= s["has_ball_s"] > 0
        if s.get("wall_s"):
            # Ticks per second of the robot's own clock (sim seconds): its control rate.
            clock_s = s.get("clock_s") or s["wall_s"]
            cpu.append((s["cpu_s"] / s["wall_s"], s["periodic_ticks"] / clock_s,
                        s["cpu_ms_per_tick"], clock_s / s["wall_s"]))
        passes += s["commitments"]
        received += s.get("passes_received", 0)
        kicks += s["kicks"]
        ball_s += s["has_ball_s"]
        print(f"  {team:7s} {robot}: " +
              ", ".join(f"{k[4:]} {v:.0f} s" for k, v in roles.items()) +
              f"; mostly {', '.join(k for k, _ in top)}; ball {s['has_ball_s']:.1f} s, "
              f"kicks {s['kicks']}, commitments {s['commitments']}" +
              (f"  WRONG: {'; '.join(problems)}" if problems else ""))
    # Both ends of a commitment count it: the taker and the receiver.
    made = passes // 2
    numbers["teams"][team] = {"commitments": made, "passes_completed": received,
                              "kicks": kicks, "has_ball_s": round(ball_s, 1)}
    print(f"  {team}: {made} commitments made, {received} passes completed" +
          ("" if had_ball else ", never had the ball") +
          (f"  WRONG: fewer than {args.min_commitments}" if made < args.min_commitments else ""))
    ok &= made >= args.min_commitments
    anyone_had_ball |= had_ball
report = {"ok": False}
if summary and summary[-1].get("wall_s"):
    w = summary[-1]
    # The whole run's real-time factor: the world's sim seconds over its wall
    # seconds, robots' start-up included; in lockstep up to the moment the
    # last robot left (after it the world runs unpaced until it is stopped).
    sim_s, wall_s = w["t_s"], w["wall_s"]
    if w.get("robots_gone_wall_s", -1) > 0:
        sim_s, wall_s = w["robots_gone_t_s"], w["robots_gone_wall_s"]
    report.update(real_time_factor=sim_s / wall_s, sim_s=sim_s, wall_s=wall_s,
                  simworld_cpu=w["cpu_s"] / w["wall_s"], lockstep=w.get("lockstep", False),
                  rtf_target=w.get("rtf_target"), gate_wait_s=w.get("gate_wait_s"))
    print(f"match: real-time factor {report['real_time_factor']:.2f} ({sim_s:.1f} sim s in "
          f"{wall_s:.1f} s, start-up included"
          + (", lockstep" if report["lockstep"] else "") + "); "
          f"simworld used {100 * report['simworld_cpu']:.1f} % of a core")
if cpu:
    n = len(cpu)
    report.update(robot_cpu=sum(c[0] for c in cpu) / n, robot_cpu_max=max(c[0] for c in cpu),
                  ticks_per_sim_s=sum(c[1] for c in cpu) / n,
                  ticks_per_sim_s_min=min(c[1] for c in cpu),
                  cpu_ms_per_tick=sum(c[2] for c in cpu) / n,
                  play_real_time_factor=sum(c[3] for c in cpu) / n)
    print(f"match: a robot process used {100 * report['robot_cpu']:.1f} % of a core "
          f"on average (max {100 * report['robot_cpu_max']:.1f} %, "
          f"{report['cpu_ms_per_tick']:.2f} ms per tick) at "
          f"{report['ticks_per_sim_s']:.1f} control ticks per sim second (min "
          f"{report['ticks_per_sim_s_min']:.1f}); {report['play_real_time_factor']:.2f} sim "
          f"seconds per second while it ran")
ready = logs / "ready.json"
if ready.exists():
    r = json.loads(ready.read_text())
    print(f"match: {r['ready']} of {r['of']} robots followed the world's clock "
          f"{r['ready_s']:.1f} s after the world started")
if not anyone_had_ball:
    print("  WRONG: nobody ever had the ball")
ok &= anyone_had_ball
print("match: " + ("every robot played the game to its end" if ok else "FAILED"))
report["ok"] = bool(ok)
report.update(numbers)
(logs / "report.json").write_text(json.dumps(report) + "\n")
sys.exit(0 if ok else 1)
