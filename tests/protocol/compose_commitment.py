#!/usr/bin/env python3
"""Composes the static-pass commitment nets the robots of a set piece run
(R1 the taker and R2 the receiver; with --receivers 2 also R3, the fallback
receiver of the pass of three robots), with the channels and the robots'
wisdom state between them, into one plain P/T net, explores it with `pnet
reach` and checks the protocol's properties (docs/protocol-model-check.md).

Read, not copied: the PNML files of cortex/nets/team/ (TakeFoul, ReceiveFoul,
the two establishment macros, CommitmentBreakingBC, BehaviorFoulTaker,
BehaviorFoulReceiver and the one-shot Send behaviours). What the nets read
(predicates) and what their actions do (messages, flags) is modelled here
after wisdom/src/commitment.cpp, predicates_commitment.cpp,
predicates_set_pieces.cpp and world_model.cpp.

Two compositions (one PNML each, written to --out):
  lossy   every message may be delivered (in any order, after any delay) or
          lost, WorldInfo may go stale, every timer may expire once started,
          and the world (referee, ball) may stop doing anything at any
          moment; checks (a) no deadlock but the designed ends and (b) no
          one-sided relational behaviour once all timers have fired;
  noloss  nothing is lost and timeouts do not fire (a message takes less than
          any timeout), the request window and the referee still act at any
          moment; checks (a) again and (c) the robots of the attempt agree on
          the outcome.
--reduce (the default with --receivers 2) composes with reductions that keep
every verdict; --lossy-receivers, --stale, --timely, --fifo, --no-stop,
--losses, --total-losses and --lossy-kinds bound the lossy composition (the
JSON line's "bounds" says which were used).

Prints one JSON line; exits 1 when a property fails, 2 on errors.
Standard library only.
"""

import argparse
import collections
import itertools
import json
import os
import re
import subprocess
import sys
import time
import xml.etree.ElementTree as ET
from xml.sax.saxutils import escape

# ---------------------------------------------------------------- PNML (PIPE2) in


class Net:
    """A net as read: places (label -> tokens), transitions (label -> dict)."""

    def __init__(self, name):
        self.name = name
        self.places = collections.OrderedDict()
        self.transitions = collections.OrderedDict()


def read_pnml(path, name):
    root = ET.parse(path).getroot()
    net_el = root.find("net")
    label = {}
    net = Net(name)
    for p in net_el.findall("place"):
        pid = p.get("id")
        nm = p.find("name/value")
        label[pid] = nm.text if nm is not None else pid
        mark = p.find("initialMarking/value")
        tokens = int(mark.text.split(",")[-1]) if mark is not None else 0
        net.places[label[pid]] = tokens
    for t in net_el.findall("transition"):
        tid = t.get("id")
        nm = t.find("name/value")
        label[tid] = nm.text if nm is not None else tid
        prio = t.find("priority/value")
        net.transitions[label[tid]] = dict(label=label[tid],
                                           priority=int(prio.text) if prio is not None else 1,
                                           inputs=[], outputs=[], reads=[], inhibitors=[])
    pins, pouts = collections.defaultdict(list), collections.defaultdict(list)
    for a in net_el.findall("arc"):
        src, dst = label[a.get("source")], label[a.get("target")]
        kind = a.find("type")
        inhibitor = kind is not None and kind.get("value") == "inhibitor"
        w = a.find("inscription/value")
        assert w is None or int(w.text.split(",")[-1]) == 1, (path, "arc weight")
        if src in net.places:
            (net.transitions[dst]["inhibitors"] if inhibitor else pins[dst]).append(src)
        else:
            pouts[src].append(dst)
    for t in net.transitions.values():
        ins, outs = pins[t["label"]], pouts[t["label"]]
        for p in ins:
            if p.startswith("predicate."):
                assert p in outs, (path, t["label"], "predicate places are read-only")
                lit = p[len("predicate."):]
                t["reads"].append("!" + lit[4:] if lit.startswith("NOT_") else lit)
            else:
                t["inputs"].append(p)
        t["outputs"] = [p for p in outs if not p.startswith("predicate.")]
        assert not t["inhibitors"], (path, t["label"], "inhibitors are not composed")
        # One robot's nets are state machines: one token moves.
        assert len(t["inputs"]) == 1 and len(t["outputs"]) == 1, (path, t["label"])
    marked = [p for p, k in net.places.items() if k and not p.startswith("predicate.")]
    assert len(marked) == 1, (path, marked)
    net.initial = marked[0]
    return net


# ---------------------------------------------------------------- the team


class Team:
    """Who is composed: R1, the taker, and its receivers, R2 (today's pass of
    two robots) or R2 and R3 (the static pass with a fallback receiver, issue
    16: R1 confirms both, the first it chooses is the pass target). R1 is the
    hub: a receiver exchanges messages and WorldInfo with R1 only."""

    def __init__(self, receivers, symmetric=False):
        assert receivers in (1, 2), receivers
        self.n = receivers
        # R2 and R3 run the same nets and are treated alike: symmetric, R1
        # makes R2 the target when both accepted (every run with R3 as the
        # target is one of these with the receivers' names swapped).
        self.symmetric = symmetric and receivers > 1
        self.receivers = list(range(2, 2 + receivers))
        self.robots = [1] + self.receivers
        self.w_comps = ["W%d" % r for r in self.robots]

    def peers(self, robot):
        return self.receivers if robot == 1 else [1]

    def view(self, robot, of):
        """The component: @p robot's view of @p of's WorldInfo."""
        if robot != 1:
            return "V%d" % robot
        return "V1" if self.n == 1 else "V1%d" % of

    def views(self, robot):
        return [self.view(robot, j) for j in self.peers(robot)]

    def channels(self):
        """(sender, addressee, kinds in the order the sender sends them). R1
        sends REJECT to an acceptor that is no partner: with two receivers, to
        the one whose ACCEPT came after R1 chose; and to any whose ACCEPT came
        after R1's attempt was over."""
        out = []
        for j in self.receivers:
            out.append((1, j, ["REQUEST", "CONFIRM", "REJECT", "COMMITTED", "STOPPED"]))
            out.append((j, 1, ["ACCEPT", "COMMITTED", "STOPPED"]))
        return out


# ---------------------------------------------------------------- wisdom, abstracted

# One robot's Commitment (wisdom/src/commitment.cpp) for the single attempt of
# this composition: R1 (the taker) requests, each receiver accepts. A
# receiver's state (W):
W = collections.namedtuple("W", "role partner acceptor sent_committed partner_committed "
                                "partner_stopped confirm reject pending ready")
W0 = W("none", False, False, False, False, False, False, False, False, False)
# R1's (T), with N partners: acc<j> (j's ACCEPT came while R1 was choosing),
# partners (the receivers R1 confirmed, in the order it chose them: "", "2",
# "3", "23", "32"), target (the index in partners of the pass target,
# partner(): 0, or 1 after PassToFallbackReceiver), com<j> (j's COMMITTED came;
# partner_committed() is all of them), sent_committed, partner_stopped.
T = collections.namedtuple("T", "role acc2 acc3 partners target com2 com3 sent_committed "
                                "partner_stopped")
T0 = T("none", False, False, "", 0, False, False, False, False)


def w_reset(w):
    """Commitment::Reset: the attempt is over (the pending map is kept)."""
    return T0 if is_taker(w) else W0._replace(pending=w.pending)


def active(w):
    return w.role != "none"


def partners(t):
    return [int(x) for x in t.partners]


def acceptors(t):
    return [j for j in (2, 3) if getattr(t, "acc%d" % j)]


def target(t):
    """Commitment::partner() of R1: the pass target, None before R1 chose."""
    return partners(t)[t.target] if t.partners else None


def fallback(t):
    """Commitment::fallback(): the first partner that is not the target."""
    others = [p for p in partners(t) if p != target(t)] if active(t) else []
    return others[0] if others else None


def partner_committed(w):
    """Commitment::partner_committed(): R1, every partner's COMMITTED came."""
    if is_taker(w):
        return bool(w.partners) and all(getattr(w, "com%d" % j) for j in partners(w))
    return w.partner_committed


def phase(w):
    if not active(w):
        return "Idle"
    if w.partner_stopped:
        return "PartnerStopped"
    if w.role == "acc" and w.reject:
        return "Rejected"
    if w.sent_committed and partner_committed(w):
        return "Committed"
    if w.role == "req":
        if not w.partners:
            return "Requesting"
        return "MustCommit" if partner_committed(w) else "AwaitingCommitted"
    if w.sent_committed:
        return "AwaitingCommitted"
    return "MustCommit" if w.confirm or w.partner_committed else "Accepted"


def receive(robot, w, kind, sender, relay=True):
    """Commitment::Receive of @p sender's message @p kind: (w', messages sent
    in it, as (addressee, kind))."""
    if robot == 1:  # R1, from a receiver (an acceptor, then maybe its partner)
        if not active(w):
            # An ACCEPT of the attempt that is over (the composition's only
            # one): told no at once.
            return w, ([(sender, "REJECT")] if kind == "ACCEPT" else [])
        mine = sender in partners(w)
        if kind == "ACCEPT":
            if w.role != "req":
                return w, []
            if not w.partners:
                return w._replace(**{"acc%d" % sender: True}), []
            return w, ([] if mine else [(sender, "REJECT")])  # too late: partners chosen
        if kind == "COMMITTED":
            return (w._replace(**{"com%d" % sender: True}) if mine else w), []
        if kind == "STOPPED":
            if mine:  # Commitment::StopFrom: the others are told at once
                if w.partner_stopped:
                    return w, []
                relayed = [(p, "STOPPED") for p in partners(w) if p != sender] if relay else []
                return w._replace(partner_stopped=True), relayed
            if w.role == "req" and not w.partners:
                return w._replace(**{"acc%d" % sender: False}), []
            return w, []
        raise ValueError(kind)
    # A receiver, from R1 (its requester)
    if kind == "REQUEST":
        return (w if active(w) else w._replace(pending=True)), []
    if kind == "STOPPED":
        w = w._replace(pending=False)
        return (w._replace(partner_stopped=True) if active(w) else w), []
    if not (active(w) and w.role == "acc"):
        return w, []
    if kind == "CONFIRM":
        return w._replace(confirm=True), []
    if kind == "REJECT":
        return w._replace(reject=True), []
    if kind == "COMMITTED":
        return w._replace(partner_committed=True), []
    raise ValueError(kind)


