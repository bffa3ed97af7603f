import { curveBasis } from 'd3-shape';
import { describe, expect, it } from 'vitest';
import { type Key, createSpline } from '../../src/spline/index.ts';
import { q } from '../support/lecture';
import { prng } from '../support/prng.ts';

type Point = [number, number];
type Piece = { kind: 'line'; from: Point; to: Point } | { kind: 'bezier'; points: [Point, Point, Point, Point] };

/** d3-shape's curveBasis on the keys as (t, p) points, recorded as the pieces it draws. */
function d3Basis(keys: readonly Key[]): Piece[] {
  const pieces: Piece[] = [];
  let at: Point = [Number.NaN, Number.NaN];
  const context = {
    moveTo(x: number, y: number) {
      at = [x, y];
    },
    lineTo(x: number, y: number) {
      pieces.push({ kind: 'line', from: at, to: [x, y] });
      at = [x, y];
    },
    bezierCurveTo(x1: number, y1: number, x2: number, y2: number, x: number, y: number) {
      pieces.push({ kind: 'bezier', points: [at, [x1, y1], [x2, y2], [x, y]] });
      at = [x, y];
    },
    closePath() {},
  };
  const curve = curveBasis(context as unknown as Parameters<typeof curveBasis>[0]);
  curve.lineStart();
  for (const k of keys) curve.point(k.t, k.p);
  curve.lineEnd();
  return pieces;
}

const bez = (a: number, b: number, c: number, d: number, u: number): number =>
  (1 - u) ** 3 * a + 3 * (1 - u) ** 2 * u * b + 3 * (1 - u) * u * u * c + u ** 3 * d;
const bezSlope = (a: number, b: number, c: number, d: number, u: number): number =>
  3 * ((1 - u) ** 2 * (b - a) + 2 * (1 - u) * u * (c - b) + u * u * (d - c));

/** u with x(u) = t on a d3 Bezier piece, by plain bisection (independent of the module's solveU). */
function bisect(points: [Point, Point, Point, Point], t: number): number {
  let lo = 0;
  let hi = 1;
  for (let k = 0; k < 80; k++) {
    const mid = (lo + hi) / 2;
    if (bez(points[0][0], points[1][0], points[2][0], points[3][0], mid) < t) lo = mid;
    else hi = mid;
  }
  return (lo + hi) / 2;
}

function randomKeys(count: number, seed: number): Key[] {
  const random = prng(seed);
  let t = 0;
  return Array.from({ length: count }, () => ({ t: (t += 0.1 + 3 * random()), p: 40 * random() - 20 }));
}

const CASES: [string, Key[]][] = [
  ['uniform keys 0, 6, 12, 0, 6', [0, 6, 12, 0, 6].map((p, t) => ({ t, p }))],
  ['uneven keys', [{ t: 0, p: 0 }, { t: 1, p: 4 }, { t: 1.5, p: -2 }, { t: 4, p: 3 }, { t: 7, p: 1 }, { t: 7.25, p: 5 }]],
  ['12 random uneven keys', randomKeys(12, 21)],
  ['three keys', [{ t: 0, p: 1 }, { t: 3, p: 4 }, { t: 4, p: -1 }]],
];

