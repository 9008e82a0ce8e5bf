// The Body panel: every segment's mass, principal moments and length editable in place, presets, scaling to a
// stature and mass, and body B to compare. An impossible value is refused next to its field (the worker's check
// names segment and field) and the last valid body stays in use.
import { $, problem, setDisabled } from "./dom.js";
import { partName, t } from "./i18n.js";
import { paramProblemText } from "./problems.js";

const FIELDS = ["mass", "inertia0", "inertia1", "inertia2", "length"];
// Each field's words for its accessible name (the column heads are short).
const FIELD_WORDS = ["mass_kg", "inertia_x", "inertia_y", "inertia_z", "length_m"];
// The worker's field names as the table's input fields.
const INPUT_OF_FIELD = {
  "inertia[x]": "inertia0",
  "inertia[y]": "inertia1",
  "inertia[z]": "inertia2",
  inertia: "inertia0",
};

const CONTROLS = ["preset-paper", "preset-thigh", "scale", "compare-thigh", "compare-copy", "compare-clear"];

// The parameter set with the table's values; an empty or non-numeric field becomes a string (NaN is not JSON) so
// the worker's check names it.
export function paramsWithValues(params, rows) {
  const p = structuredClone(params);
  for (const { segment, values } of rows) {
    const s = p.segments.find((x) => x.name === segment);
    const v = values.map((x) => (x.trim() === "" || !Number.isFinite(Number(x)) ? "not a number" : Number(x)));
    [s.mass, s.inertia[0], s.inertia[1], s.inertia[2], s.length] = v;
  }
  return p;
}

export class BodyPanel {
  // actions.setBody(checked, {preset}): adopts a checked parameter set (preset: true keeps the link's params null);
  // actions.setCompare(params | null): sets body B.
  constructor({ store, core, actions }) {
    Object.assign(this, { store, core, actions });
    $("preset-paper").addEventListener("click", () => this.preset("paper"));
    $("preset-thigh").addEventListener("click", () => this.preset("thigh+50"));
    $("scale").addEventListener("click", () => this.scale());
    $("compare-thigh").addEventListener("click", async () =>
      this.actions.setCompare((await this.core.call("params", { preset: "thigh+50" })).params),
    );
    $("compare-copy").addEventListener("click", () => this.actions.setCompare(structuredClone(store.get("params"))));
    $("compare-clear").addEventListener("click", () => this.actions.setCompare(null));
    store.subscribe(["body", "language"], (s) => s.body && this.showParams(s.body));
    store.subscribe(["compare", "language"], () => this.showCompareStatus());
    store.subscribe(["running"], (s) => setDisabled(CONTROLS, s.running));
  }

  showParams(checked) {
    $("total-mass").textContent = checked.total_mass.toFixed(2);
    $("stature").textContent = checked.stature.toFixed(3);
    problem("params-problem", "");
    const body = $("params").tBodies[0];
    body.innerHTML = "";
    for (const s of checked.params.segments) {
      const tr = body.insertRow();
      tr.dataset.segment = s.name;
      tr.insertCell().textContent = partName(s.name);
      const values = [s.mass, ...s.inertia, s.length];
      FIELDS.forEach((f, k) => {
        const input = document.createElement("input");
        input.type = "number";
        input.step = "any";
        input.value = values[k];
        input.dataset.field = f;
        input.setAttribute("aria-label", `${partName(s.name)}: ${t(FIELD_WORDS[k])}`);
        input.addEventListener("change", () => this.edit());
        tr.insertCell().appendChild(input);
      });
    }
  }

  showCompareStatus() {
    const b = this.store.get("compare").before?.report;
    $("compare-status").textContent = b ? `${t("compare_set")}: ${b.total_mass.toFixed(2)} kg` : t("compare_none");
  }

  // Marks the field the worker's check names; the last valid body stays.
  showProblem(pr) {
    const text = paramProblemText(pr);
    problem("params-problem", text);
    for (const i of $("params").querySelectorAll("input")) i.classList.remove("invalid");
    const row = [...$("params").tBodies[0].rows].find((r) => r.dataset.segment === pr.segment);
    const field = INPUT_OF_FIELD[pr.field] ?? pr.field;
    const input = row?.querySelector(`input[data-field="${field}"]`);
    if (input) {
      input.classList.add("invalid");
      input.title = text;
    } else if (row) {
      for (const i of row.querySelectorAll("input")) i.classList.add("invalid");
    }
  }

  async check(request, options = {}) {
    try {
      const checked = await this.core.call("params", request);
      if (checked.problem) this.showProblem(checked.problem);
      else await this.actions.setBody(checked, options);
    } catch (e) {
      if (!e.cancelled) problem("params-problem", e.message);
    }
  }

  edit() {
    const rows = [...$("params").tBodies[0].rows].map((tr) => ({
      segment: tr.dataset.segment,
      values: [...tr.querySelectorAll("input")].map((i) => i.value),
    }));
    return this.check({ params: paramsWithValues(this.store.get("params"), rows) });
  }

  preset(name) {
    return this.check({ preset: name }, { preset: name === "paper" });
  }

  scale() {
    const r = {
      params: this.store.get("params"),
      height: Number($("scale-height").value),
      mass: Number($("scale-mass").value),
    };
    return this.check(r);
  }
}
