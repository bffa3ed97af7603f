import { curveMonotoneX, line } from 'd3-shape';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { type Key, createSpline } from '../../src/spline/index.ts';

/** What d3-shape draws, recorded from its canvas-style calls instead of parsed out of a path string. */
interface Drawn {
  move: [number, number] | null;
  lines: [number, number][];
  curves: [number, number, number, number, number, number][];
}

function d3Monotone(keys: readonly Key[]): Drawn {
  const drawn: Drawn = { move: null, lines: [], curves: [] };
  const context = {
    moveTo: (x: number, y: number) => void (drawn.move = [x, y]),
    lineTo: (x: number, y: number) => void drawn.lines.push([x, y]),
    bezierCurveTo: (x1: number, y1: number, x2: number, y2: number, x: number, y: number) => void drawn.curves.push([x1, y1, x2, y2, x, y]),
    closePath: () => undefined,
    quadraticCurveTo: () => undefined,
    arc: () => undefined,
    arcTo: () => undefined,
    rect: () => undefined,
  };
  line<Key>()
    .x((k) => k.t)
    .y((k) => k.p)
    .curve(curveMonotoneX)
    .context(context as unknown as CanvasRenderingContext2D)(keys as Key[]);
  return drawn;
}

const close = (a: number, b: number) => Math.abs(a - b) <= 1e-12 * Math.max(1, Math.abs(a), Math.abs(b));

/** 2..12 keys at uneven times (gaps 0.05 to 10), values from −100 to 100, some repeated (plateaus). */
const unevenKeys = fc
  .record({
    gaps: fc.array(fc.double({ min: 0.05, max: 10, noNaN: true }), { minLength: 1, maxLength: 11 }),
    values: fc.array(fc.oneof(fc.double({ min: -100, max: 100, noNaN: true }), fc.constantFrom(0, 5)), { minLength: 12, maxLength: 12 }),
  })
  .map(({ gaps, values }) => {
    let t = 0;
    return [{ t, p: values[0]! }, ...gaps.map((g, i) => ({ t: (t += g), p: values[i + 1]! }))];
  });

describe("'monotone' is d3-shape's curveMonotoneX", () => {
  it('on random uneven keys: every segment’s b1, b2 (and their times) match d3-shape’s bezierCurveTo, end segments included', () => {
    fc.assert(
      fc.property(unevenKeys.filter((k) => k.length >= 3), (keys) => {
        const s = createSpline(keys, { tangents: 'monotone' });
        const drawn = d3Monotone(keys);
        expect(drawn.curves.length).toBe(keys.length - 1);
        drawn.curves.forEach(([x1, y1, x2, y2, x, y], i) => {
          const [b0, b1, b2, b3] = s.controls(i) as [number, number, number, number];
          const [t0, t1] = [keys[i]!.t, keys[i + 1]!.t];
          expect([b0, b3, t1]).toEqual([keys[i]!.p, y, x]);
          expect(close(b1, y1) && close(b2, y2), `segment ${i}: ${b1}, ${b2} vs ${y1}, ${y2}`).toBe(true);
          // d3 puts the handles a third of the way in time, as this module does: t linear in u.
          expect(close(t0 + (t1 - t0) / 3, x1) && close(t1 - (t1 - t0) / 3, x2)).toBe(true);
        });
      }),
      { numRuns: 300 },
    );
  });

  it('two keys: d3-shape draws a straight line; so does the monotone spline, b1 and b2 at thirds of the line', () => {
    const keys = [{ t: 1, p: 3 }, { t: 4, p: 9 }];
    expect(d3Monotone(keys)).toEqual({ move: [1, 3], lines: [[4, 9]], curves: [] });
    expect(createSpline(keys, { tangents: 'monotone' }).controls(0)).toEqual([3, 5, 7, 9]);
    expect(createSpline(keys, { tangents: 'monotone' }).evaluate(2)).toBeCloseTo(5, 14);
  });
});
