//! Maps: the sticking threshold v_c (or one impact's outcome and COR) at every
//! point of a grid over two parameters, computable in shards.
//!
//! ```text
//! axis    PARAM=MIN:MAX:N[:log]  ->  N values from MIN to MAX (both exact), evenly
//!                                    or (log) geometrically spaced
//! grid    point i = j nx + k (x fastest):  x = xs[k],  y = ys[j]
//! point   the base surface and scene with PARAM_x = x and PARAM_y = y  ->  Scene::new  ->
//!         v_crit: threshold(scene, v_lo, v_hi, rel_tol, engine)
//!         e:      impact_by(scene, velocity, engine)
//! shard   K/N: only the points with i mod N = K
//! ```
//!
//! What is an input error and what a failed point: [`MapSpec::check`] refuses,
//! before any work, whatever is invalid as such (an axis whose ends are outside
//! its parameter's range, a flag outside its range, the same parameter twice, a
//! velocity axis for v_crit, the exact engine with damping). A point whose own
//! scene is invalid (a combination such as sigma >= R, or a start gap inside
//! contact at that sigma) or whose computation fails keeps its row with the
//! reason, and the map goes on.
//!
//! A map file is text: the comment lines of [`MapSpec::head`] pin the settings
//! (the command that makes the map, the base surface's values, the base point;
//! a shard's file adds `# shard K/N`), then the CSV header and one row per point
//! in canonical order. [`MapFile`] reads one back (for `--resume`, `merge` and
//! figures); [`merge`] checks that shards share their settings and header and
//! hold every point once, and puts the rows in canonical order, byte for byte as
//! they were written, so a merged map equals the unsharded one.

use super::Monitor;
use super::sweep::MAX_POINTS;
use super::threshold::{self, Termination, Threshold};
use crate::dynamics::scene::{MAX_MAX_TIME, check_speed};
use crate::dynamics::{Engine, Impact, Method, Scene, SceneSpec, impact_by};
use crate::error::{Error, Param, Result, in_range, one_line, positive, show};
use crate::model::Surface;
use crate::model::surface::{SURFACE_RANGES, column_param};
use rayon::prelude::*;
use std::collections::HashMap;

/// The surface columns a map can vary (`t`, listed but not used by the model, is not one).
pub const SURFACE_PARAMS: [&str; 7] = ["eta", "R", "sigma", "gamma", "K", "Y", "eps"];

/// A parameter a map varies along one axis, in SI units.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MapParam {
    /// a column of the surface (one of [`SURFACE_PARAMS`])
    Surface(&'static str),
    /// slider mass \[kg\]
    Mass,
    /// nominal contact area [m^2]
    Area,
    /// start gap \[m\]
    StartGap,
    /// viscous damping [N s/m]
    Damping,
    /// constant force towards the disk \[N\]
    Preload,
    /// impact speed [m/s] (`--quantity e` only)
    Velocity,
}

/// The ranges [`SceneSpec::check`] accepts for the scene parameters a map varies
/// (pinned by a test); the speed is checked by `check_speed`.
const SCENE_RANGES: [(MapParam, f64, f64); 5] = [
    (MapParam::Mass, 1e-12, 1.0),
    (MapParam::Area, 1e-14, 1e-2),
    (MapParam::StartGap, 1e-12, 1e-5),
    (MapParam::Damping, 0.0, 1e3),
    (MapParam::Preload, 0.0, 1e3),
];

impl MapParam {
    /// Every name [`MapParam::parse`] accepts, for messages.
    pub const NAMES: &'static str =
        "eta, R, sigma, gamma, K, Y, eps, mass, area, start_gap, damping, preload, velocity";

    /// The parameter called `name` (a surfaces CSV column or a scene column;
    /// `start-gap` is accepted for `start_gap`).
    pub fn parse(name: &str) -> Option<MapParam> {
        if let Some(c) = SURFACE_PARAMS.iter().find(|c| **c == name) {
            return Some(MapParam::Surface(c));
        }
        Some(match name {
            "mass" => MapParam::Mass,
            "area" => MapParam::Area,
            "start_gap" | "start-gap" => MapParam::StartGap,
            "damping" => MapParam::Damping,
            "preload" => MapParam::Preload,
            "velocity" => MapParam::Velocity,
            _ => return None,
        })
    }

    /// The name of its CSV column.
    pub fn name(self) -> &'static str {
        match self {
            MapParam::Surface(c) => c,
            MapParam::Mass => "mass",
            MapParam::Area => "area",
            MapParam::StartGap => "start_gap",
            MapParam::Damping => "damping",
            MapParam::Preload => "preload",
            MapParam::Velocity => "velocity",
        }
    }

    /// The library's name of the parameter (for messages and units).
    pub fn param(self) -> Param {
        match self {
            MapParam::Surface(c) => column_param(c),
            MapParam::Mass => Param::Mass,
            MapParam::Area => Param::Area,
            MapParam::StartGap => Param::StartGap,
            MapParam::Damping => Param::Damping,
            MapParam::Preload => Param::Preload,
            MapParam::Velocity => Param::Velocity,
        }
    }

    /// Its SI unit.
    pub fn unit(self) -> &'static str {
        self.param().unit()
    }

    /// Checks `v` against the parameter's own range (the surfaces table's
    /// [`SURFACE_RANGES`], the scene's ranges, (0, 1000] m/s for a speed).
    pub fn check(self, v: f64) -> Result<f64> {
        let range = match self {
            MapParam::Velocity => return check_speed(Param::Velocity, v),
            MapParam::Surface(c) => SURFACE_RANGES.iter().find(|r| r.0 == c).map(|r| (r.1, r.2)),
            other => SCENE_RANGES
                .iter()
                .find(|r| r.0 == other)
                .map(|r| (r.1, r.2)),
        };
        let (lo, hi) = range.expect("every map parameter has a range");
        in_range(self.param(), v, lo, hi)
    }

    /// Its value in the base surface and scene (`None`: an absent optional term,
    /// or no base speed).
    pub fn base(self, surface: &Surface, spec: &SceneSpec, velocity: Option<f64>) -> Option<f64> {
        match self {
            MapParam::Surface(c) => Some(*surface_field(&mut surface.clone(), c)),
            MapParam::Mass => Some(spec.mass),
            MapParam::Area => Some(spec.area),
            MapParam::StartGap => Some(spec.start_gap),
            MapParam::Damping => spec.terms.damping,
            MapParam::Preload => spec.terms.preload,
            MapParam::Velocity => velocity,
        }
    }

    /// Sets the parameter to `v` in a point's inputs.
    fn set(self, v: f64, surface: &mut Surface, spec: &mut SceneSpec, velocity: &mut Option<f64>) {
        match self {
            MapParam::Surface(c) => *surface_field(surface, c) = v,
            MapParam::Mass => spec.mass = v,
            MapParam::Area => spec.area = v,
            MapParam::StartGap => spec.start_gap = v,
            MapParam::Damping => spec.terms.damping = Some(v),
            MapParam::Preload => spec.terms.preload = Some(v),
            MapParam::Velocity => *velocity = Some(v),
        }
    }
}

/// The field of `surface` holding column `c` of [`SURFACE_PARAMS`].
fn surface_field<'a>(surface: &'a mut Surface, c: &str) -> &'a mut f64 {
    match c {
        "eta" => &mut surface.eta,
        "R" => &mut surface.r,
        "sigma" => &mut surface.sigma,
        "gamma" => &mut surface.gamma,
        "K" => &mut surface.k,
        "Y" => &mut surface.y,
        "eps" => &mut surface.eps,
        _ => unreachable!("not a map parameter: {c}"),
    }
}

/// One axis of a map: `n` values of `param` from `min` to `max`.
#[derive(Debug, Clone, PartialEq)]
pub struct MapAxis {
    /// what varies
    pub param: MapParam,
    /// first value (exact)
    pub min: f64,
    /// last value (exact)
    pub max: f64,
    /// number of values
    pub n: usize,
    /// geometric spacing (and a log axis in figures)
    pub log: bool,
}

/// What an axis spec looks like, for messages.
const AXIS_FORM: &str = "expected PARAM=MIN:MAX:N[:log], e.g. sigma=1e-10:1e-9:50:log";

