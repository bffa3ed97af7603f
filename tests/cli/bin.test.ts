import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { parseArgs } from '../../src/cli/args.ts';

const root = resolve(import.meta.dirname, '../..');
let out = '';
beforeAll(() => {
  // The bin as the package ships it: tsconfig.cli.json's Node ESM, compiled into a folder of its own.
  out = mkdtempSync(join(tmpdir(), 'spline-cli-'));
  const tsc = spawnSync(process.execPath, [join(root, 'node_modules/typescript/bin/tsc'), '-p', join(root, 'tsconfig.cli.json'), '--outDir', out], { encoding: 'utf8' });
  expect(tsc.stdout + tsc.stderr).toBe('');
}, 180_000);
afterAll(() => rmSync(out, { recursive: true, force: true }));

const bin = (...args: string[]) => spawnSync(process.execPath, [join(out, 'cli/main.js'), ...args], { encoding: 'utf8' });
const FRACTION = /^-?\d+(\/[1-9]\d*)?$/;

describe('spline-lookup, compiled', () => {
  it('fixtures --seed 7 --count 50 --level 3: 50 cases, every expected number an exact fraction string', () => {
    const run = bin('fixtures', '--seed', '7', '--count', '50', '--level', '3');
    expect(run.status).toBe(0);
    const json = JSON.parse(run.stdout) as { seed: number; level: number; cases: { level: number; expected: { segment: number; u: string; controls: string[]; p: string } }[] };
    expect([json.seed, json.level, json.cases.length]).toEqual([7, 3, 50]);
    for (const c of json.cases) {
      expect(c.level).toBe(3);
      expect(Number.isInteger(c.expected.segment)).toBe(true);
      for (const value of [c.expected.u, c.expected.p, ...c.expected.controls]) expect(value).toMatch(FRACTION);
      expect(c.expected.controls).toHaveLength(4);
    }
  });

  it('without --level takes the levels in turn; the output is what the schema in docs/ requires', () => {
    const json = JSON.parse(bin('fixtures', '--seed', '7', '--count', '6').stdout) as { cases: Record<string, unknown>[] };
    expect(json.cases.map((c) => c.level)).toEqual([1, 2, 3, 1, 2, 3]);
    const schema = JSON.parse(readFileSync(join(root, 'docs/fixtures.schema.json'), 'utf8')) as {
      required: string[];
      $defs: { case: { required: string[]; properties: { expected: { required: string[] } } } };
    };
    expect(Object.keys(json).sort()).toEqual([...schema.required].sort());
    for (const c of json.cases) {
      expect(Object.keys(c).sort()).toEqual([...schema.$defs.case.required].sort());
      expect(Object.keys(c.expected as object).sort()).toEqual([...schema.$defs.case.properties.expected.required].sort());
    }
  });

  it('test-file writes a Vitest file importing the module named', () => {
    const run = bin('test-file', '--import', './my-spline.js', '--count', '3');
    expect(run.status).toBe(0);
    expect(run.stdout).toContain("import * as student from \"./my-spline.js\";");
    expect(run.stdout.match(/"name": "case \d/g)).toHaveLength(3);
  });

  it('a bad flag exits 2 with a message and the usage', () => {
    const run = bin('fixtures', '--seeds', '7');
    expect(run.status).toBe(2);
    expect(run.stderr).toMatch(/^spline-lookup: fixtures does not take "--seeds" \(it takes --seed, --count, --level\)\n\nspline-lookup: exact test cases/);
  });
});

describe('reading the command line', () => {
  it('fills in the defaults', () => {
    expect(parseArgs(['fixtures'])).toEqual({ ok: true, command: { command: 'fixtures', seed: 1, count: 30, level: null } });
    expect(parseArgs([])).toEqual({ ok: true, command: { command: 'help' } });
  });
  it.each([
    [['fixtures', '--count', '0'], '--count must be from 1 to 1000, got 0'],
    [['fixtures', '--level', '4'], '--level must be from 1 to 3, got 4'],
    [['fixtures', '--seed', '1.5'], '--seed needs a whole number, got "1.5"'],
    [['fixtures', '--seed'], '--seed needs a value'],
    [['test-file'], 'test-file needs --import with the path of your module, e.g. --import ./my-spline.js'],
    [['lookup'], 'unknown command "lookup" (expected fixtures or test-file)'],
  ])('%j: %s', (argv, message) => {
    expect(parseArgs(argv)).toEqual({ ok: false, message });
  });
});
