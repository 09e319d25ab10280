"""Python results against the CLI's CSV for the same scenes: same columns in
the same order, same values (exactly: both print shortest round-trip numbers)."""

import math

import gwimpact
import numpy as np
import pytest
from conftest import assert_columns_match, parse_cell, same

# (CLI flags, Python keywords) of the same scene
SCENES = [
    ([], {}),
    (["--mass", "2e-6", "--area", "2e-8", "--start-gap", "8e-9"],
     {"mass": 2e-6, "area": 2e-8, "start_gap": 8e-9}),
    (["--contact", "sphere"], {"contact": "sphere"}),
    (["--no-adhesion"], {"adhesion": False}),
    (["--damping", "1e-4", "--preload", "1e-4"], {"damping": 1e-4, "preload": 1e-4}),
    (["--solver", "dopri5", "--rtol", "1e-9", "--atol", "1e-11"],
     {"solver": "dopri5", "rtol": 1e-9, "atol": 1e-11}),
    (["--solver", "rk4", "--step", "0.02"], {"solver": "rk4", "step": 0.02}),
    (["--max-reversals", "2", "--max-time", "1e-4"], {"max_reversals": 2, "max_time": 1e-4}),
    (["--contact", "sphere", "--asperity", "thornton"], {"contact": "sphere", "asperity": "thornton"}),
    (["--asperity", "kogut-etsion"], {"asperity": "kogut-etsion"}),
    (["--viscoelastic", "1e-9"], {"viscoelastic": 1e-9}),
    (["--start-gap-sigma", "4"], {"start_gap_sigma": 4.0}),
    (["--contact", "sphere", "--viscoelastic", "1e-6", "--damping", "1e-7"],
     {"contact": "sphere", "viscoelastic": 1e-6, "damping": 1e-7}),
    (["--meniscus"], {"meniscus": True}),
    (["--no-adhesion", "--meniscus", "--lubricant-tension", "0.02", "--contact-angle", "30",
      "--mobile-fraction", "0.5"],
     {"adhesion": False, "meniscus": True, "lubricant_tension": 0.02, "contact_angle": 30.0,
      "mobile_fraction": 0.5}),
    (["--contact", "sphere", "--meniscus", "--viscoelastic", "1e-6"],
     {"contact": "sphere", "meniscus": True, "viscoelastic": 1e-6}),
]


def assert_row_matches(py, header, rows):
    assert len(rows) == 1
    assert list(py) == header
    for name, cell in zip(header, rows[0]):
        want = parse_cell(cell, py[name])
        assert same(py[name], want), f"{name}: python {py[name]!r}, CLI {cell!r}"


def test_the_issue_one_liner_prints_the_cli_e(cli_csv):
    header, rows = cli_csv("simulate", "--surface", "smooth", "--velocity", "0.05", "--format", "csv")
    e = rows[0][header.index("e")]
    assert repr(gwimpact.simulate("smooth", 0.05)["e"]) == e


@pytest.mark.parametrize("flags,kw", SCENES)
@pytest.mark.parametrize("velocity", [0.02, 0.05, 0.5])
def test_simulate_gives_the_cli_row(cli_csv, flags, kw, velocity):
    header, rows = cli_csv("simulate", "--surface", "intermediate", "--velocity", velocity,
                           "--format", "csv", *flags)
    assert_row_matches(gwimpact.simulate("intermediate", velocity, **kw), header, rows)


def test_simulate_exact_adds_the_cli_exact_columns(cli_csv):
    header, rows = cli_csv("simulate", "--surface", "smooth", "--velocity", "0.05", "--exact",
                           "--format", "csv")
    py = gwimpact.simulate("smooth", 0.05, exact=True)
    assert_row_matches(py, header, rows)
    assert abs(py["e_exact"] - py["e"]) < 1e-9


def test_trace_is_the_cli_trace(cli_csv, tmp_path):
    out = tmp_path / "trace.csv"
    cli_csv("simulate", "--surface", "smooth", "--velocity", "0.05", "--trace", out)
    header, rows = cli_csv("simulate", "--surface", "smooth", "--velocity", "0.05", "--trace", out,
                           out=out)
    trace = gwimpact.simulate("smooth", 0.05, trace=True)["trace"]
    assert_columns_match(trace, header, rows)
    assert trace["kind"][0] == "start" and trace["kind"][-1] == "rebound"


@pytest.mark.parametrize("flags,kw", SCENES[:5])
def test_sweep_gives_the_cli_rows(cli_csv, tmp_path, flags, kw):
    out = tmp_path / "s.csv"
    header, rows = cli_csv("sweep", "--surface", "smooth", "--v-min", "0.01", "--v-max", "1",
                           "--points", "200", "--log", "--out", out, *flags, out=out)
    vs = gwimpact.velocities(0.01, 1, 200, log=True)
    assert_columns_match(gwimpact.sweep("smooth", vs, **kw), header, rows)


