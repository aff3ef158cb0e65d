#!/usr/bin/python3
"""The law comparison of experiments/compare (run by scripts/compare.sh; standard library only).

  compare_study.py tuning OUTDIR          writes experiments/compare/<plant>.tuning.suite.json
  compare_study.py select TUNING_DIR...   reads the tuning suites' summary.csv, writes
                                          experiments/compare/<plant>.suite.json and tuned.md
  compare_study.py tables RESULTS_DIR     results/compare/tables.md from stats.csv, compare.csv

One procedure for every law (so no law is tuned by hand): a small grid over the law's gains on
a *tuning* trajectory and eight tuning plants drawn from the evaluation's distribution with
another seed, Λ from one range for all; the chosen gains are the grid point with the least worst-case (over the tuning
plants) sum over joints of the rms error (t >= metrics.from), among the points ok on every
tuning plant whose peak torque and torque variation stay within 2x and 3x those of the ideal
computed-torque runs (exact model, no adaptation, the paper's kinematic block) on the same
trajectory; when none qualifies, the least worst-case rms among the ok points. The
evaluation is a Monte Carlo over the plant's parameters on a different trajectory, the same
samples (seed, parameter order) for every law.
"""
import copy
import csv
import json
import math
import os
import random
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
EXPERIMENTS = os.path.join(HERE, "..", "experiments", "compare")
PI = math.pi
DEG = PI / 180.0


def harmonic(offset, amplitude, omega, phase=0.0):
    return {"offset": offset, "terms": [{"amplitude": amplitude, "omega": omega, "phase": phase}]}


def one_minus_cos(amplitude, omega):  # amplitude (1 - cos omega t)
    return harmonic(amplitude, amplitude, omega, -PI / 2)


# The plants: evaluation descriptor (trajectory, plant, model, integrator), tuning trajectory
# and plant, Monte Carlo parameters, and each law's gain grid.
PLANTS = {
    "pendulum": {
        "title": "the paper's pendulum, fully soft model (m^, L^, g^ = 1, 1, 10)",
        "base": {
            "duration": 10.0,
            "plant": {"kind": "pendulum", "m": 0.5, "L": 1.5, "g": 9.81},
            "trajectory": {"q1": harmonic(0.9, 0.3, 1.2), "q2": harmonic(0.0, 0.5, 0.9)},
            "initial_state": {"q": [0.95, -0.05], "qdot": [0.0, 0.0]},
            "model": {"kind": "fully_soft"},
            "integrator": {"kind": "euler", "step": 1e-4},
            "metrics": {"from": 2.0},
            "output": {"every": 10},
        },
        "tuning": {
            "trajectory": {"q1": harmonic(1.0, 0.25, 0.8), "q2": harmonic(0.0, 0.4, 1.1, 0.3)},
            "initial_state": {"q": [1.05, 0.07], "qdot": [0.0, 0.0]},
        },
        "monte_carlo": {"/plant/m": {"uniform": [0.4, 0.6]}, "/plant/L": {"uniform": [1.2, 1.8]}},
        "gamma": [0.1, 0.1],
    },
    "arm": {
        "title": "the two-link arm of Slotine & Li's example 9.2, analytic model at the nominal parameters",
        "base": {
            "duration": 5.0,
            "plant": {"kind": "two_link_arm"},
            "trajectory": {"q1": one_minus_cos(30 * DEG, 2 * PI), "q2": one_minus_cos(45 * DEG, 2 * PI)},
            "initial_state": {"q": [0.0, 0.0], "qdot": [0.0, 0.0]},
            "model": {"kind": "analytic", "m1": 1.0, "l1": 1.0, "me": 2.0, "delta_e": 30 * DEG,
                      "I1": 0.12, "lc1": 0.5, "Ie": 0.25, "lce": 0.6},
            "integrator": {"kind": "rk4", "step": 2.5e-4},
            "metrics": {"from": 1.0},
            "output": {"every": 10},
        },
        "tuning": {
            "trajectory": {"q1": one_minus_cos(0.4, 5.0), "q2": one_minus_cos(0.6, 4.0)},
            "initial_state": {"q": [0.0, 0.0], "qdot": [0.0, 0.0]},
        },
        "monte_carlo": {"/plant/m1": {"uniform": [0.8, 1.2]}, "/plant/me": {"uniform": [1.6, 2.4]},
                        "/plant/I1": {"uniform": [0.096, 0.144]}, "/plant/Ie": {"uniform": [0.2, 0.3]},
                        "/plant/lc1": {"uniform": [0.4, 0.6]}, "/plant/lce": {"uniform": [0.48, 0.72]}},
        "gamma": [0.03, 0.05, 0.1, 0.3],
    },
}