def act(team, robot, w, action):
    """A team action (services/robot/src/team_actions.cpp): the list of its
    possible outcomes (ok, w', messages as (addressee, kind)); more than one
    when R1 chooses among its acceptors (ChoosePartners: nearest the ball
    first, any order here)."""
    fail = [(False, w, [])]
    if robot == 1:
        if action == "SendStaticPassRequest":
            return [(True, T0._replace(role="req"), [(j, "REQUEST") for j in team.receivers])]
        if action == "SendConfirm":
            if w.role != "req" or w.partners or not acceptors(w):
                return fail
            out = []
            orders = ([tuple(acceptors(w))] if team.symmetric else
                      itertools.permutations(acceptors(w)))
            for order in orders:
                chosen = order[:team.n]
                out.append((True, w._replace(partners="".join(map(str, chosen)), target=0),
                            [(p, "CONFIRM") for p in chosen] +
                            [(o, "REJECT") for o in acceptors(w) if o not in chosen]))
            return out
        if action == "PassToFallbackReceiver":
            f = fallback(w)  # ChooseTarget(fallback()), nothing is sent
            return fail if f is None else [(True, w._replace(target=partners(w).index(f)), [])]
        if action == "SendCommitted":
            # Always after CONFIRM in a static pass (R1 choosing its partner
            # here is the dynamic pass).
            if not active(w) or not w.partners:
                return fail
            return [(True, w._replace(sent_committed=True),
                     [(p, "COMMITTED") for p in partners(w)])]
        if action == "SendStopped":
            if not active(w):
                return [(True, w, [])]
            return [(True, T0, [(p, "STOPPED") for p in (partners(w) or team.receivers)])]
        if action == "AbandonCommitment":
            return [(True, T0, [])]
        if action == "SendFoulTaken":
            return [(True, w, [])]  # the flag is K1
        raise ValueError(action)
    if action == "SendStaticPassAccept":
        if not w.pending:
            return fail
        return [(True, W0._replace(role="acc", partner=True), [(1, "ACCEPT")])]
    if action == "SendCommitted":
        if not active(w):
            return fail
        return [(True, w._replace(sent_committed=True), [(1, "COMMITTED")])]
    if action == "SendStopped":
        return [(True, w_reset(w), [(1, "STOPPED")])] if active(w) else [(True, w, [])]
    if action == "AbandonCommitment":
        return [(True, (w_reset(w) if active(w) else w), [])]
    if action == "SendReady2Receive":
        return [(True, w._replace(ready=True), [])]
    if action == "SendFoulTaken":
        return [(True, w, [])]  # not read by R1
    raise ValueError(action)


TEAM_ACTIONS = {"SendStaticPassRequest", "SendStaticPassAccept", "SendConfirm",
                "SendCommitted", "SendStopped", "AbandonCommitment", "SendReady2Receive",
                "SendFoulTaken", "PassToFallbackReceiver"}
TAKER_ACTIONS = TEAM_ACTIONS - {"SendStaticPassAccept", "SendReady2Receive"}
RECEIVER_ACTIONS = TEAM_ACTIONS - {"SendStaticPassRequest", "SendConfirm",
                                   "PassToFallbackReceiver"}


def robot_actions(robot):
    return TAKER_ACTIONS if robot == 1 else RECEIVER_ACTIONS


# The event a primitive team action raises when it succeeds (the Send actions:
# <A without Send>Sent; services/robot/src/team_actions.cpp).
ACTION_EVENTS = {"PassToFallbackReceiver": "FallbackReceiverChosen"}
# Steps that restart the protocol timer (Commitment::last_step_). SendStopped
# and Abandon restart it too, but no predicate reads it once the attempt is over.
# The phases whose predicates read the timer: RequestTimeExpired,
# ConfirmTimeExpired, CommittedTimeExpired.
TIMED_PHASES = ("Requesting", "Accepted", "AwaitingCommitted")
TIMER_ACTIONS = {"SendStaticPassRequest", "SendStaticPassAccept", "SendConfirm",
                 "SendCommitted"}


def w_states(team, robot):
    """Every W (T for R1) the robot's operations reach from W0 (T0)."""
    ops = [lambda w, a=a: [o[1] for o in act(team, robot, w, a)]
           for a in sorted(robot_actions(robot))]
    for sender, to, kinds in team.channels():
        if to == robot:
            ops += [lambda w, k=k, s=sender: [receive(robot, w, k, s)[0]] for k in kinds]
    if robot != 1:
        ops.append(lambda w: [w._replace(pending=False)])  # the request's lifetime
        ops.append(lambda w: [note_partner_committed(w)])
    start = T0 if robot == 1 else W0
    seen, todo = {start}, [start]
    while todo:
        w = todo.pop()
        for op in ops:
            for n in op(w):
                if n not in seen:
                    seen.add(n)
                    todo.append(n)
    return sorted(seen, key=w_name)


def note_partner_committed(w):
    """Commitment::NotePartnerCommittedFlag (a receiver sees R1's Committed flag)."""
    if w.role != "acc" or not w.sent_committed or w.partner_committed or w.partner_stopped:
        return w
    return w._replace(partner_committed=True)


def w_name(w):
    flags = ["%s=%s" % (f, getattr(w, f)) if f in ("partners", "target") else f
             for f in w._fields[1:] if getattr(w, f)]
    return w.role + ("+" + "+".join(flags) if flags else "")


def committed_flag(w):
    """SyncFlag::kCommitted in the robot's WorldInfo (OwnSyncFlags)."""
    return active(w) and w.sent_committed


# ---------------------------------------------------------------- the world's components
#
# Every component holds one token in the place of its value. A robot's view
# of a peer's WorldInfo: c = the peer's Committed flag in the latest sample
# received since this robot is committed ("none": none yet, "absent": the peer
# went stale), flag = Ready2Receive (R1's view of a receiver) or FoulTaken (a
# receiver's view of R1, latched for the set piece), stale = the one outage used.

# The lanes of BehaviorFoulTaker's choice. One receiver: FoulPassLaneClear's
# lane. Two: "<target's lane>/<the other partner's lane>" (FoulPassLaneClear,
# FallbackPassLaneClear), swapped when the pass turns to the fallback.
LANES = {1: ["clear", "blocked"],
         2: ["clear/clear", "clear/blocked", "blocked/clear", "blocked/blocked"]}


def components(team, mode, opts):
    comps = collections.OrderedDict()
    for r in team.robots:
        comps["W%d" % r] = w_states(team, r)
    for r in team.robots:
        comps["S%d" % r] = ["fresh", "expired"]
    comps["REF"] = ["announced", "started", "expiring", "stopped"]
    views = [(c, f, s) for c in ("none", "0", "1", "absent") for f in (0, 1) for s in (0, 1)]
    for r in team.robots:
        for v in team.views(r):
            comps[v] = views
    comps["K1"] = [0, 1]
    comps["BALL"] = ["spot", "held", "kicked"]
    comps["LANE"] = LANES[team.n]
    if mode == "lossy":
        if opts.losses is not None:
            for sender, to, _ in team.channels():
                if faulty(mode, opts, max(sender, to)):
                    comps["LOST:R%d>R%d" % (sender, to)] = list(range(opts.losses + 1))
        if opts.total_losses is not None:
            comps["LOST:all"] = list(range(opts.total_losses + 1))
        comps["WORLD"] = ["live", "frozen"]
    return comps


def faulty(mode, opts, j):
    """Whether receiver @p j's pair (its channels with R1, its timers, its
    WorldInfo) may fail: in the lossy composition, all or --lossy-receivers."""
    return mode == "lossy" and (opts.lossy_receivers is None or j in opts.lossy_receivers)


def initial(team, comp):
    if comp == "W1":
        return T0
    if comp in team.w_comps:
        return W0
    if comp.startswith("V"):
        return ("none", 0, 0)
    if comp.startswith("S"):
        return "fresh"
    if comp.startswith("LOST:"):
        return 0
    return {"REF": "announced", "K1": 0, "BALL": "spot", "WORLD": "live",
            "LANE": LANES[team.n][0]}[comp]


class Fields:
    """The places of the components: one per value of each field. A robot's W
    is split into its fields (role, partner, ...; those constant over every W
    the robot reaches are left out), a view V into c, flag and stale; so a
    transition reads only the fields its outcome depends on."""

    def __init__(self, team, comps):
        self.comps = comps
        self.w_fields = {}
        for comp in team.w_comps:
            self.w_fields[comp] = [f for f in comps[comp][0]._fields
                                   if len({getattr(w, f) for w in comps[comp]}) > 1]
        self.owner = {f: comp for comp, values in comps.items() for v in values
                      for f, _ in self.of(comp, v)}

    def of(self, comp, v):
        if comp in self.w_fields:
            return [("%s.%s" % (comp, f), getattr(v, f)) for f in self.w_fields[comp]]
        if comp.startswith("V"):
            return [(comp + ".c", v[0]),
                    (comp + (".ready" if comp.startswith("V1") else ".foultaken"), v[1]),
                    (comp + ".stale", v[2])]
        return [(comp, v)]

    def consistent(self, field, values):
        """The values of @p field in the states of its component that agree
        with the partial valuation @p values."""
        comp = self.owner[field]
        out = []
        for v in self.comps[comp]:
            fs = dict(self.of(comp, v))
            if all(values.get(f, x) == x for f, x in fs.items()) and fs[field] not in out:
                out.append(fs[field])
        return out

    def domains(self):
        out = collections.OrderedDict()
        for comp, values in self.comps.items():
            for v in values:
                for f, x in self.of(comp, v):
                    out.setdefault(f, [])
                    if x not in out[f]:
                        out[f].append(x)
        return out


class Need(Exception):
    """A partial valuation lacks the value of this field (see Composer.valuate)."""

    def __init__(self, field):
        Exception.__init__(self, field)
        self.field = field


