//! `gwimpact map`: v_c (or one impact's COR) over a grid of two parameters,
//! streamed to its file, in shards if asked; `gwimpact merge`: shards back
//! into one map.
//!
//! Unlike the other commands, `map` writes straight to `--out`, not to a
//! temporary file renamed at the end: the rows already written are what an
//! interrupted map keeps, and what `--resume` continues. Every input is checked
//! before the file is touched.

use super::flags::{
    BracketArgs, EngineFlag, FigureWidth, SceneArgs, SurfaceSource, check_figure, check_outputs,
    one_surface, warn_if_fast,
};
use super::heavy_damping::{self, Bound};
use super::progress::Progress;
use clap::{Args, ValueEnum};
use gwimpact::Scene;
use gwimpact::error::{Error, Param, Result, show};
use gwimpact::input::csv_table::read_text;
use gwimpact::model::Tally;
use gwimpact::output::figures::map_figure;
use gwimpact::output::rows::{map_header, map_row};
use gwimpact::output::{write_atomic, write_figure};
use gwimpact::studies::Monitor;
use gwimpact::studies::map::{
    MapAxis, MapFile, MapParam, MapPoint, MapSpec, MapValues, Quantity, Shard, complete_lines,
    map_each, merge,
};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// What a map computes at each point.
#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum QuantityArg {
    /// the sticking threshold v_c [m/s], as `threshold` finds it
    #[value(name = "v_crit")]
    VCrit,
    /// the outcome and COR of one impact at --velocity
    E,
    /// a bearing run's contacts at --velocity (with --bearing-frequency)
    Contacts,
    /// a bearing run's first-contact e_1 at --velocity (with --bearing-frequency)
    #[value(name = "e_1")]
    E1,
    /// a bearing run's outcome at --velocity, drawn by class: no contact,
    /// flies, stuck, bouncing (with --bearing-frequency)
    Outcome,
    /// the touchdown flying height d_TD [m], as `touchdown` finds it from
    /// the force tables, no run (with --bearing-frequency)
    Touchdown,
    /// the takeoff flying height d_TO [m], as `touchdown` finds it (with
    /// --bearing-frequency)
    Takeoff,
    /// the hysteresis d_TO - d_TD [m], as `touchdown` finds it (with
    /// --bearing-frequency)
    Hysteresis,
}

#[derive(Args)]
pub struct MapArgs {
    /// the base surface: what no axis varies comes from it (and from the flags)
    #[arg(long)]
    surface: String,
    /// the x axis (fastest in the file): N values of PARAM from MIN to MAX,
    /// geometrically spaced with :log. PARAM is a surface column (eta, R,
    /// sigma, gamma, K, Y, eps) or a scene parameter (mass, area, start_gap,
    /// start_gap_sigma, damping, preload, viscoelastic, lubricant_tension,
    /// contact_angle, mobile_fraction, bearing_frequency, bearing_damping;
    /// velocity for --quantity e and the bearing's), in SI units
    /// (start_gap_sigma in sigma)
    #[arg(long, value_name = "PARAM=MIN:MAX:N[:log]", allow_hyphen_values = true)]
    x: String,
    /// the y axis, in the same form
    #[arg(long, value_name = "PARAM=MIN:MAX:N[:log]", allow_hyphen_values = true)]
    y: String,
    /// what each point computes
    #[arg(long, value_enum, default_value_t = QuantityArg::VCrit)]
    quantity: QuantityArg,
    /// impact speed of --quantity e [m/s] (unless velocity is an axis)
    #[arg(long, allow_hyphen_values = true)]
    velocity: Option<f64>,
    /// the bracket of each point's threshold search (--quantity v_crit)
    #[command(flatten)]
    bracket: BracketArgs,
    #[command(flatten)]
    scene: SceneArgs,
    #[command(flatten)]
    engine: EngineFlag,
    #[command(flatten)]
    source: SurfaceSource,
    /// compute only the points whose index (x fastest) is K mod N, K in
    /// 0..N-1: one job of a cluster's array; `gwimpact merge` joins the shards
    #[arg(long, value_name = "K/N")]
    shard: Option<String>,
    /// continue --out: compute only the points it lacks (it must have been
    /// written with the same settings and shard; a missing file starts afresh)
    #[arg(long)]
    resume: bool,
    /// write the map here, row by row as points finish (an interrupted map
    /// keeps its rows) [default: stdout]
    #[arg(long, value_name = "FILE.csv")]
    out: Option<PathBuf>,
    /// draw the heat map: colours, labelled contours, colour bar, base surface marked
    /// (SVG, PNG at 300 dpi or PDF, as the extension says)
    #[arg(long, value_name = "FILE.svg|png|pdf")]
    plot: Option<PathBuf>,
    #[command(flatten)]
    figure: FigureWidth,
}

