// The 3-D view's controls and what lies over it: the view presets and layers, each figure's name above it when two
// are drawn, and the ring on the selected joint that drags its angles while the Design tab is open.
import { $ } from "./dom.js";
import { t } from "./i18n.js";
import { shownLabels, shownViews } from "./state.js";
import { LAYERS } from "./view3d.js";

// A pointer that moves less than this (px) between press and release clicks the ring rather than drags it.
const CLICK_SLOP = 4;

export class Stage {
  // view(): the 3-D view (null while it is not drawing); editor(): the Design panel (null before it exists);
  // joints(): the joint names by segment; pause(): pauses the playback.
  constructor({ store, view, editor, joints, pause }) {
    Object.assign(this, { store, view, editor, joints, pause });
    for (const b of document.querySelectorAll("#views button")) {
      b.addEventListener("click", () => this.view()?.preset(b.dataset.view));
    }
    for (const box of document.querySelectorAll("#layers input")) {
      box.checked = LAYERS[box.dataset.layer];
      box.addEventListener("change", () => {
        this.view()?.setLayer(box.dataset.layer, box.checked);
        if (box.dataset.layer === "follow" && !box.checked) this.view()?.frame(shownViews(store.state)[0]);
      });
    }
    this.wireHandle();
  }

  designOpen() {
    return !$("panel-design").hidden;
  }

  // Puts the labels and the ring where the frame just drawn has them.
  place() {
    this.placeLabels();
    this.placeHandle();
  }

  // With two figures drawn, each carries its name (before/after, A/B, capture/keyframes) above it.
  placeLabels() {
    const v = this.view();
    const points = v.labelPoints;
    const names = points && shownLabels(this.store.get("show"));
    for (const k of [0, 1]) {
      const el = $(`figure-label-${k}`);
      const at = names && v.screenOf(points[k]);
      el.hidden = !at || at.depth <= 0 || at.depth >= 1;
      if (el.hidden) continue;
      el.textContent = t(names[k]);
      Object.assign(el.style, { left: `${at.x}px`, top: `${Math.max(at.y, 16)}px` });
    }
  }

  // The ring sits on the selected joint (the proximal joint of the segment it moves) while the Design tab is open.
  placeHandle() {
    const v = this.view();
    const el = $("joint-handle");
    const segment = this.joints()?.indexOf(this.editor()?.joint) ?? -1;
    const shown = segment >= 0 && this.designOpen() && !this.store.get("running");
    const points = shown ? v.segmentPoints(segment) : null;
    const at = points && v.screenOf(segment === 0 ? points.centre : points.joint);
    el.hidden = !(at && at.depth > 0 && at.depth < 1);
    if (!el.hidden) {
      el.style.left = `${at.x}px`;
      el.style.top = `${at.y}px`;
    }
  }

  wireHandle() {
    const el = $("joint-handle");
    let from = null;
    el.addEventListener("pointerdown", (e) => {
      e.preventDefault();
      e.stopPropagation();
      el.setPointerCapture(e.pointerId);
      from = { x: e.clientX, y: e.clientY };
      this.pause();
      this.editor().beginHandleDrag();
    });
    el.addEventListener("pointermove", (e) => from && this.editor().handleDrag(e.clientX - from.x, e.clientY - from.y));
    const end = (e) => {
      if (!from) return;
      const click = Math.hypot(e.clientX - from.x, e.clientY - from.y) < CLICK_SLOP;
      from = null;
      this.editor().endHandleDrag();
      // A click on the ring picks what lies under it, as a click on the athlete does.
      const segment = click ? this.view().pick(e.clientX, e.clientY) : -1;
      if (segment >= 0) this.editor().selectJoint(this.joints()[segment]);
    };
    el.addEventListener("pointerup", end);
    el.addEventListener("pointercancel", end);
  }
}
