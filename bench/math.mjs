// npm run bench: every configuration in its own Node process, one table of medians.
import { execFileSync } from 'node:child_process';
import { cpus } from 'node:os';

const sizes = (process.env.BENCH_SIZES ?? '8,1000,100000,1000000').split(',').map(Number);
const rounds = Number(process.env.BENCH_ROUNDS ?? 7);
const rows = [];
for (const times of ['uniform', 'explicit']) {
  for (const pattern of ['sweep', 'random']) {
    for (const n of sizes) {
      const out = execFileSync(process.execPath, ['bench/math-job.mjs', JSON.stringify({ n, pattern, times, rounds })], {
        encoding: 'utf8',
        maxBuffer: 1 << 20,
      });
      rows.push(JSON.parse(out.trim().split('\n').pop()));
    }
  }
}

const f = (x, digits = 1) => (x == null ? '—' : x.toFixed(digits));
console.log(`Node ${process.version}, ${cpus()[0]?.model ?? 'unknown CPU'} ×${cpus().length}; median ns per evaluation over ${rounds} rounds`);
console.log('');
console.log('| times | pattern | n | this module | reference | floor ref | three.js | bezier-js | module ÷ reference | module ÷ floor | three.js ÷ module | bezier-js ÷ module |');
console.log('| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |');
for (const r of rows) {
  console.log(
    `| ${r.times} | ${r.pattern} | ${r.n.toLocaleString('en')} | ${f(r.module)} | ${f(r.reference)} | ${f(r.floor)} | ${f(r.three)} | ${f(r.bezierjs)} | ${f(r.vsReference, 2)} | ${f(r.vsFloor, 2)} | ${r.three ? f(r.three / r.module, 1) : '—'} | ${r.bezierjs ? f(r.bezierjs / r.module, 1) : '—'} |`,
  );
}
