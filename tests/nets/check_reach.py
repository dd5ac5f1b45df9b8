#!/usr/bin/env python3
"""Runs `pnet reach --open-predicates --json` on one team net and checks the
verdict of issue 5: safe, complete, no dead transition, no place never marked,
and no deadlock but the documented ones (docs/nets.md, "Exceptions to the
reachability checks"):
  - a macro ends in its GOAL_REACHED / GOAL_NOT_REACHED place, where nothing is
    enabled by design: every deadlock must mark a goal place (team_nets_test
    closes the macros and proves there is no other);
  - BehaviorStop and BehaviorHalt (one place, no transition) and the one-shot
    Send behaviours rest in their last place.
Usage: check_reach.py PNET NET.pnml"""
import json
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

pnet, net = sys.argv[1], sys.argv[2]
name = os.path.splitext(os.path.basename(net))[0]
out = subprocess.run([pnet, "reach", net, "--open-predicates", "--json"],
                     capture_output=True, text=True)
if out.returncode != 0:
    sys.exit(f"{net}: pnet reach failed ({out.returncode}): {out.stderr.strip()}")
r = json.loads(out.stdout)
errors = []
if not r["safe"]:
    errors.append(f"not safe (max {r['max_tokens_in_place']} tokens in a place)")
if not r["complete"]:
    errors.append("exploration incomplete")
if r["dead_transitions"]:
    errors.append(f"dead transitions: {r['dead_transitions']}")
if r["never_marked_places"]:
    errors.append(f"places never marked: {r['never_marked_places']}")
one_shot = name in ("BehaviorStop", "BehaviorHalt", "BehaviorAbandonCommitment") or \
    name.startswith("BehaviorSend")
# A macro has goal *places* (its parents have GOAL_* transitions).
places = ET.parse(net).getroot().iter()
is_macro = any(e.tag.split("}")[-1] == "place" and e.get("id", "").startswith("GOAL_") or
               (e.tag.split("}")[-1] == "place" and any(
                   (v.text or "").strip().startswith("GOAL_")
                   for n in e if n.tag.split("}")[-1] == "name" for v in n))
               for e in places)
deadlocks = r["deadlocks"]
if deadlocks["count"] and not one_shot:
    if not is_macro:
        errors.append(f"{deadlocks['count']} deadlocks, e.g. {deadlocks['examples'][0]}")
    for m in deadlocks["examples"]:
        if not any(p.startswith("GOAL_") for p in m):
            errors.append(f"a deadlock outside the goal places: {m}")
if errors:
    sys.exit(f"{net}: " + "; ".join(errors))
print(f"{name}: {r['states']} states, safe, {deadlocks['count']} deadlocks "
      f"({'goal places' if is_macro else 'resting place' if one_shot else 'none'}), "
      "no dead transition, every place marked")
