//! Salto's renderer for the page: the athlete as lit solids on a wgpu canvas (WebGPU, or WebGL2 where WebGPU is
//! missing). The core (physics, in the web worker) sends segment poses and solids; this module only draws them.
//! Scene and camera code is plain Rust and tested natively; the GPU side exists for wasm32 only.

pub mod camera;
pub mod mesh;
pub mod scene;

#[cfg(target_arch = "wasm32")]
mod gpu;
#[cfg(target_arch = "wasm32")]
mod web;
