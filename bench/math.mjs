// npm run bench: every configuration in its own Node process, one table of medians.
import { execFileSync } from 'node:child_process';
import { cpus } from 'node:os';

const sizes = (process.env.BENCH_SIZES ?? '8,1000,100000,1000000').split(',').map(Number);
const rounds = Number(process.env.BENCH_ROUNDS ?? 7);
// Several processes per configuration, each measuring every contender side by side: where V8
// places a process's optimised loop moves its timing by up to 2× from one process to the next
// (same code, same inlining; about half the processes land slow), so one process is a lottery
// ticket. Every contender gets its best process (the minimum of the per-process medians), and the
// ratios are taken between those.
const processes = Number(process.env.BENCH_PROCESSES ?? 5);
const best = (xs) => {
  const s = xs.filter((x) => x != null);
  return s.length ? Math.min(...s) : null;
};
const rows = [];
for (const times of ['uniform', 'explicit']) {
  for (const pattern of ['sweep', 'random']) {
    for (const n of sizes) {
      const runs = [];
      for (let k = 0; k < processes; k++) {
        const out = execFileSync(process.execPath, ['bench/math-job.mjs', JSON.stringify({ n, pattern, times, rounds })], {
          encoding: 'utf8',
          maxBuffer: 1 << 20,
        });
        runs.push(JSON.parse(out.trim().split('\n').pop()));
      }
      const row = { ...runs[0] };
      for (const key of ['module', 'reference', 'floor', 'three', 'bezierjs']) row[key] = best(runs.map((r) => r[key]));
      row.vsReference = row.module / row.reference;
      row.vsFloor = row.module / row.floor;
      rows.push(row);
    }
  }
}

const f = (x, digits = 1) => (x == null ? '—' : x.toFixed(digits));
console.log(`Node ${process.version}, ${cpus()[0]?.model ?? 'unknown CPU'} ×${cpus().length}; ns per evaluation: for each contender the best of ${processes} processes, each the median of ${rounds} rounds; ratios of those`);
console.log('');
console.log('| times | pattern | n | this module | reference | floor ref | three.js | bezier-js | module ÷ reference | module ÷ floor | three.js ÷ module | bezier-js ÷ module |');
console.log('| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |');
for (const r of rows) {
  console.log(
    `| ${r.times} | ${r.pattern} | ${r.n.toLocaleString('en')} | ${f(r.module)} | ${f(r.reference)} | ${f(r.floor)} | ${f(r.three)} | ${f(r.bezierjs)} | ${f(r.vsReference, 2)} | ${f(r.vsFloor, 2)} | ${r.three ? f(r.three / r.module, 1) : '—'} | ${r.bezierjs ? f(r.bezierjs / r.module, 1) : '—'} |`,
  );
}
