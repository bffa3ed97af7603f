// One benchmark configuration, in a process of its own (V8 tiers and inline caches from one
// configuration would otherwise distort the next). Prints one JSON line of medians (ns/eval).
// Usage: node bench/math-job.mjs '{"n":1000,"pattern":"random","times":"explicit","spacing":"clustered","rounds":7}'
// Patterns: sweep (sorted times), random (uniform in time), by-key (a random segment, then a
// random u in it: as many queries in a short segment as in a long one), sample (the bulk calls).
// "tangents" (a rule, as createSpline takes it) and "keys": "weighted" (every key with weighted
// handles, issue 14) build the module's spline with that rule, measured beside the lecture's
// Catmull-Rom on the same keys and queries ("lecture"), and nothing else.
import { Bezier } from 'bezier-js';
import { CatmullRomCurve3, Vector3 } from 'three';
// BENCH_LIB: another build of the library (an older commit's lib/), to compare two builds alike.
const { createSpline } = await import(process.env.BENCH_LIB ?? '../lib/spline/index.js');
import { benchKeys, spacingRatio } from './spacings.mjs';

const config = JSON.parse(process.argv[2] ?? '{}');
const { n = 1000, pattern = 'random', times: timing = 'uniform', rounds = 7 } = config;
const spacing = timing === 'uniform' ? 'even' : (config.spacing ?? 'near-even');

// Deterministic data: the same keys and queries every run.
const { random, values, keyTimes, start, end } = benchKeys(n, spacing);

const queryCount = pattern === 'sample' ? 1_000_000 : Math.max(200_000, 2 * n);
const queries = new Float64Array(queryCount);
for (let k = 0; k < queryCount; k++) {
  if (pattern === 'sweep' || pattern === 'sample') queries[k] = start + k * ((end - start) / (queryCount - 1));
  else if (pattern === 'random') queries[k] = start + random() * (end - start);
  else {
    const i = Math.min(n - 2, Math.floor(random() * (n - 1)));
    queries[k] = keyTimes[i] + random() * (keyTimes[i + 1] - keyTimes[i]);
  }
}

// --- The minimal reference: per-segment power-form coefficients in one Float64Array, Horner.
function lectureControls(i) {
  const p = (j) => values[Math.min(Math.max(j, 0), n - 1)];
  return [p(i), p(i) + (p(i + 1) - p(i - 1)) / 6, p(i + 1) - (p(i + 2) - p(i)) / 6, p(i + 1)];
}
const coefficients = new Float64Array(4 * (n - 1));
for (let i = 0; i < n - 1; i++) {
  const [b0, b1, b2, b3] = lectureControls(i);
  coefficients.set([b0, 3 * (b1 - b0), 3 * (b0 - 2 * b1 + b2), b3 - b0 + 3 * (b1 - b2)], 4 * i);
}
let refLast = 0;
function referenceBinary(t) {
  let lo = 0;
  let hi = n - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >>> 1;
    if (keyTimes[mid] <= t) lo = mid;
    else hi = mid;
  }
  const u = (t - keyTimes[lo]) / (keyTimes[lo + 1] - keyTimes[lo]);
  const j = 4 * lo;
  return coefficients[j] + u * (coefficients[j + 1] + u * (coefficients[j + 2] + u * coefficients[j + 3]));
}
function referenceSweep(t) {
  let i = refLast;
  if (t < keyTimes[i]) i = 0;
  while (i < n - 2 && t >= keyTimes[i + 1]) i++;
  refLast = i;
  const u = (t - keyTimes[i]) / (keyTimes[i + 1] - keyTimes[i]);
  const j = 4 * i;
  return coefficients[j] + u * (coefficients[j + 1] + u * (coefficients[j + 2] + u * coefficients[j + 3]));
}
function referenceFloor(t) {
  let i = Math.floor((t - start) / ((end - start) / (n - 1)));
  if (i > n - 2) i = n - 2;
  else if (i < 0) i = 0;
  const u = (t - start) / ((end - start) / (n - 1)) - i;
  const j = 4 * i;
  return coefficients[j] + u * (coefficients[j + 1] + u * (coefficients[j + 2] + u * coefficients[j + 3]));
}

// --- This module.
const ruleRow = config.tangents !== undefined || config.keys === 'weighted';
const plainKeys = () => Array.from(values, (p, i) => ({ t: keyTimes[i], p }));
// Weighted handles: flat, a weight of 1/2 leaving each key and 1/4 arriving, so time is a cubic of u everywhere.
const ruleKeys = () =>
  config.keys === 'weighted' ? plainKeys().map((k) => ({ ...k, in: { slope: 0, weight: 0.25 }, out: { slope: 0, weight: 0.5 } })) : plainKeys();
const spline =
  timing === 'uniform'
    ? createSpline({ values: Array.from(values), t0: 0, dt: 1 }, ruleRow ? { tangents: config.tangents } : undefined)
    : ruleRow
      ? createSpline(ruleKeys(), { tangents: config.tangents })
      : createSpline(plainKeys());
