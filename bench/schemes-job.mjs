// Issue 15's schemes against today's Catmull-Rom, in a process of its own: evaluation (ns per
// evaluate, random times) and construction (ms per createSpline) for one key count and spacing.
// Usage: node bench/schemes-job.mjs '{"n":100000,"times":"explicit","spacing":"near-even","rounds":7}'
// Natural splines share Catmull-Rom's coefficient table and evaluate path; the B-spline has its own
// segments (n + 1 of them, not on the key times) found by bisection, and solves t(u) = t where time
// is not linear in u.
const { createSpline } = await import(process.env.BENCH_LIB ?? '../lib/spline/index.js');
import { PerformanceObserver, performance } from 'node:perf_hooks';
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
// Construction is timed warm: WARM_BUILDS untimed first (the JIT: every deopt of the build's
// functions happens in these), then BUILD_ROUNDS timed. The schemes take turns, build by build and
// then round by round of evaluation: run one after the other, whichever came second measured up to
// 1.6× slower at the same code (the same table and hot path for Catmull-Rom and natural), an
// artefact of the order, not of the scheme.
// At 10⁵ keys a build writes 6.4 MB of fresh tables, and its timing depends on what the process
// allocated and freed before it (issue 16, seventh stop): some builds find that glibc has handed the
// last builds' freed tables back to the kernel and take a page fault per 4 KB (about 1,560 at
// ~12 µs each on this VM: 14–20 ms), and V8 does its marking steps (the 10⁵ live key objects) inside
// whichever build allocates a table while the external memory is over its limit, its concurrent
// marking threads counted by the process CPU clock. A median of 5 builds flipped between those modes
// from one process to the next (2.3–8.7 ms for the same code): the median of BUILD_ROUNDS is the figure.
const WARM_BUILDS = 15;
const BUILD_ROUNDS = Math.max(rounds, 41);
const names = Object.keys(SCHEMES);
const builds = Object.fromEntries(names.map((name) => [name, []]));
const splines = {};
for (let round = 0; round < WARM_BUILDS + BUILD_ROUNDS; round++) {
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
  // Catmull-Rom's build beside the reference build, in the same process, nothing else built
  // meanwhile: as an app rebuilds its spline, the last one alive until the new one replaces it. In
  // blocks of BLOCK builds of one, then of the other: built turn about, the collections that both
  // builds' garbage calls for all fell in Catmull-Rom's builds (it allocates after its tables, the
  // reference's loops do not), one build in two. The target (≤ 2 ms at 10⁵ keys, warm) is
  // the median; beside it, the mean of every build and the shares that took page faults or held a
  // collection's pause, for both, so a slow build is counted, not hidden.
  const BLOCK = 8;
  const BLOCKS = Math.ceil(BUILD_ROUNDS / BLOCK);
  const FAULTED = 100; // pages (400 KB): a build that met fresh memory
  const pageFaults = () => process.resourceUsage().minorPageFault;
  const gcs = [];
  const observer = new PerformanceObserver((list) => {
    for (const e of list.getEntries()) gcs.push([e.startTime, e.startTime + e.duration]);
  });
  observer.observe({ entryTypes: ['gc'] });
  const timed = { reference: [], module: [] };
  const kept = { reference: null, module: null };
  const warm = Math.ceil(WARM_BUILDS / BLOCK);
  for (let block = 0; block < warm + BLOCKS; block++) {
    for (const name of ['reference', 'module']) {
      for (let k = 0; k < BLOCK; k++) {
        const f0 = pageFaults();
        const w0 = performance.now();
        const t0 = cpuNs();
        const built = name === 'reference' ? referenceBuild() : createSpline(keys);
        const ms = (cpuNs() - t0) / 1e6;
        const w1 = performance.now();
        const faults = pageFaults() - f0;
        sink += name === 'reference' ? built[2] : built.evaluate(start);
        kept[name] = built;
        if (block >= warm) timed[name].push({ ms, faulted: faults > FAULTED, w0, w1 });
      }
    }
  }
  sink += kept.reference.length;
  // The gc entries arrive on the event loop.
  await new Promise((resolve) => setTimeout(resolve, 20));
  observer.disconnect();
  const paused = (b) => gcs.some(([s, e]) => s < b.w1 && e > b.w0);
  const mean = (xs) => xs.reduce((a, b) => a + b, 0) / xs.length;
  const share = (xs, test) => xs.filter(test).length / xs.length;
  result.buildReference = median(timed.reference.map((b) => b.ms));
  result.buildBeside = median(timed.module.map((b) => b.ms));
  result.buildMean = { module: mean(timed.module.map((b) => b.ms)), reference: mean(timed.reference.map((b) => b.ms)) };
  result.faultShare = { module: share(timed.module, (b) => b.faulted), reference: share(timed.reference, (b) => b.faulted) };
  result.gcShare = { module: share(timed.module, paused), reference: share(timed.reference, paused) };
}
result.sink = Number.isFinite(sink);
console.log(JSON.stringify(result));
