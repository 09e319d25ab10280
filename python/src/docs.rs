//! The keyword lists that several docstrings share, as macros that expand to
//! string literals (`#[doc = physics_keywords!()]`), so each function's
//! `help()` lists every keyword it takes with its meaning, unit and default.
//! python/gwimpact.pyi repeats each docstring; python/tests/test_docs.py
//! checks that they agree and that every keyword a function takes is listed.

/// The physics keywords (`scene::PHYSICS`), one entry each.
macro_rules! physics_keywords {
    () => {
        "mass           slider mass [kg]; 1.6e-6
area           nominal contact area A_n [m^2] (contact=\"gw\" only); 1e-8
start_gap      start (and rebound) gap d0 [m]; 6.5e-9
start_gap_sigma  the start gap in units of the surface's sigma, d0 = N sigma
               (instead of start_gap); None
contact        the contact model: \"gw\" (a Greenwood-Williamson ensemble of
               summits) or \"sphere\" (one smooth sphere of radius R); \"gw\"
asperity       the summits' (or sphere's) law: \"elastic\" (Hertz, the paper's
               model), \"kogut-etsion\" (Kogut-Etsion loading, Hertzian
               unloading about a residual) or \"thornton\" (Thornton's
               elastic-perfectly plastic sphere, contact=\"sphere\");
               \"elastic\"
adhesion       gamma's adhesion and pull-off (False: as gamma = 0; not the
               meniscus); True
meniscus       the lubricant meniscus (needs the surface's t); False
lubricant_tension  the meniscus's gamma_L [N/m]; None (0.024)
contact_angle  the meniscus's contact angle [deg], in [0, 90); None (0)
mobile_fraction  the film's mobile fraction; None (1)
damping        viscous damping c [N s/m]; None (no damping term)
preload        constant force towards the disk [N]; None (no preload)
viscoelastic   the summits' dissipative constant A [s] (Kuwabara-Kono term
               on each summit's Hertz force; elastic asperities only); None
               (no viscoelastic term)
bearing_frequency  the air bearing's heave frequency f_b [Hz]: each run
               goes on through its contacts until the slider flies,
               sticks or the horizon (fit refuses it); None
bearing_damping  the bearing's damping ratio, in [0, 1); None (0.05)
bearing_load   the bearing's load P_b [N] (stiffening form); None (linear)
bearing_exponent  the stiffening exponent; None (1)
horizon        the end of a bearing run [s]; None (100 bearing periods or
               the time limit, whichever is longer)
max_reversals  reversals before a run is called captured; 1000
max_time       simulated time before a run is called captured [s]; None
               (1e-3 s or 1e6 time scales t_s, whichever is longer)"
    };
}

/// The solver keywords (`scene::SOLVER`), one entry each.
macro_rules! solver_keywords {
    () => {
        "solver         the time integrator: \"dop853\" or \"dopri5\" (adaptive
               Runge-Kutta) or \"rk4\" (fixed step); \"dop853\"
rtol           relative tolerance of dop853 and dopri5 (dimensionless); from
               accuracy (1e-12)
atol           absolute tolerance, in the dimensionless h = d / sigma and
               V = v / v_s; from accuracy (1e-14)
step           the fixed step of rk4 [t_s, the impact's time scale]; 0.05
accuracy       the target |e - e_exact| (dimensionless, 1e-10 at best); 1e-9.
               It picks rtol = accuracy / 1000 and atol = rtol / 100, as the
               CLI's --accuracy does; solver, rtol and atol override it"
    };
}

/// The `surfaces` keyword.
macro_rules! surfaces_keyword {
    () => {
        "surfaces       path of a surfaces CSV that `surface` names a row of (as
               cases/surfaces.csv); None: the built-in Table 1"
    };
}

/// The `progress` keyword of long calls.
macro_rules! progress_keyword {
    () => {
        "progress       True: a bar on sys.stderr (redrawn on a terminal, else a
               line a second); a callable f(done, total): called from this
               thread about ten times a second and once at the end with
               done = total (an exception it raises ends the call with that
               exception); None or False: nothing; None"
    };
}
