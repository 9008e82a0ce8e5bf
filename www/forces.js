// The Forces panel: the root's residual force and moment over time before and after optimising, any joint's
// force and moment (bodies A and B on the same axes when B is set, with the B/A ratios of their means), and all
// plotted data as one CSV.
import { $ } from "./dom.js";
import { t } from "./i18n.js";
import { download, Plot } from "./plots.js";

// The panel's plots and the elements they draw in.
const PLOTS = {
  rootForce: "plot-root-force",
  rootMoment: "plot-root-moment",
  jointForce: "plot-joint-force",
  jointMoment: "plot-joint-moment",
};

const norm3 = (w, k) => Math.hypot(w[k], w[k + 1], w[k + 2]);
const series = (result, pick, name) => ({ name, values: result.trajectory.samples.map(pick) });

// Mean over the samples of a joint's force (k = 0) or moment (k = 3) norm.
export function meanLoad(result, joint, k) {
  const s = result.trajectory.samples;
  return s.reduce((acc, x) => acc + norm3(x.joint_wrenches[joint], k), 0) / s.length;
}

export class ForcesPanel {
  // joints: the joint names by segment index (from the worker); extraPlots(): [title, Plot] of other panels that
  // the CSV carries too.
  constructor({ store, joints, extraPlots = () => [] }) {
    Object.assign(this, { store, joints, extraPlots });
    this.ratios = null; // body B over body A: {force, moment} of the means
    this.plots = {};
    for (const [k, id] of Object.entries(PLOTS)) this.plots[k] = new Plot($(id), this.labels()[k]);
    $("joint").addEventListener("change", () => this.plot());
    $("csv").addEventListener("click", () => this.exportCsv());
    store.subscribe(["before", "after", "compare"], () => this.plot());
    store.subscribe(["language"], () => {
      for (const [k, p] of Object.entries(this.plots)) p.relabel(this.labels()[k]);
      this.plot();
    });
  }

  labels() {
    const force = { xLabel: t("time_s"), yLabel: t("force_n") };
    const moment = { xLabel: t("time_s"), yLabel: t("moment_nm") };
    return { rootForce: force, rootMoment: moment, jointForce: force, jointMoment: moment };
  }

  fillJoints(segments) {
    const joint = $("joint");
    if (joint.options.length) return;
    segments.forEach((s, i) => {
      if (i > 0) joint.add(new Option(`${this.joints[i] ?? s.name} (${s.parent} → ${s.name})`, String(i)));
    });
  }

  // Bodies A and B, interpolated and (when both ran) optimised.
  pairs() {
    const s = this.store.state;
    const [a, b] = [t("body_a"), t("body_b_short")];
    const out = [
      [s.before, `${a} ${t("before")}`],
      [s.compare.before, `${b} ${t("before")}`],
    ];
    if (s.after && s.compare.after) out.push([s.after, `${a} ${t("after")}`], [s.compare.after, `${b} ${t("after")}`]);
    return out;
  }

  plot() {
    const s = this.store.state;
    if (!s.before) return;
    this.fillJoints(s.before.trajectory.segments);
    const x = s.before.trajectory.samples.map((p) => p.t);
    const runs = [[s.before, t("before")]];
    if (s.after) runs.push([s.after, t("after")]);
    const draw = (plot, list, pick) =>
      plot.set(
        x,
        list.map(([r, n]) => series(r, pick, n)),
      );
    draw(this.plots.rootForce, runs, (p) => norm3(p.root_wrench, 0));
    draw(this.plots.rootMoment, runs, (p) => norm3(p.root_wrench, 3));
    const j = Number($("joint").value || 1);
    const jointRuns = s.compare.before ? this.pairs() : runs;
    draw(this.plots.jointForce, jointRuns, (p) => norm3(p.joint_wrenches[j], 0));
    draw(this.plots.jointMoment, jointRuns, (p) => norm3(p.joint_wrenches[j], 3));
    this.showCompareSummary(j);
  }

  // Mean joint force and moment of A and B and their ratio (the command line's `salto compare` summary).
  showCompareSummary(j) {
    const s = this.store.state;
    const el = $("compare-summary");
    if (!s.compare.before) {
      el.textContent = "";
      this.ratios = null;
      return;
    }
    const both = s.after && s.compare.after;
    const [ra, rb] = both ? [s.after, s.compare.after] : [s.before, s.compare.before];
    const [fa, fb, ma, mb] = [meanLoad(ra, j, 0), meanLoad(rb, j, 0), meanLoad(ra, j, 3), meanLoad(rb, j, 3)];
    el.textContent =
      `${both ? t("after") : t("before")}: ${t("mean_force")} ${fa.toFixed(1)} → ${fb.toFixed(1)} N (×${(fb / fa).toFixed(3)}), ` +
      `${t("mean_moment")} ${ma.toFixed(2)} → ${mb.toFixed(2)} N·m (×${(mb / ma).toFixed(3)})`;
    this.ratios = { force: fb / fa, moment: mb / ma };
  }

  // Every plot of the page as one CSV: this panel's and the extra plots given (title -> Plot).
  exportCsv(extra = this.extraPlots()) {
    const joint = $("joint").selectedOptions[0]?.textContent ?? "";
    const parts = [
      this.plots.rootForce.csv("root force norm (N)"),
      this.plots.rootMoment.csv("root moment norm (N m)"),
      this.plots.jointForce.csv(`joint force norm (N), ${joint}`),
      this.plots.jointMoment.csv(`joint moment norm (N m), ${joint}`),
      ...extra.map(([title, plot]) => plot.csv(title)),
    ];
    download(`salto-${this.store.get("spec")?.id ?? "motion"}.csv`, `${parts.filter(Boolean).join("\n\n")}\n`);
  }
}
