#!/usr/bin/env python3
"""Converts the real Panda excitation log of Gaz et al. (RA-L 2019; repository
marcocognetti/FrankaEmikaPandaDynModel, GPL-3, not committed here) to the CSV that
examples/identify_gaz19_panda.json reads: one line per sample with t, q1..q7, qd1..qd7,
tau1..tau7.

Usage: gaz19_log_to_csv.py RBT_LOG_DIR OUT.csv
RBT_LOG_DIR is matlab/data/Exciting_Traj/Trajectory_1/rbt_log of that repository; its
exciting_traj_{time,positions,velocity,torques}.txt hold one value per line, the joints of
a sample on consecutive lines.
"""
import pathlib
import sys


def column(path):
    return [float(x) for x in path.read_text().split()]


def main():
    src, out = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    t = column(src / "exciting_traj_time.txt")
    q, qd, tau = (column(src / f"exciting_traj_{n}.txt") for n in ("positions", "velocity", "torques"))
    n = len(t)
    if not (len(q) == len(qd) == len(tau) == 7 * n):
        sys.exit(f"{src}: expected 7 values per sample for {n} samples")
    names = [f"{c}{j}" for c in ("q", "qd", "tau") for j in range(1, 8)]
    with out.open("w") as f:
        f.write("t," + ",".join(names) + "\n")
        for k in range(n):
            row = q[7 * k:7 * k + 7] + qd[7 * k:7 * k + 7] + tau[7 * k:7 * k + 7]
            f.write(f"{t[k]:.6f}," + ",".join(f"{v:.9g}" for v in row) + "\n")


if __name__ == "__main__":
    main()
