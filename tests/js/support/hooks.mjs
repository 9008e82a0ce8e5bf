// Resolve hook: the page's vendor uPlot -> the stub beside this file.
export async function resolve(specifier, context, next) {
  if (specifier.endsWith("/vendor/uPlot.esm.js"))
    return { url: new URL("./uplot-stub.mjs", import.meta.url).href, shortCircuit: true };
  return next(specifier, context);
}
