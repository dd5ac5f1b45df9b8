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
import petri  # noqa: E402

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
    return petri.write_or_check(outputs(), args.root, os.path.join("cortex", "nets", "team"),
                                "cortex/nets/team/generate.py", args.check)

if __name__ == "__main__":
    sys.exit(main())
