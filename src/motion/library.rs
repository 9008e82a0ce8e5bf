//! The seven moves of the paper's experiments (DESIGN.md section 4) and its designed 5 m platform dive (section
//! 6.2), embedded from `moves/` so the core needs no file system (the browser has none).

use super::move_file::Move;

/// The ids of the paper's seven experiments (Table 1), in its order.
pub const PAPER_MOVES: [&str; 7] = ["M1", "M2", "M3", "M4", "M5", "M6", "M7"];

/// The move files: the seven experiments, then the dive.
pub const MOVE_FILES: [(&str, &str); 8] = [
    ("M1", include_str!("../../moves/m1.json")),
    ("M2", include_str!("../../moves/m2.json")),
    ("M3", include_str!("../../moves/m3.json")),
    ("M4", include_str!("../../moves/m4.json")),
    ("M5", include_str!("../../moves/m5.json")),
    ("M6", include_str!("../../moves/m6.json")),
    ("M7", include_str!("../../moves/m7.json")),
    ("dive5m", include_str!("../../moves/dive5m.json")),
];

/// The ids of all the library's moves.
pub fn move_ids() -> impl Iterator<Item = &'static str> {
    MOVE_FILES.iter().map(|(id, _)| *id)
}

/// A library move by id (case-insensitive).
pub fn library_move(id: &str) -> Result<Move, String> {
    let (_, text) = MOVE_FILES
        .iter()
        .find(|(m, _)| m.eq_ignore_ascii_case(id))
        .ok_or_else(|| format!("unknown move '{id}'; expected one of {}", move_ids().collect::<Vec<_>>().join(", ")))?;
    Ok(Move::from_json(text)?)
}
