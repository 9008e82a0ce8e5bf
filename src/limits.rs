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
/// Longest skill notation read (characters): a quadruple somersault with a figure each and spaces takes 13.
pub const MAX_NOTATION_CHARS: usize = 40;
/// Most quarter somersaults a skill may have: a quadruple somersault, past anything done on a trampoline.
pub const MAX_SKILL_QUARTERS: u32 = 16;
/// Flight times a move may have (s), both ends included: a tenth of a second to ten seconds of flight.
pub const FLIGHT_TIME_RANGE: (f64, f64) = (0.1, 10.0);
/// Most samples of a motion a request may ask for.
pub const MAX_SAMPLES: usize = 100_000;
/// Seconds one solve may run, on the command line and in the page's worker alike: a solve past it ends with the
/// status `time_limit` and the best motion so far (the shipped moves take about a second).
pub const SOLVE_TIME_BUDGET: f64 = 120.0;
/// Most solver iterations one command-line run may ask for (each costs a fraction of a second to a few seconds).
pub const MAX_ITERATIONS: usize = 100_000;
/// Most trials per move and model of the robustness study.
pub const MAX_TRIALS: usize = 1000;
/// Frame rates of a BVH export (frames per second), both ends included.
pub const BVH_FPS_RANGE: (f64, f64) = (1.0, 1000.0);
/// Largest mass of one segment (kg): several times a heavy athlete's trunk, far below where sums overflow.
pub const MAX_SEGMENT_MASS: f64 = 200.0;
/// Largest principal moment of one segment (kg m^2).
pub const MAX_SEGMENT_INERTIA: f64 = 100.0;
/// Largest segment length, hip width or shoulder width (m).
pub const MAX_SEGMENT_LENGTH: f64 = 3.0;
/// Magnitudes gravity may have (m/s^2), both ends included: from below the Moon's (1.62) to ten times the Earth's.
/// It points straight down (-y): the surfaces, the flight's height and the verdict are stated for that.
pub const GRAVITY_RANGE: (f64, f64) = (1.0, 100.0);
/// Largest magnitude of a keyframe's root angle (degrees): twenty turns.
pub const MAX_ROOT_ANGLE_DEG: f64 = 7200.0;
/// Largest magnitude of a keyframe's joint angle (degrees): two turns, beyond any joint's range.
pub const MAX_JOINT_ANGLE_DEG: f64 = 720.0;
/// Largest distance of the take-off centre of mass from the origin (m) and largest take-off speed (m/s).
pub const MAX_TAKEOFF_POSITION: f64 = 100.0;
pub const MAX_TAKEOFF_SPEED: f64 = 50.0;
