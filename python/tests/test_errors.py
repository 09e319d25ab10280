"""Bad input: ValueError with the CLI's message (what it prints after
'error: '), TypeError for wrong types, OSError for unreadable files."""

import math

import gwimpact
import pytest



def with_flags(command, base, flags):
    """`command` with the flags of `base` ({flag: value}) changed by `flags` (a list)."""
    merged, i = dict(base), 0
    while i < len(flags):
        if i + 1 < len(flags) and not flags[i + 1].startswith("--"):
            merged[flags[i]] = flags[i + 1]
            i += 2
        else:
            merged[flags[i]] = None
            i += 1
    args = [command]
    for flag, value in merged.items():
        args += [flag] if value is None else [flag, value]
    return args

# (CLI flags added to `simulate --surface smooth --velocity 0.1`, Python keywords)
BAD_SCENES = [
    (["--velocity", "0"], {"velocity": 0}),
    (["--velocity", "-1e-3"], {"velocity": -1e-3}),
    (["--velocity", "nan"], {"velocity": math.nan}),
    (["--velocity", "2000"], {"velocity": 2000.0}),
    (["--mass", "0"], {"mass": 0}),
    (["--mass", "-1e-6"], {"mass": -1e-6}),
    (["--area", "inf"], {"area": math.inf}),
    (["--start-gap", "0"], {"start_gap": 0.0}),
    (["--start-gap", "5e-10"], {"start_gap": 5e-10}),
    (["--max-time", "0"], {"max_time": 0}),
    (["--max-reversals", "0"], {"max_reversals": 0}),
    (["--damping", "-1"], {"damping": -1}),
    (["--preload", "-0.05"], {"preload": -0.05}),
    (["--solver", "euler"], {"solver": "euler"}),
    (["--rtol", "1e-20"], {"rtol": 1e-20}),
    (["--atol", "1"], {"atol": 1}),
    (["--solver", "rk4", "--step", "100"], {"solver": "rk4", "step": 100}),
    (["--surface", "rough"], {"surface": "rough"}),
    (["--surface", "all"], {"surface": "all"}),
    (["--damping", "1", "--exact"], {"damping": 1.0, "exact": True}),
    (["--asperity", "thornton"], {"asperity": "thornton"}),
]


@pytest.mark.parametrize("flags,kw", BAD_SCENES)
def test_simulate_refuses_what_the_cli_refuses_with_its_message(cli_error, flags, kw):
    message = cli_error(*with_flags("simulate", {"--surface": "smooth", "--velocity": "0.1"}, flags))
    kw = {"surface": "smooth", "velocity": 0.1, **kw}
    with pytest.raises(ValueError) as e:
        gwimpact.simulate(kw.pop("surface"), kw.pop("velocity"), **kw)
    assert str(e.value) == message


@pytest.mark.parametrize("args,call", [
    (["--v-min", "0", "--v-max", "1", "--points", "3"], (0, 1, 3)),
    (["--v-min", "1", "--v-max", "0.01", "--points", "3"], (1, 0.01, 3)),
    (["--v-min", "0.1", "--v-max", "1e300", "--points", "3"], (0.1, 1e300, 3)),
    (["--v-min", "0.01", "--v-max", "1", "--points", "0"], (0.01, 1, 0)),
    (["--v-min", "0.01", "--v-max", "1", "--points", "1000000000"], (0.01, 1, 10**9)),
])
def test_velocities_refuses_what_sweep_refuses(cli_error, args, call):
    message = cli_error("sweep", "--surface", "smooth", *args)
    with pytest.raises(ValueError) as e:
        gwimpact.velocities(*call)
    assert str(e.value) == message


