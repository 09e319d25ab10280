"""Impact dynamics of a slider on an adhesive rough (Greenwood-Williamson) surface.

The gwimpact library's studies with the CLI's flags as keywords (SI units,
`_` for `-`, the same defaults) and the CLI's CSV columns as dicts: one row as
{column: scalar}, many rows as {column: numpy array} (float64, int64, bool,
or object arrays of str; an empty optional number is NaN), ready for
pandas.DataFrame(...). Bad input raises ValueError (TypeError for a wrong
type) with the CLI's message; an unreadable file raises OSError; a failed
computation RuntimeError; Ctrl-C during a sweep KeyboardInterrupt.
help(gwimpact.FUNCTION) lists every keyword with its meaning, unit and
default; sweep, threshold, map and work_precision take progress=True (a
bar on sys.stderr) or progress=f (called as f(done, total)).
"""

import os
from typing import Callable, Literal, Optional, Sequence, Tuple, TypedDict, Union

import numpy as np
import numpy.typing as npt

__version__: str

Contact = Literal["gw", "sphere"]
AsperityName = Literal["elastic", "kogut-etsion", "thornton"]
SolverName = Literal["dop853", "dopri5", "rk4"]
EngineName = Literal["ode", "exact"]
MapParamName = Literal[
    "eta", "R", "sigma", "gamma", "K", "Y", "eps", "nu",
    "mass", "area", "start_gap", "start_gap_sigma", "damping", "preload", "viscoelastic",
    "lubricant_tension", "contact_angle", "mobile_fraction",
    "bearing_frequency", "bearing_damping",
    "velocity",
]
PathLike = Union[str, "os.PathLike[str]"]
ArrayLike = npt.ArrayLike
Columns = dict[str, np.ndarray]
Row = dict[str, Union[float, int, bool, str, None]]
Progress = Union[None, bool, Callable[[int, int], object]]

class Defaults(TypedDict):
    mass: float
    area: float
    start_gap: float
    start_gap_sigma: None
    contact: str
    asperity: str
    adhesion: bool
    meniscus: bool
    lubricant_tension: None
    contact_angle: None
    mobile_fraction: None
    damping: None
    preload: None
    viscoelastic: None
    bearing_frequency: None
    bearing_damping: None
    bearing_load: None
    bearing_exponent: None
    horizon: None
    max_reversals: int
    max_time: None
    solver: str
    rtol: float
    atol: float
    step: float
    accuracy: float

DEFAULTS: Defaults
"""The scene keywords' defaults (those of the CLI's flags)."""

class ValidityWarning(UserWarning):
    """A result outside the model's limits: summits past yield, a real contact
    area above 10 % of the nominal, or too few summits for a statistic."""

class YieldWarning(ValidityWarning):
    """Summits driven past the CEB yield interference (elastic model past its validity)."""

class InputWarning(UserWarning):
    """An input far from a head-disk contact (an area, mass or speed), naming
    the likely unit slip (the CLI's warning, with keywords)."""

class Surface:
    """A combined head-disk surface (GW summits), SI units; the same columns as
    the surfaces CSV (`gwimpact surfaces --format csv`).

    name   the name it is shown (and selected) by
    eta    summit density [1/m^2]
    R      summit radius [m]
    sigma  standard deviation of summit heights [m]
    gamma  surface energy [N/m] (J/m^2); 0 turns adhesion off
    K      Hertz constant K = (4/3) E* [Pa]
    Y      yield strength [Pa] (the yield check and the elastic-plastic laws)
    eps    Lennard-Jones equilibrium spacing [m]
    t      lubricant thickness [m] (reported only)
    nu     Poisson's ratio (default 0.3)

    Derived (read-only): A0 = eta R sigma, B0 = gamma / (K sigma), R0 = R / sigma,
    eps0 = eps / sigma, t0 = t / sigma. Values are checked as the surfaces CSV
    is (ValueError with the CLI's message).
    """

    def __init__(
        self,
        name: str,
        *,
        eta: float,
        R: float,
        sigma: float,
        gamma: float,
        K: float,
        Y: float,
        eps: float,
        t: float = 0.0,
        nu: float = 0.3,
    ) -> None: ...
    @property
    def name(self) -> str: ...
    @property
    def eta(self) -> float:
        """Summit density [1/m^2]."""
    @property
    def R(self) -> float:
        """Summit radius [m]."""
    @property
    def sigma(self) -> float:
        """Standard deviation of summit heights [m]."""
    @property
    def gamma(self) -> float:
        """Surface energy [N/m]; 0 turns adhesion off."""
    @property
    def K(self) -> float:
        """Hertz constant K = (4/3) E* [Pa]."""
    @property
    def Y(self) -> float:
        """Yield strength [Pa] (the yield check and the elastic-plastic laws)."""
    @property
    def eps(self) -> float:
        """Lennard-Jones equilibrium spacing [m]."""
    @property
    def t(self) -> float:
        """Lubricant thickness [m] (reported only)."""
    @property
    def nu(self) -> float:
        """Poisson's ratio (the CEB hardness factor, the elastic-plastic laws)."""
    @property
    def A0(self) -> float:
        """A0 = eta R sigma."""
    @property
    def B0(self) -> float:
        """B0 = gamma / (K sigma)."""
    @property
    def R0(self) -> float:
        """R0 = R / sigma."""
    @property
    def eps0(self) -> float:
        """eps0 = eps / sigma."""
    @property
    def t0(self) -> float:
        """t0 = t / sigma."""
    def to_dict(self) -> dict[str, Union[str, float]]:
        """The row of `gwimpact surfaces --format csv`: raw inputs, then groups."""
    def replace(
        self,
        *,
        name: str = ...,
        eta: float = ...,
        R: float = ...,
        sigma: float = ...,
        gamma: float = ...,
        K: float = ...,
        Y: float = ...,
        eps: float = ...,
        t: float = ...,
        nu: float = ...,
    ) -> Surface:
        """A copy with some raw inputs changed, checked again.

        name, eta, R, sigma, gamma, K, Y, eps, t, nu
                       the constructor's keywords (the class's docstring gives
                       their meaning and SI unit); those left out are kept
        """
    def __eq__(self, other: object) -> bool: ...

