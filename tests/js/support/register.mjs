// Lets node import the page's modules: the copied uPlot (../vendor/uPlot.esm.js, only in dist/) resolves to a stub,
// since these tests exercise the panels' logic, not the drawing.
import { register } from "node:module";

register("./hooks.mjs", import.meta.url);
