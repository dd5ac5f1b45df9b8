#!/usr/bin/env python3
"""Composes the static-pass commitment nets two robots run, with a channel and
the robots' wisdom state between them, into one plain P/T net, explores it
with `pnet reach` and checks the protocol's properties (docs/protocol-model-check.md).

Read, not copied: the PNML files of cortex/nets/team/ (TakeFoul, ReceiveFoul,
the two establishment macros, CommitmentBreakingBC, BehaviorFoulTaker,
BehaviorFoulReceiver and the one-shot Send behaviours). What the nets read
(predicates) and what their actions do (messages, flags) is modelled here
after wisdom/src/commitment.cpp, predicates_commitment.cpp,
predicates_set_pieces.cpp and world_model.cpp.

Three compositions (one PNML each, written to --out):
  lossy   every message may be delivered (in any order, after any delay) or
          lost, WorldInfo may go stale, every timer may expire once started;
          checks (a) no deadlock but the designed ends;
  frozen  lossy, and the world (referee, ball) may stop doing anything at any
          moment; checks (b) no one-sided relational behaviour once all timers
          have fired;
  noloss  nothing is lost and timeouts do not fire (a message takes less than
          any timeout), the request window and the referee still act at any
          moment; checks (a) again and (c) both ends agree on the outcome.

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

    def __init__(self, receivers):
        assert receivers in (1, 2), receivers
        self.n = receivers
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
        sends REJECT only to an acceptor that is no partner: none in a team of
        two; with two receivers, to the one whose ACCEPT came after R1 chose."""
        out = []
        for j in self.receivers:
            out.append((1, j, ["REQUEST", "CONFIRM"] + (["REJECT"] if self.n > 1 else []) +
                        ["COMMITTED", "STOPPED"]))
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
    return T0 if isinstance(w, T) else W0._replace(pending=w.pending)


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
    if isinstance(w, T):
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
            return w, []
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
            for order in itertools.permutations(acceptors(w)):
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
                comps["LOST:R%d>R%d" % (sender, to)] = list(range(opts.losses + 1))
        comps["WORLD"] = ["live", "frozen"]
    return comps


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

    def of(self, comp, v):
        if comp in self.w_fields:
            return [("%s.%s" % (comp, f), getattr(v, f)) for f in self.w_fields[comp]]
        if comp.startswith("V"):
            return [(comp + ".c", v[0]),
                    (comp + (".ready" if comp.startswith("V1") else ".foultaken"), v[1]),
                    (comp + ".stale", v[2])]
        return [(comp, v)]

    def domains(self):
        out = collections.OrderedDict()
        for comp, values in self.comps.items():
            for v in values:
                for f, x in self.of(comp, v):
                    out.setdefault(f, [])
                    if x not in out[f]:
                        out[f].append(x)
        return out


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
    w = env.get("W%d" % robot)
    s = env.get("S%d" % robot)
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
        return phase(w) == "Requesting" and (s == "expired" or
                                              env["REF"] in ("started", "expiring"))
    if name == "CommittedReceived":
        return active(w) and partner_committed(w)
    if name == "CommittedTimeExpired":
        return phase(w) == "AwaitingCommitted" and s == "expired"
    if name == "ConfirmReceived":
        return w.role == "acc" and w.confirm
    if name == "RejectReceived":
        return w.role == "acc" and w.reject
    if name == "ConfirmTimeExpired":
        return phase(w) == "Accepted" and s == "expired"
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

    def __init__(self, robot, path, net):
        self.robot, self.path, self.net = robot, path, net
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