SurfaceArg = Union[str, Surface]

def surfaces(path: Optional[PathLike] = None) -> dict[str, Surface]:
    """{name: Surface}: the surfaces of a surfaces CSV, by name, in file order.

    path           the CSV (columns name, eta, R, sigma, gamma, K, Y, eps, and
                   optionally t and nu, in SI units, as cases/surfaces.csv);
                   None: the built-in Table 1 (smooth, intermediate,
                   supersmooth)
    """

def velocities(v_min: float, v_max: float, points: int, log: bool = False) -> npt.NDArray[np.float64]:
    """A float64 array of speeds [m/s], the sweep grid of the CLI's
    `--v-min --v-max --points [--log]`.

    v_min          the first speed [m/s]
    v_max          the last speed [m/s] (>= v_min)
    points         the number of speeds (1 to 10^6)
    log            geometric spacing (else even); False
    """

def simulate(
    surface: SurfaceArg,
    velocity: float,
    *,
    surfaces: Optional[PathLike] = None,
    exact: bool = False,
    trace: bool = False,
    mass: float = 1.6e-6,
    area: float = 1e-8,
    start_gap: float = 6.5e-9,
    start_gap_sigma: Optional[float] = None,
    contact: Contact = "gw",
    asperity: AsperityName = "elastic",
    adhesion: bool = True,
    meniscus: bool = False,
    lubricant_tension: Optional[float] = None,
    contact_angle: Optional[float] = None,
    mobile_fraction: Optional[float] = None,
    damping: Optional[float] = None,
    preload: Optional[float] = None,
    viscoelastic: Optional[float] = None,
    bearing_frequency: Optional[float] = None,
    bearing_damping: Optional[float] = None,
    bearing_load: Optional[float] = None,
    bearing_exponent: Optional[float] = None,
    horizon: Optional[float] = None,
    max_reversals: int = 1000,
    max_time: Optional[float] = None,
    solver: SolverName = "dop853",
    rtol: float = 1e-12,
    atol: float = 1e-14,
    step: float = 0.05,
    accuracy: float = 1e-9,
) -> dict:
    """One impact at speed `velocity` towards the disk: the row of `gwimpact
    simulate --format csv` as {column: value} (floats, ints, bools, str; an
    empty optional number is NaN).

    surface        a surface name (a row of `surfaces`, or of the built-in
                   Table 1) or a Surface
    velocity       impact speed towards the disk [m/s]
    surfaces       path of a surfaces CSV that `surface` names a row of (as
                   cases/surfaces.csv); None: the built-in Table 1
    exact          also solve the impact exactly (energy solution, no time
                   stepping; no damping or viscoelastic term): adds
                   outcome_exact, e_exact, h_min_exact, reversals_exact; False
    trace          adds "trace": {t [s], d [m], h [sigma], v [m/s], force [N],
                   branch, kinetic_energy [J], energy_lost [J], kind: array},
                   one entry per accepted step and located event; False
    mass           slider mass [kg]; 1.6e-6
    area           nominal contact area A_n [m^2] (contact="gw" only); 1e-8
    start_gap      start (and rebound) gap d0 [m]; 6.5e-9
    start_gap_sigma  the start gap in units of the surface's sigma, d0 = N sigma
                   (instead of start_gap); None
    contact        the contact model: "gw" (a Greenwood-Williamson ensemble of
                   summits) or "sphere" (one smooth sphere of radius R); "gw"
    asperity       the summits' (or sphere's) law: "elastic" (Hertz, the paper's
                   model), "kogut-etsion" (Kogut-Etsion loading, Hertzian
                   unloading about a residual) or "thornton" (Thornton's
                   elastic-perfectly plastic sphere, contact="sphere");
                   "elastic"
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
                   (1e-3 s or 1e6 time scales t_s, whichever is longer)
    solver         the time integrator: "dop853" or "dopri5" (adaptive
                   Runge-Kutta) or "rk4" (fixed step); "dop853"
    rtol           relative tolerance of dop853 and dopri5 (dimensionless); from
                   accuracy (1e-12)
    atol           absolute tolerance, in the dimensionless h = d / sigma and
                   V = v / v_s; from accuracy (1e-14)
    step           the fixed step of rk4 [t_s, the impact's time scale]; 0.05
    accuracy       the target |e - e_exact| (dimensionless, 1e-10 at best); 1e-9.
                   It picks rtol = accuracy / 1000 and atol = rtol / 100, as the
                   CLI's --accuracy does; solver, rtol and atol override it

    e = v_out / v_in (0 unless rebound); e_energy = sqrt(W_r / W_d) at the
    simulated h_min; e_paper = W_r*/W_d* (the paper's energy ratio, compare
    with e^2). h in units of sigma, the rest SI. A YieldWarning tells when
    summits pass yield.

    With bearing_frequency the run is the air bearing's, through its
    contacts until the slider flies, sticks or the horizon (as the CLI's
    simulate): the row gains its outcome, contacts, e_1, last_contact_time,
    settle_spacing and energy balance (`contacts` gives each contact).
    """

