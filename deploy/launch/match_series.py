#!/usr/bin/env python3
"""A series of seeded simulated matches (deploy/launch/sim-match.sh, refereed by
petrel-referee): our team (cyan) against an opponent (magenta: ours or the
baseline, docs/baseline.md). Match k runs simworld with --seed SEED+k (every
noise source) and the kick-off alternates (cyan first in even matches).
Reports per match and in total, for cyan: wins, draws, losses, goals for and
against, passes tried (commitments made) and completed (the receiver got the
ball), as a table; then each team's goals by the restart they followed (the
kick-offs, goal kicks, ... of either team: where the goals come from); then one
JSON line. Each match keeps its logs in
LOGS/match-K (its sim-match.sh output in sim-match.out).

    deploy/launch/match_series.py --matches 10 --half-s 150 --opponent baseline

Exit status 0 when every match ran to its end; 1 if one did not (it is listed
under "failed" and left out of the totals)."""
import argparse
import json
import os
import pathlib
import subprocess
import sys
import tempfile
import time

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent.parent

parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
parser.add_argument("--matches", type=int, default=10, help="how many matches (default 10)")
parser.add_argument("--half-s", type=int, default=150,
                    help="a half's length in sim seconds (two halves; default 150)")
parser.add_argument("--opponent", choices=("ours", "baseline"), default="baseline",
                    help="magenta's nets (default baseline)")
parser.add_argument("--seed", type=int, default=1, help="the first match's seed (default 1)")
parser.add_argument("--per-team", type=int, default=5, help="robots per team (default 5)")
parser.add_argument("--build", default=os.environ.get("BUILD_DIR", "build/release"),
                    help="the build directory (default $BUILD_DIR, else build/release)")
parser.add_argument("--domain", type=int, default=int(os.environ.get("PETREL_DOMAIN", "0")),
                    help="the DDS domain of every match (default $PETREL_DOMAIN, else 0)")
parser.add_argument("--cyan-robot-args", default=os.environ.get("PETREL_CYAN_ROBOT_ARGS", ""),
                    help="more petrel-robot options for cyan's robots (our team), e.g. "
                         "'--pass-choice short' (default $PETREL_CYAN_ROBOT_ARGS)")
parser.add_argument("--logs", type=pathlib.Path,
                    help="the series' logs folder (default: a new temporary one)")
args = parser.parse_args()
if args.matches < 1 or args.half_s < 1:
    sys.exit("match_series.py: --matches and --half-s must be positive")
logs = args.logs or pathlib.Path(tempfile.mkdtemp(prefix="petrel-series."))
logs.mkdir(parents=True, exist_ok=True)

rows, failed = [], []
series_t0 = time.monotonic()


def progress(done):
    """One line on stderr: matches done of all, percent, and the time left at
    the mean wall time of the matches so far."""
    elapsed = time.monotonic() - series_t0
    left = elapsed / done * (args.matches - done)
    print(f"match_series: {done}/{args.matches} matches ({100 * done // args.matches} %), "
          f"{elapsed / 60:.1f} min so far, about {left / 60:.1f} min left", file=sys.stderr,
          flush=True)


