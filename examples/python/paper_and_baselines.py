#!/usr/bin/env python3
"""sgfpt from Python: the paper's fully soft adaptive case, then SGFPT beside the baseline laws.

    PYTHONPATH=<build>/python /usr/bin/python3 examples/python/paper_and_baselines.py [OUT_DIR]

(for an installed sgfpt: PYTHONPATH=<prefix>/lib/python3/dist-packages). Writes
OUT_DIR/fully_soft_adaptive.png and OUT_DIR/laws.png (default: the current directory) and
prints each law's tracking metrics.
"""

import json
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files, no display
import matplotlib.pyplot as plt
import pandas as pd

import sgfpt

HERE = os.path.dirname(os.path.abspath(__file__))
EXPERIMENTS = os.path.join(HERE, "..", "..", "experiments")


def paper_case(out):
    r = sgfpt.run(os.path.join(EXPERIMENTS, "paper", "fully_soft_adaptive.json"))
    s = r.series
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    for j, colour in ((1, "#0072B2"), (2, "#D55E00")):
        top.plot(s["t"], s[f"q{j}"], color=colour, label=f"q{j}")
        top.plot(s["t"], s[f"q{j}_nom"], color=colour, linestyle="--", label=f"q{j} nominal")
        bottom.semilogy(s["t"], (s[f"q{j}"] - s[f"q{j}_nom"]).abs(), color=colour, label=f"|e{j}|")
    top.set_ylabel("q (rad)")
    bottom.set_ylabel("|q - q nominal| (rad)")
    bottom.set_xlabel("t (s)")
    top.legend(ncol=4, fontsize=8)
    bottom.legend(fontsize=8)
    top.set_title(f"fully soft model, SGFPT adaptive: {r.summary['status']}, "
                  f"max |e| = {max(r.summary['metrics']['max_abs_error']):.2e} rad for t >= "
                  f"{r.summary['metrics']['from']} s")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fully_soft_adaptive.png"), dpi=120)
    plt.close(fig)


def laws(out):
    # The nominal runs of the comparison suite: each law at its tuned gains on the same plant.
    with open(os.path.join(EXPERIMENTS, "compare", "pendulum.suite.json")) as f:
        suite = json.load(f)
    rows = []
    fig, ax = plt.subplots(figsize=(9, 4))
    # Okabe-Ito colours; dashed where a law's curve may lie on another's (the tuner is inert at
    # the tuned A = -2, so fpt_sgfpt_tuner is fpt_sgfpt's curve).
    styles = [("#E69F00", "-"), ("#0072B2", "-"), ("#56B4E9", "--"), ("#D55E00", "-"), ("#009E73", "-")]
    for d, (colour, line) in zip(suite["experiments"], styles * 4):
        r = sgfpt.run(d)
        s = r.series
        label = d["name"].removeprefix("nominal_")
        ax.semilogy(s["t"], (s["q1"] - s["q1_nom"]).abs(), label=label, linewidth=1,
                    color=colour, linestyle=line)
        m = r.summary["metrics"]
        rows.append({"law": label, "status": r.summary["status"], "max|e1|": m["max_abs_error"][0],
                     "max|e2|": m["max_abs_error"][1], "rms e1": m["rms_error"][0],
                     "effort 1": m["effort"][0]})
    ax.set_xlabel("t (s)")
    ax.set_ylabel("|e1| (rad)")
    ax.set_title("pendulum, fully soft model: SGFPT and the baselines")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "laws.png"), dpi=120)
    plt.close(fig)
    with pd.option_context("display.float_format", "{:.3e}".format):
        print(pd.DataFrame(rows).to_string(index=False))


if __name__ == "__main__":
    out = sys.argv[1] if len(sys.argv) > 1 else "."
    os.makedirs(out, exist_ok=True)
    paper_case(out)
    laws(out)
    print(f"figures in {out}: fully_soft_adaptive.png, laws.png")
