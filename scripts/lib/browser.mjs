// Debian's Chromium as the page's tests and benchmarks start it: headless, with WebGPU on SwiftShader (a CPU
// Vulkan) when asked; without those flags the page falls back to WebGL2. CHROMIUM=/path overrides the browser.
import { chromium } from "playwright-core";

export const WEBGPU_FLAGS = [
  "--enable-unsafe-webgpu",
  "--enable-features=Vulkan",
  "--use-vulkan=swiftshader",
  "--use-angle=swiftshader",
];

// The two runs every browser check makes: [label, flags].
export const BACKENDS = [
  ["WebGPU", WEBGPU_FLAGS],
  ["WebGL2", []],
];

export function launch(flags) {
  return chromium.launch({
    executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium",
    args: ["--no-sandbox", ...flags],
    headless: true,
  });
}
