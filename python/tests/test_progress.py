"""progress= on sweep and map: a bar on sys.stderr (True) or f(done, total)
(a callable), called from the calling thread with the GIL held; an exception
it raises stops the call and is the call's exception; results unchanged."""

import threading
import time

import gwimpact
import numpy as np
import pytest
from conftest import assert_python_runs_during

# ~0.5 s of impacts on 2 cores (50 us each): several reports (every 0.1 s)
# before the end, even on a quiet machine (3000 took 0.1 s and saw two)
SPEEDS = gwimpact.velocities(0.02, 1.0, 20000, log=True)


def test_a_callback_sees_done_rise_to_total_on_the_calling_thread():
    calls, threads = [], set()

    def f(done, total):
        calls.append((done, total))
        threads.add(threading.get_ident())

    got = gwimpact.sweep("smooth", SPEEDS, progress=f)
    want = gwimpact.sweep("smooth", SPEEDS)
    for k in want:  # the same rows, bit for bit
        assert np.array_equal(got[k], want[k], equal_nan=want[k].dtype.kind == "f"), k
    assert len(calls) >= 3, calls
    done = [d for d, _ in calls]
    assert done == sorted(done) and 0 < done[0] and done[-1] == len(SPEEDS)
    assert {t for _, t in calls} == {len(SPEEDS)}
    assert calls[-2][0] < len(SPEEDS)  # reports during the run, not only at the end
    assert threads == {threading.get_ident()}


def test_the_total_counts_every_surface_and_every_map_point():
    calls = []
    gwimpact.sweep("all", SPEEDS[:50], progress=lambda d, t: calls.append((d, t)))
    assert calls[-1] == (150, 150)
    calls.clear()
    gwimpact.map("smooth", x=("sigma", [1e-10, 2e-10, 3e-10]), y=("gamma", [0.05, 0.1]),
                 engine="exact", progress=lambda d, t: calls.append((d, t)))
    assert calls[-1] == (6, 6)


def test_an_exception_in_the_callback_is_the_calls_exception_and_stops_it():
    class Enough(Exception):
        pass

    calls = []

    def f(done, total):
        calls.append(done)
        raise Enough(f"stopped at {done} of {total}")

    vs = gwimpact.velocities(0.02, 1.0, 100000, log=True)  # ~30 s if not stopped
    start = time.perf_counter()
    with pytest.raises(Enough, match=r"stopped at \d+ of 100000"):
        gwimpact.sweep("smooth", vs, progress=f)
    assert time.perf_counter() - start < 10
    assert len(calls) == 1 and calls[0] < 100000
    # and for a map, and a callback that is wrong in itself (TypeError)
    with pytest.raises(TypeError):
        gwimpact.map("smooth", x=("sigma", np.geomspace(1e-10, 1e-9, 40)), y=("gamma", [0.05, 0.1]),
                     engine="exact", progress=lambda: None)
    # the module is usable afterwards
    assert gwimpact.sweep("smooth", [0.1])["outcome"][0] == "rebound"


def test_other_threads_run_while_a_watched_sweep_runs():
    """The GIL is held only while the callback runs: a Python thread goes on."""

    def watched():
        # the callback itself calls into Python and into gwimpact
        gwimpact.sweep("smooth", SPEEDS, progress=lambda d, n: gwimpact.velocities(0.1, 1, 3))

    assert_python_runs_during(watched)


def test_progress_true_draws_a_bar_on_stderr(capsys):
    d = gwimpact.sweep("smooth", SPEEDS, progress=True)
    err = capsys.readouterr().err
    lines = err.splitlines()
    # not a terminal: whole lines (at most one a second), the last one complete
    assert lines and all(l.startswith("sweep [") for l in lines), err
    n = len(SPEEDS)
    assert lines[-1].startswith("sweep [" + "=" * 40 + f"] {n}/{n} "), lines[-1]
    assert " eta " in lines[-1] and len(d["e"]) == n
    gwimpact.map("smooth", x=("sigma", [1e-10, 2e-10]), y=("gamma", [0.05]), engine="exact",
                 progress=True)
    assert capsys.readouterr().err.splitlines()[-1].startswith("map [" + "=" * 40 + "] 2/2 ")


def test_progress_off_prints_nothing_and_bad_values_are_refused(capsys):
    for off in (None, False):
        gwimpact.sweep("smooth", [0.05, 0.1], progress=off)
    assert capsys.readouterr().err == ""
    with pytest.raises(TypeError, match="argument 'progress': must be True, False, None or a callable"):
        gwimpact.sweep("smooth", [0.05], progress="yes")
    with pytest.raises(TypeError, match="argument 'progress'"):
        gwimpact.map("smooth", x=("sigma", [1e-10]), y=("gamma", [0.05]), progress=1)


def test_threshold_and_work_precision_report_progress_with_unchanged_results():
    """threshold counts its impacts (the scan's 32, then one per halving: the
    total when it converges, its row's iterations column); work_precision its timed
    solver configurations."""
    calls = []
    got = gwimpact.threshold("smooth", engine="exact", progress=lambda d, t: calls.append((d, t)))
    want = gwimpact.threshold("smooth", engine="exact")
    assert got.keys() == want.keys()
    for k in want:  # the same row, bit for bit (NaN where empty)
        assert got[k] == want[k] or (got[k] != got[k] and want[k] != want[k]), k
    n = want["iterations"]
    assert want["termination"] == "converged"
    assert calls[-1] == (n, n), (calls, n)
    assert {t for _, t in calls} == {n}
    calls.clear()
    got = gwimpact.work_precision("smooth", 0.1, repeats=1,
                                  progress=lambda d, t: calls.append((d, t)))
    configurations = len(got["solver"])  # none left out at this speed
    assert calls[-1] == (configurations, configurations), calls
    done = [d for d, _ in calls]
    assert done == sorted(done)


def test_map_fills_its_columns_as_points_finish_with_the_same_values():
    """map builds its columns point by point (no list of points first): the
    columns are the same as a sweep of the same impacts, point for point."""
    xs = [0.05, 0.1, 0.2, 0.4]
    got = gwimpact.map("smooth", x=("velocity", xs), y=("gamma", [0.09]), quantity="e",
                       engine="exact")
    want = gwimpact.sweep("smooth", xs, engine="exact")
    assert got["e"].shape == (1, 4)
    assert got["e"][0].tolist() == want["e"].tolist()
