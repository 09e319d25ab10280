"""Touchdown and takeoff from Python (docs/MODEL.md section 15):
touchdown() is the CLI's `touchdown --out` file, column for column and digit
for digit, over a linear and a stiffening bearing; its refusals are the
CLI's lines as ValueError, a scene with no fold the CLI's line as
RuntimeError; map() takes the folds' quantities with touchdown()'s columns;
touchdown(ramp=R) is the CLI's `touchdown --ramp R --out` file, and its
refusals the CLI's lines as ValueError."""

import math

import gwimpact
import pytest
from conftest import assert_columns_match

# the scene of section 15's arithmetic: a 1.5e-9 m^2 pad on a 500 kHz bearing
FLAGS = ["--area", "1.5e-9", "--bearing-frequency", "5e5"]
KW = {"area": 1.5e-9, "bearing_frequency": 5e5}


@pytest.mark.parametrize("extra, kw", [
    ([], {}),
    (["--bearing-load", "0.5", "--mass", "2e-6"], {"bearing_load": 0.5, "mass": 2e-6}),
])
def test_touchdown_is_the_cli_out_file(cli_csv, tmp_path, extra, kw):
    out = tmp_path / "t.csv"
    header, rows = cli_csv("touchdown", "--surface", "all", "--out", out, *FLAGS, *extra, out=out)
    py = gwimpact.touchdown("all", **KW, **kw)
    assert_columns_match(py, header, rows)
    assert list(py["surface"]) == ["smooth", "intermediate", "supersmooth"]


def test_one_surface_gives_one_entry_with_section_15s_numbers():
    py = gwimpact.touchdown("smooth", **KW)
    assert py["touchdown"].shape == (1,)
    # docs/MODEL.md section 15: d_TD 1.854 nm, d_TO 7.32 nm, hysteresis 5.47 nm
    assert round(py["touchdown"][0] * 1e9, 3) == 1.854
    assert round(py["takeoff"][0] * 1e9, 2) == 7.32
    assert round(py["hysteresis"][0] * 1e9, 2) == 5.47
    assert py["takeoff_kind"][0] == "fold"
    smooth = gwimpact.surfaces()["smooth"]
    assert gwimpact.touchdown(smooth, **KW)["takeoff"][0] == py["takeoff"][0]


@pytest.mark.parametrize("extra, kw", [
    ([], {"area": 1.5e-9}),
    (["--bearing-frequency", "5e5", "--contact", "sphere"], {**KW, "contact": "sphere"}),
    (["--bearing-frequency", "5e5", "--asperity", "kogut-etsion"],
     {**KW, "asperity": "kogut-etsion"}),
    (["--bearing-frequency", "5e5", "--viscoelastic", "1e-9"], {**KW, "viscoelastic": 1e-9}),
    (["--bearing-frequency", "0"], {"area": 1.5e-9, "bearing_frequency": 0.0}),
])
def test_refusals_are_the_cli_lines_as_value_error(cli_error, extra, kw):
    message = cli_error("touchdown", "--surface", "smooth", "--area", "1.5e-9", *extra)
    with pytest.raises(ValueError) as e:
        gwimpact.touchdown("smooth", **kw)
    assert str(e.value) == message


def test_no_fold_is_the_cli_line_as_runtime_error(cli):
    args = ["touchdown", "--surface", "supersmooth", "--area", "1.5e-9", "--bearing-frequency", "1e6"]
    p = cli(*args)
    assert p.returncode == 1
    line = p.stderr.strip().splitlines()[-1]
    assert "no touchdown fold" in line
    with pytest.raises(RuntimeError) as e:
        gwimpact.touchdown("supersmooth", area=1.5e-9, bearing_frequency=1e6)
    assert line == f"error: {e.value}"


def test_past_the_limits_warns():
    # the smooth HDI at gamma 0.12 on a 200 kHz bearing lands past light contact
    s = gwimpact.surfaces()["smooth"].replace(gamma=0.12)
    with pytest.warns(gwimpact.ValidityWarning, match="smooth: the landing: A_r/A_n > 10 %"):
        py = gwimpact.touchdown(s, area=1.5e-9, bearing_frequency=2e5)
    assert py["landing_area_fraction"][0] > 0.1


def test_map_takes_the_folds_quantities_with_touchdowns_columns(cli_csv, tmp_path):
    out = tmp_path / "m.csv"
    args = ["map", "--surface", "smooth", "--quantity", "hysteresis", "--x",
            "bearing_frequency=2e5:8e5:2", "--y", "gamma=0.06:0.12:2", "--out", out, *FLAGS]
    cli_csv(*args, out=out)
    text = out.read_text().splitlines()
    header = next(l for l in text if not l.startswith("#")).split(",")
    py = gwimpact.map("smooth", x=("bearing_frequency", [2e5, 8e5]),
                      y=("gamma", [0.06, 0.12]), quantity="hysteresis", **KW)
    assert list(py) == header
    assert py["hysteresis"].shape == (2, 2)
    # the cell at (8e5 Hz, gamma 0.12) is touchdown()'s number for that scene
    s = gwimpact.surfaces()["smooth"].replace(gamma=0.12)
    one = gwimpact.touchdown(s, area=1.5e-9, bearing_frequency=8e5)
    assert py["hysteresis"][1, 1] == one["hysteresis"][0]
    assert not math.isnan(py["hysteresis"][0, 0])


@pytest.mark.parametrize("flag, ramp", [("1e-4", 1e-4), ("1e-4,3e-4", [1e-4, 3e-4])])
def test_ramp_is_the_cli_ramp_out_file(cli_csv, tmp_path, flag, ramp):
    out = tmp_path / "r.csv"
    header, rows = cli_csv("touchdown", "--surface", "smooth", "--ramp", flag, "--out", out,
                           *FLAGS, out=out)
    py = gwimpact.touchdown("smooth", ramp=ramp, **KW)
    assert_columns_match(py, header, rows)
    assert list(py["ramp"]) == ([ramp] if isinstance(ramp, float) else ramp)
    # lowered at a finite rate, the slider touches down below the fold
    assert py["dynamic_touchdown"][0] < py["touchdown"][0]


@pytest.mark.parametrize("extra, kw", [
    (["--ramp-top", "1e-8"], {"ramp_top": 1e-8}),
    (["--ramp-bottom", "1e-9"], {"ramp_bottom": 1e-9}),
    (["--ramp", "0"], {"ramp": 0.0}),
    (["--ramp", "1e-4,-1e-4"], {"ramp": [1e-4, -1e-4]}),
    # over the budget of 1e4 bearing periods
    (["--ramp", "1e-12"], {"ramp": 1e-12}),
])
def test_ramp_refusals_are_the_cli_lines_as_value_error(cli_error, extra, kw):
    message = cli_error("touchdown", "--surface", "smooth", *FLAGS, *extra)
    with pytest.raises(ValueError) as e:
        gwimpact.touchdown("smooth", **KW, **kw)
    assert str(e.value) == message