const lectureSpline = ruleRow ? (timing === 'uniform' ? createSpline({ values: Array.from(values), t0: 0, dt: 1 }) : createSpline(plainKeys())) : null;

// --- three.js: uniform in the point index, so it serves uniform times only.
const curve = new CatmullRomCurve3(Array.from(values, (p, i) => new Vector3(i, p, 0)), false, 'catmullrom', 0.5);
const target = new Vector3();

// --- bezier-js: one Bezier per segment, found by binary search (or floor for uniform times).
// Only for the two spacings of the older runs: the other rows would add minutes for no new fact.
const bezierMemoryLimit = 100_000;
const segments = [];
if (n <= bezierMemoryLimit && (spacing === 'even' || spacing === 'near-even') && pattern !== 'sample') {
  for (let i = 0; i < n - 1; i++) {
    const [b0, b1, b2, b3] = lectureControls(i);
    const a = keyTimes[i];
    const h = keyTimes[i + 1] - a;
    segments.push(new Bezier(a, b0, a + h / 3, b1, a + (2 * h) / 3, b2, a + h, b3));
  }
}
function bezierJs(t) {
  let lo = 0;
  let hi = n - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >>> 1;
    if (keyTimes[mid] <= t) lo = mid;
    else hi = mid;
  }
  return segments[lo].compute((t - keyTimes[lo]) / (keyTimes[lo + 1] - keyTimes[lo])).y;
}

// Each contender gets a loop of its own, so no call site sees more than one callee.
let sink = 0;
const loops = {
  module() {
    let s = 0;
    for (let k = 0; k < queryCount; k++) s += spline.evaluate(queries[k]);
    sink += s;
  },
  lecture() {
    let s = 0;
    for (let k = 0; k < queryCount; k++) s += lectureSpline.evaluate(queries[k]);
    sink += s;
  },
  reference() {
    let s = 0;
    refLast = 0;
    if (pattern === 'sweep') for (let k = 0; k < queryCount; k++) s += referenceSweep(queries[k]);
    else for (let k = 0; k < queryCount; k++) s += referenceBinary(queries[k]);
    sink += s;
  },
  floor() {
    let s = 0;
    for (let k = 0; k < queryCount; k++) s += referenceFloor(queries[k]);
    sink += s;
  },
  three() {
    let s = 0;
    const span = end - start;
    for (let k = 0; k < queryCount; k++) s += curve.getPoint((queries[k] - start) / span, target).y;
    sink += s;
  },
  bezierjs() {
    if (segments.length === 0) return;
    let s = 0;
    for (let k = 0; k < queryCount; k++) s += bezierJs(queries[k]);
    sink += s;
  },
};
// The bulk calls against a loop of evaluate over the same sorted points (sampleRange's own points).
const out = new Float64Array(queryCount);
const bulkLoops = {
  loop() {
    for (let k = 0; k < queryCount; k++) out[k] = spline.evaluate(queries[k]);
    sink += out[queryCount >> 1];
  },
  sampleRange() {
    spline.sampleRange(start, end, queryCount, out);
    sink += out[queryCount >> 1];
  },
  sample() {
    spline.sample(queries, out);
    sink += out[queryCount >> 1];
  },
};
if (pattern === 'sample') Object.assign(loops, bulkLoops);
const contenders =
  pattern === 'sample'
    ? Object.keys(bulkLoops)
    : ruleRow
      ? ['module', 'lecture']
      : Object.keys(loops).filter((name) => name !== 'lecture' && !(name === 'three' && timing !== 'uniform') && !(name === 'bezierjs' && segments.length === 0));

// The clock is this process's CPU time, not the wall clock: on a shared machine with more
// runnable processes than cores, wall time counts the time this process waits for a core
// (measured here at a load average of 12 on 2 cores: the same loop from 4 to 23 ns/eval).
// A round repeats the loop to a million evaluations or more, well above the clock's microsecond.
const cpuNs = () => {
  const { user, system } = process.cpuUsage();
  return (user + system) * 1000;
};
const repeat = Math.max(1, Math.ceil(1_000_000 / queryCount));
const samples = Object.fromEntries(contenders.map((name) => [name, []]));
for (const name of contenders) loops[name](); // warm-up
for (let round = 0; round < rounds; round++) {
  for (const name of contenders) {
    const t0 = cpuNs();
    for (let k = 0; k < repeat; k++) loops[name]();
    samples[name].push((cpuNs() - t0) / (repeat * queryCount));
  }
}
const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length ? s[(s.length - 1) >> 1] : null;
};
const result = { n, pattern, times: timing, spacing, ratio: spacingRatio(keyTimes), queries: queryCount, sink: Number.isFinite(sink) };
for (const name of contenders) result[name] = median(samples[name]);
console.log(JSON.stringify(result));
