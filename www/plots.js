// The page's plots (uPlot) and their CSV export. Each plot keeps the data it shows, so what is exported is what
// is plotted.
import uPlot from "../vendor/uPlot.esm.js";

const COLOURS = ["#8ab4ff", "#ff9f43", "#7bed9f", "#ff6b81"];

export class Plot {
  constructor(el, { xLabel, yLabel, log = false, points = false }) {
    this.el = el;
    this.opts = { xLabel, yLabel, log, points };
    this.data = null;
    this.names = [];
    this.chart = null;
    new ResizeObserver(() => this.chart?.setSize(this.size())).observe(el);
  }

  // New axis labels (the language changed): the same data drawn again, in the same chart's place.
  relabel({ xLabel, yLabel }) {
    Object.assign(this.opts, { xLabel, yLabel });
    if (this.data)
      this.set(
        this.data[0],
        this.names.map((name, i) => ({ name, values: this.data[i + 1] })),
      );
  }

  size() {
    return { width: Math.max(200, this.el.clientWidth), height: 180 };
  }

  // x: array; series: [{name, values}] (same length as x; null for a gap).
  set(x, series) {
    this.data = [x, ...series.map((s) => s.values)];
    this.names = series.map((s) => s.name);
    this.chart?.destroy();
    const { xLabel, yLabel, log, points } = this.opts;
    this.chart = new uPlot(
      {
        ...this.size(),
        scales: { x: { time: false }, y: log ? { distr: 3 } : {} },
        axes: [
          { label: xLabel, stroke: "#aab" },
          { label: yLabel, stroke: "#aab", size: 60 },
        ],
        series: [
          { label: xLabel },
          ...series.map((s, i) => ({
            label: s.name,
            stroke: COLOURS[i % COLOURS.length],
            width: 1.5,
            points: { show: points, size: 6 },
          })),
        ],
        legend: { live: false },
      },
      this.data,
      this.el,
    );
  }

  points() {
    return this.data ? this.data[0].length : 0;
  }

  csv(title) {
    if (!this.data) return "";
    const head = [this.opts.xLabel, ...this.names].map((h) => JSON.stringify(h)).join(",");
    const rows = this.data[0].map((_, i) => this.data.map((col) => col[i] ?? "").join(","));
    return [`# ${title}`, head, ...rows].join("\n");
  }
}

export function download(name, text, type = "text/csv") {
  const a = document.createElement("a");
  a.href = URL.createObjectURL(new Blob([text], { type }));
  a.download = name;
  a.click();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}
