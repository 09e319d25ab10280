"""map(): the CLI's map rows as 2-D arrays over listed axis values, and the
engine keyword of sweep and threshold."""

import csv
import io
import warnings

import gwimpact
import numpy as np
import pytest
from conftest import parse_cell, same


def cli_map(cli, tmp_path, *args):
    """(header, rows) of `gwimpact map ... --out FILE` (its comment lines skipped)."""
    out = tmp_path / "m.csv"
    p = cli("map", *args, "--out", out)
    assert p.returncode == 0, p.stderr
    lines = [l for l in out.read_text().splitlines() if not l.startswith("#")]
    reader = csv.reader(io.StringIO("\n".join(lines)))
    return next(reader), list(reader)


def assert_grid_matches(py, header, rows, shape):
    """Every 2-D column of `py` flattened (x fastest) is the CLI's column (a
    column the CSV has twice, an axis that is also a scene column, is one key)."""
    assert list(py) == list(dict.fromkeys(header))
    for name, column in py.items():
        assert isinstance(column, np.ndarray) and column.shape == shape, name
        flat = column.reshape(-1)
        j = header.index(name)
        for i, row in enumerate(rows):
            got = flat[i].item() if isinstance(flat[i], np.generic) else flat[i]
            want = parse_cell(row[j], got)
            assert same(got, want), f"{name}[{i}]: python {got!r}, CLI {row[j]!r}"


@pytest.mark.parametrize("engine", ["ode", "exact"])
def test_map_gives_the_cli_rows_shaped_y_by_x(cli, tmp_path, engine):
    header, rows = cli_map(cli, tmp_path, "--surface", "smooth", "--x", "sigma=1e-10:1e-9:3:log",
                           "--y", "gamma=0.02:0.1:2", "--rel-tol", "1e-4", "--engine", engine)
    xs = sorted({float(r[0]) for r in rows})
    ys = sorted({float(r[1]) for r in rows})
    py = gwimpact.map("smooth", x=("sigma", xs), y=("gamma", np.array(ys)), rel_tol=1e-4,
                      engine=engine)
    assert_grid_matches(py, header, rows, (2, 3))
    # [j, k] is the point (x[k], y[j])
    assert py["sigma"][1, 2] == xs[2] and py["gamma"][1, 2] == ys[1]
    assert py["v_crit"].dtype == np.float64 and py["iterations"].dtype == np.int64
    assert (py["termination"] == "converged").all()


def test_map_of_e_over_velocity_with_scene_keywords(cli, tmp_path):
    header, rows = cli_map(cli, tmp_path, "--surface", "intermediate", "--quantity", "e",
                           "--x", "velocity=0.02:0.5:4:log", "--y", "mass=1e-6:4e-6:2",
                           "--damping", "0.5")
    xs = sorted({float(r[0]) for r in rows})
    py = gwimpact.map("intermediate", x=("velocity", xs), y=("mass", [1e-6, 4e-6]),
                      quantity="e", damping=0.5)
    assert_grid_matches(py, header, rows, (2, 4))
    assert set(py["outcome"].reshape(-1)) <= {"rebound", "stuck", "captured"}


def test_a_failed_point_keeps_its_row_and_warns():
    # a start gap of 1 nm is in range, but inside contact for sigma = 1e-9 m
    # (4 sigma): that point's scene is invalid, the other's is not
    with pytest.warns(RuntimeWarning, match="1 of 2 points failed"):
        py = gwimpact.map("smooth", x=("sigma", [1e-10, 1e-9]), y=("start_gap", [1e-9]),
                          rel_tol=1e-3)
    assert py["termination"].shape == (1, 2)
    assert py["termination"][0, 0] == "converged"
    assert py["termination"][0, 1].startswith("failed: ")
    assert np.isnan(py["v_crit"][0, 1])


