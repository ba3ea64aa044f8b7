//! Costmap-lite: turns laser scans into obstacle circles (the paper section 3.1) and the `obstacle_layer` node.
//!
//! The core ([`ObstacleLayer`]) has no ROS in it and assumes no laser mount: each scan comes with
//! the laser's and the base's poses in the global frame at its stamp ([`ScanPlacement`]). See
//! [`layer`] for the pipeline and the cover guarantee (every kept scan point lies within the
//! safety radius R of a published circle's centre unless the `max_circles` bound was hit).

#![warn(missing_docs)]

pub mod baseline;
pub mod footprint;
pub mod geometry;
pub mod layer;
#[cfg(feature = "node")]
pub mod node;

pub use footprint::{Footprint, CIRCLE_VERTICES};
pub use geometry::{Circle, Pose2D};
pub use layer::{
    is_no_return, is_return, LayerError, LayerSettings, ObstacleLayer, ObstacleSet, ScanPlacement, ScanStats, ScanView,
    FIRST_SCAN_ID,
};
