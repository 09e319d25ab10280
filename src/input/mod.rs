//! Reading what the user gives: surfaces and scenes tables, into `Surface`s
//! and the main job's `SceneRecord`s (a scene's options and its sweep).
//!
//! ```text
//! surfaces.csv (name, eta, R, sigma, gamma, K, Y, eps, t)  -> Vec<Surface>     surfaces.rs
//! scenes.csv (one main-job scene per row)                  -> Vec<SceneRecord>    scenes.rs
//! both read by one strict CSV reader (line numbers, cell errors)               csv_table.rs
//! ```

pub mod csv_table;
pub mod scenes;
pub mod surfaces;

pub use scenes::{BUILTIN_SCENES, parse_scenes};
pub use surfaces::{builtin_surfaces, load_surfaces, parse_surfaces};