class Valuation:
    """A partial valuation of the components' fields, as an env: env[comp]
    is the value of a simple component, or a Lazy one for a W or view. Reading
    a field that has no value yet raises Need."""

    def __init__(self, fields, groups, values):
        self.fields, self.groups, self.values = fields, groups, values
        self.env = Env(self)

    def field(self, name):
        if name not in self.values:
            raise Need(name)
        return self.values[name]

    def component(self, comp):
        assert comp in self.groups, ("reads a component it did not declare", comp)
        if comp in self.fields.w_fields or comp.startswith("V"):
            return Lazy(self, comp)
        return self.field(comp)


class Env(dict):
    def __init__(self, valuation):
        dict.__init__(self)
        self.valuation = valuation

    def __getitem__(self, comp):
        return self.valuation.component(comp)

    def get(self, comp, default=None):
        return self.valuation.component(comp) if comp in self.valuation.groups else default


class Lazy:
    """The value of a robot's W (its fields as attributes, _replace) or of a
    view (c, flag, stale by index) in a partial valuation; over: the fields
    an operation set (the rest are read from the valuation)."""
    __slots__ = ("_v", "_comp", "_over")

    def __init__(self, valuation, comp, over=None):
        self._v, self._comp, self._over = valuation, comp, dict(over or {})

    def __getattr__(self, f):
        if f in self._over:
            return self._over[f]
        fields = self._v.fields
        if f in fields.w_fields[self._comp]:
            return self._v.field("%s.%s" % (self._comp, f))
        return getattr(fields.comps[self._comp][0], f)  # the same in every state

    def __getitem__(self, i):
        return self._v.field(self._v.fields.of(self._comp, ("", "", ""))[i][0])

    def _replace(self, **over):
        return Lazy(self._v, self._comp, dict(self._over, **over))

    def changes(self):
        """(field, new value) of what was set."""
        if self._comp in self._v.fields.w_fields:
            return [("%s.%s" % (self._comp, f), x) for f, x in self._over.items()
                    if f in self._v.fields.w_fields[self._comp]]
        assert not self._over
        return []


def is_taker(w):
    return isinstance(w, T) or (isinstance(w, Lazy) and w._comp == "W1")


def fplace(field, value):
    if value is True or value is False:
        value = int(value)
    return "%s=%s" % (field, value)


# ---------------------------------------------------------------- predicates

CONSTANT = {"OurPenalty": False, "PenaltyTaken": False,
            "OnlyRobotRunning": False, "IsAtTakeFoulPosition": True,
            "IsAtReceiveFoulPosition": True}


def pred_deps(team, robot, name):
    w, s = "W%d" % robot, "S%d" % robot
    vs = set(team.views(robot))
    table = {
        "GameIsStarted": {"REF"}, "GameIsStopped": {"REF"}, "FoulTimeExpiring": {"REF"},
        "HasBall": {"BALL"}, "FoulPassLaneClear": {"LANE"},
        # Without a second partner there is no fallback: false.
        "FallbackPassLaneClear": {w, "LANE"} | vs if team.n > 1 else set(),
        "OurFoulTaken": {"K1", "REF"} if robot == 1 else {team.view(robot, 1), "REF"},
        "Ready2ReceiveFoul": {w} | vs,
        "AcceptReceived": {w}, "RequestTimeExpired": {w, s, "REF"}, "CommittedReceived": {w},
        "CommittedTimeExpired": {w, s}, "ConfirmReceived": {w}, "RejectReceived": {w},
        "ConfirmTimeExpired": {w, s}, "StaticPassRequest": {w},
        "PartnerStoppedCommitment": {w}, "NotCommittedPartner": {w} | vs,
        "StopFoulCommitment": {w, "REF"} | vs,
        "EndCommitmentMe": {w, "REF", "K1"} | vs if robot == 1 else {w, "REF"} | vs,
    }
    if name in CONSTANT:
        return set()
    return table[name]


def partner_views(team, robot, w):
    """The views NotCommittedPartner reads: R1's of each partner."""
    if robot != 1:
        return [team.view(robot, 1)]
    return [team.view(1, p) for p in partners(w)]


def pred(team, robot, name, env):
    if name in CONSTANT:
        return CONSTANT[name]
    w = env.get("W%d" % robot)  # lazily read (Valuation): only the fields used
    if name == "GameIsStarted":
        return env["REF"] in ("started", "expiring")
    if name == "GameIsStopped":
        return env["REF"] == "stopped"
    if name == "FoulTimeExpiring":
        return env["REF"] == "expiring"
    if name == "HasBall":
        return env["BALL"] == "held"
    if name == "FoulPassLaneClear":  # the lane to partner(), the target
        return env["LANE"].split("/")[0] == "clear"
    if name == "FallbackPassLaneClear":
        # A second partner that raised Ready2Receive in this attempt, fresh
        # (a stale view shows no flag), its lane clear.
        f = fallback(w) if team.n > 1 else None
        return (f is not None and env[team.view(1, f)][1] == 1 and
                env["LANE"].split("/")[1] == "clear")
    if name == "OurFoulTaken":  # the set piece is over after a STOP
        if env["REF"] == "stopped":
            return False
        return env["K1"] == 1 if robot == 1 else env[team.view(robot, 1)][1] == 1
    if name == "Ready2ReceiveFoul":  # PartnerFlag: partner() (R1: the target)
        if not active(w):
            return False
        if robot == 1:
            return target(w) is not None and env[team.view(1, target(w))][1] == 1
        return env[team.view(robot, 1)][1] == 1
    if name == "AcceptReceived":
        return phase(w) == "Requesting" and bool(acceptors(w))
    if name == "RequestTimeExpired":
        return phase(w) == "Requesting" and (env["S%d" % robot] == "expired" or
                                              env["REF"] in ("started", "expiring"))
    if name == "CommittedReceived":
        return active(w) and partner_committed(w)
    if name == "CommittedTimeExpired":
        return phase(w) == "AwaitingCommitted" and env["S%d" % robot] == "expired"
    if name == "ConfirmReceived":
        return w.role == "acc" and w.confirm
    if name == "RejectReceived":
        return w.role == "acc" and w.reject
    if name == "ConfirmTimeExpired":
        return phase(w) == "Accepted" and env["S%d" % robot] == "expired"
    if name == "StaticPassRequest":
        return not active(w) and w.pending
    if name == "PartnerStoppedCommitment":
        return active(w) and w.partner_stopped
    if name == "NotCommittedPartner":
        if not active(w):
            return False
        return w.partner_stopped or (phase(w) == "Committed" and any(
            env[v][0] in ("0", "absent") for v in partner_views(team, robot, w)))
    if name == "StopFoulCommitment":
        # GameIsStopped or FoulTimeExpiring; a STOP also begins a new episode
        # (RefereeChangedSinceAttempt).
        return (env["REF"] in ("expiring", "stopped") or
                pred(team, robot, "NotCommittedPartner", env) or
                pred(team, robot, "PartnerStoppedCommitment", env))
    if name == "EndCommitmentMe":
        if phase(w) != "Committed" and not w.partner_stopped:
            return False
        return (pred(team, robot, "OurFoulTaken", env) or
                pred(team, robot, "StopFoulCommitment", env))
    raise KeyError(name)


def literal(team, robot, lit, env):
    return (not pred(team, robot, lit[1:], env) if lit.startswith("!")
            else pred(team, robot, lit, env))


# ---------------------------------------------------------------- the robots' nets, flattened

SEND_BEHAVIOURS = {}  # behaviour -> (primitive action, event), read from its PNML
RELATIONAL = {"BehaviorFoulTaker", "BehaviorFoulReceiver"}  # flattened (executor level)


def natural_key(label):
    return [(0, int(x), "") if x.isdigit() else (1, 0, x) for x in re.split(r"(\d+)", label) if x]


class Instance:
    """One running net of a robot: its places are `robot/path:label`."""

    def __init__(self, robot, path, net, parent=None, link=None):
        self.robot, self.path, self.net = robot, path, net
        self.parent, self.link = parent, link  # the parent's place that runs this net
        # Only its own transitions move the token (no ancestor takes it: every
        # link up to the root is a macro, left only by its GOAL_* places).
        self.pinned = parent is None or (parent.pinned and link.startswith("macro."))
        self.children = {}  # place label -> Instance
        self.actions = {}  # place label -> team action run there

    def p(self, label):
        return "R%d/%s:%s" % (self.robot, self.path, label)


def load(nets_dir, name, cache, dropped):
    if name not in cache:
        net = read_pnml(os.path.join(nets_dir, name + ".pnml"), name)
        for label in dropped.get(name, ()):
            del net.transitions[label]
        cache[name] = net
    return cache[name]


def one_shot(nets_dir, behaviour, cache, dropped):
    """A one-shot Send behaviour: action.<A> marked, event.<E> to Sent, nothing else."""
    net = load(nets_dir, behaviour, cache, dropped)
    (t,) = net.transitions.values()
    assert net.places.get("Sent") == 0 and t["outputs"] == ["Sent"], behaviour
    assert t["label"].startswith("event.") and not t["reads"], behaviour
    src = t["inputs"][0]
    assert src == net.initial and src.startswith("action."), behaviour
    return src[len("action."):], t["label"][len("event."):]


def instantiate(robot, path, name, nets_dir, cache, dropped, parent=None, link=None):
    net = load(nets_dir, name, cache, dropped)
    inst = Instance(robot, path, net, parent, link)
    for label in net.places:
        if label.startswith("macro."):
            child = label[len("macro."):].split("#")[0]
            inst.children[label] = instantiate(robot, path + "/" + label[len("macro."):], child,
                                               nets_dir, cache, dropped, inst, label)
        elif label.startswith(("behavior.", "action.")):  # a behaviour net, a primitive action
            run = label.split(".", 1)[1]
            what = run.split("(")[0].split("#")[0]
            if what in RELATIONAL:
                inst.children[label] = instantiate(robot, path + "/" + run,
                                                   what, nets_dir, cache, dropped, inst, label)
            elif what.startswith("BehaviorSend") or what == "BehaviorAbandonCommitment":
                inst.actions[label] = one_shot(nets_dir, what, cache, dropped)[0]
            elif what in TEAM_ACTIONS:
                inst.actions[label] = what
    return inst


