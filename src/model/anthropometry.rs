//! Anthropometric source data: the paper's Table 2 and de Leva's adjusted Zatsiorsky-Seluyanov tables.
//!
//! Sources
//! - [Paper] Table 2 of the method's paper (Journal of Software 19(12), 2008): mass and principal moments of the
//!   pelvis, thigh, shank, foot, abdomen, thorax, upper arm and forearm (hand included) of a 1.7 m, 66 kg body.
//! - [deLeva] P. de Leva, "Adjustments to Zatsiorsky-Seluyanov's segment inertia parameters", J. Biomech. 29(9),
//!   1223-1230, 1996, Tables 1 and 4, male column (stature 1741 mm, mass 73.0 kg): the head row missing from the
//!   paper (mass 6.94 % of body mass, vertex to C7, centre of mass 50.02 % from the vertex, radii of gyration
//!   30.3 / 31.5 / 26.1 % of the length about the anteroposterior / mediolateral / longitudinal axes), and every
//!   segment length and centre-of-mass position. Lengths are scaled by 1.70 / 1.741 to the paper's stature.
//! - [Est] Our own estimates where neither source gives a value (joint widths, the foot's shape); marked as such.

use super::segments::{seg, NSEG};

/// Stature (m) of the paper's body, to which de Leva's lengths are scaled.
pub const STATURE: f64 = 1.70;
/// Body mass (kg) the paper states; its Table 2 rows sum to 65.5 kg without the head.
pub const PAPER_BODY_MASS: f64 = 66.0;
/// [deLeva] stature of the male sample (m).
const DE_LEVA_STATURE: f64 = 1.741;
/// Factor from de Leva's lengths to ours.
pub const LENGTH_SCALE: f64 = STATURE / DE_LEVA_STATURE;

/// [deLeva] head: mass fraction, radii of gyration (fraction of length) about x (mediolateral), y (longitudinal),
/// z (anteroposterior).
const HEAD_MASS_FRACTION: f64 = 0.0694;
const HEAD_RADII: [f64; 3] = [0.315, 0.261, 0.303];

/// [deLeva] segment lengths (m) of the male sample, before scaling.
const DE_LEVA_LENGTH: [(usize, f64); 9] = [
    (seg::ABDOMEN, 0.2155), // middle trunk, xiphoid to omphalion
    (seg::PELVIS, 0.1457),  // lower trunk, omphalion to mid hip joint centres
    (seg::THIGH_L, 0.4222), // hip to knee joint centre
    (seg::SHANK_L, 0.4340), // knee joint centre to lateral malleolus
    (seg::FOOT_L, 0.2581),  // heel to tip of the longest toe
    (seg::THORAX, 0.1707),  // upper trunk, suprasternale to xiphoid
    (seg::HEAD, 0.2429),    // vertex to C7
    (seg::UPPER_ARM_L, 0.2817),
    (seg::FOREARM_L, 0.2689 + 0.0862), // forearm (elbow to wrist) plus hand (wrist to 3rd metacarpale)
];

/// [deLeva] forearm and hand, to combine them into the paper's "forearm (hand included)".
const FOREARM_LENGTH: f64 = 0.2689;
const FOREARM_MASS_FRACTION: f64 = 0.0162;
const FOREARM_COM_FRACTION: f64 = 0.4574;
const HAND_LENGTH: f64 = 0.0862;
const HAND_MASS_FRACTION: f64 = 0.0061;
const HAND_COM_FRACTION: f64 = 0.7900;

/// [Est] distance between the hip joint centres and between the shoulder joint centres (m), adult male of 1.70 m.
pub const HIP_WIDTH: f64 = 0.17;
pub const SHOULDER_WIDTH: f64 = 0.36;

/// [Est] foot shape, as fractions of the foot's length: how far the heel lies behind the ankle joint, and how far
/// the sole lies below it.
pub const FOOT_HEEL_BEHIND_ANKLE: f64 = 0.22;
pub const FOOT_SOLE_BELOW_ANKLE: f64 = 0.27;

/// [Paper] Table 2: mass (kg) and principal moments (kg m^2) about the segment's x, y, z axes. The paper gives one
/// row per left/right pair; the head row is missing and comes from [deLeva] (see `head_mass_inertia`).
/// The paper's foot row lists the smallest moment about the foot's long axis (its y); in our frames the foot's long
/// axis is z (forward), so its y and z moments are swapped here.
const PAPER_TABLE_2: [(usize, f64, [f64; 3]); 8] = [
    (seg::PELVIS, 8.1, [5.3e-2, 5.9e-2, 6.6e-2]),
    (seg::THIGH_L, 10.0, [2.0e-1, 4.1e-2, 1.9e-1]),
    (seg::SHANK_L, 3.2, [3.7e-2, 6.5e-3, 3.9e-2]),
    (seg::FOOT_L, 1.0, [4.0e-3, 4.4e-3, 1.0e-3]),
    (seg::ABDOMEN, 12.0, [8.2e-2, 1.2e-1, 1.3e-1]),
    (seg::THORAX, 11.0, [7.1e-2, 1.5e-1, 1.7e-1]),
    (seg::UPPER_ARM_L, 1.9, [1.1e-2, 4.0e-3, 1.3e-2]),
    (seg::FOREARM_L, 1.1, [6.0e-3, 1.3e-3, 6.5e-3]),
];

