//! The body model: segment tree, anthropometric data, parameter sets and the derived body description.

pub mod anthropometry;
pub mod body;
pub mod capacity;
pub mod params;
pub mod segments;
pub mod solids;

pub use body::Body;
pub use params::{ParamError, ParameterSet, SegmentParams, PRESETS};
pub use segments::{joint_index, segment_index, JOINT_NAMES, NSEG, PARENT, ROOT, SEGMENT_NAMES};
