"""summary.csv round-trips (issue 33): text values with line breaks, commas, quotes and control
characters are read back exactly by pandas and by load_suite, and by sgfpt's own readers
(report, plot, compare); a NUL byte is refused at load."""

import json

import numpy as np
import pandas as pd
import pytest

import sgfpt
from conftest import quick, sgfpt_cli

# Every character CSV quotes, control characters, and strings a type-guessing reader takes
# for numbers or missing values.
TEXTS = ["a\nb", "c,d", 'e"f', "g\rh", "\r\n", "", "nan", "1.5", "NA", " x ", "x\x1b[2Jy\x7f",
         'é "q",\n"r"', "a\n\nb"]


def short(**changes):
    d = quick(0.05, 10, **changes)
    d["metrics"]["from"] = 0.0  # metrics for compare and plot
    return d


def text_suite():
    alt = short()
    alt["controller"]["adaptation"]["A"] = -6.0
    return {"name": "t",
            "experiments": [short(name="listed")],
            "grid": [{"name": "base", "base": short(), "parameters": {"/description": TEXTS}},
                     {"name": "alt", "base": alt, "parameters": {"/description": TEXTS}},
                     {"name": "every", "base": short(), "parameters": {"/output/every": [10, 20]}}]}


@pytest.fixture(scope="module")
def suite_dir(tmp_path_factory):
    d = tmp_path_factory.mktemp("roundtrip")
    (d / "t.suite.json").write_text(json.dumps(text_suite()))
    sgfpt_cli("suite", d / "t.suite.json", "--out", d / "S", "-q", "-j", "2")
    return d / "S"


def test_pandas_reads_summary_csv_back_exactly(suite_dir):
    frame = pd.read_csv(suite_dir / "summary.csv", dtype=str, keep_default_na=False)
    assert len(frame) == 1 + 2 * len(TEXTS) + 2
    assert list(frame["/description"]) == [""] + TEXTS + TEXTS + ["", ""]  # where not varied: empty


def test_load_suite_gives_text_columns_as_strings_exactly(suite_dir):
    frame = sgfpt.load_suite(suite_dir)
    column = frame["/description"]
    assert column.dtype == object
    n = len(TEXTS)
    missing = [0, 2 * n + 1, 2 * n + 2]  # the listed experiment and block every do not vary it
    assert all(np.isnan(column.iloc[i]) for i in missing)
    assert list(column.iloc[1:2 * n + 1]) == TEXTS + TEXTS  # "", "nan", "1.5" as written
    assert all(isinstance(v, str) for v in column.iloc[1:2 * n + 1])
    every = frame["/output/every"]  # numbers where suite.json has numbers only
    assert every.dtype == np.float64
    assert every.isna().sum() == 1 + 2 * n and list(every.iloc[-2:]) == [10.0, 20.0]
    assert list(frame["block"]) == ["experiments"] + ["base"] * n + ["alt"] * n + ["every"] * 2
    assert (frame["status"] == "ok").all()


def test_sgfpts_own_readers_read_it(suite_dir):
    r = sgfpt_cli("compare", suite_dir, "--baseline", "base", "-q", check=False)
    assert r.returncode in (0, 4), r.stderr  # 4: no gnuplot
    compare = pd.read_csv(suite_dir / "compare.csv")
    assert (compare["n_pairs"] == len(TEXTS)).all()
    r = sgfpt_cli("plot", suite_dir, "-q", check=False)
    assert r.returncode in (0, 4), r.stderr
    sgfpt_cli("report", suite_dir, "-q")
    html = (suite_dir / "report.html").read_text(encoding="utf-8")
    assert f"{3 + 2 * len(TEXTS)} runs in 4 blocks (experiments, base, alt, every)" in html


def test_a_grid_string_with_nul_is_refused_at_its_pointer(tmp_path):
    suite = {"name": "t", "grid": {"base": quick(0.05, 10), "parameters": {"/description": ["ok", "a\0b"]}}}
    with pytest.raises(sgfpt.DescriptorError) as e:
        sgfpt.run_suite(suite, tmp_path / "S", progress=False)
    assert any(p == "/grid/parameters/~1description/1" and "NUL" in m for p, m in e.value.errors)
    assert not (tmp_path / "S").exists()
