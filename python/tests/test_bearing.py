"""The air bearing from Python (docs/MODEL.md section 14): its keywords are
taken, and simulate, sweep, threshold and map give the CLI's rows for the
same bearing scene; contacts() is the CLI's --contacts file; fit refuses it."""

import gwimpact
import pytest
from conftest import assert_columns_match, parse_cell, same

# the scene of section 14's sizes: the smooth HDI on a 1.5e-9 m^2 pad, 500 kHz
FLAGS = ["--area", "1.5e-9", "--bearing-frequency", "5e5"]
KW = {"area": 1.5e-9, "bearing_frequency": 5e5}


def test_simulate_with_the_bearing_is_the_cli_row_and_contacts_file(cli_csv, tmp_path):
    out = tmp_path / "contacts.csv"
    header, rows = cli_csv("simulate", "--surface", "smooth", "--velocity", "0.05",
                           "--format", "csv", *FLAGS)
    py = gwimpact.simulate("smooth", 0.05, **KW)
    assert list(py) == header
    for name, cell in zip(header, rows[0]):
        assert same(py[name], parse_cell(cell, py[name])), f"{name}: {py[name]!r} vs {cell!r}"
    assert py["outcome"] == "flies" and py["contacts"] == 3
    c_header, c_rows = cli_csv("simulate", "--surface", "smooth", "--velocity", "0.05",
                               "--contacts", out, *FLAGS, out=out)
    each = gwimpact.contacts("smooth", 0.05, **KW)
    assert_columns_match(each, c_header, c_rows)
    assert len(each["e"]) == 3 and each["e"][0] == py["e_1"]
    with pytest.raises(ValueError, match="bearing_frequency = None: is needed by contacts"):
        gwimpact.contacts("smooth", 0.05)


def test_sweep_with_the_bearing_gives_the_cli_rows(cli_csv, tmp_path):
    out = tmp_path / "sweep.csv"
    header, rows = cli_csv("sweep", "--surface", "smooth", "--v-min", "0.0205", "--v-max", "0.0505",
                           "--points", "4", "--out", out, *FLAGS, out=out)
    py = gwimpact.sweep("smooth", gwimpact.velocities(0.0205, 0.0505, 4), **KW)
    assert_columns_match(py, header, rows)
    assert set(py["outcome"]) == {"flies", "stuck"}


def test_threshold_with_the_bearing_lists_the_cli_transitions(cli_csv, tmp_path):
    out = tmp_path / "t.csv"
    args = ["threshold", "--surface", "smooth", "--v-lo", "0.015", "--v-hi", "0.025",
            "--out", out, *FLAGS]
    header, rows = cli_csv(*args, out=out)
    py = gwimpact.threshold("smooth", v_lo=0.015, v_hi=0.025, **KW)
    assert_columns_match(py, header, rows)
    assert list(py["below"]) == ["no contact", "flies", "stuck"]
    with pytest.warns(RuntimeWarning, match="no change of outcome"):
        none = gwimpact.threshold("smooth", v_lo=0.001, v_hi=0.005, **KW)
    assert all(len(column) == 0 for column in none.values())


def test_fit_refuses_the_bearing_in_one_line():
    with pytest.raises(ValueError, match="switches on the air bearing, which a fit does not take"):
        gwimpact.fit([0.05, 0.1], [0.8, 0.9], surface="smooth", fit={"gamma": None}, **KW)


def test_map_takes_the_bearings_quantities_and_axes(cli_csv, tmp_path):
    out = tmp_path / "m.csv"
    args = ["map", "--surface", "smooth", "--quantity", "outcome", "--x",
            "bearing-frequency=3e5:1e6:3:log", "--y", "velocity=0.015:0.05:2", "--out", out, *FLAGS]
    cli_csv(*args, out=out)
    text = out.read_text().splitlines()
    header = next(l for l in text if not l.startswith("#")).split(",")
    py = gwimpact.map("smooth", x=("bearing_frequency", [3e5, 3e5 * (1e6 / 3e5) ** 0.5, 1e6]),
                      y=("velocity", [0.015, 0.05]), quantity="outcome", **KW)
    assert list(py) == header
    assert py["contacts"].shape == (2, 3)
    assert set(py["outcome"].ravel()) <= {"flies", "stuck", "bouncing"}
