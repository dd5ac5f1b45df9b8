"""Cyclic polling system (Ibe and Trivedi, 1990) in the form of the PRISM case
study polling (pollN.sm): one server visits N stations in turn, each station
holds at most one job. Writes polling/polling-N.pnml for N = 3, 5, 10 and 15.

The server at station i is either polling it (poll_i: it looks, at rate gamma,
and either moves on when the station is empty or starts serving) or serving
it (serve_i: the job is done at rate mu and the server moves on). Jobs arrive
at an empty station at rate lambda = mu / N. With gamma = 200 against mu = 1
the chain is stiff: the switches are two orders of magnitude faster than the
rest, which is what stalls an over-relaxed Gauss-Seidel
(docs/measurements-gspn.md). N stations give 1.5 N 2^N tangible states
(737 280 for N = 15).
"""

import os

from pipe2 import Net

GAMMA = 200.0  # the server's switch (poll) rate
MU = 1.0  # service rate


def polling(n):
    net = Net("polling-%d" % n, columns=4)
    lam = MU / n
    for i in range(1, n + 1):
        net.place("poll%d" % i, 1 if i == 1 else 0)
        net.place("serve%d" % i)
        net.place("empty%d" % i, 1)
        net.place("full%d" % i)
    for i in range(1, n + 1):
        nxt = i % n + 1
        net.timed("arrive%d" % i, lam, inputs=["empty%d" % i], outputs=["full%d" % i])
        net.timed("skip%d" % i, GAMMA, inputs=["poll%d" % i], outputs=["poll%d" % nxt],
                  reads=["empty%d" % i])
        net.timed("start%d" % i, GAMMA, inputs=["poll%d" % i], outputs=["serve%d" % i],
                  reads=["full%d" % i])
        net.timed("done%d" % i, MU, inputs=["serve%d" % i, "full%d" % i],
                  outputs=["poll%d" % nxt, "empty%d" % i])
    return net


if __name__ == "__main__":
    here = os.path.dirname(os.path.abspath(__file__))
    for n in (3, 5, 10, 15):
        polling(n).write(os.path.join(here, "polling", "polling-%d.pnml" % n))
