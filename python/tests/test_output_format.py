"""/output/format "npy" and "none" (docs/model.md §10): numpy.load, an independent reader, sees
the doubles of sgfpt.run bit for bit, and load_run gives the DataFrame of the csv run."""

import json
import os

import numpy as np
import pandas as pd
import pytest

import sgfpt
from conftest import SOURCE, quick, same_bits, sgfpt_cli


def with_format(path, fmt):
    with open(path) as f:
        d = json.load(f)
    d.setdefault("output", {})["format"] = fmt
    return d


@pytest.fixture
def paper_npy(tmp_path):
    """fully_soft_adaptive as csv and as npy, both by the executable."""
    file = os.path.join(SOURCE, "experiments", "paper", "fully_soft_adaptive.json")
    for fmt in ("csv", "npy"):
        (tmp_path / f"{fmt}.json").write_text(json.dumps(with_format(file, fmt)))
        sgfpt_cli("run", tmp_path / f"{fmt}.json", "--out", tmp_path / fmt, "-q")
    return file, tmp_path


def test_numpy_load_equals_the_in_memory_series_bit_for_bit(paper_npy):
    file, tmp = paper_npy
    values = np.load(tmp / "npy" / "series.npy", allow_pickle=False)
    assert values.dtype == np.dtype("<f8") and values.flags["C_CONTIGUOUS"]
    r = sgfpt.run(file)
    assert values.shape == r.series.shape == (10000, 19)
    assert same_bits(values, r.series.to_numpy())
    sidecar = json.loads((tmp / "npy" / "series.json").read_text())
    assert sidecar["columns"] == list(r.series.columns)
    assert sidecar["rows"] == len(r.series) and sidecar["file"] == "series.npy"
    assert not (tmp / "npy" / "series.csv").exists()


def test_load_run_of_npy_equals_load_run_of_csv(paper_npy):
    _, tmp = paper_npy
    a, b = sgfpt.load_run(tmp / "csv"), sgfpt.load_run(tmp / "npy")
    pd.testing.assert_frame_equal(a.series, b.series, check_exact=True)
    assert same_bits(a.series.to_numpy(), b.series.to_numpy())
    assert b.experiment["output"]["format"] == "npy" and "format" not in a.experiment["output"]
    del b.experiment["output"]["format"]
    assert a.experiment == b.experiment


def test_to_dir_writes_the_runs_format(tmp_path):
    d = quick(0.3, 7)
    d["output"]["format"] = "npy"
    (tmp_path / "d.json").write_text(json.dumps(d))
    sgfpt_cli("run", tmp_path / "d.json", "--out", tmp_path / "cli", "-q")
    r = sgfpt.run(d)
    r.to_dir(tmp_path / "py")
    for f in ("series.npy", "series.json", "experiment.json"):
        assert (tmp_path / "py" / f).read_bytes() == (tmp_path / "cli" / f).read_bytes(), f
    back = sgfpt.load_run(tmp_path / "py")
    assert same_bits(back.series.to_numpy(), r.series.to_numpy())
    back.to_dir(tmp_path / "again")
    assert (tmp_path / "again" / "series.npy").read_bytes() == (tmp_path / "py" / "series.npy").read_bytes()


def test_none_keeps_no_series_and_the_same_summary(tmp_path):
    d = quick(0.3, 7)
    csv = sgfpt.run(d)
    d["output"]["format"] = "none"
    r = sgfpt.run(d)
    assert len(r.series) == 0 and list(r.series.columns) == list(csv.series.columns)
    for s in (r.summary, csv.summary):
        del s["provenance"], s["wall_time_s"]
    assert r.summary == csv.summary
    r.to_dir(tmp_path / "none")
    assert sorted(os.listdir(tmp_path / "none")) == [".sgfpt-manifest.jsonl", ".sgfpt-output.json", "experiment.json",
                                                     "summary.json"]
    back = sgfpt.load_run(tmp_path / "none")
    assert back.series.empty and back.experiment["output"]["format"] == "none"
    back.to_dir(tmp_path / "again")
    assert sorted(os.listdir(tmp_path / "again")) == sorted(os.listdir(tmp_path / "none"))


def test_a_bad_format_is_a_descriptor_error():
    d = quick(0.3, 7)
    d["output"]["format"] = "parquet"
    with pytest.raises(sgfpt.DescriptorError) as e:
        sgfpt.run(d)
    assert [p for p, _ in e.value.errors] == ["/output/format"]
    assert "csv, npy, none" in e.value.errors[0][1]
