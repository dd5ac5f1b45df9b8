#!/usr/bin/env python3
"""The measured success curve of a pass: for every committed pass of one kind,
the fraction whose receiver had the ball by t seconds after the commitment
(an empirical CDF; passes never caught stay in the denominator).

  scripts/pass-curve.py SOURCE... --pass short|long --times START:STEP:END

SOURCE: either the JSON of scripts/calibrate-gspn.py --json (its pass_runs:
seconds from the REQUEST to the receiver holding the ball, null if not while
committed), or the runs.jsonl of deploy/launch/thesis-test.sh (one run a
line: pass, and times.request_s, commit_s and caught_s in sim seconds from
START; the time of a catch is from the REQUEST, as in the model, where
recorded, else from the commitment; runs without a commitment are left out).
Prints CSV: t,measured (and the count on stderr).
"""

import argparse
import json
import sys


def fail(message):
    print("pass-curve: " + message, file=sys.stderr)
    sys.exit(2)


def times_of(text):
    try:
        start, step, end = (float(x) for x in text.split(":"))
    except ValueError:
        fail("--times %s: expected START:STEP:END" % text)
    if step <= 0 or end < start:
        fail("--times %s: expected STEP > 0 and END >= START" % text)
    out, k = [], 0
    while start + k * step <= end + 1e-9:
        out.append(start + k * step)
        k += 1
    return out


def catches(path, kind):
    """Seconds from commitment to catch (None: never) of every committed pass of `kind`."""
    try:
        with open(path, encoding="utf-8") as f:
            text = f.read()
    except OSError as e:
        fail("%s: %s" % (path, e))
    try:
        whole = json.loads(text)
    except ValueError:
        whole = None
    if isinstance(whole, dict):
        if "pass_runs" not in whole:
            fail("%s: a JSON object without pass_runs (expected calibrate-gspn.py --json)" % path)
        return [r["t_caught_s"] for r in whole["pass_runs"] if r.get("pass") == kind]
    out = []
    for number, line in enumerate(text.splitlines(), 1):
        if not line.strip():
            continue
        try:
            run = json.loads(line)
            times = run["times"]
            if run.get("pass") != kind or times.get("commit_s") is None:
                continue
            start = times.get("request_s")
            start = times["commit_s"] if start is None else start
            caught = times.get("caught_s")
            out.append(None if caught is None else caught - start)
        except (ValueError, AttributeError, TypeError, KeyError) as e:
            fail("%s:%d: not a thesis-test run (JSON with pass and times: commit_s, caught_s): %s"
                 % (path, number, e))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("sources", nargs="+", metavar="SOURCE")
    ap.add_argument("--pass", dest="kind", choices=["short", "long"], required=True)
    ap.add_argument("--times", default="0:0.5:40")
    args = ap.parse_args()
    grid = times_of(args.times)
    runs = []
    for path in args.sources:
        runs += catches(path, args.kind)
    print("pass-curve: %s pass: %d committed, %d caught" %
          (args.kind, len(runs), sum(1 for r in runs if r is not None)), file=sys.stderr)
    print("t,measured")
    for t in grid:
        if runs:
            print("%g,%.6g" % (t, sum(1 for r in runs if r is not None and r <= t) / len(runs)))
        else:
            print("%g,NaN" % t)


if __name__ == "__main__":
    main()