def contacts(
    surface: SurfaceArg,
    velocity: float,
    *,
    surfaces: Optional[PathLike] = None,
    mass: float = 1.6e-6,
    area: float = 1e-8,
    start_gap: float = 6.5e-9,
    start_gap_sigma: Optional[float] = None,
    contact: Contact = "gw",
    asperity: AsperityName = "elastic",
    adhesion: bool = True,
    meniscus: bool = False,
    lubricant_tension: Optional[float] = None,
    contact_angle: Optional[float] = None,
    mobile_fraction: Optional[float] = None,
    damping: Optional[float] = None,
    preload: Optional[float] = None,
    viscoelastic: Optional[float] = None,
    bearing_frequency: Optional[float] = None,
    bearing_damping: Optional[float] = None,
    bearing_load: Optional[float] = None,
    bearing_exponent: Optional[float] = None,
    horizon: Optional[float] = None,
    max_reversals: int = 1000,
    max_time: Optional[float] = None,
    solver: SolverName = "dop853",
    rtol: float = 1e-12,
    atol: float = 1e-14,
    step: float = 0.05,
    accuracy: float = 1e-9,
) -> dict:
    """The contacts of one air-bearing run (bearing_frequency is needed): the
    rows of `gwimpact simulate --contacts F.csv` as {column: array}, one
    entry per stay in the contact zone (times and speeds at its edge, e_k,
    h_min, peak force, contact time, losses, with the scene's columns). The
    run is simulate's, so e[0] is its row's e_1.

    surface        a surface name (a row of `surfaces`, or of the built-in
                   Table 1) or a Surface
    velocity       impact speed towards the disk [m/s]
    surfaces       path of a surfaces CSV that `surface` names a row of (as
                   cases/surfaces.csv); None: the built-in Table 1
    mass           slider mass [kg]; 1.6e-6
    area           nominal contact area A_n [m^2] (contact="gw" only); 1e-8
    start_gap      start (and rebound) gap d0 [m]; 6.5e-9
    start_gap_sigma  the start gap in units of the surface's sigma, d0 = N sigma
                   (instead of start_gap); None
    contact        the contact model: "gw" (a Greenwood-Williamson ensemble of
                   summits) or "sphere" (one smooth sphere of radius R); "gw"
    asperity       the summits' (or sphere's) law: "elastic" (Hertz, the paper's
                   model), "kogut-etsion" (Kogut-Etsion loading, Hertzian
                   unloading about a residual) or "thornton" (Thornton's
                   elastic-perfectly plastic sphere, contact="sphere");
                   "elastic"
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
                   (1e-3 s or 1e6 time scales t_s, whichever is longer)
    solver         the time integrator: "dop853" or "dopri5" (adaptive
                   Runge-Kutta) or "rk4" (fixed step); "dop853"
    rtol           relative tolerance of dop853 and dopri5 (dimensionless); from
                   accuracy (1e-12)
    atol           absolute tolerance, in the dimensionless h = d / sigma and
                   V = v / v_s; from accuracy (1e-14)
    step           the fixed step of rk4 [t_s, the impact's time scale]; 0.05
    accuracy       the target |e - e_exact| (dimensionless, 1e-10 at best); 1e-9.
                   It picks rtol = accuracy / 1000 and atol = rtol / 100, as the
                   CLI's --accuracy does; solver, rtol and atol override it

    """