#[derive(Args)]
pub struct MergeArgs {
    /// the shards: map files written by `map --shard K/N` with the same settings
    #[arg(required = true, value_name = "FILE.csv")]
    files: Vec<PathBuf>,
    /// the merged map (byte for byte the map computed without shards)
    #[arg(long, value_name = "FILE.csv")]
    out: PathBuf,
    /// draw the heat map of the merged map
    /// (SVG, PNG at 300 dpi or PDF, as the extension says)
    #[arg(long, value_name = "FILE.svg|png|pdf")]
    plot: Option<PathBuf>,
    #[command(flatten)]
    figure: FigureWidth,
}

/// The map's inputs from the flags, checked as a whole.
fn spec(a: &MapArgs) -> Result<MapSpec> {
    let x = MapAxis::parse(Param::XAxis, &a.x)?;
    let y = MapAxis::parse(Param::YAxis, &a.y)?;
    let surfaces = a.source.load()?;
    let spec = MapSpec {
        surface: one_surface(&surfaces, &a.surface, "map")?.clone(),
        scene: a.scene.spec()?,
        x,
        y,
        quantity: match a.quantity {
            QuantityArg::VCrit => Quantity::VCrit,
            QuantityArg::E => Quantity::E,
            QuantityArg::Contacts => Quantity::Contacts,
            QuantityArg::E1 => Quantity::E1,
            QuantityArg::Outcome => Quantity::Outcome,
            QuantityArg::Touchdown => Quantity::Touchdown,
            QuantityArg::Takeoff => Quantity::Takeoff,
            QuantityArg::Hysteresis => Quantity::Hysteresis,
        },
        velocity: a.velocity,
        v_lo: a.bracket.v_lo,
        v_hi: a.bracket.v_hi,
        rel_tol: a.bracket.rel_tol,
        engine: a.engine.engine(),
        surfaces_file: a.source.surfaces.as_ref().map(|p| p.display().to_string()),
    };
    spec.check()?;
    check_gap_given_once(a, &spec)?;
    Ok(spec)
}

/// Refuses `--start-gap` with an axis over the start gap in sigma (the axis
/// would replace it): the start gap is given once (the base scene's own
/// pair is refused when its options are read, a gap in sigma and an axis in
/// m by `MapSpec::check`).
fn check_gap_given_once(a: &MapArgs, spec: &MapSpec) -> Result<()> {
    let in_sigma = MapParam::Scene(Param::StartGapSigma);
    match a.scene.options()?.start_gap {
        Some(d0) if spec.varies(in_sigma) => {
            let (axis, which) = if spec.x.param == in_sigma {
                (&spec.x, Param::XAxis)
            } else {
                (&spec.y, Param::YAxis)
            };
            Err(Error::invalid(
                which,
                axis,
                &format!(
                    "varies the start gap in sigma, and --start-gap {} gives it in m: give one of them",
                    show(d0)
                ),
            ))
        }
        _ => Ok(()),
    }
}

/// Where a run starts: the points to compute, the values and failures the
/// output already holds, and whether its rows will need sorting at the end.
struct Start {
    todo: Vec<usize>,
    grid: MapValues,
    failed: usize,
    sort: bool,
    /// the length of the output's complete lines (what is kept)
    keep: Option<u64>,
}

/// What `--resume` finds in `out` (or a fresh start).
fn start(
    spec: &MapSpec,
    shard: Shard,
    head: &str,
    header: &str,
    out: Option<&Path>,
    resume: bool,
) -> Result<Start> {
    let n = spec.grid().len();
    let fresh = Start {
        todo: (0..n).filter(|&i| shard.contains(i)).collect(),
        grid: MapValues::new(spec),
        failed: 0,
        sort: false,
        keep: None,
    };
    let path = match out {
        Some(p) if resume && p.exists() => p,
        None if resume => {
            return Err(Error::OutputPath {
                path: "<stdout>".into(),
                reason: "--resume continues a map file: name it with --out".into(),
            });
        }
        _ => return Ok(fresh),
    };
    let text = read_text(path)?;
    if text.is_empty() {
        return Ok(fresh); // created, but killed before its first line
    }
    let (text, cut) = complete_lines(&text);
    if cut {
        eprintln!(
            "{}: the last line was incomplete (cut off while written): it is computed again",
            path.display()
        );
    }
    let file = MapFile::parse(&path.display().to_string(), text)?;
    // (a file of an earlier version, e.g. one that repeats an axis column, is refused here)
    let todo = file.missing(head, shard, header)?;
    let keep = text.len() as u64;
    let last = file.rows.iter().map(|r| r.index).max();
    Ok(Start {
        sort: !file.in_order() || todo.first().zip(last).is_some_and(|(t, l)| *t < l),
        failed: file.rows.iter().filter(|r| r.failed).count(),
        grid: file.values(),
        todo,
        keep: Some(keep),
    })
}

