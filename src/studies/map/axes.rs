//! Map parameters, axes, the quantity, shards and the grid of points.

use crate::dynamics::params::{self, SCENE_PARAMS, SceneParam};
use crate::dynamics::scene::check_speed;
use crate::dynamics::{SceneOptions, SceneSpec};
use crate::error::{Error, Message, Param, Result, in_range, one_line, show};
use crate::model::Surface;
use crate::model::surface::{SURFACE_RANGES, column_param};
use crate::studies::sweep::MAX_POINTS;

/// The surface columns a map can vary (`t`, listed but not used by the model, is not one).
pub const SURFACE_PARAMS: [&str; 8] = ["eta", "R", "sigma", "gamma", "K", "Y", "eps", "nu"];

/// A parameter a map varies along one axis, in SI units.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MapParam {
    /// a column of the surface (one of [`SURFACE_PARAMS`])
    Surface(&'static str),
    /// a scene parameter whose entry of [`SCENE_PARAMS`] is an axis (mass,
    /// area, the start gap, the optional terms)
    Scene(Param),
    /// impact speed [m/s] (`--quantity e` only)
    Velocity,
}

/// The scene parameters a map can vary, in the table's order.
fn scene_axes() -> impl Iterator<Item = &'static SceneParam> {
    SCENE_PARAMS.iter().filter(|p| p.axis)
}

impl MapParam {
    /// Every name [`MapParam::parse`] accepts, for messages: the surface
    /// columns, the scene's axes, velocity.
    pub fn names() -> String {
        let names: Vec<&str> = SURFACE_PARAMS
            .iter()
            .copied()
            .chain(scene_axes().map(|p| p.key))
            .chain(["velocity"])
            .collect();
        names.join(", ")
    }

    /// The parameter called `name` (a surfaces CSV column or a scene column;
    /// a scene parameter's flag is accepted too: `start-gap` for `start_gap`).
    pub fn parse(name: &str) -> Option<MapParam> {
        if let Some(c) = SURFACE_PARAMS.iter().find(|c| **c == name) {
            return Some(MapParam::Surface(c));
        }
        if name == "velocity" {
            return Some(MapParam::Velocity);
        }
        scene_axes()
            .find(|p| p.key == name || p.flag == name)
            .map(|p| MapParam::Scene(p.param))
    }

    /// The scene parameter's entry (`None` for a surface column and the speed).
    fn entry(self) -> Option<&'static SceneParam> {
        match self {
            MapParam::Scene(p) => {
                Some(params::of(p).expect("a map's scene parameter has an entry"))
            }
            _ => None,
        }
    }

    /// The name of its CSV column.
    pub fn name(self) -> &'static str {
        match self {
            MapParam::Surface(c) => c,
            MapParam::Scene(_) => self.entry().map_or("", |p| p.key),
            MapParam::Velocity => "velocity",
        }
    }

    /// The library's name of the parameter (for messages and units).
    pub fn param(self) -> Param {
        match self {
            MapParam::Surface(c) => column_param(c),
            MapParam::Scene(p) => p,
            MapParam::Velocity => Param::Velocity,
        }
    }

    /// Its SI unit.
    pub fn unit(self) -> &'static str {
        self.param().unit()
    }

    /// Checks `v` against the parameter's own range (the surfaces table's
    /// [`SURFACE_RANGES`], the scene parameter's [`SCENE_PARAMS`] entry, (0, 1000] m/s for a speed).
    pub fn check(self, v: f64) -> Result<f64> {
        match (self, self.entry()) {
            (MapParam::Velocity, _) => check_speed(Param::Velocity, v),
            (_, Some(p)) => p.check(v),
            _ => {
                let (lo, hi) = self.range().expect("a surface column has a range");
                in_range(self.param(), v, lo, hi)
            }
        }
    }

    /// The valid range of a surface column or scene input: its row of
    /// [`SURFACE_RANGES`] or its [`SCENE_PARAMS`] entry's; `None` for the speed
    /// ([`check_speed`]'s (0, 1000] m/s) and a scene input that is only
    /// positive (the start gap in sigma).
    pub fn range(self) -> Option<(f64, f64)> {
        match self {
            MapParam::Velocity => None,
            MapParam::Surface(c) => Some(
                SURFACE_RANGES
                    .iter()
                    .find(|r| r.0 == c)
                    .map(|r| (r.1, r.2))
                    .expect("every surface column has a range"),
            ),
            MapParam::Scene(_) => self.entry().and_then(SceneParam::range),
        }
    }

    /// Its value in the base surface and scene (`None`: an absent optional term,
    /// the start gap in the other unit, or no base speed).
    pub fn base(self, surface: &Surface, spec: &SceneSpec, velocity: Option<f64>) -> Option<f64> {
        match (self, self.entry()) {
            (MapParam::Surface(c), _) => Some(*surface_field(&mut surface.clone(), c)),
            (_, Some(p)) => *p
                .number(&mut SceneOptions::from(spec))
                .expect("a map's scene parameter is a number"),
            _ => velocity,
        }
    }

    /// Sets the parameter to `v` in a point's inputs: a surface column, the
    /// scene option's field, or the speed. The start gap is given once: an
    /// axis over it in m or in sigma replaces the base scene's other form.
    pub(crate) fn set(
        self,
        v: f64,
        surface: &mut Surface,
        options: &mut SceneOptions,
        velocity: &mut Option<f64>,
    ) {
        match (self, self.entry()) {
            (MapParam::Surface(c), _) => *surface_field(surface, c) = v,
            (_, Some(p)) => {
                *p.number(options)
                    .expect("a map's scene parameter is a number") = Some(v);
                match p.param {
                    Param::StartGap => options.start_gap_sigma = None,
                    Param::StartGapSigma => options.start_gap = None,
                    _ => {}
                }
            }
            _ => *velocity = Some(v),
        }
    }
}