def sweep(
    surface: SurfaceArg,
    velocities: ArrayLike,
    *,
    engine: EngineName = "ode",
    surfaces: Optional[PathLike] = None,
    progress: Progress = None,
    mass: float = 1.6e-6,
    area: float = 1e-8,
    start_gap: float = 6.5e-9,
    start_gap_sigma: Optional[float] = None,
    contact: Contact = "gw",
    asperity: AsperityName = "elastic",
    adhesion: bool = True,
    meniscus: bool = False,
    lubricant_tension: Optional[float] = None,
    contact_angle: Optional[float] = None,
    mobile_fraction: Optional[float] = None,
    damping: Optional[float] = None,
    preload: Optional[float] = None,
    viscoelastic: Optional[float] = None,
    bearing_frequency: Optional[float] = None,
    bearing_damping: Optional[float] = None,
    bearing_load: Optional[float] = None,
    bearing_exponent: Optional[float] = None,
    horizon: Optional[float] = None,
    max_reversals: int = 1000,
    max_time: Optional[float] = None,
    solver: SolverName = "dop853",
    rtol: float = 1e-12,
    atol: float = 1e-14,
    step: float = 0.05,
    accuracy: float = 1e-9,
) -> Columns:
    """One impact per speed, in parallel with the GIL released, in input
    order: the rows of `gwimpact sweep` as {column: array} (float64, int64,
    bool, or object arrays of str; an empty optional number is NaN), ready
    for pandas.DataFrame. Ctrl-C stops it (KeyboardInterrupt).

    surface        a surface name, "all" (the surfaces' rows one after the
                   other) or a Surface
    velocities     the impact speeds [m/s], any 1-D array-like (at most 10^6)
    engine         "ode" (the integration) or "exact" (the energy solution; no
                   damping or viscoelastic term; its time columns are NaN);
                   "ode"
    surfaces       path of a surfaces CSV that `surface` names a row of (as
                   cases/surfaces.csv); None: the built-in Table 1
    progress       True: a bar on sys.stderr (redrawn on a terminal, else a
                   line a second); a callable f(done, total): called from this
                   thread about ten times a second and once at the end with
                   done = total (an exception it raises ends the call with that
                   exception); None or False: nothing; None
    mass           slider mass [kg]; 1.6e-6
    area           nominal contact area A_n [m^2] (contact="gw" only); 1e-8
    start_gap      start (and rebound) gap d0 [m]; 6.5e-9
    start_gap_sigma  the start gap in units of the surface's sigma, d0 = N sigma
                   (instead of start_gap); None
    contact        the contact model: "gw" (a Greenwood-Williamson ensemble of
                   summits) or "sphere" (one smooth sphere of radius R); "gw"
    asperity       the summits' (or sphere's) law: "elastic" (Hertz, the paper's
                   model), "kogut-etsion" (Kogut-Etsion loading, Hertzian
                   unloading about a residual) or "thornton" (Thornton's
                   elastic-perfectly plastic sphere, contact="sphere");
                   "elastic"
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
                   (1e-3 s or 1e6 time scales t_s, whichever is longer)
    solver         the time integrator: "dop853" or "dopri5" (adaptive
                   Runge-Kutta) or "rk4" (fixed step); "dop853"
    rtol           relative tolerance of dop853 and dopri5 (dimensionless); from
                   accuracy (1e-12)
    atol           absolute tolerance, in the dimensionless h = d / sigma and
                   V = v / v_s; from accuracy (1e-14)
    step           the fixed step of rk4 [t_s, the impact's time scale]; 0.05
    accuracy       the target |e - e_exact| (dimensionless, 1e-10 at best); 1e-9.
                   It picks rtol = accuracy / 1000 and atol = rtol / 100, as the
                   CLI's --accuracy does; solver, rtol and atol override it
    """

def threshold(
    surface: SurfaceArg,
    *,
    v_lo: float = 1e-3,
    v_hi: float = 1.0,
    rel_tol: float = 1e-6,
    engine: EngineName = "ode",
    surfaces: Optional[PathLike] = None,
    progress: Progress = None,
    mass: float = 1.6e-6,
    area: float = 1e-8,
    start_gap: float = 6.5e-9,
    start_gap_sigma: Optional[float] = None,
    contact: Contact = "gw",
    asperity: AsperityName = "elastic",
    adhesion: bool = True,
    meniscus: bool = False,
    lubricant_tension: Optional[float] = None,
    contact_angle: Optional[float] = None,
    mobile_fraction: Optional[float] = None,
    damping: Optional[float] = None,
    preload: Optional[float] = None,
    viscoelastic: Optional[float] = None,
    bearing_frequency: Optional[float] = None,
    bearing_damping: Optional[float] = None,
    bearing_load: Optional[float] = None,
    bearing_exponent: Optional[float] = None,
    horizon: Optional[float] = None,
    max_reversals: int = 1000,
    max_time: Optional[float] = None,
    solver: SolverName = "dop853",
    rtol: float = 1e-12,
    atol: float = 1e-14,
    step: float = 0.05,
    accuracy: float = 1e-9,
) -> dict:
    """The sticking threshold v_c [m/s] of one surface: the speed where the
    outcome changes from stuck or captured (below) to rebound (above). A
    32-speed geometric scan of [v_lo, v_hi] then bisection in log v until
    (v_hi - v_lo) / v_hi <= rel_tol. Returns the row of `gwimpact threshold
    --format csv` (v_crit is NaN unless the search converged; a
    RuntimeWarning says why).

    surface        a surface name (a row of `surfaces`, or of the built-in
                   Table 1) or a Surface
    v_lo           the bracket's low end [m/s]; 1e-3
    v_hi           the bracket's high end [m/s]; 1.0
    rel_tol        the bracket's relative width at the end (dimensionless); 1e-6
    engine         "ode" or "exact" (the energy solution; no damping or
                   viscoelastic term) decides each impact; "ode"

    With bearing_frequency, where sticking can be a band of speeds, it is
    every change of outcome along v_in instead, as the CLI's threshold lists
    them: {column: array}, one entry per transition (below and above: no
    contact, flies, stuck or bouncing, with their contacts), and a
    RuntimeWarning when there is none.
    surfaces       path of a surfaces CSV that `surface` names a row of (as
                   cases/surfaces.csv); None: the built-in Table 1
    progress       True: a bar on sys.stderr (redrawn on a terminal, else a
                   line a second); a callable f(done, total): called from this
                   thread about ten times a second and once at the end with
                   done = total (an exception it raises ends the call with that
                   exception); None or False: nothing; None
    mass           slider mass [kg]; 1.6e-6
    area           nominal contact area A_n [m^2] (contact="gw" only); 1e-8
    start_gap      start (and rebound) gap d0 [m]; 6.5e-9
    start_gap_sigma  the start gap in units of the surface's sigma, d0 = N sigma
                   (instead of start_gap); None
    contact        the contact model: "gw" (a Greenwood-Williamson ensemble of
                   summits) or "sphere" (one smooth sphere of radius R); "gw"
    asperity       the summits' (or sphere's) law: "elastic" (Hertz, the paper's
                   model), "kogut-etsion" (Kogut-Etsion loading, Hertzian
                   unloading about a residual) or "thornton" (Thornton's
                   elastic-perfectly plastic sphere, contact="sphere");
                   "elastic"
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
                   (1e-3 s or 1e6 time scales t_s, whichever is longer)
    solver         the time integrator: "dop853" or "dopri5" (adaptive
                   Runge-Kutta) or "rk4" (fixed step); "dop853"
    rtol           relative tolerance of dop853 and dopri5 (dimensionless); from
                   accuracy (1e-12)
    atol           absolute tolerance, in the dimensionless h = d / sigma and
                   V = v / v_s; from accuracy (1e-14)
    step           the fixed step of rk4 [t_s, the impact's time scale]; 0.05
    accuracy       the target |e - e_exact| (dimensionless, 1e-10 at best); 1e-9.
                   It picks rtol = accuracy / 1000 and atol = rtol / 100, as the
                   CLI's --accuracy does; solver, rtol and atol override it
    """