LAWS = ["fpt_none", "fpt_sgfpt", "fpt_sgfpt_tuner", "slotine_li", "sliding_mode"]
BASELINE = "fpt_sgfpt_tuner"  # the paper's controller: the reference of the paired ratios
SAMPLES, SEED = 100, 2026
# One bandwidth range for every law: Λ up to the textbook's 20 1/s. With noise-free sensors a
# higher gain always tracks better until sampling limits it, so an open grid would only
# compare how far each law's grid reaches.
LAMBDAS = [2.5, 5.0, 10.0, 20.0]


TUNING_PLANTS, TUNING_SEED = 8, 7


def tuning_plants(plant):
    """TUNING_PLANTS plants drawn from the evaluation's distribution with another seed (Python's
    random.Random(TUNING_SEED), so the tuning never sees the evaluation's samples)."""
    rng = random.Random(TUNING_SEED)
    out = []
    for _ in range(TUNING_PLANTS):
        p = copy.deepcopy(PLANTS[plant]["base"]["plant"])
        for pointer, dist in PLANTS[plant]["monte_carlo"].items():
            a, b = dist["uniform"]
            p[pointer.rsplit("/", 1)[1]] = round(rng.uniform(a, b), 6)
        out.append(p)
    return out


def controller(law, plant, gains):
    """The `controller` object of a law with its gains; `kinematics` for fpt."""
    spec = PLANTS[plant]
    c = {"period": 1e-3, "model": copy.deepcopy(spec["base"]["model"])}
    kin = None
    if law.startswith("fpt"):
        c["law"] = "fpt"
        kin = {"lambda": gains["lambda"]}
        if law == "fpt_none":
            c["adaptation"] = {"kind": "none"}
        else:
            c["adaptation"] = {"kind": "sgfpt", "A": gains["A"],
                               "sigmoid": {"kind": "atanh_tanh", "D": 0.3}}
            if law == "fpt_sgfpt_tuner":
                c["adaptation"]["tuner"] = {"kind": "forgetting_buffer"}
    elif law == "slotine_li":
        c.update({"law": "slotine_li", "lambda": gains["lambda"], "KD": gains["KD"],
                  "gamma": gains["gamma"]})
    else:
        c.update({"law": "sliding_mode", "lambda": gains["lambda"], "K": gains["K"],
                  "phi": gains["phi"]})
    return c, kin


def descriptor(name, law, plant, gains, tuning=False):
    spec = PLANTS[plant]
    b = spec["base"]
    d = {"name": name, "duration": b["duration"], "plant": copy.deepcopy(b["plant"]),
         "trajectory": copy.deepcopy(b["trajectory"]),
         "initial_state": copy.deepcopy(b["initial_state"]),
         "integrator": copy.deepcopy(b["integrator"]), "metrics": copy.deepcopy(b["metrics"]),
         "output": copy.deepcopy(b["output"])}
    if tuning:
        t = spec["tuning"]
        d.update({"trajectory": copy.deepcopy(t["trajectory"]),
                  "initial_state": copy.deepcopy(t["initial_state"]),
                  "output": {"every": 100}})
    d["controller"], kin = controller(law, plant, gains)
    if kin is not None:
        d["kinematics"] = kin
    return d


