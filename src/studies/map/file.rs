//! Map files: the grid of results, reading a file back, resume and merge.

use super::axes::*;
use super::spec::*;
use crate::dynamics::Outcome;
use crate::error::{Error, Message, Param, Result, one_line};
use crate::model::ModelLimit;
use std::collections::HashMap;

/// A map's values on its grid, for a figure.
#[derive(Debug, Clone, PartialEq)]
pub struct MapValues {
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
    /// per point, the impact's outcome (quantity e); `None` for a v_crit map
    /// and where the point failed or is missing
    pub outcomes: Vec<Option<Outcome>>,
    /// the base point (`None` where the base has no value)
    pub base: (Option<f64>, Option<f64>),
    /// per point, the model's limits passed at its impact (or at the impact
    /// at v_c); `None` where unknown (failed, missing, or a file without the
    /// validity columns)
    pub past: Vec<Option<Vec<ModelLimit>>>,
}

impl MapValues {
    /// The grid of `spec` with every value missing (NaN).
    pub fn new(spec: &MapSpec) -> MapValues {
        MapValues {
            surface: spec.surface.name.clone(),
            about: spec.about(),
            x: spec.x.clone(),
            y: spec.y.clone(),
            quantity: spec.quantity,
            velocity: spec.velocity,
            values: vec![f64::NAN; spec.grid().len()],
            outcomes: vec![None; spec.grid().len()],
            base: spec.base_point(),
            past: vec![None; spec.grid().len()],
        }
    }

