//! Keyframes, moves and the assembled motion.

pub mod angles;
pub mod ballistic;
pub mod library;
pub mod move_file;
pub mod trajectory;

pub use ballistic::Ballistic;
pub use library::{library_move, move_ids};
pub use move_file::{Move, MoveSpec};
pub use trajectory::Motion;