describe('b-spline equals d3-shape curveBasis on the keys as (t, p) points', () => {
  for (const [name, keys] of CASES) {
    it(`${name}: the same pieces, the same Bezier points in t and p`, () => {
      const spline = createSpline(keys, { interpolation: 'b-spline' });
      const pieces = d3Basis(keys);
      expect(spline.segmentCount).toBe(keys.length + 1);
      expect(pieces).toHaveLength(keys.length + 1);
      pieces.forEach((piece, j) => {
        const [from, to] = piece.kind === 'line' ? [piece.from, piece.to] : [piece.points[0], piece.points[3]];
        const look = spline.lookup((from[0] + to[0]) / 2);
        expect(look.segment).toBe(j);
        expect(look.t0).toBeCloseTo(from[0], 12);
        expect(look.t1).toBeCloseTo(to[0], 12);
        const controls = look.controls;
        expect(controls[0]).toBeCloseTo(from[1], 12);
        expect(controls[3]).toBeCloseTo(to[1], 12);
        if (piece.kind === 'bezier') {
          piece.points.forEach(([x, y], k) => {
            expect(look.timeControls?.[k]).toBeCloseTo(x, 12);
            expect(controls[k]).toBeCloseTo(y, 12);
          });
        } else {
          // d3 draws the end pieces as lines: the module's Bezier points lie on that line.
          for (let k = 0; k < 4; k++) {
            const x = look.timeControls![k]!;
            const along = (x - from[0]) / (to[0] - from[0]);
            expect(controls[k]).toBeCloseTo(from[1] + along * (to[1] - from[1]), 12);
          }
        }
      });
    });

    it(`${name}: p(t), dp/dt and the solved u agree with the d3 pieces at 200 times`, () => {
      const spline = createSpline(keys, { interpolation: 'b-spline' });
      const pieces = d3Basis(keys);
      const start = keys[0]!.t;
      const end = keys.at(-1)!.t;
      for (let k = 1; k < 200; k++) {
        const t = start + ((end - start) * k) / 200;
        const piece = pieces.find((x) => (x.kind === 'line' ? x.to : x.points[3])[0] > t)!;
        let p: number;
        let slope: number;
        let u: number | null = null;
        if (piece.kind === 'line') {
          slope = (piece.to[1] - piece.from[1]) / (piece.to[0] - piece.from[0]);
          p = piece.from[1] + (t - piece.from[0]) * slope;
        } else {
          const [a, b, c, d] = piece.points;
          u = bisect(piece.points, t);
          p = bez(a[1], b[1], c[1], d[1], u);
          slope = bezSlope(a[1], b[1], c[1], d[1], u) / bezSlope(a[0], b[0], c[0], d[0], u);
        }
        expect(spline.evaluate(t)).toBeCloseTo(p, 9);
        expect(spline.derivative(t)).toBeCloseTo(slope, 7);
        const look = spline.lookup(t);
        expect(look.p).toBe(spline.evaluate(t));
        if (u !== null) expect(look.u).toBeCloseTo(u, 9);
      }
    });
  }
});