impl MapAxis {
    /// Parses `PARAM=MIN:MAX:N[:log]`; `which` (x or y axis) names it in errors.
    /// The whole axis is checked: N >= 1, MAX > MIN (MIN = MAX for N = 1), MIN > 0
    /// on a log axis, both ends inside the parameter's range, N distinct values.
    pub fn parse(which: Param, text: &str) -> Result<MapAxis> {
        let bad = |reason: &str| Error::invalid(which, text, reason);
        let (name, range) = text.split_once('=').ok_or_else(|| bad(AXIS_FORM))?;
        let param = MapParam::parse(name.trim()).ok_or_else(|| {
            bad(&format!(
                "unknown parameter '{}' (one of {})",
                one_line(name),
                MapParam::NAMES
            ))
        })?;
        let parts: Vec<&str> = range.split(':').map(str::trim).collect();
        let log = match parts.as_slice() {
            [_, _, _] => false,
            [_, _, _, "log"] => true,
            [_, _, _, other] => {
                return Err(bad(&format!(
                    "'{}' after N: only 'log' (geometric spacing) may follow",
                    one_line(other)
                )));
            }
            _ => return Err(bad(AXIS_FORM)),
        };
        let number = |i: usize, what: &str| {
            parts[i]
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| {
                    bad(&format!(
                        "{what} '{}' is not a finite number",
                        one_line(parts[i])
                    ))
                })
        };
        let (min, max) = (number(0, "MIN")?, number(1, "MAX")?);
        let n = parts[2].parse::<usize>().map_err(|_| {
            bad(&format!(
                "N '{}' is not a whole number >= 1",
                one_line(parts[2])
            ))
        })?;
        let axis = MapAxis {
            param,
            min,
            max,
            n,
            log,
        };
        axis.check(which, text)?;
        Ok(axis)
    }

    /// Checks the axis as a whole (see [`MapAxis::parse`]).
    fn check(&self, which: Param, text: &str) -> Result<()> {
        let bad = |reason: &str| Err(Error::invalid(which, text, reason));
        if self.n == 0 {
            return bad("N must be >= 1");
        }
        if self.n > MAX_POINTS {
            return bad(&format!("N must be at most {MAX_POINTS}"));
        }
        if self.n == 1 && self.min != self.max {
            return bad("N = 1 is one value: give MIN = MAX");
        }
        if self.n > 1 && self.max <= self.min {
            return bad("MAX must be > MIN");
        }
        if self.log && self.min <= 0.0 {
            return bad("a log axis needs MIN > 0");
        }
        for v in [self.min, self.max] {
            self.param
                .check(v)
                .map_err(|e| e.with_hint(&format!("in --{} {}", which.flag(), one_line(text))))?;
        }
        if self.values().windows(2).any(|w| w[1] <= w[0]) {
            return bad("MIN and MAX are too close for N distinct values");
        }
        Ok(())
    }

    /// The `n` values: (min (n-1-k) + max k)/(n-1), or min (max/min)^(k/(n-1))
    /// when log; the ends are min and max exactly.
    pub fn values(&self) -> Vec<f64> {
        if self.n == 1 {
            return vec![self.min];
        }
        let last = (self.n - 1) as f64;
        (0..self.n)
            .map(|k| match k {
                0 => self.min,
                k if k == self.n - 1 => self.max,
                k if self.log => self.min * (self.max / self.min).powf(k as f64 / last),
                k => (self.min * (last - k as f64) + self.max * k as f64) / last,
            })
            .collect()
    }
}

impl std::fmt::Display for MapAxis {
    /// The canonical spec, e.g. `sigma=1e-10:1e-9:50:log` (numbers round-trip).
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        let log = if self.log { ":log" } else { "" };
        write!(
            f,
            "{}={}:{}:{}{log}",
            self.param.name(),
            show(self.min),
            show(self.max),
            self.n
        )
    }
}

/// What a map shows at each point.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    /// the sticking threshold v_c [m/s], as `threshold` finds it
    VCrit,
    /// the outcome and COR of one impact at a given speed
    E,
}

impl Quantity {
    /// The quantity called `name` (`v_crit` or `e`).
    pub fn parse(name: &str) -> Result<Quantity> {
        match name {
            "v_crit" => Ok(Quantity::VCrit),
            "e" => Ok(Quantity::E),
            _ => Err(Error::invalid(Param::Quantity, name, "must be v_crit or e")),
        }
    }
}

impl std::fmt::Display for Quantity {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str(match self {
            Quantity::VCrit => "v_crit",
            Quantity::E => "e",
        })
    }
}

/// The points one run computes: those with index mod `n` = `k`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// this shard, in 0..n
    pub k: usize,
    /// the number of shards
    pub n: usize,
}

impl Shard {
    /// Every point (shard 0 of 1).
    pub const ALL: Shard = Shard { k: 0, n: 1 };

    /// Parses `K/N` (0 <= K < N).
    pub fn parse(text: &str) -> Result<Shard> {
        let bad = |reason: &str| Error::invalid(Param::Shard, text, reason);
        let (k, n) = text
            .split_once('/')
            .ok_or_else(|| bad("expected K/N, e.g. 3/100 (shard K of N, K in 0..N-1)"))?;
        let whole = |t: &str| t.trim().parse::<usize>().ok();
        let (Some(k), Some(n)) = (whole(k), whole(n)) else {
            return Err(bad("K and N must be whole numbers (K/N, e.g. 3/100)"));
        };
        if n == 0 {
            return Err(bad("N must be >= 1"));
        }
        if k >= n {
            return Err(bad(&format!(
                "K must be in 0..{} (shards count from 0)",
                n - 1
            )));
        }
        Ok(Shard { k, n })
    }

    /// True when point `index` belongs to this shard.
    pub fn contains(&self, index: usize) -> bool {
        index % self.n == self.k
    }
}

impl std::fmt::Display for Shard {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        write!(f, "{}/{}", self.k, self.n)
    }
}

/// The grid of a map: the values of both axes.
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    /// x values, increasing
    pub xs: Vec<f64>,
    /// y values, increasing
    pub ys: Vec<f64>,
}

impl Grid {
    /// The grid of two axes.
    pub fn new(x: &MapAxis, y: &MapAxis) -> Grid {
        Grid {
            xs: x.values(),
            ys: y.values(),
        }
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.xs.len() * self.ys.len()
    }

    /// True for a grid without points (never made by [`MapAxis`]).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// (x, y) of point `index` (x fastest).
    pub fn at(&self, index: usize) -> (f64, f64) {
        let nx = self.xs.len();
        (self.xs[index % nx], self.ys[index / nx])
    }

    /// The index of the point at exactly (x, y), if it is one.
    pub fn index_of(&self, x: f64, y: f64) -> Option<usize> {
        let find = |vs: &[f64], v: f64| vs.binary_search_by(|a| a.total_cmp(&v)).ok();
        Some(find(&self.ys, y)? * self.xs.len() + find(&self.xs, x)?)
    }
}

/// Everything a map is made of: the base scene and what varies.
#[derive(Debug, Clone, PartialEq)]
pub struct MapSpec {
    /// the base surface (its name is kept at every point)
    pub surface: Surface,
    /// the base scene inputs (the flags)
    pub scene: SceneSpec,
    /// the parameter along x (fastest in the file)
    pub x: MapAxis,
    /// the parameter along y
    pub y: MapAxis,
    /// what is computed at each point
    pub quantity: Quantity,
    /// the impact speed of `--quantity e` [m/s] (`None` when velocity is an axis)
    pub velocity: Option<f64>,
    /// lower end of the threshold bracket [m/s]
    pub v_lo: f64,
    /// upper end of the threshold bracket [m/s]
    pub v_hi: f64,
    /// relative width of the threshold's final bracket
    pub rel_tol: f64,
    /// which solution decides each impact
    pub engine: Engine,
}

impl MapSpec {
    /// Refuses, before any work, whatever is invalid as such (see the module
    /// documentation); the axes were checked when parsed.
    pub fn check(&self) -> Result<()> {
        if self.x.param == self.y.param {
            return Err(Error::invalid(
                Param::YAxis,
                &self.y,
                "varies the same parameter as the x axis",
            ));
        }
        let points = self.x.n.saturating_mul(self.y.n);
        if points > MAX_POINTS {
            return Err(Error::invalid(
                Param::YAxis,
                &self.y,
                &format!(
                    "{} x {} = {points} points: at most {MAX_POINTS} per map (split it into several)",
                    self.x.n, self.y.n
                ),
            ));
        }
        self.check_quantity()?;
        self.check_fixed()?;
        if self.engine == Engine::Exact {
            self.check_exact()?;
        }
        Ok(())
    }

