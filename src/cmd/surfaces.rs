//! `gwimpact surfaces`: the raw inputs and derived groups of every surface.

use super::flags::{Format, SurfaceSource};
use clap::Args;
use gwimpact::error::Result;
use gwimpact::output::rows::SurfaceRow;
use gwimpact::output::text::surfaces_table;
use gwimpact::output::{csv_bytes, emit};

#[derive(Args)]
pub struct SurfacesArgs {
    #[command(flatten)]
    source: SurfaceSource,
    #[arg(long, value_enum, default_value_t = Format::Table)]
    format: Format,
}

pub fn run(a: SurfacesArgs) -> Result<()> {
    let surfaces = a.source.load()?;
    match a.format {
        Format::Csv => {
            let rows: Vec<SurfaceRow> = surfaces.iter().map(SurfaceRow::new).collect();
            emit(None, &csv_bytes(&rows)?)
        }
        Format::Table => emit(None, surfaces_table(&surfaces).as_bytes()),
    }
}
