// A real clip beside the model: a local video file (read by the browser, never uploaded, never in a share link)
// shown beside the 3-D view and kept in step with the playback. The user sets the clip's time of take-off (the
// offset); the clip then shows offset + t whenever the model shows flight time t, at the same speed.

// A playing clip is let run at the playback's rate and only corrected when it drifts this far (s) ...
export const PLAYING_DRIFT = 0.12;
// ... a paused one is seeked whenever it is off by more than this (s): a frame at 60 fps.
export const PAUSED_DRIFT = 1 / 60;
// One frame step of the offset (s), at the 30 fps of most phone clips.
export const FRAME_STEP = 1 / 30;

// The clip's time for model time t: offset + t, inside the clip (null where the clip has no such time).
export function clipTime(offset, t, duration) {
  const at = offset + t;
  return Number.isFinite(duration) && (at < 0 || at > duration) ? null : Math.max(0, at);
}

// What to do with the clip now: {seek: time or null, play: bool, rate}.
export function clipStep({ offset, t, playing, speed, current, duration }) {
  const target = clipTime(offset, t, duration);
  if (target === null) return { seek: null, play: false, rate: speed, outside: true };
  const drift = Math.abs(current - target);
  const seek = drift > (playing ? PLAYING_DRIFT : PAUSED_DRIFT) ? target : null;
  return { seek, play: playing, rate: speed, outside: false };
}

export class Clip {
  constructor(video) {
    this.video = video;
    this.offset = 0;
    this.url = null;
  }

  get open() {
    return this.url !== null;
  }

  // Shows a local video file; resolves when its first frame is ready, rejects with the browser's reason.
  async load(file) {
    this.close();
    this.url = URL.createObjectURL(file);
    const v = this.video;
    v.muted = true;
    v.playsInline = true;
    v.src = this.url;
    await new Promise((resolve, reject) => {
      v.onloadeddata = resolve;
      v.onerror = () => reject(new Error(v.error?.message || "the browser cannot play this file"));
    });
    this.offset = 0;
  }

  close() {
    if (this.url) URL.revokeObjectURL(this.url);
    this.url = null;
    this.video.removeAttribute("src");
    this.video.load();
  }

  // Keeps the clip at the model's time t; called once per drawn frame.
  sync(t, playing, speed) {
    const v = this.video;
    if (!this.open || v.readyState < 1) return;
    const step = clipStep({ offset: this.offset, t, playing, speed, current: v.currentTime, duration: v.duration });
    if (v.playbackRate !== step.rate) v.playbackRate = step.rate;
    if (step.seek !== null && !v.seeking) v.currentTime = step.seek;
    if (step.play && v.paused && !step.outside) v.play().catch(() => {});
    else if ((!step.play || step.outside) && !v.paused) v.pause();
  }
}
