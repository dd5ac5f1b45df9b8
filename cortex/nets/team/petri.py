"""A small builder for the team's Petri nets, written in PIPE2's PNML dialect.

The nets follow cortex's conventions (docs/cortex.md): places are `role.X`
(a TeamOrganizer net runs a role), `behavior.X` (a role runs a behaviour),
`action.X` (a primitive action, at any level), `macro.X`, `predicate.X` /
`predicate.NOT_X`, `GOAL_REACHED`, `GOAL_NOT_REACHED` or memories; transitions are immediate (`T<n>`),
`event.X` or `GOAL_REACHED` / `GOAL_NOT_REACHED` (with a `#n` suffix).

Predicates are read, never consumed: a guard literal "SeeBall" adds the arcs
predicate.SeeBall -> T -> predicate.SeeBall, "!SeeBall" the same with
predicate.NOT_SeeBall. Every pair holds its token on NOT_ initially (the
executor sets the pairs from the world every tick).

Layout, for PIPE2: the predicate places in a row on top, then the token flow
from left to right in columns by breadth-first distance from the initially
marked places (places and transitions alternate), ordered top-down by
discovery.
"""

import os
import sys
from xml.sax.saxutils import escape

LEVELS = ("team_organizer", "behavior_coordinator", "behavior_executor")


def role(name):
    """A place of a TeamOrganizer net that runs the role net `name`."""
    return "role." + name


def behavior(name):
    """A place of a role net that runs the behaviour net `name`."""
    return "behavior." + name


def action(name):
    """A place that runs the primitive action `name` (with its arguments)."""
    return "action." + name


def macro(name):
    return "macro." + name


