//! Keyframes, moves and the assembled motion.

pub mod angles;
pub mod com_path;
pub mod contact;
pub mod grip;
pub mod joint_stops;
pub mod library;
pub mod move_file;
pub mod technique;
pub mod trajectory;

pub use com_path::ComPath;
pub use library::{library_move, move_ids, PAPER_MOVES};
pub use move_file::{too_close, KeyframeSpec, Move, MoveSpec, RootAngles, SkillSpec, Takeoff, MIN_KEYFRAME_GAP};
pub use trajectory::Motion;