/// The right-side twin of a left-side segment (the tables give one row per pair).
fn mirror(i: usize) -> Option<usize> {
    match i {
        seg::THIGH_L => Some(seg::THIGH_R),
        seg::SHANK_L => Some(seg::SHANK_R),
        seg::FOOT_L => Some(seg::FOOT_R),
        seg::UPPER_ARM_L => Some(seg::UPPER_ARM_R),
        seg::FOREARM_L => Some(seg::FOREARM_R),
        _ => None,
    }
}

/// Fills a per-segment array from rows given for the left side, copying them to the right side.
fn per_segment<V: Copy + Default>(rows: impl IntoIterator<Item = (usize, V)>) -> [V; NSEG] {
    let mut out = [V::default(); NSEG];
    for (i, v) in rows {
        out[i] = v;
        if let Some(r) = mirror(i) {
            out[r] = v;
        }
    }
    out
}

/// Default segment lengths (m) for the 1.70 m body.
pub fn default_lengths() -> [f64; NSEG] {
    per_segment(DE_LEVA_LENGTH.iter().map(|&(i, l)| (i, l * LENGTH_SCALE)))
}

/// Head mass (kg) and principal moments (kg m^2) from [deLeva] for the paper's 66 kg, 1.70 m body.
pub fn head_mass_inertia() -> (f64, [f64; 3]) {
    let mass = HEAD_MASS_FRACTION * PAPER_BODY_MASS;
    let length = default_lengths()[seg::HEAD];
    (mass, HEAD_RADII.map(|r| mass * (r * length).powi(2)))
}

/// Default masses and principal moments: the paper's Table 2 plus the head.
pub fn default_mass_inertia() -> [(f64, [f64; 3]); NSEG] {
    let mut out = per_segment(PAPER_TABLE_2.iter().map(|&(i, m, inertia)| (i, (m, inertia))));
    out[seg::HEAD] = head_mass_inertia();
    out
}

/// Centre of mass of each segment as a fraction of its length from the proximal joint, along the segment's axis
/// ([deLeva] Table 4; trunk parts and head are measured there from their upper end, our joints sit at the lower end).
pub fn com_fraction(i: usize) -> f64 {
    match i {
        seg::ABDOMEN => 1.0 - 0.4502,
        seg::PELVIS => 0.6115,
        seg::THORAX => 1.0 - 0.2999,
        seg::HEAD => 1.0 - 0.5002,
        seg::UPPER_ARM_L | seg::UPPER_ARM_R => 0.5772,
        seg::FOREARM_L | seg::FOREARM_R => forearm_hand_com_fraction(),
        seg::THIGH_L | seg::THIGH_R => 0.4095,
        seg::SHANK_L | seg::SHANK_R => 0.4459,
        seg::FOOT_L | seg::FOOT_R => 0.4415, // from the heel, along the foot
        _ => unreachable!("segment index out of range"),
    }
}

/// The centre of the hand (its centre of mass) as a fraction of the forearm-and-hand segment's length from the
/// elbow: where a hand holds what it grips.
pub fn hand_centre_fraction() -> f64 {
    (FOREARM_LENGTH + HAND_COM_FRACTION * HAND_LENGTH) / (FOREARM_LENGTH + HAND_LENGTH)
}

/// Combined centre of mass of forearm and hand, as a fraction of their summed length from the elbow.
fn forearm_hand_com_fraction() -> f64 {
    let forearm = FOREARM_MASS_FRACTION * FOREARM_COM_FRACTION * FOREARM_LENGTH;
    let hand = HAND_MASS_FRACTION * (FOREARM_LENGTH + HAND_COM_FRACTION * HAND_LENGTH);
    (forearm + hand) / ((FOREARM_MASS_FRACTION + HAND_MASS_FRACTION) * (FOREARM_LENGTH + HAND_LENGTH))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_rows_sum_to_the_papers_mass_plus_head() {
        let total: f64 = default_mass_inertia().iter().map(|(m, _)| m).sum();
        let (head, _) = head_mass_inertia();
        assert!((total - head - 65.5).abs() < 1e-12, "paper's Table 2 rows sum to 65.5 kg");
    }

    #[test]
    fn forearm_hand_com_lies_between_the_parts() {
        let f = forearm_hand_com_fraction() * (FOREARM_LENGTH + HAND_LENGTH);
        assert!(f > FOREARM_COM_FRACTION * FOREARM_LENGTH && f < FOREARM_LENGTH + HAND_COM_FRACTION * HAND_LENGTH);
    }
}
