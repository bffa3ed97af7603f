import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { fixtures } from '../../src/model/exercise/fixtures.ts';
import { testFileSource } from '../../src/model/exercise/test-file.ts';
import { CORRECT_SPLINE, THIRD_END_RULE_SPLINE, WHOLE_RANGE_U_SPLINE } from './student-splines.ts';

const root = resolve(import.meta.dirname, '../..');
const dirs: string[] = [];
afterAll(() => dirs.forEach((d) => rmSync(d, { recursive: true, force: true })));

interface Run {
  passed: number;
  failed: number;
  messages: string[];
}

/**
 * Vitest itself, run on the generated file in a temporary folder beside the student's module
 * (node_modules linked in so the file's `import 'vitest'` resolves), read through its JSON report.
 */
function runGenerated(studentSource: string): Run {
  const dir = mkdtempSync(join(tmpdir(), 'spline-test-file-'));
  dirs.push(dir);
  symlinkSync(join(root, 'node_modules'), join(dir, 'node_modules'), 'dir');
  writeFileSync(join(dir, 'my-spline.js'), studentSource);
  writeFileSync(join(dir, 'spline.test.js'), testFileSource(fixtures(7, 30), './my-spline.js'));
  const report = join(dir, 'report.json');
  spawnSync(process.execPath, [join(root, 'node_modules/vitest/vitest.mjs'), 'run', '--root', dir, '--reporter=json', `--outputFile=${report}`], {
    cwd: dir,
    encoding: 'utf8',
  });
  const json = JSON.parse(readFileSync(report, 'utf8')) as {
    numPassedTests: number;
    numFailedTests: number;
    testResults: { assertionResults: { failureMessages: string[] }[] }[];
  };
  const messages = json.testResults.flatMap((f) => f.assertionResults.flatMap((a) => a.failureMessages.map((m) => m.split('\n')[0]!)));
  return { passed: json.numPassedTests, failed: json.numFailedTests, messages };
}

const NAMED = /^Error: case \d+ \(level [123], [a-z-]+\): keys (-?\d+:-?\d+, )+-?\d+:-?\d+, t = -?[\d.]+ \([a-z-]+, [a-z]+, [a-z-]+ tangents\): step /;

describe('the generated Vitest file, run by Vitest on a student module (seed 7, 30 cases, levels 1–3)', () => {
  it('passes against a correct implementation written from the lecture', () => {
    expect(runGenerated(CORRECT_SPLINE)).toEqual({ passed: 31, failed: 0, messages: [] });
  }, 180_000);

  it('fails, naming step 3 and the exact control point, against the 1/3 end rule', () => {
    const run = runGenerated(THIRD_END_RULE_SPLINE);
    expect(run.failed).toBeGreaterThan(0);
    for (const message of run.messages) {
      expect(message).toMatch(NAMED);
      expect(message).toMatch(/step 3 \(get the control points\) went wrong: b[12] should be -?\d+(\/\d+)?, got -?[\d.e-]+$/);
    }
  }, 180_000);

  it('fails, naming step 2, against u from the whole range of keys', () => {
    const run = runGenerated(WHOLE_RANGE_U_SPLINE);
    expect(run.failed).toBeGreaterThan(0);
    for (const message of run.messages) {
      expect(message).toMatch(NAMED);
      expect(message).toMatch(/step 2 \(compute u\) went wrong: u should be -?\d+(\/\d+)?, got /);
    }
  }, 180_000);
});