def instantiate(robot, path, name, nets_dir, cache, dropped):
    net = load(nets_dir, name, cache, dropped)
    inst = Instance(robot, path, net)
    for label in net.places:
        if label.startswith("macro."):
            child = label[len("macro."):].split("#")[0]
            inst.children[label] = instantiate(robot, path + "/" + label[len("macro."):], child,
                                               nets_dir, cache, dropped)
        elif label.startswith(("behavior.", "action.")):  # a behaviour net, a primitive action
            run = label.split(".", 1)[1]
            what = run.split("(")[0].split("#")[0]
            if what in RELATIONAL:
                inst.children[label] = instantiate(robot, path + "/" + run,
                                                   what, nets_dir, cache, dropped)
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
    def __init__(self, mode, comps):
        self.mode = mode
        self.comps = comps
        self.fields = Fields(comps)
        self.inhibitors = {}  # transition index -> places
        self.places = collections.OrderedDict()  # name -> initial tokens
        self.transitions = []  # (name, inputs, outputs) with read arcs as both
        self.unfired = []  # net transitions no valuation enables (abstracted away)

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

    def emit(self, name, groups, fn, ins=(), outs=()):
        """Adds the copies of one transition: fn(env) gives, for a valuation of the
        components @p groups, None (disabled) or (changes, extra outputs). Fields
        the outcome does not depend on are not read (don't care); the others
        are read (input and output arc) or changed. Returns the number of copies."""
        groups = sorted(set(groups), key=list(self.comps).index)
        results = []
        for values in itertools.product(*[self.comps[g] for g in groups]):
            env = dict(zip(groups, values))
            fe = collections.OrderedDict()
            for g in groups:
                fe.update(self.fields.of(g, env[g]))
            r = fn(env)
            if r is None:
                results.append((fe, None))
                continue
            changes, extra = r
            for g in ("W1", "W2"):
                if g in changes and phase(env[g]) != "Committed" and \
                        phase(changes[g]) == "Committed":
                    extra = list(extra) + ["EVER:R%s:committed" % g[1]]
            fnew = {}
            for g, v in changes.items():
                fnew.update(self.fields.of(g, v))
            delta = tuple((f, x) for f, x in fnew.items() if fe[f] != x)
            results.append((fe, (delta, tuple(extra))))
        fields = list(results[0][0]) if results else []
        changed = {f for _, o in results if o for f, _ in o[0]}
        keep = list(fields)
        for f in fields:
            if f in changed:
                continue
            cand = [k for k in keep if k != f]
            seen, ok = {}, True
            for fe, o in results:
                key = tuple(fe[k] for k in cand)
                if seen.setdefault(key, o) != o:
                    ok = False
                    break
            if ok:
                keep = cand
        emitted = set()
        for fe, o in results:
            if o is None:
                continue
            key = tuple(fe[k] for k in keep)
            if key in emitted:
                continue
            emitted.add(key)
            delta = dict(o[0])
            tin = list(ins) + [fplace(k, fe[k]) for k in keep]
            tout = list(outs) + [fplace(k, delta.get(k, fe[k])) for k in keep] + list(o[1])
            self.add("%s#%d" % (name, len(emitted)), tin, tout)
        return len(emitted)

    # -- one net transition, copied per valuation of what it reads and changes
    def net_transition(self, inst, t, competitors):
        robot = inst.robot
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
            assert a in ROBOT_ACTIONS[robot], (robot, a)
        deps = set()
        for lit in guard:
            deps |= pred_deps(robot, lit.lstrip("!"))
        for c in competitors:
            for lit in c["reads"]:
                deps |= pred_deps(robot, lit.lstrip("!"))
        if effects:
            deps |= {"W%d" % robot, "S%d" % robot}
            if robot == 1 and any(a == "SendFoulTaken" for _, _, a in effects):
                deps.add("K1")

        def fn(env):
            if not all(literal(robot, lit, env) for lit in guard):
                return None
            if self.blocked(inst, t, competitors, env):
                return None
            changes, extra = {}, []
            for i, q, a in effects:
                w = changes.get("W%d" % robot, env["W%d" % robot])
                ok, w2, msgs = act(robot, w, a)
                changes["W%d" % robot] = w2
                if ok and a in TIMER_ACTIONS:
                    changes["S%d" % robot] = "fresh"
                if ok and a == "SendFoulTaken" and robot == 1:
                    changes["K1"] = 1
                extra.append(i.p(q + ("~ok" if ok else "~failed")))
                extra += ["CH:R%d>R%d:%s" % (robot, 3 - robot, m) for m in msgs]
            return changes, extra + self.observers(inst, src, label)

        fired = 0
        for way in ways:
            ins = [inst.p(src)] + [i.p(q) for i, q in way]
            outs = [i.p(q) for i, q in into]
            fired += self.emit("%s[%s]" % (inst.p(label), "|".join(q for _, q in way)),
                               deps, fn, ins, outs)
        if not fired:
            self.unfired.append("R%d/%s:%s" % (robot, inst.path, label))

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
            if all(literal(inst.robot, lit, env) for lit in c["reads"]):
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


