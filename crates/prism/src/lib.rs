//! Exact, robust, fast ray–prism intersection: glyph outlines (segments and cubic Béziers)
//! extruded along a vector, after Kajiya and the early-1990s RTrace text paper.
//!
//! - [`PreparedFigure`]: one glyph outline prepared once (em units, glyph frame), shared by all
//!   instances through `Arc`.
//! - [`Placement`] / [`PrismInstance`]: where a prism sits; axes may be sheared and oblique.
//! - [`PrismInstance::intersect`], [`PrismInstance::intersect_all`],
//!   [`PrismInstance::contains`], [`PrismInstance::normal`].
//! - [`reference`]: the paper's plain method (every element, closed-form roots), for tests and
//!   benchmarks.
//!
//! Frames: world space is scene space. Each instance maps local `(u, v, w)` (glyph em units,
//! depth fraction) to world by an affine map, so a ray keeps its parameter `t` in both frames and
//! every prism is a right prism along local +w.

mod error;
mod fast;
mod figure;
mod hit;
mod instance;
mod placement;
mod ray;
pub mod reference;
mod solve;
mod stats;
#[cfg(test)]
mod test_support;

pub use error::Error;
pub use figure::{PreparedFigure, MAX_FIGURE_COORDINATE, MIN_FIGURE_SIZE};
pub use glam::DVec3;
pub use hit::{Hit, HitPart};
pub use instance::PrismInstance;
pub use placement::{LocalFrame, Placement, MIN_RELATIVE_DET};
pub use ray::{Aabb, Ray};
pub use stats::FastStats;
