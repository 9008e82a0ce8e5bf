//! How many variables and constraints the paper's optimisation model has for a move (DESIGN.md section 5).
//!
//! Variables: for each of the 14 joint curves, 3 per control increment (n + 1 of them with n keyframes: the n + 2
//! control points less the first, which stays where the fit put it, as in Kim-Kim-Shin's q_0); 9 for the root
//! translation: a quadratic polynomial per axis added to the ballistic centre-of-mass path (offsets of take-off
//! position, take-off velocity and a constant acceleration), held within eps1 at the keyframes; the n - 2 interior
//! keyframe times.
//! Constraints: per keyframe 14 joint-rotation bounds and 3 root-translation bounds; one ordering constraint between
//! neighbouring keyframes. This reproduces the paper's Table 1 counts for M1-M6 (its M7 row, 595 variables, is not
//! consistent with its other rows; the rule gives 608).

use crate::model::NSEG;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ProblemSize {
    pub variables: usize,
    pub constraints: usize,
}

/// Root-translation variables: three polynomial coefficients per axis.
pub const ROOT_TRANSLATION_VARIABLES: usize = 9;

/// Size of the paper's model for a move with `keyframes` keyframes (at least 2).
pub fn paper_model_size(keyframes: usize) -> ProblemSize {
    let n = keyframes;
    ProblemSize {
        variables: NSEG * 3 * (n + 1) + ROOT_TRANSLATION_VARIABLES + (n - 2),
        constraints: (NSEG + 3) * n + (n - 1),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_the_papers_table_1_for_m1_to_m6() {
        // (keyframes, variables, constraints) from the paper's Table 1.
        for (n, v, c) in [(5, 264, 89), (7, 350, 125), (8, 393, 143), (9, 436, 161), (11, 522, 197)] {
            assert_eq!(paper_model_size(n), ProblemSize { variables: v, constraints: c });
        }
        assert_eq!(paper_model_size(13).constraints, 233);
    }
}