def compose(mode, nets_dir, dropped, reorder=False, stop=True):
    comps = components(mode)
    cache = {}
    r1 = instantiate(1, "TakeFoul", "TakeFoul", nets_dir, cache, dropped)
    r2 = instantiate(2, "ReceiveFoul", "ReceiveFoul", nets_dir, cache, dropped)
    c = Composer(mode, comps)
    c.reorder = reorder
    c.stop = stop
    c.events = {}
    for inst in list(all_instances(r1)) + list(all_instances(r2)):
        for q, a in inst.actions.items():
            what = q.split(".", 1)[1].split("#")[0]
            c.events[(inst.net.name, q)] = (one_shot(nets_dir, what, cache, dropped)[1]
                                            if what.startswith("Behavior") else
                                            ACTION_EVENTS.get(a, a.replace("Send", "", 1) + "Sent"))
    # Initial marking: each root's initial place and what it enters, every
    # component's initial value. TakeFoul's first step (T2: !OurPenalty) is a
    # net transition like any other.
    for root in (r1, r2):
        for i, q in entered(root, root.net.initial):
            c.place(i.p(q), 1)
            assert q not in i.actions, "no action runs before the first transition"
    initial = dict(f for comp in comps for f in c.fields.of(comp, INITIAL[comp]))
    for field, values in c.fields.domains().items():
        for v in values:
            c.place(fplace(field, v), 1 if v == initial[field] else 0)
    c.robot(r1)
    c.robot(r2)
    world(c, r1, r2)
    return c, r1, r2


# ---------------------------------------------------------------- channel, timers, world