def test_sweep_of_all_surfaces_is_the_cli_table(cli_csv, tmp_path):
    out = tmp_path / "s.csv"
    header, rows = cli_csv("sweep", "--surface", "all", "--v-min", "0.02", "--v-max", "0.2",
                           "--points", "40", "--out", out, out=out)
    py = gwimpact.sweep("all", gwimpact.velocities(0.02, 0.2, 40))
    assert_columns_match(py, header, rows)
    assert list(dict.fromkeys(py["surface"])) == list(gwimpact.surfaces())


def test_threshold_gives_the_cli_row(cli_csv):
    header, rows = cli_csv("threshold", "--surface", "supersmooth", "--format", "csv")
    py = gwimpact.threshold("supersmooth")
    assert_row_matches(py, header, rows)
    assert py["termination"] == "converged" and 0.02 < py["v_crit"] < 0.04


def test_threshold_with_flags_gives_the_cli_row(cli_csv):
    header, rows = cli_csv("threshold", "--surface", "smooth", "--v-lo", "0.01", "--v-hi", "0.1",
                           "--rel-tol", "1e-4", "--start-gap", "2e-8", "--format", "csv")
    py = gwimpact.threshold("smooth", v_lo=0.01, v_hi=0.1, rel_tol=1e-4, start_gap=2e-8)
    assert_row_matches(py, header, rows)


def test_curves_give_the_cli_rows(cli_csv):
    header, rows = cli_csv("curves", "--surface", "all", "--format", "csv")
    assert_columns_match(gwimpact.curves("all"), header, rows)
    header, rows = cli_csv("curves", "--surface", "smooth", "--h", "3,0.5,-1,-2.75",
                           "--format", "csv")
    assert_columns_match(gwimpact.curves("smooth", [3, 0.5, -1, -2.75]), header, rows)
    header, rows = cli_csv("curves", "--surface", "smooth", "--h-min", "-1", "--h-max", "2",
                           "--points", "7", "--format", "csv")
    assert_columns_match(gwimpact.curves("smooth", h_min=-1, h_max=2, points=7), header, rows)


def test_surfaces_are_the_cli_table(cli_csv, tmp_path):
    header, rows = cli_csv("surfaces", "--format", "csv")
    py = gwimpact.surfaces()
    assert list(py) == [r[0] for r in rows]
    for row, s in zip(rows, py.values()):
        d = s.to_dict()
        assert list(d) == header
        for name, cell in zip(header, row):
            assert same(d[name], parse_cell(cell, d[name])), name
    # the same from a file
    f = tmp_path / "mine.csv"
    f.write_text("name,eta,R,sigma,gamma,K,Y,eps,t\nmine,1e13,5e-6,5e-10,0.05,1e11,2e9,4e-10,0\n")
    header, rows = cli_csv("sweep", "--surfaces", f, "--surface", "mine", "--v-min", "0.05",
                           "--v-max", "0.5", "--points", "5", "--out", tmp_path / "o.csv",
                           out=tmp_path / "o.csv")
    assert_columns_match(gwimpact.sweep("mine", gwimpact.velocities(0.05, 0.5, 5), surfaces=f),
                         header, rows)
    mine = gwimpact.surfaces(f)["mine"]
    assert_columns_match(gwimpact.sweep(mine, gwimpact.velocities(0.05, 0.5, 5)), header, rows)


def test_work_precision_has_the_cli_columns_and_counts(cli_csv):
    header, rows = cli_csv("work-precision", "--surface", "smooth", "--velocity", "0.05",
                           "--repeats", "1")
    py = gwimpact.work_precision("smooth", 0.05, repeats=1)
    assert list(py) == header
    assert all(len(c) == len(rows) for c in py.values())
    timed = {"wall_time_s"}
    for name in header:
        if name in timed:
            continue
        j = header.index(name)
        for i, row in enumerate(rows):
            got = py[name][i]
            got = got.item() if isinstance(got, np.generic) else got
            assert same(got, parse_cell(row[j], got)), f"{name}[{i}]"
    assert np.all(py["wall_time_s"] > 0)


def test_velocities_is_the_cli_grid(cli_csv, tmp_path):
    out = tmp_path / "s.csv"
    header, rows = cli_csv("sweep", "--surface", "smooth", "--v-min", "0.3", "--v-max", "0.9",
                           "--points", "7", "--out", out, out=out)
    want = [float(r[header.index("velocity")]) for r in rows]
    assert gwimpact.velocities(0.3, 0.9, 7).tolist() == want
    assert gwimpact.velocities(0.3, 0.3, 1).tolist() == [0.3]


def test_defaults_are_the_cli_defaults(cli_csv):
    """The default row is the CLI's (above), and its scene columns are DEFAULTS."""
    header, rows = cli_csv("simulate", "--surface", "smooth", "--velocity", "0.05", "--format", "csv")
    row = dict(zip(header, rows[0]))
    d = gwimpact.DEFAULTS
    for key in ["mass", "area", "start_gap", "rtol", "atol", "max_reversals"]:
        assert float(row[key]) == d[key], key
    assert (row["solver"], row["contact"], row["adhesion"]) == (d["solver"], d["contact"], "true")
    assert row["damping"] == row["preload"] == "" and d["damping"] is d["preload"] is None
