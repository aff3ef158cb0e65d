#!/usr/bin/python3
"""The non-ideal-loop study of experiments/robustness (run by scripts/robustness_loops.sh;
standard library only). docs/model.md §17 defines the loop, results/robustness/README.md the
study.

  robustness_loops.py suites                    experiments/robustness/<plant>.{noise,delay}.suite.json
  robustness_loops.py saturation PLANT=DIR...   experiments/robustness/<plant>.saturation.suite.json
                                                from the d = 0 runs of each plant's delay suite DIR
  robustness_loops.py report OUT PLANT=DIR...   OUT/<plant>/*.csv, *.dat, *.gp and OUT/README.md from
                                                each plant's suite directories DIR/{noise,delay,saturation}

Every law runs at the gains experiments/compare/<plant>.suite.json chose for it (its
`experiments` list: the nominal run of each law), on the nominal plant, with series every
1000th cycle (the metrics use every cycle, docs/model.md §10).
"""
import copy
import csv
import json
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..")
COMPARE = os.path.join(ROOT, "experiments", "compare")
EXPERIMENTS = os.path.join(ROOT, "experiments", "robustness")

PLANTS = ["pendulum", "arm"]
LAWS = ["fpt_none", "fpt_sgfpt", "fpt_sgfpt_tuner", "slotine_li", "sliding_mode"]
COLOURS = {"fpt_none": "#E69F00", "fpt_sgfpt": "#009E73", "fpt_sgfpt_tuner": "#0072B2",
           "slotine_li": "#D55E00", "sliding_mode": "#CC79A7"}
POINTS = {"fpt_none": 5, "fpt_sgfpt": 9, "fpt_sgfpt_tuner": 4, "slotine_li": 7, "sliding_mode": 13}
DASHES = {"fpt_none": 1, "fpt_sgfpt": 2, "fpt_sgfpt_tuner": 1, "slotine_li": 4, "sliding_mode": 5}

# 1. Sensor noise. sigma_q [rad]; the velocity and the observed acceleration are taken to come
# from the position through a differentiating low-pass filter of bandwidth W (critically damped,
# of the order needed: second order for dq, third for ddq), fed with white position noise of
# standard deviation sigma_q per control period T. The filtered noise then has
#   sigma_dq  = sigma_q * sqrt(T W^3 / 4)        (|j w|^2 W^4 / (w^2 + W^2)^2 integrated)
#   sigma_ddq = sigma_q * sqrt(3 T W^5 / 16)     (|j w|^4 W^6 / (w^2 + W^2)^3 integrated)
# With T = 1 ms and W = 100 rad/s (five times the largest tuned Lambda, 20 1/s) these are
# 15.8 sigma_q and 1369 sigma_q, rounded to the factors below.
SIGMA_Q = [0.0, 1e-5, 3e-5, 1e-4, 3e-4, 1e-3]
FILTER_W = 100.0
PERIOD = 1e-3
K_DQ = 16.0     # sqrt(T W^3 / 4) = 15.8 [1/s]
K_DDQ = 1400.0  # sqrt(3 T W^5 / 16) = 1369 [1/s^2]
SEEDS = 20
# 2. Sensor delay [control cycles], no noise.
DELAYS = [0, 1, 2, 3, 5, 10]
# 3. Actuator saturation: Q_max_j = fraction * max_abs_torque_j of the law's d = 0 run
# (its metric window, t >= metrics.from); "inf" is the nominal descriptor, no actuator object.
FRACTIONS = [1.5, 1.2, 1.0, 0.8]
EVERY = 1000

METRICS = ["max_abs_error", "rms_error"]
METRIC_TITLES = {"max_abs_error": "max |e| [rad]", "rms_error": "rms e [rad]"}
# A law "loses its accuracy" at the first level whose median error (max over joints) is more
# than LOSS times its ideal-loop value.
LOSS = 10.0
# A run that ends ok (finite, |dq| <= 1e6) with max |e| above LOST rad has lost the trajectory.
LOST = 0.1


def sigma_name(s):
    return "0" if s == 0 else f"{s:.0e}".replace("e-0", "e-")


def write_json(path, obj):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        json.dump(obj, f, indent=1)
        f.write("\n")
    os.replace(tmp, path)


def write_text(path, text):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def nominal_descriptors(plant):
    """The compare suite's nominal run of each law, with sparser series."""
    suite = json.load(open(os.path.join(COMPARE, f"{plant}.suite.json")))
    out = {}
    for d in suite["experiments"]:
        law = d["name"].removeprefix("nominal_")
        d = copy.deepcopy(d)
        d["output"] = {"every": EVERY}
        out[law] = d
    assert list(out) == LAWS, list(out)
    return out


def joints(d):
    return len(d["initial_state"]["q"])