def map(
    surface: SurfaceArg,
    x: Tuple[MapParamName, ArrayLike],
    y: Tuple[MapParamName, ArrayLike],
    *,
    quantity: Literal["v_crit", "e", "contacts", "e_1", "outcome"] = "v_crit",
    velocity: Optional[float] = None,
    v_lo: float = 1e-3,
    v_hi: float = 1.0,
    rel_tol: float = 1e-6,
    engine: EngineName = "ode",
    surfaces: Optional[PathLike] = None,
    progress: Progress = None,
    mass: float = 1.6e-6,
    area: float = 1e-8,
    start_gap: float = 6.5e-9,
    start_gap_sigma: Optional[float] = None,
    contact: Contact = "gw",
    asperity: AsperityName = "elastic",
    adhesion: bool = True,
    meniscus: bool = False,
    lubricant_tension: Optional[float] = None,
    contact_angle: Optional[float] = None,
    mobile_fraction: Optional[float] = None,
    damping: Optional[float] = None,
    preload: Optional[float] = None,
    viscoelastic: Optional[float] = None,
    bearing_frequency: Optional[float] = None,
    bearing_damping: Optional[float] = None,
    bearing_load: Optional[float] = None,
    bearing_exponent: Optional[float] = None,
    horizon: Optional[float] = None,
    max_reversals: int = 1000,
    max_time: Optional[float] = None,
    solver: SolverName = "dop853",
    rtol: float = 1e-12,
    atol: float = 1e-14,
    step: float = 0.05,
    accuracy: float = 1e-9,
) -> Columns:
    """v_c [m/s] (quantity "v_crit", searched as threshold() does) or one
    impact at `velocity` (quantity "e") at every point of the grid x by y.
    Runs in parallel with the GIL released; Ctrl-C stops it
    (KeyboardInterrupt). Returns the columns of `gwimpact map` as 2-D arrays
    shaped (len(y values), len(x values)): result[c][j, k] is the point
    (x[k], y[j]). A point that fails keeps its row with the reason
    (termination or error column) and a RuntimeWarning counts them.

    surface        the base surface: a name (a row of `surfaces`, or of the
                   built-in Table 1) or a Surface; what no axis varies comes
                   from it and from the keywords
    x              the x axis: a pair (parameter, increasing values in its SI
                   unit), the parameter a surface column (eta [1/m^2], R [m],
                   sigma [m], gamma [N/m], K [Pa], Y [Pa], eps [m], nu) or a
                   scene keyword (mass [kg], area [m^2], start_gap [m],
                   start_gap_sigma [sigma], damping [N s/m], preload [N],
                   viscoelastic [s], bearing_frequency [Hz], bearing_damping;
                   velocity [m/s] for quantity "e" and the bearing's)
    y              the y axis, in the same form
    quantity       "v_crit" (the sticking threshold) or "e" (one impact's
                   outcome and COR); with bearing_frequency "contacts", "e_1" or
                   "outcome" (a bearing run's, at a speed as "e"), and then its rows
                   have contacts and e_1; or "touchdown", "takeoff" or
                   "hysteresis" (d_TD, d_TO, d_TO - d_TD [m]: the folds as
                   touchdown() finds them, no run and no velocity; the rows
                   have its columns); "v_crit"
    velocity       impact speed of quantity "e" [m/s] (unless velocity is an
                   axis); None
    v_lo           the threshold bracket's low end [m/s]; 1e-3
    v_hi           the threshold bracket's high end [m/s]; 1.0
    rel_tol        the bracket's relative width at the end (dimensionless); 1e-6
    engine         "ode" or "exact" (the energy solution; no damping or
                   viscoelastic term); "ode"
    surfaces       path of a surfaces CSV that `surface` names a row of (as
                   cases/surfaces.csv); None: the built-in Table 1
    progress       True: a bar on sys.stderr (redrawn on a terminal, else a
                   line a second); a callable f(done, total): called from this
                   thread about ten times a second and once at the end with
                   done = total (an exception it raises ends the call with that
                   exception); None or False: nothing; None
    mass           slider mass [kg]; 1.6e-6
    area           nominal contact area A_n [m^2] (contact="gw" only); 1e-8
    start_gap      start (and rebound) gap d0 [m]; 6.5e-9
    start_gap_sigma  the start gap in units of the surface's sigma, d0 = N sigma
                   (instead of start_gap); None
    contact        the contact model: "gw" (a Greenwood-Williamson ensemble of
                   summits) or "sphere" (one smooth sphere of radius R); "gw"
    asperity       the summits' (or sphere's) law: "elastic" (Hertz, the paper's
                   model), "kogut-etsion" (Kogut-Etsion loading, Hertzian
                   unloading about a residual) or "thornton" (Thornton's
                   elastic-perfectly plastic sphere, contact="sphere");
                   "elastic"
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
                   (1e-3 s or 1e6 time scales t_s, whichever is longer)
    solver         the time integrator: "dop853" or "dopri5" (adaptive
                   Runge-Kutta) or "rk4" (fixed step); "dop853"
    rtol           relative tolerance of dop853 and dopri5 (dimensionless); from
                   accuracy (1e-12)
    atol           absolute tolerance, in the dimensionless h = d / sigma and
                   V = v / v_s; from accuracy (1e-14)
    step           the fixed step of rk4 [t_s, the impact's time scale]; 0.05
    accuracy       the target |e - e_exact| (dimensionless, 1e-10 at best); 1e-9.
                   It picks rtol = accuracy / 1000 and atol = rtol / 100, as the
                   CLI's --accuracy does; solver, rtol and atol override it
    """

