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
//!
//! Memory: a column is stored by the type its cells have had so far (8 bytes
//! a number, 1 a flag, 4 a text: an index into the column's distinct texts),
//! and becomes a numpy array without a copy (numbers, flags) or an object
//! array of one Python str per distinct text. A 10^6-row sweep holds ~300 MB
//! (37 columns), not 32 bytes a cell plus a String per text cell. Only a
//! column whose cells change type (no row struct has one) keeps every cell.

use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyString};
use serde::Serialize;
use serde::ser::{self, Impossible};
use std::collections::HashMap;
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
    columns: Vec<Column>,
    rows: usize,
}

impl Columns {
    /// The columns of `rows`.
    pub fn of<T: Serialize>(rows: &[T]) -> PyResult<Columns> {
        let mut c = Columns::default();
        for r in rows {
            c.push(r).map_err(NotARow::into_py)?;
        }
        Ok(c)
    }

    /// Appends one row (a struct, or a tuple of them); a column it lacks gets
    /// `None`. A row naming a column twice is refused (a bug in a row struct).
    pub fn push<T: Serialize>(&mut self, row: &T) -> Result<(), NotARow> {
        let fields = row.serialize(RowSerializer)?;
        for (k, (name, cell)) in fields.into_iter().enumerate() {
            // rows of one struct name their columns in one order: try the k-th first
            let i = match self.names.get(k) {
                Some(n) if *n == name => k,
                _ => match self.names.iter().position(|n| *n == name) {
                    Some(i) => i,
                    None => {
                        self.names.push(name);
                        self.columns.push(Column::default());
                        self.names.len() - 1
                    }
                },
            };
            let column = &mut self.columns[i];
            if column.len > self.rows {
                return Err(NotARow(format!("column '{name}' appears twice in a row")));
            }
            column.pad(self.rows);
            column.push(cell);
        }
        self.rows += 1;
        Ok(())
    }