def cmd_suites():
    os.makedirs(EXPERIMENTS, exist_ok=True)
    for plant in PLANTS:
        nominal = nominal_descriptors(plant)
        blocks = []
        for law, d in nominal.items():
            n = joints(d)
            for s in SIGMA_Q:
                base = copy.deepcopy(d)
                base["name"] = f"{law}_noise"
                base["controller"]["sensor"] = {"delay": 0, "noise": {
                    "seed": 0, "q": [s] * n, "qdot": [K_DQ * s] * n, "ddq": [K_DDQ * s] * n}}
                blocks.append({"name": f"{law}.s{sigma_name(s)}", "base": base, "samples": SEEDS,
                               "seed": 0,
                               "parameters": {"/controller/sensor/noise/seed": {"index": 0}}})
            for s in SIGMA_Q[1:]:  # the same without noise on the observed acceleration
                base = copy.deepcopy(d)
                base["name"] = f"{law}_noise_qdq"
                base["controller"]["sensor"] = {"delay": 0, "noise": {
                    "seed": 0, "q": [s] * n, "qdot": [K_DQ * s] * n, "ddq": [0.0] * n}}
                blocks.append({"name": f"{law}.qdq.s{sigma_name(s)}", "base": base, "samples": SEEDS,
                               "seed": 0,
                               "parameters": {"/controller/sensor/noise/seed": {"index": 0}}})
        write_json(os.path.join(EXPERIMENTS, f"{plant}.noise.suite.json"), {
            "name": f"{plant}_noise",
            "description": (f"Sensor noise on {plant}: every law at its tuned gains, sigma_q in "
                            f"{SIGMA_Q} rad, sigma_dq = {K_DQ:g} sigma_q [1/s], sigma_ddq = "
                            f"{K_DDQ:g} sigma_q [1/s^2] (blocks LAW.sSIGMA), and the same with sigma_ddq = 0 "
                            f"(blocks LAW.qdq.sSIGMA); {SEEDS} noise seeds per level (the same "
                            "seeds for every law and level). Written by scripts/robustness_loops.py."),
            "monte_carlo": blocks})
        grids = []
        for law, d in nominal.items():
            base = copy.deepcopy(d)
            base["name"] = f"{law}_delay"
            base["controller"]["sensor"] = {"delay": 0}
            grids.append({"name": law, "base": base,
                          "parameters": {"/controller/sensor/delay": DELAYS}})
        whole = []  # the ideal runs with metrics over the whole run: the start-up's peak |Q|
        for law, d in nominal.items():
            d = copy.deepcopy(d)
            d["name"] = f"{law}_from0"
            d["metrics"] = {"from": 0.0}
            whole.append(d)
        write_json(os.path.join(EXPERIMENTS, f"{plant}.delay.suite.json"), {
            "name": f"{plant}_delay",
            "description": (f"Sensor delay on {plant}: every law at its tuned gains, d in {DELAYS} "
                            "control cycles, no noise; and each law's ideal run with metrics from "
                            "t = 0 (LAW_from0), whose max |Q| the saturation suite also uses. Written "
                            "by scripts/robustness_loops.py."),
            "experiments": whole, "grid": grids})


