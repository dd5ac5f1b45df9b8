"""Kanban manufacturing system (Ciardo and Tilgner, 1996) in the form of the
PRISM case study kanban.sm: four cells, N kanbans per cell, all transitions
exponential and single-server. Writes kanban/kanban-N.pnml for N = 1..8 (N = 6:
11 261 376 states, the largest the solver targets; N = 8: 133 865 325, for
`pnet simulate`).

Cell i: kanban_i (free kanbans), m_i (parts being machined), back_i (parts
to redo), out_i (finished parts). Rates as in kanban.sm.
"""

import os

from pipe2 import Net

RATES = dict(in1=1.0, out4=0.9, synch123=0.4, synch234=0.5, back=0.3,
             redo=[0.36, 0.42, 0.39, 0.33], ok=[0.84, 0.98, 0.91, 0.77])


def kanban(n):
    net = Net("kanban-%d" % n, columns=4)
    for i in range(1, 5):
        net.place("kanban%d" % i, n)
        net.place("m%d" % i)
        net.place("back%d" % i)
        net.place("out%d" % i)
    net.timed("in1", RATES["in1"], inputs=["kanban1"], outputs=["m1"])
    for i in range(1, 5):
        net.timed("redo%d" % i, RATES["redo"][i - 1], inputs=["m%d" % i], outputs=["back%d" % i])
        net.timed("back%d_ok" % i, RATES["back"], inputs=["back%d" % i], outputs=["m%d" % i])
        net.timed("ok%d" % i, RATES["ok"][i - 1], inputs=["m%d" % i], outputs=["out%d" % i])
    # Cell 1 hands a part to cells 2 and 3 when both have a free kanban.
    net.timed("synch1_23", RATES["synch123"], inputs=["out1", "kanban2", "kanban3"],
              outputs=["kanban1", "m2", "m3"])
    # Cells 2 and 3 hand their parts together to cell 4.
    net.timed("synch23_4", RATES["synch234"], inputs=["out2", "out3", "kanban4"],
              outputs=["kanban2", "kanban3", "m4"])
    net.timed("exit4", RATES["out4"], inputs=["out4"], outputs=["kanban4"])
    return net


if __name__ == "__main__":
    here = os.path.dirname(os.path.abspath(__file__))
    for n in range(1, 9):
        kanban(n).write(os.path.join(here, "kanban", "kanban-%d.pnml" % n))