class Net:
    """One net: places, transitions, arcs, and what docs/nets.md says of it."""

    def __init__(self, name, level, kind, thesis, purpose, choices=()):
        assert level in LEVELS, level
        self.name = name
        self.level = level
        self.kind = kind  # "tactic", "role", "macro", "behaviour"
        self.thesis = thesis  # where the thesis defines it, e.g. "3.2.1, table 1, A.1"
        self.purpose = purpose
        self.choices = list(choices)
        self.places = []  # [label, tokens]
        self._place_index = {}
        self.transitions = []  # dicts: label, priority, inputs, outputs, reads, inhibitors
        self._labels = set()
        self._counters = {}
        self._next_t = 1

    # ---- places -----------------------------------------------------------------
    def place(self, label, tokens=0):
        """Adds place `label` (or raises its initial tokens); returns the label."""
        if label in self._place_index:
            if tokens:
                self.places[self._place_index[label]][1] = tokens
            return label
        if label in self._labels:
            raise ValueError("%s: label %s used twice" % (self.name, label))
        self._labels.add(label)
        self._place_index[label] = len(self.places)
        self.places.append([label, tokens])
        return label

    def _literal(self, literal):
        negated = literal.startswith("!")
        name = literal[1:] if negated else literal
        self.place("predicate." + name)
        self.place("predicate.NOT_" + name, 1)
        return ("predicate.NOT_" if negated else "predicate.") + name

    # ---- transitions --------------------------------------------------------------
    def _unique(self, base):
        n = self._counters.get(base, 0) + 1
        self._counters[base] = n
        return base if n == 1 else "%s#%d" % (base, n)

    def _add(self, label, inputs, outputs, reads, inhibitors, priority):
        if label in self._labels:
            raise ValueError("%s: label %s used twice" % (self.name, label))
        self._labels.add(label)
        for p in list(inputs) + list(outputs) + list(inhibitors):
            self.place(p)
        t = dict(label=label, priority=priority, inputs=list(inputs), outputs=list(outputs),
                 reads=[self._literal(r) for r in reads], inhibitors=list(inhibitors))
        self.transitions.append(t)
        return label

    def t(self, inputs, outputs, reads=(), inhibitors=(), priority=1):
        """An immediate transition T<n> guarded by the predicate literals `reads`."""
        label = "T%d" % self._next_t
        self._next_t += 1
        return self._add(label, inputs, outputs, reads, inhibitors, priority)

    def event(self, name, inputs, outputs, priority=1):
        """event.<name>: fires when the event <name> was raised (an action sent its message)."""
        return self._add(self._unique("event." + name), inputs, outputs, (), (), priority)

    def goal(self, reached, macro_place, outputs, inputs=(), reads=(), inhibitors=(), priority=1):
        """GOAL_REACHED#n / GOAL_NOT_REACHED#n: the macro of `macro_place` ended that way."""
        base = "GOAL_REACHED" if reached else "GOAL_NOT_REACHED"
        label = "%s#%d" % (base, self._counters.get(base, 0) + 1)
        self._counters[base] = self._counters.get(base, 0) + 1
        return self._add(label, [macro_place] + list(inputs), outputs, reads, inhibitors, priority)

    # ---- vocabulary -----------------------------------------------------------------
    def predicates(self):
        out = set()
        for label, _ in self.places:
            if label.startswith("predicate.NOT_"):
                out.add(label[len("predicate.NOT_"):])
        return sorted(out)

    def _named(self, prefix):
        out = []
        for label, _ in self.places:
            if label.startswith(prefix):
                name = label[len(prefix):].split("#")[0]
                if name not in out:
                    out.append(name)
        return out

    def roles(self):
        return self._named("role.")

    def behaviours(self):
        return self._named("behavior.")

    def actions(self):
        """The primitive actions the action places run (with their arguments)."""
        return self._named("action.")

    def macros(self):
        return self._named("macro.")

    def memories(self):
        return [label for label, _ in self.places
                if "." not in label and not label.startswith("GOAL_")]

    def events(self):
        out = []
        for t in self.transitions:
            if t["label"].startswith("event."):
                name = t["label"][len("event."):].split("#")[0]
                if name not in out:
                    out.append(name)
        return out

    # ---- layout ---------------------------------------------------------------------
    def _layout(self):
        flow = {}  # node -> successors in the token flow (predicate arcs left out)
        for t in self.transitions:
            flow.setdefault(t["label"], [])
            for p in t["inputs"]:
                flow.setdefault(p, []).append(t["label"])
            for p in t["outputs"]:
                flow[t["label"]].append(p)
        column = {}
        frontier = [label for label, tokens in self.places
                    if tokens and not label.startswith("predicate.")]
        for label in frontier:
            column[label] = 0
        while frontier:
            nxt = []
            for node in frontier:
                for succ in flow.get(node, []):
                    if succ not in column:
                        column[succ] = column[node] + 1
                        nxt.append(succ)
            frontier = nxt
        # Nodes the flow from the initial marking does not reach (e.g. inhibited
        # branches): after the others, in definition order.
        last = max(column.values(), default=0) + 1
        for label, _ in self.places:
            if not label.startswith("predicate.") and label not in column:
                column[label] = last
        for t in self.transitions:
            if t["label"] not in column:
                column[t["label"]] = last + 1
        rows = {}
        positions = {}
        for node, col in column.items():
            row = rows.get(col, 0)
            rows[col] = row + 1
            positions[node] = (80 + 130 * col, 200 + 100 * row)
        predicates = [label for label, _ in self.places if label.startswith("predicate.")]
        for i, label in enumerate(predicates):
            positions[label] = (80 + 100 * i, 60)
        return positions

    # ---- PNML -----------------------------------------------------------------------
    def pnml(self, generator="cortex/nets/team/generate.py"):
        """The net as PIPE2 PNML; the header names @p generator, the script to edit."""
        positions = self._layout()
        out = ['<?xml version="1.0" encoding="UTF-8"?>',
               "<!-- Generated by %s: edit that, then rerun it. -->" % generator,
               "<pnml>", '<net id="%s" type="P/T net">' % escape(self.name),
               '<token id="Default" enabled="true" red="0" green="0" blue="0"/>']
        for label, tokens in self.places:
            x, y = positions[label]
            out += ['<place id="%s">' % escape(label),
                    '<graphics><position x="%d" y="%d"/></graphics>' % (x, y),
                    '<name><value>%s</value><graphics><offset x="-10" y="35"/></graphics></name>'
                    % escape(label),
                    "<initialMarking><value>Default,%d</value></initialMarking>" % tokens,
                    "<capacity><value>0</value></capacity>", "</place>"]
        for t in self.transitions:
            x, y = positions[t["label"]]
            out += ['<transition id="%s">' % escape(t["label"]),
                    '<graphics><position x="%d" y="%d"/></graphics>' % (x, y),
                    '<name><value>%s</value><graphics><offset x="-5" y="35"/></graphics></name>'
                    % escape(t["label"]),
                    "<orientation><value>0</value></orientation>",
                    "<rate><value>1</value></rate>", "<timed><value>false</value></timed>",
                    "<infiniteServer><value>false</value></infiniteServer>",
                    "<priority><value>%d</value></priority>" % t["priority"], "</transition>"]
        arcs = []
        for t in self.transitions:
            for p in t["inputs"]:
                arcs.append((p, t["label"], "normal"))
            for p in t["outputs"]:
                arcs.append((t["label"], p, "normal"))
            for p in t["reads"]:
                arcs.append((p, t["label"], "normal"))
                arcs.append((t["label"], p, "normal"))
            for p in t["inhibitors"]:
                arcs.append((p, t["label"], "inhibitor"))
        for i, (source, target, kind) in enumerate(arcs):
            (x0, y0), (x1, y1) = positions[source], positions[target]
            out += ['<arc id="a%d" source="%s" target="%s">' % (i, escape(source), escape(target)),
                    "<graphics/>",
                    "<inscription><value>Default,1</value><graphics/></inscription>",
                    "<tagged><value>false</value></tagged>",
                    '<arcpath id="000" x="%d" y="%d" curvePoint="false"/>' % (x0, y0),
                    '<arcpath id="001" x="%d" y="%d" curvePoint="false"/>' % (x1, y1),
                    '<type value="%s"/>' % kind, "</arc>"]
        out += ["</net>", "</pnml>", ""]
        return "\n".join(out)


def write_or_check(files, root, folder, generator, check):
    """The end of a net generator: `files` (path relative to `root` -> text)
    written, or with `check` compared with the files on disk. A .pnml file in
    `folder` (relative to `root`) that is not generated any more is removed,
    or reported. Returns the exit code (1: --check found a difference)."""
    here = os.path.join(root, folder)
    stale = sorted(os.path.join(folder, f) for f in os.listdir(here)
                   if f.endswith(".pnml") and os.path.join(folder, f) not in files)
    name = os.path.basename(generator)
    if check:
        bad = []
        for rel, text in sorted(files.items()):
            try:
                with open(os.path.join(root, rel), encoding="utf-8") as f:
                    if f.read() != text:
                        bad.append(rel + " differs")
            except FileNotFoundError:
                bad.append(rel + " is missing")
        bad += [rel + " is not generated" for rel in stale]
        for line in bad:
            print("%s --check: %s" % (name, line), file=sys.stderr)
        if bad:
            print("%s --check: rerun python3 %s" % (name, generator), file=sys.stderr)
            return 1
        print("%s --check: %d files up to date" % (name, len(files)))
        return 0
    for rel in stale:
        os.remove(os.path.join(root, rel))
    for rel, text in files.items():
        path = os.path.join(root, rel)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)
    print("%s: wrote %d files" % (name, len(files)))
    return 0
