"""Bad input that was an internal error: a SGFPT_BATCH_TARGET naming no target is UsageError
(naming the variable, its value and the valid ones) before anything is written."""

import json
import os
import subprocess
import sys

from conftest import quick

# In a process of its own: the target is chosen once per process.
PROGRAM = """
import sys, sgfpt
try:
    sgfpt.run_suite(sys.argv[1], sys.argv[2], engine="batch", progress=False)
except sgfpt.UsageError as e:
    print("UsageError:", e)
"""


def test_a_bad_batch_target_is_a_usage_error(tmp_path):
    suite = {"name": "s", "grid": {"name": "g", "base": quick(0.05, 10),
                                   "parameters": {"/kinematics/lambda": [3.0, 4.0]}}}
    (tmp_path / "s.json").write_text(json.dumps(suite))
    env = dict(os.environ, SGFPT_BATCH_TARGET="avx9000")
    r = subprocess.run([sys.executable, "-c", PROGRAM, str(tmp_path / "s.json"), str(tmp_path / "out")],
                       env=env, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert r.stdout.startswith("UsageError: SGFPT_BATCH_TARGET='avx9000' is not a batch target this CPU runs; "
                               "expected one of sse2"), r.stdout + r.stderr
    assert not (tmp_path / "out").exists()