def touchdown(
    surface: SurfaceArg,
    *,
    surfaces: Optional[PathLike] = None,
    ramp: Optional[Union[float, Sequence[float]]] = None,
    ramp_top: Optional[float] = None,
    ramp_bottom: Optional[float] = None,
    mass: float = 1.6e-6,
    area: float = 1e-8,
    start_gap: float = 6.5e-9,
    start_gap_sigma: Optional[float] = None,
    contact: Contact = "gw",
    asperity: AsperityName = "elastic",
    adhesion: bool = True,
    meniscus: bool = False,
    lubricant_tension: Optional[float] = None,
    contact_angle: Optional[float] = None,
    mobile_fraction: Optional[float] = None,
    damping: Optional[float] = None,
    preload: Optional[float] = None,
    viscoelastic: Optional[float] = None,
    bearing_frequency: Optional[float] = None,
    bearing_damping: Optional[float] = None,
    bearing_load: Optional[float] = None,
    bearing_exponent: Optional[float] = None,
    horizon: Optional[float] = None,
    max_reversals: int = 1000,
    max_time: Optional[float] = None,
    solver: SolverName = "dop853",
    rtol: float = 1e-12,
    atol: float = 1e-14,
    step: float = 0.05,
    accuracy: float = 1e-9,
) -> dict:
    """The quasi-static touchdown and takeoff of a slider on its air bearing
    (bearing_frequency is needed), from the force tables (no run but the
    ramp's): the rows of `gwimpact touchdown --out F.csv` as {column:
    array}, one entry per surface. Lowering the flying height d_f, the
    flying equilibrium ends at the touchdown fold (column touchdown = d_TD
    [m]) and the slider lands in contact; raising it, the unload branch lets
    go at the takeoff (takeoff = d_TO [m], takeoff_kind "fold" or
    "release"); hysteresis = d_TO - d_TD [m]; the spacings and interface
    forces at the touchdown fold, the landing and the takeoff, and where the
    model holds at each (A_r / A_n, the summits in contact, the fraction
    past yield), with the scene's columns.

    surface        a surface name, "all" (the surfaces' rows one after the
                   other) or a Surface
    surfaces       path of a surfaces CSV that `surface` names a row of (as
                   cases/surfaces.csv); None: the built-in Table 1
    ramp           the slow ramp's rate R [m/s], a float or a list of them:
                   the flying height lowered at R from ramp_top through
                   touchdown to ramp_bottom and raised back, the slider's
                   motion on its bearing integrated; the rows are then those
                   of `gwimpact touchdown --ramp R[,R2,..] --out F.csv`, one
                   per surface and rate, in that order; None (the folds' rows)
    ramp_top       the flying height the ramp starts and ends at [m], above
                   d_TD; None (d_TO + 0.2 (d_TO - d_TD))
    ramp_bottom    the flying height the ramp turns at [m]; None
                   (d_TD - 0.2 (d_TO - d_TD))
    mass           slider mass [kg]; 1.6e-6
    area           nominal contact area A_n [m^2] (contact="gw" only); 1e-8
    start_gap      start (and rebound) gap d0 [m]; 6.5e-9
    start_gap_sigma  the start gap in units of the surface's sigma, d0 = N sigma
                   (instead of start_gap); None
    contact        the contact model: "gw" (a Greenwood-Williamson ensemble of
                   summits) or "sphere" (one smooth sphere of radius R); "gw"
    asperity       the summits' (or sphere's) law: "elastic" (Hertz, the paper's
                   model), "kogut-etsion" (Kogut-Etsion loading, Hertzian
                   unloading about a residual) or "thornton" (Thornton's
                   elastic-perfectly plastic sphere, contact="sphere");
                   "elastic"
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
                   (1e-3 s or 1e6 time scales t_s, whichever is longer)
    solver         the time integrator: "dop853" or "dopri5" (adaptive
                   Runge-Kutta) or "rk4" (fixed step); "dop853"
    rtol           relative tolerance of dop853 and dopri5 (dimensionless); from
                   accuracy (1e-12)
    atol           absolute tolerance, in the dimensionless h = d / sigma and
                   V = v / v_s; from accuracy (1e-14)
    step           the fixed step of rk4 [t_s, the impact's time scale]; 0.05
    accuracy       the target |e - e_exact| (dimensionless, 1e-10 at best); 1e-9.
                   It picks rtol = accuracy / 1000 and atol = rtol / 100, as the
                   CLI's --accuracy does; solver, rtol and atol override it

    The folds take the GW ensemble's elastic law (with the meniscus or not)
    and the bearing's k_b / A_n (and P_b / A_n, preload / A_n); start_gap,
    damping, bearing_damping, horizon and the solver do not enter them (the
    scene is still checked as the CLI checks it). A ValueError says what is
    refused (no bearing_frequency, contact="sphere", a plastic asperity law,
    viscoelastic); a surface with no fold in the range searched raises a
    RuntimeError naming the range (the CLI's exit 1). A ValidityWarning
    (YieldWarning for yield) tells when a point of the path is past the
    model's limits. A ramp_top or ramp_bottom without a ramp, a rate <= 0
    or a ramp too slow for its run's budget (1e4 bearing periods) raise a
    ValueError with the CLI's line.
    """