    /// The axes (x first) with their error names.
    fn axes(&self) -> [(&MapAxis, Param); 2] {
        [(&self.x, Param::XAxis), (&self.y, Param::YAxis)]
    }

    /// True when an axis varies `p`.
    pub fn varies(&self, p: MapParam) -> bool {
        self.x.param == p || self.y.param == p
    }

    fn check_quantity(&self) -> Result<()> {
        match (self.quantity, self.velocity) {
            (Quantity::VCrit, v) => {
                for (axis, which) in self.axes() {
                    if axis.param == MapParam::Velocity {
                        return Err(Error::invalid(
                            which,
                            axis,
                            "velocity is an axis only for the quantity e (v_crit is searched over speed)",
                        ));
                    }
                }
                if let Some(v) = v {
                    return Err(Error::invalid(
                        Param::Velocity,
                        show(v),
                        "an impact speed is given only with the quantity e (v_crit is searched over speed)",
                    ));
                }
                threshold::check(self.v_lo, self.v_hi, self.rel_tol)
            }
            (Quantity::E, Some(v)) if self.varies(MapParam::Velocity) => Err(Error::invalid(
                Param::Velocity,
                show(v),
                "velocity is already an axis",
            )),
            (Quantity::E, Some(v)) => check_speed(Param::Velocity, v).map(|_| ()),
            (Quantity::E, None) if self.varies(MapParam::Velocity) => Ok(()),
            (Quantity::E, None) => Err(Error::invalid(
                Param::Quantity,
                "e",
                "needs an impact speed: give --velocity V, or make velocity an axis",
            )),
        }
    }

    /// Checks the scene inputs no axis varies, each in its own range (whether
    /// they fit the surface is each point's business).
    fn check_fixed(&self) -> Result<()> {
        let s = &self.scene;
        for (p, v) in [
            (MapParam::Mass, Some(s.mass)),
            (MapParam::Area, Some(s.area)),
            (MapParam::StartGap, Some(s.start_gap)),
            (MapParam::Damping, s.terms.damping),
            (MapParam::Preload, s.terms.preload),
        ] {
            if let (Some(v), false) = (v, self.varies(p)) {
                p.check(v)?;
            }
        }
        if let Some(t) = s.max_time {
            positive(Param::MaxTime, t)?;
            in_range(Param::MaxTime, t, 0.0, MAX_MAX_TIME)?;
        }
        if !(1..=1_000_000_000).contains(&s.max_reversals) {
            return Err(Error::invalid(
                Param::MaxReversals,
                s.max_reversals,
                "must be in [1, 1e9]",
            ));
        }
        s.solver.check()
    }

    /// The exact solution has no rate-dependent terms: refuse damping up front.
    fn check_exact(&self) -> Result<()> {
        for (axis, which) in self.axes() {
            if axis.param == MapParam::Damping {
                return Err(Error::invalid(
                    which,
                    axis,
                    "the exact engine does not apply with damping (a rate-dependent term): use the ODE engine",
                ));
            }
        }
        match self.scene.terms.damping {
            Some(c) if c != 0.0 => Err(Error::invalid(
                Param::Damping,
                show(c),
                "the exact engine does not apply with rate-dependent terms: use the ODE engine",
            )),
            _ => Ok(()),
        }
    }

    /// The grid of the two axes.
    pub fn grid(&self) -> Grid {
        Grid::new(&self.x, &self.y)
    }

    /// The inputs of the point at (x, y): the base surface, scene and speed
    /// with the two parameters set.
    pub fn inputs(&self, x: f64, y: f64) -> (Surface, SceneSpec, Option<f64>) {
        let (mut surface, mut spec, mut velocity) =
            (self.surface.clone(), self.scene.clone(), self.velocity);
        self.x.param.set(x, &mut surface, &mut spec, &mut velocity);
        self.y.param.set(y, &mut surface, &mut spec, &mut velocity);
        (surface, spec, velocity)
    }

    /// Computes point `index` of `grid` (this spec's grid). Never fails: a
    /// failure is the point's result.
    pub fn point(&self, grid: &Grid, index: usize) -> MapPoint {
        let (x, y) = grid.at(index);
        let (surface, spec, velocity) = self.inputs(x, y);
        let mut point = MapPoint {
            index,
            x,
            y,
            spec,
            max_time: None,
            velocity,
            result: Err(String::new()),
        };
        let scene = match Scene::new(&surface, &point.spec) {
            Ok(s) => s,
            Err(e) => {
                point.result = Err(e.to_string());
                return point;
            }
        };
        point.result = match (self.quantity, velocity) {
            (Quantity::E, Some(v)) => impact_by(&scene, v, self.engine).map(PointResult::E),
            _ => threshold::threshold(&scene, self.v_lo, self.v_hi, self.rel_tol, self.engine)
                .map(PointResult::VCrit),
        }
        .map_err(|e| e.to_string());
        point.spec = scene.spec().clone();
        point.max_time = Some(scene.max_time());
        point
    }

    /// The base point: each axis parameter's value in the base surface and
    /// scene (`None` where the base has none).
    pub fn base_point(&self) -> (Option<f64>, Option<f64>) {
        let at = |a: &MapAxis| a.param.base(&self.surface, &self.scene, self.velocity);
        (at(&self.x), at(&self.y))
    }

    /// What differs in the base scene from the default one (the axes'
    /// parameters left out), e.g. "damping 1 N s/m"; empty for the defaults.
    pub fn about(&self) -> String {
        let d = SceneSpec::default();
        let mut spec = self.scene.clone();
        for p in [self.x.param, self.y.param] {
            match p {
                MapParam::Mass => spec.mass = d.mass,
                MapParam::Area => spec.area = d.area,
                MapParam::StartGap => spec.start_gap = d.start_gap,
                MapParam::Damping => spec.terms.damping = None,
                MapParam::Preload => spec.terms.preload = None,
                _ => {}
            }
        }
        spec.differences().join(", ")
    }

    /// The settings as the command that makes this map (the parameters an
    /// axis varies left out; numbers round-trip).
    pub fn command(&self) -> String {
        let mut c = format!(
            "gwimpact map --surface {} --x {} --y {} --quantity {}",
            self.surface.name, self.x, self.y, self.quantity
        );
        let mut flag = |name: &str, value: String| c.push_str(&format!(" --{name} {value}"));
        match self.quantity {
            Quantity::VCrit => {
                flag("v-lo", show(self.v_lo));
                flag("v-hi", show(self.v_hi));
                flag("rel-tol", show(self.rel_tol));
            }
            Quantity::E => {
                if let Some(v) = self.velocity {
                    flag("velocity", show(v));
                }
            }
        }
        flag("engine", self.engine.to_string());
        let s = &self.scene;
        for (p, v) in [
            (MapParam::Mass, Some(s.mass)),
            (MapParam::Area, Some(s.area)),
            (MapParam::StartGap, Some(s.start_gap)),
            (MapParam::Damping, s.terms.damping),
            (MapParam::Preload, s.terms.preload),
        ] {
            if let (Some(v), false) = (v, self.varies(p)) {
                flag(p.param().flag(), show(v));
            }
        }
        flag("contact", s.contact.to_string());
        flag("max-reversals", s.max_reversals.to_string());
        if let Some(t) = s.max_time {
            flag("max-time", show(t));
        }
        flag("solver", s.solver.method.to_string());
        flag("rtol", show(s.solver.rtol));
        flag("atol", show(s.solver.atol));
        if s.solver.method == Method::Rk4 {
            flag("step", show(s.solver.step));
        }
        if !s.adhesion {
            c.push_str(" --no-adhesion");
        }
        c
    }

