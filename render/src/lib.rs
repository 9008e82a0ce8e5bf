//! Salto's renderer for the page: the athlete as lit solids on a wgpu canvas (WebGPU, or WebGL2 where WebGPU is
//! missing). The core (physics, in the web worker) sends segment poses and solids; this module only draws them.
//! Scene and camera code is plain Rust; the drawing code (painter) is shared by the page's canvas (wasm32) and a
//! native offscreen target, so it is tested natively against a reviewed image.

pub mod camera;
pub mod mesh;
pub mod painter;
pub mod scene;

#[cfg(not(target_arch = "wasm32"))]
pub mod offscreen;

#[cfg(all(target_arch = "wasm32", not(any(feature = "webgpu", feature = "webgl"))))]
compile_error!("the page's renderer needs a backend: build it with the feature webgpu, webgl or both");

#[cfg(target_arch = "wasm32")]
mod gpu;
#[cfg(target_arch = "wasm32")]
mod web;