# (set piece, its team) -> restarts and each team's goals after them (before
# the next restart).
by_restart = {}
for k in range(args.matches):
    seed = args.seed + k
    first = "cyan" if k % 2 == 0 else "magenta"
    match_logs = logs / f"match-{k}"
    match_logs.mkdir(exist_ok=True)
    env = dict(os.environ, PETREL_LOGS=str(match_logs), PETREL_OPPONENT=args.opponent,
               PETREL_CYAN_ROBOT_ARGS=args.cyan_robot_args,
               PETREL_SIMWORLD_ARGS=(os.environ.get("PETREL_SIMWORLD_ARGS", "") +
                                     f" --seed {seed}").strip(),
               PETREL_REFEREE_ARGS=(os.environ.get("PETREL_REFEREE_ARGS", "") +
                                    f" --first-kickoff {first}").strip())
    t0 = time.monotonic()
    with open(match_logs / "sim-match.out", "w") as out:
        rc = subprocess.run([str(ROOT / "deploy" / "launch" / "sim-match.sh"), args.build,
                             str(args.domain), str(args.per_team), str(args.half_s)],
                            env=env, stdout=out, stderr=subprocess.STDOUT).returncode
    wall_s = time.monotonic() - t0
    numbers_file = match_logs / "report.json"
    numbers = json.loads(numbers_file.read_text()) if numbers_file.exists() else None
    if numbers is None or numbers["score"] is None or not numbers["ok"]:
        failed.append({"match": k, "seed": seed, "exit": rc, "logs": str(match_logs)})
        print(f"match {k} (seed {seed}): did not run to its end (exit {rc}; {match_logs})",
              flush=True)
        progress(k + 1)
        continue
    ours, theirs = numbers["teams"]["cyan"], numbers["teams"]["magenta"]
    gf, ga = numbers["score"]["cyan"], numbers["score"]["magenta"]
    row = {"match": k, "seed": seed, "first_kickoff": first, "goals_for": gf,
           "goals_against": ga, "result": "W" if gf > ga else "D" if gf == ga else "L",
           "passes_tried": ours["commitments"], "passes_completed": ours["passes_completed"],
           "opp_passes_tried": theirs["commitments"],
           "opp_passes_completed": theirs["passes_completed"],
           "kicks": ours["kicks"], "opp_kicks": theirs["kicks"],
           "ball_s": ours["has_ball_s"], "opp_ball_s": theirs["has_ball_s"],
           "wall_s": round(wall_s, 1)}
    rows.append(row)
    for x in numbers.get("restarts", []):
        by_restart.setdefault((x["command"], x["team"]), {"restarts": 0, "cyan": 0,
                                                          "magenta": 0})["restarts"] += 1
    for g in numbers.get("goals", []):
        if g["given"] and g["restart"]:
            by_restart.setdefault((g["restart"], g["restart_team"]),
                                  {"restarts": 0, "cyan": 0, "magenta": 0})[g["team"]] += 1
    print(f"match {k} (seed {seed}, {first} kicks off): cyan {gf} - {ga} magenta "
          f"({row['result']}), passes {row['passes_tried']} tried / "
          f"{row['passes_completed']} completed, {wall_s:.0f} s", flush=True)
    progress(k + 1)


def total(key):
    return sum(r[key] for r in rows)


totals = {"wins": sum(r["result"] == "W" for r in rows),
          "draws": sum(r["result"] == "D" for r in rows),
          "losses": sum(r["result"] == "L" for r in rows)}
for key in ("goals_for", "goals_against", "passes_tried", "passes_completed",
            "opp_passes_tried", "opp_passes_completed", "kicks", "opp_kicks"):
    totals[key] = total(key)

header = ("match", "seed", "kick-off", "score", "result", "passes tried", "completed",
          "opp. tried", "opp. completed", "kicks", "opp. kicks", "wall s")
print()
print(f"series: cyan (ours) vs magenta ({args.opponent}), {len(rows)} of {args.matches} "
      f"matches of 2 x {args.half_s} s, seeds {args.seed}..{args.seed + args.matches - 1}; "
      f"logs in {logs}")
print("| " + " | ".join(header) + " |")
print("|" + "---|" * len(header))
for r in rows:
    print(f"| {r['match']} | {r['seed']} | {r['first_kickoff']} | "
          f"{r['goals_for']}-{r['goals_against']} | {r['result']} | {r['passes_tried']} | "
          f"{r['passes_completed']} | {r['opp_passes_tried']} | {r['opp_passes_completed']} | "
          f"{r['kicks']} | {r['opp_kicks']} | {r['wall_s']:.0f} |")
print(f"| total | | | {totals['goals_for']}-{totals['goals_against']} | "
      f"{totals['wins']} W {totals['draws']} D {totals['losses']} L | "
      f"{totals['passes_tried']} | {totals['passes_completed']} | {totals['opp_passes_tried']} | "
      f"{totals['opp_passes_completed']} | {totals['kicks']} | {totals['opp_kicks']} | |")
print()
print("Goals by the restart before them (the set piece and its START; each goal counts for "
      "the last restart before it):")
print("| restart | by | restarts | cyan's goals | magenta's goals |")
print("|---|---|---|---|---|")
for (command, team), n in sorted(by_restart.items()):
    print(f"| {command} | {team} | {n['restarts']} | {n['cyan']} | {n['magenta']} |")
print(json.dumps({"opponent": args.opponent, "matches": args.matches, "half_s": args.half_s,
                  "seed": args.seed, "cyan_robot_args": args.cyan_robot_args,
                  "played": len(rows), **totals, "failed": failed,
                  "goals_by_restart": [{"restart": c, "team": t, **n}
                                       for (c, t), n in sorted(by_restart.items())],
                  "per_match": rows, "logs": str(logs)}))
sys.exit(1 if failed else 0)