/// The output: the file (created, or kept up to `keep` and appended to) or stdout.
fn open(out: Option<&Path>, keep: Option<u64>, head: &str, header: &str) -> Result<Box<dyn Write>> {
    let werr = |path: &Path| {
        let path = path.to_path_buf();
        move |source| Error::Write { path, source }
    };
    let mut w: Box<dyn Write> = match (out, keep) {
        (None, _) => Box::new(std::io::stdout()),
        (Some(p), Some(len)) => {
            let f = std::fs::OpenOptions::new()
                .write(true)
                .open(p)
                .map_err(werr(p))?;
            f.set_len(len).map_err(werr(p))?;
            let mut f = std::io::BufWriter::new(f);
            std::io::Seek::seek(&mut f, std::io::SeekFrom::End(0)).map_err(werr(p))?;
            return Ok(Box::new(f));
        }
        (Some(p), None) => Box::new(std::io::BufWriter::new(
            std::fs::File::create(p).map_err(werr(p))?,
        )),
    };
    let path = out.map_or(PathBuf::from("<stdout>"), Path::to_path_buf);
    w.write_all(format!("{head}{header}\n").as_bytes())
        .and_then(|_| w.flush())
        .map_err(werr(&path))?;
    Ok(w)
}

pub fn run(a: MapArgs) -> Result<()> {
    let spec = spec(&a)?;
    // a grid reaching a start gap inside contact: refused before any work
    spec.check_start_gap()?;
    let shard = a
        .shard
        .as_deref()
        .map(Shard::parse)
        .transpose()?
        .unwrap_or(Shard::ALL);
    check_outputs(&[a.out.as_deref(), a.plot.as_deref()])?;
    check_figure(a.plot.as_deref())?;
    let layout = a.figure.layout()?;
    if let Some(v) = a.velocity {
        warn_if_fast(Param::Velocity, v);
    }
    if let Some(w) = damping_warning(&spec) {
        eprintln!("warning: map: {w}");
    }
    let (head, header) = (spec.head(shard), map_header(&spec)?);
    let mut s = start(&spec, shard, &head, &header, a.out.as_deref(), a.resume)?;
    let target = a
        .out
        .as_ref()
        .map_or("<stdout>".into(), |p| p.display().to_string());
    let mut w = csv::WriterBuilder::new()
        .has_headers(false)
        .from_writer(open(a.out.as_deref(), s.keep, &head, &header)?);
    let progress = Progress::new();
    let started = Instant::now();
    let (mut written, mut failed_now) = (0usize, 0usize);
    // impacts past the model's limits (quantity e; for v_crit the impacts at v_c)
    let mut tally = Tally::default();
    // the folds' points past a limit at the touchdown fold, landing or takeoff
    let mut past_folds = 0usize;
    progress.begin("map", s.todo.len() as u64);
    let result = map_each(&spec, &s.todo, &progress, |p| {
        w.serialize(map_row(&spec, p))
            .and_then(|_| Ok(w.flush()?))
            .map_err(|e| Error::Write {
                path: target.clone().into(),
                source: std::io::Error::other(e),
            })?;
        written += 1;
        if let Some(r) = p.checked_impact() {
            tally.add(r.velocity, &r.limits());
        } else if spec.quantity.of_the_folds() && p.past_limits().is_some_and(|l| !l.is_empty()) {
            past_folds += 1;
        }
        s.grid.set(
            p.index,
            p.value_of(spec.quantity),
            p.outcome(),
            p.past_limits(),
        );
        if let Some(why) = p.failure() {
            failed_now += 1;
            note_failure(&progress, &spec, p, &why, failed_now);
        }
        Ok(())
    });
    progress.end();
    drop(w);
    for line in tally.warnings("map") {
        eprintln!("{line}");
    }
    if past_folds > 0 {
        eprintln!(
            "warning: map: {past_folds} of the {written} points written are past the model's limits at the touchdown fold, the landing or the takeoff (see the past_limits column)"
        );
    }
    let seconds = started.elapsed().as_secs_f64();
    if let Err(Error::Interrupted) = result {
        eprintln!(
            "interrupted: {written} of the {} points of this run written to {target} (its rows are kept; `--resume` continues it)",
            s.todo.len()
        );
        std::process::exit(130);
    }
    result?;
    if let (true, Some(p)) = (s.sort, &a.out) {
        let file = MapFile::parse(&p.display().to_string(), &read_text(p)?)?;
        write_atomic(p, &file.sorted_bytes())?;
    }
    if let Some(p) = &a.plot {
        write_figure(p, &map_figure(&s.grid, &layout)?)?;
    }
    eprintln!(
        "map: {written} points to {target} in {seconds:.2} s ({:.1} points/s)",
        written as f64 / seconds.max(1e-9)
    );
    failures("map", s.failed + failed_now, s.grid.values.len(), shard)
}

