"""criminowl in worker processes: a forked child of a process that has used GL is refused with a
message saying what to do (Mesa's GL hangs there); a spawned one works."""
import multiprocessing

import numpy as np
import pytest

import criminowl


def total(backend):
    p = np.random.default_rng(3).uniform(-4.0, 4.0, (1000, 2))
    try:
        return float(criminowl.eval("safelength", {"p": p}, backend=backend).sum())
    except RuntimeError as error:
        return str(error)


def test_a_fork_after_gl_is_refused_and_a_spawned_process_works():
    expected = total("gl")  # this process has a GL context from here on
    with multiprocessing.get_context("fork").Pool(1) as pool:
        refused, on_cpu = pool.map(total, ["gl", "cpu32"], chunksize=1)
    assert "forked after its parent made a GL context" in refused and '"spawn"' in refused
    assert on_cpu == pytest.approx(expected, rel=1e-6)
    with multiprocessing.get_context("spawn").Pool(1) as pool:
        assert pool.map(total, ["gl"]) == [expected]
