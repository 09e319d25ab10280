//! Rows to columns: the CSV row structs of `gwimpact::output::rows` (or a
//! tuple of them, one row side by side, as the csv crate writes it), read
//! through serde, become Python dicts of scalars (one row) or of numpy arrays
//! (many rows), with the CSV's column names in the CSV's order.
//!
//! Nothing here names a column, so a field added to a row struct appears in
//! Python as it appears in the CSV. Types follow the serde calls:
//!
//! ```text
//! f32/f64                           -> float64        (None -> NaN)
//! integers, bool                    -> int64, bool    (a column with a None -> float64 / object)
//! serialize_str (String, &str)      -> str            (object array; None -> None)
//! collect_str (Sci, Plain numbers)  -> float64 when the text parses as a number, else str
//! a field skipped (skip_serializing_if) -> missing in that row: None
//! ```
//! The `collect_str` rule reads back the numbers the CSV writes in a fixed
//! format (`Sci`, `Plain`: every format round-trips, output/csv.rs), so they
//! keep their exact value; names and outcomes are written with
//! `serialize_str` and stay text whatever they look like.

use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use serde::Serialize;
use serde::ser::{self, Impossible};
use std::fmt::Display;

/// One cell.
#[derive(Debug, Clone, PartialEq)]
pub enum Cell {
    Float(f64),
    Int(i64),
    Bool(bool),
    Str(String),
    None,
}

/// Rows collected column by column, in first-seen column order.
#[derive(Debug, Default)]
pub struct Columns {
    names: Vec<&'static str>,
    cells: Vec<Vec<Cell>>,
    rows: usize,
}

impl Columns {
    /// The columns of `rows`.
    pub fn of<T: Serialize>(rows: &[T]) -> PyResult<Columns> {
        let mut c = Columns::default();
        for r in rows {
            c.push(r)?;
        }
        Ok(c)
    }

    /// Appends one row (a struct); a column it lacks gets `None`; a column it
    /// names twice (with one value) is one column.
    pub fn push<T: Serialize>(&mut self, row: &T) -> PyResult<()> {
        let fields = row
            .serialize(RowSerializer)
            .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.0))?;
        for (name, cell) in fields {
            let i = match self.names.iter().position(|n| *n == name) {
                Some(i) => i,
                None => {
                    self.names.push(name);
                    self.cells.push(vec![Cell::None; self.rows]);
                    self.names.len() - 1
                }
            };
            // A column named twice in one row (a map's axis that is also a
            // scene column, e.g. mass) holds one value: kept once.
            match self.cells[i].get(self.rows) {
                None => self.cells[i].push(cell),
                Some(first) if *first == cell => {}
                Some(_) => {
                    return Err(pyo3::exceptions::PyRuntimeError::new_err(format!(
                        "column '{name}' appears twice in a row with different values"
                    )));
                }
            }
        }
        self.rows += 1;
        for col in &mut self.cells {
            col.resize(self.rows, Cell::None);
        }
        Ok(())
    }

    /// `{column: numpy array}`.
    pub fn to_arrays<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for (name, col) in self.names.iter().zip(&self.cells) {
            d.set_item(name, array(py, col)?)?;
        }
        Ok(d)
    }

    /// `{column: scalar}` of row `i`.
    pub fn to_row<'py>(&self, py: Python<'py>, i: usize) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for (name, col) in self.names.iter().zip(&self.cells) {
            d.set_item(name, scalar(py, &col[i], kind(col))?)?;
        }
        Ok(d)
    }
}

/// The Python type a column becomes.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Kind {
    Float,
    Int,
    Bool,
    Object,
}

fn kind(col: &[Cell]) -> Kind {
    let has = |f: fn(&Cell) -> bool| col.iter().any(f);
    let none = has(|c| matches!(c, Cell::None));
    if has(|c| matches!(c, Cell::Str(_))) {
        Kind::Object
    } else if has(|c| matches!(c, Cell::Float(_))) || (none && has(|c| matches!(c, Cell::Int(_)))) {
        Kind::Float
    } else if has(|c| matches!(c, Cell::Int(_))) {
        Kind::Int
    } else if has(|c| matches!(c, Cell::Bool(_))) {
        if none { Kind::Object } else { Kind::Bool }
    } else {
        Kind::Float // empty, or None only (an optional number never set)
    }
}