def entered(inst, label):
    """Places marked when @p label gets the token: it and the initial places below."""
    out = [(inst, label)]
    if label in inst.children:
        child = inst.children[label]
        out += entered(child, child.net.initial)
    return out


def leaving(inst, label):
    """Ways the token can sit below @p label: lists of (instance, place) to consume."""
    if label in inst.children:
        child = inst.children[label]
        if label.startswith("macro."):
            return None  # left only by its GOAL_* transitions
        out = []
        for q in child.net.places:
            if q.startswith("predicate."):
                continue
            for below in leaving(child, q):
                out.append([(child, q)] + below)
        return out
    if label in inst.actions:
        return [[(inst, label + "~ok")], [(inst, label + "~failed")]]
    return [[]]


class Composer:
    def __init__(self, team, mode, comps, opts):
        self.team = team
        self.mode = mode
        self.comps = comps
        self.opts = opts
        self.fields = Fields(team, comps)
        self.inhibitors = {}  # transition index -> places
        self.places = collections.OrderedDict()  # name -> initial tokens
        self.transitions = []  # (name, inputs, outputs) with read arcs as both
        self.unfired = []  # net transitions no valuation enables (abstracted away)
        self.copy_of = {}  # composed transition -> the net transition it copies

    def place(self, name, tokens=0):
        if name not in self.places:
            self.places[name] = tokens
        elif tokens:
            self.places[name] = tokens
        return name

    def add(self, name, inputs, outputs, inhibitors=()):
        for p in list(inputs) + list(outputs) + list(inhibitors):
            self.place(p)
        self.transitions.append((name, list(inputs), list(outputs)))
        if inhibitors:
            self.inhibitors[len(self.transitions) - 1] = list(inhibitors)

    def emit(self, name, groups, fn, ins=(), outs=(), inhibitors=()):
        """Adds the copies of one transition: fn(env) gives, for a valuation of the
        components @p groups, None (disabled), (changes, extra outputs), or a
        list of these (alternative outcomes: one copy each). Fields the outcome
        does not depend on are not read (don't care); the others are read
        (input and output arc) or changed. Returns the number of valuations
        with a copy."""
        return self.copies(name, self.valuate(groups, fn), ins, outs, inhibitors)

    def valuate(self, groups, fn):
        """emit's outcomes of fn, by the fields it reads: fn runs on a partial
        valuation (none at first); when it reads a field without a value, it
        runs again for each value of that field consistent with some state of
        its component. Returns [(the fields read and their values, None or
        the outcomes: (changes, extra outputs) each)]."""
        groups = set(groups)
        leaves, todo = [], [collections.OrderedDict()]
        while todo:
            values = todo.pop()
            val = Valuation(self.fields, groups, values)
            try:
                r = fn(val.env)
                out = None if r is None else tuple(self.outcome(val, *o) for o in (
                    r if isinstance(r, list) else [r]))
            except Need as e:
                for x in reversed(self.fields.consistent(e.field, values)):
                    todo.append(collections.OrderedDict(values))
                    todo[-1][e.field] = x
                continue
            leaves.append((values, out))
        return leaves

    def outcome(self, val, changes, extra, extra_in=()):
        """The fields @p changes sets to a new value (they are read too), the
        extra outputs (with the observers of a commitment that became
        Committed), the extra inputs."""
        env = val.env
        for g in self.team.w_comps:
            if g in changes and phase(env[g]) != "Committed" and phase(changes[g]) == "Committed":
                extra = list(extra) + ["EVER:R%s:committed" % g[1:]]
        delta = []
        for g, v in changes.items():
            if isinstance(v, Lazy):
                assert v._comp == g, (g, v._comp)
                new = v.changes()
            else:
                new = self.fields.of(g, v)
            delta += [(f, x) for f, x in new if val.field(f) != x]
        return tuple(delta), tuple(extra), tuple(extra_in)

    def copies(self, name, leaves, ins=(), outs=(), inhibitors=()):
        emitted = 0
        for values, o in leaves:
            if o is None:
                continue
            emitted += 1
            for k, (delta, extra, extra_in) in enumerate(o):
                delta = dict(delta)
                tin = list(ins) + list(extra_in) + [fplace(f, x) for f, x in values.items()]
                tout = (list(outs) + [fplace(f, delta.get(f, x)) for f, x in values.items()] +
                        list(extra))
                self.add("%s#%d%s" % (name, emitted, ".%d" % (k + 1) if len(o) > 1 else ""),
                         tin, tout, inhibitors)
        return emitted

    # -- one net transition, copied per valuation of what it reads and changes
    def net_transition(self, inst, t, competitors):
        team, robot = self.team, inst.robot
        label = t["label"]
        src, dst = t["inputs"][0], t["outputs"][0]
        guard = list(t["reads"])
        event = label.split("#")[0][len("event."):] if label.startswith("event.") else None
        if event == "PartnerStoppedCommitment":
            guard.append("PartnerStoppedCommitment")  # raised on the predicate's rising edge
            event = None
        # How the token leaves: GOAL_* take the macro's goal place.
        if src.startswith("macro."):
            goal = label.split("#")[0]
            assert goal in ("GOAL_REACHED", "GOAL_NOT_REACHED"), (inst.net.name, label)
            child = inst.children[src]
            ways = [[(child, goal)]]
        else:
            assert not label.startswith("GOAL_"), label
            ways = leaving(inst, src)
            if src in inst.actions and event is not None:
                ok_event = self.events[(inst.net.name, src)]
                ways = [w for w in ways if w[-1][1].endswith("~ok" if event == ok_event
                                                             else "~failed")]
        into = entered(inst, dst)
        effects = [(i, q, i.actions[q]) for i, q in into if q in i.actions]
        for i, q, a in effects:
            assert a in robot_actions(robot), (robot, a)
        deps = set()
        for lit in guard:
            deps |= pred_deps(team, robot, lit.lstrip("!"))
        for c in competitors:
            for lit in c["reads"]:
                deps |= pred_deps(team, robot, lit.lstrip("!"))
        wr, sr = "W%d" % robot, "S%d" % robot
        if effects:
            deps |= {wr, sr}
            if robot == 1 and any(a == "SendFoulTaken" for _, _, a in effects):
                deps.add("K1")
            if any(a == "PassToFallbackReceiver" for _, _, a in effects):
                deps.add("LANE")

        def fn(env):
            if not all(literal(team, robot, lit, env) for lit in guard):
                return None
            if self.blocked(inst, t, competitors, env):
                return None
            alts = [({}, [i.p(q) for i, q in into], [])]
            for i, q, a in effects:
                nxt = []
                for changes, extra, extra_in in alts:
                    w = changes.get(wr, env[wr])
                    for ok, w2, msgs in act(team, robot, w, a):
                        ch, ex = dict(changes), list(extra)
                        ch[wr] = w2
                        if ok and a in TIMER_ACTIONS:
                            ch[sr] = "fresh"
                        if ok and a == "SendFoulTaken" and robot == 1:
                            ch["K1"] = 1
                        if ok and a == "SendConfirm" and team.n > 1:
                            # Observers: whom R1 confirmed (the committed group;
                            # with one receiver, both robots: see group()).
                            ex += ["CHOSEN:R%d" % p for p in partners(w2)]
                        if ok and a == "PassToFallbackReceiver":
                            # The lanes are the target's and the other's: swapped.
                            ch["LANE"] = "/".join(reversed(env["LANE"].split("/")))
                            ex.append("EVER:R1:fallback_target")
                        folded = self.forced(i, q, ok)
                        if folded is None:
                            ex.append(i.p(q + ("~ok" if ok else "~failed")))
                            ei = extra_in
                        else:
                            ex.remove(i.p(q))
                            ex, ei = ex + folded[0], list(extra_in) + folded[1]
                        ex += ["CH:R%d>R%d:%s" % (robot, to, m) for to, m in msgs]
                        nxt.append((ch, ex, ei))
                alts = nxt
            obs = self.observers(inst, src, label)
            alts = [(ch, ex + obs, ei) for ch, ex, ei in alts]
            return alts if len(alts) > 1 else alts[0]

        fired = 0
        valuated = self.valuate(deps, fn)
        first = len(self.transitions)
        for way in ways:
            ins = [inst.p(src)] + [i.p(q) for i, q in way]
            fired += self.copies("%s[%s]" % (inst.p(label), "|".join(q for _, q in way)),
                                 valuated, ins)
        base = "R%d/%s:%s" % (robot, inst.path, label)
        self.copy_of[base] = base  # listed even without a copy
        for name, _, _ in self.transitions[first:]:
            self.copy_of[name] = base
        if not fired:
            self.unfired.append(base)

    def forced(self, inst, q, ok):
        """With --reduce, the steps that follow a one-shot action at once: the
        token on @p q (a Send behaviour of a net no ancestor can leave) has
        one way on, the event of the action's outcome, which reads nothing
        and touches no other place; so is the parent's GOAL_* step when that
        event ends the macro. Such a step is enabled until it fires and
        independent of every other transition: firing it with the action
        drops only the markings in between, none of them a deadlock, and
        keeps every deadlock. Returns (places marked instead of @p q and its
        marker, places consumed besides, ...) or None."""
        if not (self.opts.reduce and inst.pinned):
            return None
        leave = [t for t in inst.net.transitions.values() if t["inputs"][0] == q]
        if not leave or not all(t["label"].startswith("event.") and not t["reads"]
                                for t in leave):
            return None
        ok_event = self.events[(inst.net.name, q)]
        step = [t for t in leave if (t["label"].split("#")[0][len("event."):] == ok_event) == ok]
        if len(step) != 1:
            return None
        d = step[0]["outputs"][0]
        marked = entered(inst, d)
        if any(x in i.actions for i, x in marked):
            return None  # another action: left to its own transition
        consumed, obs = [], []
        parent, m = inst.parent, inst.link
        if d.startswith("GOAL_") and parent is not None and parent.pinned:
            hop = [t for t in parent.net.transitions.values()
                   if t["inputs"][0] == m and t["label"].split("#")[0] == d]
            if len(hop) == 1 and not hop[0]["reads"]:
                after = entered(parent, hop[0]["outputs"][0])
                if not any(x in i.actions for i, x in after):
                    marked, consumed = after, [parent.p(m)]
                    obs = self.observers(parent, m, hop[0]["label"])
        return [i.p(x) for i, x in marked] + obs, consumed

    def blocked(self, inst, t, competitors, env):
        """The executor fires the enabled transition of highest priority (ties: natural
        order). Events never block: they may not be pending yet."""
        for c in competitors:
            if c is t or c["label"].startswith("event."):
                continue
            if c["priority"] < t["priority"]:
                continue
            if c["priority"] == t["priority"] and \
                    natural_key(c["label"]) > natural_key(t["label"]):
                continue
            if c["label"].startswith("GOAL_") or t["label"].startswith("GOAL_"):
                continue  # kept apart by the macro's goal place
            if all(literal(self.team, inst.robot, lit, env) for lit in c["reads"]):
                return True
        return False

    def observers(self, inst, src, label):
        """Markers of the establishment's outcome (read by the checks, never by a net)."""
        if inst.path in ("TakeFoul", "ReceiveFoul") and \
                src.startswith("macro.CommitmentEstablishment"):
            return ["OUTCOME:R%d:%s" % (inst.robot, "established"
                                        if label.startswith("GOAL_REACHED") else "failed")]
        return []

    def robot(self, inst):
        for q in inst.net.places:
            if not q.startswith("predicate."):
                self.place(inst.p(q))
                if q in inst.actions:
                    self.place(inst.p(q + "~ok"))
                    self.place(inst.p(q + "~failed"))
        by_source = collections.defaultdict(list)
        for t in inst.net.transitions.values():
            by_source[t["inputs"][0]].append(t)
        for t in inst.net.transitions.values():
            self.net_transition(inst, t, by_source[t["inputs"][0]])
        for child in inst.children.values():
            self.robot(child)