    /// The comment lines that open the map's file (each "# ...\n"): the
    /// command, the base surface's values, what differs from the default scene,
    /// the base point, and for a shard of several `# shard K/N`.
    pub fn head(&self, shard: Shard) -> String {
        let s = &self.surface;
        let surface = format!(
            "surface {}: eta={} R={} sigma={} gamma={} K={} Y={} eps={} t={}",
            s.name,
            show(s.eta),
            show(s.r),
            show(s.sigma),
            show(s.gamma),
            show(s.k),
            show(s.y),
            show(s.eps),
            show(s.t)
        );
        let about = match self.about().as_str() {
            "" => "scene: defaults".to_string(),
            a => format!("scene: {a}"),
        };
        let (bx, by) = self.base_point();
        let base: Vec<String> = [(&self.x, bx), (&self.y, by)]
            .iter()
            .filter_map(|(a, v)| v.map(|v| format!(" {}={}", a.param.name(), show(v))))
            .collect();
        let mut lines = vec![
            self.command(),
            surface,
            about,
            format!("base:{}", base.concat()),
        ];
        if shard.n > 1 {
            lines.push(format!("shard {shard}"));
        }
        lines.iter().map(|l| format!("# {l}\n")).collect()
    }
}

/// What one point computed.
#[derive(Debug, Clone, PartialEq)]
pub enum PointResult {
    /// the threshold search (converged or not: see its termination)
    VCrit(Threshold),
    /// the impact
    E(Impact),
}

/// One point of a map, computed.
#[derive(Debug, Clone, PartialEq)]
pub struct MapPoint {
    /// its index in the grid (x fastest)
    pub index: usize,
    /// the x parameter's value
    pub x: f64,
    /// the y parameter's value
    pub y: f64,
    /// the point's scene inputs (as validated when the scene could be built:
    /// adhesion off for gamma = 0)
    pub spec: SceneSpec,
    /// the scene's time limit \[s\]; `None` when the scene is invalid
    pub max_time: Option<f64>,
    /// the impact speed (quantity e) [m/s]
    pub velocity: Option<f64>,
    /// the result, or why the point failed (its scene is invalid, the computation failed)
    pub result: std::result::Result<PointResult, String>,
}

impl MapPoint {
    /// Why the point failed: an error, or a threshold search that did not
    /// converge (its termination); `None` for a good point.
    pub fn failure(&self) -> Option<String> {
        match &self.result {
            Err(e) => Some(e.clone()),
            Ok(PointResult::VCrit(t)) if t.termination != Termination::Converged => {
                Some(t.termination.to_string())
            }
            Ok(_) => None,
        }
    }

    /// The value a figure shows: v_c (NaN unless converged) or e; NaN when failed.
    pub fn value(&self) -> f64 {
        match &self.result {
            Ok(PointResult::VCrit(t)) => t.v_crit,
            Ok(PointResult::E(r)) => r.e,
            Err(_) => f64::NAN,
        }
    }
}

/// Points computed in parallel at a time by [`map_each`]: enough for every
/// core (each point also runs its own parallel threshold scan), few enough
/// that rows reach the file every second or so and Ctrl-C loses little.
pub const MAP_CHUNK: usize = 64;

/// Computes the points `indices` (ascending, of `spec`'s grid) and hands each
/// to `each` in that order: [`MAP_CHUNK`] points in parallel at a time. When
/// the monitor asks to stop, the points finished before the first one not
/// started are still handed on, then the result is `Err(Interrupted)`.
pub fn map_each(
    spec: &MapSpec,
    indices: &[usize],
    monitor: &dyn Monitor,
    mut each: impl FnMut(&MapPoint) -> Result<()>,
) -> Result<()> {
    let grid = spec.grid();
    for chunk in indices.chunks(MAP_CHUNK) {
        let points: Vec<Option<MapPoint>> = chunk
            .par_iter()
            .map(|&i| {
                if monitor.cancelled() {
                    return None;
                }
                let p = spec.point(&grid, i);
                monitor.step();
                Some(p)
            })
            .collect();
        for p in &points {
            match p {
                Some(p) => each(p)?,
                None => return Err(Error::Interrupted),
            }
        }
    }
    Ok(())
}

/// Every point of `spec`'s map, in order (after [`MapSpec::check`]).
pub fn map(spec: &MapSpec, monitor: &dyn Monitor) -> Result<Vec<MapPoint>> {
    spec.check()?;
    let indices: Vec<usize> = (0..spec.grid().len()).collect();
    let mut out = Vec::with_capacity(indices.len());
    map_each(spec, &indices, monitor, |p| {
        out.push(p.clone());
        Ok(())
    })?;
    Ok(out)
}

/// A map's values on its grid, for a figure.
#[derive(Debug, Clone, PartialEq)]
pub struct MapGrid {
    /// the base surface's name
    pub surface: String,
    /// what differs in the base scene from the default one ("" for none)
    pub about: String,
    /// the x axis
    pub x: MapAxis,
    /// the y axis
    pub y: MapAxis,
    /// what the values are
    pub quantity: Quantity,
    /// the impact speed of quantity e (`None`: velocity is an axis)
    pub velocity: Option<f64>,
    /// one value per point (x fastest); NaN where the point failed or is missing
    pub values: Vec<f64>,
    /// the base point (`None` where the base has no value)
    pub base: (Option<f64>, Option<f64>),
}

impl MapGrid {
    /// The grid of `spec` with every value missing (NaN).
    pub fn new(spec: &MapSpec) -> MapGrid {
        MapGrid {
            surface: spec.surface.name.clone(),
            about: spec.about(),
            x: spec.x.clone(),
            y: spec.y.clone(),
            quantity: spec.quantity,
            velocity: spec.velocity,
            values: vec![f64::NAN; spec.grid().len()],
            base: spec.base_point(),
        }
    }

    /// The local power law of the values along one axis: for each value w of
    /// the other axis, (w, p) with p the least-squares slope of ln v against
    /// ln(parameter) over that line's positive values (v ~ parameter^p), for
    /// sentences like "v_c rises with gamma like gamma^0.8". `along_x` picks
    /// the axis; lines with fewer than two positive values are left out.
    pub fn power_law(&self, along_x: bool) -> Vec<(f64, f64)> {
        let (xs, ys) = (self.x.values(), self.y.values());
        let (along, other) = if along_x { (&xs, &ys) } else { (&ys, &xs) };
        let at = |a: usize, o: usize| {
            let (i, j) = if along_x { (a, o) } else { (o, a) };
            self.values[j * xs.len() + i]
        };
        (0..other.len())
            .filter_map(|o| {
                let pts: Vec<(f64, f64)> = (0..along.len())
                    .map(|a| (along[a], at(a, o)))
                    .filter(|&(p, v)| p > 0.0 && v > 0.0 && v.is_finite())
                    .map(|(p, v)| (p.ln(), v.ln()))
                    .collect();
                slope(&pts).map(|p| (other[o], p))
            })
            .collect()
    }
}

/// The least-squares slope through `pts` (None for fewer than two distinct x).
fn slope(pts: &[(f64, f64)]) -> Option<f64> {
    let n = pts.len() as f64;
    let (mx, my) = pts
        .iter()
        .fold((0.0, 0.0), |(a, b), p| (a + p.0 / n, b + p.1 / n));
    let sxx: f64 = pts.iter().map(|p| (p.0 - mx).powi(2)).sum();
    let sxy: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    (pts.len() >= 2 && sxx > 0.0).then(|| sxy / sxx)
}

/// One row of a map file, as written.
#[derive(Debug, Clone, PartialEq)]
pub struct FileRow {
    /// the line it starts on (from 1)
    pub line: u64,
    /// its point's index in the grid
    pub index: usize,
    /// the figure's value (v_crit or e; NaN when failed)
    pub value: f64,
    /// the point failed (termination not converged, or an error)
    pub failed: bool,
    /// the record's text, with its newline
    pub text: String,
}

/// A map file read back.
#[derive(Debug, Clone, PartialEq)]
pub struct MapFile {
    /// the file's name, for messages
    pub file: String,
    /// the settings: the comment lines (with their "# "), the shard line left out
    pub head: Vec<String>,
    /// the shard the file holds (`None`: the file is no shard, it may hold any point)
    pub shard: Option<Shard>,
    /// the CSV header line
    pub header: String,
    /// the line of the header (from 1)
    pub header_line: u64,
    /// what the settings say the map is (values NaN)
    pub grid: MapGrid,
    /// the rows, in file order
    pub rows: Vec<FileRow>,
}

/// `text` up to the end of its last complete line (what a map cut off while
/// writing a row keeps), and whether anything was cut.
pub fn complete_lines(text: &str) -> (&str, bool) {
    match text.rfind('\n') {
        Some(i) if i + 1 < text.len() => (&text[..=i], true),
        Some(_) => (text, false),
        None => ("", !text.is_empty()),
    }
}