def read_summary(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def delay_zero_torque(dirpath, run="{law}-0000"):
    """max_abs_torque per joint of each law's d = 0 run (or of another run of the delay suite)."""
    out = {}
    for law in LAWS:
        s = json.load(open(os.path.join(dirpath, run.format(law=law), "summary.json")))
        assert s["status"] == "ok", (law, s["status"])
        out[law] = s["metrics"]["max_abs_torque"]
    return out


def cmd_saturation(args):
    for arg in args:
        plant, dirpath = arg.split("=", 1)
        nominal = nominal_descriptors(plant)
        qmax = delay_zero_torque(dirpath)
        qrun = delay_zero_torque(dirpath, "{law}_from0")
        grids = []
        for suffix, peak in (("", qmax), (".run", qrun)):
            for law, d in nominal.items():
                base = copy.deepcopy(d)
                base["name"] = f"{law}{suffix.replace('.', '_')}_saturation"
                base["controller"]["actuator"] = {"saturation": peak[law]}
                grids.append({"name": law + suffix, "base": base, "parameters": {
                    "/controller/actuator/saturation": [[f * q for q in peak[law]]
                                                        for f in FRACTIONS]}})
        experiments = []
        for law, d in nominal.items():
            d = copy.deepcopy(d)
            d["name"] = f"{law}_inf"
            experiments.append(d)
        write_json(os.path.join(EXPERIMENTS, f"{plant}.saturation.suite.json"), {
            "name": f"{plant}_saturation",
            "description": (f"Actuator saturation on {plant}: every law at its tuned gains, Q_max per "
                            f"joint = {FRACTIONS} x the max |Q| of its ideal run (the listed experiments "
                            "<law>_inf, no actuator object) over the metric window t >= metrics.from "
                            "(blocks LAW) or over the whole run (blocks LAW.run). Written by "
                            "scripts/robustness_loops.py from the delay suite's d = 0 runs."),
            "experiments": experiments, "grid": grids})


# ---------------------------------------------------------------------------------------------
# Report

def fmt(x):
    return f"{x:.2g}" if x is not None else "—"


def cell(entry, j=None):
    """Table cell of one (level, law): median [ci] or diverged."""
    v = entry["value"] if j is None else entry["joints"][j]
    if v is None:
        return f"diverged{entry['fail_note']}"
    med, lo, hi = v
    s = fmt(med) if lo is None or lo == hi else f"{fmt(med)} [{fmt(lo)}, {fmt(hi)}]"
    return s + entry["fail_note"]


def num(x):
    return float(x) if x not in ("", None) else None


def noise_table(dirpath, n, prefix=""):
    """{(law, sigma): {metric: entry}} from stats.csv; entry: joints [(median, lo, hi)|None],
    value = the joint with the largest median, fail_note."""
    rows = read_summary(os.path.join(dirpath, "stats.csv"))
    lost = {}  # block -> seeds that ended ok with max |e| > LOST on some joint
    for r in read_summary(os.path.join(dirpath, "summary.csv")):
        if r["status"] == "ok" and max(float(r[f"max_abs_error_{j}"]) for j in range(1, n + 1)) > LOST:
            lost[r["block"]] = lost.get(r["block"], 0) + 1
    out = {}
    for law in LAWS:
        for s in SIGMA_Q:
            block = f"{law}.{prefix}s{sigma_name(s)}" if s or not prefix else f"{law}.s0"
            for metric in METRICS:
                rs = {int(r["joint"]): r for r in rows if r["block"] == block and r["metric"] == metric}
                failed = int(rs[1]["n_failed"])
                ok = int(rs[1]["n_ok"])
                js = []
                for j in range(1, n + 1):
                    r = rs[j]
                    if failed * 2 >= ok + failed:  # most seeds diverged: no median
                        js.append(None)
                    else:
                        js.append((num(r["median"]), num(r["ci95_low"]), num(r["ci95_high"])))
                note = f" ({failed}/{ok + failed} div.)" if 0 < failed else ""
                if lost.get(block):
                    note += f" ({lost[block]}/{ok + failed} lost)"
                value = None if js[0] is None else max(js, key=lambda t: t[0])
                out[(law, s, metric)] = {"joints": js, "value": value, "fail_note": note,
                                         "failed": failed, "total": ok + failed}
    return out


def single_table(dirpath, n, levels, run_id):
    """{(law, level, metric): entry} from summary.csv, one run per level."""
    rows = {r["run"]: r for r in read_summary(os.path.join(dirpath, "summary.csv"))}
    out = {}
    for law in LAWS:
        for i, level in enumerate(levels):
            r = rows[run_id(law, i)]
            for metric in METRICS:
                if r["status"] == "ok":
                    js = [(float(r[f"{metric}_{j}"]), None, None) for j in range(1, n + 1)]
                    note = ""
                else:
                    js = [None] * n
                    note = "" if r["status"] == "diverged" else f" ({r['status']})"
                value = None if js[0] is None else max(js, key=lambda t: t[0])
                out[(law, level, metric)] = {"joints": js, "value": value, "fail_note": note,
                                             "failed": int(r["status"] != "ok"), "total": 1,
                                             "status": r["status"]}
    return out


def strip_wall_time(src, dst):
    """summary.csv without the machine-dependent wall_time_s column."""
    with open(src) as f:
        rows = list(csv.reader(f))
    k = rows[0].index("wall_time_s")
    text = "".join(",".join(c if "," not in c and '"' not in c else '"' + c.replace('"', '""') + '"'
                            for i, c in enumerate(r) if i != k) + "\n" for r in rows)
    write_text(dst, text)


def figure(path_base, title, xlabel, levels, xpos, xtics, logx, table, metric, n, ref=None):
    """gnuplot script + data: one panel per joint, one line per law; diverged levels drawn as
    crosses on a 'diverged' row above the data."""
    vals = [v[0] for law in LAWS for lv in levels for v in table[(law, lv, metric)]["joints"]
            if v is not None and v[0] > 0]
    ymin, ymax = min(vals), max(vals)
    lo = 10 ** math.floor(math.log10(ymin))
    top = 10 ** (math.ceil(math.log10(ymax)) + 1)  # the 'diverged' row
    hi = top * 3
    dat = []
    for law in LAWS:
        for j in range(n):
            dat.append(f"# {law} joint {j + 1}: x median ci95_low ci95_high")
            for lv, x in zip(levels, xpos):
                v = table[(law, lv, metric)]["joints"][j]
                if v is not None:
                    med = max(v[0], lo)
                    l = v[1] if v[1] is not None else med
                    h = v[2] if v[2] is not None else med
                    dat.append(f"{x:.6g} {med:.6g} {max(l, lo):.6g} {h:.6g}")
            dat.append("")
            dat.append("")
            dat.append(f"# {law} joint {j + 1} diverged: x (NaN: none)")
            div = [f"{x:.6g} {top:.6g}" for lv, x in zip(levels, xpos)
                   if table[(law, lv, metric)]["joints"][j] is None]
            dat.extend(div or ["NaN NaN"])  # a block with a data line, so that the indices count
            dat.append("")
            dat.append("")
    if ref is not None:  # per joint: (label, [(x, y)]), drawn as a dotted black line
        for j in range(n):
            dat.append(f"# reference joint {j + 1}: {ref[j][0]}")
            dat.extend(f"{x:.6g} {max(y, lo):.6g}" for x, y in ref[j][1])
            dat.append("")
            dat.append("")
    name = os.path.basename(path_base)
    write_text(path_base + ".dat", "\n".join(dat) + "\n")
    gp = [f"# {title}; data {name}.dat (index 2*(law*{n} + joint) lines, +1 diverged)",
          f"set terminal pngcairo size {680 * n},480 font 'DejaVu Sans,10'",
          f"set output '{name}.png'",
          f"set multiplot layout 1,{n} title '{title}' noenhanced",
          "set logscale y", f"set yrange [{lo:g}:{hi:g}]", "set format y '10^{%T}'",
          f"set xlabel '{xlabel}' noenhanced", f"set ylabel '{METRIC_TITLES[metric]}'",
          "set grid", "set key outside right top vertical font ',9'"]
    if logx:
        gp.append("set logscale x")
    gp.append(f"set xrange [{xpos[0] / 2 if logx else xpos[0] - 0.5:g}:{xpos[-1] * 2 if logx else xpos[-1] + 0.5:g}]")
    gp.append("set xtics (" + ", ".join(f"'{t}' {x:g}" for t, x in zip(xtics, xpos)) + ")")
    gp.append(f"set arrow from graph 0, first {top / 1.8:g} to graph 1, first {top / 1.8:g} nohead dt 3 lc rgb '#777777'")
    gp.append(f"set label 'diverged' at graph 0.99, first {top * 1.6:g} right tc rgb '#555555'")
    for j in range(n):
        gp.append(f"set title 'joint {j + 1}'")
        parts = []
        for i, law in enumerate(LAWS):
            idx = 2 * (i * n + j)
            st = f"lc rgb '{COLOURS[law]}'"
            parts.append(f"'{name}.dat' index {idx} using 1:2:3:4 with yerrorlines {st} dt {DASHES[law]} "
                         f"pt {POINTS[law]} lw 1.5 title '{law}' noenhanced")
            if any(table[(law, lv, metric)]["joints"][j] is None for lv in levels):
                parts.append(f"'{name}.dat' index {idx + 1} using 1:2 with points {st} pt 2 ps 1.5 lw 2 notitle")
        if ref is not None:
            parts.append(f"'{name}.dat' index {2 * len(LAWS) * n + j} using 1:2 with lines lc rgb '#000000' "
                         f"dt 3 lw 1.5 title '{ref[j][0]}' noenhanced")
        gp.append("plot " + ", \\\n     ".join(parts))
    gp.append("unset multiplot")
    write_text(path_base + ".gp", "\n".join(gp) + "\n")


def breaks(table, levels):
    """Per law: the first level where it diverges (any seed / most seeds) and where its median
    error (max over joints) exceeds LOSS x its level-0 value."""
    out = {}
    for law in LAWS:
        first_any = first_most = first_loss = None
        e0 = table[(law, levels[0], "max_abs_error")]["value"]
        for lv in levels[1:]:
            e = table[(law, lv, "max_abs_error")]
            if e["failed"] and first_any is None:
                first_any = lv
            if e["value"] is None and first_most is None:
                first_most = lv
            if first_loss is None and (e["value"] is None or (e0 is not None and e["value"][0] > LOSS * e0[0])):
                first_loss = lv
        out[law] = (first_any, first_most, first_loss)
    return out


def md_table(table, levels, level_names, metric, n, joint_wise=True):
    lines = ["| law | " + " | ".join(level_names) + " |", "|---|" + "---|" * len(levels)]
    for law in LAWS:
        cells = []
        for lv in levels:
            e = table[(law, lv, metric)]
            if joint_wise and e["value"] is not None:
                cells.append(" / ".join(cell(e, j).removesuffix(e["fail_note"]) for j in range(n)) + e["fail_note"])
            else:
                cells.append(cell(e))
        lines.append(f"| {law} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def max_speed(plant):
    """max |dq_N| per joint of the nominal trajectory (one harmonic term per joint: |a w|)."""
    d = nominal_descriptors(plant)[LAWS[0]]
    out = []
    for j in range(joints(d)):
        terms = d["trajectory"][f"q{j + 1}"]["terms"]
        assert len(terms) == 1
        out.append(abs(terms[0]["amplitude"] * terms[0]["omega"]))
    return out


def cmd_report(out, args):
    sections = {}
    for arg in args:
        plant, dirpath = arg.split("=", 1)
        n = joints(nominal_descriptors(plant)[LAWS[0]])
        pdir = os.path.join(out, plant)
        os.makedirs(pdir, exist_ok=True)
        noise = noise_table(os.path.join(dirpath, "noise"), n)
        noise_qdq = noise_table(os.path.join(dirpath, "noise"), n, "qdq.")
        delay = single_table(os.path.join(dirpath, "delay"), n, DELAYS, lambda law, i: f"{law}-{i:04d}")
        levels_sat = ["inf"] + FRACTIONS
        sat = single_table(os.path.join(dirpath, "saturation"), n, levels_sat,
                           lambda law, i: f"{law}_inf" if i == 0 else f"{law}-{i - 1:04d}")
        sat_run = single_table(os.path.join(dirpath, "saturation"), n, levels_sat,
                               lambda law, i: f"{law}_inf" if i == 0 else f"{law}.run-{i - 1:04d}")
        strip_wall_time(os.path.join(dirpath, "delay", "summary.csv"), os.path.join(pdir, "delay_summary.csv"))
        strip_wall_time(os.path.join(dirpath, "saturation", "summary.csv"),
                        os.path.join(pdir, "saturation_summary.csv"))
        # The sigma = 0 noise blocks must be the d = 0 runs exactly (sigma = 0 channels untouched).
        for law in LAWS:
            for metric in METRICS:
                a = noise[(law, 0.0, metric)]["joints"]
                b = delay[(law, 0, metric)]["joints"]
                c = sat[(law, "inf", metric)]["joints"]
                assert [t[0] for t in a] == [t[0] for t in b] == [t[0] for t in c], (plant, law, metric, a, b, c)
        xs = [3e-6] + SIGMA_Q[1:]
        for metric in METRICS:
            figure(os.path.join(pdir, f"noise_{metric}"),
                   f"{plant}: sensor noise, median over {SEEDS} seeds (95 % CI)",
                   "sigma_q [rad]  (sigma_dq = 16 sigma_q/s, sigma_ddq = 1400 sigma_q/s^2)",
                   SIGMA_Q, xs, [sigma_name(s) for s in SIGMA_Q], True, noise, metric, n)
            vmax = max_speed(plant)
            scale = 1.0 if metric == "max_abs_error" else 1 / math.sqrt(2)
            label = "d T max|dq_N|" if metric == "max_abs_error" else "d T max|dq_N| / sqrt 2"
            ref = [(label, [(d, scale * d * PERIOD * vmax[j]) for d in DELAYS[1:]]) for j in range(n)]
            figure(os.path.join(pdir, f"delay_{metric}"), f"{plant}: sensor delay, no noise",
                   "delay d [control cycles of 1 ms]", DELAYS, DELAYS, [str(d) for d in DELAYS],
                   False, delay, metric, n, ref)
        runs = {r["run"]: r for r in read_summary(os.path.join(dirpath, "delay", "summary.csv"))}
        torque2 = (float(runs["fpt_none_from0"][f"max_abs_torque_{n}"]),
                   float(runs["fpt_none-0000"][f"max_abs_torque_{n}"]))  # last joint: start, window
        sections[plant] = (n, noise, noise_qdq, delay, sat, sat_run, levels_sat, torque2)
    write_text(os.path.join(out, "tables.md"), tables_md(sections))
    write_text(os.path.join(out, "README.md"), readme_md(sections))


def tables_md(sections):
    t = ["# Non-ideal loops: tables", "",
         "Written by `scripts/robustness_loops.py report` (run by `scripts/robustness_loops.sh`); "
         "the study is described in [README.md](README.md). Errors in rad, joint 1 / joint 2, "
         "t ≥ metrics.from. Noise: median over the 20 seeds with its 95 % bootstrap interval "
         "[low, high] (stats.csv); \"diverged\" when half or more of the seeds diverged, "
         "\"(k/20 div.)\" when k seeds did (the median is then over the others), \"(k/20 lost)\" "
         f"when k seeds ended ok but with max |e| > {LOST:g} rad on some joint (in the median). Delay and "
         "saturation: one deterministic run per cell.", ""]
    for plant, (n, noise, noise_qdq, delay, sat, sat_run, levels_sat, _) in sections.items():
        t.append(f"## {plant}")
        t.append("")
        for metric in METRICS:
            t.append(f"### Sensor noise, {METRIC_TITLES[metric]}, by σ_q [rad]")
            t.append("")
            t.append(md_table(noise, SIGMA_Q, [sigma_name(s) for s in SIGMA_Q], metric, n))
            t.append("")
        t.append(f"### Sensor noise without acceleration noise (σ_ddq = 0), {METRIC_TITLES['max_abs_error']}, by σ_q [rad]")
        t.append("")
        t.append(md_table(noise_qdq, SIGMA_Q, [sigma_name(s) for s in SIGMA_Q], "max_abs_error", n))
        t.append("")
        for metric in METRICS:
            t.append(f"### Sensor delay, {METRIC_TITLES[metric]}, by d [cycles]")
            t.append("")
            t.append(md_table(delay, DELAYS, [str(d) for d in DELAYS], metric, n))
            t.append("")
        for metric in METRICS:
            t.append(f"### Actuator saturation, {METRIC_TITLES[metric]}, by Q_max / max |Q| of the ideal run")
            t.append("")
            t.append(md_table(sat, levels_sat, ["∞"] + [f"{f:g}" for f in FRACTIONS], metric, n))
            t.append("")
        for metric in METRICS:
            t.append(f"### Actuator saturation, {METRIC_TITLES[metric]}, by Q_max / max |Q| of the ideal run from t = 0 (start-up included)")
            t.append("")
            t.append(md_table(sat_run, levels_sat, ["∞"] + [f"{f:g}" for f in FRACTIONS], metric, n))
            t.append("")
    return "\n".join(t)


def level_name(kind, lv):
    if lv is None:
        return "—"
    return {"noise": lambda: f"σ_q = {sigma_name(lv)}", "delay": lambda: f"d = {lv}",
            "saturation": lambda: f"{lv:g}×"}[kind]()


def breaks_md(sections):
    """The data-driven table of where each law breaks."""
    t = ["| plant | law | ideal max \\|e\\| [rad] | noise: > 10× | noise: any seed diverged | delay: > 10× | delay: diverged | saturation (window peak): > 10× | diverged | saturation (run peak): > 10× | diverged |",
         "|---|---|---|---|---|---|---|---|---|---|---|"]
    for plant, (n, noise, noise_qdq, delay, sat, sat_run, levels_sat, _) in sections.items():
        bn = breaks(noise, SIGMA_Q)
        bd = breaks(delay, DELAYS)
        bs = breaks(sat, levels_sat)
        br = breaks(sat_run, levels_sat)
        for law in LAWS:
            e0 = delay[(law, 0, "max_abs_error")]["value"][0]
            t.append(f"| {plant} | {law} | {fmt(e0)} | {level_name('noise', bn[law][2])} | "
                     f"{level_name('noise', bn[law][0])} | {level_name('delay', bd[law][2])} | "
                     f"{level_name('delay', bd[law][0])} | {level_name('saturation', bs[law][2])} | "
                     f"{level_name('saturation', bs[law][0])} | {level_name('saturation', br[law][2])} | "
                     f"{level_name('saturation', br[law][0])} |")
    return "\n".join(t)


def compact_table(table, levels, level_names, metric="max_abs_error"):
    """Median (noise) or value of the max over joints; diverged / lost noted."""
    lines = ["| law | " + " | ".join(level_names) + " |", "|---|" + "---|" * len(levels)]
    for law in LAWS:
        cells = []
        for lv in levels:
            e = table[(law, lv, metric)]
            if e["value"] is None:
                cells.append("**diverged**" + e["fail_note"])
            else:
                v = fmt(e["value"][0])
                cells.append((f"**{v}**" if e["value"][0] > LOST else v) + e["fail_note"])
        lines.append(f"| {law} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def figure_links(plant):
    return "\n".join(f"![{plant}, {kind}, {metric}]({plant}/{kind}_{metric}.png)"
                     for kind in ("noise", "delay") for metric in METRICS)


def readme_md(sections):
    sig = [sigma_name(s) for s in SIGMA_Q]
    sat_names = ["∞"] + [f"{f:g}" for f in FRACTIONS]
    per_plant = []
    for plant, (n, noise, noise_qdq, delay, sat, sat_run, levels_sat, _) in sections.items():
        vmax = max_speed(plant)
        per_plant.append(f"""### {plant}

Sensor noise, median over the {SEEDS} seeds of max |e| [rad] (the larger of the joints' medians):

{compact_table(noise, SIGMA_Q, sig)}

The same without noise on the observed acceleration (σ_ddq = 0; σ_q and σ_dq as above):

{compact_table(noise_qdq, SIGMA_Q, sig)}

Sensor delay d [cycles], max |e| [rad] (max over joints; d·T·max|q̇ᴺ| = d × {fmt(PERIOD * max(vmax))} rad):

{compact_table(delay, DELAYS, [str(d) for d in DELAYS])}

Actuator saturation, max |e| [rad] (max over joints), Q_max = fraction × the ideal run's max |Q| over the metric window (t ≥ metrics.from, summary.json's max_abs_torque):

{compact_table(sat, levels_sat, sat_names)}

and Q_max = fraction × the ideal run's max |Q| over the whole run (start-up included):

{compact_table(sat_run, levels_sat, sat_names)}

{figure_links(plant)}
""")
    return README.format(breaks=breaks_md(sections), per_plant="\n".join(per_plant),
                         k_dq=f"{K_DQ:g}", k_ddq=f"{K_DDQ:g}", seeds=SEEDS, sigmas=", ".join(sig),
                         delays=", ".join(str(d) for d in DELAYS), w=f"{FILTER_W:g}",
                         fractions=", ".join(f"{f:g}" for f in FRACTIONS), loss=f"{LOSS:g}",
                         lost=f"{LOST:g}", every=EVERY, q_start=fmt(sections["pendulum"][-1][0]),
                         q_window=fmt(sections["pendulum"][-1][1]))


README = """# Non-ideal loops: sensor noise, sensor delay, actuator saturation

The five laws of the [law comparison](../compare/README.md) — `fpt_none`, `fpt_sgfpt`,
`fpt_sgfpt_tuner`, `slotine_li`, `sliding_mode` — each at the gains the comparison tuned for it
on an ideal loop, on the paper's pendulum (fully soft fuzzy model) and on Slotine & Li's two-link
arm (analytic model, exact at the nominal parameters), each on its nominal plant, against the
non-ideal loops of [docs/model.md §17](../../docs/model.md#17-non-ideal-loops). The descriptors
are the `experiments` lists of `experiments/compare/{{pendulum,arm}}.suite.json` (series every
{every}th cycle; the metrics use every cycle), so the σ = 0, d = 0 and Q_max = ∞ columns are the
comparison's nominal runs.

Rebuilt by `scripts/robustness_loops.sh` (2360 runs, under a minute on 2 cores), which writes
the suites `experiments/robustness/<plant>.{{noise,delay,saturation}}.suite.json` with
`scripts/robustness_loops.py`, runs them in a temporary directory and keeps only
machine-independent files here: per plant `noise_stats.csv` (the noise suite's stats.csv),
`delay_summary.csv` and `saturation_summary.csv` (summary.csv without the wall time), the
figures with their `.gp` and `.dat`, and [tables.md](tables.md) (joint-wise medians with their
95 % bootstrap intervals, max |e| and rms e). This page is written by the same script.

## What is varied

1. **Sensor noise.** σ_q ∈ {{{sigmas}}} rad on every joint, with σ_dq = {k_dq} σ_q s⁻¹ and
   σ_ddq = {k_ddq} σ_q s⁻². Why these ratios: q is measured, dq and the observed acceleration
   (the response f fed to SGFPT) are taken from it by a differentiating low-pass filter of
   bandwidth W = {w} rad/s, five times the largest tuned Λ (20 s⁻¹), critically damped of second
   order for dq and of third order for ddq. White position noise of σ_q per period T = 1 ms
   through such filters has σ_dq = σ_q (T W³/4)^½ = 15.8 σ_q s⁻¹ and σ_ddq = σ_q (3 T W⁵/16)^½
   = 1369 σ_q s⁻², rounded to {k_dq} and {k_ddq}. The noise itself stays white (§17.2 draws it
   independently per cycle and channel). {seeds} seeds per level, through a Monte Carlo block
   `{{"/controller/sensor/noise/seed": {{"index": 0}}}}`: seed i is the same for every law and
   level, so the levels and laws see the same standard-normal draws, scaled. A second set of
   blocks (`<law>.qdq.s<σ>`) repeats the levels with σ_ddq = 0 to separate the acceleration
   channel, which only the SGFPT laws read.
2. **Sensor delay** d ∈ {{{delays}}} control cycles, no noise, one deterministic run per law.
3. **Actuator saturation** Q_max,j = fraction × the largest |Q_j| the law's ideal run needs,
   fractions {{∞, {fractions}}}, per joint, one run each. The first reference is summary.json's
   `max_abs_torque`, which is taken over the metric window (t ≥ 2 s for the pendulum, ≥ 1 s for
   the arm); on the pendulum the start-up from the initial offset (0.05 rad) needs far more than
   that (joint 2: {q_start} N·m for `fpt_none` against {q_window} N·m in the window), so the study also
   repeats the fractions of the peak over the whole run (the delay suite's `<law>_from0` runs,
   metrics from t = 0; blocks `<law>.run` of the saturation suite).

Errors are max |e| and rms e over the metric window of each plant, on the true state. A level
where half or more of the seeds diverged is "diverged"; "(k/20 div.)" counts diverged seeds
otherwise. The simulator calls a run diverged only when its state becomes non-finite or
|dq| > 1e6, so an arm that spins is `ok`: values above {lost} rad are set in bold, and "(k/20 lost)"
counts the seeds that ended `ok` with max |e| > {lost} rad on some joint.

## Where each law breaks

First level at which the median max |e| (the larger of the joints) exceeds {loss}× the law's
ideal-loop value (or the run diverges or is lost), and first level at which any run diverges;
— when none of the levels does:

{breaks}

- **Noise: the tuner is the weak point.** Non-adaptive FPT, Slotine–Li and sliding mode degrade
  gracefully: their max |e| grows roughly like σ_q and stays below 8e-4 rad at σ_q = 1e-3 rad on
  both plants, never 10× their ideal value except sliding mode on the arm at 1e-3 (its ideal
  error is the smallest, 2.9e-5). SGFPT without the tuner keeps its advantage only while the
  noise is small: on the pendulum its error follows σ_q (1.4e-5 at 1e-5; 1.1e-4 at 1e-4, level
  with sliding mode's 1.3e-4 and non-adaptive FPT's 1.6e-4; 1.3e-3 at 1e-3, the worst but the
  tuner's), two thirds of it from the acceleration channel (4.5e-4 at 1e-3 without it). With the
  forgetting-buffer tuner, the smallest noise, σ_q = 1e-5 rad, already multiplies the pendulum's
  max |e| by about 110 (5.6e-6 to 6.4e-4, 45× SGFPT without tuner), and that happens with σ_ddq = 0
  too (6.3e-4), so the tuner reacts to the noise on q and dq, not only to that of the response.
  On the arm the tuner loses the trajectory in 9 of 20 seeds at σ_q = 3e-4 (2 of 20 without
  acceleration noise) and in every seed at 1e-3 (median max |e| of hundreds of rad: the arm
  spins). No run diverged in the simulator's sense.
- **Delay: one cycle costs the accurate laws their accuracy.** Each law compares the delayed q_{{k−d}} with
  the current qᴺ(t_k) (§17.2), so a law that tracks well drives the plant d·T ahead of the
  trajectory and max |e| ≈ d·T·max|q̇ᴺ| (the dotted line in the delay figures): 3.6e-4 / 4.5e-4 rad
  per cycle on the pendulum's joints, 3.3e-3 / 4.9e-3 on the arm's. From d = 1 on, every law that
  survives sits at 1.0 to 1.5 times that line (the SGFPT laws within 10 %; Slotine–Li's 2× on the
  pendulum's joint 1 at d = 1 is its own ideal error added), so SGFPT's advantage is gone at
  d = 1 and no law's adaptation compensates the delay (none predicts). Stability differs:
  Slotine–Li diverges from d = 2 on both plants (presumably its high-gain velocity feedback,
  K_D = 300 and 100 N·m·s/rad, loses its phase margin to the delay); both SGFPT laws
  diverge at d = 10 on the arm; non-adaptive FPT and sliding mode survive d = 10 on both.
- **Saturation: SGFPT has no protection against an unreachable request.** With the window-peak
  reference every law loses the pendulum's joint 2 already at 1.5× (the clipped start-up throws
  it off its trajectory and none recovers; max |e2| of 0.5–20 rad) and SGFPT with or without tuner
  diverges at 1.2×. With the whole-run reference the start-up peak is a short spike: clipping it
  to 0.8× leaves the errors of non-adaptive FPT, Slotine–Li and sliding mode after 2 s unchanged,
  but makes both SGFPT laws diverge — while the torque is clamped the response cannot follow the
  deformed request, and the deformation keeps growing (no law here has anti-windup). On the arm,
  which starts on its trajectory, 1.0× changes nothing for any law and 0.8× makes every law lose
  the trajectory (the fast 1 Hz trajectory needs the torque it is denied), sliding mode least
  (0.9 / 1.9 rad), SGFPT most (1.6e2 rad on joint 1).

## Tables and figures

Figures: median of max |e| and of rms e per joint (one panel per joint, the medians' 95 %
bootstrap intervals as error bars) against σ_q (log–log; σ_q = 0 drawn at the left end) and
against d, one line per law; a level where the law diverged is a cross on the "diverged" row at
the top. Colours (colour-blind safe): fpt_none #E69F00, fpt_sgfpt #009E73, fpt_sgfpt_tuner
#0072B2, slotine_li #D55E00, sliding_mode #CC79A7.

{per_plant}
## Checks the study makes

- The σ = 0 noise blocks (20 seeds), the d = 0 delay runs (a `sensor` object with delay 0) and
  the saturation suite's `<law>_inf` runs (no `sensor`, no `actuator`) give the same max |e| and
  rms e, bit for bit, for every law (the report stops otherwise): an unset or zero non-ideality
  leaves the run as it was.
- Laws that do not read the observed acceleration (`fpt_none`, `slotine_li`, `sliding_mode`)
  give identical tables with and without σ_ddq.
- No bug of the loop implementation was found: divergence and loss happen where the laws'
  structure predicts (above), and the delay error matches d·T·max|q̇ᴺ| to within about 20 %.

## Limits

- One nominal plant, one trajectory and one metric window per plant; the plant's parameters
  are not varied here (the comparison does that on an ideal loop). The arm's model is exact,
  the pendulum's is the fuzzy model.
- Gains tuned on an ideal loop and not retuned: a lower Λ or K_D would move every breaking
  point; the study says how the tuned laws behave, not how far each law can be made robust.
- The noise is white, Gaussian and independent per cycle and channel, with fixed ratios between
  the channels from one filter bandwidth: a real filtered derivative is correlated over 1/W and
  lags, which this noise model does not have. The acceleration channel's share is measured
  (σ_ddq = 0 blocks), not the effect of another W.
- Delay without prediction, a constant whole number of cycles, the same for every channel.
- Saturation without anti-windup in any law, and relative to each law's own need, so the
  absolute limits differ slightly between laws; no rate limit.
- 20 seeds give the medians' intervals; the worst seeds are only in noise_stats.csv (min, max).
"""


def main(argv):
    if len(argv) >= 1 and argv[0] == "suites":
        cmd_suites()
    elif len(argv) >= 2 and argv[0] == "saturation":
        cmd_saturation(argv[1:])
    elif len(argv) >= 3 and argv[0] == "report":
        cmd_report(argv[1], argv[2:])
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main(sys.argv[1:])
