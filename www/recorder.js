// Stills and videos of the 3-D view, made in the browser and never uploaded: a PNG of the frame on show, and a
// video recorded from the canvas (MediaRecorder) while the motion plays once from take-off, at the speed and in
// the view on show.

// Container types tried in order: MP4 where the browser records it (what chat apps play everywhere), else WebM.
export const VIDEO_TYPES = [
  "video/mp4;codecs=avc1",
  "video/mp4",
  "video/webm;codecs=vp9",
  "video/webm;codecs=vp8",
  "video/webm",
];
export const VIDEO_FPS = 30;
// Enough for a sharp athlete at 1280 x 800; a 2 s clip stays near 1 MB.
export const VIDEO_BITS_PER_SECOND = 4_000_000;

// The first type this browser can record, or null where it records none (no MediaRecorder, or no codec).
export function videoType(supported = (type) => globalThis.MediaRecorder?.isTypeSupported?.(type) ?? false) {
  return VIDEO_TYPES.find((type) => supported(type)) ?? null;
}

// The file name's extension for a recorded type.
export function videoExtension(type) {
  return type.startsWith("video/mp4") ? "mp4" : "webm";
}

// Records `canvas` until `progress()` says done; `progress()` gives {share, done} of the motion played.
// Resolves to the video, or rejects with an AbortError when `signal` aborts (nothing is kept).
export function recordCanvas(canvas, { type, progress, onProgress = () => {}, signal }) {
  return new Promise((resolve, reject) => {
    const stream = canvas.captureStream(VIDEO_FPS);
    const recorder = new MediaRecorder(stream, { mimeType: type, videoBitsPerSecond: VIDEO_BITS_PER_SECOND });
    const chunks = [];
    let aborted = false;
    recorder.ondataavailable = (e) => {
      if (e.data.size) chunks.push(e.data);
    };
    recorder.onstop = () => {
      for (const track of stream.getTracks()) track.stop();
      if (aborted) reject(new DOMException("recording cancelled", "AbortError"));
      else resolve(new Blob(chunks, { type: type.split(";")[0] }));
    };
    recorder.onerror = (e) => reject(e.error ?? new Error("the browser stopped recording"));
    signal?.addEventListener("abort", () => {
      aborted = true;
      if (recorder.state !== "inactive") recorder.stop();
    });
    recorder.start(250);
    const poll = () => {
      if (recorder.state === "inactive") return;
      const p = progress();
      onProgress(p.share);
      if (p.done) recorder.stop();
      else requestAnimationFrame(poll);
    };
    requestAnimationFrame(poll);
  });
}
