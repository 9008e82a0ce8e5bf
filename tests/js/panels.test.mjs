// The panels' logic that needs no page: report rows, mean joint loads, the body table's values, the take-off.
import assert from "node:assert/strict";
import { test } from "node:test";
import { paramsWithValues } from "../../www/body.js";
import { jointMap } from "../../www/capture.js";
import { meanLoad } from "../../www/forces.js";
import { iterationCount, reportRows, statusWords, verdictLines } from "../../www/numbers.js";
import { validShow } from "../../www/playback.js";
import { captureProblemText, moveProblemText, paramProblemText, warningText } from "../../www/problems.js";
import { initialSession } from "../../www/state.js";
import { FLIGHT_RANGE, flightHeights, withTakeoff } from "../../www/takeoff.js";
import { inLanguage } from "./support/language.mjs";

test("the report shows the solver's rows only after an optimisation, with its status", async () => {
  const before = {
    keyframes: 5,
    variables: 264,
    constraints: 89,
    flight_time: 2.04,
    objective: 116.5,
    mean_root_wrench: 6.6,
  };
  assert.equal(reportRows(before, null).length, 6);
  const after = {
    objective_after: 0.09,
    mean_root_wrench_after: 0.16,
    iterations: 3,
    seconds: 0.1,
    max_violation: 0,
    status: "stalled",
  };
  const rows = reportRows(before, after);
  assert.equal(rows.length, 10);
  assert.deepEqual(rows.at(-1).slice(1), ["", statusWords("stalled")]);
  assert.equal(rows.find((r) => r[3] === "objective")[2], "0.090");
  assert.equal(
    rows.find((r) => r[3] === "technique" || r[3] === "unmet"),
    undefined,
    "no technique, no row",
  );
  const changes = [
    { joint: "shoulder_l", axis: "abduction", degrees: 24.2, time: 0.62 },
    { joint: "lumbar", axis: "flexion", degrees: -8.4, time: 1.3 },
  ];
  const unmet = [{ kind: "keyframe", keyframe: 3, degrees: 4.2, somersault: 1, tilt: -2, twist: 3.5, tolerance: 3 }];
  const steered = reportRows(before, { ...after, technique: changes, unmet });
  const words = steered.filter((r) => r[3] === "technique").map((r) => r[2]);
  assert.deepEqual(words, ["left shoulder: 24° more abduction at 0.62 s", "lower back: 8° less flexion at 1.30 s"]);
  assert.match(steered.find((r) => r[3] === "unmet")[2], /^keyframe 3: orientation missed by 4\.2°/);
  const { unmetText } = await import("../../www/numbers.js");
  const strength = { kind: "strength", joint: "lumbar", share: 1.184, time: 0.41 };
  const range = { kind: "range", joint: "knee_l", axis: "abduction", degrees: 2.04 };
  assert.equal(unmetText(strength), "lower back needs 1.18× its strength at 0.41 s (its axes combined)");
  assert.equal(unmetText(range), "left knee abduction goes 2.0° past its range");
  // What holds a keyframe missed: the poses at their bound as runs of keyframes, a gap, the landing's height.
  const held = [
    { kind: "gap", keyframe: 1, seconds: 0.04 },
    ...[3, 4, 5, 6, 8].map((keyframe) => ({ kind: "pose", keyframe, bound: 5 })),
    { kind: "pose", keyframe: 10, bound: 0 },
    { kind: "landing_rise", bound: 0.02 },
  ];
  const missed = { ...unmet[0], held };
  assert.equal(
    unmetText(missed).split("; ").pop(),
    "held by the poses at keyframes 3-6, 8 at their 5° bound, the poses at keyframes 10, locked, " +
      "keyframes 1 and 2 at the 0.04 s least gap, the landing pose's height at its 0.02 m bound",
  );
  assert.match(unmetText({ ...unmet[0], held: [] }), /no bound holds it/);
  await inLanguage("zh", async () => {
    assert.match(unmetText(strength), /1\.18 倍/);
    assert.ok(!/[A-Za-z]{3,}/.test(unmetText(range)), unmetText(range));
    assert.ok(!/[A-Za-z]{3,}/.test(unmetText(missed)), unmetText(missed));
  });
});

