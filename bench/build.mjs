// Construction alone, for profiling (`node --cpu-prof bench/build.mjs`): warm builds of one key set,
// then the median and the fastest of the timed ones, ms of process CPU time (background threads included).
// Usage: BENCH_N=100000 BENCH_SPACING=jitter BENCH_OPTIONS='{"interpolation":"natural"}' BENCH_BUILDS=21 node bench/build.mjs
// (BENCH_SPACING=even builds from uniform values; BENCH_LIB as for math-job.mjs.)
import { benchKeys } from './spacings.mjs';

const { createSpline } = await import(process.env.BENCH_LIB ?? '../lib/spline/index.js');
const n = Number(process.env.BENCH_N ?? 100000);
const spacing = process.env.BENCH_SPACING ?? 'near-even';
const options = process.env.BENCH_OPTIONS ? JSON.parse(process.env.BENCH_OPTIONS) : undefined;
const builds = Number(process.env.BENCH_BUILDS ?? 21);
const { values, keyTimes } = benchKeys(n, spacing);
const keys = spacing === 'even' ? { values: Array.from(values), start: 0, dt: 1 } : Array.from(values, (p, i) => ({ t: keyTimes[i], p }));
const cpuMs = () => {
  const { user, system } = process.cpuUsage();
  return (user + system) / 1000;
};
let sink = 0;
for (let k = 0; k < 15; k++) sink += createSpline(keys, options).evaluate(keyTimes[1]);
const ms = [];
for (let k = 0; k < builds; k++) {
  const t0 = cpuMs();
  sink += createSpline(keys, options).evaluate(keyTimes[1]);
  ms.push(cpuMs() - t0);
}
ms.sort((a, b) => a - b);
console.log(`${spacing} ${JSON.stringify(options ?? {})} n = ${n}: median ${ms[ms.length >> 1].toFixed(2)} ms, fastest ${ms[0].toFixed(2)} ms${Number.isFinite(sink) ? '' : ' (sink)'}`);