describe('b-spline steps', () => {
  // Values 0, 6, 12, 0, 6 at t = 0 … 4. Segment 2 has de Boor keys 0, 1, 2, 3:
  // b0 = (0 + 4·6 + 12)/6 = 6, b1 = (2·6 + 12)/3 = 8, b2 = (6 + 2·12)/3 = 10, b3 = (6 + 4·12 + 0)/6 = 9;
  // its times (0 + 4 + 2)/6 = 1, 4/3, 5/3, (1 + 8 + 3)/6 = 2 are at thirds, so u = t − 1 exactly.
  // At t = 3/2: u = 1/2, p = (6 + 3·8 + 3·10 + 9)/8 = 69/8.
  const spline = createSpline({ values: [0, 6, 12, 0, 6] }, { interpolation: 'b-spline' });

  it('step 3 converts de Boor points to Bezier points (exact), step 2 needs no solve where time is linear in u', () => {
    const look = spline.lookupExact(1.5);
    expect(look.segment).toBe(2);
    expect(look.timeControls).toEqual([q(1), q(4, 3), q(5, 3), q(2)]);
    expect(look.controls).toEqual([q(6), q(8), q(10), q(9)]);
    expect(look.u).toEqual(q(1, 2));
    expect(look.p).toEqual(q(69, 8));
    expect(look.solve).toEqual([]);
    expect(spline.lookup(1.5).deBoor).toEqual([0, 1, 2, 3]);
  });

  it('does not pass through the inner keys: p(2) = (6 + 4·12 + 0)/6 = 9, not 12; it does start and end at the end keys', () => {
    expect(spline.evaluate(2)).toBe(9);
    expect([spline.evaluate(0), spline.evaluate(4)]).toEqual([0, 6]);
  });

  it('step 2 solves t(u) = t on uneven keys, and records its iterations', () => {
    const uneven = createSpline(CASES[1]![1], { interpolation: 'b-spline' });
    const look = uneven.lookup(2.2);
    expect(look.solve!.length).toBeGreaterThan(1);
    expect(look.solve![0]!.u).toBeCloseTo((2.2 - look.timeControls![0]!) / (look.timeControls![3]! - look.timeControls![0]!), 14);
    expect(Math.abs(look.solve!.at(-1)!.residual)).toBeLessThan(1e-12);
    // The end pieces too, where t(u) = t_0 + u³·(t_1 − t_0)/6.
    const first = createSpline({ values: [0, 6, 12] }, { interpolation: 'b-spline' }).lookup(0.1);
    expect(first.segment).toBe(0);
    expect(first.u).toBeCloseTo(Math.cbrt(0.6), 11);
    const exact = uneven.lookupExact(2.2);
    expect(exact.u.toNumber()).toBe(look.u);
    expect(exact.p.toNumber()).toBeCloseTo(look.p, 12);
  });

  it('is C2 at every join, on uneven keys', () => {
    const joins = createSpline(randomKeys(10, 5), { interpolation: 'b-spline' }).continuity();
    expect(joins).toHaveLength(10);
    expect(joins.every((j) => j.order === 'C2')).toBe(true);
  });

  it('is C2 at the join with a straight end piece even where rounding leaves a curvature of 1e-9 (a case schemes.test.ts found)', () => {
    // Keys 0.05 apart beside a jump of 64: d²p/dt² there is the difference of terms near 10⁵ and
    // more, so 1e-9 of it is rounding; the join is judged against those terms, not against 1.
    const keys = [
      { t: -2.95, p: 0 },
      { t: -1.1264843749999998, p: 63.425433049913295 },
      { t: -1.0764843749999997, p: -0.8618568070429334 },
    ];
    const joins = createSpline(keys, { interpolation: 'b-spline' }).continuity();
    expect(joins.map((j) => j.order)).toEqual(['C2', 'C2', 'C2']);
    expect(Math.abs(joins[2]!.curvatureJump)).toBeLessThan(1e-8);
  });

  it('withKey is local: key k moves segments k − 1 … k + 2, and equals a fresh build', () => {
    const keys = randomKeys(12, 6);
    const before = createSpline(keys, { interpolation: 'b-spline' });
    const moved = { t: keys[5]!.t, p: keys[5]!.p + 3 };
    const after = before.withKey(5, moved);
    const fresh = createSpline(keys.map((k, i) => (i === 5 ? moved : k)), { interpolation: 'b-spline' });
    const changed: number[] = [];
    for (let j = 0; j < before.segmentCount; j++) {
      expect(after.controls(j)).toEqual(fresh.controls(j));
      if (after.controls(j).some((b, k) => b !== before.controls(j)[k])) changed.push(j);
    }
    expect(changed).toEqual([4, 5, 6, 7]);
    for (let k = 0; k <= 50; k++) {
      const t = keys[0]!.t + ((keys[11]!.t - keys[0]!.t) * k) / 50;
      expect(after.evaluate(t)).toBe(fresh.evaluate(t));
    }
  });

  it('a single key is one flat segment; two keys are the straight line between them', () => {
    const one = createSpline([{ t: 2, p: 5 }], { interpolation: 'b-spline' });
    expect([one.segmentCount, one.evaluate(0), one.evaluate(2), one.derivative(2), one.continuity().length]).toEqual([1, 5, 5, 0, 0]);
    expect(one.lookupExact(2).p).toEqual(q(5));
    // d3 draws two points as a line; the three segments all lie on it: p(t) = 1 + 2(t − 1).
    const two = createSpline([{ t: 1, p: 1 }, { t: 4, p: 7 }], { interpolation: 'b-spline' });
    for (const t of [1.2, 2, 2.5, 3.9]) expect(two.evaluate(t)).toBeCloseTo(1 + 2 * (t - 1), 12);
  });

  it('extrapolates along its straight end pieces', () => {
    const line = createSpline({ values: [0, 6, 12] }, { interpolation: 'b-spline', extrapolation: 'extrapolate' });
    expect([line.evaluate(-1), line.evaluate(3), line.derivative(-1)]).toEqual([-6, 18, 6]);
    expect(line.lookupExact(-1).p).toEqual(q(-6));
  });
});