test("every status the core reports has its own words, and only converged claims the tolerances", () => {
  const statuses = [
    "converged",
    "stalled",
    "infeasible",
    "iteration_limit",
    "time_limit",
    "cancelled",
    "invalid_start",
  ];
  const words = statuses.map(statusWords);
  assert.equal(new Set(words).size, statuses.length);
  for (const [i, w] of words.entries()) {
    assert.ok(w !== statuses[i] || w === "cancelled", `${statuses[i]} has no words`);
  }
  assert.deepEqual(
    words.map((w) => /tolerances were met/.test(w)),
    statuses.map((s) => s === "converged"),
  );
  assert.equal(statusWords("something_new"), "something_new");
  assert.equal(iterationCount(1), "1 iteration");
  assert.equal(iterationCount(12), "12 iterations");
});

test("the physics check reads as three verdicts with the numbers that decide them and folded reasons", () => {
  const check = {
    residual: { wrench_rms: 7.557, wrench_rms_over_weight: 0.011 },
    angular_momentum: { change_percent: 8.77 },
    turns: { somersault: 360, twist: 180, design_somersault: 360, design_twist: 540 },
    verdict: {
      newton: false,
      humanly_possible: true,
      skill_kept: false,
      findings: Array.from({ length: 9 }, (_, i) => ({ kind: "momentum", change_percent: i, limit_percent: 0.1 })),
    },
  };
  const { lines, reasons, hidden } = verdictLines(check);
  assert.deepEqual(
    lines.map((l) => [l.key, l.ok]),
    [
      ["newton", false],
      ["human", true],
      ["skill", false],
    ],
  );
  assert.equal(
    lines[2].text,
    "The designed skill: changed: somersault 1.00 turns (design 1.00), twist 0.50 turns (design 1.50)",
  );
  assert.match(
    lines[0].text,
    /^Does not obey Newton's laws in flight: .* 7\.557 \(1\.10 % of body weight\), .* 8\.77 %$/,
  );
  assert.equal(reasons.length + hidden, 9);
  assert.ok(hidden > 0 && reasons[0].includes("changes by 0.0 %"), reasons[0]);
  assert.deepEqual(verdictLines(undefined).lines, []);
});

test("a humanly possible verdict names the hardest joint and the hands' hold on the shins", async () => {
  const check = {
    residual: { wrench_rms: 0, wrench_rms_over_weight: 0 },
    angular_momentum: { change_percent: 0 },
    turns: { somersault: 720, twist: 540, design_somersault: 720, design_twist: 540 },
    verdict: { newton: true, humanly_possible: true, skill_kept: true, findings: [] },
    joint_moments: [
      { joint: "lumbar", direction: "flexion", moment: 96.2, ratio: 0.64 },
      { joint: "neck", direction: "flexion", moment: 25.6, ratio: 0.641 },
    ],
    hardest_joint: { joint: "neck", direction: "flexion", moment: 25.6, ratio: 0.641 },
    grips: [
      { hand: "left", held_seconds: 0.24, peak_force: 114.2 },
      { hand: "right", held_seconds: 0.22, peak_force: 148.6 },
    ],
  };
  const human = () => verdictLines(check).lines[1].text;
  assert.match(
    human(),
    /^Humanly possible: .*; the hardest joint, neck, needs 64 % of a strong athlete's strength, its axes combined \(mostly flexion: 26 N m\); the hands hold the shins for 0\.24 s, pulling up to 149 N$/,
  );
  await inLanguage("zh", async () => {
    assert.match(
      human(),
      /最吃力的关节为颈，需要强壮运动员能力的 64 %，各轴合计（主要为屈：26 N·m）；?.*双手抱小腿 0\.24 秒，拉力至多 149 N$/,
    );
  });
  check.grips = [{ hand: "left", held_seconds: 0, peak_force: 0 }];
  assert.ok(!human().includes("shins"), human());
  check.verdict.humanly_possible = false;
  assert.equal(human(), "Not humanly possible as it stands");
});

