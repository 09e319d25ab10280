//! The rows of every CSV the program writes, one serde struct per table.
//!
//! Column names are the field names (renamed where a CSV column is spelled
//! differently). Units: SI unless the name says sigma (h_min, h_final, h).
//! A row of a scene's results is written with the scene beside it, as the
//! tuple `(row, SceneColumns, SolverColumns)` (the csv crate writes a tuple of
//! structs as one record, headers included), so that every file says what it
//! is once it has left its folder.

mod contacts;
mod fit;
mod impact;
mod map;
mod ramp;
mod scene;
mod tables;
mod threshold;
mod touchdown;
mod trace;
mod transitions;

pub use contacts::*;
pub use fit::*;
pub use impact::*;
pub use map::*;
pub use ramp::*;
pub use scene::*;
pub use tables::*;
pub use threshold::*;
pub use touchdown::*;
pub use trace::*;
pub use transitions::*;