def curves(
    surface: SurfaceArg,
    h: Optional[ArrayLike] = None,
    *,
    h_min: float = -3.0,
    h_max: float = 3.0,
    points: int = 121,
    surfaces: Optional[PathLike] = None,
) -> Columns:
    """The paper's quasi-static works against mean separation h = d / sigma
    (its Figs. 3-6), in units of A_n K sigma: W_d1*, W_d2*, W_d* = W_d1* +
    W_d2*, W_l* = 2 pi A0 B0 I_1(h), W_r* = W_d* - W_l* and e_paper = W_r* /
    W_d* (columns wd1, wd2, wd, wl, wr, e): the rows of `gwimpact curves
    --format csv` as {column: array}.

    surface        a surface name, "all" (the surfaces' rows one after the
                   other) or a Surface
    h              the separations [sigma] (a number or a 1-D array-like,
                   |h| <= 1000); None: the grid of h_min, h_max, points
    h_min          the grid's first h [sigma]; -3.0
    h_max          the grid's last h [sigma]; 3.0
    points         the grid's number of h (>= 2); 121
    surfaces       path of a surfaces CSV that `surface` names a row of (as
                   cases/surfaces.csv); None: the built-in Table 1
    """

def work_precision(
    surface: SurfaceArg,
    velocity: float,
    *,
    repeats: int = 15,
    surfaces: Optional[PathLike] = None,
    progress: Progress = None,
    mass: float = 1.6e-6,
    area: float = 1e-8,
    start_gap: float = 6.5e-9,
    start_gap_sigma: Optional[float] = None,
    contact: Contact = "gw",
    asperity: AsperityName = "elastic",
    adhesion: bool = True,
    meniscus: bool = False,
    lubricant_tension: Optional[float] = None,
    contact_angle: Optional[float] = None,
    mobile_fraction: Optional[float] = None,
    damping: Optional[float] = None,
    preload: Optional[float] = None,
    viscoelastic: Optional[float] = None,
    bearing_frequency: Optional[float] = None,
    bearing_damping: Optional[float] = None,
    bearing_load: Optional[float] = None,
    bearing_exponent: Optional[float] = None,
    horizon: Optional[float] = None,
    max_reversals: int = 1000,
    max_time: Optional[float] = None,
) -> Columns:
    """Error of e and h_min against the exact energy solution (with damping or
    viscoelastic summits, which have none: against Dop853 at rtol 1e-14; the
    "reference" column says which), against the median wall time of one
    impact [s] over `repeats` timed runs, for every integrator: dopri5 and
    dop853 at rtol = atol = 1e-3 ... 1e-13 in half decades, rk4 at steps 4 ...
    4e-3 t_s. The rows of `gwimpact work-precision` as {column: array}. A
    configuration that fails is left out with a RuntimeWarning. It takes the
    physics keywords only (the integrators are what it varies).

    surface        a surface name (a row of `surfaces`, or of the built-in
                   Table 1) or a Surface
    velocity       impact speed towards the disk [m/s]
    repeats        timed runs per configuration (the median is reported); 15
    surfaces       path of a surfaces CSV that `surface` names a row of (as
                   cases/surfaces.csv); None: the built-in Table 1
    progress       True: a bar on sys.stderr (redrawn on a terminal, else a
                   line a second); a callable f(done, total): called from this
                   thread about ten times a second and once at the end with
                   done = total (an exception it raises ends the call with that
                   exception); None or False: nothing; None
    mass           slider mass [kg]; 1.6e-6
    area           nominal contact area A_n [m^2] (contact="gw" only); 1e-8
    start_gap      start (and rebound) gap d0 [m]; 6.5e-9
    start_gap_sigma  the start gap in units of the surface's sigma, d0 = N sigma
                   (instead of start_gap); None
    contact        the contact model: "gw" (a Greenwood-Williamson ensemble of
                   summits) or "sphere" (one smooth sphere of radius R); "gw"
    asperity       the summits' (or sphere's) law: "elastic" (Hertz, the paper's
                   model), "kogut-etsion" (Kogut-Etsion loading, Hertzian
                   unloading about a residual) or "thornton" (Thornton's
                   elastic-perfectly plastic sphere, contact="sphere");
                   "elastic"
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
                   (1e-3 s or 1e6 time scales t_s, whichever is longer)
    """