test("each finding of the check is worded with its joint, direction and numbers, in either language", async () => {
  const { findingText } = await import("../../www/numbers.js");
  const hip = {
    kind: "joint_moment",
    joint: "hip_r",
    direction: "extension",
    moment: -378.2,
    time: 0.02,
    ratio: 1.51,
    limit: 250,
  };
  assert.equal(
    findingText(hip),
    "right hip: needs 1.51× what a strong athlete has at 0.02 s, its axes combined (mostly extension: 378 N m, strength 250 N m)",
  );
  const knee = {
    kind: "joint_range",
    joint: "knee_l",
    axis: "flexion",
    least: -20,
    greatest: 10,
    excess: 15,
    range: [-5, 150],
  };
  assert.match(findingText(knee), /^left knee flexion: -20\.0° to 10\.0°, 15\.0° past its range -5° to 150°$/);
  const bed = { kind: "contact", when: "take-off", surface: "bed", clearance: -0.07, limit: 0.03 };
  assert.equal(findingText(bed), "take-off: the lowest point is 0.07 m below the bed (at most 0.03 m)");
  const grip = { kind: "grip", hand: "left", force: 512.4, time: 0.41, ratio: 1.28, limit: 400 };
  assert.equal(findingText(grip), "left hand on its shin: pulls 512 N at 0.41 s, 1.3× a firm grip (400 N)");
  const jump = { kind: "takeoff_speed", speed: 25.04, rise: 31.9, limit: 11 };
  assert.equal(
    findingText(jump),
    "take-off: the centre of mass leaves at 25.0 m/s and rises 31.9 m, faster than a human takes off (at most 11 m/s)",
  );
  await inLanguage("zh", async () => {
    assert.equal(findingText(jump), "起跳：重心以 25.0 米/秒离开、升高 31.9 米，快于人的起跳（至多 11 米/秒）");
    assert.match(findingText(hip), /^右髋：0\.02 秒时需要强壮运动员能力的 1\.51 倍，各轴合计（主要为伸：378 N·m/);
    assert.ok(!/[A-Za-z]{3,}/.test(findingText(bed)), findingText(bed));
    assert.equal(findingText(grip), "左手抱小腿：0.41 秒时拉力 512 N，是有力握持（400 N）的 1.3 倍");
  });
});

test("a parameter problem is worded from the worker's data in the page's language, naming segment and field", async () => {
  const negative = {
    segment: "thigh_r",
    field: "mass",
    message: "segment 'thigh_r', mass: must be positive, got -3",
    reason: { kind: "not_positive", value: -3 },
  };
  const heavy = {
    segment: "shank_l",
    field: "inertia[y]",
    message: "x",
    reason: { kind: "too_large", value: 90, max: 50, unit: "kg m^2" },
  };
  const flat = { segment: "head", field: "inertia", message: "x", reason: { kind: "inertia", axis: "z" } };
  const file = {
    segment: null,
    field: "format",
    message: 'format: expected "salto-params/1", got "x"',
    reason: { kind: "other" },
  };
  assert.equal(paramProblemText(negative), "right thigh, mass: must be more than 0, got -3");
  assert.equal(paramProblemText(heavy), "left shank, moment of inertia about y: at most 50 kg m², got 90");
  assert.match(paramProblemText(flat), /^head, moments of inertia: the moment about z is larger/);
  assert.equal(paramProblemText(file), file.message, "a file's structure keeps the core's words");
  await inLanguage("zh", async () => {
    for (const p of [negative, heavy, flat]) {
      const text = paramProblemText(p);
      assert.ok(!/[A-Za-z]{3,}/.test(text), text);
    }
    assert.equal(paramProblemText(negative), "右大腿，质量：必须大于 0，当前为 -3");
  });
});

test("an import warning is worded from the core's data in either language", async () => {
  const w = { kind: "not_ballistic", rms: 0.1234, limit: 0.05 };
  assert.match(warningText(w), /strays 0\.123 m \(RMS\) from one ballistic arc \(more than 0\.05 m\)/);
  await inLanguage("zh", async () => {
    assert.ok(!/[A-Za-z]{3,}/.test(warningText(w)), warningText(w));
    assert.match(warningText(w), /0\.123/);
  });
});