def all_instances(inst):
    yield inst
    for c in inst.children.values():
        yield from all_instances(c)


def compose(team, mode, nets_dir, dropped, opts):
    """The composed net of @p team (Composer) and each robot's root instance."""
    comps = components(team, mode, opts)
    cache = {}
    roots = collections.OrderedDict()
    for r in team.robots:
        root = "TakeFoul" if r == 1 else "ReceiveFoul"
        roots[r] = instantiate(r, root, root, nets_dir, cache, dropped)
    c = Composer(team, mode, comps, opts)
    c.events = {}
    for root in roots.values():
        for inst in all_instances(root):
            for q, a in inst.actions.items():
                what = q.split(".", 1)[1].split("#")[0]
                c.events[(inst.net.name, q)] = (
                    one_shot(nets_dir, what, cache, dropped)[1] if what.startswith("Behavior")
                    else ACTION_EVENTS.get(a, a.replace("Send", "", 1) + "Sent"))
    # Initial marking: each root's initial place and what it enters, every
    # component's initial value. TakeFoul's first step (T2: !OurPenalty) is a
    # net transition like any other.
    for root in roots.values():
        for i, q in entered(root, root.net.initial):
            c.place(i.p(q), 1)
            assert q not in i.actions, "no action runs before the first transition"
    init = dict(f for comp in comps for f in c.fields.of(comp, initial(team, comp)))
    for field, values in c.fields.domains().items():
        for v in values:
            c.place(fplace(field, v), 1 if v == init[field] else 0)
    for root in roots.values():
        c.robot(root)
    world(c, roots)
    prune(c)
    return c, roots


def prune(c):
    """Drops the transitions that need a place nothing marks (the steps
    --reduce folds into the action before them, say) and then the places no
    transition touches: they would only widen every marking."""
    transitions = list(enumerate(c.transitions))
    while True:
        marked = {p for p, k in c.places.items() if k}
        marked |= {p for _, (_, _, outs) in transitions for p in outs}
        keep = [(i, t) for i, t in transitions if all(p in marked for p in t[1])]
        if len(keep) == len(transitions):
            break
        transitions = keep
    c.inhibitors = {new: c.inhibitors[i] for new, (i, _) in enumerate(transitions)
                    if i in c.inhibitors}
    c.transitions = [t for _, t in transitions]
    used = {p for _, ins, outs in c.transitions for p in ins + outs}
    used |= {p for ps in c.inhibitors.values() for p in ps}
    c.places = collections.OrderedDict((p, k) for p, k in c.places.items() if k or p in used)


# ---------------------------------------------------------------- channel, timers, world

def timely_timer(c, robot):
    """--timely: the lossless composition's timing (a message that is not
    lost, and the answer to it, come before any timeout), with loss: a
    timeout fires only when what it waits for will not come, because a
    message was lost or its sender will never send it. R1's request window
    (3 s, whatever comes) fires at any moment in Requesting. A pending
    request is answered before its lifetime ends."""
    team = c.team
    s, w = "S%d" % robot, "W%d" % robot

    def ch(sender, to, *kinds):
        return ["CH:R%d>R%d:%s" % (sender, to, k) for k in kinds]

    if robot == 1:
        c.emit("TIMER:R1:request_window", ["S1", "W1"], lambda env: (
            {"S1": "expired"}, []) if env["S1"] == "fresh" and phase(env["W1"]) ==
            "Requesting" else None)
        # CommittedTimeExpired: a partner's COMMITTED will not come: nothing
        # from or to it is on the way, and it does not hold a CONFIRM it has
        # yet to answer (it answers with COMMITTED or STOPPED).
        on_way = [p for j in team.receivers
                  for p in ch(1, j, "CONFIRM") + ch(j, 1, "COMMITTED", "STOPPED")]

        def committed_wait(env):
            w1 = env["W1"]
            if env["S1"] != "fresh" or phase(w1) != "AwaitingCommitted":
                return None
            for j in partners(w1):
                wj = env["W%d" % j]
                if not getattr(w1, "com%d" % j) and active(wj) and wj.confirm and \
                        not wj.sent_committed and not wj.partner_stopped:
                    return None  # j answers the CONFIRM it has
            return {"S1": "expired"}, []

        c.emit("TIMER:R1:committed_wait", ["S1"] + team.w_comps, committed_wait,
               inhibitors=on_way)
        return

    # ConfirmTimeExpired: R1 has decided (not Requesting), nothing is on the
    # way between R1 and this robot that R1 answers or that answers it.
    def confirm_deadline(env):
        if env[s] != "fresh" or phase(env[w]) != "Accepted" or phase(env["W1"]) == "Requesting":
            return None
        return {s: "expired"}, []

    c.emit("TIMER:R%d:confirm_deadline" % robot, [s, w, "W1"], confirm_deadline,
           inhibitors=ch(1, robot, "CONFIRM", "REJECT", "STOPPED") + ch(robot, 1, "ACCEPT"))

    # CommittedTimeExpired: R1's COMMITTED or STOPPED will not come: nothing
    # on the way, and R1 is not still waiting for COMMITTED (it answers then).
    def committed_wait(env):
        if env[s] != "fresh" or phase(env[w]) != "AwaitingCommitted" or \
                phase(env["W1"]) in ("AwaitingCommitted", "MustCommit"):
            return None
        return {s: "expired"}, []

    c.emit("TIMER:R%d:committed_wait" % robot, [s, w, "W1"], committed_wait,
           inhibitors=ch(robot, 1, "COMMITTED") + ch(1, robot, "COMMITTED", "STOPPED"))