/// The field of `surface` holding column `c` of [`SURFACE_PARAMS`].
pub(super) fn surface_field<'a>(surface: &'a mut Surface, c: &str) -> &'a mut f64 {
    match c {
        "eta" => &mut surface.eta,
        "R" => &mut surface.r,
        "sigma" => &mut surface.sigma,
        "gamma" => &mut surface.gamma,
        "K" => &mut surface.k,
        "Y" => &mut surface.y,
        "eps" => &mut surface.eps,
        "nu" => &mut surface.nu,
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
    /// values given one by one ([`MapAxis::listed`]) instead of spaced from
    /// `min` to `max`
    pub listed: Option<Vec<f64>>,
}

/// What an axis spec looks like, for messages.
pub(super) const AXIS_FORM: &str = "expected PARAM=MIN:MAX:N[:log], e.g. sigma=1e-10:1e-9:50:log";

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
                MapParam::names()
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
            listed: None,
        };
        axis.check(which, text)?;
        Ok(axis)
    }

    /// An axis of `name` through the given `values` (the Python package's
    /// `map(x=("sigma", values))`): at least one, at most [`MAX_POINTS`], each
    /// inside the parameter's range, strictly increasing. `which` names it in
    /// errors. Its text form lists the values; it is not an axis spec
    /// `PARAM=MIN:MAX:N` (files of such maps are not written).
    pub fn listed(which: Param, name: &str, values: &[f64]) -> Result<MapAxis> {
        let param = MapParam::parse(name.trim()).ok_or_else(|| {
            Error::invalid(
                which,
                one_line(name),
                &format!(
                    "unknown parameter '{}' (one of {})",
                    one_line(name),
                    MapParam::names()
                ),
            )
        })?;
        let (Some(&min), Some(&max)) = (values.first(), values.last()) else {
            return Err(Error::invalid(which, name, "no values (give at least one)"));
        };
        if values.len() > MAX_POINTS {
            return Err(Error::invalid(
                which,
                name,
                &format!("{} values: at most {MAX_POINTS}", values.len()),
            ));
        }
        for &v in values {
            param
                .check(v)
                .map_err(|e| e.with_hint(format!("in the {}", which.name())))?;
        }
        if let Some(w) = values.windows(2).find(|w| w[1] <= w[0]) {
            return Err(Error::invalid(
                which,
                name,
                &format!(
                    "values must increase ({} is followed by {})",
                    show(w[0]),
                    show(w[1])
                ),
            ));
        }
        Ok(MapAxis {
            param,
            min,
            max,
            n: values.len(),
            log: false,
            listed: Some(values.to_vec()),
        })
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
            self.param.check(v).map_err(|e| {
                e.with_hint(
                    Message::from("in ")
                        .param(which)
                        .then(&format!(" {}", one_line(text))),
                )
            })?;
        }
        if self.values().windows(2).any(|w| w[1] <= w[0]) {
            return bad("MIN and MAX are too close for N distinct values");
        }
        Ok(())
    }

    /// The `n` values: (min (n-1-k) + max k)/(n-1), or min (max/min)^(k/(n-1))
    /// when log; the ends are min and max exactly. A listed axis: its values.
    pub fn values(&self) -> Vec<f64> {
        if let Some(v) = &self.listed {
            return v.clone();
        }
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
    /// The canonical spec, e.g. `sigma=1e-10:1e-9:50:log` (numbers round-trip);
    /// a listed axis as `sigma=[1e-10,2e-10]`.
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        if let Some(vs) = &self.listed {
            let vs: Vec<String> = vs.iter().map(|&v| show(v)).collect();
            return write!(f, "{}=[{}]", self.param.name(), vs.join(","));
        }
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
    /// a bearing run's contacts at a given speed (computed as [`Quantity::E`])
    Contacts,
    /// a bearing run's first-contact e_1 at a given speed
    E1,
    /// a bearing run's outcome at a given speed (drawn by class: no contact,
    /// flies, stuck, bouncing)
    Outcome,
    /// the touchdown flying height d_TD \[m\], as `touchdown` finds it (no run)
    Touchdown,
    /// the takeoff flying height d_TO \[m\], as `touchdown` finds it
    Takeoff,
    /// the hysteresis d_TO - d_TD \[m\], as `touchdown` finds it
    Hysteresis,
}

