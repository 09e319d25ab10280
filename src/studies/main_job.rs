//! The main job: for every scene of a scenes table, a velocity sweep, the
//! sticking threshold (ODE, and exact where it applies) and single impacts at
//! quoted speeds; plus the paper's curves and claims for the surfaces used, and
//! a sticking map (v_c over two parameters, [`MAP_X`] x [`MAP_Y`] by default)
//! around the first scene.
//!
//! Every row is checked before any work ([`Job::check`]): a bad one is an input
//! error naming its line. A scene whose computation fails is reported in the
//! [`JobReport`] and the others still run. Writing the report is the caller's
//! business (the CLI: `output::job`).

use super::claims::{Claim, claims};
use super::map::{MapAxis, MapPoint, MapSpec, MapValues, Quantity, map};
use super::meniscus_comparison as meniscus;
use super::monitor::Monitor;
use super::plastic_comparison::{Comparison, SPEEDS, compare};
use super::series::SweepSeries;
use super::sweep::{sweep, velocities};
use super::threshold::{self, DEFAULT_V_HI, DEFAULT_V_LO, Termination, Threshold};
use super::viscoelastic_comparison as viscoelastic;
use crate::dynamics::{Engine, Impact, Scene, impact};
use crate::error::{Error, Param, Result};
use crate::input::scenes::SceneRecord;
use crate::model::surface::select;
use crate::model::{Surface, Tally, Works, quasi_static};

/// Speeds at which the summary quotes single impacts [m/s].
pub const QUOTED_SPEEDS: [f64; 5] = [0.03, 0.05, 0.1, 0.3, 1.0];

/// The mean separations of the paper's curves: h in [-3, 3], 121 points.
pub const CURVE_GRID: (f64, f64, usize) = (-3.0, 3.0, 121);

/// The x axis of the main job's map: rms summit height, 0.1 to 1 nm (the
/// Table 1 surfaces have 0.25-0.29 nm).
pub const MAP_X: &str = "sigma=1e-10:1e-9:10:log";

/// The y axis of the main job's map: surface energy, 0.01 to 0.2 J/m^2 (Table 1: 0.09).
pub const MAP_Y: &str = "gamma=0.01:0.2:10";

/// The main job's map axes from their `PARAM=MIN:MAX:N[:log]` specs.
pub fn map_axes(x: &str, y: &str) -> Result<(MapAxis, MapAxis)> {
    Ok((
        MapAxis::parse(Param::MapX, x)?,
        MapAxis::parse(Param::MapY, y)?,
    ))
}

/// What the main job is asked to do.
#[derive(Debug, Clone)]
pub struct Job {
    /// where the scenes came from (a file name, or the built-in table)
    pub label: String,
    /// the scenes, in order
    pub scenes: Vec<SceneRecord>,
    /// the surfaces they refer to
    pub surfaces: Vec<Surface>,
    /// relative width of each threshold's final bracket
    pub rel_tol: f64,
    /// the axes of the v_c map around the first scene (`None`: no map)
    pub map: Option<(MapAxis, MapAxis)>,
    /// the surfaces CSV as the user named it (`None`: the built-in Table 1),
    /// written into the map's command line
    pub surfaces_file: Option<String>,
    /// compare elastic and elastic-plastic asperities on a rough variant of
    /// the first scene's surface ([`crate::studies::plastic_comparison`])
    pub plastic: bool,
}

/// The main job's map: v_c over two parameters around its first scene, with
/// the ODE engine and the default bracket (as `gwimpact map` computes it; the
/// spec's command says how).
#[derive(Debug, Clone)]
pub struct JobMap {
    /// the scene (row of the scenes table) it is around
    pub scene: String,
    /// what was computed
    pub spec: MapSpec,
    /// every point, in order
    pub points: Vec<MapPoint>,
}

impl JobMap {
    /// The values on the grid, for the figure and the summary.
    pub fn values(&self) -> MapValues {
        let mut g = MapValues::new(&self.spec);
        for p in &self.points {
            g.set(p.index, p.value(), p.outcome(), p.past_limits());
        }
        g
    }
}