def world(c, roots):
    team, mode, opts = c.team, c.mode, c.opts
    live = ["WORLD=live"] if mode == "lossy" else []
    lossy = mode == "lossy"
    # Messages: delivered in any order after any delay, or (lossy) lost. A
    # pair left reliable (--lossy-receivers) is the lossless composition's.
    for sender, to, kinds in team.channels():
        pair_lossy = faulty(mode, opts, max(sender, to))
        for kind in kinds:
            may_lose = pair_lossy and (opts.lossy_kinds is None or kind in opts.lossy_kinds)
            msg = c.place("CH:R%d>R%d:%s" % (sender, to, kind))
            wt = "W%d" % to
            # Without loss the channel is FIFO (one DDS writer per robot): a
            # message waits for those sent before it. With loss it may also
            # reorder, unless --fifo.
            fifo = opts.fifo if pair_lossy else not opts.reorder_without_loss
            earlier = ["CH:R%d>R%d:%s" % (sender, to, k) for k in kinds[:kinds.index(kind)]
                       ] if fifo else []

            def deliver(env, to=to, wt=wt, kind=kind, sender=sender):
                w, msgs = receive(to, env[wt], kind, sender, not opts.no_relay)
                return {wt: w}, ["CH:R%d>R%d:%s" % (to, a, k) for a, k in msgs]

            c.emit("DELIVER:" + msg[3:], [wt], deliver, [msg], inhibitors=earlier)
            if may_lose and opts.total_losses is not None:
                # At most opts.total_losses messages lost in all.
                c.emit("LOSE:%s" % msg[3:], ["LOST:all"], lambda env: (
                    {"LOST:all": env["LOST:all"] + 1}, []) if env["LOST:all"] < opts.total_losses
                    else None, [msg])
            elif may_lose and opts.losses is None:
                c.add("LOSE:%s" % msg[3:], [msg], [])
            elif may_lose:
                # At most opts.losses messages lost on this channel.
                lost = "LOST:R%d>R%d" % (sender, to)
                c.emit("LOSE:%s" % msg[3:], [lost], lambda env, lost=lost: (
                    {lost: env[lost] + 1}, []) if env[lost] < opts.losses else None, [msg])

    # WorldInfo samples: a peer's flags as they are now (samples travel in
    # order and faster than committed_wait); a receiver notes R1's Committed flag.
    for j in team.receivers:
        wj, v1j, vj = "W%d" % j, team.view(1, j), team.view(j, 1)

        def sample_to_r1(env, j=j, wj=wj, v1j=v1j):
            w1, w, v = env["W1"], env[wj], env[v1j]
            if w1.partners and j not in partners(w1):
                return None  # the view of a robot R1 did not confirm is not read
            if opts.reduce and not active(w1):
                return None  # nor any view of R1's once its attempt is over
            c_now = ("1" if committed_flag(w) else "0") if phase(w1) == "Committed" else (
                v[0] if opts.reduce else "none")  # c is read only while R1 is Committed
            new = (c_now, int(active(w) and w.ready), v[2])
            return ({v1j: new}, []) if new != (v[0], v[1], v[2]) else None

        def sample_from_r1(env, wj=wj, vj=vj):
            w1, w, v, k1 = env["W1"], env[wj], env[vj], env["K1"]
            c_now = ("1" if committed_flag(w1) else "0") if phase(w) == "Committed" else (
                v[0] if opts.reduce else "none")  # c is read only while j is Committed
            new = (c_now, max(v[1], k1), v[2])
            wn = note_partner_committed(w) if committed_flag(w1) else w
            return ({vj: new, wj: wn}, []) if new != (v[0], v[1], v[2]) or wn is not w else None

        c.emit("SAMPLE:R%d>R1" % j, ["W1", wj, v1j], sample_to_r1)
        c.emit("SAMPLE:R1>R%d" % j, ["W1", wj, vj, "K1"], sample_from_r1)
        if faulty(mode, opts, j):
            # teammate_timeout: no sample for 1 s (once per direction): the peer
            # is unknown (NotCommittedPartner), its flags unseen until the next
            # sample. Only while the robot is committed: before, the view is
            # not read (NotCommittedPartner needs Committed, Ready2ReceiveFoul
            # and FallbackPassLaneClear are read in BehaviorFoulTaker only) and
            # the next sample would restore it.
            if opts.stale is None or "R%d>R1" % j in opts.stale:
                c.emit("STALE:R%d>R1" % j, [v1j, "W1"], lambda env, v1j=v1j: None if env[v1j][
                    2] or phase(env["W1"]) != "Committed" else ({v1j: ("absent", 0, 1)}, []))
            if opts.stale is None or "R1>R%d" % j in opts.stale:
                c.emit("STALE:R1>R%d" % j, [vj, wj], lambda env, vj=vj, wj=wj: None if env[vj][
                    2] or phase(env[wj]) != "Committed" else ({vj: ("absent", env[vj][1], 1)},
                                                              []))
    # Protocol timers: "since the last step" expires once started.
    for robot in team.robots:
        s, w = "S%d" % robot, "W%d" % robot
        if opts.timely and (robot != 1 or any(faulty(mode, opts, j) for j in team.receivers)) \
                and (robot == 1 or faulty(mode, opts, robot)):
            timely_timer(c, robot)
        elif any(faulty(mode, opts, j) for j in team.receivers) if robot == 1 else \
                faulty(mode, opts, robot):
            # Only in the phases whose predicates read it: every step into
            # them restarts it, so an expiry elsewhere is never seen.
            c.emit("TIMER:R%d:last_step" % robot, [s, w], lambda env, s=s, w=w: (
                {s: "expired"}, []) if env[s] == "fresh" and phase(env[w]) in TIMED_PHASES
                else None)
        elif robot == 1:
            # Without loss only R1's request window (3 s) ends by time; the
            # timeouts never fire before what they wait for arrives.
            c.emit("TIMER:R1:request_window", ["S1", "W1"], lambda env: (
                {"S1": "expired"}, []) if env["S1"] == "fresh" and phase(env["W1"]) ==
                "Requesting" else None)
        # A receiver's timers never fire without loss either: an ACCEPT that
        # reaches R1 after its attempt is over is answered with REJECT
        # (Commitment::Receive), so no acceptor is left waiting for its
        # confirm deadline (finding 3 of the three robots, fixed).
    for j in team.receivers:
        if faulty(mode, opts, j) and not opts.timely:
            wj = "W%d" % j
            c.emit("TIMER:R%d:request_lifetime" % j, [wj], lambda env, wj=wj: (
                {wj: env[wj]._replace(pending=False)}, []) if env[wj].pending else None)
    # The referee and the ball.
    c.add("WORLD:START", ["REF=announced"] + live, ["REF=started"] + live)
    c.add("WORLD:FoulTimeExpiring", ["REF=started"] + live, ["REF=expiring"] + live)
    if not opts.no_stop:
        for ref in ("announced", "started", "expiring"):
            c.add("WORLD:STOP@" + ref, ["REF=" + ref] + live, ["REF=stopped"] + live)
    taker = [i for i in all_instances(roots[1]) if i.net.name == "BehaviorFoulTaker"][0]
    for k, catch in enumerate(("action.CatchBall", "action.CatchBall#2")):
        c.add("WORLD:ball_caught" + ("#%d" % (k + 1) if k else ""),
              [taker.p(catch), "BALL=spot"] + live, [taker.p(catch), "BALL=held"] + live)
    # The lanes (FoulPassLaneClear, FallbackPassLaneClear: BehaviorFoulTaker's
    # choice): an opponent may block either when the taker chooses, and the
    # dribble may open the target's.
    choose = taker.p("ChooseFoulPlay")
    dribble = taker.p("action.Dribble2PassLane")
    for v in LANES[team.n]:
        lanes = v.split("/")
        for k, lane in enumerate(lanes):
            if lane == "clear":
                n = "/".join(lanes[:k] + ["blocked"] + lanes[k + 1:])
                c.add("WORLD:lane_blocked" + ("" if team.n == 1 else "#%s>%s" % (v, n)),
                      [choose, "LANE=" + v] + live, [choose, "LANE=" + n] + live)
        if lanes[0] == "blocked":
            n = "/".join(["clear"] + lanes[1:])
            c.add("WORLD:lane_opens" + ("" if team.n == 1 else "#%s>%s" % (v, n)),
                  [dribble, "LANE=" + v] + live, [dribble, "LANE=" + n] + live)
    c.add("WORLD:ball_kicked", [taker.p("action.Kick2Foul"), "BALL=held"] + live,
          [taker.p("action.Kick2Foul"), "BALL=kicked"] + live)
    # BehaviorFoulTakerAlone, abstracted: after START the taker kicks alone
    # and raises FoulTaken, before the set-piece timer expires (TakeFoul, which
    # ticks before it, leaves it in the tick the timer expires: T9).
    alone = roots[1].p("behavior.BehaviorFoulTakerAlone")
    c.add("WORLD:kick_alone", [alone, "REF=started", "K1=0"] + live,
          [alone, "REF=started", "K1=1"] + live)
    if mode == "lossy" and not opts.reduce:
        c.add("WORLD:freeze", ["WORLD=live"], ["WORLD=frozen"])
    elif mode == "lossy":
        # With --reduce only while the referee waits (before START, or after
        # it before the set-piece timer): once it expires or the referee
        # stops, StopFoulCommitment holds for every robot, so a robot in its
        # relational behaviour can always leave it and no frozen end has one.
        for ref in ("announced", "started"):
            c.add("WORLD:freeze@" + ref, ["WORLD=live", "REF=" + ref],
                  ["WORLD=frozen", "REF=" + ref])


# ---------------------------------------------------------------- overview figure

def in_robot(name):
    """A place or transition of a robot's net instance (`R<i>/...`)."""
    return re.match(r"R\d+/", name) is not None


def group_of(place):
    """The node of the overview a place belongs to."""
    if place.startswith("CH:"):
        return place
    if in_robot(place):
        return place.split(":")[0]
    if place.startswith(("OUTCOME:", "EVER:", "CHOSEN:", "LOST:")):
        return None
    return place.split("=")[0].split(".")[0]


def owner_of(name):
    if in_robot(name):
        return name.split(":")[0]
    kind = name.split(":")[0]
    return {"DELIVER": "channel", "LOSE": "channel"}.get(kind, kind)


def overview_dot(c):
    """Who reads and changes what in the composed net: the robots' net instances
    (nested as they run), the components, the channel; one edge per kind of use."""
    changes, reads, nested = set(), set(), set()
    for name, ins, outs in c.transitions:
        owner = owner_of(name)
        if owner in ("channel", "SAMPLE", "STALE", "TIMER", "WORLD"):
            for p in set(ins) | set(outs):
                g = group_of(p)
                if g and g.startswith("CH:"):
                    continue
                if owner == "channel":
                    continue
                (reads if ins.count(p) == outs.count(p) else changes).add((owner, g))
            if owner == "channel":
                for p in ins:
                    if p.startswith("CH:"):
                        for q in outs:
                            if q.startswith("W"):
                                changes.add((p, group_of(q)))
            continue
        for p in set(ins) | set(outs):
            g = group_of(p)
            if g is None or g == owner:
                continue
            if in_robot(g):
                if g.startswith(owner + "/") and p in outs:
                    nested.add((owner, g))
                continue
            if g.startswith("CH:"):
                changes.add((owner, g))
            elif ins.count(p) == outs.count(p):
                reads.add((owner, g))
            else:
                changes.add((owner, g))
    changes -= {(a, b) for a, b in changes if (b, a) in nested}
    reads -= changes
    changes = {(("world" if a == "WORLD" else a), b) for a, b in changes
               if b not in ("WORLD", None)}
    reads = {(("world" if a == "WORLD" else a), b) for a, b in reads if b not in ("WORLD", None)}
    nodes = {n for e in changes | reads | nested for n in e}
    out = ["digraph composition {",
           "  rankdir=LR; newrank=true; nodesep=0.15; ranksep=0.5; labelloc=b;",
           '  label="grey diamond: runs (macro, relational behaviour); solid: changes or '
           'sends; dashed: is read by (predicates, flags). W: wisdom commitment state, S: '
           'protocol timer, V: view of the partner\'s WorldInfo, K1: FoulTaken, REF: referee";',
           "  node [fontname=Helvetica fontsize=10]; edge [fontname=Helvetica fontsize=9];"]
    team = c.team
    for r in team.robots:
        robot = "R%d" % r
        label = ("R1: the taker (TakeFoul)" if r == 1 else "%s: %s (ReceiveFoul)" % (
            robot, "the receiver" if team.n == 1 else "a receiver"))
        out.append('  subgraph cluster_%s { label="%s"; labelloc=t; style=rounded;'
                   % (robot, label))
        for n in sorted(nodes):
            if n.startswith(robot + "/"):
                out.append('    "%s" [shape=box label="%s"];' % (n, n.split("/")[-1]))
        for comp in ["W%d" % r, "S%d" % r] + team.views(r):
            if comp in nodes:
                out.append('    "%s" [shape=ellipse style=filled fillcolor="#e8f0ff"];' % comp)
        out.append("  }")
    out.append('  subgraph cluster_channel { label="channel (deliver, delay, lose)"; labelloc=t; '
               'style=dashed;')
    for n in sorted(nodes):
        if n.startswith("CH:"):
            out.append('    "%s" [shape=circle label="%s" fontsize=8 width=0.8 fixedsize=true];'
                       % (n, n[3:].replace(":", "\\n")))
    out.append("  }")
    for n in sorted(nodes):
        if n in ("K1", "BALL", "LANE", "REF"):
            out.append('  "%s" [shape=ellipse style=filled fillcolor="#fff3d6"];' % n)
        elif n in ("SAMPLE", "STALE", "TIMER", "world"):
            out.append('  "%s" [shape=box style="rounded,filled" fillcolor="#eeeeee"];' % n)
    for a, b in sorted(nested):
        out.append('  "%s" -> "%s" [style=bold color="#888888" arrowhead=odiamond];' % (a, b))
    for a, b in sorted(changes):
        out.append('  "%s" -> "%s";' % (a, b))
    for a, b in sorted(reads):
        out.append('  "%s" -> "%s" [style=dashed color="#3a6ea5"];' % (b, a))
    out.append("}")
    return "\n".join(out) + "\n"