fn array<'py>(py: Python<'py>, col: &[Cell]) -> PyResult<Bound<'py, PyAny>> {
    let k = kind(col);
    Ok(match k {
        Kind::Float => PyArray1::from_iter(py, col.iter().map(float)).into_any(),
        Kind::Int => PyArray1::from_iter(py, col.iter().map(|c| float_or_int(c).1)).into_any(),
        Kind::Bool => {
            PyArray1::from_iter(py, col.iter().map(|c| matches!(c, Cell::Bool(true)))).into_any()
        }
        Kind::Object => {
            let items = col
                .iter()
                .map(|c| scalar(py, c, k).map(Bound::unbind))
                .collect::<PyResult<Vec<_>>>()?;
            PyArray1::from_vec(py, items).into_any()
        }
    })
}

fn float(c: &Cell) -> f64 {
    float_or_int(c).0
}

fn float_or_int(c: &Cell) -> (f64, i64) {
    match c {
        Cell::Float(x) => (*x, *x as i64),
        Cell::Int(i) => (*i as f64, *i),
        Cell::Bool(b) => (f64::from(u8::from(*b)), i64::from(*b)),
        Cell::Str(_) | Cell::None => (f64::NAN, 0),
    }
}

fn scalar<'py>(py: Python<'py>, c: &Cell, k: Kind) -> PyResult<Bound<'py, PyAny>> {
    Ok(match (c, k) {
        (Cell::None, Kind::Object) => py.None().into_bound(py),
        (Cell::Str(s), _) => s.into_pyobject(py)?.into_any(),
        (Cell::Bool(b), Kind::Bool | Kind::Object) => b.into_pyobject(py)?.to_owned().into_any(),
        (Cell::Int(i), Kind::Int | Kind::Object) => i.into_pyobject(py)?.into_any(),
        (c, _) => float(c).into_pyobject(py)?.into_any(),
    })
}

/// The error of a row that is not a flat struct of scalars.
#[derive(Debug)]
pub struct NotARow(String);