test("a refused move is worded from the core's problem in either language, joints and keyframes named", async () => {
  const step = {
    kind: "step_too_large",
    keyframe: 2,
    joint: "shoulder_l",
    degrees: 175.00001,
    max: 170.00000000000003,
  };
  const order = { kind: "times", problem: { kind: "not_increasing", keyframe: 4, time: 0.05, previous_time: 0.65 } };
  const close = { kind: "too_close", keyframe: 1, gap: 0.01, min: 0.04 };
  const unknown = { kind: "some_new_kind" };
  assert.equal(
    moveProblemText(step),
    "keyframes 2 and 3: the left shoulder turns 175° (at most 170°); add a keyframe between them",
  );
  assert.equal(
    moveProblemText(order),
    "keyframe times must increase: keyframe 4 at 0.05 s is not after keyframe 3 at 0.65 s",
  );
  assert.match(moveProblemText(close), /^keyframes 1 and 2 are 0\.01 s apart/);
  assert.equal(moveProblemText(unknown, "the core's words"), "the core's words", "a kind the page has no words for");
  await inLanguage("zh", async () => {
    for (const p of [step, order, close]) assert.ok(!/[A-Za-z]{3,}/.test(moveProblemText(p)), moveProblemText(p));
    assert.match(moveProblemText(step), /左肩转动 175°/);
  });
});

