"""Array shapes and dtypes, array-like inputs, calls from Python threads, and
Ctrl-C during a long sweep."""

import concurrent.futures
import signal
import subprocess
import sys
import textwrap
import time

import gwimpact
import numpy as np
import pytest
from conftest import assert_python_runs_during

KINDS = {"f": np.float64, "i": np.int64, "b": np.bool_, "O": object}


def test_sweep_columns_are_1d_arrays_of_one_length_and_plain_dtypes():
    vs = np.geomspace(0.02, 1.0, 25)
    d = gwimpact.sweep("smooth", vs)
    assert all(isinstance(c, np.ndarray) and c.shape == (25,) for c in d.values())
    kinds = {k: c.dtype.kind for k, c in d.items()}
    assert set(kinds.values()) <= set(KINDS)
    assert d["velocity"].dtype == np.float64 and d["velocity"].tolist() == vs.tolist()
    assert d["e"].dtype == np.float64 and d["reversals"].dtype == np.int64
    assert d["n_eval"].dtype == np.int64 and d["adhesion"].dtype == np.bool_
    assert d["outcome"].dtype == object and all(isinstance(x, str) for x in d["outcome"])
    assert set(d["outcome"]) <= {"rebound", "stuck", "captured"}
    assert np.isnan(d["damping"]).all()  # an absent optional term: NaN
    # rebound e in (0, 1); no rebound e = 0
    rebound = d["outcome"] == "rebound"
    assert ((d["e"] > 0) & (d["e"] < 1))[rebound].all() and (d["e"][~rebound] == 0).all()


def test_sphere_rows_have_nan_e_paper_and_area():
    d = gwimpact.sweep("smooth", [0.05, 0.5], contact="sphere")
    assert np.isnan(d["e_paper"]).all() and d["e_paper"].dtype == np.float64


def test_velocities_may_be_any_1d_array_like():
    want = gwimpact.sweep("smooth", np.array([0.05, 0.1, 0.2]))
    for vs in ([0.05, 0.1, 0.2], (0.05, 0.1, 0.2), np.array([0.05, 0.1, 0.2], dtype=np.float32),
               np.array([0.05, 0.3, 0.1, 0.7, 0.2])[[0, 2, 4]], range(1, 3)):
        got = gwimpact.sweep("smooth", vs)
        assert got.keys() == want.keys()
        assert got["velocity"].tolist() == np.asarray(vs, dtype=np.float64).tolist()
    assert gwimpact.sweep("smooth", [0.1, 0.05])["velocity"].tolist() == [0.1, 0.05]  # order kept


def test_curves_and_work_precision_and_trace_dtypes():
    c = gwimpact.curves("smooth", 0.5)
    assert all(v.shape == (1,) for v in c.values()) and c["h"].tolist() == [0.5]
    c = gwimpact.curves("all", np.linspace(-1, 1, 5))
    assert all(v.shape == (15,) for v in c.values())
    assert {k: v.dtype.kind for k, v in c.items()}["e"] == "f"
    t = gwimpact.simulate("smooth", 0.05, trace=True)["trace"]
    n = len(t["t"])
    assert n > 10 and all(v.shape == (n,) for v in t.values())
    assert np.all(np.diff(t["t"]) >= 0) and t["branch"].dtype == object


def test_a_dict_of_arrays_makes_a_dataframe():
    pd = pytest.importorskip("pandas")
    df = pd.DataFrame(gwimpact.sweep("smooth", [0.05, 0.5]))
    assert df.shape[0] == 2 and df["e"].dtype == np.float64


def test_simulate_row_holds_python_scalars():
    r = gwimpact.simulate("smooth", 0.05)
    assert type(r["e"]) is float and type(r["reversals"]) is int
    assert type(r["adhesion"]) is bool and type(r["outcome"]) is str


def test_sweeps_from_python_threads_agree_with_serial_calls():
    grids = [gwimpact.velocities(0.02 + 0.01 * k, 1.0, 150, log=True) for k in range(6)]
    surfaces = ["smooth", "intermediate", "supersmooth"] * 2
    serial = [gwimpact.sweep(s, v)["e"] for s, v in zip(surfaces, grids)]
    with concurrent.futures.ThreadPoolExecutor(max_workers=4) as pool:
        futures = [pool.submit(gwimpact.sweep, s, v) for s, v in zip(surfaces, grids)]
        futures.append(pool.submit(gwimpact.threshold, "smooth", rel_tol=1e-3))
        futures.append(pool.submit(gwimpact.simulate, "smooth", 0.05))
        results = [f.result() for f in futures]
    for got, want in zip(results, serial):
        assert got["e"].tolist() == want.tolist()
    assert results[-2]["termination"] == "converged"


def test_the_gil_is_released_during_a_sweep():
    """A Python thread keeps running while another sweeps."""
    speeds = gwimpact.velocities(0.05, 1, 3000, log=True)
    assert_python_runs_during(lambda: gwimpact.sweep("smooth", speeds))


@pytest.mark.skipif(sys.platform == "win32", reason="SIGINT")
def test_ctrl_c_interrupts_a_long_sweep():
    code = textwrap.dedent("""
        import gwimpact, signal, sys
        # Python's own handler, even where SIGINT came in ignored (a background job)
        signal.signal(signal.SIGINT, signal.default_int_handler)
        print("ready", flush=True)
        try:
            gwimpact.sweep("smooth", gwimpact.velocities(0.001, 1, 1000000, log=True))
        except KeyboardInterrupt:
            print("interrupted", flush=True)
            sys.exit(3)
        print("finished", flush=True)
    """)
    p = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True)
    assert p.stdout.readline().strip() == "ready"
    time.sleep(0.5)
    sent = time.perf_counter()
    p.send_signal(signal.SIGINT)
    out, _ = p.communicate(timeout=60)
    assert (p.returncode, out.strip()) == (3, "interrupted")
    assert time.perf_counter() - sent < 5