/// The heavy-damping warning at the costliest corner of the grid (each
/// axis at its smallest and largest value), at its speed (--quantity e) or
/// at each end of its bracket (v_crit).
fn damping_warning(spec: &MapSpec) -> Option<String> {
    if spec.quantity.of_the_folds() {
        return None; // no run
    }
    let ends = |axis: &MapAxis| {
        let v = axis.values();
        [
            v.iter().copied().fold(f64::INFINITY, f64::min),
            v.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        ]
    };
    let mut corners = Vec::new();
    for x in ends(&spec.x) {
        for y in ends(&spec.y) {
            let (surface, scene, velocity) = spec.inputs(x, y);
            // a corner that is no valid scene fails as its point does
            if let Ok(scene) = Scene::new(&surface, &scene) {
                corners.push((x, y, scene, velocity));
            }
        }
    }
    let speeds = |velocity: Option<f64>| match spec.quantity {
        Quantity::VCrit => vec![spec.v_lo, spec.v_hi],
        _ => velocity.into_iter().collect::<Vec<_>>(),
    };
    let bounds = corners
        .iter()
        .flat_map(|(x, y, scene, velocity)| {
            speeds(*velocity).into_iter().map(move |v| Bound {
                scene,
                velocity: v,
                at: format!(
                    "{} m/s, the grid's corner {} = {}, {} = {}",
                    show(v),
                    spec.x.param.name(),
                    show(*x),
                    spec.y.param.name(),
                    show(*y)
                ),
            })
        })
        .collect();
    let points = spec.grid().len();
    let then = match spec.quantity {
        Quantity::VCrit => format!("for up to {points} points, each a threshold search"),
        _ => format!("for up to {points} points"),
    };
    heavy_damping::warning(bounds, &then)
}

/// Says on stderr that map file `f` of an earlier version (an axis column
/// repeated) was read and `done` (rewritten, merged) with each column once.
fn note_repeated(f: &MapFile, done: &str) {
    let names: Vec<String> = f.repeated.iter().map(|n| format!("'{n}'")).collect();
    let s = if names.len() > 1 { "s" } else { "" };
    eprintln!(
        "{}: written by an earlier gwimpact, with the axis column{s} {} repeated among the scene columns: {done} with each column once (every value kept)",
        f.file,
        names.join(" and ")
    );
}

/// Reports a failed point on stderr (the first few only; all are in the file).
fn note_failure(progress: &Progress, spec: &MapSpec, p: &MapPoint, why: &str, count: usize) {
    const SHOWN: usize = 5;
    if count <= SHOWN {
        progress.note(&format!(
            "point {} ({} = {}, {} = {}): {why}",
            p.index,
            spec.x.param.name(),
            show(p.x),
            spec.y.param.name(),
            show(p.y)
        ));
    } else if count == SHOWN + 1 {
        progress.note("(further failed points are not listed here: see the file)");
    }
}

/// Exit code 1 when any point of the map failed.
fn failures(what: &str, failed: usize, points: usize, shard: Shard) -> Result<()> {
    if failed == 0 {
        return Ok(());
    }
    let of = if shard.n > 1 {
        format!("of the points of shard {shard}")
    } else {
        format!("of {points} points")
    };
    Err(Error::Failed {
        what: what.into(),
        message: format!(
            "{failed} {of} failed (their rows say why, in the termination or error column)"
        ),
    })
}

pub fn run_merge(a: MergeArgs) -> Result<()> {
    check_outputs(&[Some(a.out.as_path()), a.plot.as_deref()])?;
    check_figure(a.plot.as_deref())?;
    let layout = a.figure.layout()?;
    let files = a
        .files
        .iter()
        .map(|p| MapFile::parse(&p.display().to_string(), &read_text(p)?))
        .collect::<Result<Vec<_>>>()?;
    let merged = merge(&files)?;
    for f in files.iter().filter(|f| !f.repeated.is_empty()) {
        note_repeated(f, "merged");
    }
    write_atomic(&a.out, &merged.bytes())?;
    if let Some(p) = &a.plot {
        write_figure(p, &map_figure(&merged.values(), &layout)?)?;
    }
    eprintln!(
        "merge: {} points from {} files to {}",
        merged.len(),
        files.len(),
        a.out.display()
    );
    failures("merge", merged.failed().len(), merged.len(), Shard::ALL)
}
