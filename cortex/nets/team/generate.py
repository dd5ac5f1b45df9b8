#!/usr/bin/env python3
"""Writes the team's Petri nets (thesis chapter 3, Appendix A, rebuilt from its
prose and tables) as PIPE2 PNML files beside this script, and docs/nets.md.

    python3 cortex/nets/team/generate.py           # rewrite the files
    python3 cortex/nets/team/generate.py --check   # exit 1 if a file differs

The nets are built in nets_coordinator.py (TeamOrganizer, BehaviorCoordinator)
and nets_executor.py (BehaviorExecutor); nets_doc.py holds the prose of
docs/nets.md that is not about one net. The test `team_nets_generated` runs
--check, so the committed files cannot drift from this generator.
"""

import argparse
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import nets_coordinator  # noqa: E402
import nets_doc  # noqa: E402
import nets_executor  # noqa: E402

ROOT = os.path.normpath(os.path.join(HERE, "..", "..", ".."))


def all_nets():
    nets = nets_coordinator.all_nets() + nets_executor.all_nets()
    names = [n.name for n in nets]
    assert len(names) == len(set(names)), "a net is defined twice"
    return nets


def outputs():
    """Every generated file: path relative to the repository -> text."""
    nets = all_nets()
    files = {}
    for net in nets:
        files[os.path.join("cortex", "nets", "team", net.name + ".pnml")] = net.pnml()
    files[os.path.join("docs", "nets.md")] = nets_doc.document(nets)
    return files


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--check", action="store_true",
                        help="compare with the files on disk instead of writing them")
    parser.add_argument("--root", default=ROOT, help="repository root (default: %(default)s)")
    args = parser.parse_args()
    files = outputs()
    team_dir = os.path.join(args.root, "cortex", "nets", "team")
    stale = sorted(f for f in os.listdir(team_dir)
                   if f.endswith(".pnml")
                   and os.path.join("cortex", "nets", "team", f) not in files)
    if args.check:
        bad = []
        for rel, text in sorted(files.items()):
            path = os.path.join(args.root, rel)
            try:
                with open(path, encoding="utf-8") as f:
                    if f.read() != text:
                        bad.append(rel + " differs")
            except FileNotFoundError:
                bad.append(rel + " is missing")
        bad += [os.path.join("cortex", "nets", "team", f) + " is not generated" for f in stale]
        for line in bad:
            print("generate.py --check: " + line, file=sys.stderr)
        if bad:
            print("generate.py --check: rerun python3 cortex/nets/team/generate.py",
                  file=sys.stderr)
            return 1
        print("generate.py --check: %d files up to date" % len(files))
        return 0
    for f in stale:
        os.remove(os.path.join(team_dir, f))
    for rel, text in files.items():
        path = os.path.join(args.root, rel)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)
    print("generate.py: wrote %d files" % len(files))
    return 0


if __name__ == "__main__":
    sys.exit(main())