    /// Sets point `index`'s value, outcome and the limits it passed.
    pub fn set(
        &mut self,
        index: usize,
        value: f64,
        outcome: Option<Outcome>,
        past: Option<Vec<ModelLimit>>,
    ) {
        self.values[index] = value;
        self.outcomes[index] = outcome;
        self.past[index] = past;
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

/// The outcome a map row names in its `outcome` column (as serde writes [`Outcome`]).
fn outcome_named(text: &str) -> Option<Outcome> {
    use serde::Deserialize;
    use serde::de::IntoDeserializer;
    let text: serde::de::value::StrDeserializer<serde::de::value::Error> = text.into_deserializer();
    Outcome::deserialize(text).ok()
}

/// The limits a map row names in its `past_limits` column (`none`: none).
fn limits_named(text: &str) -> Option<Vec<ModelLimit>> {
    match text {
        "none" => Some(Vec::new()),
        _ => text.split(' ').map(ModelLimit::named).collect(),
    }
}

/// The least-squares slope through `pts` (None for fewer than two distinct x).
pub(super) fn slope(pts: &[(f64, f64)]) -> Option<f64> {
    let n = pts.len() as f64;
    let (mx, my) = pts
        .iter()
        .fold((0.0, 0.0), |(a, b), p| (a + p.0 / n, b + p.1 / n));
    let sxx: f64 = pts.iter().map(|p| (p.0 - mx).powi(2)).sum();
    let sxy: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    (pts.len() >= 2 && sxx > 0.0).then(|| sxy / sxx)
}

/// The version of the map files this gwimpact writes. Version 1 (files
/// before the validity columns yield_fraction ... past_limits) is read,
/// plotted and merged with files of its version; `--resume` refuses it, as
/// its rows and new ones would not have the same columns.
pub const MAP_FILE_VERSION: u32 = 2;

/// One row of a map file, as written.
#[derive(Debug, Clone, PartialEq)]
pub struct MapRecord {
    /// the line it starts on (from 1)
    pub line: u64,
    /// its point's index in the grid
    pub index: usize,
    /// the figure's value (v_crit, e, a bearing run's or the folds' quantity; NaN when failed)
    pub value: f64,
    /// the point failed (termination not converged, or an error)
    pub failed: bool,
    /// the impact's outcome (quantity e; `None` when failed)
    pub outcome: Option<Outcome>,
    /// the model's limits passed (`None` where unknown, or a file of version 1)
    pub past: Option<Vec<ModelLimit>>,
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
    /// the file's version ([`MAP_FILE_VERSION`] for a file this version writes)
    pub version: u32,
    /// the CSV header line
    pub header: String,
    /// the line of the header (from 1)
    pub header_line: u64,
    /// what the settings say the map is (values NaN)
    pub grid: MapValues,
    /// the rows, in file order
    pub rows: Vec<MapRecord>,
    /// the axis columns the file repeated among its scene columns, as files
    /// of earlier versions do (e.g. `mass` twice): left out of `header` and
    /// the rows' text, which read as this version writes them. Empty for a
    /// file of this version.
    pub repeated: Vec<String>,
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
pub(super) fn file_error(file: &str, line: u64, message: impl Into<Message>) -> Error {
    Error::Csv {
        file: file.to_string(),
        line,
        message: message.into(),
        cause: None,
    }
}

/// The value after `flag` in a command line.
pub(super) fn flag_value<'a>(command: &'a str, flag: &str) -> Option<&'a str> {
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
                Message::from(
                    "the last line is incomplete (the file was cut off while a row was written; `map ",
                )
                .param(Param::Resume)
                .then("` continues it)"),
            ));
        }
        let header_line = 1 + text[..body_start].matches('\n').count() as u64;
        let body = &text[body_start..];
        let (header, rows, repeated) = Self::parse_rows(file, body, header_line, &grid)?;
        let version = if header.split(',').any(|h| h == "past_limits") {
            MAP_FILE_VERSION
        } else {
            1
        };
        Ok(MapFile {
            file: file.to_string(),
            head,
            shard,
            version,
            header,
            header_line,
            grid,
            rows,
            repeated,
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
                        message: Message::default(),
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
                "not a map file: it does not start with the settings line '# gwimpact map ...' that `map` writes",
            ));
        }
        Ok((head, shard, at))
    }

    /// The map the settings lines describe (axes, quantity, base point).
    fn settings(file: &str, head: &[String]) -> Result<MapValues> {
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
        Ok(MapValues {
            surface: value("--surface")?.to_string(),
            about: if about == "defaults" { "" } else { about }.to_string(),
            values: vec![f64::NAN; x.n * y.n],
            outcomes: vec![None; x.n * y.n],
            past: vec![None; x.n * y.n],
            base: (base_of(&x), base_of(&y)),
            x,
            y,
            quantity,
            velocity,
        })
    }

    /// The header, the rows of the CSV `body` (header first), each placed on
    /// the grid, and the axis columns it repeats (see [`MapFile::repeated`]).
    /// A repeated column's cells must hold the axis's value; the header and
    /// the rows' text come back without it.
    fn parse_rows(
        file: &str,
        body: &str,
        header_line: u64,
        map: &MapValues,
    ) -> Result<(String, Vec<MapRecord>, Vec<String>)> {
        let err = |line: u64, m: String| file_error(file, line, m);
        let mut reader = csv::ReaderBuilder::new().from_reader(body.as_bytes());
        let header = reader
            .headers()
            .map_err(|e| err(header_line, format!("cannot read the header: {e}")))?
            .clone();
        let columns = Columns::of(&header, map).map_err(|m| err(header_line, m))?;
        let grid = Grid::new(&map.x, &map.y);
        let mut rows: Vec<MapRecord> = Vec::new();
        let mut starts = Vec::new();
        for record in reader.records() {
            let record = record.map_err(|e| {
                let line = e.position().map_or(0, |p| header_line + p.line() - 1);
                err(line, format!("not a row of this map: {e}"))
            })?;
            let pos = record.position().expect("a read record has a position");
            let line = header_line + pos.line() - 1;
            let row = columns
                .record(&record, &header, map, &grid, line)
                .map_err(|m| err(line, m))?;
            starts.push(pos.byte() as usize);
            rows.push(row);
        }
        if !columns.dropped.is_empty() {
            let repeated = columns
                .dropped
                .iter()
                .map(|&k| header[k].to_string())
                .collect();
            let header = csv_line(&header, &columns.dropped).map_err(|e| err(header_line, e))?;
            return Ok((header.trim_end().to_string(), rows, repeated));
        }
        starts.push(body.len());
        for (k, row) in rows.iter_mut().enumerate() {
            let text = body[starts[k]..starts[k + 1]].trim_end_matches(['\n', '\r']);
            row.text = format!("{text}\n");
        }
        let header = body.lines().next().unwrap_or("").to_string();
        Ok((header, rows, Vec::new()))
    }

    /// The file's values on its grid (NaN where failed or missing).
    pub fn values(&self) -> MapValues {
        let mut grid = self.grid.clone();
        for r in &self.rows {
            grid.set(r.index, r.value, r.outcome, r.past.clone());
        }
        grid
    }

    /// True when the rows are in canonical order (ascending point index).
    pub fn in_order(&self) -> bool {
        self.rows.windows(2).all(|w| w[0].index < w[1].index)
    }

    /// The file with its rows in canonical order (head, shard line and header kept).
    pub fn sorted_bytes(&self) -> Vec<u8> {
        let mut rows: Vec<&MapRecord> = self.rows.iter().collect();
        rows.sort_by_key(|r| r.index);
        self.bytes_of(&rows)
    }

    /// Head, shard line, header and `rows`.
    fn bytes_of(&self, rows: &[&MapRecord]) -> Vec<u8> {
        let shard = self.shard.map(|s| format!("# shard {s}"));
        assemble(self.head.iter().chain(shard.iter()), &self.header, rows)
    }

    /// The points of `shard` missing from this file, after checking that it is
    /// a file of `spec`'s map (`head`, the shard and `header` as this run writes
    /// them) whose rows all belong to the shard, none twice: what `--resume` computes.
    pub fn missing(&self, head: &str, shard: Shard, header: &str) -> Result<Vec<usize>> {
        if self.version != MAP_FILE_VERSION {
            return Err(file_error(
                &self.file,
                self.header_line,
                Message::from(format!(
                    "a map file of version {} (without the validity columns yield_fraction ... past_limits): its rows cannot be continued with rows of version {MAP_FILE_VERSION}; write the map again to another ",
                    self.version
                ))
                .param(Param::Out)
                .then(" (merge and ")
                .param(Param::Plot)
                .then(" still read this file)"),
            ));
        }
        let own: Vec<&str> = head
            .lines()
            .filter(|l| !l.starts_with("# shard "))
            .collect();
        for (k, (mine, theirs)) in own.iter().zip(&self.head).enumerate() {
            if mine != theirs {
                return Err(file_error(
                    &self.file,
                    k as u64 + 1,
                    Message::from(format!(
                        "written with other settings ({}); resume it with the settings it was made with, or write to another ",
                        first_difference(theirs, mine)
                    ))
                    .param(Param::Out),
                ));
            }
        }
        if own.len() != self.head.len() {
            return Err(file_error(
                &self.file,
                1,
                "written with other settings (its comment lines differ)",
            ));
        }
        let theirs = self.shard.unwrap_or(Shard::ALL);
        if theirs != shard {
            return Err(file_error(
                &self.file,
                1,
                match (theirs.n, shard.n) {
                    (1, _) => Message::from(format!(
                        "holds the whole map, not shard {shard} (resume it without "
                    ))
                    .param(Param::Shard)
                    .then(")"),
                    (_, 1) => Message::from(format!(
                        "holds shard {theirs}, not the whole map (resume it with "
                    ))
                    .param(Param::Shard)
                    .then(&format!(" {theirs})")),
                    _ => Message::from(format!(
                        "holds shard {theirs}, not {shard} (resume it with "
                    ))
                    .param(Param::Shard)
                    .then(&format!(" {theirs})")),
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

/// Where a map file's header puts what [`MapFile::parse_rows`] reads.
struct Columns {
    /// the value's column (the quantity's: v_crit, e, contacts, e_1, touchdown ...)
    value: usize,
    /// the column that says the point failed (termination, or error)
    fail: usize,
    /// the outcome's column (quantity e)
    outcome: Option<usize>,
    /// the column of the limits passed (files of version 2 on)
    past: Option<usize>,
    /// (column, axis column it repeats): an axis name past the axes
    repeats: Vec<(usize, usize)>,
    /// the repeating columns, left out of the rows as read
    dropped: Vec<usize>,
}

impl Columns {
    /// The columns of `header`, which must open with the axes of `map`.
    fn of(header: &csv::StringRecord, map: &MapValues) -> std::result::Result<Columns, String> {
        let column = |name: &str| {
            header
                .iter()
                .position(|h| h == name)
                .ok_or_else(|| format!("the header has no column '{name}'"))
        };
        let (x_name, y_name) = (map.x.param.name(), map.y.param.name());
        if header.get(0) != Some(x_name) || header.get(1) != Some(y_name) {
            return Err(format!(
                "the header does not start with {x_name},{y_name} (the axes of the settings line)"
            ));
        }
        let repeats: Vec<(usize, usize)> = (2..header.len())
            .filter_map(|k| match &header[k] {
                h if h == x_name => Some((k, 0)),
                h if h == y_name => Some((k, 1)),
                _ => None,
            })
            .collect();
        let (value, fail, outcome) = match map.quantity {
            Quantity::VCrit => (column("v_crit")?, column("termination")?, None),
            Quantity::E => (column("e")?, column("error")?, Some(column("outcome")?)),
            // the outcome's class needs the contacts too (none: flies from the start)
            Quantity::Contacts | Quantity::Outcome => (
                column("contacts")?,
                column("error")?,
                Some(column("outcome")?),
            ),
            Quantity::E1 => (column("e_1")?, column("error")?, Some(column("outcome")?)),
            // (the column named after the quantity: touchdown, takeoff or hysteresis)
            Quantity::Touchdown | Quantity::Takeoff | Quantity::Hysteresis => {
                (column(&map.quantity.to_string())?, column("error")?, None)
            }
        };
        Ok(Columns {
            value,
            fail,
            outcome,
            past: header.iter().position(|h| h == "past_limits"),
            dropped: repeats.iter().map(|&(k, _)| k).collect(),
            repeats,
        })
    }

    /// The row `record` (at `line`) of map `map` on `grid`. Its text is left
    /// empty where the file's own bytes are kept (no column dropped).
    fn record(
        &self,
        record: &csv::StringRecord,
        header: &csv::StringRecord,
        map: &MapValues,
        grid: &Grid,
        line: u64,
    ) -> std::result::Result<MapRecord, String> {
        let number = |i: usize| record.get(i).and_then(|t| t.parse::<f64>().ok());
        let text_of = |i: usize| one_line(record.get(i).unwrap_or(""));
        let index = match (number(0), number(1)) {
            (Some(x), Some(y)) => grid.index_of(x, y),
            _ => None,
        }
        .ok_or_else(|| {
            format!(
                "{} = {}, {} = {} is not a point of the grid of the settings line",
                map.x.param.name(),
                text_of(0),
                map.y.param.name(),
                text_of(1)
            )
        })?;
        for &(k, axis) in &self.repeats {
            if number(k).is_none() || number(k) != number(axis) {
                return Err(format!(
                    "its column {} repeats axis {} but holds {}, not {}",
                    k + 1,
                    &header[k],
                    text_of(k),
                    text_of(axis)
                ));
            }
        }
        let failed = match map.quantity {
            Quantity::VCrit => &record[self.fail] != "converged",
            _ => !record[self.fail].is_empty(),
        };
        let outcome = match self.outcome {
            Some(c) if !failed => Some(outcome_named(&record[c]).ok_or_else(|| {
                format!(
                    "outcome '{}' is none of rebound, stuck, captured, flies, bouncing",
                    text_of(c)
                )
            })?),
            _ => None,
        };
        let past = match self.past.map(|c| &record[c]) {
            Some(text) if !text.is_empty() => Some(limits_named(text).ok_or_else(|| {
                format!(
                    "past_limits '{}' is not a list of yield, area, summits (or none)",
                    one_line(text)
                )
            })?),
            _ => None,
        };
        Ok(MapRecord {
            line,
            index,
            past,
            value: if failed {
                f64::NAN
            } else {
                number(self.value).unwrap_or(f64::NAN)
            },
            failed,
            outcome,
            text: if self.dropped.is_empty() {
                String::new() // the file's own bytes, cut out by parse_rows
            } else {
                csv_line(record, &self.dropped)?
            },
        })
    }
}

/// Checks that every row belongs to `shard` and appears once (over all files
/// seen so far: `seen`, `first` holds where each point was first seen).
pub(super) fn check_rows(
    file: &str,
    rows: &[MapRecord],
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

/// The fields of `record` but those at `dropped`, as one CSV line (quoted
/// as `map` writes its rows), with its newline.
fn csv_line(record: &csv::StringRecord, dropped: &[usize]) -> std::result::Result<String, String> {
    let kept = record
        .iter()
        .enumerate()
        .filter(|(k, _)| !dropped.contains(k))
        .map(|(_, f)| f);
    let mut w = csv::WriterBuilder::new().from_writer(Vec::new());
    w.write_record(kept).map_err(|e| e.to_string())?;
    let bytes = w.into_inner().map_err(|e| e.to_string())?;
    String::from_utf8(bytes).map_err(|e| e.to_string())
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
pub(super) fn assemble<'a>(
    head: impl Iterator<Item = &'a String>,
    header: &str,
    rows: &[&MapRecord],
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