/// An error at `line` of `file`.
fn file_error(file: &str, line: u64, message: String) -> Error {
    Error::Csv {
        file: file.to_string(),
        line,
        message,
        cause: None,
    }
}

/// The value after `flag` in a command line.
fn flag_value<'a>(command: &'a str, flag: &str) -> Option<&'a str> {
    let mut tokens = command.split_whitespace();
    tokens.by_ref().find(|t| *t == flag)?;
    tokens.next()
}

impl MapFile {
    /// Reads a map file written by `map` (or `merge`); `file` names it in errors.
    pub fn parse(file: &str, text: &str) -> Result<MapFile> {
        let (head, shard, body_start) = Self::parse_head(file, text)?;
        let grid = Self::settings(file, &head)?;
        if complete_lines(text).1 {
            let line = 1 + text.matches('\n').count() as u64;
            return Err(file_error(
                file,
                line,
                "the last line is incomplete (the file was cut off while a row was written; `map --resume` continues it)".into(),
            ));
        }
        let header_line = 1 + text[..body_start].matches('\n').count() as u64;
        let body = &text[body_start..];
        let header = body.lines().next().unwrap_or("").to_string();
        let rows = Self::parse_rows(file, body, header_line, &grid)?;
        Ok(MapFile {
            file: file.to_string(),
            head,
            shard,
            header,
            header_line,
            grid,
            rows,
        })
    }

    /// The comment lines (the shard line apart) and where the CSV starts.
    fn parse_head(file: &str, text: &str) -> Result<(Vec<String>, Option<Shard>, usize)> {
        let (mut head, mut shard, mut at) = (Vec::new(), None, 0);
        for (n, line) in text.split_inclusive('\n').enumerate() {
            if !line.starts_with('#') {
                break;
            }
            let content = line.trim_end_matches(['\n', '\r']);
            match content.strip_prefix("# shard ") {
                Some(s) => {
                    shard = Some(Shard::parse(s).map_err(|e| Error::Csv {
                        file: file.to_string(),
                        line: n as u64 + 1,
                        message: String::new(),
                        cause: Some(Box::new(e)),
                    })?)
                }
                None => head.push(content.to_string()),
            }
            at += line.len();
        }
        if !head
            .first()
            .is_some_and(|l| l.starts_with("# gwimpact map "))
        {
            return Err(file_error(
                file,
                1,
                "not a map file: it does not start with the settings line '# gwimpact map ...' that `map` writes".into(),
            ));
        }
        Ok((head, shard, at))
    }

    /// The map the settings lines describe (axes, quantity, base point).
    fn settings(file: &str, head: &[String]) -> Result<MapGrid> {
        let command = &head[0];
        let at_line_1 = |e: Error| Error::Csv {
            file: file.to_string(),
            line: 1,
            message: "settings".into(),
            cause: Some(Box::new(e)),
        };
        let missing = |flag: &str| file_error(file, 1, format!("the settings line has no {flag}"));
        let value = |flag: &str| flag_value(command, flag).ok_or_else(|| missing(flag));
        let x = MapAxis::parse(Param::XAxis, value("--x")?).map_err(at_line_1)?;
        let y = MapAxis::parse(Param::YAxis, value("--y")?).map_err(at_line_1)?;
        let quantity = Quantity::parse(value("--quantity")?).map_err(at_line_1)?;
        let velocity = flag_value(command, "--velocity").and_then(|v| v.parse().ok());
        let line = |prefix: &str| head.iter().find_map(|l| l.strip_prefix(prefix));
        let base_of = |a: &MapAxis| {
            line("# base:")?
                .split_whitespace()
                .filter_map(|kv| kv.split_once('='))
                .find(|(k, _)| *k == a.param.name())
                .and_then(|(_, v)| v.parse::<f64>().ok())
        };
        let about = line("# scene: ").unwrap_or("");
        Ok(MapGrid {
            surface: value("--surface")?.to_string(),
            about: if about == "defaults" { "" } else { about }.to_string(),
            values: vec![f64::NAN; x.n * y.n],
            base: (base_of(&x), base_of(&y)),
            x,
            y,
            quantity,
            velocity,
        })
    }

    /// The rows of the CSV `body` (header first), each placed on the grid.
    fn parse_rows(file: &str, body: &str, header_line: u64, map: &MapGrid) -> Result<Vec<FileRow>> {
        let err = |line: u64, m: String| file_error(file, line, m);
        let mut reader = csv::ReaderBuilder::new().from_reader(body.as_bytes());
        let header = reader
            .headers()
            .map_err(|e| err(header_line, format!("cannot read the header: {e}")))?
            .clone();
        let column = |name: &str| {
            header
                .iter()
                .position(|h| h == name)
                .ok_or_else(|| err(header_line, format!("the header has no column '{name}'")))
        };
        let (x_name, y_name) = (map.x.param.name(), map.y.param.name());
        if header.get(0) != Some(x_name) || header.get(1) != Some(y_name) {
            return Err(err(
                header_line,
                format!(
                    "the header does not start with {x_name},{y_name} (the axes of the settings line)"
                ),
            ));
        }
        let (value_col, fail_col) = match map.quantity {
            Quantity::VCrit => (column("v_crit")?, column("termination")?),
            Quantity::E => (column("e")?, column("error")?),
        };
        let grid = Grid::new(&map.x, &map.y);
        let mut rows: Vec<FileRow> = Vec::new();
        let mut starts = Vec::new();
        for record in reader.records() {
            let record = record.map_err(|e| {
                let line = e.position().map_or(0, |p| header_line + p.line() - 1);
                err(line, format!("not a row of this map: {e}"))
            })?;
            let pos = record.position().expect("a read record has a position");
            let line = header_line + pos.line() - 1;
            let number = |i: usize| record.get(i).and_then(|t| t.parse::<f64>().ok());
            let index = match (number(0), number(1)) {
                (Some(x), Some(y)) => grid.index_of(x, y),
                _ => None,
            }
            .ok_or_else(|| {
                err(line, format!(
                    "{x_name} = {}, {y_name} = {} is not a point of the grid of the settings line",
                    one_line(record.get(0).unwrap_or("")),
                    one_line(record.get(1).unwrap_or(""))
                ))
            })?;
            let failed = match map.quantity {
                Quantity::VCrit => &record[fail_col] != "converged",
                Quantity::E => !record[fail_col].is_empty(),
            };
            let value = if failed {
                f64::NAN
            } else {
                number(value_col).unwrap_or(f64::NAN)
            };
            starts.push(pos.byte() as usize);
            rows.push(FileRow {
                line,
                index,
                value,
                failed,
                text: String::new(),
            });
        }
        starts.push(body.len());
        for (k, row) in rows.iter_mut().enumerate() {
            let text = body[starts[k]..starts[k + 1]].trim_end_matches(['\n', '\r']);
            row.text = format!("{text}\n");
        }
        Ok(rows)
    }

    /// The file's values on its grid (NaN where failed or missing).
    pub fn values(&self) -> MapGrid {
        let mut grid = self.grid.clone();
        for r in &self.rows {
            grid.values[r.index] = r.value;
        }
        grid
    }

    /// True when the rows are in canonical order (ascending point index).
    pub fn in_order(&self) -> bool {
        self.rows.windows(2).all(|w| w[0].index < w[1].index)
    }

    /// The file with its rows in canonical order (head, shard line and header kept).
    pub fn sorted_bytes(&self) -> Vec<u8> {
        let mut rows: Vec<&FileRow> = self.rows.iter().collect();
        rows.sort_by_key(|r| r.index);
        let shard = self.shard.map(|s| format!("# shard {s}"));
        assemble(self.head.iter().chain(shard.iter()), &self.header, &rows)
    }