def world(c, r1, r2):
    mode = c.mode
    live = ["WORLD=live"] if mode == "lossy" else []
    lossy = mode == "lossy"
    # Messages: delivered in any order after any delay, or (lossy) lost.
    for sender, kinds in MESSAGES.items():
        to = 3 - sender
        for kind in kinds:
            msg = c.place("CH:R%d>R%d:%s" % (sender, to, kind))
            wt = "W%d" % to
            # Without loss the channel is FIFO (one DDS writer per robot): a
            # message waits for those sent before it.
            earlier = [] if lossy or c.reorder else ["CH:R%d>R%d:%s" % (sender, to, k)
                                        for k in kinds[:kinds.index(kind)]]
            n = len(c.transitions)
            c.emit("DELIVER:" + msg[3:], [wt],
                   lambda env, to=to, wt=wt, kind=kind: ({wt: receive(to, env[wt], kind)}, []),
                   [msg])
            for i in range(n, len(c.transitions)):
                if earlier:
                    c.inhibitors[i] = earlier
            if lossy:
                c.add("LOSE:%s" % msg[3:], [msg], [])

    # WorldInfo samples: the partner's flags as they are now (samples travel in
    # order and faster than committed_wait); R2 notes R1's Committed flag.
    def sample_r2_r1(env):
        w1, w2, v1 = env["W1"], env["W2"], env["V1"]
        c_now = ("1" if committed_flag(w2) else "0") if phase(w1) == "Committed" else "none"
        new = (c_now, int(active(w2) and w2.ready), v1[2])
        return ({"V1": new}, []) if new != v1 else None

    def sample_r1_r2(env):
        w1, w2, v2, k1 = env["W1"], env["W2"], env["V2"], env["K1"]
        c_now = ("1" if committed_flag(w1) else "0") if phase(w2) == "Committed" else "none"
        new = (c_now, max(v2[1], k1), v2[2])
        w2n = note_partner_committed(w2) if committed_flag(w1) else w2
        return ({"V2": new, "W2": w2n}, []) if (new, w2n) != (v2, w2) else None

    c.emit("SAMPLE:R2>R1", ["W1", "W2", "V1"], sample_r2_r1)
    c.emit("SAMPLE:R1>R2", ["W1", "W2", "V2", "K1"], sample_r1_r2)
    if lossy:
        # teammate_timeout: no sample for 1 s (once per direction): the partner
        # is unknown (NotCommittedPartner), its flags unseen until the next sample.
        # Only while the robot is committed: before, the view is not read
        # (NotCommittedPartner needs Committed, Ready2ReceiveFoul is read in
        # BehaviorFoulTaker only) and the next sample would restore it.
        c.emit("STALE:R2>R1", ["V1", "W1"], lambda env: None if env["V1"][2] or phase(
            env["W1"]) != "Committed" else ({"V1": ("absent", 0, 1)}, []))
        c.emit("STALE:R1>R2", ["V2", "W2"], lambda env: None if env["V2"][2] or phase(
            env["W2"]) != "Committed" else ({"V2": ("absent", env["V2"][1], 1)}, []))
    # Protocol timers: "since the last step" expires once started.
    for robot in (1, 2):
        s = "S%d" % robot
        if lossy:
            # Only in the phases whose predicates read it: every step into
            # them restarts it, so an expiry elsewhere is never seen.
            w = "W%d" % robot
            c.emit("TIMER:R%d:last_step" % robot, [s, w], lambda env, s=s, w=w: (
                {s: "expired"}, []) if env[s] == "fresh" and phase(env[w]) in TIMED_PHASES
                else None)
        elif robot == 1:
            # Without loss only R1's request window (3 s) ends by time; the
            # timeouts never fire before what they wait for arrives.
            c.emit("TIMER:R1:request_window", ["S1", "W1"], lambda env: (
                {"S1": "expired"}, []) if env["S1"] == "fresh" and phase(env["W1"]) ==
                "Requesting" else None)
    if lossy:
        c.emit("TIMER:R2:request_lifetime", ["W2"], lambda env: (
            {"W2": env["W2"]._replace(pending=False)}, []) if env["W2"].pending else None)
    # The referee and the ball.
    c.add("WORLD:START", ["REF=announced"] + live, ["REF=started"] + live)
    c.add("WORLD:FoulTimeExpiring", ["REF=started"] + live, ["REF=expiring"] + live)
    if c.stop:
        for ref in ("announced", "started", "expiring"):
            c.add("WORLD:STOP@" + ref, ["REF=" + ref] + live, ["REF=stopped"] + live)
    taker = [i for i in all_instances(r1) if i.net.name == "BehaviorFoulTaker"][0]
    for k, catch in enumerate(("action.CatchBall", "action.CatchBall#2")):
        c.add("WORLD:ball_caught" + ("#%d" % (k + 1) if k else ""),
              [taker.p(catch), "BALL=spot"] + live, [taker.p(catch), "BALL=held"] + live)
    # The lane to the receiver (FoulPassLaneClear, BehaviorFoulTaker's choice):
    # an opponent may block it when the taker chooses, and the dribble may open it.
    choose = taker.p("ChooseFoulPlay")
    c.add("WORLD:lane_blocked", [choose, "LANE=clear"] + live, [choose, "LANE=blocked"] + live)
    dribble = taker.p("action.Dribble2PassLane")
    c.add("WORLD:lane_opens", [dribble, "LANE=blocked"] + live, [dribble, "LANE=clear"] + live)
    c.add("WORLD:ball_kicked", [taker.p("action.Kick2Foul"), "BALL=held"] + live,
          [taker.p("action.Kick2Foul"), "BALL=kicked"] + live)
    # BehaviorFoulTakerAlone, abstracted: after START the taker kicks alone
    # and raises FoulTaken, before the set-piece timer expires (TakeFoul, which
    # ticks before it, leaves it in the tick the timer expires: T9).
    alone = r1.p("behavior.BehaviorFoulTakerAlone")
    c.add("WORLD:kick_alone", [alone, "REF=started", "K1=0"] + live,
          [alone, "REF=started", "K1=1"] + live)
    if mode == "lossy":
        c.add("WORLD:freeze", ["WORLD=live"], ["WORLD=frozen"])


