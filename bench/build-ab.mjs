// Construction A/B in one process (issue 16, sixth stop): createSpline at 10⁵ keys from each of
// several copies of lib/, builds interleaved in an order shuffled each round (alternating A, B
// lined up with the collector's rhythm: an A/A run read 0.87), median ms of process CPU time.
// BENCH_AB_PARTS=1 times the parts the grid and the guess build instead (timeGuess, guessMode, gridFor).
// Usage: node bench/build-ab.mjs /tmp/lib-a /tmp/lib-b   (run it again with the copies swapped)
import { benchKeys } from './spacings.mjs';

const libs = process.argv.slice(2);
const parts = process.env.BENCH_AB_PARTS === '1';
const load = (lib, file) => import(`${lib}/spline/${file}`);
const mods = await Promise.all(
  libs.map(async (lib) => (parts ? { ...(await load(lib, 'segment-search.js')), ...(await load(lib, 'time-guess.js')) } : load(lib, 'index.js'))),
);
const n = Number(process.env.BENCH_N ?? 100000);
const rounds = Number(process.env.BENCH_ROUNDS ?? 121);
const cpuMs = () => {
  const { user, system } = process.cpuUsage();
  return (user + system) / 1000;
};
let seed = 12345;
let sink = 0;
const median = (v) => v.sort((a, b) => a - b)[v.length >> 1];

/** Median ms of `run(module)` per module, interleaved, the first fifth of the rounds as warm-up. */
function measure(run, repeat) {
  const ms = mods.map(() => []);
  for (let k = 0; k < rounds; k++) {
    const order = mods.map((_, j) => j);
    seed = (seed * 1103515245 + 12345) >>> 0;
    if (seed & 0x10000) order.reverse();
    for (const j of order) {
      const t0 = cpuMs();
      for (let r = 0; r < repeat; r++) sink += run(mods[j]);
      if (k >= rounds / 5) ms[j].push((cpuMs() - t0) / repeat);
    }
  }
  return ms.map(median);
}

for (const spacing of (process.env.BENCH_SPACINGS ?? 'near-even,jitter').split(',')) {
  const { values, keyTimes } = benchKeys(n, spacing);
  const rows = [];
  if (parts) {
    const guess = mods[0].timeGuess(keyTimes);
    rows.push(['timeGuess', measure((m) => m.timeGuess(keyTimes).knots[3], 5)]);
    rows.push(['guessMode', measure((m) => m.guessMode(keyTimes, guess).length, 5)]);
    rows.push(['gridFor', measure((m) => m.gridFor(keyTimes, 'even').first[5], 5)]);
  } else {
    const keys = Array.from(values, (p, i) => ({ t: keyTimes[i], p }));
    rows.push(['createSpline', measure((m) => m.createSpline(keys).evaluate(keyTimes[1]), 1)]);
  }
  for (const [name, ms] of rows) {
    console.log(`${spacing} ${name}: ${ms.map((x) => x.toFixed(3)).join(' / ')} ms, second ÷ first ${(ms[1] / ms[0]).toFixed(3)}`);
  }
}
if (!Number.isFinite(sink)) console.log('(sink)');
