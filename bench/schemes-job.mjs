// Issue 15's schemes against today's Catmull-Rom, in a process of its own: evaluation (ns per
// evaluate, random times) and construction (ms per createSpline) for one key count and spacing.
// Usage: node bench/schemes-job.mjs '{"n":100000,"times":"explicit","spacing":"near-even","rounds":7}'
// Natural splines share Catmull-Rom's coefficient table and evaluate path; the B-spline has its own
// segments (n + 1 of them, not on the key times) found by bisection, and solves t(u) = t where time
// is not linear in u.
const { createSpline } = await import(process.env.BENCH_LIB ?? '../lib/spline/index.js');
import { benchKeys } from './spacings.mjs';

const config = JSON.parse(process.argv[2] ?? '{}');
const { n = 1000, times: timing = 'uniform', rounds = 7 } = config;
const spacing = timing === 'uniform' ? 'even' : (config.spacing ?? 'near-even');

const { random, values, keyTimes, start, end } = benchKeys(n, spacing);
const queryCount = Math.max(200_000, 2 * n);
const queries = Float64Array.from({ length: queryCount }, () => start + random() * (end - start));
const keys = timing === 'uniform' ? { values: Array.from(values), start: 0, dt: 1 } : Array.from(values, (p, i) => ({ t: keyTimes[i], p }));

const SCHEMES = { 'catmull-rom': {}, natural: { interpolation: 'natural' }, 'b-spline': { interpolation: 'b-spline' } };
const cpuNs = () => {
  const { user, system } = process.cpuUsage();
  return (user + system) * 1000;
};
const median = (xs) => [...xs].sort((a, b) => a - b)[(xs.length - 1) >> 1];

// Each scheme its own loop, so no call site sees two spline classes.
const LOOPS = {
  'catmull-rom'(spline) {
    let s = 0;
    for (let k = 0; k < queries.length; k++) s += spline.evaluate(queries[k]);
    return s;
  },
  natural(spline) {
    let s = 0;
    for (let k = 0; k < queries.length; k++) s += spline.evaluate(queries[k]);
    return s;
  },
  'b-spline'(spline) {
    let s = 0;
    for (let k = 0; k < queries.length; k++) s += spline.evaluate(queries[k]);
    return s;
  },
};

// The minimal construction, for a side-by-side figure: the keys read into two Float64Arrays and the
// lecture's power-form records [t_i, t_{i+1}, c0..c3] written in one loop (no index, no checks).
function referenceBuild() {
  const count = values.length;
  const p = new Float64Array(count);
  const t = new Float64Array(count);
  for (let i = 0; i < count; i++) {
    p[i] = timing === 'uniform' ? keys.values[i] : keys[i].p;
    t[i] = timing === 'uniform' ? i : keys[i].t;
  }
  const c = new Float64Array(6 * (count - 1));
  for (let i = 0; i < count - 1; i++) {
    const b0 = p[i];
    const b3 = p[i + 1];
    const b1 = b0 + (b3 - p[i > 0 ? i - 1 : 0]) / 6;
    const b2 = b3 - (p[i + 2 < count ? i + 2 : count - 1] - b0) / 6;
    const r = 6 * i;
    c[r] = t[i];
    c[r + 1] = t[i + 1];
    c[r + 2] = b0;
    c[r + 3] = 3 * (b1 - b0);
    c[r + 4] = 3 * (b0 - 2 * b1 + b2);
    c[r + 5] = b3 - b0 + 3 * (b1 - b2);
  }
  return c;
}

let sink = 0;
const result = { n, times: timing, spacing };
// Construction is timed warm: WARM_BUILDS untimed first (the JIT, and the allocator's reuse of
// freed tables: a fresh 5 MB table on this VM costs ~10 ms of page faults the first times). The
// schemes take turns, build by build and then round by round of evaluation: run one after the
// other, whichever came second measured up to 1.6× slower at the same code (the same table and
// hot path for Catmull-Rom and natural), an artefact of the order, not of the scheme.
const WARM_BUILDS = 15;
const names = Object.keys(SCHEMES);
const builds = Object.fromEntries(names.map((name) => [name, []]));
const splines = {};
for (let round = 0; round < WARM_BUILDS + rounds; round++) {
  for (const name of names) {
    const t0 = cpuNs();
    const spline = createSpline(keys, SCHEMES[name]);
    const ms = (cpuNs() - t0) / 1e6;
    sink += spline.evaluate(start);
    splines[name] = spline;
    if (round >= WARM_BUILDS) builds[name].push(ms);
  }
}
const repeat = Math.max(1, Math.ceil(1_000_000 / queryCount));
const evals = Object.fromEntries(names.map((name) => [name, []]));
for (const name of names) sink += LOOPS[name](splines[name]);
for (let round = 0; round < rounds; round++) {
  for (const name of names) {
    const loop = LOOPS[name];
    const spline = splines[name];
    const t0 = cpuNs();
    for (let k = 0; k < repeat; k++) sink += loop(spline);
    evals[name].push((cpuNs() - t0) / (repeat * queryCount));
  }
}
for (const name of names) result[name] = { evaluate: median(evals[name]), build: median(builds[name]) };
{
  // The reference build beside Catmull-Rom's, interleaved, in the same process.
  const reference = [];
  const module = [];
  for (let round = 0; round < WARM_BUILDS + rounds; round++) {
    let t0 = cpuNs();
    sink += referenceBuild()[2];
    const r = (cpuNs() - t0) / 1e6;
    t0 = cpuNs();
    sink += createSpline(keys).evaluate(start);
    const m = (cpuNs() - t0) / 1e6;
    if (round < WARM_BUILDS) continue;
    reference.push(r);
    module.push(m);
  }
  result.buildReference = median(reference);
  result.buildBeside = median(module);
}
result.sink = Number.isFinite(sink);
console.log(JSON.stringify(result));
