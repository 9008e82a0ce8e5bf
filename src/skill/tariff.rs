//! A skill's tariff (degree of difficulty) by the FIG trampoline Code of Points: 0.1 per quarter somersault, 0.1
//! more per completed somersault, 0.1 per half twist; in pike or straight, 0.1 for a single somersault (360 to 630
//! degrees) without twist and 0.1 per somersault for a multiple one (720 degrees or more), twisting or not. Sources
//! and the one rule the Codes have changed: docs/skills.md.

use super::notation::{Shape, Skill};

/// The tariff in tenths (whole numbers, so that sums stay exact).
pub fn tariff_tenths(skill: &Skill) -> u32 {
    let completed = skill.completed_somersaults();
    let mut tenths = skill.quarters + completed + skill.total_half_twists();
    if skill.shape != Shape::Tuck {
        if skill.quarters >= 8 {
            tenths += completed;
        } else if completed == 1 && skill.total_half_twists() == 0 {
            tenths += 1;
        }
    }
    tenths
}

/// The tariff as the Code of Points writes it (0.5 for a single somersault).
pub fn tariff(skill: &Skill) -> f64 {
    f64::from(tariff_tenths(skill)) / 10.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_tariffs_are_the_code_of_points_tables() {
        // The FIG Code of Points 2005, Trampoline, Part III appendix, "Difficulty trampoline - examples" (as
        // reproduced by trampolining-online.co.uk/judging/trampolining-tariff.php): tuck, then pike or straight.
        // Its triples in pike are left out: that Code gave every multiple somersault 0.2 in pike or straight, the
        // rule here 0.1 per somersault (docs/skills.md); the two agree for doubles.
        let table: [(&str, &str, f64, Option<f64>); 29] = [
            ("3/4 somersault", "3 -", 0.3, Some(0.3)),
            ("back or front somersault", "4 -", 0.5, Some(0.6)),
            ("cody", "5 -", 0.6, Some(0.7)),
            ("barani", "4 1", 0.6, Some(0.6)),
            ("barani ball out", "5 1", 0.7, Some(0.7)),
            ("full", "4 2", 0.7, Some(0.7)),
            ("rudolf", "4 3", 0.8, Some(0.8)),
            ("1 3/4 somersault", "7 -", 0.8, Some(0.9)),
            ("double full", "4 4", 0.9, Some(0.9)),
            ("rudi ball out", "5 3", 0.9, Some(0.9)),
            ("double back", "8 0 0", 1.0, Some(1.2)),
            ("half out", "8 0 1", 1.1, Some(1.3)),
            ("half in half out", "8 1 1", 1.2, Some(1.4)),
            ("full out", "8 0 2", 1.2, Some(1.4)),
            ("2 3/4 somersault", "11 0 0", 1.3, Some(1.5)),
            ("rudi out", "8 0 3", 1.3, Some(1.5)),
            ("full in half out", "8 2 1", 1.3, Some(1.5)),
            ("full in full out", "8 2 2", 1.4, Some(1.6)),
            ("half in rudi out", "8 1 3", 1.4, Some(1.6)),
            ("randi out", "8 0 5", 1.5, Some(1.7)),
            ("full in rudi out", "8 2 3", 1.5, Some(1.7)),
            ("half in randi out", "8 1 5", 1.6, Some(1.8)),
            ("full in double full out", "8 2 4", 1.6, Some(1.8)),
            ("full in randi out", "8 2 5", 1.7, Some(1.9)),
            ("triple back", "12 0 0 0", 1.5, None),
            ("half out triffis", "12 0 0 1", 1.6, None),
            ("half in half out triffis", "12 1 0 1", 1.7, None),
            ("full in half out triffis", "12 2 0 1", 1.8, None),
            ("rudi out triffis", "12 0 0 3", 1.8, None),
        ];
        let mut checked = 0;
        for (name, figures, tuck, straight) in table {
            let at = |shape: &str| tariff(&Skill::parse(&format!("{figures} {shape}")).unwrap());
            assert!((at("o") - tuck).abs() < 1e-9, "{name} tucked: {}", at("o"));
            checked += 1;
            if let Some(v) = straight {
                assert!((at("<") - v).abs() < 1e-9 && (at("/") - v).abs() < 1e-9, "{name}: {} {}", at("<"), at("/"));
                checked += 2;
            }
        }
        assert!(checked >= 30);
    }
}
