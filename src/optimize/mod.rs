//! The optimisation models. This part: the size of the paper's model (the solver comes next).

pub mod size;

pub use size::{paper_model_size, ProblemSize};
