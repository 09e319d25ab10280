"""gwimpact.fit: the parameters fitted back from data gwimpact made, the
CLI's `fit --out` columns and numbers, and bad input refused with ValueError."""

import csv
import io
import math

import gwimpact
import numpy as np
import pytest
from conftest import assert_columns_match

SPEEDS = np.geomspace(0.02, 0.5, 12)


def truth():
    """e of the smooth surface with gamma = 0.12 (the exact engine) at SPEEDS."""
    surface = gwimpact.surfaces()["smooth"].replace(gamma=0.12)
    return gwimpact.sweep(surface, SPEEDS, engine="exact")["e"]


def test_noise_free_data_are_fitted_back_to_1e_6():
    e = truth()
    r = gwimpact.fit(SPEEDS, e, surface="smooth", fit={"gamma": (0.01, 1, "log")},
                     engine="exact")
    assert isinstance(r["estimate"], np.ndarray)
    assert list(r["parameter"]) == ["gamma"]
    assert abs(r["estimate"][0] / 0.12 - 1) < 1e-6
    assert r["identifiable"] and r["warnings"] == []
    assert r["start"][0] == 0.09  # the smooth surface's gamma
    assert r["residuals"]["e"].shape == (12,)
    assert list(r["residuals"]["outcome_fit"][:3]) == ["stuck"] * 3


def test_noisy_data_are_recovered_within_three_standard_errors():
    e = truth()
    noisy = np.where(e > 0, e + 0.002 * np.random.default_rng(5).standard_normal(e.size), 0.0)
    r = gwimpact.fit(SPEEDS, noisy, np.full(e.size, 0.002), surface="smooth",
                     fit={"gamma": (0.01, 1, "log")}, engine="exact", curves=True)
    se = r["std_error"][0]
    assert abs(r["estimate"][0] - 0.12) < 3 * se
    assert 0.3 < r["chi2_per_dof"] < 2.5
    assert r["dof"] == 8  # 9 rebounds less 1 parameter
    assert r["correlation"].shape == (1, 1)
    assert 0.03 < r["v_crit"] < 0.05
    # the chi^2 profile has its least value at the estimate's neighbours
    prof = r["profile"]
    i = int(np.argmin(prof["chi2"]))
    assert abs(prof["gamma"][i] - r["estimate"][0]) < 2 * se
    assert r["curve"]["velocity"].size == r["curve"]["e_fit"].size > 100


def test_the_columns_and_numbers_are_the_clis(cli, tmp_path):
    """Same data, same settings: the Python dict's table is the CLI's file."""
    e = truth()
    data = tmp_path / "d.csv"
    data.write_text("velocity,e\n" + "".join(f"{float(v)!r},{float(x)!r}\n" for v, x in zip(SPEEDS, e)))
    out = tmp_path / "p.csv"
    p = cli("fit", "--data", data, "--surface", "smooth", "--fit", "gamma=0.01:1:log",
            "--fit", "eps=1e-10:1e-9:log", "--engine", "exact", "--out", out)
    assert p.returncode == 0, p.stderr
    text = out.read_text()
    assert text.startswith("# gwimpact fit --data ")
    rows = list(csv.reader(io.StringIO("".join(
        l + "\n" for l in text.splitlines() if not l.startswith("#")))))
    py = gwimpact.fit(SPEEDS, e, surface="smooth",
                      fit={"gamma": (0.01, 1, "log"), "eps": (1e-10, 1e-9, "log")},
                      engine="exact")
    table = {k: v for k, v in py.items() if isinstance(v, np.ndarray) and v.ndim == 1}
    assert_columns_match(table, rows[0], rows[1:])


def test_a_pair_that_enters_as_one_group_warns_and_gives_no_errors():
    e = truth()
    with pytest.warns(RuntimeWarning, match="not identifiable"):
        r = gwimpact.fit(SPEEDS, e, surface="smooth",
                         fit={"mass": (1e-7, 1e-5, "log"), "area": (1e-9, 1e-7, "log")},
                         engine="exact")
    assert not r["identifiable"]
    assert all(math.isnan(s) for s in r["std_error"])


@pytest.mark.parametrize("args, keywords, message", [
    (([0.1, 0.2], [0.5, 1.2]), {}, "invalid e = 1.2: must be in [0, 1] (measurement 2)"),
    (([0.1, 0.0], [0.5, 0.6]), {}, "invalid velocity = 0: must be > 0 (measurement 2)"),
    (([0.1, 0.2], [0.5]), {}, "invalid e = 1 values: must have as many values as velocity (2)"),
    (([0.1], [0.5], [0.0]), {}, "invalid e_err = 0: must be > 0"),
    (([0.1], [0.5]), {"fit": {"gamma": None, "start-gap": None, "start_gap": None}},
     "start_gap is fitted twice"),
    (([0.1], [0.5]), {"fit": {"velocity": None}}, "data's axis"),
    (([0.1], [0.5]), {"fit": {"foo": None}}, "unknown parameter 'foo'"),
    (([0.1], [0.5]), {"fit": {"gamma": (0.01, 20)}}, "invalid gamma = 20: must be in [0, 10]"),
    (([0.1], [0.5]), {"fit": {"gamma": "log"}}, "log scale needs LO > 0"),
    (([0.1], [0.5]), {"fit": {}}, "invalid fit"),
    (([0.1], [0.5]), {"outcome": ["stuck"]}, "a stuck measurement has e = 0"),
    (([0.1], [0.5]), {"outcome": ["bounced"]}, "must be rebound or stuck"),
])
def test_bad_input_raises_value_error(args, keywords, message):
    kw = {"surface": "smooth", "fit": {"gamma": None}, **keywords}
    with pytest.raises(ValueError) as info:
        gwimpact.fit(*args, **kw)
    assert message in str(info.value)


def test_a_malformed_fit_entry_is_a_type_error():
    with pytest.raises(TypeError, match="must be None"):
        gwimpact.fit([0.1], [0.5], surface="smooth", fit={"gamma": (1, 2, 3, 4)})