@pytest.mark.parametrize("args,kw", [
    (["--x", "sigmaa=1e-10:1e-9:3"], {"x": ("sigmaa", [1e-10, 1e-9])}),
    (["--x", "sigma=1e-10:1e-9:2", "--y", "sigma=1e-10:1e-9:2"],
     {"y": ("sigma", [1e-10, 1e-9])}),
    (["--x", "velocity=0.01:0.1:2"], {"x": ("velocity", [0.01, 0.1])}),
    (["--quantity", "e"], {"quantity": "e"}),
    (["--engine", "exact", "--damping", "1"], {"engine": "exact", "damping": 1.0}),
    (["--rel-tol", "0"], {"rel_tol": 0.0}),
    (["--v-lo", "0.5", "--v-hi", "0.1"], {"v_lo": 0.5, "v_hi": 0.1}),
])
def test_map_refuses_what_the_cli_refuses(cli_error, args, kw):
    base = {"--surface": "smooth", "--x": "sigma=1e-10:1e-9:2", "--y": "gamma=0.02:0.1:2"}
    merged = dict(base)
    for flag, value in zip(args[::2], args[1::2]):
        merged[flag] = value
    flat = ["map"] + [a for kv in merged.items() for a in kv]
    want = cli_error(*flat)
    call = {"x": ("sigma", [1e-10, 1e-9]), "y": ("gamma", [0.02, 0.1]), **kw}
    with pytest.raises(ValueError) as e:
        gwimpact.map("smooth", **call)
    # the same reason (the CLI names an axis by its spec, Python by its name)
    reason = lambda m: m.split(": ", 1)[1]
    assert reason(want) == reason(str(e.value)), (want, str(e.value))


def test_map_refuses_bad_axes():
    with pytest.raises(ValueError, match="values must increase"):
        gwimpact.map("smooth", x=("sigma", [1e-9, 1e-10]), y=("gamma", [0.1]))
    with pytest.raises(ValueError, match=r"must be in \[1e-11, 1e-6\] m"):
        gwimpact.map("smooth", x=("sigma", [1e-10, 1.0]), y=("gamma", [0.1]))
    with pytest.raises(ValueError, match="must be 1-D"):
        gwimpact.map("smooth", x=("sigma", [[1e-10, 1e-9]]), y=("gamma", [0.1]))
    with pytest.raises(ValueError, match="no values"):
        gwimpact.map("smooth", x=("sigma", []), y=("gamma", [0.1]))
    with pytest.raises(TypeError, match="must be a pair"):
        gwimpact.map("smooth", x=[1e-10, 1e-9], y=("gamma", [0.1]))
    with pytest.raises(ValueError, match="engine = fast: must be ode or exact"):
        gwimpact.map("smooth", x=("sigma", [1e-10]), y=("gamma", [0.1]), engine="fast")
    with pytest.raises(ValueError, match="map takes one surface"):
        gwimpact.map("all", x=("sigma", [1e-10]), y=("gamma", [0.1]))


def test_sweep_and_threshold_take_the_engine(cli_csv, tmp_path):
    out = tmp_path / "s.csv"
    header, rows = cli_csv("sweep", "--surface", "smooth", "--v-min", "0.02", "--v-max", "0.5",
                           "--points", "20", "--engine", "exact", "--out", out, out=out)
    py = gwimpact.sweep("smooth", gwimpact.velocities(0.02, 0.5, 20), engine="exact")
    assert list(py) == header
    e = [float(r[header.index("e")]) for r in rows]
    assert py["e"].tolist() == e
    header, rows = cli_csv("threshold", "--surface", "smooth", "--engine", "exact",
                           "--format", "csv")
    t = gwimpact.threshold("smooth", engine="exact")
    assert t["v_crit"] == float(rows[0][header.index("v_crit")])
    with pytest.raises(ValueError, match="rate-dependent"):
        gwimpact.sweep("smooth", [0.1], engine="exact", damping=1.0)
