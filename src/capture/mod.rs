//! Motion capture in and out: a BVH skeleton retargeted onto our 14 segments, a capture turned into a move, and
//! our motion written as BVH. Above `motion` (it builds moves and reads motions) and below the request layer; the
//! BVH syntax itself is the leaf module [`crate::bvh`].

pub mod problem;
pub mod retarget;
pub mod to_bvh;
pub mod to_move;

pub use problem::CaptureProblem;
pub use retarget::Capture;