def grid(law, plant):
    """The law's gain grid as (start gains, {pointer: values})."""
    n = 2
    gamma = PLANTS[plant]["gamma"]
    if law == "fpt_none":
        return {"lambda": 4.0}, {"/kinematics/lambda": LAMBDAS}
    if law in ("fpt_sgfpt", "fpt_sgfpt_tuner"):
        return {"lambda": 4.0, "A": -8.0}, {"/controller/adaptation/A": [-2.0, -4.0, -8.0, -16.0],
                                             "/kinematics/lambda": LAMBDAS}
    if law == "slotine_li":
        return ({"lambda": 20.0, "KD": [100.0] * n, "gamma": gamma},
                {"/controller/lambda": LAMBDAS,
                 "/controller/KD": [[k] * n for k in (10.0, 30.0, 100.0, 300.0)],
                 "/controller/gamma": [[g * s for g in gamma] for s in (0.1, 1.0, 10.0)]})
    return ({"lambda": 20.0, "K": [10.0] * n, "phi": 0.05},
            {"/controller/lambda": LAMBDAS,
             "/controller/K": [[k] * n for k in (3.0, 10.0, 30.0)],
             "/controller/phi": [0.01, 0.05, 0.2]})


def write_json(path, value):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        json.dump(value, f, indent=2)
        f.write("\n")
    os.replace(tmp, path)


def tuning():
    for plant in PLANTS:
        blocks = []
        for law in LAWS:
            start, params = grid(law, plant)
            params = dict(params)
            params["/plant"] = tuning_plants(plant)  # fastest: the tuning plants
            blocks.append({"name": law, "base": descriptor(law, law, plant, start, tuning=True),
                           "parameters": params})
        ideals = []
        for i, p in enumerate(tuning_plants(plant)):
            ideal = descriptor(f"ideal_{i}", "fpt_none", plant, {"lambda": 4.0}, tuning=True)
            ideal["controller"]["model"] = {"kind": "exact"}
            ideal["plant"] = copy.deepcopy(p)
            ideals.append(ideal)
        suite = {"name": plant + "_tuning",
                 "description": "Gain tuning of every law on the tuning trajectory and plant "
                                "(scripts/compare_study.py); 'ideal' is the computed torque with "
                                "the exact model that sets the torque caps.",
                 "experiments": ideals, "grid": blocks}
        write_json(os.path.join(EXPERIMENTS, plant + ".tuning.suite.json"), suite)


def read_summary(directory):
    with open(os.path.join(directory, "summary.csv")) as f:
        return list(csv.DictReader(f))


def joints(row, metric):
    out, j = [], 1
    while f"{metric}_{j}" in row:
        out.append(float(row[f"{metric}_{j}"]) if row[f"{metric}_{j}"] != "" else math.inf)
        j += 1
    return out


def select(tuning_dirs):
    chosen = {}
    lines = ["# Tuned gains (written by scripts/compare_study.py select)", "",
             "The grid point whose worst sum of rms errors (t >= metrics.from) over the eight tuning",
             "plants is least, among the points that are ok on all of them and within the torque caps",
             "(peak |Q| <= 2x, torque variation <= 3x the largest of the ideal computed-torque runs),",
             "per law and plant. Gain points count as ok only when ok on every tuning plant.", ""]
    for directory in tuning_dirs:
        plant = os.path.basename(os.path.normpath(directory)).replace("_tuning", "")
        rows = read_summary(directory)
        ideals = [r for r in rows if r["run"].startswith("ideal_")]
        cap_q = [2 * max(x) for x in zip(*(joints(r, "max_abs_torque") for r in ideals))]
        cap_tv = [3 * max(x) for x in zip(*(joints(r, "torque_variation") for r in ideals))]
        lines += [f"## {plant}", "", "| law | gains | worst sum rms [rad] | within caps | ok points |",
                  "|---|---|---|---|---|"]
        chosen[plant] = {}
        for law in LAWS:
            start, params = grid(law, plant)
            block = [r for r in rows if r["block"] == law]
            # One candidate per gain point: its runs on every tuning plant.
            points = {}
            for r in block:
                points.setdefault(tuple(r[p] for p in params), []).append(r)
            ok = [rs for rs in points.values() if all(r["status"] == "ok" for r in rs)]
            within = [rs for rs in ok if all(
                all(q <= c for q, c in zip(joints(r, "max_abs_torque"), cap_q)) and
                all(v <= c for v, c in zip(joints(r, "torque_variation"), cap_tv)) for r in rs)]
            pool = within or ok
            worst = lambda rs: max(sum(joints(r, "rms_error")) for r in rs)
            best = min(pool, key=lambda rs: (worst(rs), rs[0]["run"]))
            gains = dict(start)
            for pointer in params:
                key = pointer.rsplit("/", 1)[1]
                gains[key] = json.loads(best[0][pointer])
            chosen[plant][law] = gains
            shown = ", ".join(f"{k} = {json.dumps(v)}" for k, v in gains.items())
            lines.append(f"| {law} | {shown} | {worst(best):.3g} | "
                         f"{'yes' if within else 'no (none is)'} | {len(ok)} of {len(points)} |")
        lines.append("")
        blocks, listed = [], []
        for law in LAWS:
            blocks.append({"name": law, "base": descriptor(law, law, plant, chosen[plant][law]),
                           "samples": SAMPLES, "seed": SEED,
                           "parameters": PLANTS[plant]["monte_carlo"]})
            listed.append(descriptor("nominal_" + law, law, plant, chosen[plant][law]))
        suite = {"name": plant + "_compare",
                 "description": f"The laws on {PLANTS[plant]['title']}, at their tuned gains "
                                f"(tuned.md): nominal runs, then a Monte Carlo of {SAMPLES} "
                                "samples of the plant's parameters, paired across laws.",
                 "experiments": listed, "monte_carlo": blocks}
        write_json(os.path.join(EXPERIMENTS, plant + ".suite.json"), suite)
    path = os.path.join(EXPERIMENTS, "tuned.md")
    with open(path + ".tmp", "w") as f:
        f.write("\n".join(lines))
    os.replace(path + ".tmp", path)


