"""Impact dynamics of a slider on an adhesive rough (Greenwood-Williamson) surface.

The gwimpact library's studies with the CLI's flags as keywords (SI units,
`_` for `-`, the same defaults) and the CLI's CSV columns as dicts: one row as
{column: scalar}, many rows as {column: numpy array} (float64, int64, bool,
or object arrays of str; an empty optional number is NaN), ready for
pandas.DataFrame(...). Bad input raises ValueError (TypeError for a wrong
type) with the CLI's message; an unreadable file raises OSError; a failed
computation RuntimeError; Ctrl-C during a sweep KeyboardInterrupt.
"""

import os
from typing import Literal, Optional, Tuple, TypedDict, Union

import numpy as np
import numpy.typing as npt

__version__: str

Contact = Literal["gw", "sphere"]
AsperityName = Literal["elastic", "kogut-etsion", "thornton"]
SolverName = Literal["dop853", "dopri5", "rk4"]
EngineName = Literal["ode", "exact"]
MapParamName = Literal[
    "eta", "R", "sigma", "gamma", "K", "Y", "eps", "nu",
    "mass", "area", "start_gap", "damping", "preload", "viscoelastic", "velocity",
]
PathLike = Union[str, "os.PathLike[str]"]
ArrayLike = npt.ArrayLike
Columns = dict[str, np.ndarray]
Row = dict[str, Union[float, int, bool, str, None]]

class Defaults(TypedDict):
    mass: float
    area: float
    start_gap: float
    contact: str
    asperity: str
    adhesion: bool
    damping: None
    preload: None
    viscoelastic: None
    max_reversals: int
    max_time: None
    solver: str
    rtol: float
    atol: float
    step: float
    accuracy: float

DEFAULTS: Defaults
"""The scene keywords' defaults (those of the CLI's flags)."""

class YieldWarning(UserWarning):
    """Summits driven past the CEB yield interference (elastic model past its validity)."""

