//! gwimpact: time-domain impact dynamics of a slider on an adhesive rough surface.
pub mod error;
pub mod exact;
pub mod force;
pub mod gw;
pub mod hermite;
pub mod impact;
pub mod output;
pub mod quadrature;
pub mod quasi_static;
pub mod report;
pub mod scene;
pub mod simulate;
pub mod surface;
pub mod table;
pub mod table_csv;
pub mod validity;