# ---------------------------------------------------------------- PNML out

def write_pnml(c, path, name):
    ids = {p: "P%d" % i for i, p in enumerate(c.places)}
    out = ['<?xml version="1.0" encoding="UTF-8"?>',
           "<!-- Generated by tests/protocol/compose_commitment.py; see "
           "docs/protocol-model-check.md. -->",
           "<pnml>", '<net id="%s" type="P/T net">' % escape(name)]
    for p, k in c.places.items():
        out.append('<place id="%s"><name><value>%s</value></name><initialMarking><value>%d'
                   '</value></initialMarking></place>' % (ids[p], escape(p), k))
    arcs = []
    for i, (name_, ins, outs) in enumerate(c.transitions):
        out.append('<transition id="T%d"><name><value>%s</value></name></transition>'
                   % (i, escape(name_)))
        for p in ins:
            arcs.append('<arc id="a%d" source="%s" target="T%d"/>' % (len(arcs), ids[p], i))
        for p in c.inhibitors.get(i, ()):
            arcs.append('<arc id="a%d" source="%s" target="T%d"><type value="inhibitor"/></arc>'
                        % (len(arcs), ids[p], i))
        for p in outs:
            arcs.append('<arc id="a%d" source="T%d" target="%s"/>' % (len(arcs), i, ids[p]))
    out += arcs + ["</net>", "</pnml>", ""]
    with open(path, "w") as f:
        f.write("\n".join(out))


# ---------------------------------------------------------------- the checks

def at(m, place):
    return m.get(place, 0) > 0


def world_moves(c):
    """The world's transitions (but the freeze), as (inputs without WORLD=live)."""
    return [[p for p in ins if p != "WORLD=live"] for name, ins, _ in c.transitions
            if name.startswith("WORLD:") and not name.startswith("WORLD:freeze")]


def group(team, m):
    """The committed group of an end: R1 and the receivers it confirmed. With
    one receiver, both robots (R1 in BehaviorFoulTaker has always confirmed it)."""
    if team.n == 1:
        return set(team.robots)
    return {1} | {j for j in team.receivers if at(m, "CHOSEN:R%d" % j)}


def classify(c, roots, result):
    """The properties over every deadlock marking. With the freezable world
    (lossy) every deadlock has WORLD=frozen; it is also a deadlock of the live
    world when no world move would be enabled in it (and every deadlock of the
    live world is one of these: from it only the freeze can fire)."""
    team = c.team
    ends = {r: [roots[r].p("GOAL_REACHED"), roots[r].p("GOAL_NOT_REACHED")] for r in team.robots}
    rel = {r: roots[r].p("behavior.BehaviorFoulTaker" if r == 1 else
                         "behavior.BehaviorFoulReceiver") for r in team.robots}
    moves = world_moves(c)
    k = collections.defaultdict(list)
    outcomes, nets_outcomes = collections.Counter(), collections.Counter()
    episodes, groups = collections.Counter(), collections.Counter()

    def label(m, r, g, yes, no):
        if at(m, yes):
            return "committed" if yes.startswith("EVER:") else "reached"
        return no if r in g or team.n == 1 else "out"

    for m in result["deadlocks"]["examples"]:
        live = not any(all(at(m, p) for p in ins) for ins in moves)
        if not live:
            k["frozen_only"].append(m)
        designed = all(any(at(m, p) for p in ends[r]) and at(m, "W%d.role=none" % r)
                       for r in team.robots)
        if live:
            k["live"].append(m)
            (k["designed"] if designed else k["bad_ends"]).append(m)
        g = group(team, m)
        # (b): never one-sided: whoever is in its relational behaviour, the
        # whole committed group is (and R1 is never there alone).
        inside = {r for r in team.robots if at(m, rel[r])}
        if inside and (inside != g or inside == {1}):
            k["one_sided"].append(m)
        elif inside and not live:
            k["both_waiting"].append(m)  # all in the relational behaviour, for the world
        if at(m, "EVER:R1:fallback_target"):
            k["fallback"].append(m)
        if not live:
            continue
        # (c): the protocol's outcome, the whole group committed (2.5.1) or none;
        # a receiver R1 did not confirm (REJECT, or too late) is out of it.
        committed = {r for r in team.robots if at(m, "EVER:R%d:committed" % r)}
        outcomes["/".join(label(m, r, g, "EVER:R%d:committed" % r, "not")
                          for r in team.robots)] += 1
        if committed and committed != g:
            k["disagree"].append(m)
        if team.n > 1:
            groups["R1+" + "+".join("R%d" % j for j in sorted(g - {1})) if len(g) > 1
                   else "R1"] += 1
        # What the establishment macros returned (GOAL_REACHED / NOT).
        nets = [label(m, r, g, "OUTCOME:R%d:established" % r, "not") for r in team.robots]
        nets_outcomes["/".join(nets)] += 1
        if len({nets[r - 1] for r in g}) > 1:
            k["nets_disagree"].append(m)
        # What the roots (TakeFoul, ReceiveFoul) returned: the set piece's outcome.
        eps = ["reached" if at(m, roots[r].p("GOAL_REACHED")) else "not" for r in team.robots]
        episodes["/".join(eps)] += 1
        if len({eps[r - 1] for r in g}) > 1 and committed == g:
            k["episode_disagree"].append(m)
    k["outcomes"] = dict(sorted(outcomes.items()))
    k["nets_outcomes"] = dict(sorted(nets_outcomes.items()))
    k["episodes"] = dict(sorted(episodes.items()))
    k["groups"] = dict(sorted(groups.items()))
    return k


def short(m):
    """A deadlock marking without the fields at their initial, idle values."""
    return {p: n for p, n in sorted(m.items())
            if n and not re.match(r"W\d+\.role=none$", p) and not p.endswith("=0") and
            not p.endswith("~ok") and not re.match(r"V\d+\.stale=0$", p) and
            p not in ("BALL=spot", "LANE=clear", "LANE=clear/clear")}


def reach(args, path):
    proc = subprocess.run([args.pnet, "reach", path, "--json", "--no-liveness",
                           "--deadlock-examples", "0", "--max-states", str(args.max_states)],
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          universal_newlines=True)
    if proc.returncode != 0:
        sys.stderr.write(proc.stderr)
        sys.exit(2)
    return json.loads(proc.stdout)


ENDS = ("designed", "bad_ends", "one_sided", "both_waiting", "disagree", "episode_disagree")


def check_reduce(args, nets_dir, dropped):
    """--check-reduce: each composition of the team of two robots with and
    without --reduce must end alike: the same ends of every kind the checks
    count, as markings without the views (frozen while unread) and WORLD
    (frozen only while the referee waits)."""
    out, same = collections.OrderedDict(), True
    for mode in args.compositions.split(","):
        ends, states = [], []
        for reduce in (False, True):
            args.reduce = reduce
            c, roots = compose(Team(1, reduce), mode, nets_dir, dropped, args)
            path = os.path.join(args.out, "static_pass_%s%s.pnml" % (
                mode, "_reduced" if reduce else ""))
            write_pnml(c, path, "StaticPass_" + mode)
            result = reach(args, path)
            k = classify(c, roots, result)
            states.append(result["states"])
            ends.append({kind: {frozenset(p for p, n in m.items() if n and not p.startswith(
                ("V", "WORLD"))) for m in k[kind]} for kind in ENDS})
        alike = ends[0] == ends[1]
        same = same and alike
        out[mode] = collections.OrderedDict([
            ("states", states[0]), ("reduced_states", states[1]), ("same_ends", alike),
            ("ends", {kind: len(ends[0][kind]) for kind in ENDS})])
    print(json.dumps(collections.OrderedDict([("check_reduce", out), ("ok", same)]),
                     separators=(",", ":")))
    if not same:
        sys.stderr.write("model check: --reduce changes the ends\n")
    return 0 if same else 1