/// Everything one scene produced.
#[derive(Debug, Clone)]
pub struct SceneReport {
    /// the row of the scenes table
    pub row: SceneRecord,
    /// the validated scene
    pub scene: Scene,
    /// the sweep, one impact per speed
    pub sweep: Vec<Impact>,
    /// the same, reduced for figures
    pub series: SweepSeries,
    /// the ODE threshold
    pub ode: Threshold,
    /// the exact solution's threshold (scenes without rate-dependent terms)
    pub exact: Option<Threshold>,
    /// impacts at [`QUOTED_SPEEDS`]
    pub quoted: Vec<Impact>,
    /// the impact at the ODE threshold v_c (when it converged), for where it
    /// lies against the model's limits
    pub at_threshold: Option<Impact>,
}

impl SceneReport {
    /// The sweep's impacts past each limit of the model, and their speeds.
    pub fn tally(&self) -> Tally {
        tally(&self.sweep)
    }
}

/// The impacts of `sweep` past each limit of the model, and their speeds.
pub fn tally(sweep: &[Impact]) -> Tally {
    let mut t = Tally::default();
    for r in sweep {
        t.add(r.velocity, &r.limits());
    }
    t
}

/// A scene whose computation failed.
#[derive(Debug, Clone, PartialEq)]
pub struct SceneFailure {
    /// the scene's name
    pub name: String,
    /// its line in the scenes table
    pub line: u64,
    /// the error
    pub message: String,
}

/// The main job's results.
#[derive(Debug, Clone)]
pub struct JobReport {
    /// where the scenes came from
    pub label: String,
    /// the scenes that ran, in order
    pub scenes: Vec<SceneReport>,
    /// the scenes that failed
    pub failed: Vec<SceneFailure>,
    /// the paper's curves of every surface used, by surface name
    pub curves: Vec<(String, Vec<Works>)>,
    /// the paper's claims checked on those curves
    pub claims: Vec<Claim>,
    /// the v_c map (when the job has one and the table a scene)
    pub map: Option<JobMap>,
    /// elastic against elastic-plastic asperities (when asked and the table has a scene)
    pub plastic: Option<Comparison>,
    /// elastic against viscoelastic summits (when the table has a scene with them)
    pub viscoelastic: Option<viscoelastic::Comparison>,
    /// each surface with a film with and without the lubricant meniscus
    pub meniscus: Option<meniscus::Comparison>,
    /// touchdown and takeoff of the built-in surfaces on the study's bearing
    /// (`studies::touchdown::job`; empty without them)
    pub touchdown: Vec<crate::studies::touchdown::job::Case>,
    /// the bearing scene (`studies::bearing_job`; `None` without the smooth surface)
    pub bearing: Option<super::bearing_job::BearingJob>,
}

impl Job {
    /// Checks every scene against the surfaces before any work, so a bad row is
    /// a one-line input error with its file and line.
    pub fn check(&self) -> Result<()> {
        threshold::check_rel_tol(self.rel_tol)?;
        for row in &self.scenes {
            let at = |e: Error| Error::Csv {
                file: self.label.clone(),
                line: row.line,
                message: format!("scene '{}'", row.name).into(),
                cause: Some(Box::new(e)),
            };
            let surface = select(&self.surfaces, &row.surface).map_err(at)?[0];
            row.spec.check(surface).map_err(at)?;
            velocities(row.v_min, row.v_max, row.points, row.log).map_err(at)?;
        }
        if let Some(spec) = self.map_spec()? {
            spec.check().map_err(Error::as_job_map)?;
        }
        Ok(())
    }

    /// The map around the first scene (its surface and inputs), if the job has
    /// one: v_c with the ODE engine, the default bracket, the job's rel_tol.
    pub fn map_spec(&self) -> Result<Option<MapSpec>> {
        let (Some((x, y)), Some(row)) = (&self.map, self.scenes.first()) else {
            return Ok(None);
        };
        Ok(Some(MapSpec {
            surface: select(&self.surfaces, &row.surface)?[0].clone(),
            scene: row.spec.clone(),
            x: x.clone(),
            y: y.clone(),
            quantity: Quantity::VCrit,
            velocity: None,
            v_lo: DEFAULT_V_LO,
            v_hi: DEFAULT_V_HI,
            rel_tol: self.rel_tol,
            engine: Engine::Ode,
            surfaces_file: self.surfaces_file.clone(),
        }))
    }

