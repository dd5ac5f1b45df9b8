#!/usr/bin/env python3
"""The table a robot reads when it chooses a dynamic pass (docs/gspn.md, "The
pass choice at run time"): for every situation of Case 2 (the taker with the
ball on one of the six 6 m squares, the receiver on one), the probability that
the receiver has had the ball within the horizon after the request, for a
short and for a long pass, solved by `pnet solve` on the Case 2 nets with the
calibrated rates.

    python3 cortex/nets/analysis/pass_choice.py --pnet build/release/bin/pnet
    python3 cortex/nets/analysis/pass_choice.py --pnet PNET --check   # exit 1 if it differs

Writes cortex/nets/analysis/case2/pass_choice.json, which the robot reads
(wisdom::PassChoiceTable). A solve of the short pass takes about 0.3 s, of the
long pass about 3.5 s (67 396 and 524 980 tangible markings): 72 solves, about
two minutes on two cores, so the robot looks the answer up instead of solving.

The measure is the first-passage probability of R2HasBall (R2HasBall:T1, the
receiver losing the ball again, is switched off), as in scripts/gspn-figures.sh.
"""

import argparse
import concurrent.futures
import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import case2  # noqa: E402

ROOT = os.path.normpath(os.path.join(HERE, "..", "..", ".."))
OUT = os.path.join(HERE, "case2", "pass_choice.json")
CALIBRATION = os.path.join(ROOT, "docs", "figures", "gspn-calibration.json")
HORIZON_S = 10.0  # wisdom's dynamic_pass_time: the time a committed pass has
PASSES = ("short", "long")


def situation(r1, r2, kind):
    """The initial predicates: the taker on @p r1 with the ball, the receiver on @p r2."""
    return ["Ball" + r1, "R1" + r1, "R2" + r2, "Doing%sPass" % kind.capitalize(),
            "DynamicPassConditionsMet", "GameIsStarted", "HasBall", "R1HasBall",
            "R1CloseToBall", "SeeBall"]


def calibrated_sets():
    with open(CALIBRATION, encoding="utf-8") as f:
        measured = json.load(f)
    rates, _ = case2.calibrate(measured)
    sets = [s for s in case2.overrides(rates) if not s.startswith("R2HasBall:T1.")]
    return sets + ["R2HasBall:T1.rate=0"]


def solve(pnet, nets, sets, scenario):
    cmd = [pnet, "solve"] + nets + [scenario, "--transient", "%g" % HORIZON_S,
                                    "--measure", "got=prob(R2HasBall)", "--json", "--quiet"]
    for s in sets:
        cmd += ["--set", s]
    out = subprocess.run(cmd, capture_output=True, text=True)
    if out.returncode != 0:
        raise RuntimeError("%s: pnet solve failed (%d): %s" % (scenario, out.returncode,
                                                               out.stderr.strip()))
    result = json.loads(out.stdout)
    return result["transient"][0]["got"], result["tangible_states"]


def table(pnet, jobs):
    nets = sorted(os.path.join(HERE, "case2", f) for f in os.listdir(os.path.join(HERE, "case2"))
                  if f.endswith(".pnml"))
    sets = calibrated_sets()
    odds = {r1: {r2: {} for r2 in case2.CELLS} for r1 in case2.CELLS}
    with tempfile.TemporaryDirectory() as tmp:
        work = []
        for r1 in case2.CELLS:
            for r2 in case2.CELLS:
                for kind in PASSES:
                    path = os.path.join(tmp, "%s_%s_%s.pnml" % (r1, r2, kind))
                    case2.scenario("%s_%s_%s" % (r1, r2, kind), situation(r1, r2, kind)).write(path)
                    work.append((r1, r2, kind, path))
        with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
            futures = {pool.submit(solve, pnet, nets, sets, w[3]): w for w in work}
            for done, future in enumerate(concurrent.futures.as_completed(futures), 1):
                r1, r2, kind, _ = futures[future]
                p, _states = future.result()
                odds[r1][r2][kind] = round(p, 4)
                print("pass_choice: %d/%d %s -> %s %s pass: %.4f" %
                      (done, len(work), r1, r2, kind, p), file=sys.stderr)
    return {
        "model": "Case 2 of the thesis (cortex/nets/analysis/case2), calibrated rates "
                 "(docs/figures/gspn-calibration.json)",
        "generator": "cortex/nets/analysis/pass_choice.py",
        "measure": "P(the receiver has had the ball within horizon_s of the request)",
        "horizon_s": HORIZON_S,
        "cells": case2.CELLS,
        "cell_size_m": 6.0,
        "odds": [[[odds[r1][r2]["short"], odds[r1][r2]["long"]] for r2 in case2.CELLS]
                 for r1 in case2.CELLS],
        "odds_index": "odds[taker cell][receiver cell] = [short, long], cells in the order "
                      "of 'cells'",
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--pnet", required=True, help="the pnet binary (a Release build is faster)")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--check", action="store_true",
                    help="solve and compare with the committed table instead of writing it")
    args = ap.parse_args()
    text = json.dumps(table(args.pnet, args.jobs), indent=1) + "\n"
    if args.check:
        with open(OUT, encoding="utf-8") as f:
            if f.read() != text:
                print("pass_choice.py --check: %s differs; rerun without --check" % OUT,
                      file=sys.stderr)
                return 1
        print("pass_choice.py --check: up to date")
        return 0
    with open(OUT, "w", encoding="utf-8") as f:
        f.write(text)
    print("pass_choice.py: wrote %s" % os.path.relpath(OUT, ROOT))
    return 0


if __name__ == "__main__":
    sys.exit(main())