    /// The points of `shard` missing from this file, after checking that it is
    /// a file of `spec`'s map (`head`, the shard and `header` as this run writes
    /// them) whose rows all belong to the shard, none twice: what `--resume` computes.
    pub fn missing(&self, head: &str, shard: Shard, header: &str) -> Result<Vec<usize>> {
        let own: Vec<&str> = head
            .lines()
            .filter(|l| !l.starts_with("# shard "))
            .collect();
        for (k, (mine, theirs)) in own.iter().zip(&self.head).enumerate() {
            if mine != theirs {
                return Err(file_error(
                    &self.file,
                    k as u64 + 1,
                    format!(
                        "written with other settings ({}); resume it with the settings it was made with, or write to another --out",
                        first_difference(theirs, mine)
                    ),
                ));
            }
        }
        if own.len() != self.head.len() {
            return Err(file_error(
                &self.file,
                1,
                "written with other settings (its comment lines differ)".into(),
            ));
        }
        let theirs = self.shard.unwrap_or(Shard::ALL);
        if theirs != shard {
            return Err(file_error(
                &self.file,
                1,
                match (theirs.n, shard.n) {
                    (1, _) => format!(
                        "holds the whole map, not shard {shard} (resume it without --shard)"
                    ),
                    (_, 1) => format!(
                        "holds shard {theirs}, not the whole map (resume it with --shard {theirs})"
                    ),
                    _ => format!(
                        "holds shard {theirs}, not {shard} (resume it with --shard {theirs})"
                    ),
                },
            ));
        }
        if self.header != header {
            return Err(file_error(
                &self.file,
                self.header_line,
                format!(
                    "its header differs from this run's ({})",
                    first_difference(&self.header, header)
                ),
            ));
        }
        let mut seen = vec![false; self.grid.values.len()];
        check_rows(
            &self.file,
            &self.rows,
            shard,
            &mut seen,
            &mut HashMap::new(),
        )?;
        Ok((0..seen.len())
            .filter(|&i| shard.contains(i) && !seen[i])
            .collect())
    }
}

/// Checks that every row belongs to `shard` and appears once (over all files
/// seen so far: `seen`, `first` holds where each point was first seen).
fn check_rows(
    file: &str,
    rows: &[FileRow],
    shard: Shard,
    seen: &mut [bool],
    first: &mut HashMap<usize, (String, u64)>,
) -> Result<()> {
    for r in rows {
        if !shard.contains(r.index) {
            return Err(file_error(
                file,
                r.line,
                format!(
                    "point {} belongs to shard {}/{}, not to this file's shard {shard}",
                    r.index,
                    r.index % shard.n,
                    shard.n
                ),
            ));
        }
        if seen[r.index] {
            let at = first
                .get(&r.index)
                .map_or(String::new(), |(f, l)| format!(" (first at {f}:{l})"));
            return Err(file_error(
                file,
                r.line,
                format!("point {} appears twice{at}", r.index),
            ));
        }
        seen[r.index] = true;
        first.insert(r.index, (file.to_string(), r.line));
    }
    Ok(())
}

/// "file has X where this run has Y": the first token where `a` and `b` differ,
/// with the flag before it.
pub fn first_difference(a: &str, b: &str) -> String {
    let (ta, tb): (Vec<&str>, Vec<&str>) = (
        a.split_whitespace().collect(),
        b.split_whitespace().collect(),
    );
    let k = ta.iter().zip(&tb).take_while(|(x, y)| x == y).count();
    let around = |t: &[&str]| -> String {
        let from = if k > 0 && t.get(k - 1).is_some_and(|p| p.starts_with("--")) {
            k - 1
        } else {
            k
        };
        let shown = t
            .get(from..(k + 1).min(t.len()))
            .map_or(String::new(), |s| s.join(" "));
        if shown.is_empty() {
            "nothing".into()
        } else {
            format!("'{}'", one_line(&shown))
        }
    };
    format!(
        "the file has {} where this run has {}",
        around(&ta),
        around(&tb)
    )
}

/// Comment lines, header and rows as one file.
fn assemble<'a>(
    head: impl Iterator<Item = &'a String>,
    header: &str,
    rows: &[&FileRow],
) -> Vec<u8> {
    let mut out = String::new();
    for l in head {
        out.push_str(l);
        out.push('\n');
    }
    out.push_str(header);
    out.push('\n');
    for r in rows {
        out.push_str(&r.text);
    }
    out.into_bytes()
}

/// Shards merged into one map: every point once, in canonical order.
#[derive(Debug)]
pub struct Merged<'a> {
    files: &'a [MapFile],
    rows: Vec<&'a FileRow>,
}

impl Merged<'_> {
    /// The merged map file: the shards' settings (no shard line), header and
    /// rows, byte for byte as the unsharded map writes them.
    pub fn bytes(&self) -> Vec<u8> {
        let f = &self.files[0];
        assemble(f.head.iter(), &f.header, &self.rows)
    }

    /// The merged values, for a figure.
    pub fn values(&self) -> MapGrid {
        let mut grid = self.files[0].grid.clone();
        for r in &self.rows {
            grid.values[r.index] = r.value;
        }
        grid
    }

    /// The rows of failed points.
    pub fn failed(&self) -> Vec<&FileRow> {
        self.rows.iter().copied().filter(|r| r.failed).collect()
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.rows.len()
    }

    /// True for a map without points (never: every map has one).
    pub fn is_empty(&self) -> bool {
        self.rows.is_empty()
    }
}

/// Checks that `files` are shards of one map (same settings and header, shard
/// counts alike, every row in its file's shard) that hold every point exactly
/// once, and puts the rows in canonical order.
pub fn merge(files: &[MapFile]) -> Result<Merged<'_>> {
    let Some(first) = files.first() else {
        return Err(Error::invalid(
            Param::MapFiles,
            "(none)",
            "give the map files to merge",
        ));
    };
    for f in &files[1..] {
        check_same(first, f)?;
    }
    let n = first.grid.values.len();
    let mut seen = vec![false; n];
    let mut at = HashMap::new();
    for f in files {
        check_rows(
            &f.file,
            &f.rows,
            f.shard.unwrap_or(Shard::ALL),
            &mut seen,
            &mut at,
        )?;
    }
    let missing: Vec<usize> = (0..n).filter(|&i| !seen[i]).collect();
    if let Some(&i) = missing.first() {
        return Err(missing_error(files, &missing, i));
    }
    let mut rows: Vec<&FileRow> = files.iter().flat_map(|f| &f.rows).collect();
    rows.sort_by_key(|r| r.index);
    Ok(Merged { files, rows })
}

/// Refuses a file whose settings, header or shard count differ from `first`'s.
fn check_same(first: &MapFile, f: &MapFile) -> Result<()> {
    let len = first.head.len().max(f.head.len());
    for k in 0..len {
        let (a, b) = (first.head.get(k), f.head.get(k));
        if a != b {
            return Err(file_error(
                &f.file,
                k as u64 + 1,
                format!(
                    "its settings differ from those of {} ({}): not a shard of the same map",
                    first.file,
                    first_difference(b.map_or("", |s| s), a.map_or("", |s| s))
                        .replace("this run", &first.file)
                ),
            ));
        }
    }
    if f.header != first.header {
        return Err(file_error(
            &f.file,
            f.header_line,
            format!("its header differs from that of {}", first.file),
        ));
    }
    let count = |m: &MapFile| m.shard.map_or(1, |s| s.n);
    let what = |n: usize| match n {
        1 => "a whole map".to_string(),
        n => format!("a shard of {n}"),
    };
    if count(f) != count(first) {
        return Err(file_error(
            &f.file,
            1,
            format!(
                "is {} where {} is {}",
                what(count(f)),
                first.file,
                what(count(first))
            ),
        ));
    }
    Ok(())
}