    /// `{column: numpy array}`, each column's memory handed over (or freed) in turn.
    pub fn into_arrays(self, py: Python<'_>) -> PyResult<Bound<'_, PyDict>> {
        let d = PyDict::new(py);
        for (name, mut column) in self.names.into_iter().zip(self.columns) {
            column.pad(self.rows);
            d.set_item(name, column.into_array(py)?)?;
        }
        Ok(d)
    }

    /// `{column: scalar}` of row `i`.
    pub fn to_row<'py>(&self, py: Python<'py>, i: usize) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for (name, column) in self.names.iter().zip(&self.columns) {
            let k = column.kind(self.rows);
            d.set_item(name, scalar(py, &column.cell(i), k)?)?;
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

/// One column: its first `len` cells, stored by their type.
#[derive(Debug, Default)]
struct Column {
    store: Store,
    /// the rows whose cell is None, in a typed store (which holds a placeholder there)
    nones: Vec<usize>,
    len: usize,
}

/// A column's values: one type of cell (and Nones), or any cells.
#[derive(Debug, Default)]
enum Store {
    /// every cell None
    #[default]
    Unset,
    Float(Vec<f64>),
    Int(Vec<i64>),
    Bool(Vec<bool>),
    /// indices into the column's distinct texts ([`NO_TEXT`] for a None)
    Text {
        ids: Vec<usize>,
        texts: Vec<String>,
        index: HashMap<String, usize>,
    },
    /// cells of several types
    Mixed(Vec<Cell>),
}

impl Column {
    /// Fills the rows before `rows` that this column has no cell for with None.
    fn pad(&mut self, rows: usize) {
        while self.len < rows {
            self.push(Cell::None);
        }
    }

    fn push(&mut self, cell: Cell) {
        let at = self.len;
        self.len += 1;
        match (&mut self.store, cell) {
            (_, Cell::None) => self.push_none(at),
            (Store::Mixed(cells), c) => cells.push(c),
            (Store::Float(v), Cell::Float(x)) => v.push(x),
            (Store::Int(v), Cell::Int(x)) => v.push(x),
            (Store::Bool(v), Cell::Bool(x)) => v.push(x),
            (Store::Text { ids, texts, index }, Cell::Str(s)) => ids.push(intern(texts, index, s)),
            (Store::Unset, c) => {
                // the rows so far were None: a typed store with placeholders there
                self.nones = (0..at).collect();
                self.store = typed(at, c);
            }
            (_, c) => {
                // a cell of another type: every cell from now on
                let mut cells: Vec<Cell> = (0..at).map(|i| self.cell(i)).collect();
                cells.push(c);
                self.store = Store::Mixed(cells);
                self.nones = Vec::new();
            }
        }
    }

    /// A None at row `at`: nothing in an unset column, a placeholder elsewhere.
    fn push_none(&mut self, at: usize) {
        match &mut self.store {
            Store::Unset => return,
            Store::Mixed(cells) => return cells.push(Cell::None),
            Store::Float(v) => v.push(f64::NAN),
            Store::Int(v) => v.push(0),
            Store::Bool(v) => v.push(false),
            Store::Text { ids, .. } => ids.push(NO_TEXT),
        }
        self.nones.push(at);
    }

    /// Cell `i` as it was pushed (None past the last one).
    fn cell(&self, i: usize) -> Cell {
        if i >= self.len || self.nones.binary_search(&i).is_ok() {
            return Cell::None;
        }
        match &self.store {
            Store::Unset => Cell::None,
            Store::Float(v) => Cell::Float(v[i]),
            Store::Int(v) => Cell::Int(v[i]),
            Store::Bool(v) => Cell::Bool(v[i]),
            Store::Text { ids, texts, .. } => Cell::Str(texts[ids[i]].clone()),
            Store::Mixed(cells) => cells[i].clone(),
        }
    }

    /// The column's type, as its cells decide: any text makes it object; a
    /// float, or an integer beside a None, float64; then int64; flags are
    /// bool, object beside a None; a column of Nones is float64 (NaN).
    fn kind(&self, rows: usize) -> Kind {
        let none = !self.nones.is_empty() || self.len < rows;
        match &self.store {
            Store::Unset | Store::Float(_) => Kind::Float,
            Store::Int(_) if none => Kind::Float,
            Store::Int(_) => Kind::Int,
            Store::Bool(_) if none => Kind::Object,
            Store::Bool(_) => Kind::Bool,
            Store::Text { .. } => Kind::Object,
            Store::Mixed(cells) => mixed_kind(cells),
        }
    }

    /// The column as a numpy array (after `pad` to the row count).
    fn into_array(self, py: Python<'_>) -> PyResult<Bound<'_, PyAny>> {
        let k = self.kind(self.len);
        let nones = self.nones;
        Ok(match (self.store, k) {
            (Store::Unset, _) => PyArray1::from_vec(py, vec![f64::NAN; self.len]).into_any(),
            (Store::Float(v), _) => PyArray1::from_vec(py, v).into_any(),
            (Store::Int(v), Kind::Int) => PyArray1::from_vec(py, v).into_any(),
            (Store::Int(v), _) => {
                let mut x: Vec<f64> = v.into_iter().map(|i| i as f64).collect();
                for i in nones {
                    x[i] = f64::NAN;
                }
                PyArray1::from_vec(py, x).into_any()
            }
            (Store::Bool(v), Kind::Bool) => PyArray1::from_vec(py, v).into_any(),
            (Store::Bool(v), _) => {
                let flag = |b: bool| PyBool::new(py, b).to_owned().into_any().unbind();
                let mut items: Vec<Py<PyAny>> = v.into_iter().map(flag).collect();
                for i in nones {
                    items[i] = py.None();
                }
                PyArray1::from_vec(py, items).into_any()
            }
            (Store::Text { ids, texts, .. }, _) => {
                let strs: Vec<Py<PyAny>> = texts
                    .iter()
                    .map(|s| PyString::new(py, s).into_any().unbind())
                    .collect();
                let items: Vec<Py<PyAny>> = ids
                    .into_iter()
                    .map(|id| match strs.get(id) {
                        Some(s) => s.clone_ref(py),
                        None => py.None(), // NO_TEXT
                    })
                    .collect();
                PyArray1::from_vec(py, items).into_any()
            }
            (Store::Mixed(cells), k) => mixed_array(py, &cells, k)?,
        })
    }
}

/// The text index of a None cell in a text column.
const NO_TEXT: usize = usize::MAX;

/// The store of a column whose first `at` cells are None and whose next is `c`.
fn typed(at: usize, c: Cell) -> Store {
    fn with<T: Clone>(placeholder: T, at: usize, x: T) -> Vec<T> {
        let mut v = vec![placeholder; at];
        v.push(x);
        v
    }
    match c {
        Cell::None => Store::Unset,
        Cell::Float(x) => Store::Float(with(f64::NAN, at, x)),
        Cell::Int(x) => Store::Int(with(0, at, x)),
        Cell::Bool(x) => Store::Bool(with(false, at, x)),
        Cell::Str(s) => {
            let (mut texts, mut index) = (Vec::new(), HashMap::new());
            let id = intern(&mut texts, &mut index, s);
            Store::Text {
                ids: with(NO_TEXT, at, id),
                texts,
                index,
            }
        }
    }
}

/// The index of text `s` among a column's distinct `texts`, added if new.
fn intern(texts: &mut Vec<String>, index: &mut HashMap<String, usize>, s: String) -> usize {
    if let Some(&id) = index.get(&s) {
        return id;
    }
    texts.push(s.clone());
    index.insert(s, texts.len() - 1);
    texts.len() - 1
}

/// The type of a column of cells of several types (see [`Column::kind`]).
fn mixed_kind(col: &[Cell]) -> Kind {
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
        Kind::Float
    }
}

fn mixed_array<'py>(py: Python<'py>, col: &[Cell], k: Kind) -> PyResult<Bound<'py, PyAny>> {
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

impl NotARow {
    /// As the RuntimeError of a bug in a row struct.
    pub fn into_py(self) -> PyErr {
        pyo3::exceptions::PyRuntimeError::new_err(self.0)
    }
}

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

#[cfg(test)]
mod tests {
    use super::*;