class Surface:
    """A combined head-disk surface (GW summits), SI units: one row of the surfaces CSV.

    Derived groups: A0 = eta R sigma, B0 = gamma / (K sigma), R0 = R / sigma,
    eps0 = eps / sigma, t0 = t / sigma. Values are checked as the surfaces
    CSV is (ValueError with the CLI's message).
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
        """A copy with some raw inputs changed, checked again."""
    def __eq__(self, other: object) -> bool: ...

SurfaceArg = Union[str, Surface]

def surfaces(path: Optional[PathLike] = None) -> dict[str, Surface]:
    """The surfaces of the CSV at `path` (columns name,eta,R,sigma,gamma,K,Y,eps,t and optionally nu),
    or the built-in Table 1 (smooth, intermediate, supersmooth), by name."""

def velocities(v_min: float, v_max: float, points: int, log: bool = False) -> npt.NDArray[np.float64]:
    """`points` speeds [m/s] from v_min to v_max, evenly spaced or geometric (log):
    the grid of `gwimpact sweep --v-min --v-max --points [--log]`."""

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
    contact: Contact = "gw",
    asperity: AsperityName = "elastic",
    adhesion: bool = True,
    damping: Optional[float] = None,
    preload: Optional[float] = None,
    viscoelastic: Optional[float] = None,
    max_reversals: int = 1000,
    max_time: Optional[float] = None,
    solver: SolverName = "dop853",
    rtol: float = 1e-12,
    atol: float = 1e-14,
    step: float = 0.05,
    accuracy: float = 1e-9,
) -> dict:
    """One impact at `velocity` [m/s]: the row of `gwimpact simulate --format csv`.

    mass [kg], area [m^2] (nominal contact area A_n), start_gap [m] (d0),
    damping [N s/m], preload [N] (towards the disk), viscoelastic [s] (the
    summits' dissipative constant A; elastic asperities only), max_time [s] (None: 1e-3 s
    or 1e6 time scales t_s, whichever is longer), step [t_s] (rk4 only);
    accuracy is the target |e - e_exact| (>= 1e-10): it picks Dop853's rtol =
    accuracy / 1000 and atol = rtol / 100, as --accuracy does; solver, rtol and
    atol (dimensionless: h = d / sigma, V = v / v_s) override it. exact=True adds the exact
    energy solution's outcome_exact, e_exact, h_min_exact, reversals_exact;
    trace=True adds "trace": {t [s], d [m], h, v [m/s], force [N], branch,
    kinetic_energy [J], energy_lost [J], kind: array}.
    """

def sweep(
    surface: SurfaceArg,
    velocities: ArrayLike,
    *,
    engine: EngineName = "ode",
    surfaces: Optional[PathLike] = None,
    mass: float = 1.6e-6,
    area: float = 1e-8,
    start_gap: float = 6.5e-9,
    contact: Contact = "gw",
    asperity: AsperityName = "elastic",
    adhesion: bool = True,
    damping: Optional[float] = None,
    preload: Optional[float] = None,
    viscoelastic: Optional[float] = None,
    max_reversals: int = 1000,
    max_time: Optional[float] = None,
    solver: SolverName = "dop853",
    rtol: float = 1e-12,
    atol: float = 1e-14,
    step: float = 0.05,
    accuracy: float = 1e-9,
) -> Columns:
    """One impact per speed of the 1-D `velocities` [m/s], in parallel with the
    GIL released, in input order: the rows of `gwimpact sweep` as {column: array}.
    `surface` may be "all". engine: "ode" or "exact" (the energy solution, no
    damping; time columns NaN). Ctrl-C raises KeyboardInterrupt."""

def threshold(
    surface: SurfaceArg,
    *,
    v_lo: float = 1e-3,
    v_hi: float = 1.0,
    rel_tol: float = 1e-6,
    engine: EngineName = "ode",
    surfaces: Optional[PathLike] = None,
    mass: float = 1.6e-6,
    area: float = 1e-8,
    start_gap: float = 6.5e-9,
    contact: Contact = "gw",
    asperity: AsperityName = "elastic",
    adhesion: bool = True,
    damping: Optional[float] = None,
    preload: Optional[float] = None,
    viscoelastic: Optional[float] = None,
    max_reversals: int = 1000,
    max_time: Optional[float] = None,
    solver: SolverName = "dop853",
    rtol: float = 1e-12,
    atol: float = 1e-14,
    step: float = 0.05,
    accuracy: float = 1e-9,
) -> dict:
    """The sticking threshold v_c [m/s] in [v_lo, v_hi] (scan, then bisection in
    log v to (v_hi - v_lo) / v_hi <= rel_tol): the row of `gwimpact threshold
    --format csv`. v_crit is NaN unless converged (a RuntimeWarning says why)."""

def map(
    surface: SurfaceArg,
    x: Tuple[MapParamName, ArrayLike],
    y: Tuple[MapParamName, ArrayLike],
    *,
    quantity: Literal["v_crit", "e"] = "v_crit",
    velocity: Optional[float] = None,
    v_lo: float = 1e-3,
    v_hi: float = 1.0,
    rel_tol: float = 1e-6,
    engine: EngineName = "ode",
    surfaces: Optional[PathLike] = None,
    mass: float = 1.6e-6,
    area: float = 1e-8,
    start_gap: float = 6.5e-9,
    contact: Contact = "gw",
    asperity: AsperityName = "elastic",
    adhesion: bool = True,
    damping: Optional[float] = None,
    preload: Optional[float] = None,
    viscoelastic: Optional[float] = None,
    max_reversals: int = 1000,
    max_time: Optional[float] = None,
    solver: SolverName = "dop853",
    rtol: float = 1e-12,
    atol: float = 1e-14,
    step: float = 0.05,
    accuracy: float = 1e-9,
) -> Columns:
    """v_c [m/s] (quantity "v_crit", searched as threshold() does) or one impact
    at `velocity` [m/s] (quantity "e") at every point of the grid x by y, each a
    pair (parameter, increasing values in SI units): a surface column (eta, R,
    sigma, gamma, K, Y, eps, nu) or scene keyword (mass, area, start_gap, damping,
    preload, viscoelastic; velocity for quantity "e"). The columns of `gwimpact map`, each a
    2-D array shaped (len(y values), len(x values)): result[c][j, k] is the point
    (x[k], y[j]). Failed points keep their row (termination / error column) and a
    RuntimeWarning counts them. Parallel, GIL released; Ctrl-C raises
    KeyboardInterrupt."""

def curves(
    surface: SurfaceArg,
    h: Optional[ArrayLike] = None,
    *,
    h_min: float = -3.0,
    h_max: float = 3.0,
    points: int = 121,
    surfaces: Optional[PathLike] = None,
) -> Columns:
    """The paper's quasi-static works W_d1*, W_d2*, W_d*, W_l*, W_r* (units of
    A_n K sigma) and e_paper = W_r*/W_d* against h = d / sigma (its Figs. 3-6),
    at `h` or on the grid h_min..h_max: the rows of `gwimpact curves --format csv`.
    `surface` may be "all"."""

def work_precision(
    surface: SurfaceArg,
    velocity: float,
    *,
    repeats: int = 15,
    surfaces: Optional[PathLike] = None,
    mass: float = 1.6e-6,
    area: float = 1e-8,
    start_gap: float = 6.5e-9,
    contact: Contact = "gw",
    asperity: AsperityName = "elastic",
    adhesion: bool = True,
    damping: Optional[float] = None,
    preload: Optional[float] = None,
    viscoelastic: Optional[float] = None,
    max_reversals: int = 1000,
    max_time: Optional[float] = None,
) -> Columns:
    """|e - e_exact| and |h_min - h_min,exact| against the median wall time of
    one impact [s] (over `repeats` timed runs) for every integrator and
    tolerance: the rows of `gwimpact work-precision`. A failed configuration
    is left out with a RuntimeWarning."""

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
    contact: Contact = "gw",
    asperity: AsperityName = "elastic",
    adhesion: bool = True,
    damping: Optional[float] = None,
    preload: Optional[float] = None,
    viscoelastic: Optional[float] = None,
    max_reversals: int = 1000,
    max_time: Optional[float] = None,
    solver: SolverName = "dop853",
    rtol: float = 1e-12,
    atol: float = 1e-14,
    step: float = 0.05,
    accuracy: float = 1e-9,
) -> dict:
    """1 to 3 parameters (any map parameter but velocity: {name: None | "log" |
    (lo, hi) | (lo, hi, "log")}, default bounds the valid range) fitted to the
    measured e at `velocity` [m/s] by weighted least squares (e_err: one standard
    deviation each; None: unweighted), as `gwimpact fit`: the columns of `fit
    --out` as arrays, and "correlation" (2-D), "chi2", "dof", "chi2_per_dof",
    "v_crit", "identifiable", "warnings" (each also a RuntimeWarning),
    "termination", "impacts", "residuals" (the columns of `--residuals`); with
    curves=True "curve" and, for one parameter, "profile". Bad input raises
    ValueError before any work."""
