//! The limits every input is held to, in one place: the command line, the worker and the loaders read them from
//! here, and docs/limits.md lists them for users. A value past a limit is refused with a message naming the field,
//! the value and the limit, before anything it would size is allocated.

/// Largest move file read (bytes): a hundred keyframes take about 60 KB.
pub const MAX_MOVE_FILE_BYTES: usize = 1 << 20;
/// Largest parameter-set file read (bytes): fourteen segments take about 3 KB.
pub const MAX_PARAMS_FILE_BYTES: usize = 64 << 10;
/// Largest joint-map file read (bytes).
pub const MAX_MAP_FILE_BYTES: usize = 64 << 10;
/// Largest BVH text read (bytes); the parser bounds joints, frames and values besides.
pub const MAX_BVH_BYTES: usize = 200 << 20;
/// Most keyframes a move may have: far more than any skill needs (the shipped moves have 5 to 13), few enough that
/// one optimiser iteration stays within seconds.
pub const MAX_KEYFRAMES: usize = 100;
/// Flight times a move may have (s), both ends included: a tenth of a second to ten seconds of flight.
pub const FLIGHT_TIME_RANGE: (f64, f64) = (0.1, 10.0);
/// Most samples of a motion a request may ask for.
pub const MAX_SAMPLES: usize = 100_000;
/// Frame rates of a BVH export (frames per second), both ends included.
pub const BVH_FPS_RANGE: (f64, f64) = (1.0, 1000.0);
