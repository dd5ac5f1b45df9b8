#!/usr/bin/env python3
"""gspn_calibrate: scripts/calibrate-gspn.py on a real excerpt of a simulated match
(tests/gspn/data, three short dynamic passes, two caught), pass-curve.py on its
JSON, case2.py --calibrated's overrides solved by pnet, and bad input refused."""

import argparse
import json
import os
import subprocess
import sys
import tempfile

ap = argparse.ArgumentParser()
ap.add_argument("--root", required=True)
ap.add_argument("--pnet", required=True)
args = ap.parse_args()
root = args.root
fixture = os.path.join(root, "tests", "gspn", "data", "sim-match-short-passes.jsonl.gz")
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def run(*cmd, ok=True):
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if ok and p.returncode != 0:
        sys.exit("%s failed (%d): %s" % (" ".join(cmd), p.returncode, p.stderr))
    return p


calibrate = os.path.join(root, "scripts", "calibrate-gspn.py")
m = json.loads(run(sys.executable, calibrate, fixture, "--json").stdout)

short = [r for r in m["pass_runs"] if r["pass"] == "short"]
check(len(short) == 3, "three short passes committed (got %d)" % len(short))
caught = sorted(r["t_caught_s"] for r in short if r["t_caught_s"] is not None)
check(len(caught) == 2 and abs(caught[0] - 3.06) < 0.05 and abs(caught[1] - 3.44) < 0.05,
      "two caught, 3.06 s and 3.44 s after the REQUEST (got %s)" % caught)
check([r["next_holder"] for r in short].count("opponent") == 1,
      "the third pass went to an opponent")
est = m["passes"]["short"]["establishment_s"]
check(est["n"] == 3 and 0.05 < est["mean"] < 0.2,
      "establishment: 3, about 0.1 s (got %s)" % est.get("mean"))
turn = m["actions"]["taker.TurnAroundBallToPartner"]
check(turn["outcomes"].get("success") == 3 and 0.5 < turn["duration_s"]["mean"] < 1.5,
      "TurnAroundBallToPartner: 3 turns, about 1 s (got %s)" % turn["outcomes"])
catch = m["actions"]["receiver.CatchBall"]
check(catch["outcomes"].get("success", 0) >= 1 and catch["success_rate"]["rate"] > 0,
      "the receiver's CatchBall succeeded with a positive rate")
ci = catch["success_rate"]["ci95"]
check(ci[0] < catch["success_rate"]["rate"] < ci[1], "the rate lies inside its 95 % interval")

with tempfile.TemporaryDirectory() as tmp:
    jpath = os.path.join(tmp, "m.json")
    with open(jpath, "w") as f:
        json.dump(m, f)
    curve = run(sys.executable, os.path.join(root, "scripts", "pass-curve.py"), jpath,
                "--pass", "short", "--times", "0:1:5").stdout.split()
    check(curve == ["t,measured", "0,0", "1,0", "2,0", "3,0", "4,0.666667", "5,0.666667"],
          "pass-curve: 2 of 3 by 4 s (got %s)" % curve)
    runs = os.path.join(tmp, "runs.jsonl")
    with open(runs, "w") as f:
        # thesis_judge.py's lines: times from START; a catch timed from the REQUEST.
        f.write('{"test":"test03","seed":1,"pass":"long",'
                '"times":{"request_s":2.0,"commit_s":2.1,"caught_s":5.5}}\n'
                '{"test":"test03","seed":2,"pass":"long","times":{}}\n'
                '{"test":"test03","seed":3,"pass":"long","times":{"commit_s":1.0}}\n')
    curve = run(sys.executable, os.path.join(root, "scripts", "pass-curve.py"), runs,
                "--pass", "long", "--times", "3:1:4").stdout.split()
    check(curve == ["t,measured", "3,0", "4,0.5"],
          "pass-curve on runs.jsonl: 1 of 2 committed by 4 s (got %s)" % curve)

    case2 = os.path.join(root, "cortex", "nets", "analysis", "case2.py")
    sets = run(sys.executable, case2, "--calibrated", jpath).stdout.split()
    check(any(s.startswith("DynamicPassCoordinator:CommitmentEstablished.rate=") for s in sets),
          "case2.py --calibrated overrides the commitment establishment")
    nets = os.path.join(root, "cortex", "nets", "analysis", "case2")
    pnml = sorted(os.path.join(nets, n) for n in os.listdir(nets) if n.endswith(".pnml"))
    cmd = [args.pnet, "solve"] + pnml + [os.path.join(nets, "scenarios", "short_pass.pnml"),
                                         "--transient", "0:10:10", "--measure",
                                         "got=prob(R2HasBall)", "--json", "--quiet"]
    for s in sets:
        cmd += ["--set", s]
    solved = json.loads(run(*cmd).stdout)
    got = solved["transient"][-1]["got"]
    check(0.0 < got < 1.0, "pnet solves the calibrated Case 2: P(R2HasBall at 10 s) = %g" % got)

    bad = os.path.join(tmp, "bad.jsonl")
    with open(bad, "w") as f:
        f.write('{"t":1,"topic":"petrel/sim/GroundTruth","sample":{}}\nnot json\n')
    p = run(sys.executable, calibrate, bad, ok=False)
    check(p.returncode == 2 and "bad.jsonl:2: not a petrel-record --dump line" in p.stderr,
          "a bad line is refused with its file and line (got %r)" % p.stderr.strip())

sys.exit(1 if failures else 0)
