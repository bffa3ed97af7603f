import { describe, expect, it } from 'vitest';
import { formatTestCase, type Exercise } from '../../../src/model/exercise/index.ts';
import { WORKED_KEYS } from '../../support/lecture.ts';

const cubic: Exercise = { keys: WORKED_KEYS, t: 3, options: { interpolation: 'catmull-rom', extrapolation: 'clamp', tangents: 'uniform' } };

describe('"Copy as test case": the state as a Vitest it() block', () => {
  it('the worked keys under Catmull-Rom: p(3) = 10/27, and with lookup u = 1/3, b = 2, 4/3, −3, −4', () => {
    expect(formatTestCase(cubic, { lookup: true })).toBe(`it("keys 0:0, 2:2, 5:-4, catmull-rom, clamp, uniform tangents: p(3) = 10/27", () => {
  const keys = [{ t: 0, p: 0 }, { t: 2, p: 2 }, { t: 5, p: -4 }];
  const options = { interpolation: 'catmull-rom', extrapolation: 'clamp', tangents: 'uniform' };
  const t = 3;
  const step = lookup(keys, t, options);
  expect(step.segment).toBe(1);
  expect(step.u).toBeCloseTo(1 / 3, 9);
  expect(step.controls).toHaveLength(4);
  expect(step.controls[0]).toBeCloseTo(2, 9);
  expect(step.controls[1]).toBeCloseTo(4 / 3, 9);
  expect(step.controls[2]).toBeCloseTo(-3, 9);
  expect(step.controls[3]).toBeCloseTo(-4, 9);
  expect(step.p).toBeCloseTo(10 / 27, 9);
  expect(evaluate(keys, t, options)).toBeCloseTo(10 / 27, 9);
});
`);
  });
  it('without lookup, evaluate alone', () => {
    const block = formatTestCase({ ...cubic, options: { ...cubic.options, interpolation: 'linear' } });
    expect(block.split('\n').slice(-3)).toEqual(['  expect(evaluate(keys, t, options)).toBeCloseTo(0, 9);', '});', '']);
  });
});
