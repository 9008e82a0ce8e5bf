//! The optimisation models and their solver.

pub mod classic_model;
pub mod flight_derivatives;
pub mod free_flight;
pub mod least_squares;
pub mod local;
pub mod paper_model;
pub mod paper_table;
pub mod physical_model;
pub mod physical_problem;
pub mod robustness;
pub mod run;
pub mod size;
pub mod sqp;
pub mod state;
pub mod strength_terms;

pub use paper_model::PaperModel;
pub use size::{paper_model_size, ProblemSize};
pub use state::{Layout, MotionState};
