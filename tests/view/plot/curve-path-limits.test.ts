import { linearScale } from '../../../src/view/plot/scale';
import { describe, expect, it } from 'vitest';
import { createSpline } from '../../../src/spline';
import { curvePath } from '../../../src/view/plot/curve';
import { WORKED_KEYS } from '../../support/lecture';

/**
 * Found by the soak test (tests/e2e/soak.test.ts, seed 20240607, action 2612): a zoomed-in
 * frame (the slope view around one key) mapped a far key to ~3.5e21 px; the path then held
 * "3.47239246751441e+21", which Chromium rejects ("<path> attribute d: Expected number").
 */
describe('curvePath with extreme scales', () => {
  const keys = [
    { t: -0.125, p: -0.030029296875 }, { t: 0, p: 2.22044604925e-16 }, { t: 0.125, p: 0.06005859375 },
    { t: 0.5, p: 0.375 }, { t: 2, p: 3 }, { t: 4, p: 4.1 },
  ];
  for (const interpolation of ['linear', 'catmull-rom'] as const) {
    it(`${interpolation}: every coordinate is a plain finite number within ±1e7 px`, () => {
      const spline = createSpline(keys, { interpolation });
      const x = linearScale([-1e-18, 1e-18], [0, 500]);
      const y = linearScale([0, 1e-300], [300, 0]);
      const d = curvePath(spline, { x, y });
      expect(d).not.toMatch(/e|NaN|Infinity/);
      for (const n of d.split(/[MLCH ,]/).filter(Boolean).map(Number)) {
        expect(Number.isFinite(n)).toBe(true);
        expect(Math.abs(n)).toBeLessThanOrEqual(1e7);
      }
    });
  }
  it('leaves ordinary coordinates exact to 0.01 px', () => {
    const spline = createSpline(WORKED_KEYS, { interpolation: 'linear' });
    const x = linearScale([0, 5], [0, 500]);
    const y = linearScale([-4, 2], [300, 0]);
    expect(curvePath(spline, { x, y })).toBe('M0,100L200,0L500,300');
  });
});