    /// Runs every scene (after [`Job::check`]); `monitor` sees each impact of
    /// the sweeps and can stop the job (`Err(Interrupted)`).
    pub fn run(&self, monitor: &dyn Monitor) -> Result<JobReport> {
        self.check()?;
        let mut scenes = Vec::new();
        let mut failed = Vec::new();
        for row in &self.scenes {
            if monitor.cancelled() {
                return Err(Error::Interrupted);
            }
            match self.run_scene(row, monitor) {
                Ok(r) => scenes.push(r),
                Err(Error::Interrupted) => return Err(Error::Interrupted),
                Err(e) => failed.push(SceneFailure {
                    name: row.name.clone(),
                    line: row.line,
                    message: e.to_string(),
                }),
            }
        }
        let curves = self.curves(&scenes)?;
        let map = match self.map_spec()? {
            Some(spec) => {
                monitor.begin("map", spec.grid().len() as u64);
                let points = map(&spec, monitor);
                monitor.end();
                Some(JobMap {
                    scene: self
                        .scenes
                        .first()
                        .map_or(String::new(), |r| r.name.clone()),
                    points: points?,
                    spec,
                })
            }
            None => None,
        };
        // a failed comparison is reported like a failed scene; the rest is kept
        let plastic = match (self.plastic, self.scenes.first()) {
            (true, Some(row)) => {
                let surface = select(&self.surfaces, &row.surface)?[0];
                match compare(surface, &row.spec, SPEEDS, monitor) {
                    Ok(c) => Some(c),
                    Err(Error::Interrupted) => return Err(Error::Interrupted),
                    Err(e) => {
                        failed.push(SceneFailure {
                            name: "plastic comparison".into(),
                            line: row.line,
                            message: e.to_string(),
                        });
                        None
                    }
                }
            }
            _ => None,
        };
        let viscoelastic = self.viscoelastic(monitor, &mut failed)?;
        let meniscus = self.meniscus(monitor, &mut failed)?;
        let touchdown = self.touchdown(&mut failed);
        let bearing = self.bearing(monitor, &mut failed)?;
        Ok(JobReport {
            touchdown,
            bearing,
            map,
            plastic,
            viscoelastic,
            meniscus,
            label: self.label.clone(),
            claims: if curves.is_empty() {
                Vec::new()
            } else {
                claims(&curves)
            },
            scenes,
            failed,
            curves,
        })
    }

    /// The comparison of elastic and viscoelastic summits on the first scene
    /// with viscoelastic summits (a failure is reported like a failed scene).
    fn viscoelastic(
        &self,
        monitor: &dyn Monitor,
        failed: &mut Vec<SceneFailure>,
    ) -> Result<Option<viscoelastic::Comparison>> {
        let with = |r: &&SceneRecord| r.spec.terms.viscoelastic.is_some_and(|a| a > 0.0);
        let Some(row) = self.scenes.iter().find(with) else {
            return Ok(None);
        };
        let surface = select(&self.surfaces, &row.surface)?[0];
        match viscoelastic::compare(&row.name, surface, &row.spec, viscoelastic::SPEEDS, monitor) {
            Ok(c) => Ok(Some(c)),
            Err(Error::Interrupted) => Err(Error::Interrupted),
            Err(e) => {
                failed.push(SceneFailure {
                    name: format!("viscoelastic comparison ({})", row.name),
                    line: row.line,
                    message: e.to_string(),
                });
                Ok(None)
            }
        }
    }

    /// Touchdown and takeoff of the built-in surfaces (a failure is reported
    /// like a failed scene).
    fn touchdown(
        &self,
        failed: &mut Vec<SceneFailure>,
    ) -> Vec<crate::studies::touchdown::job::Case> {
        crate::studies::touchdown::job::study(&self.surfaces).unwrap_or_else(|e| {
            failed.push(SceneFailure {
                name: "touchdown study".into(),
                line: self.scenes.first().map_or(0, |r| r.line),
                message: e.to_string(),
            });
            Vec::new()
        })
    }