impl Quantity {
    /// The quantity called `name` (`v_crit`, `e`, `contacts`, `e_1`,
    /// `outcome`, `touchdown`, `takeoff` or `hysteresis`).
    pub fn parse(name: &str) -> Result<Quantity> {
        match name {
            "v_crit" => Ok(Quantity::VCrit),
            "e" => Ok(Quantity::E),
            "contacts" => Ok(Quantity::Contacts),
            "e_1" => Ok(Quantity::E1),
            "outcome" => Ok(Quantity::Outcome),
            "touchdown" => Ok(Quantity::Touchdown),
            "takeoff" => Ok(Quantity::Takeoff),
            "hysteresis" => Ok(Quantity::Hysteresis),
            _ => Err(Error::invalid(
                Param::Quantity,
                name,
                "must be v_crit, e, contacts, e_1, outcome, touchdown, takeoff or hysteresis",
            )),
        }
    }

    /// True for the quantities of one run at a speed (e and the bearing's),
    /// false for v_crit (a search over speed) and the folds (no run).
    pub fn at_a_speed(self) -> bool {
        !matches!(self, Quantity::VCrit) && !self.of_the_folds()
    }

    /// True for the quasi-static folds' quantities (touchdown, takeoff,
    /// hysteresis: `touchdown`'s numbers, from the force tables, no run).
    pub fn of_the_folds(self) -> bool {
        matches!(
            self,
            Quantity::Touchdown | Quantity::Takeoff | Quantity::Hysteresis
        )
    }

    /// True for the quantities only a bearing run has.
    pub fn of_the_bearing(self) -> bool {
        matches!(self, Quantity::Contacts | Quantity::E1 | Quantity::Outcome)
    }
}

impl std::fmt::Display for Quantity {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str(match self {
            Quantity::VCrit => "v_crit",
            Quantity::E => "e",
            Quantity::Contacts => "contacts",
            Quantity::E1 => "e_1",
            Quantity::Outcome => "outcome",
            Quantity::Touchdown => "touchdown",
            Quantity::Takeoff => "takeoff",
            Quantity::Hysteresis => "hysteresis",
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
