//! The float layout of the view data: the core writes it (`salto::view`), the renderer reads it
//! (`salto_render::scene`) and the page gets it from the renderer's module (`poseFloats`, `shapeFloats`); with it
//! the segments' order and the surroundings' heights, which the core computes with and the renderer draws. One
//! definition, so they cannot drift apart.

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

/// The body's segments in tree order: where each segment's pose and solid lie in the view data. The core names
/// and builds the body by them (`salto::model::segments`); the renderer shapes and colours the figure by them.
pub mod seg {
    pub const ABDOMEN: usize = 0;
    pub const PELVIS: usize = 1;
    pub const THIGH_L: usize = 2;
    pub const SHANK_L: usize = 3;
    pub const FOOT_L: usize = 4;
    pub const THIGH_R: usize = 5;
    pub const SHANK_R: usize = 6;
    pub const FOOT_R: usize = 7;
    pub const THORAX: usize = 8;
    pub const HEAD: usize = 9;
    pub const UPPER_ARM_L: usize = 10;
    pub const FOREARM_L: usize = 11;
    pub const UPPER_ARM_R: usize = 12;
    pub const FOREARM_R: usize = 13;
}

/// Height of the bed, and of the water's surface below the platform (m): what the core's contact checks and the
/// renderer's shadows fall on.
pub const BED_LEVEL: f64 = 0.0;
/// Height of the 5 m platform's top (m), which a dive leaves and the renderer draws.
pub const PLATFORM_TOP: f64 = 5.0;