impl Display for NotARow {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for NotARow {}

impl ser::Error for NotARow {
    fn custom<T: Display>(msg: T) -> Self {
        NotARow(msg.to_string())
    }
}

fn unsupported<T>(what: &str) -> Result<T, NotARow> {
    Err(NotARow(format!(
        "a CSV row holds only scalars, not {what} (python/src/columns.rs)"
    )))
}

/// Serializes one struct into (field, cell) pairs.
struct RowSerializer;

/// The fields of the struct being serialized.
struct Fields(Vec<(&'static str, Cell)>);

impl ser::SerializeTuple for Fields {
    type Ok = Vec<(&'static str, Cell)>;
    type Error = NotARow;

    fn serialize_element<T: ?Sized + Serialize>(&mut self, part: &T) -> Result<(), NotARow> {
        self.0.extend(part.serialize(RowSerializer)?);
        Ok(())
    }

    fn end(self) -> Result<Self::Ok, NotARow> {
        Ok(self.0)
    }
}

impl ser::SerializeStruct for Fields {
    type Ok = Vec<(&'static str, Cell)>;
    type Error = NotARow;

    fn serialize_field<T: ?Sized + Serialize>(
        &mut self,
        key: &'static str,
        value: &T,
    ) -> Result<(), NotARow> {
        self.0.push((key, value.serialize(CellSerializer)?));
        Ok(())
    }

    fn end(self) -> Result<Self::Ok, NotARow> {
        Ok(self.0)
    }
}

/// Everything but a struct is refused by [`RowSerializer`].
macro_rules! refuse {
    ($($method:ident($($arg:ty),*) -> $ret:ty, $what:literal;)*) => {
        $(fn $method(self, $(_: $arg),*) -> Result<$ret, NotARow> {
            unsupported($what)
        })*
    };
}

impl ser::Serializer for RowSerializer {
    type Ok = Vec<(&'static str, Cell)>;
    type Error = NotARow;
    type SerializeSeq = Impossible<Self::Ok, NotARow>;
    type SerializeTuple = Fields;
    type SerializeTupleStruct = Impossible<Self::Ok, NotARow>;
    type SerializeTupleVariant = Impossible<Self::Ok, NotARow>;
    type SerializeMap = Impossible<Self::Ok, NotARow>;
    type SerializeStruct = Fields;
    type SerializeStructVariant = Impossible<Self::Ok, NotARow>;

    fn serialize_struct(self, _: &'static str, len: usize) -> Result<Fields, NotARow> {
        Ok(Fields(Vec::with_capacity(len)))
    }

    /// A tuple of structs is one row, their fields side by side (as the csv
    /// crate writes `(ImpactRow, SceneColumns, SolverColumns)`).
    fn serialize_tuple(self, _: usize) -> Result<Fields, NotARow> {
        Ok(Fields(Vec::new()))
    }

    refuse! {
        serialize_bool(bool) -> Self::Ok, "a bare value";
        serialize_i8(i8) -> Self::Ok, "a bare value";
        serialize_i16(i16) -> Self::Ok, "a bare value";
        serialize_i32(i32) -> Self::Ok, "a bare value";
        serialize_i64(i64) -> Self::Ok, "a bare value";
        serialize_u8(u8) -> Self::Ok, "a bare value";
        serialize_u16(u16) -> Self::Ok, "a bare value";
        serialize_u32(u32) -> Self::Ok, "a bare value";
        serialize_u64(u64) -> Self::Ok, "a bare value";
        serialize_f32(f32) -> Self::Ok, "a bare value";
        serialize_f64(f64) -> Self::Ok, "a bare value";
        serialize_char(char) -> Self::Ok, "a bare value";
        serialize_str(&str) -> Self::Ok, "a bare value";
        serialize_bytes(&[u8]) -> Self::Ok, "bytes";
        serialize_none() -> Self::Ok, "a bare value";
        serialize_unit() -> Self::Ok, "a unit";
        serialize_unit_struct(&'static str) -> Self::Ok, "a unit struct";
        serialize_unit_variant(&'static str, u32, &'static str) -> Self::Ok, "an enum";
        serialize_seq(Option<usize>) -> Self::SerializeSeq, "a sequence";
        serialize_tuple_struct(&'static str, usize) -> Self::SerializeTupleStruct, "a tuple struct";
        serialize_tuple_variant(&'static str, u32, &'static str, usize) -> Self::SerializeTupleVariant, "an enum";
        serialize_map(Option<usize>) -> Self::SerializeMap, "a map";
        serialize_struct_variant(&'static str, u32, &'static str, usize) -> Self::SerializeStructVariant, "an enum";
    }

    fn serialize_some<T: ?Sized + Serialize>(self, v: &T) -> Result<Self::Ok, NotARow> {
        v.serialize(self)
    }

    fn serialize_newtype_struct<T: ?Sized + Serialize>(
        self,
        _: &'static str,
        v: &T,
    ) -> Result<Self::Ok, NotARow> {
        v.serialize(self)
    }

    fn serialize_newtype_variant<T: ?Sized + Serialize>(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: &T,
    ) -> Result<Self::Ok, NotARow> {
        unsupported("an enum")
    }
}

/// Serializes one field's value into a [`Cell`].
struct CellSerializer;

impl ser::Serializer for CellSerializer {
    type Ok = Cell;
    type Error = NotARow;
    type SerializeSeq = Impossible<Cell, NotARow>;
    type SerializeTuple = Impossible<Cell, NotARow>;
    type SerializeTupleStruct = Impossible<Cell, NotARow>;
    type SerializeTupleVariant = Impossible<Cell, NotARow>;
    type SerializeMap = Impossible<Cell, NotARow>;
    type SerializeStruct = Impossible<Cell, NotARow>;
    type SerializeStructVariant = Impossible<Cell, NotARow>;

    fn serialize_bool(self, v: bool) -> Result<Cell, NotARow> {
        Ok(Cell::Bool(v))
    }
    fn serialize_i8(self, v: i8) -> Result<Cell, NotARow> {
        Ok(Cell::Int(v.into()))
    }
    fn serialize_i16(self, v: i16) -> Result<Cell, NotARow> {
        Ok(Cell::Int(v.into()))
    }
    fn serialize_i32(self, v: i32) -> Result<Cell, NotARow> {
        Ok(Cell::Int(v.into()))
    }
    fn serialize_i64(self, v: i64) -> Result<Cell, NotARow> {
        Ok(Cell::Int(v))
    }
    fn serialize_u8(self, v: u8) -> Result<Cell, NotARow> {
        Ok(Cell::Int(v.into()))
    }
    fn serialize_u16(self, v: u16) -> Result<Cell, NotARow> {
        Ok(Cell::Int(v.into()))
    }
    fn serialize_u32(self, v: u32) -> Result<Cell, NotARow> {
        Ok(Cell::Int(v.into()))
    }
    fn serialize_u64(self, v: u64) -> Result<Cell, NotARow> {
        // counters; one past i64 would be 9e18 evaluations
        Ok(i64::try_from(v).map_or(Cell::Float(v as f64), Cell::Int))
    }
    fn serialize_f32(self, v: f32) -> Result<Cell, NotARow> {
        Ok(Cell::Float(v.into()))
    }
    fn serialize_f64(self, v: f64) -> Result<Cell, NotARow> {
        Ok(Cell::Float(v))
    }
    fn serialize_char(self, v: char) -> Result<Cell, NotARow> {
        Ok(Cell::Str(v.to_string()))
    }
    fn serialize_str(self, v: &str) -> Result<Cell, NotARow> {
        Ok(Cell::Str(v.to_string()))
    }
    fn collect_str<T: ?Sized + Display>(self, v: &T) -> Result<Cell, NotARow> {
        let text = v.to_string();
        Ok(match text.parse::<f64>() {
            Ok(x) => Cell::Float(x),
            Err(_) => Cell::Str(text),
        })
    }
    fn serialize_none(self) -> Result<Cell, NotARow> {
        Ok(Cell::None)
    }
    fn serialize_some<T: ?Sized + Serialize>(self, v: &T) -> Result<Cell, NotARow> {
        v.serialize(self)
    }
    fn serialize_unit(self) -> Result<Cell, NotARow> {
        Ok(Cell::None)
    }
    fn serialize_unit_struct(self, _: &'static str) -> Result<Cell, NotARow> {
        Ok(Cell::None)
    }
    fn serialize_unit_variant(
        self,
        _: &'static str,
        _: u32,
        variant: &'static str,
    ) -> Result<Cell, NotARow> {
        Ok(Cell::Str(variant.to_string()))
    }
    fn serialize_newtype_struct<T: ?Sized + Serialize>(
        self,
        _: &'static str,
        v: &T,
    ) -> Result<Cell, NotARow> {
        v.serialize(self)
    }

    refuse! {
        serialize_bytes(&[u8]) -> Cell, "bytes";
        serialize_seq(Option<usize>) -> Self::SerializeSeq, "a sequence";
        serialize_tuple(usize) -> Self::SerializeTuple, "a tuple";
        serialize_tuple_struct(&'static str, usize) -> Self::SerializeTupleStruct, "a tuple struct";
        serialize_tuple_variant(&'static str, u32, &'static str, usize) -> Self::SerializeTupleVariant, "an enum";
        serialize_map(Option<usize>) -> Self::SerializeMap, "a map";
        serialize_struct(&'static str, usize) -> Self::SerializeStruct, "a nested struct";
        serialize_struct_variant(&'static str, u32, &'static str, usize) -> Self::SerializeStructVariant, "an enum";
    }

    fn serialize_newtype_variant<T: ?Sized + Serialize>(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: &T,
    ) -> Result<Cell, NotARow> {
        unsupported("an enum with data")
    }
}