/// The error for points that no file holds, naming the first and the shards they belong to.
fn missing_error(files: &[MapFile], missing: &[usize], first: usize) -> Error {
    let g = &files[0].grid;
    let grid = Grid::new(&g.x, &g.y);
    let (x, y) = grid.at(first);
    let n = files[0].shard.map_or(1, |s| s.n);
    let mut shards: Vec<usize> = missing.iter().map(|i| i % n).collect();
    shards.sort_unstable();
    shards.dedup();
    let hint = if n > 1 {
        let list: Vec<String> = shards.iter().take(10).map(|k| format!("{k}/{n}")).collect();
        let more = if shards.len() > 10 { ", ..." } else { "" };
        format!("; missing points of shard {}{more}", list.join(", "))
    } else {
        String::new()
    };
    let names: Vec<&str> = files.iter().map(|f| f.file.as_str()).collect();
    Error::invalid(
        Param::MapFiles,
        names.join(" "),
        &format!(
            "{} of {} points are in none of the files, the first point {first} ({} = {}, {} = {}){hint}",
            missing.len(),
            grid.len(),
            g.x.param.name(),
            show(x),
            g.y.param.name(),
            show(y)
        ),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::input::builtin_surfaces;

    fn axis(text: &str) -> Result<MapAxis> {
        MapAxis::parse(Param::XAxis, text)
    }

    fn spec(x: &str, y: &str) -> MapSpec {
        MapSpec {
            surface: builtin_surfaces()[0].clone(),
            scene: SceneSpec::default(),
            x: axis(x).unwrap(),
            y: MapAxis::parse(Param::YAxis, y).unwrap(),
            quantity: Quantity::VCrit,
            velocity: None,
            v_lo: 1e-3,
            v_hi: 1.0,
            rel_tol: 1e-6,
            engine: Engine::Ode,
        }
    }

    #[test]
    fn axes_parse_to_their_values_with_exact_ends() {
        let a = axis("sigma=1e-10:1e-9:5:log").unwrap();
        assert_eq!(a.param, MapParam::Surface("sigma"));
        let v = a.values();
        assert_eq!((v[0], v[4]), (1e-10, 1e-9));
        assert!((v[2] / (1e-10 * 10f64.sqrt()) - 1.0).abs() < 1e-15);
        let b = axis("gamma=0:0.2:3").unwrap();
        assert_eq!(b.values(), vec![0.0, 0.1, 0.2]);
        assert_eq!(b.to_string(), "gamma=0:0.2:3");
        assert_eq!(
            axis("start-gap=5e-9:1e-8:2").unwrap().to_string(),
            "start_gap=5e-9:1e-8:2"
        );
        assert_eq!(axis("mass=1e-6:1e-6:1").unwrap().values(), vec![1e-6]);
        // the canonical spec parses back to the same axis
        assert_eq!(axis(&a.to_string()).unwrap(), a);
    }

    #[test]
    fn bad_axes_are_refused_as_a_whole() {
        for (text, says) in [
            ("sigma", "expected PARAM=MIN:MAX:N"),
            ("sigmaa=1:2:3", "unknown parameter 'sigmaa'"),
            ("t=0:1e-9:3", "unknown parameter 't'"),
            ("sigma=1e-10:1e-9", "expected PARAM=MIN:MAX:N"),
            ("sigma=1e-10:1e-9:3:lin", "only 'log'"),
            ("sigma=a:1e-9:3", "MIN 'a' is not a finite number"),
            ("sigma=1e-10:inf:3", "MAX 'inf'"),
            ("sigma=1e-10:1e-9:0", "N must be >= 1"),
            ("sigma=1e-10:1e-9:-2", "N '-2'"),
            ("sigma=1e-10:1e-9:1", "N = 1 is one value"),
            ("sigma=1e-9:1e-10:3", "MAX must be > MIN"),
            ("gamma=0:0.1:3:log", "a log axis needs MIN > 0"),
            ("sigma=0:1e-9:3", "must be in [1e-11, 1e-6] m"),
            ("sigma=-1e-10:1e-9:3", "(in --x sigma=-1e-10:1e-9:3)"),
            ("mass=1e-6:2:3", "must be in [1e-12, 1] kg"),
            ("velocity=0:1:3", "must be > 0"),
            ("damping=-1:1:3", "must be in [0, 1000] N s/m"),
            ("eps=4e-10:4.000000000000001e-10:10", "too close"),
        ] {
            let e = axis(text).unwrap_err();
            assert!(e.is_input_error(), "{text}");
            let m = e.render(crate::error::Naming::Flags);
            assert!(m.contains(says), "{text}: {m}");
        }
    }

    #[test]
    fn scene_ranges_are_those_the_scene_accepts() {
        let s = builtin_surfaces()[0].clone();
        for (p, lo, hi) in SCENE_RANGES {
            let at = |v: f64| {
                let (mut surface, mut spec, mut velocity) = (s.clone(), SceneSpec::default(), None);
                p.set(v, &mut surface, &mut spec, &mut velocity);
                spec.check(&surface).is_ok()
            };
            let gap_ok = |v: f64| p != MapParam::StartGap || v >= 1e-9; // inside contact below
            for v in [lo, hi] {
                assert!(at(v) || !gap_ok(v), "{p:?} {v} accepted by the scene");
                assert!(p.check(v).is_ok());
            }
            let (below, above) = (if lo > 0.0 { lo * 0.999 } else { -1e-9 }, hi * 1.001);
            assert!(!at(below) && p.check(below).is_err(), "{p:?} {below}");
            assert!(!at(above) && p.check(above).is_err(), "{p:?} {above}");
        }
    }

    #[test]
    fn shards_parse_and_partition_the_points() {
        let s = Shard::parse("2/3").unwrap();
        assert_eq!(s, Shard { k: 2, n: 3 });
        assert_eq!(s.to_string(), "2/3");
        assert!((0..9).filter(|&i| s.contains(i)).eq([2, 5, 8]));
        for bad in ["3/3", "1", "a/3", "1/0", "-1/3", "1/3/4"] {
            assert!(Shard::parse(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn the_grid_runs_x_fastest_and_finds_its_points() {
        let g = spec("sigma=1e-10:3e-10:3", "gamma=0.05:0.1:2").grid();
        assert_eq!(g.len(), 6);
        assert_eq!(g.at(4), (2e-10, 0.1));
        for i in 0..6 {
            let (x, y) = g.at(i);
            assert_eq!(g.index_of(x, y), Some(i));
        }
        assert_eq!(g.index_of(1.5e-10, 0.1), None);
    }

    #[test]
    fn whole_map_inputs_are_checked_before_any_work() {
        let ok = spec("sigma=1e-10:3e-10:3", "gamma=0.05:0.1:2");
        assert!(ok.check().is_ok());
        let refused = |m: MapSpec, says: &str| {
            let e = m.check().unwrap_err();
            assert!(e.is_input_error());
            assert!(e.to_string().contains(says), "{e}");
        };
        refused(
            spec("sigma=1e-10:3e-10:3", "sigma=1e-10:3e-10:3"),
            "same parameter",
        );
        refused(
            spec("sigma=1e-10:3e-10:1000", "gamma=0.05:0.1:1001"),
            "at most 1000000",
        );
        refused(
            spec("velocity=0.01:0.1:3", "gamma=0.05:0.1:2"),
            "only for the quantity e",
        );
        refused(
            MapSpec {
                velocity: Some(0.1),
                ..ok.clone()
            },
            "only with the quantity e",
        );
        refused(
            MapSpec {
                rel_tol: 0.0,
                ..ok.clone()
            },
            "relative bracket width",
        );
        refused(
            MapSpec {
                quantity: Quantity::E,
                ..ok.clone()
            },
            "needs an impact speed",
        );
        let mut e = spec("velocity=0.01:0.1:3", "gamma=0.05:0.1:2");
        e.quantity = Quantity::E;
        assert!(e.check().is_ok());
        refused(
            MapSpec {
                velocity: Some(0.1),
                ..e.clone()
            },
            "already an axis",
        );
        let mut damped = ok.clone();
        damped.scene.terms.damping = Some(1.0);
        assert!(damped.check().is_ok());
        refused(
            MapSpec {
                engine: Engine::Exact,
                ..damped
            },
            "exact engine",
        );
        refused(
            MapSpec {
                engine: Engine::Exact,
                ..spec("damping=0:1:3", "gamma=0.05:0.1:2")
            },
            "exact engine",
        );
        let mut heavy = ok.clone();
        heavy.scene.mass = 2.0;
        refused(heavy.clone(), "invalid mass = 2");
        // ... unless an axis sets the mass
        heavy.x = axis("mass=1e-6:2e-6:2").unwrap();
        assert!(heavy.check().is_ok());
    }

    #[test]
    fn a_point_whose_scene_is_invalid_fails_alone() {
        let m = spec("sigma=2e-10:1e-6:2", "gamma=0.05:0.1:2");
        let grid = m.grid();
        let p = m.point(&grid, 1); // the start gap is inside contact at sigma = 1 um
        assert!(p.failure().unwrap().contains("inside contact"), "{p:?}");
        assert!(p.value().is_nan() && p.max_time.is_none());
        assert_eq!((p.x, p.y, p.spec.start_gap), (1e-6, 0.05, 6.5e-9));
    }

    #[test]
    fn the_head_pins_the_settings_and_reads_back() {
        let mut m = spec("sigma=1e-10:3e-10:3:log", "mass=1e-6:2e-6:2");
        m.scene.terms.damping = Some(1.0);
        let head = m.head(Shard { k: 1, n: 4 });
        let lines: Vec<&str> = head.lines().collect();
        assert_eq!(
            lines[0],
            "# gwimpact map --surface smooth --x sigma=1e-10:3e-10:3:log --y mass=1e-6:2e-6:2 --quantity v_crit --v-lo 0.001 --v-hi 1 --rel-tol 1e-6 --engine ode --area 1e-8 --start-gap 6.5e-9 --damping 1 --contact gw --max-reversals 1000 --solver dop853 --rtol 1e-12 --atol 1e-14"
        );
        assert_eq!(lines[2], "# scene: damping 1 N s/m");
        assert_eq!(lines[3], "# base: sigma=2.46e-10 mass=1.6e-6");
        assert_eq!(lines[4], "# shard 1/4");
        let text = format!("{head}sigma,mass,v_crit,termination\n1e-10,1e-6,0.03,converged\n");
        let f = MapFile::parse("f.csv", &text).unwrap();
        assert_eq!(f.shard, Some(Shard { k: 1, n: 4 }));
        assert_eq!(f.head.len(), 4);
        assert_eq!(f.grid.base, (Some(2.46e-10), Some(1.6e-6)));
        assert_eq!(f.grid.about, "damping 1 N s/m");
        // point 0 is not in shard 1/4
        let e = f
            .missing(&head, Shard { k: 1, n: 4 }, &f.header)
            .unwrap_err();
        assert!(
            e.to_string()
                .contains("f.csv:7: point 0 belongs to shard 0/4"),
            "{e}"
        );
    }

    /// A synthetic map file of `m` holding the points `indices` (shard `shard`).
    fn file_of(m: &MapSpec, shard: Shard, indices: &[usize]) -> String {
        let g = m.grid();
        let mut text = m.head(shard) + "sigma,gamma,v_crit,termination,note\n";
        for &i in indices {
            let (x, y) = g.at(i);
            text += &format!("{x:e},{y:e},{},converged,\"a, b\"\n", 0.01 * i as f64);
        }
        text
    }

    #[test]
    fn shards_merge_into_the_whole_map_and_bad_sets_are_refused() {
        let m = spec("sigma=1e-10:3e-10:3", "gamma=0.05:0.1:2");
        let whole = file_of(&m, Shard::ALL, &[0, 1, 2, 3, 4, 5]);
        let shard = |k: usize, idx: &[usize]| {
            MapFile::parse(&format!("s{k}.csv"), &file_of(&m, Shard { k, n: 3 }, idx)).unwrap()
        };
        let (s0, s1, s2) = (shard(0, &[0, 3]), shard(1, &[1, 4]), shard(2, &[2, 5]));
        let files = [s2.clone(), s0.clone(), s1.clone()];
        let merged = merge(&files).unwrap();
        assert_eq!(String::from_utf8(merged.bytes()).unwrap(), whole);
        assert_eq!(merged.values().values[4], 0.04);
        let refused = |files: &[MapFile], says: &str| {
            let e = merge(files).unwrap_err();
            assert!(e.is_input_error());
            assert!(e.to_string().contains(says), "{e}");
        };
        refused(
            &[s0.clone(), s1.clone()],
            "2 of 6 points are in none of the files, the first point 2 (sigma = 3e-10, gamma = 0.05); missing points of shard 2/3",
        );
        refused(
            &[s0.clone(), s1.clone(), s2.clone(), s1.clone()],
            "s1.csv:7: point 1 appears twice (first at s1.csv:7)",
        );
        let other = MapSpec {
            rel_tol: 1e-8,
            ..m.clone()
        };
        let odd = MapFile::parse("o.csv", &file_of(&other, Shard { k: 2, n: 3 }, &[2, 5])).unwrap();
        refused(
            &[s0.clone(), s1.clone(), odd],
            "o.csv:1: its settings differ from those of s0.csv (the file has '--rel-tol 1e-8' where s0.csv has '--rel-tol 1e-6')",
        );
        let four = MapFile::parse("f.csv", &file_of(&m, Shard { k: 2, n: 4 }, &[2])).unwrap();
        refused(
            &[s0.clone(), four],
            "is a shard of 4 where s0.csv is a shard of 3",
        );
        refused(&[], "give the map files");
    }

    #[test]
    fn bad_map_files_are_refused_with_their_line() {
        let m = spec("sigma=1e-10:3e-10:3", "gamma=0.05:0.1:2");
        let good = file_of(&m, Shard::ALL, &[0, 1]);
        for (text, says) in [
            ("a,b\n1,2\n".to_string(), "f.csv:1: not a map file"),
            (
                good.replace("1e-10,", "1.5e-10,"),
                "f.csv:6: sigma = 1.5e-10, gamma = 5e-2 is not a point",
            ),
            (
                good.replace("sigma,gamma", "gamma,sigma"),
                "f.csv:5: the header does not start with sigma,gamma",
            ),
            (
                good.replace("termination", "t"),
                "f.csv:5: the header has no column 'termination'",
            ),
            (
                good.clone() + "1e-10,0.1,0.1\n",
                "f.csv:8: not a row of this map",
            ),
            (
                good.clone() + "1e-10,0.1",
                "f.csv:8: the last line is incomplete",
            ),
            (
                good.replace("--x sigma=1e-10:3e-10:3", "--x sigma=0:3e-10:3"),
                "f.csv:1: settings: invalid sigma = 0",
            ),
        ] {
            let e = MapFile::parse("f.csv", &text).unwrap_err();
            assert!(e.to_string().contains(says), "{says}: {e}");
        }
        assert_eq!(complete_lines("a\nb"), ("a\n", true));
        assert_eq!(complete_lines("a\n"), ("a\n", false));
    }

    #[test]
    fn power_laws_are_fitted_along_either_axis() {
        let m = spec("sigma=1e-10:1e-9:4:log", "gamma=0.05:0.2:3:log");
        let mut g = MapGrid::new(&m);
        let grid = m.grid();
        for i in 0..grid.len() {
            let (x, y) = grid.at(i);
            g.values[i] = 3.0 * y.powf(0.8) * x.powf(-0.25);
        }
        g.values[0] = f64::NAN; // a failed point is left out
        for (w, p) in g.power_law(false) {
            assert!((p - 0.8).abs() < 1e-12, "sigma = {w}: {p}");
        }
        let along_x = g.power_law(true);
        assert_eq!(along_x.len(), 3);
        assert_eq!(along_x[2].0, 0.2);
        assert!(along_x.iter().all(|(_, p)| (p + 0.25).abs() < 1e-12));
    }

    #[test]
    fn resume_finds_the_missing_points_and_refuses_other_settings() {
        let m = spec("sigma=1e-10:3e-10:3", "gamma=0.05:0.1:2");
        let header = "sigma,gamma,v_crit,termination,note";
        let head = m.head(Shard::ALL);
        let f = MapFile::parse("o.csv", &file_of(&m, Shard::ALL, &[0, 1, 4])).unwrap();
        assert_eq!(f.missing(&head, Shard::ALL, header).unwrap(), vec![2, 3, 5]);
        assert!(
            !MapFile::parse("o.csv", &file_of(&m, Shard::ALL, &[1, 0]))
                .unwrap()
                .in_order()
        );
        let other = MapSpec {
            v_hi: 2.0,
            ..m.clone()
        };
        let e = f
            .missing(&other.head(Shard::ALL), Shard::ALL, header)
            .unwrap_err();
        assert!(e.to_string().contains("o.csv:1: written with other settings (the file has '--v-hi 1' where this run has '--v-hi 2')"), "{e}");
        let e = f.missing(&head, Shard { k: 0, n: 2 }, header).unwrap_err();
        assert!(
            e.to_string()
                .contains("holds the whole map, not shard 0/2 (resume it without --shard)"),
            "{e}"
        );
        let e = f
            .missing(&head, Shard::ALL, "sigma,gamma,v_crit")
            .unwrap_err();
        assert!(e.to_string().contains("o.csv:5: its header differs"), "{e}");
    }
}
