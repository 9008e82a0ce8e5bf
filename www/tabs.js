// The tab list over the panels: a click or the arrow keys open a tab (Home and End reach the ends); the panel of
// the open tab is shown, the others hidden.
export function wireTabs() {
  const tabs = [...document.querySelectorAll("#tabs button")];
  const openTab = (b) => {
    for (const x of tabs) {
      x.classList.toggle("active", x === b);
      x.setAttribute("aria-selected", String(x === b));
      x.tabIndex = x === b ? 0 : -1;
    }
    for (const p of document.querySelectorAll(".panel")) p.hidden = p.id !== `panel-${b.dataset.tab}`;
  };
  for (const b of tabs) {
    b.addEventListener("click", () => openTab(b));
    b.addEventListener("keydown", (e) => {
      const i = tabs.indexOf(b);
      const to = { ArrowRight: i + 1, ArrowLeft: i - 1, Home: 0, End: tabs.length - 1 }[e.key];
      if (to === undefined) return;
      e.preventDefault();
      const next = tabs[(to + tabs.length) % tabs.length];
      openTab(next);
      next.focus();
    });
  }
  openTab(tabs.find((b) => b.classList.contains("active")) ?? tabs[0]);
}