# ---------------------------------------------------------------- overview figure

def group_of(place):
    """The node of the overview a place belongs to."""
    if place.startswith("CH:"):
        return place
    if place.startswith(("R1/", "R2/")):
        return place.split(":")[0]
    if place.startswith(("OUTCOME:", "EVER:")):
        return None
    return place.split("=")[0].split(".")[0]


def owner_of(name):
    if name.startswith(("R1/", "R2/")):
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
            if g.startswith(("R1/", "R2/")):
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
    for robot, label in (("R1", "R1: the taker (TakeFoul)"),
                         ("R2", "R2: the receiver (ReceiveFoul)")):
        out.append('  subgraph cluster_%s { label="%s"; labelloc=t; style=rounded;'
                   % (robot, label))
        for n in sorted(nodes):
            if n.startswith(robot + "/"):
                out.append('    "%s" [shape=box label="%s"];' % (n, n.split("/")[-1]))
        for comp in ("W", "S", "V"):
            if comp + robot[1] in nodes:
                out.append('    "%s%s" [shape=ellipse style=filled fillcolor="#e8f0ff"];'
                           % (comp, robot[1]))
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


def classify(c, r1, r2, result):
    """The properties over every deadlock marking. With the freezable world
    (lossy) every deadlock has WORLD=frozen; it is also a deadlock of the live
    world when no world move would be enabled in it (and every deadlock of the
    live world is one of these: from it only the freeze can fire)."""
    end1 = [r1.p("GOAL_REACHED"), r1.p("GOAL_NOT_REACHED")]
    end2 = [r2.p("GOAL_REACHED"), r2.p("GOAL_NOT_REACHED")]
    rel1, rel2 = r1.p("behavior.BehaviorFoulTaker"), r2.p("behavior.BehaviorFoulReceiver")
    moves = world_moves(c)
    k = collections.defaultdict(list)
    outcomes, nets_outcomes = collections.Counter(), collections.Counter()
    episodes = collections.Counter()
    for m in result["deadlocks"]["examples"]:
        live = not any(all(at(m, p) for p in ins) for ins in moves)
        if not live:
            k["frozen_only"].append(m)
        designed = (any(at(m, p) for p in end1) and any(at(m, p) for p in end2)
                    and at(m, "W1.role=none") and at(m, "W2.role=none"))
        if live:
            k["live"].append(m)
            (k["designed"] if designed else k["bad_ends"]).append(m)
        if at(m, rel1) != at(m, rel2):
            k["one_sided"].append(m)
        elif at(m, rel1) and not live:
            k["both_waiting"].append(m)  # both in the relational behaviour, for the world
        if not live:
            continue
        # (c): the protocol's outcome, both committed (2.5.1) or not.
        o1, o2 = at(m, "EVER:R1:committed"), at(m, "EVER:R2:committed")
        outcomes["%s/%s" % ("committed" if o1 else "not", "committed" if o2 else "not")] += 1
        if o1 != o2:
            k["disagree"].append(m)
        # What the establishment macros returned (GOAL_REACHED / NOT).
        n1 = "reached" if at(m, "OUTCOME:R1:established") else "not"
        n2 = "reached" if at(m, "OUTCOME:R2:established") else "not"
        nets_outcomes["%s/%s" % (n1, n2)] += 1
        if n1 != n2:
            k["nets_disagree"].append(m)
        # What the roots (TakeFoul, ReceiveFoul) returned: the set piece's outcome.
        e1 = "reached" if at(m, r1.p("GOAL_REACHED")) else "not"
        e2 = "reached" if at(m, r2.p("GOAL_REACHED")) else "not"
        episodes["%s/%s" % (e1, e2)] += 1
        if e1 != e2 and o1 and o2:
            k["episode_disagree"].append(m)
    k["outcomes"] = dict(sorted(outcomes.items()))
    k["nets_outcomes"] = dict(sorted(nets_outcomes.items()))
    k["episodes"] = dict(sorted(episodes.items()))
    return k