FitBounds = Union[
    None, Literal["log"], Tuple[float, float], Tuple[float, float, Literal["log"]]
]

def fit(
    velocity: ArrayLike,
    e: ArrayLike,
    e_err: Optional[ArrayLike] = None,
    *,
    surface: SurfaceArg,
    fit: dict[MapParamName, FitBounds],
    outcome: Optional[list[Literal["rebound", "stuck"]]] = None,
    engine: EngineName = "ode",
    v_lo: float = 1e-3,
    v_hi: float = 1.0,
    rel_tol: float = 1e-6,
    curves: bool = False,
    surfaces: Optional[PathLike] = None,
    mass: float = 1.6e-6,
    area: float = 1e-8,
    start_gap: float = 6.5e-9,
    start_gap_sigma: Optional[float] = None,
    contact: Contact = "gw",
    asperity: AsperityName = "elastic",
    adhesion: bool = True,
    meniscus: bool = False,
    lubricant_tension: Optional[float] = None,
    contact_angle: Optional[float] = None,
    mobile_fraction: Optional[float] = None,
    damping: Optional[float] = None,
    preload: Optional[float] = None,
    viscoelastic: Optional[float] = None,
    bearing_frequency: Optional[float] = None,
    bearing_damping: Optional[float] = None,
    bearing_load: Optional[float] = None,
    bearing_exponent: Optional[float] = None,
    horizon: Optional[float] = None,
    max_reversals: int = 1000,
    max_time: Optional[float] = None,
    solver: SolverName = "dop853",
    rtol: float = 1e-12,
    atol: float = 1e-14,
    step: float = 0.05,
    accuracy: float = 1e-9,
) -> dict:
    """Fits 1 to 3 parameters of the surface and scene to measured restitution
    by weighted least squares (Levenberg-Marquardt from the base values and
    from a coarse scan of the bounds), as `gwimpact fit` does. Returns the
    columns of `gwimpact fit --out` as arrays (parameter, estimate,
    std_error, lo, hi, scale, start, at_bound, corr_1..3, then the fitted
    scene's), and "correlation" (2-D), "chi2", "dof", "chi2_per_dof",
    "v_crit" (NaN when not found), "identifiable", "warnings" (list of str,
    each also a RuntimeWarning), "termination", "impacts", "residuals" (the
    columns of `--residuals`). Bad input raises ValueError before any work.

    velocity       the measured impact speeds [m/s], a 1-D array-like
    e              the measured COR at each speed (0: stuck), a 1-D array-like
    e_err          one standard deviation of each e; None (unweighted)
    surface        a surface name (a row of `surfaces`, or of the built-in
                   Table 1) or a Surface: the base values
    fit            {name: None | "log" | (lo, hi) | (lo, hi, "log")}: the
                   parameters (any map parameter but velocity, in SI units),
                   within their valid range by default, on a log scale with "log"
    outcome        "rebound" or "stuck" per speed (stuck is e = 0); None (from e)
    engine         "ode" or "exact" (the energy solution; no damping or
                   viscoelastic term) decides each impact; "ode"
    v_lo           the low end of the fitted scene's v_c bracket [m/s]; 1e-3
    v_hi           the high end of that bracket [m/s]; 1.0
    rel_tol        that bracket's relative width at the end (dimensionless); 1e-6
    curves         also return "curve" (velocity, e_fit, e_start over the
                   data's speeds) and, for one parameter, "profile" (the
                   parameter against chi2); False
    surfaces       path of a surfaces CSV that `surface` names a row of (as
                   cases/surfaces.csv); None: the built-in Table 1
    mass           slider mass [kg]; 1.6e-6
    area           nominal contact area A_n [m^2] (contact="gw" only); 1e-8
    start_gap      start (and rebound) gap d0 [m]; 6.5e-9
    start_gap_sigma  the start gap in units of the surface's sigma, d0 = N sigma
                   (instead of start_gap); None
    contact        the contact model: "gw" (a Greenwood-Williamson ensemble of
                   summits) or "sphere" (one smooth sphere of radius R); "gw"
    asperity       the summits' (or sphere's) law: "elastic" (Hertz, the paper's
                   model), "kogut-etsion" (Kogut-Etsion loading, Hertzian
                   unloading about a residual) or "thornton" (Thornton's
                   elastic-perfectly plastic sphere, contact="sphere");
                   "elastic"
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
                   (1e-3 s or 1e6 time scales t_s, whichever is longer)
    solver         the time integrator: "dop853" or "dopri5" (adaptive
                   Runge-Kutta) or "rk4" (fixed step); "dop853"
    rtol           relative tolerance of dop853 and dopri5 (dimensionless); from
                   accuracy (1e-12)
    atol           absolute tolerance, in the dimensionless h = d / sigma and
                   V = v / v_s; from accuracy (1e-14)
    step           the fixed step of rk4 [t_s, the impact's time scale]; 0.05
    accuracy       the target |e - e_exact| (dimensionless, 1e-10 at best); 1e-9.
                   It picks rtol = accuracy / 1000 and atol = rtol / 100, as the
                   CLI's --accuracy does; solver, rtol and atol override it"""