def run(args):
    here = os.path.dirname(os.path.abspath(__file__))
    nets_dir = args.nets or os.path.join(here, "..", "..", "cortex", "nets", "team")
    dropped = collections.defaultdict(list)
    for d in args.drop:
        net, label = d.split(":", 1)
        dropped[net].append(label)
    if args.stale is not None:
        args.stale = set(x for x in args.stale.split(",") if x)
    if args.lossy_kinds is not None:
        args.lossy_kinds = set(x for x in args.lossy_kinds.split(",") if x)
    if args.lossy_receivers is not None:
        args.lossy_receivers = set(int(x) for x in args.lossy_receivers.split(",") if x)
    if not os.access(args.pnet, os.X_OK):
        sys.stderr.write("model check: no pnet at %s (build the target pnet)\n" % args.pnet)
        return 2
    if args.check_reduce:
        if args.receivers != 1:
            sys.stderr.write("model check: --check-reduce is for the team of two robots\n")
            return 2
        if args.max_states is None:
            args.max_states = 5000000
        os.makedirs(args.out, exist_ok=True)
        return check_reduce(args, nets_dir, dropped)
    if args.reduce is None:
        args.reduce = args.receivers > 1
    if args.max_states is None:
        args.max_states = 5000000 if args.receivers == 1 else 46000000
    team = Team(args.receivers, args.reduce)
    os.makedirs(args.out, exist_ok=True)
    report = collections.OrderedDict()
    figures = collections.OrderedDict()
    failures = []
    start = time.time()
    total_states, bad, designed = 0, 0, 0
    never_marked = None
    fallback_ends = 0
    for mode in args.compositions.split(","):
        t0 = time.time()
        # The receivers are alike unless only some of them may fail.
        alike = mode != "lossy" or args.lossy_receivers is None or \
            set(team.receivers) <= args.lossy_receivers
        c, roots = compose(Team(args.receivers, args.reduce and alike), mode, nets_dir, dropped,
                           args)
        suffix = "" if team.n == 1 else "_%dreceivers" % team.n
        path = os.path.join(args.out, "static_pass_%s%s.pnml" % (mode, suffix))
        write_pnml(c, path, "StaticPass_" + mode + suffix)
        if args.figure and mode == "lossy":
            with open(args.figure, "w") as f:
                f.write(overview_dot(c))
        t1 = time.time()
        result = reach(args, path)
        t2 = time.time()
        if not result["complete"]:
            failures.append("%s: incomplete (more than %d states)" % (mode, args.max_states))
        k = classify(c, roots, result)
        total_states += result["states"]
        bad += len(k["bad_ends"])
        designed += len(k["designed"])
        unmarked = set(result.get("never_marked_places", []))
        never_marked = unmarked if never_marked is None else never_marked & unmarked
        f = collections.OrderedDict([
            ("places", len(c.places)), ("transitions", len(c.transitions)),
            ("states", result["states"]), ("deadlocks", result["deadlocks"]["count"]),
            ("designed_ends", len(k["designed"])), ("undesigned_deadlocks", len(k["bad_ends"]))])
        if not result.get("safe", True):
            f["max_tokens_in_place"] = result.get("max_tokens_in_place")
        if mode == "lossy":
            f["frozen_world_deadlocks"] = len(k["frozen_only"])
            f["one_sided_deadlocks"] = len(k["one_sided"])
            f["both_relational_frozen"] = len(k["both_waiting"])
        f["outcomes"] = k["outcomes"]
        if team.n > 1:
            f["groups"] = k["groups"]
            f["fallback_target_ends"] = len(k["fallback"])
            fallback_ends += len(k["fallback"])
        f["establishment_outcomes"] = k["nets_outcomes"]
        f["set_piece_outcomes"] = k["episodes"]
        f["committed_set_piece_disagree"] = len(k["episode_disagree"])
        f["never_enabled"] = len(c.unfired)
        # Net transitions none of whose copies fired (pruned copies included).
        fired = {n for n, _, _ in c.transitions} - set(result.get("dead_transitions", []))
        fired_bases = {c.copy_of[n] for n in fired if n in c.copy_of}
        f["never_fired"] = sorted(set(c.copy_of.values()) - fired_bases - set(c.unfired))
        f["compose_seconds"] = round(t1 - t0, 2)
        f["reach_seconds"] = round(t2 - t1, 2)
        figures[mode] = f
        if k["bad_ends"]:
            failures.append("(a) %s: %d deadlocks that are no designed end, e.g. %s" % (
                mode, len(k["bad_ends"]), json.dumps(short(k["bad_ends"][0]))))
        if mode == "lossy":
            report["one_sided_reachable"] = bool(k["one_sided"])
            if k["one_sided"]:
                failures.append("(b) %s: %d one-sided ends, e.g. %s" % (
                    mode, len(k["one_sided"]), json.dumps(short(k["one_sided"][0]))))
        else:
            report["agree_without_loss"] = not k["disagree"]
            # Informational (docs/protocol-model-check.md, finding 5): both
            # committed, yet TakeFoul and ReceiveFoul return different ends.
            report["set_pieces_agree_without_loss"] = not k["episode_disagree"]
            if k["disagree"]:
                failures.append("(c) %s: %d ends where only part of the group committed, "
                                "e.g. %s" % (mode, len(k["disagree"]),
                                             json.dumps(short(k["disagree"][0]))))
        if args.verbose:
            for name in ("bad_ends", "one_sided", "disagree", "nets_disagree",
                         "episode_disagree"):
                for m in k[name][:args.verbose]:
                    sys.stderr.write("%s %s: %s\n" % (mode, name, json.dumps(short(m))))
    out = collections.OrderedDict([("receivers", team.n), ("states", total_states),
                                   ("deadlocks", bad), ("designed_ends", designed)])
    out.update(report)
    if team.n > 1:
        # Not vacuous: the pass can turn to the fallback receiver.
        fallback = [p for p in c.places if p.endswith(":action.PassToFallbackReceiver")]
        out["fallback_pass_reachable"] = bool(fallback) and not set(fallback) <= never_marked
        if not out["fallback_pass_reachable"]:
            failures.append("the pass never turns to the fallback receiver "
                            "(PassToFallbackReceiver is never marked)")
    out["compositions"] = figures
    out["never_enabled"] = sorted(set(c.unfired))
    out["variant"] = collections.OrderedDict([
        ("dropped_transitions", args.drop),
        ("reorder_without_loss", args.reorder_without_loss), ("stop", not args.no_stop),
        ("relay", not args.no_relay), ("reduce", args.reduce)])
    # What the lossy composition leaves out, if anything (docs/protocol-model-check.md).
    out["bounds"] = collections.OrderedDict([
        ("lossy_receivers", sorted(args.lossy_receivers) if args.lossy_receivers is not None
         else "all"),
        ("lost_kinds", sorted(args.lossy_kinds) if args.lossy_kinds is not None else "all"),
        ("losses_per_channel", args.losses), ("losses_in_all", args.total_losses),
        ("lossy_channels_fifo", args.fifo),
        ("timely", args.timely),
        ("stale_directions", sorted(args.stale) if args.stale is not None else "all")])
    out["seconds"] = round(time.time() - start, 2)
    out["ok"] = not failures
    print(json.dumps(out, separators=(",", ":")))
    for f in failures:
        sys.stderr.write("model check: %s\n" % f)
    return 1 if failures else 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--pnet", required=True, help="the pnet binary")
    ap.add_argument("--out", required=True, help="directory for the composed PNML files")
    ap.add_argument("--nets", help="the team's nets (default: cortex/nets/team)")
    ap.add_argument("--receivers", type=int, default=1, choices=(1, 2),
                    help="1: the pass of two robots; 2: R1 with a primary and a fallback "
                    "receiver (three robots)")
    ap.add_argument("--drop", action="append", default=[], metavar="NET:TRANSITION",
                    help="compose without this transition (a deliberately broken variant)")
    ap.add_argument("--reorder-without-loss", action="store_true",
                    help="the lossless channel may reorder messages too (not FIFO)")
    ap.add_argument("--figure", metavar="FILE.dot",
                    help="also write the overview of the lossy composition (Graphviz)")
    ap.add_argument("--compositions", default="lossy,noloss",
                    help="which to check, of lossy (a, b) and noloss (a, c)")
    ap.add_argument("--no-stop", action="store_true",
                    help="the referee never sends STOP during the set piece")
    ap.add_argument("--no-relay", action="store_true",
                    help="R1 does not pass a partner's STOPPED on to the other partners "
                    "(a deliberately broken wisdom)")
    ap.add_argument("--losses", type=int, metavar="N",
                    help="lossy: at most N messages lost per channel direction "
                    "(default: any number)")
    ap.add_argument("--timely", action="store_true",
                    help="lossy: a message that is not lost comes before any timeout (a "
                    "timeout fires only while no message is on the way)")
    ap.add_argument("--fifo", action="store_true",
                    help="lossy: a channel keeps its order (a lost message is dropped, the "
                    "others come in the order sent), as DDS reliable does")
    ap.add_argument("--lossy-receivers", metavar="3,...",
                    help="lossy: only these receivers' pairs with R1 may fail (loss, "
                    "reorder, timeouts before a message, staleness, the request's "
                    "lifetime); the others' are the lossless composition's (default: all)")
    ap.add_argument("--lossy-kinds", metavar="COMMITTED,STOPPED",
                    help="lossy: only messages of these kinds may be lost (default: all)")
    ap.add_argument("--total-losses", type=int, metavar="N",
                    help="lossy: at most N messages lost in all")
    ap.add_argument("--stale", metavar="R2>R1,R1>R2,...",
                    help="lossy: only these WorldInfo directions may go stale "
                    "(default: all, once each)")
    ap.add_argument("--reduce", action="store_const", const=True, default=None,
                    help="compose with the reductions that keep every deadlock's verdict "
                    "(docs/protocol-model-check.md; the default with --receivers 2)")
    ap.add_argument("--no-reduce", action="store_const", const=False, dest="reduce")
    ap.add_argument("--check-reduce", action="store_true",
                    help="compose the team of two robots with and without --reduce and "
                    "require the same ends (a check of the reductions)")
    ap.add_argument("--max-states", type=int,
                    help="stop exploring beyond this many states (default: 5,000,000 with "
                    "one receiver, 46,000,000 with two, about 5 GB for pnet)")
    ap.add_argument("--verbose", type=int, default=0, metavar="N",
                    help="print N example markings of each kind on stderr")
    sys.exit(run(ap.parse_args()))


if __name__ == "__main__":
    main()