def test_sweep_refuses_bad_speeds_and_scenes_before_any_work(cli_error):
    with pytest.raises(ValueError, match=r"^invalid velocity = -1: must be > 0$"):
        gwimpact.sweep("smooth", [0.1, -1.0])
    with pytest.raises(ValueError, match=r"^invalid points = 0: must be >= 1$"):
        gwimpact.sweep("smooth", [])
    with pytest.raises(ValueError, match="must be 1-D"):
        gwimpact.sweep("smooth", [[0.1, 0.2]])
    message = cli_error("sweep", "--surface", "smooth", "--v-min", "0.1", "--v-max", "1",
                        "--points", "3", "--mass", "0")
    with pytest.raises(ValueError) as e:
        gwimpact.sweep("smooth", [0.1, 0.5, 1.0], mass=0)
    assert str(e.value) == message


@pytest.mark.parametrize("args,kw", [
    (["--v-lo", "0"], {"v_lo": 0}),
    (["--v-lo", "0.5", "--v-hi", "0.1"], {"v_lo": 0.5, "v_hi": 0.1}),
    (["--rel-tol", "1"], {"rel_tol": 1}),
    (["--rel-tol", "1e-20"], {"rel_tol": 1e-20}),
    (["--mass", "2"], {"mass": 2}),
])
def test_threshold_refuses_what_the_cli_refuses(cli_error, args, kw):
    message = cli_error(*with_flags("threshold", {"--surface": "smooth"}, args))
    with pytest.raises(ValueError) as e:
        gwimpact.threshold("smooth", **kw)
    assert str(e.value) == message


@pytest.mark.parametrize("args,call", [
    (["--h-min", "-2000"], {"h_min": -2000}),
    (["--h-max", "nan"], {"h_max": math.nan}),
    (["--points", "1"], {"points": 1}),
    (["--h-min", "1", "--h-max", "0"], {"h_min": 1, "h_max": 0}),
    (["--h", "1,2000"], {"h": [1, 2000]}),
    (["--surface", "nope"], {"surface": "nope"}),
])
def test_curves_refuse_what_the_cli_refuses(cli_error, args, call):
    message = cli_error(*with_flags("curves", {"--surface": "smooth"}, args))
    with pytest.raises(ValueError) as e:
        gwimpact.curves(call.pop("surface", "smooth"), **call)
    assert str(e.value) == message


@pytest.mark.parametrize("args,kw", [
    (["--repeats", "0"], {"repeats": 0}),
    (["--velocity", "0"], {"velocity": 0}),
    (["--viscoelastic", "1e-9", "--asperity", "kogut-etsion"],
     {"viscoelastic": 1e-9, "asperity": "kogut-etsion"}),
    (["--viscoelastic", "-1"], {"viscoelastic": -1.0}),
])
def test_work_precision_refuses_what_the_cli_refuses(cli_error, args, kw):
    base = {"--surface": "smooth", "--velocity": "0.05"}
    message = cli_error(*with_flags("work-precision", base, args))
    kw = {"velocity": 0.05, **kw}
    with pytest.raises(ValueError) as e:
        gwimpact.work_precision("smooth", kw.pop("velocity"), **kw)
    assert str(e.value) == message