    /// A column of `cells` pushed in order.
    fn column(cells: &[Cell]) -> Column {
        let mut c = Column::default();
        for x in cells {
            c.push(x.clone());
        }
        c
    }

    /// The kinds of the dtype rules, from the typed stores and from cells
    /// (the rules the stores must follow), and every cell read back as pushed.
    #[test]
    fn typed_stores_keep_every_cell_and_the_dtype_rules_of_plain_cells() {
        use Cell::*;
        let cases: Vec<Vec<Cell>> = vec![
            vec![Float(1.5), Float(f64::NAN), None, Float(2.0)],
            vec![Int(3), Int(-4)],
            vec![None, Int(3), None],
            vec![Bool(true), Bool(false)],
            vec![Bool(true), None],
            vec![
                None,
                Str("a".into()),
                Str("b".into()),
                None,
                Str("a".into()),
            ],
            vec![None, None],
            vec![],
            // type changes: every cell kept, the plain-cell rules apply
            vec![Int(1), Float(2.5)],
            vec![None, Float(1.0), Str("x".into()), None],
            vec![Bool(true), Int(2)],
            vec![Str("a".into()), Int(1), None, Bool(false)],
        ];
        for cells in &cases {
            let c = column(cells);
            assert_eq!(c.kind(cells.len()), mixed_kind(cells), "{cells:?}");
            for (i, want) in cells.iter().enumerate() {
                let got = c.cell(i);
                let same = match (&got, want) {
                    (Float(a), Float(b)) => a.to_bits() == b.to_bits(),
                    _ => got == *want,
                };
                assert!(same, "{cells:?}[{i}]: {got:?}");
            }
            assert_eq!(c.cell(cells.len()), None); // past the end: a row without it
        }
        // one stored text per distinct text
        let c = column(&cases[5]);
        assert!(matches!(&c.store, Store::Text { texts, .. } if texts.len() == 2));
        // a column shorter than the rows has Nones: int64 becomes float64
        assert_eq!(column(&[Int(1)]).kind(2), Kind::Float);
    }
}
