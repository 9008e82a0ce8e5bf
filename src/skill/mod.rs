//! Skills as coaches name them: FIG trampoline notation read and written ([`notation`]), the Code of Points'
//! tariff ([`tariff`]), the keyframes of a skill designed from its notation ([`design`]), and common skills by
//! name ([`library`]).

pub mod design;
pub mod library;
pub mod notation;
pub mod tariff;

pub use notation::{NotationError, Shape, Skill};
pub use tariff::tariff;