def test_bad_surfaces_files_give_the_cli_message(cli, tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("name,eta,R,sigma,gamma,K,Y,eps,t\nx,1e13,1e-6,0,0.09,1e11,1e9,4e-10,0\n")
    p = cli("surfaces", "--surfaces", bad)
    with pytest.raises(ValueError) as e:
        gwimpact.surfaces(bad)
    assert "error: " + str(e.value) in p.stderr
    missing = tmp_path / "missing.csv"
    p = cli("surfaces", "--surfaces", missing)
    with pytest.raises(FileNotFoundError) as e:
        gwimpact.surfaces(missing)
    assert "error: " + str(e.value) in p.stderr
    with pytest.raises(FileNotFoundError):
        gwimpact.simulate("smooth", 0.05, surfaces=missing)


def test_a_surface_is_checked_as_the_csv_is():
    s = gwimpact.surfaces()["smooth"]
    with pytest.raises(ValueError, match=r"^invalid sigma = 0: must be > 0$"):
        s.replace(sigma=0.0)
    with pytest.raises(ValueError, match="must be smaller than the summit radius"):
        gwimpact.Surface("x", eta=1e13, R=1e-9, sigma=1e-8, gamma=0.0, K=1e11, Y=1e9, eps=4e-10)
    assert s.replace(gamma=0.0).gamma == 0.0 and s.replace().to_dict() == s.to_dict()


def test_wrong_types_raise_type_error():
    with pytest.raises(TypeError, match="velocity"):
        gwimpact.simulate("smooth", "fast")
    with pytest.raises(TypeError, match="surface"):
        gwimpact.simulate(3, 0.05)
    with pytest.raises(TypeError, match="argument 'mass'"):
        gwimpact.simulate("smooth", 0.05, mass="heavy")
    with pytest.raises(TypeError, match="argument 'adhesion'"):
        gwimpact.simulate("smooth", 0.05, adhesion="no")
    with pytest.raises(TypeError, match="unexpected keyword argument 'velocity_ms'"):
        gwimpact.sweep("smooth", [0.1], velocity_ms=1)
    with pytest.raises(TypeError, match="unexpected keyword argument 'rtol'"):
        gwimpact.work_precision("smooth", 0.05, rtol=1e-9)
    with pytest.raises(TypeError, match="unexpected keyword argument 'x'"):
        gwimpact.surfaces()["smooth"].replace(x=1)
    with pytest.raises(TypeError):
        gwimpact.Surface("x", eta=1e13)


def test_contact_and_accuracy_are_checked():
    with pytest.raises(ValueError, match=r"^invalid contact = flat: must be gw or sphere$"):
        gwimpact.simulate("smooth", 0.05, contact="flat")
    with pytest.raises(ValueError, match=r"^invalid accuracy = 2: must be in \[1e-10, 0.1\]"):
        gwimpact.simulate("smooth", 0.05, accuracy=2.0)
    with pytest.raises(ValueError, match=r"^invalid accuracy = 1e-11: must be >= 1e-10"):
        gwimpact.simulate("smooth", 0.05, accuracy=1e-11)
    # accuracy picks the tolerances as --accuracy does (rtol = accuracy / 1000);
    # an explicit rtol overrides it
    r = gwimpact.simulate("smooth", 0.05, accuracy=1e-6)
    assert (r["rtol"], r["atol"]) == (1e-6 / 1e3, 1e-6 / 1e3 / 100)
    assert r["outcome"] == "rebound" and abs(r["e"] - gwimpact.simulate("smooth", 0.05)["e"]) < 1e-6
    assert gwimpact.simulate("smooth", 0.05, accuracy=1e-6, rtol=1e-10)["rtol"] == 1e-10


def test_yield_is_a_warning():
    with pytest.warns(gwimpact.YieldWarning, match="yield"):
        gwimpact.simulate("smooth", 5.0)
    with pytest.warns(gwimpact.YieldWarning, match="smooth: 1 of 2 impacts"):
        gwimpact.sweep("smooth", [0.1, 5.0])


# A surface inside every accepted range but so rough at the scale of its summits
# (sigma = 1e-11 m) that from a start gap of 1e-5 m (1e6 sigma) the free flight
# needs more steps than a stroke may take: a failed computation, not bad input
# (the CLI exits 1 for it, tests/cli_outputs.rs).
SOFT = dict(eta=1e6, R=1e-8, sigma=1e-11, gamma=0.0, K=1e5, Y=1e9, eps=1e-11, t=0.0)


def test_a_failed_computation_is_a_runtime_error_with_the_clis_message(cli, tmp_path):
    soft = gwimpact.Surface("soft", **SOFT)
    with pytest.raises(RuntimeError, match=r"^integration failed during the load stroke .* Need more than 200000 steps\.$") as e:
        gwimpact.simulate(soft, 1.0, start_gap=1e-5)
    # the same message as the CLI's (after 'error: '), which exits 1 for it
    columns = ["eta", "R", "sigma", "gamma", "K", "Y", "eps", "t"]
    path = tmp_path / "soft.csv"
    path.write_text("name," + ",".join(columns) + "\nsoft," + ",".join(str(SOFT[c]) for c in columns) + "\n")
    p = cli("simulate", "--surfaces", path, "--surface", "soft", "--velocity", "1", "--start-gap", "1e-5")
    assert p.returncode == 1, p.stderr
    assert p.stderr.strip().splitlines()[-1] == f"error: {e.value}"


def test_an_unconverged_threshold_warns_and_has_no_value():
    # rebound over the whole bracket: nothing to bisect
    with pytest.warns(RuntimeWarning, match="no transition: rebound over the whole bracket"):
        t = gwimpact.threshold("smooth", v_lo=0.1, v_hi=1.0)
    assert math.isnan(t["v_crit"]) and t["termination"].startswith("no transition")
    assert (t["v_lo"], t["v_hi"]) == (0.1, 1.0)


def test_errors_name_the_keywords_not_the_cli_flags():
    with pytest.raises(ValueError, match=r"^invalid start_gap = 0: "):
        gwimpact.simulate("smooth", 0.05, start_gap=0)
    with pytest.raises(ValueError) as e:
        gwimpact.simulate("smooth", 0.05, asperity="thornton")
    assert "use contact sphere" in str(e.value) and "--" not in str(e.value)


def test_a_solver_keyword_the_solver_does_not_use_is_checked_and_warned_of():
    """step is rk4's: with dop853 a bad one is refused, a good one runs with a
    UserWarning (as the CLI warns); rtol with rk4 likewise."""
    import warnings
    with pytest.raises(ValueError, match=r"invalid step = -1: must be in \[1e-5, 10\] t_s"):
        gwimpact.simulate("smooth", 0.1, step=-1.0)
    with pytest.warns(UserWarning, match=r"step = 0.1 is unused: dop853 chooses its own steps"):
        gwimpact.simulate("smooth", 0.1, step=0.1)
    with pytest.warns(UserWarning, match=r"rtol = 1e-8 is unused: rk4 takes fixed steps"):
        gwimpact.simulate("smooth", 0.1, solver="rk4", rtol=1e-8)
    with warnings.catch_warnings(record=True) as seen:
        warnings.simplefilter("always")
        gwimpact.simulate("smooth", 0.1, solver="rk4", step=0.05)
    # (the scene's validity warnings may come; no word of an unused keyword)
    assert not [w for w in seen if "unused" in str(w.message)], [str(w.message) for w in seen]


def test_the_model_limits_are_warnings():
    # the default scene at 0.05 m/s reaches h_min = -6.09 sigma: A_r/A_n = 0.64
    with pytest.warns(gwimpact.ValidityWarning, match="real contact area is 0.6"):
        r = gwimpact.simulate("smooth", 0.05)
    assert abs(r["area_fraction"] - 0.64) < 0.01 and r["summits_in_contact"] > 1e5
    # a 1 um^2 pad holds 18 summits: not a statistic
    with pytest.warns(gwimpact.ValidityWarning, match="not a statistic: 18 summits"):
        gwimpact.simulate("smooth", 0.05, area=1e-12)
    # one line per limit for a sweep, with the count
    with pytest.warns(gwimpact.ValidityWarning, match="smooth: 3 of 3 impacts reach a real contact area"):
        gwimpact.sweep("smooth", [0.05, 0.1, 0.2])


def test_the_usual_slips_warn_as_the_cli_does():
    with pytest.warns(gwimpact.InputWarning, match="velocity 50 is in m/s.*would be velocity 0.05"):
        gwimpact.simulate("smooth", 50.0)
    with pytest.warns(gwimpact.InputWarning, match="its area is area 1e-8"):
        gwimpact.simulate("smooth", 0.05, area=100e-6)
    with pytest.warns(gwimpact.InputWarning, match="1.6e-3 g would be mass 1.6e-6"):
        gwimpact.simulate("smooth", 0.05, mass=1.6e-3)
