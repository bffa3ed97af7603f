// npm run bench: every configuration in its own Node process, one table of medians.
import { execFileSync } from 'node:child_process';
import { cpus } from 'node:os';

const list = (name, fallback) => (process.env[name] ?? fallback).split(',').filter(Boolean);
const sizes = list('BENCH_SIZES', '8,1000,100000,1000000').map(Number);
// The spacings of issue 16 at the sizes it names (and any BENCH_SIZES given).
const spacingSizes = process.env.BENCH_SIZES ? sizes : [1000, 100000, 1000000];
const chosenSpacings = list('BENCH_SPACINGS', 'even,near-even,jitter,clustered,geometric,alternating,exponential');
const sampleKeys = Number(process.env.BENCH_SAMPLE_KEYS ?? 100000);
const rounds = Number(process.env.BENCH_ROUNDS ?? 7);
// Several processes per configuration, each measuring every contender side by side: where V8
// places a process's optimised loop moves its timing by up to 2× from one process to the next
// (same code, same inlining; about half the processes land slow), so one process is a lottery
// ticket. Every contender gets its best process (the minimum of the per-process medians), and the
// ratios are taken between those.
const processes = Number(process.env.BENCH_PROCESSES ?? 5);
// BENCH_PARTS picks the tables: math (today's lookup), rules (issue 14's tangent rules), schemes
// (issue 15's); BENCH_PARTS=schemes runs issue 15's table alone. The default runs all three.
const parts = list('BENCH_PARTS', 'math,rules,schemes');
const began = Date.now();

const configurations = [];
for (const spacing of parts.includes('math') ? chosenSpacings : []) {
  const times = spacing === 'even' ? 'uniform' : 'explicit';
  const patterns = spacing === 'exponential' ? ['sweep', 'random', 'by-key'] : ['sweep', 'random'];
  const ns = spacing === 'even' || spacing === 'near-even' ? sizes : spacingSizes;
  for (const pattern of patterns) for (const n of ns) configurations.push({ n, pattern, times, spacing });
}
// Issue 14's tangent rules, each beside the lecture's Catmull-Rom on the same keys and queries.
// BENCH_RULES= (empty) leaves them out; BENCH_RULE_SIZES sets their key counts.
const RULES = {
  'time-scaled': { label: 'time-scaled', tangents: 'time-scaled' },
  cardinal: { label: 'cardinal, tension 0.5', tangents: { rule: 'cardinal', tension: 0.5 } },
  'kochanek-bartels': { label: 'Kochanek-Bartels 0.2, −0.4, 0.6', tangents: { rule: 'kochanek-bartels', tension: 0.2, continuity: -0.4, bias: 0.6 } },
  monotone: { label: 'monotone', tangents: 'monotone' },
  'auto-clamped': { label: 'auto-clamped', tangents: 'auto-clamped' },
  flat: { label: 'flat', tangents: 'flat' },
  weighted: { label: 'weighted handles (step 2 solves for u)', keys: 'weighted' },
};
const ruleConfigurations = [];
for (const name of parts.includes('rules') ? list('BENCH_RULES', Object.keys(RULES).join(',')).filter((r) => r in RULES) : []) {
  const { label, ...rule } = RULES[name];
  for (const n of list('BENCH_RULE_SIZES', '1000,100000').map(Number)) {
    ruleConfigurations.push({ label, n, pattern: 'random', times: 'explicit', spacing: 'near-even', ...rule });
  }
}
if (sampleKeys > 0 && parts.includes('math')) {
  for (const spacing of ['even', 'near-even']) {
    configurations.push({ n: sampleKeys, pattern: 'sample', times: spacing === 'even' ? 'uniform' : 'explicit', spacing });
  }
}

