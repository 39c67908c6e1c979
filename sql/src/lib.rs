//! SQL over ray maps and the criterion language, on DataFusion.
//!
//! - [`register`]: a map's tables (segments, colours, hits, rays, detector results) and its
//!   scene dictionary (sources, objects, faces, media, surfaces, detectors, wavelengths, runs,
//!   events) in a DataFusion session, with the helpers of [`udf`] and `select_rays`;
//! - [`criteria`]: the criterion tree, its text and JSON forms, name binding, and the
//!   reference evaluator the tests compare against;
//! - [`compile`]: a bound tree as a logical plan that yields ray ids, over the per-ray
//!   evaluator of [`evaluate`] or over DataFusion's joins and aggregates;
//! - [`select`]: [`Selector`], a map opened for queries.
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
pub mod error;
pub mod evaluate;
pub mod register;
pub mod select;
pub mod udf;

pub use criteria::{Criterion, Node, parse};
pub use error::{Error, Result};
pub use register::{CriterionPlan, MapTables, QueryOptions, map_tables};
pub use select::{Selector, parse_any, ray_ids};

pub use datafusion;
