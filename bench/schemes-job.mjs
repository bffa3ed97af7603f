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

let sink = 0;
const result = { n, times: timing, spacing };
for (const [name, options] of Object.entries(SCHEMES)) {
  const builds = [];
  let spline;
  for (let round = 0; round < rounds; round++) {
    const t0 = cpuNs();
    spline = createSpline(keys, options);
    builds.push((cpuNs() - t0) / 1e6);
  }
  const loop = LOOPS[name];
  sink += loop(spline);
  const repeat = Math.max(1, Math.ceil(1_000_000 / queryCount));
  const evals = [];
  for (let round = 0; round < rounds; round++) {
    const t0 = cpuNs();
    for (let k = 0; k < repeat; k++) sink += loop(spline);
    evals.push((cpuNs() - t0) / (repeat * queryCount));
  }
  result[name] = { evaluate: median(evals), build: median(builds) };
}
result.sink = Number.isFinite(sink);
console.log(JSON.stringify(result));
