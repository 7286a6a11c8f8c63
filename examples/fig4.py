#!/usr/bin/env python3
"""The paper's Fig. 4 from the Python API: the continuous TSM law (45) on the
two-link arm with the disturbance 3 sin t (Yu, Yu, Shirinzadeh, Man 2005,
Section 5), with the analytic bounds of eqs. (33), (41), (42) as dashed lines.

    PYTHONPATH=build/python python3 examples/fig4.py [-o fig4.png]

Exits 1 if the run misses the spec's accuracy bands (so CI notices a change).
"""
import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")  # a file, no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import tsm_tune  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-o", "--output", default="fig4.png", help="figure file (PNG, SVG, PDF)")
    args = parser.parse_args()

    spec = tsm_tune.Spec.load(str(ROOT / "problems" / "yu2005_fig4.json"))
    bounds = tsm_tune.analyze(spec)["joints"]
    run = tsm_tune.simulate(spec)

    rows = [("q_error", "|q - q_d| [rad]", "q_error_bound", "eq. (42)"),
            ("qdot_error", "|qdot - qdot_d| [rad/s]", "qdot_error_bound", "eq. (41)"),
            ("s", "|s| (eq. 13)", "delta", "Delta, eq. (33)"),
            ("tau", "tau [N m]", None, None)]
    fig, axes = plt.subplots(len(rows), spec.dof, figsize=(10, 11), sharex=True)
    for r, (name, label, bound, source) in enumerate(rows):
        for j in range(spec.dof):
            ax = axes[r, j]
            values = getattr(run, name)[:, j]
            if bound:
                ax.semilogy(run.t, np.maximum(np.abs(values), 1e-12))
                ax.axhline(bounds[j][bound], ls="--", color="k", lw=0.8,
                           label=f"{source}: {bounds[j][bound]:.3g}")
                ax.legend(loc="upper right", fontsize=8)
            else:
                ax.plot(run.t, values)
            ax.set_ylabel(label)
            ax.set_title(f"joint {j + 1}" if r == 0 else "")
            ax.grid(True, alpha=0.3)
    for j in range(spec.dof):
        axes[-1, j].set_xlabel("t [s]")
    fig.suptitle("Fig. 4: continuous TSM (45), disturbance 3 sin t")
    fig.tight_layout()
    fig.savefig(args.output, dpi=90)

    joints = run.metrics["joints"]
    specs = spec.to_dict()["specs"]
    ok = all(joints[j]["final_abs_q_error"] <= specs["q_error"][j] and
             joints[j]["final_abs_qdot_error"] <= specs["qdot_error"][j] for j in range(spec.dof))
    for j in range(spec.dof):
        print(f"joint {j + 1}: final |q~| {joints[j]['final_abs_q_error']:.3g} rad "
              f"(spec {specs['q_error'][j]:g}), final |q~dot| "
              f"{joints[j]['final_abs_qdot_error']:.3g} rad/s (spec {specs['qdot_error'][j]:g})")
    print(f"figure written to {args.output}")
    return 0 if ok else 1


if __name__ == "__main__":
    raise SystemExit(main())
