//! The float layout of the view data: the core writes it (`salto::view`), the renderer reads it
//! (`salto_render::scene`) and the page gets it from the renderer's module (`poseFloats`, `shapeFloats`). One
//! definition, so the three cannot drift apart.

#![no_std]

/// Floats per segment pose: the world position of the segment frame's origin, then its world orientation.
pub const POSE_FLOATS: usize = 7;
/// Where a pose's origin (x, y, z) starts.
pub const POSE_ORIGIN: usize = 0;
/// Where a pose's orientation quaternion `[w, x, y, z]` starts.
pub const POSE_ROTATION: usize = 3;
/// Floats per segment solid: the ellipsoid's centre in the segment frame, then its three semi-axes (x, y, z).
pub const SHAPE_FLOATS: usize = 6;
/// Where a solid's semi-axes start.
pub const SHAPE_AXES: usize = 3;
