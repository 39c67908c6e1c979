//! A detector's grid from the saved hits of the rays that satisfy a criterion, scaled to the
//! same estimate as the accumulated grid (`raymap detector --where`, the server's detector
//! panel).

use crate::error::{Error, Result};
use crate::select::Selector;
use arrow_array::cast::AsArray;
use arrow_array::types::{Float32Type, UInt16Type, UInt64Type};
use raymap_format::detector::{DetectorGrid, SelectedGrid};

/// The grid of detector `name` from the saved hits of the rays that satisfy `criterion`
/// (text or JSON form).
pub fn selected_grid(selector: &Selector, name: &str, criterion: &str) -> Result<DetectorGrid> {
    // Bound here first: a mistake is reported with its column, not from inside SQL.
    selector.bind(criterion)?;
    let mut grid = SelectedGrid::new(selector.map(), name)?;
    let query = format!(
        "SELECT h.ray_id, h.cell_x, h.cell_y, h.flux FROM hits h \
         JOIN select_rays('{}') s ON h.ray_id = s.ray_id WHERE h.detector = {}",
        criterion.replace('\'', "''"),
        grid.detector_id()
    );
    let plan = selector.sql_plan(&query)?;
    selector.try_for_each_batch(plan, |b| -> Result<()> {
        let ids = b.column(0).as_primitive::<UInt64Type>();
        let cx = b.column(1).as_primitive::<UInt16Type>();
        let cy = b.column(2).as_primitive::<UInt16Type>();
        let flux = b.column(3).as_primitive::<Float32Type>();
        for i in 0..b.num_rows() {
            grid.add(ids.value(i), [cx.value(i), cy.value(i)], flux.value(i))
                .map_err(Error::from)?;
        }
        Ok(())
    })?;
    Ok(grid.finish())
}
