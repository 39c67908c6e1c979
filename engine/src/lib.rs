//! The raymap engine: scene model and forward Monte Carlo tracer that saves every ray.
//!
//! - [`scene`]: the TOML scene file, resolved and validated into a [`Scene`] (errors point
//!   at file, line and column);
//! - [`shapes`]: exact analytic surfaces (sphere, convex polyhedra, lens elements, discs,
//!   rectangles, tubes);
//! - [`media`], [`optics`], [`sampling`]: refractive index models, Fresnel/Snell, and
//!   sampling routines with their pdfs;
//! - [`tessellate`]: the surfaces as triangles for pictures, saved in the map;
//! - [`tracer`]: the run: chunks of rays traced in parallel, each from its own random
//!   stream, each part of the ray map written by the thread that traced it;
//! - [`dictionary`]: the scene as the ray map's dictionary and detector results.
//!
//! ```no_run
//! let scene = raymap_engine::Scene::load("examples/prism.toml".as_ref())?;
//! let summary = raymap_engine::trace(&scene, "prism.raymap".as_ref(), &Default::default())?;
//! println!("{} rays traced", summary.rays_traced);
//! # Ok::<(), raymap_engine::Error>(())
//! ```

pub mod asphere;
pub mod coating;
pub mod dictionary;
pub mod error;
pub mod glass;
pub mod grids;
pub mod media;
pub mod mesh;
pub mod optics;
pub mod polarization;
pub mod ray_states;
pub mod rng;
pub mod sampling;
pub mod scatter;
pub mod scene;
pub mod shapes;
pub mod tessellate;
pub mod tracer;

pub use error::{Error, Result};
pub use scene::{ColourMode, Scene};
pub use tracer::{TraceControl, TraceOptions, TraceSummary, trace};
