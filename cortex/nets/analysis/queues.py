"""Queues with closed forms, for tests of the GSPN solver:

- mmck.pnml: M/M/c/K, arrivals (rate 2) blocked by an inhibitor arc at K = 8
  customers, c = 3 servers of rate 0.75 as the marking-dependent rate
  0.75*min(#(customers),3).
- mm1k.pnml: M/M/1/K, arrivals at rate 1 blocked by an inhibitor arc at
  K = 5 customers, one server of rate 1.5: p_n proportional to (2/3)^n.
- mminf.pnml: M/M/infinity, arrivals at rate 3, an infinite-server service
  transition of rate 1 per customer; an inhibitor arc at 40 customers keeps
  the chain finite (P(N >= 40) < 1e-26 for Poisson(3)).
- erlang.pnml: four exponential stages of rate 2 in a row, then an absorbing
  place: the time to absorption is Erlang(4, 2), mean 2.
- switch.pnml: the thesis' Figure 3 GSPN (2.1.3): p1 feeds two timed
  transitions into p2, immediate tI1 moves p2 to p3, and p3 has the
  conflicting immediates tI2 (back to p1, weight 1) and tI3 (p3 to p3,
  weight 3): a loop of immediates that can be left.
"""

import os

from pipe2 import Net


def mmck():
    net = Net("mmck", columns=3)
    net.place("customers")
    net.timed("arrive", 2.0, outputs=["customers"], inhibitors={"customers": 8})
    net.timed("serve", "0.75*min(#(customers),3)", inputs=["customers"])
    return net


def mm1k():
    net = Net("mm1k", columns=3)
    net.place("customers")
    net.timed("arrive", 1.0, outputs=["customers"], inhibitors={"customers": 5})
    net.timed("serve", 1.5, inputs=["customers"])
    return net


def mminf():
    net = Net("mminf", columns=3)
    net.place("customers")
    net.timed("arrive", 3.0, outputs=["customers"], inhibitors={"customers": 40})
    net.timed("serve", 1.0, inputs=["customers"], infinite=True)
    return net


def erlang():
    net = Net("erlang", columns=5)
    for k in range(5):
        net.place("stage%d" % k, 1 if k == 0 else 0)
    for k in range(4):
        net.timed("phase%d" % k, 2.0, inputs=["stage%d" % k], outputs=["stage%d" % (k + 1)])
    return net


def switch():
    net = Net("switch", columns=3)
    net.place("p1", 1)
    net.place("p2")
    net.place("p3")
    net.timed("tE1", 1.0, inputs=["p1"], outputs=["p2"])
    net.timed("tE2", 3.0, inputs=["p1"], outputs=["p2"])
    net.immediate("tI1", inputs=["p2"], outputs=["p3"])
    net.immediate("tI2", inputs=["p3"], outputs=["p1"], weight=1.0)
    net.immediate("tI3", inputs=["p3"], outputs=["p3"], weight=3.0)
    return net


if __name__ == "__main__":
    here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "queues")
    for build in (mmck, mm1k, mminf, erlang, switch):
        net = build()
        net.write(os.path.join(here, net.id + ".pnml"))