const best = (xs) => {
  const s = xs.filter((x) => x != null);
  return s.length ? Math.min(...s) : null;
};
const contenders = ['module', 'reference', 'floor', 'three', 'bezierjs', 'loop', 'sampleRange', 'sample'];
const f = (x, digits = 1) => (x == null ? '—' : x.toFixed(digits));
const ratio = (a, b, digits = 2) => (a != null && b != null ? f(a / b, digits) : '—');
const spread = (r) => (r.ratio < 100 ? r.ratio.toFixed(r.ratio < 10 ? 2 : 1) : r.ratio.toExponential(1));
console.log(`Node ${process.version}, ${cpus()[0]?.model ?? 'unknown CPU'} ×${cpus().length}; ns per evaluation: for each contender the best of ${processes} processes, each the median of ${rounds} rounds; ratios of those`);
console.log('');
if (configurations.length) console.log('| times | spacing (longest ÷ shortest gap) | pattern | n | this module | reference | floor ref | three.js | bezier-js | module ÷ reference | module ÷ floor | three.js ÷ module | bezier-js ÷ module |');
if (configurations.length) console.log('| --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |');
// Each row is printed as soon as it is measured, so a run cut short still shows its rows.
const printRow = (r) => {
  console.log(
    `| ${r.times} | ${r.spacing} (${spread(r)}) | ${r.pattern} | ${r.n.toLocaleString('en')} | ${f(r.module)} | ${f(r.reference)} | ${f(r.floor)} | ${f(r.three)} | ${f(r.bezierjs)} | ${ratio(r.module, r.reference)} | ${ratio(r.module, r.floor)} | ${ratio(r.three, r.module, 1)} | ${ratio(r.bezierjs, r.module, 1)} |`,
  );
};
const rows = [];
for (const configuration of configurations) {
  const runs = [];
  for (let k = 0; k < processes; k++) {
    const out = execFileSync(process.execPath, ['bench/math-job.mjs', JSON.stringify({ ...configuration, rounds })], {
      encoding: 'utf8',
      maxBuffer: 1 << 20,
    });
    runs.push(JSON.parse(out.trim().split('\n').pop()));
  }
  const row = { ...runs[0] };
  for (const key of contenders) row[key] = best(runs.map((r) => r[key]));
  rows.push(row);
  if (row.pattern !== 'sample') printRow(row);
}

if (ruleConfigurations.length) {
  console.log('');
  console.log('Tangent rules (issue 14), explicit near-even times, random t, ns per evaluation: each rule beside the lecture’s Catmull-Rom in the same process, best of the processes:');
  console.log('');
  console.log('| rule | n | this rule | lecture Catmull-Rom | rule ÷ lecture |');
  console.log('| --- | ---: | ---: | ---: | ---: |');
}
for (const { label, ...configuration } of ruleConfigurations) {
  const runs = [];
  for (let k = 0; k < processes; k++) {
    const out = execFileSync(process.execPath, ['bench/math-job.mjs', JSON.stringify({ ...configuration, rounds })], { encoding: 'utf8', maxBuffer: 1 << 20 });
    runs.push(JSON.parse(out.trim().split('\n').pop()));
  }
  const module = best(runs.map((r) => r.module));
  const lecture = best(runs.map((r) => r.lecture));
  console.log(`| ${label} | ${configuration.n.toLocaleString('en')} | ${f(module)} | ${f(lecture)} | ${ratio(module, lecture)} |`);
}

