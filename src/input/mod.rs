//! Reading what the user gives: surfaces and scenes tables, into the types of
//! `model` (Surface) and `studies` (SceneRow of the main job).
//!
//! ```text
//! surfaces.csv (name, eta, R, sigma, gamma, K, Y, eps, t)  -> Vec<Surface>     surfaces.rs
//! scenes.csv (one main-job scene per row)                  -> Vec<SceneRow>    scenes.rs
//! both read by one strict CSV reader (line numbers, cell errors)               csv_table.rs
//! ```

pub mod csv_table;
pub mod scenes;
pub mod surfaces;

pub use scenes::{BUILTIN_SCENES, parse_scenes};
pub use surfaces::{builtin_surfaces, load_surfaces, parse_surfaces};
