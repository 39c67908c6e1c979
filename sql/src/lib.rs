//! SQL over ray maps and the criterion language, on DataFusion.
//!
//! - [`criteria`]: the criterion tree, its text and JSON forms, name binding, and the
//!   reference evaluator the tests compare against;
//! - [`tables`]: the query options and the providers of a map's ray tables that criteria
//!   compile against;
//! - [`leaves`]: a leaf as tests on those tables (which input decides it, its row test);
//! - [`evaluate`]: the per-ray evaluator, one operator that decides the tree ray by ray;
//! - [`compile`]: a bound tree as a logical plan that yields ray ids, over the per-ray
//!   evaluator or over DataFusion's joins and aggregates;
//! - [`select_rays`]: the `select_rays('criterion')` table function for SQL;
//! - [`register`]: a map's tables (segments, colours, hits, rays, detector results) and its
//!   scene dictionary (sources, objects, faces, media, surfaces, detectors, wavelengths, runs,
//!   events) in a DataFusion session, with the helpers of [`udf`] and `select_rays`;
//! - [`select`]: [`Selector`], a map opened for queries;
//! - [`on_paths`]: a criterion's count and flux from the path index alone, where it decides
//!   the whole tree;
//! - [`rays`]: the selected rays rebuilt in id order; [`paths`]: their light paths, ranked;
//!   [`detector`]: a detector's grid from the saved hits of a selection.
//!
//! Each module uses only those above it in this list (and [`udf`], [`error`]); a test in
//! `tests/e2e/layers.rs` keeps the modules of every crate free of circles.
//!
//! ```no_run
//! # fn main() -> Result<(), raymap_sql::Error> {
//! let map = raymap_format::RayMap::open("lens.raymap")?;
//! let selector = raymap_sql::Selector::new(map, Default::default())?;
//! let node = selector.bind("refraction(lens1) >= 2 and not detected(sensor)")?;
//! let ids = selector.select(&node, Some(1000))?;
//! # let _ = ids; Ok(()) }
//! ```

pub mod compile;
pub mod criteria;
pub mod detector;
pub mod error;
pub mod evaluate;
pub mod leaves;
pub mod on_paths;
pub mod paths;
pub mod rays;
pub mod register;
pub mod sample;
pub mod select;
pub mod select_rays;
pub mod tables;
pub mod udf;

pub use criteria::{Criterion, Node, parse, parse_any};
pub use error::{Error, Result};
pub use select::{Selector, ray_ids};
pub use tables::{CriterionPlan, MapTables, QueryOptions, map_tables};

pub use datafusion;
