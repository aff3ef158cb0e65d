"""max_output= of sgfpt.run, Run.to_dir and sgfpt.run_suite: a run whose files are estimated
above it is refused before anything is run or written, as ``--max-output`` refuses it."""

import math

import pytest

import sgfpt
from conftest import quick

# 20000 s at 1 ms, every cycle recorded: some 9.5 GB of series.csv.
HUGE = quick(20000.0, 1)


def test_run_refuses_a_series_above_the_default_limit():
    with pytest.raises(sgfpt.DescriptorError) as e:
        sgfpt.run(HUGE)
    assert e.value.errors[0][0] == "/output"
    message = e.value.errors[0][1]
    assert "the run's files are estimated at up to 9.5 GB" in message
    assert "above the output limit of 1 GiB per run" in message
    assert "(max_output= 9G, or none)" in message


def test_max_output_takes_bytes_units_and_none():
    d = quick(0.5, 1)  # 501 rows of 19 numbers: at most 238 kB
    with pytest.raises(sgfpt.DescriptorError, match="above the output limit of 100 KiB per run"):
        sgfpt.run(d, max_output="100K")
    with pytest.raises(sgfpt.DescriptorError, match="above the output limit of 100000 bytes per run"):
        sgfpt.run(d, max_output=100000)
    for ok in ("1M", 1 << 20, "none", 0, None):
        assert sgfpt.run(d, max_output=ok).summary["status"] == "ok"
    for bad in ("12X", "-1", "", "1e9"):
        with pytest.raises(ValueError, match="max_output: expected a size in bytes"):
            sgfpt.run(d, max_output=bad)
    with pytest.raises(ValueError, match="max_output must be >= 0"):
        sgfpt.run(d, max_output=-1)
    for bad in (1.5, True, [1]):
        with pytest.raises(TypeError, match="max_output must be None, an int"):
            sgfpt.run(d, max_output=bad)


def test_to_dir_refuses_files_above_its_limit(tmp_path):
    r = sgfpt.run(quick(0.5, 1))
    with pytest.raises(sgfpt.OutputRefused, match=r"the run's files would be up to .* above the output limit of 100 KiB"):
        r.to_dir(tmp_path / "out", max_output="100K")
    assert not (tmp_path / "out").exists()
    assert list(tmp_path.iterdir()) == []
    r.to_dir(tmp_path / "out", max_output="1M")
    size = sum(f.stat().st_size for f in (tmp_path / "out").iterdir())
    assert 100 * 1024 < size < 1 << 20


def test_run_suite_refuses_a_run_above_the_limit_before_writing(tmp_path):
    suite = {"name": "s", "experiments": [quick(0.1, 10, name="small"), dict(HUGE, name="big")]}
    with pytest.raises(sgfpt.DescriptorError) as e:
        sgfpt.run_suite(suite, tmp_path / "out", progress=False)
    assert e.value.errors[0][0] == "/experiments/1"
    assert e.value.errors[0][1].startswith("run 'big': /output: the run's files are estimated at up to 9.5 GB")
    assert len(e.value.errors) == 1
    assert not (tmp_path / "out").exists()
    small = {"name": "s", "experiments": [quick(0.1, 10, name="small")]}
    with pytest.raises(sgfpt.DescriptorError, match="above the output limit of 1000 bytes"):
        sgfpt.run_suite(small, tmp_path / "out", progress=False, max_output=1000)
    frame = sgfpt.run_suite(small, tmp_path / "out", progress=False, max_output="10M")
    assert list(frame["status"]) == ["ok"]


def test_the_default_is_one_gibibyte():
    assert sgfpt._sgfpt.default_max_output() == 1 << 30
    assert sgfpt._sgfpt.parse_size("none") == math.inf
