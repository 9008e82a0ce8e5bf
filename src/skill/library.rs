//! Common trampoline skills by their names, notations and usual directions: the skills the documentation's
//! table solves and the page offers.

use super::design::Direction;

/// (name, FIG notation, direction).
pub const SKILLS: [(&str, &str, Direction); 24] = [
    ("back somersault tuck", "4 - o", Direction::Back),
    ("back somersault pike", "4 - <", Direction::Back),
    ("back somersault straight", "4 - /", Direction::Back),
    ("front somersault tuck", "4 - o", Direction::Front),
    ("front somersault pike", "4 - <", Direction::Front),
    ("barani", "4 1 /", Direction::Front),
    ("full", "4 2 /", Direction::Back),
    ("rudi", "4 3 /", Direction::Front),
    ("double full", "4 4 /", Direction::Back),
    ("randy", "4 5 /", Direction::Front),
    ("triple full", "4 6 /", Direction::Back),
    ("barani ball out", "5 1 o", Direction::Front),
    ("double back tuck", "8 0 0 o", Direction::Back),
    ("double back pike", "8 0 0 <", Direction::Back),
    ("double back straight", "8 0 0 /", Direction::Back),
    ("barani out tuck", "8 0 1 o", Direction::Front),
    ("half in half out pike", "8 1 1 <", Direction::Back),
    ("full in tuck", "8 2 0 o", Direction::Back),
    ("full out straight", "8 0 2 /", Direction::Back),
    ("full in full out straight", "8 2 2 /", Direction::Back),
    ("rudi out pike", "8 0 3 <", Direction::Front),
    ("triple back tuck", "12 0 0 0 o", Direction::Back),
    ("half out triffis pike", "12 0 0 1 <", Direction::Front),
    ("triffis pike", "12 0 0 0 <", Direction::Back),
];

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Body, ParameterSet};
    use crate::skill::design::{design, DEFAULT_FLIGHT_TIME};
    use crate::skill::Skill;

    #[test]
    fn every_library_skill_reads_and_is_designed() {
        let body = Body::new(&ParameterSet::default()).unwrap();
        for (name, notation, direction) in SKILLS {
            let skill = Skill::parse(notation).unwrap_or_else(|e| panic!("{name}: {e}"));
            assert_eq!(skill.notation(), notation, "{name} is written out as the notation writes it");
            design(&skill, direction, DEFAULT_FLIGHT_TIME, &body).unwrap_or_else(|e| panic!("{name}: {e}"));
        }
    }
}
