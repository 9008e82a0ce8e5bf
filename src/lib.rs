//! Salto: physically valid airborne human motion from keyframes.
//!
//! Data flows one way: parameters and keyframes -> curves -> sampled motion -> dynamics -> objective. Everything on
//! that path is generic over the scalar type ([`math::Real`]) so that the optimiser can differentiate it exactly.

// The algorithms walk the body tree by segment index across several parallel arrays; index loops say that best.
#![allow(clippy::needless_range_loop)]

pub mod analysis;
pub mod api;
pub mod bvh;
pub mod capture;
pub mod check;
pub mod curve;
pub mod dynamics;
pub mod finite;
pub mod io;
pub mod json;
pub mod limits;
pub mod math;
pub mod model;
pub mod motion;
pub mod objective;
pub mod optimize;
pub mod skill;
pub mod spatial;
pub mod text;
pub mod view;
#[cfg(target_arch = "wasm32")]
pub mod web;
