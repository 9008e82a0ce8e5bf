// The Capture tab's pictures and videos of the 3-D view, and the athlete's own video beside the model: the PNG of
// the frame on show, the video of the motion on show (frame by frame where the browser encodes so, recorded as it
// plays otherwise), and the clip kept in step with the playback.
import { Clip, FRAME_STEP } from "./clip.js";
import { $ } from "./dom.js";
import { fill, t } from "./i18n.js";
import { downloadBlob } from "./plots.js";
import {
  encodeFrames,
  frameEncoding,
  frameTimes,
  recordCanvas,
  VIDEO_FPS,
  videoExtension,
  videoType,
} from "./recorder.js";

export class MediaPanel {
  // view(): the 3-D view (null while it is not drawing); playback: the Playback panel; drawAt(): draws the motion
  // on show at the playback's time; message(text): the page's message line.
  constructor({ store, view, playback, drawAt, message }) {
    Object.assign(this, { store, view, playback, drawAt, message });
    this.recording = null; // the AbortController of the video being made
    this.drawingFrames = false; // a video draws its frames itself
    this.lastVideo = null;
    this.lastVideoMove = null;
    this.lastStill = null;
    this.clip = new Clip($("clip"));
    store.subscribe(["language"], () => this.words && this.status(this.words));
    $("export-png").addEventListener("click", () => this.savePng());
    $("export-video").addEventListener("click", () => this.recordVideo());
    $("video-cancel").addEventListener("click", () => this.recording?.abort());
    this.wireClip();
  }

  // The export line says `words()`, again whenever the language changes.
  status(words) {
    this.words = typeof words === "function" ? words : () => words;
    $("export-status").textContent = this.words();
  }

  moveId() {
    return this.store.get("spec")?.id ?? "salto";
  }

  async savePng() {
    const v = this.view();
    if (!v) return this.status(t("no_view"));
    const name = `${this.moveId()}-${this.playback.time.toFixed(2)}s.png`;
    this.lastStill = await v.still();
    downloadBlob(name, this.lastStill);
    this.status(() => `${t("png_saved")}: ${name}`);
  }

  // A video of the motion on show from take-off, at the speed on show: frame by frame where the browser encodes
  // so (each frame drawn at its own time, so the video lasts the motion's time), else recorded in real time while
  // the motion plays once, loop off. The playback's state (time, loop, playing) comes back afterwards.
  async recordVideo() {
    const v = this.view();
    if (!v || this.recording) return this.status(() => (v ? "" : t("no_view")));
    const encoding = await frameEncoding(v.canvas.width, v.canvas.height);
    const type = encoding ? null : videoType();
    if (!encoding && !type) return this.status(() => t("video_unsupported"));
    const pb = this.playback;
    const kept = { time: pb.time, playing: pb.playing, loop: pb.loop };
    const [speed, duration] = [pb.speed(), pb.duration()];
    this.recording = new AbortController();
    $("video-cancel").hidden = false;
    $("export-video").disabled = true;
    const started = performance.now();
    const recording = (share) =>
      this.status(() => `${t(encoding ? "recording" : "recording_live")}: ${Math.round(100 * share)} %`);
    try {
      let blob;
      let seconds;
      if (encoding) {
        pb.playing = false;
        this.drawingFrames = true;
        const times = frameTimes(duration / speed);
        blob = await encodeFrames(v.canvas, {
          encoding,
          times,
          signal: this.recording.signal,
          onProgress: recording,
          draw: (time) => {
            pb.seek(time * speed);
            this.drawAt();
          },
        });
        seconds = times.length / VIDEO_FPS;
      } else {
        pb.loop = false;
        pb.seek(0);
        pb.playing = true;
        blob = await recordCanvas(v.canvas, {
          type,
          signal: this.recording.signal,
          progress: () => ({ share: pb.time / duration, done: !pb.playing }),
          onProgress: recording,
        });
        seconds = (performance.now() - started) / 1000;
      }
      [this.lastVideo, this.lastVideoMove] = [blob, this.store.get("spec")?.id ?? null];
      const name = `${this.moveId()}.${encoding ? encoding.container : videoExtension(type)}`;
      downloadBlob(name, blob);
      const made = ((performance.now() - started) / 1000).toFixed(1);
      const mb = (blob.size / 1e6).toFixed(2);
      this.status(() => fill(t("video_saved_as"), { name, mb, seconds: seconds.toFixed(2), made }));
    } catch (e) {
      this.status(() => (e.name === "AbortError" ? t("video_cancelled") : `${e.message || e}`));
    } finally {
      this.recording = null;
      this.drawingFrames = false;
      $("video-cancel").hidden = true;
      $("export-video").disabled = false;
      pb.loop = kept.loop;
      pb.seek(kept.time);
      pb.playing = kept.playing;
    }
  }

  showClipOffset() {
    $("clip-offset").value = this.clip.offset.toFixed(3);
  }

  setClipOffset(s) {
    this.clip.offset = s;
    this.showClipOffset();
  }

  wireClip() {
    $("clip-file").addEventListener("change", async () => {
      const file = $("clip-file").files[0];
      if (!file) return;
      try {
        await this.clip.load(file);
        $("clip-box").hidden = false;
        $("stage").classList.add("with-clip");
        this.showClipOffset();
        this.message("");
      } catch (e) {
        this.message(`${file.name}: ${t("clip_failed")} (${e.message})`);
      }
    });
    const nudge = (frames) => this.setClipOffset(Math.max(0, this.clip.offset + frames * FRAME_STEP));
    $("clip-offset").addEventListener("change", () => {
      const s = Number($("clip-offset").value);
      this.setClipOffset(Number.isFinite(s) && s >= 0 ? s : this.clip.offset);
    });
    $("clip-over").addEventListener("change", () => $("stage").classList.toggle("clip-over", $("clip-over").checked));
    $("clip-back").addEventListener("click", () => nudge(-1));
    $("clip-forward").addEventListener("click", () => nudge(1));
    $("clip-close").addEventListener("click", () => {
      this.clip.close();
      $("clip-box").hidden = true;
      $("stage").classList.remove("with-clip", "clip-over");
      $("clip-over").checked = false;
      $("clip-file").value = "";
    });
  }
}
