// Stills and videos of the 3-D view, made in the browser and never uploaded: a PNG of the frame on show, and a
// video of the motion from take-off, at the speed and in the view on show. Where the browser has WebCodecs the
// video is made frame by frame: each frame drawn at its own time and encoded with its own timestamp, so it lasts
// the motion's time whatever the machine's speed (and is made as fast as the machine draws and encodes). Elsewhere
// the canvas is recorded in real time (MediaRecorder), which loses the frames a slow machine cannot draw in time.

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

// Records `canvas` in real time until `progress()` says done (the fallback where frameEncoding finds none); `progress()` gives {share, done} of the motion played.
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

// Codecs tried in order for the frame-by-frame video: H.264 in MP4 (what chat apps play everywhere), else VP9 or
// VP8 in WebM. `level` picks the H.264 level by the frame's size in 16 x 16 macroblocks (3.1: 1280 x 720; 4.0:
// 2048 x 1024; 5.1: 4096 x 2304).
const ENCODINGS = [
  { container: "mp4", muxerCodec: "avc", codec: (w, h) => `avc1.4200${avcLevel(w, h)}`, even: true },
  { container: "webm", muxerCodec: "V_VP9", codec: () => "vp09.00.40.08" },
  { container: "webm", muxerCodec: "V_VP8", codec: () => "vp8" },
];
// A key frame every this many seconds of video, so a player can seek.
const KEY_FRAME_SECONDS = 1;
// Frames waiting in the encoder before drawing pauses for it (bounds the memory a fast draw could fill).
const ENCODE_QUEUE = 4;

// Resolves when the encoder takes a frame from its queue (or after a while, where it announces none).
function dequeued(encoder) {
  return new Promise((resolve) => {
    const wake = () => {
      clearTimeout(timer);
      encoder.removeEventListener?.("dequeue", wake);
      resolve();
    };
    const timer = setTimeout(wake, DEQUEUE_WAIT_MS);
    encoder.addEventListener?.("dequeue", wake);
  });
}
// The longest wait for an encoder's dequeue event (ms): browsers before it existed (Chrome 106) poll at this.
const DEQUEUE_WAIT_MS = 50;

function avcLevel(w, h) {
  const blocks = Math.ceil(w / 16) * Math.ceil(h / 16);
  return blocks <= 3600 ? "1f" : blocks <= 8192 ? "28" : "33";
}

// The encoding this browser makes a `width` x `height` video with frame by frame: {container, muxerCodec, config},
// or null where it has no WebCodecs encoder for any of them.
export async function frameEncoding(width, height) {
  if (!globalThis.VideoEncoder || !globalThis.VideoFrame) return null;
  for (const e of ENCODINGS) {
    if (e.even && (width % 2 || height % 2)) continue;
    const config = {
      codec: e.codec(width, height),
      width,
      height,
      bitrate: VIDEO_BITS_PER_SECOND,
      framerate: VIDEO_FPS,
      // The encoder's fast settings: on a CPU without a video engine its best quality took 0.4 s a frame.
      latencyMode: "realtime",
    };
    const support = await VideoEncoder.isConfigSupported(config).catch(() => ({ supported: false }));
    if (support.supported) return { container: e.container, muxerCodec: e.muxerCodec, config };
  }
  return null;
}

// The frames of a video of `seconds` at VIDEO_FPS and the time each shows: frame k at k / VIDEO_FPS, the last one
// the end itself, so the video lasts `seconds` to within half a frame and ends on the landing.
export function frameTimes(seconds) {
  const count = Math.max(2, Math.round(seconds * VIDEO_FPS));
  return Array.from({ length: count }, (_, k) => (k === count - 1 ? seconds : k / VIDEO_FPS));
}

// Encodes a frame for each of `times` (frameTimes), the k-th drawn on `canvas` by `draw(times[k])` and stamped
// k / VIDEO_FPS s, with `encoding` (from frameEncoding). Resolves to the video, or rejects with an AbortError when
// `signal` aborts (nothing is kept).
export async function encodeFrames(canvas, { encoding, times, draw, onProgress = () => {}, signal }) {
  const { Muxer, ArrayBufferTarget } = await import(
    encoding.container === "mp4" ? "../vendor/mp4-muxer.mjs" : "../vendor/webm-muxer.mjs"
  );
  const { width, height } = encoding.config;
  const video = { codec: encoding.muxerCodec, width, height, frameRate: VIDEO_FPS };
  const muxer =
    encoding.container === "mp4"
      ? new Muxer({ target: new ArrayBufferTarget(), video, fastStart: "in-memory" })
      : new Muxer({ target: new ArrayBufferTarget(), video });
  let failure = null;
  const encoder = new VideoEncoder({
    output: (chunk, meta) => muxer.addVideoChunk(chunk, meta),
    error: (e) => {
      failure = e;
    },
  });
  encoder.configure(encoding.config);
  const frameUs = 1e6 / VIDEO_FPS;
  const aborted = () => new DOMException("recording cancelled", "AbortError");
  try {
    const count = times.length;
    for (let k = 0; k < count; k++) {
      if (signal?.aborted) throw aborted();
      if (failure) throw failure;
      draw(times[k]);
      // Read in the task that drew it, while the canvas still holds the frame.
      const frame = new VideoFrame(canvas, { timestamp: Math.round(k * frameUs), duration: Math.round(frameUs) });
      encoder.encode(frame, { keyFrame: k % (KEY_FRAME_SECONDS * VIDEO_FPS) === 0 });
      frame.close();
      onProgress((k + 1) / count);
      // Let the page breathe (progress, Cancel), then let the encoder catch up: woken as it takes a frame, not by
      // polling, which would take a core from the encoder on a two-core machine.
      await new Promise((resolve) => setTimeout(resolve, 0));
      while (encoder.encodeQueueSize > ENCODE_QUEUE && !failure && !signal?.aborted) await dequeued(encoder);
    }
    await encoder.flush();
    if (failure) throw failure;
    muxer.finalize();
    return new Blob([muxer.target.buffer], { type: `video/${encoding.container}` });
  } finally {
    if (encoder.state !== "closed") encoder.close();
  }
}
