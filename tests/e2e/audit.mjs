// Accessibility measured on the page, run in the browser by page.evaluate: controls without an accessible name,
// the tabs' roles, the contrast of text on its own background, and touch targets under 44 px (checkboxes and
// radios count their label, which is what a finger presses).
export function audit() {
  const visible = (el) => {
    const r = el.getBoundingClientRect();
    return r.width > 0 && r.height > 0 && getComputedStyle(el).visibility !== "hidden";
  };
  const nameOf = (el) => {
    const label = el.getAttribute("aria-label") || el.getAttribute("title");
    if (label?.trim()) return label.trim();
    const by = el.getAttribute("aria-labelledby");
    if (by)
      return by
        .split(" ")
        .map((id) => document.getElementById(id)?.textContent ?? "")
        .join(" ")
        .trim();
    if (el.labels?.length)
      return [...el.labels]
        .map((l) => l.textContent)
        .join(" ")
        .trim();
    if (el.tagName === "BUTTON") return el.textContent.trim();
    return "";
  };
  const controls = [...document.querySelectorAll("button, input, select, textarea")];
  const unnamed = controls.filter((el) => !nameOf(el)).map((el) => el.id || `${el.tagName}.${el.className}`);
  const tabs = [...document.querySelectorAll("#tabs button")];
  const tabRoles = {
    list: document.getElementById("tabs").getAttribute("role"),
    tabs: tabs.every((b) => b.getAttribute("role") === "tab" && b.hasAttribute("aria-selected")),
    panels: tabs.every(
      (b) => document.getElementById(b.getAttribute("aria-controls"))?.getAttribute("role") === "tabpanel",
    ),
  };
  const rgb = (c) => (c.match(/[\d.]+/g) ?? []).slice(0, 4).map(Number);
  const luminance = ([r, g, b]) => {
    const f = (c) => {
      const v = c / 255;
      return v <= 0.03928 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4;
    };
    return 0.2126 * f(r) + 0.7152 * f(g) + 0.0722 * f(b);
  };
  // The first opaque background at or above the element.
  const background = (el) => {
    for (let e = el; e; e = e.parentElement) {
      const c = rgb(getComputedStyle(e).backgroundColor);
      if (c.length === 3 || (c.length === 4 && c[3] > 0.5)) return c.slice(0, 3);
    }
    return [255, 255, 255];
  };
  const contrast = (el) => {
    const [a, b] = [luminance(rgb(getComputedStyle(el).color)), luminance(background(el))];
    return (Math.max(a, b) + 0.05) / (Math.min(a, b) + 0.05);
  };
  const texts = [
    ...document.querySelectorAll("button, label, span, p, h1, h3, td, th, small, #readout, footer, .muted"),
  ]
    .filter((el) => visible(el) && [...el.childNodes].some((n) => n.nodeType === 3 && n.textContent.trim()))
    .filter((el) => !(el.tagName === "BUTTON" && el.disabled));
  const lowContrast = texts
    .map((el) => ({ what: el.id || el.textContent.trim().slice(0, 30), ratio: contrast(el) }))
    .filter((x) => x.ratio < 4.5);
  const small = controls
    .filter(visible)
    .map((el) => (["checkbox", "radio"].includes(el.type) && el.closest("label")) || el)
    .filter((el) => {
      const r = el.getBoundingClientRect();
      return r.height < 44 || r.width < 44;
    })
    .map((el) => {
      const r = el.getBoundingClientRect();
      return `${el.id || el.textContent.trim().slice(0, 20) || el.tagName} ${Math.round(r.width)}x${Math.round(r.height)}`;
    });
  return { unnamed, tabRoles, lowContrast, small: [...new Set(small)] };
}