test("a refused capture is worded from the core's problem in either language, line and file words kept", async () => {
  const word = {
    kind: "bvh",
    line: 4,
    problem: { kind: "not_a_number", item: { kind: "offset", axis: "z" }, text: "zero" },
  };
  const cut = {
    kind: "bvh",
    line: 9,
    problem: { kind: "truncated", expected: { kind: "closing", joint: "Chest" } },
  };
  const unmapped = { kind: "unmapped", segments: ["thigh_l", "shank_l"], joints: ["Hips", "Femur_L"] };
  const unknown = { kind: "unknown_segment", segment: "tail", segments: ["pelvis", "thigh_l"] };
  const close = { kind: "keyframes_too_close", first: 3, second: 4, gap: 0.0083333, min: 0.04 };
  const step = {
    kind: "move",
    problem: { kind: "step_too_large", keyframe: 1, joint: "knee_l", degrees: 175, max: 170 },
  };
  assert.equal(captureProblemText(word), "line 4: OFFSET z: 'zero' is not a number");
  assert.equal(
    captureProblemText(cut),
    "line 9: the file ends where the '}' that closes joint 'Chest' should come (cut short?)",
  );
  assert.match(
    captureProblemText(unmapped),
    /^no capture joint found for the left thigh \(thigh_l\), left shank \(shank_l\);/,
  );
  assert.match(captureProblemText(unmapped), /The capture's joints: Hips, Femur_L$/);
  assert.match(captureProblemText(unknown), /^joint map: there is no segment tail; the segments are pelvis, thigh_l$/);
  assert.match(captureProblemText(close), / are 0\.01 s apart; keyframes must be at least 0\.04 s apart$/);
  assert.match(
    captureProblemText(step),
    /^keyframes 1 and 2: the left knee turns 175°/,
    "a move's problem in the move's words",
  );
  assert.equal(captureProblemText({ kind: "new_kind" }, "the core's words"), "the core's words");
  const bvhKind = { kind: "bvh", line: 2, problem: { kind: "new_kind" } };
  assert.equal(
    captureProblemText(bvhKind, "BVH line 2: the core's words"),
    "BVH line 2: the core's words",
    "the core's message, which names the line, stands whole",
  );
  await inLanguage("zh", async () => {
    // The file's own words (OFFSET, joint and segment names) stay as the file and the joint map write them.
    const fileWords = /\b(OFFSET|zero|Chest|Hips|Femur_L|thigh_l|shank_l|pelvis|tail)\b/g;
    for (const p of [word, cut, unmapped, unknown, close, step]) {
      const text = captureProblemText(p);
      assert.ok(!/[A-Za-z]{3,}/.test(text.replace(fileWords, "")), text);
    }
    assert.equal(captureProblemText(word), "第 4 行：OFFSET z：“zero”不是数字");
    assert.match(captureProblemText(unmapped), /^找不到左大腿 \(thigh_l\), 左小腿 \(shank_l\)对应的捕捉关节/);
  });
});

test("a joint map is an object of names; anything else is refused in the page's words", async () => {
  assert.deepEqual(jointMap('{"thigh_l": "LThigh"}'), { thigh_l: "LThigh" });
  for (const bad of ["{", "[]", "3", "null", '{"thigh_l": 3}'])
    assert.throws(() => jointMap(bad), /^Error: joint map: write it/);
  await inLanguage("zh", async () => assert.throws(() => jointMap("{"), /^Error: 关节映射/));
});

test("a joint's mean load is the mean of its force or moment norm over the samples", () => {
  // Two segments (the root and one joint) x 6 floats per sample; the root's entry must not be read for joint 1.
  const sample = (f, m) => [99, 99, 99, 99, 99, 99, f, 0, 0, 0, m, 0];
  const view = { times: [0, 1, 2], loads: Float32Array.from([sample(3, 4), sample(-5, 0), sample(0, -8)].flat()) };
  assert.equal(meanLoad({ view }, 1, 0), (3 + 5 + 0) / 3);
  assert.equal(meanLoad({ view }, 1, 3), (4 + 0 + 8) / 3);
  assert.equal(meanLoad({ view }, 0, 0), Math.hypot(99, 99, 99));
});

test("the body table's values: numbers as numbers, anything else named for the worker's check", () => {
  const params = { segments: [{ name: "thigh_r", mass: 10, inertia: [1, 1, 0.1], length: 0.4 }] };
  const p = paramsWithValues(params, [{ segment: "thigh_r", values: ["12.5", "", "abc", "1e400", "0.41"] }]);
  assert.deepEqual(p.segments[0], {
    name: "thigh_r",
    mass: 12.5,
    inertia: ["not a number", "not a number", "not a number"],
    length: 0.41,
  });
  assert.equal(params.segments[0].mass, 10, "the set in use is not changed");
  // The worker reads the set as JSON: every value must survive it (NaN or Infinity would arrive as null).
  assert.deepEqual(JSON.parse(JSON.stringify(p)), p);
});

test("peak and landing heights follow the ballistic formulas", () => {
  const g = 9.81;
  const h = flightHeights(1, 10, 2.04, g);
  assert.ok(Math.abs(h.peak - (1 + 100 / (2 * g))) < 1e-12);
  assert.ok(Math.abs(h.landing - (1 + 10 * 2.04 - 0.5 * g * 2.04 ** 2)) < 1e-12);
  assert.equal(flightHeights(1, -1, 0.5, g).peak, 1, "moving down: the take-off is the peak");
});

test("a new take-off rescales every keyframe time to the new flight; bad values are refused", () => {
  const spec = { flight_time: 2, keyframes: [{ t: 0 }, { t: 0.5 }, { t: 2 }], takeoff: {} };
  const r = withTakeoff(spec, [0, 1, 0], [0, 9, 0], 1.5);
  assert.deepEqual(
    r.spec.keyframes.map((k) => k.t),
    [0, 0.375, 1.5],
  );
  assert.equal(r.spec.flight_time, 1.5);
  assert.equal(r.spec.keep_flight_time, true, "a flight time the user sets is kept");
  assert.equal(
    withTakeoff(spec, [0, 1, 0], [0, 8, 0], 2).spec.keep_flight_time,
    undefined,
    "only the velocity changed",
  );
  assert.equal(spec.flight_time, 2, "the move in use is not changed");
  assert.match(withTakeoff(spec, [0, Number.NaN, 0], [0, 9, 0], 1.5).problem, /must be numbers/);
  assert.ok(withTakeoff(spec, [0, 1, 0], [0, 9, 0], FLIGHT_RANGE[1]).spec, "the longest flight is allowed");
  for (const T of [FLIGHT_RANGE[0] * 0.99, FLIGHT_RANGE[1] * 1.01, 0, -1, Number.NaN])
    assert.match(withTakeoff(spec, [0, 1, 0], [0, 9, 0], T).problem, /flight time must be from 0.1 to 10 s/);
});

test("a show that is not available falls back to the interpolation", () => {
  const s = initialSession();
  assert.equal(validShow(s, "after"), "before");
  s.after = { view: {} };
  assert.equal(validShow(s, "after"), "after");
  assert.equal(validShow(s, "compare"), "before");
});

test("a detail is shown in brackets only when there is one", async () => {
  const { withDetail } = await import("../../www/dom.js");
  assert.equal(withDetail("WebGPU", "SwiftShader"), "WebGPU (SwiftShader)");
  assert.equal(withDetail("WebGPU", ""), "WebGPU");
  assert.equal(withDetail("WebGL2", undefined), "WebGL2");
});

test("the readout interpolates the turns done, the tilt and the height at the playhead", async () => {
  const { readout, readoutText } = await import("../../www/playback.js");
  // Three samples: take-off at a twist of 180 degrees, then half a back somersault and a quarter twist, then one
  // somersault and half a twist; the centre of mass rises from 1 m to 3 m and comes back.
  const view = {
    times: [0, 1, 2],
    root_angles: Float32Array.from([0, 0, 180, -180, 10, 270, -360, 0, 360]),
    com: Float32Array.from([0, 1, 0, 0, 3, 0, 0, 1, 0]),
  };
  assert.deepEqual(readout(view, 0), { somersault: 0, twist: 0, tilt: 0, height: 1 });
  const mid = readout(view, 1.5);
  assert.deepEqual(
    [mid.somersault, mid.twist, mid.tilt, mid.height].map((x) => Math.round(x * 1000) / 1000),
    [-0.75, 0.375, 5, 2],
  );
  assert.deepEqual(readout(view, 9), readout(view, 2), "past the end reads the landing");
  assert.equal(
    readoutText(readout(view, 2)),
    "somersault -1.00 turns · twist 0.50 turns · tilt 0° · centre of mass 1.00 m high",
  );
  // A landing a hair short of no twist reads no twist, not "-0.00".
  const landed = { somersault: -1, twist: -3e-9, tilt: -0.2, height: 1 };
  assert.equal(readoutText(landed), "somersault -1.00 turns · twist 0.00 turns · tilt 0° · centre of mass 1.00 m high");
});

test("a near-zero curve keeps a y range of at least the least span; a large one keeps its own", async () => {
  const { yRange } = await import("../../www/plots.js");
  const [lo, hi] = yRange(1e-13, 2e-13, 20);
  assert.ok(hi - lo >= 20 && lo <= 0 && hi >= 2e-13, `${lo} ${hi}`);
  const [a, b] = yRange(-300, 500, 20);
  assert.ok(a <= -300 && b >= 500 && b - a < 1.2 * 800, `${a} ${b}`);
  const [c, d] = yRange(100, 105, 20);
  assert.ok(c <= 0 && d >= 105, "zero stays in view, so a curve's size reads against it");
});

test("the playhead sits at its share of a time plot's range, and nowhere outside it", async () => {
  const { playheadShare } = await import("../../www/plots.js");
  assert.equal(playheadShare([0, 1, 2], 1.5), 0.75);
  assert.equal(playheadShare([0.5, 2.5], 0.5), 0);
  assert.equal(playheadShare([0, 2], 2.1), null);
  assert.equal(playheadShare([], 1), null);
  assert.equal(playheadShare([0, 2], null), null);
});

test("a run is plotted at the shared times, interpolated, and blank past its own flight", async () => {
  const { valuesAt } = await import("../../www/forces.js");
  const [times, y] = [
    [0, 1, 2],
    [0, 10, 20],
  ];
  assert.deepEqual(valuesAt(times, y, [0, 0.5, 2, 2.5]), [0, 5, 20, null]);
  assert.deepEqual(valuesAt(times, y, [0, 1, 2]), [0, 10, 20]);
});

test("a video is recorded as MP4 where the browser can, else WebM, and refused where it records neither", async () => {
  const { videoType, videoExtension } = await import("../../www/recorder.js");
  const only =
    (...types) =>
    (type) =>
      types.includes(type);
  assert.equal(videoType(only("video/webm;codecs=vp8", "video/mp4")), "video/mp4");
  assert.equal(videoType(only("video/webm;codecs=vp8", "video/webm")), "video/webm;codecs=vp8");
  assert.equal(videoType(only()), null);
  assert.equal(videoExtension("video/mp4;codecs=avc1"), "mp4");
  assert.equal(videoExtension("video/webm;codecs=vp9"), "webm");
});

test("a video made frame by frame lasts the motion's time to half a frame and ends on the landing", async () => {
  const { frameTimes, VIDEO_FPS } = await import("../../www/recorder.js");
  for (const seconds of [2.04, 1.5, 0.1, 4.08 / 0.25]) {
    const times = frameTimes(seconds);
    assert.ok(Math.abs(times.length / VIDEO_FPS - seconds) <= 0.5 / VIDEO_FPS + 1e-12, `${seconds}: ${times.length}`);
    assert.equal(times[0], 0);
    assert.equal(times.at(-1), seconds, "the last frame shows the landing");
    for (let k = 1; k < times.length - 1; k++) assert.equal(times[k], k / VIDEO_FPS);
  }
});

test("a video is encoded as H.264 in MP4 where the browser can, else VP9 or VP8 in WebM, else not at all", async () => {
  const { frameEncoding } = await import("../../www/recorder.js");
  const kept = { VideoEncoder: globalThis.VideoEncoder, VideoFrame: globalThis.VideoFrame };
  const encodes = (prefix) => ({
    isConfigSupported: async (c) => ({ supported: c.codec.startsWith(prefix) }),
  });
  try {
    globalThis.VideoFrame = class {};
    globalThis.VideoEncoder = encodes("avc1");
    assert.equal((await frameEncoding(1280, 800)).container, "mp4");
    assert.equal(await frameEncoding(1280, 801), null, "H.264 needs an even size; nothing else is encoded here");
    globalThis.VideoEncoder = encodes("vp09");
    const vp9 = await frameEncoding(1281, 801);
    assert.deepEqual([vp9.container, vp9.muxerCodec, vp9.config.width], ["webm", "V_VP9", 1281]);
    globalThis.VideoEncoder = undefined;
    assert.equal(await frameEncoding(1280, 800), null, "no WebCodecs: the real-time recording instead");
  } finally {
    Object.assign(globalThis, kept);
  }
});

test("every word of the page exists in English and Chinese, and every key the page names exists", async () => {
  const { WORDS } = await import("../../www/i18n.js");
  const { readFileSync } = await import("node:fs");
  const [en, zh] = [Object.keys(WORDS.en), Object.keys(WORDS.zh)];
  assert.deepEqual(
    en.filter((k) => !(k in WORDS.zh)),
    [],
    "English keys without Chinese",
  );
  assert.deepEqual(
    zh.filter((k) => !(k in WORDS.en)),
    [],
    "Chinese keys without English",
  );
  const html = readFileSync(new URL("../../index.html", import.meta.url), "utf8");
  const named = [...html.matchAll(/data-i18n(?:-placeholder|-title|-label)?="([^"]+)"/g)].map((m) => m[1]);
  assert.ok(named.length > 50);
  assert.deepEqual(
    named.filter((k) => !(k in WORDS.en)),
    [],
    "keys index.html names that have no words",
  );
});

test("the clip shows offset + t, seeks only when it drifts, and rests outside its own length", async () => {
  const { clipStep, clipTime, PAUSED_DRIFT, PLAYING_DRIFT } = await import("../../www/clip.js");
  assert.equal(clipTime(1.5, 0.5, 10), 2);
  assert.equal(clipTime(1.5, 9, 10), null, "past the clip's end");
  const base = { offset: 1.5, t: 0.5, speed: 0.5, duration: 10 };
  // Paused: any drift over a frame at 60 fps is seeked away.
  assert.equal(clipStep({ ...base, playing: false, current: 2 + 2 * PAUSED_DRIFT }).seek, 2);
  assert.equal(clipStep({ ...base, playing: false, current: 2 + PAUSED_DRIFT / 2 }).seek, null);
  // Playing: the clip runs at the playback's speed and is only corrected past the playing drift.
  const run = clipStep({ ...base, playing: true, current: 2 + PLAYING_DRIFT / 2 });
  assert.deepEqual([run.seek, run.play, run.rate], [null, true, 0.5]);
  assert.equal(clipStep({ ...base, playing: true, current: 2 + 2 * PLAYING_DRIFT }).seek, 2);
  assert.equal(clipStep({ ...base, t: 9, playing: true, current: 3 }).play, false);
});

test("the selected joint's angles at the playhead, interpolated and in anatomical words", async () => {
  const { jointAnglesAt, jointText } = await import("../../www/playback.js");
  // Two samples of two segments: the second segment's knee goes from 10 to 50 degrees of flexion.
  const view = { times: [0, 1], joint_angles: [0, 0, 0, 10, 2, -4, 0, 0, 0, 50, 2, -4] };
  assert.deepEqual(jointAnglesAt(view, 0.5, 1), [30, 2, -4]);
  assert.deepEqual(jointAnglesAt(view, 7, 1), [50, 2, -4], "past the end reads the landing");
  assert.equal(jointText("knee_l", [30, 2, -4]), "left knee: flexion 30°, abduction 2°, rotation -4°");
});

test("an edit with both sides alike sets the other side's joint to the same angles, and only a sided joint", async () => {
  const { mirrorJoint, withAngles } = await import("../../www/editor.js");
  assert.equal(mirrorJoint("hip_l"), "hip_r");
  assert.equal(mirrorJoint("shoulder_r"), "shoulder_l");
  assert.equal(mirrorJoint("neck"), null);
  const spec = { keyframes: [{ t: 0, root: { somersault: 0, tilt: 0, twist: 0 }, joints: { hip_l: [10, 0, 0] } }] };
  const both = withAngles(spec, 0, "hip_l", { 0: 45, 1: 5 }, true);
  assert.deepEqual(both.keyframes[0].joints, { hip_l: [45, 5, 0], hip_r: [45, 5, 0] });
  const one = withAngles(spec, 0, "hip_l", { 0: 45 }, false);
  assert.deepEqual(one.keyframes[0].joints, { hip_l: [45, 0, 0] });
  assert.deepEqual(spec.keyframes[0].joints, { hip_l: [10, 0, 0] }, "the design in use is not changed");
  assert.equal(withAngles(spec, 0, "root", { 0: 90 }, true).keyframes[0].root.somersault, 90);
});

test("a notation's problem is worded from the core's data beside the skill box, in either language", async () => {
  const { notationProblemText } = await import("../../www/skillbox.js");
  const shape = { kind: "not_a_shape", found: "x" };
  const missing = { kind: "not_a_shape", found: "" };
  const count = { kind: "figure_count", quarters: 8, least: 2, most: 2, found: 1 };
  const partial = { kind: "figure_count", quarters: 5, least: 1, most: 2, found: 3 };
  assert.equal(notationProblemText(shape), "x is not a shape: use o, < or /");
  assert.match(notationProblemText(missing), /^end with the shape/);
  assert.equal(notationProblemText(count), "8 quarter somersaults need 2 twist figures (one per somersault), got 1");
  assert.match(notationProblemText(partial), /need 1 or 2 twist figures/);
  await inLanguage("zh", async () => {
    for (const p of [shape, missing, count, partial, { kind: "no_somersault" }]) {
      const text = notationProblemText(p);
      assert.ok(!/[A-Za-z]{3,}/.test(text) && !text.includes("notation_"), text);
    }
    assert.match(notationProblemText(partial), /1 或 2/);
  });
});