def tables(results):
    metrics = ["max_abs_error", "rms_error", "effort", "torque_variation"]
    out = ["# Law comparison tables (written by scripts/compare_study.py tables)", ""]
    for plant in PLANTS:
        d = os.path.join(results, plant)
        with open(os.path.join(d, "stats.csv")) as f:
            stats = list(csv.DictReader(f))
        with open(os.path.join(d, "compare.csv")) as f:
            compare = list(csv.DictReader(f))
        out += [f"## {plant}: {PLANTS[plant]['title']}", "",
                f"Median [95 % bootstrap interval] over the {SAMPLES} Monte Carlo samples, ok runs only.", ""]
        out += ["| law | joint | n ok | " + " | ".join(metrics) + " |",
                "|---|---|---|" + "---|" * len(metrics)]
        for law in LAWS:
            for j in ("1", "2"):
                cells = []
                n_ok = ""
                for m in metrics:
                    r = next((s for s in stats if s["block"] == law and s["metric"] == m
                              and s["joint"] == j), None)
                    if r is None:
                        cells.append("")
                        continue
                    n_ok = r["n_ok"]
                    cells.append(f"{float(r['median']):.3g} [{float(r['ci95_low']):.3g}, "
                                 f"{float(r['ci95_high']):.3g}]")
                out.append(f"| {law} | {j} | {n_ok} | " + " | ".join(cells) + " |")
        out += ["", f"Paired ratio law / {BASELINE} (median [95 % interval]), Wilcoxon signed-rank p:", "",
                "| law | joint | " + " | ".join(metrics) + " |", "|---|---|" + "---|" * len(metrics)]
        for law in LAWS:
            if law == BASELINE:
                continue
            for j in ("1", "2"):
                cells = []
                for m in metrics:
                    r = next((c for c in compare if c["block"] == law and c["metric"] == m
                              and c["joint"] == j), None)
                    if r is None or r["ratio_median"] == "":
                        cells.append("")
                        continue
                    cells.append(f"{float(r['ratio_median']):.3g} [{float(r['ratio_ci95_low']):.3g}, "
                                 f"{float(r['ratio_ci95_high']):.3g}], p = {float(r['wilcoxon_p_value']):.2g}")
                out.append(f"| {law} | {j} | " + " | ".join(cells) + " |")
        out.append("")
    path = os.path.join(results, "tables.md")
    with open(path + ".tmp", "w") as f:
        f.write("\n".join(out))
    os.replace(path + ".tmp", path)


if __name__ == "__main__":
    if len(sys.argv) >= 2 and sys.argv[1] == "tuning":
        tuning()
    elif len(sys.argv) >= 3 and sys.argv[1] == "select":
        select(sys.argv[2:])
    elif len(sys.argv) == 3 and sys.argv[1] == "tables":
        tables(sys.argv[2])
    else:
        sys.exit(__doc__)