def short(m):
    """A deadlock marking without the fields at their initial, idle values."""
    boring = {"W1.role=none", "W2.role=none", "V1.stale=0", "V2.stale=0", "BALL=spot",
              "LANE=clear"}
    return {p: n for p, n in sorted(m.items())
            if n and p not in boring and not p.endswith("=0") and not p.endswith("~ok")}


def run(args):
    here = os.path.dirname(os.path.abspath(__file__))
    nets_dir = args.nets or os.path.join(here, "..", "..", "cortex", "nets", "team")
    dropped = collections.defaultdict(list)
    for d in args.drop:
        net, label = d.split(":", 1)
        dropped[net].append(label)
    if not os.access(args.pnet, os.X_OK):
        sys.stderr.write("model check: no pnet at %s (build the target pnet)\n" % args.pnet)
        return 2
    os.makedirs(args.out, exist_ok=True)
    report = collections.OrderedDict()
    figures = collections.OrderedDict()
    failures = []
    start = time.time()
    total_states, bad, designed = 0, 0, 0
    for mode in args.compositions.split(","):
        t0 = time.time()
        c, r1, r2 = compose(mode, nets_dir, dropped, args.reorder_without_loss,
                            not args.no_stop)
        path = os.path.join(args.out, "static_pass_%s.pnml" % mode)
        write_pnml(c, path, "StaticPass_" + mode)
        if args.figure and mode == "lossy":
            with open(args.figure, "w") as f:
                f.write(overview_dot(c))
        t1 = time.time()
        proc = subprocess.run([args.pnet, "reach", path, "--json", "--no-liveness",
                               "--deadlock-examples", "0", "--max-states",
                               str(args.max_states)],
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                              universal_newlines=True)
        if proc.returncode != 0:
            sys.stderr.write(proc.stderr)
            sys.exit(2)
        result = json.loads(proc.stdout)
        t2 = time.time()
        if not result["complete"]:
            failures.append("%s: incomplete (more than %d states)" % (mode, args.max_states))
        k = classify(c, r1, r2, result)
        total_states += result["states"]
        bad += len(k["bad_ends"])
        designed += len(k["designed"])
        f = collections.OrderedDict([
            ("places", len(c.places)), ("transitions", len(c.transitions)),
            ("states", result["states"]), ("deadlocks", result["deadlocks"]["count"]),
            ("designed_ends", len(k["designed"])), ("undesigned_deadlocks", len(k["bad_ends"]))])
        if mode == "lossy":
            f["frozen_world_deadlocks"] = len(k["frozen_only"])
            f["one_sided_deadlocks"] = len(k["one_sided"])
            f["both_relational_frozen"] = len(k["both_waiting"])
        f["outcomes"] = k["outcomes"]
        f["establishment_outcomes"] = k["nets_outcomes"]
        f["set_piece_outcomes"] = k["episodes"]
        f["committed_set_piece_disagree"] = len(k["episode_disagree"])
        f["never_enabled"] = len(c.unfired)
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
                failures.append("(c) %s: %d ends where only one robot committed, e.g. %s" % (
                    mode, len(k["disagree"]), json.dumps(short(k["disagree"][0]))))
        if args.verbose:
            for name in ("bad_ends", "one_sided", "disagree", "nets_disagree",
                         "episode_disagree"):
                for m in k[name][:args.verbose]:
                    sys.stderr.write("%s %s: %s\n" % (mode, name, json.dumps(short(m))))
    out = collections.OrderedDict([("states", total_states), ("deadlocks", bad),
                                   ("designed_ends", designed)])
    out.update(report)
    out["compositions"] = figures
    out["never_enabled"] = sorted(set(c.unfired))
    out["variant"] = {"dropped_transitions": args.drop,
                      "reorder_without_loss": args.reorder_without_loss,
                      "stop": not args.no_stop}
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
    ap.add_argument("--max-states", type=int, default=5000000)
    ap.add_argument("--verbose", type=int, default=0, metavar="N",
                    help="print N example markings of each kind on stderr")
    sys.exit(run(ap.parse_args()))


if __name__ == "__main__":
    main()