    /// The bearing scene (a failure is reported like a failed scene).
    fn bearing(
        &self,
        monitor: &dyn Monitor,
        failed: &mut Vec<SceneFailure>,
    ) -> Result<Option<super::bearing_job::BearingJob>> {
        match super::bearing_job::study(&self.surfaces, self.rel_tol, monitor) {
            Ok(b) => Ok(b),
            Err(Error::Interrupted) => Err(Error::Interrupted),
            Err(e) => {
                failed.push(SceneFailure {
                    name: "bearing scene".into(),
                    line: self.scenes.first().map_or(0, |r| r.line),
                    message: e.to_string(),
                });
                Ok(None)
            }
        }
    }

    /// Each surface with a film with and without the meniscus (a failure is
    /// reported like a failed scene).
    fn meniscus(
        &self,
        monitor: &dyn Monitor,
        failed: &mut Vec<SceneFailure>,
    ) -> Result<Option<meniscus::Comparison>> {
        let mut rows = Vec::new();
        for row in &self.scenes {
            let surface = select(&self.surfaces, &row.surface)?[0];
            rows.push((row.name.clone(), surface.clone(), row.spec.clone()));
        }
        match meniscus::compare(&rows, meniscus::SPEEDS, self.rel_tol, monitor) {
            Ok(c) => Ok(c),
            Err(Error::Interrupted) => Err(Error::Interrupted),
            Err(e) => {
                failed.push(SceneFailure {
                    name: "meniscus comparison".into(),
                    line: self.scenes.first().map_or(0, |r| r.line),
                    message: e.to_string(),
                });
                Ok(None)
            }
        }
    }

    fn run_scene(&self, row: &SceneRecord, monitor: &dyn Monitor) -> Result<SceneReport> {
        let surface = select(&self.surfaces, &row.surface)?[0];
        let vs = velocities(row.v_min, row.v_max, row.points, row.log)?;
        let scene = Scene::new(surface, &row.spec)?;
        monitor.begin(&row.name, vs.len() as u64);
        let result = sweep(&scene, &vs, monitor);
        monitor.end();
        let impacts = result?;
        let (lo, hi, tol) = (row.v_min, row.v_max, self.rel_tol);
        let ode = threshold::threshold(&scene, lo, hi, tol, Engine::Ode)?;
        let exact = if scene.is_conservative_between_reversals() {
            Some(threshold::threshold(&scene, lo, hi, tol, Engine::Exact)?)
        } else {
            None
        };
        let quoted = QUOTED_SPEEDS
            .iter()
            .map(|&v| impact(&scene, v, None))
            .collect::<Result<Vec<_>>>()?;
        let at_threshold = match ode.termination {
            Termination::Converged => Some(impact(&scene, ode.v_crit, None)?),
            _ => None,
        };
        let mut series = SweepSeries::new(&row.name, &impacts);
        series.about = row.spec.differences().join(", ");
        series.v_crit = (ode.termination == Termination::Converged).then_some(ode.v_crit);
        Ok(SceneReport {
            series,
            row: row.clone(),
            scene,
            sweep: impacts,
            ode,
            exact,
            quoted,
            at_threshold,
        })
    }

    /// The paper's curves (Figs. 3-6) for every surface the scenes that ran use.
    fn curves(&self, done: &[SceneReport]) -> Result<Vec<(String, Vec<Works>)>> {
        let mut used: Vec<&Surface> = Vec::new();
        for r in done {
            let s = r.scene.surface();
            if !used.iter().any(|u| u.name == s.name) {
                used.push(s);
            }
        }
        let (lo, hi, n) = CURVE_GRID;
        let hs = quasi_static::separations(lo, hi, n)?;
        Ok(used
            .iter()
            .map(|s| {
                let g = s.groups();
                (
                    s.name.clone(),
                    hs.iter().map(|&h| quasi_static::works(&g, h)).collect(),
                )
            })
            .collect())
    }
}

impl JobReport {
    /// True when every scene's sweep was on a geometric grid (log speed axes).
    pub fn log_axes(&self) -> bool {
        self.scenes.iter().all(|r| r.row.log)
    }
}