const bulk = rows.filter((x) => x.pattern === 'sample');
if (bulk.length) {
  console.log('');
  console.log('Bulk calls, 1,000,000 sorted points from the first key to the last, ns per point:');
  console.log('');
  console.log('| times | n keys | loop of evaluate | sampleRange | sample(times) | sampleRange ÷ loop | sample ÷ loop |');
  console.log('| --- | ---: | ---: | ---: | ---: | ---: | ---: |');
  for (const r of bulk) {
    console.log(`| ${r.times} (${r.spacing}) | ${r.n.toLocaleString('en')} | ${f(r.loop, 2)} | ${f(r.sampleRange, 2)} | ${f(r.sample, 2)} | ${ratio(r.sampleRange, r.loop)} | ${ratio(r.sample, r.loop)} |`);
  }
}
// Issue 15: natural and B-spline against today's Catmull-Rom, best process of each, random times.
const schemeRuns = [];
if (parts.includes('schemes')) {
  console.log('');
  console.log('Schemes (issue 15), random times: ns per evaluate, and ms per createSpline (CPU time); best of the processes:');
  console.log('');
  // Targets (issue 15's rows): a natural spline evaluates within 1.1× Catmull-Rom (the same table and
  // hot path); at 10⁵ keys natural and B-spline construction within 2× Catmull-Rom's, and Catmull-Rom's
  // within 2 ms (issue 16). The B-spline's evaluation is reported: where time is not linear in u, step 2 is a solve.
  console.log('Targets: natural ÷ CR ≤ 1.1 (evaluate); build natural ÷ CR and build B-spline ÷ CR ≤ 2 at 10⁵ keys; build CR ≤ 2 ms at 10⁵ keys.');
  // Builds are medians of 41 or more (schemes-job.mjs): the shares of the builds beside the reference
  // that took page faults (met memory the allocator had handed back) or held a collection's pause, and
  // the mean of all of them, are printed so a slow build is counted, not hidden.
  console.log('Build CR beside the reference: the target’s figure (median); the shares and means are of the same builds.');
  console.log('');
  console.log('| times | n | Catmull-Rom | natural | B-spline | natural ÷ CR | B-spline ÷ CR | build CR (ms) | build natural (ms) | build B-spline (ms) | build natural ÷ CR | build B-spline ÷ CR | build CR beside the reference (ms) | reference build (ms) | CR ÷ reference build | builds with page faults, CR / ref | builds holding a GC pause, CR / ref | mean build, CR / ref (ms) |');
  console.log('| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |');
  const schemeSizes = process.env.BENCH_SIZES ? sizes.filter((n) => n <= 100000) : [1000, 100000];
  for (const [times, spacing] of [['uniform', 'even'], ['explicit', 'near-even'], ['explicit', 'jitter']]) {
    for (const n of schemeSizes) {
      const runs = [];
      for (let k = 0; k < processes; k++) {
        const out = execFileSync(process.execPath, ['bench/schemes-job.mjs', JSON.stringify({ n, times, spacing, rounds })], { encoding: 'utf8' });
        runs.push(JSON.parse(out.trim().split('\n').pop()));
      }
      const pick = (scheme, field) => best(runs.map((r) => r[scheme][field]));
      const [cr, nat, bs] = ['catmull-rom', 'natural', 'b-spline'].map((s) => pick(s, 'evaluate'));
      const [bcr, bnat, bbs] = ['catmull-rom', 'natural', 'b-spline'].map((s) => pick(s, 'build'));
      // The reference build and CR's build beside it from the same process: the process whose CR build was fastest.
      const pair = runs.reduce((a, b) => (b.buildBeside < a.buildBeside ? b : a));
      const shares = (x) => `${f(x.module, 2)} / ${f(x.reference, 2)}`;
      schemeRuns.push(n);
      console.log(
        `| ${times} (${spacing}) | ${n.toLocaleString('en')} | ${f(cr)} | ${f(nat)} | ${f(bs)} | ${ratio(nat, cr)} | ${ratio(bs, cr)} | ${f(bcr, 2)} | ${f(bnat, 2)} | ${f(bbs, 2)} | ${ratio(bnat, bcr)} | ${ratio(bbs, bcr)} | ${f(pair.buildBeside, 2)} | ${f(pair.buildReference, 2)} | ${ratio(pair.buildBeside, pair.buildReference)} | ${shares(pair.faultShare)} | ${shares(pair.gcShare)} | ${f(pair.buildMean.module, 2)} / ${f(pair.buildMean.reference, 2)} |`,
      );
    }
  }
}
const seconds = Math.round((Date.now() - began) / 1000);
console.log('');
console.log(`Wall time: ${Math.floor(seconds / 60)} min ${seconds % 60} s for ${configurations.length + ruleConfigurations.length + schemeRuns.length} configurations × ${processes} processes.`);
