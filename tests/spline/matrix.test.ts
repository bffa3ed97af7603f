import { describe, expect, it } from 'vitest';
import {
  type CreateSplineOptions,
  type Key,
  type MatrixScheme,
  applyMatrix,
  basisFunctions,
  bezier,
  bezierConversion,
  bezierConversionIn,
  characteristicMatrix,
  characteristicMatrixIn,
  rationals,
  createSpline,
  multiply,
  segmentMatrix,
} from '../../src/spline/index.ts';
import { q } from '../support/lecture';
import { prng } from '../support/prng.ts';

// The matrices as the literature writes them (rows = powers of u), typed in by hand.
const BEZIER = [1, 0, 0, 0, -3, 3, 0, 0, 3, -6, 3, 0, -1, 3, -3, 1];
const CATMULL_ROM = [0, 2, 0, 0, -1, 0, 1, 0, 2, -5, 4, -1, -1, 3, -3, 1].map((x) => x / 2);
const B_SPLINE = [1, 4, 1, 0, -3, 0, 3, 0, 3, -6, 3, 0, -1, 3, -3, 1].map((x) => x / 6);
const SCHEMES: MatrixScheme[] = ['linear', 'bezier', 'catmull-rom', 'cardinal', 'b-spline', 'hermite'];

const expectClose = (actual: readonly number[], expected: readonly number[], digits = 12): void => {
  expect(actual).toHaveLength(expected.length);
  actual.forEach((x, k) => expect(x).toBeCloseTo(expected[k]!, digits));
};

describe('the characteristic matrices', () => {
  it('Catmull-Rom is ½·[[0,2,0,0],[−1,0,1,0],[2,−5,4,−1],[−1,3,−3,1]], B-spline and Bezier as written', () => {
    expectClose(characteristicMatrix('catmull-rom'), CATMULL_ROM, 15);
    expectClose(characteristicMatrix('cardinal', 0), CATMULL_ROM, 15);
    expectClose(characteristicMatrix('b-spline'), B_SPLINE, 15);
    expect(characteristicMatrix('bezier')).toEqual(BEZIER);
    expect(characteristicMatrix('linear')).toEqual([1, 0, -1, 1]);
  });

  it('M = M_Bezier · C for every scheme, and C holds the 1/6 rules', () => {
    for (const scheme of SCHEMES) {
      for (const tension of [0, 0.5, -0.3]) {
        const product = multiply(scheme === 'linear' ? [1, 0, -1, 1] : BEZIER, bezierConversion(scheme, tension));
        expectClose(product, characteristicMatrix(scheme, tension), 14);
      }
    }
    expectClose(bezierConversion('catmull-rom'), [0, 1, 0, 0, -1 / 6, 1, 1 / 6, 0, 0, 1 / 6, 1, -1 / 6, 0, 0, 1, 0], 15);
    expectClose(bezierConversion('b-spline'), [1 / 6, 4 / 6, 1 / 6, 0, 0, 2 / 3, 1 / 3, 0, 0, 1 / 3, 2 / 3, 0, 0, 1 / 6, 4 / 6, 1 / 6], 15);
  });

  it('in exact fractions: the 1/6 rule is C’s entries, and the float matrices are their nearest doubles', () => {
    expect(bezierConversionIn(rationals, 'catmull-rom').map(String)).toEqual(
      ['0', '1', '0', '0', '-1/6', '1', '1/6', '0', '0', '1/6', '1', '-1/6', '0', '0', '1', '0'],
    );
    expect(bezierConversionIn(rationals, 'b-spline').map(String)).toEqual(
      ['1/6', '2/3', '1/6', '0', '0', '2/3', '1/3', '0', '0', '1/3', '2/3', '0', '0', '1/6', '2/3', '1/6'],
    );
    expect(characteristicMatrixIn(rationals, 'catmull-rom').map(String)).toEqual(
      ['0', '1', '0', '0', '-1/2', '0', '1/2', '0', '1', '-5/2', '2', '-1/2', '-1/2', '3/2', '-3/2', '1/2'],
    );
    // Cardinal with c = 1/4: s = 3/8, k = 1/8.
    expect(characteristicMatrixIn(rationals, 'cardinal', q(1, 4))[4]).toEqual(q(-3, 8));
    expect(bezierConversionIn(rationals, 'cardinal', q(1, 4))[6]).toEqual(q(1, 8));
    for (const scheme of SCHEMES) {
      expect(characteristicMatrix(scheme, 0.25)).toEqual(characteristicMatrixIn(rationals, scheme, q(1, 4)).map((x) => x.toNumber()));
      expect(bezierConversion(scheme, 0.25)).toEqual(bezierConversionIn(rationals, scheme, q(1, 4)).map((x) => x.toNumber()));
    }
  });

  it('cardinal(c): C gives b1 = p_i + (1 − c)(p_{i+1} − p_{i−1})/6 and b2 = p_{i+1} − (1 − c)(p_{i+2} − p_i)/6', () => {
    const g = [3, -1, 4, 10];
    for (const c of [0, 0.25, 1, -0.5]) {
      const b = applyMatrix(bezierConversion('cardinal', c), g);
      expectClose(b, [-1, -1 + ((1 - c) * (4 - 3)) / 6, 4 - ((1 - c) * (10 + 1)) / 6, 4], 14);
    }
  });

  it('the basis functions at u are the textbook polynomials, and sum to 1', () => {
    const random = prng(3);
    for (let k = 0; k < 20; k++) {
      const u = random();
      const s = 1 - u;
      expectClose(basisFunctions(characteristicMatrix('bezier'), u), [s ** 3, 3 * s * s * u, 3 * s * u * u, u ** 3], 14);
      expectClose(
        basisFunctions(characteristicMatrix('b-spline'), u),
        [s ** 3 / 6, (3 * u ** 3 - 6 * u * u + 4) / 6, (-3 * u ** 3 + 3 * u * u + 3 * u + 1) / 6, u ** 3 / 6],
        14,
      );
      expectClose(
        basisFunctions(characteristicMatrix('hermite'), u),
        [2 * u ** 3 - 3 * u * u + 1, -2 * u ** 3 + 3 * u * u, u ** 3 - 2 * u * u + u, u ** 3 - u * u],
        14,
      );
      expectClose(basisFunctions(characteristicMatrix('linear'), u), [s, u], 15);
      for (const scheme of ['bezier', 'catmull-rom', 'cardinal', 'b-spline'] as const) {
        const sum = basisFunctions(characteristicMatrix(scheme, 0.4), u).reduce((a, b) => a + b, 0);
        expect(sum).toBeCloseTo(1, 14);
      }
    }
  });
});

describe('M·g reproduces controls and evaluate, for every scheme, at random u', () => {
  const random = prng(17);
  let t = 0;
  const uneven: Key[] = Array.from({ length: 7 }, () => ({ t: (t += 0.3 + 2 * random()), p: 20 * random() - 10 }));
  const loop: Key[] = uneven.map((k, i) => (i === 6 ? { t: k.t, p: uneven[0]!.p } : k));
  const uniform = { values: [0, 6, 12, 0, 6, -3] };
  const cases: [string, Key[] | { values: number[] }, CreateSplineOptions, MatrixScheme][] = [
    ['linear', uneven, { interpolation: 'linear' }, 'linear'],
    ['Catmull-Rom (lecture tangents, uniform keys)', uniform, {}, 'catmull-rom'],
    ['Catmull-Rom (lecture tangents, uneven keys)', uneven, {}, 'catmull-rom'],
    ['Catmull-Rom closed', loop, { ends: 'closed' }, 'catmull-rom'],
    ['Catmull-Rom time-scaled', uneven, { tangents: 'time-scaled' }, 'hermite'],
    ['natural', uneven, { interpolation: 'natural' }, 'hermite'],
    ['natural not-a-knot', uneven, { interpolation: 'natural', ends: 'not-a-knot' }, 'hermite'],
    ['natural periodic', loop, { interpolation: 'natural', ends: 'periodic' }, 'hermite'],
    ['B-spline (uniform keys)', uniform, { interpolation: 'b-spline' }, 'b-spline'],
    ['B-spline (uneven keys)', uneven, { interpolation: 'b-spline' }, 'b-spline'],
    ['one key', [{ t: 1, p: 4 }], {}, 'bezier'],
    // Issue 14's tangent rules: each segment a Hermite on its own slopes.
    ['Catmull-Rom monotone', uneven, { tangents: 'monotone' }, 'hermite'],
    ['Catmull-Rom Kochanek-Bartels', uneven, { tangents: { rule: 'kochanek-bartels', tension: 0.3, continuity: -0.5, bias: 0.2 } }, 'hermite'],
  ];
  for (const [name, keys, options, scheme] of cases) {
    it(name, () => {
      const spline = createSpline(keys, options);
      for (let i = 0; i < spline.segmentCount; i++) {
        const form = segmentMatrix(spline, i);
        expect(form.scheme).toBe(scheme);
        const controls = spline.controls(i);
        expectClose(applyMatrix(form.conversion, form.geometry), controls, 12);
        const power = applyMatrix(form.matrix, form.geometry);
        const timePower = form.timeGeometry ? applyMatrix(form.matrix, form.timeGeometry) : null;
        for (let k = 0; k < 5; k++) {
          const u = random();
          const p = power.reduce((sum, c, j) => sum + c * u ** j, 0);
          expect(p).toBeCloseTo(bezier(controls, u), 11);
          if (spline.keys.length === 1) continue;
          const t = timePower
            ? timePower.reduce((sum, c, j) => sum + c * u ** j, 0)
            : spline.keys[i]!.t + u * (spline.keys[i + 1]!.t - spline.keys[i]!.t);
          expect(spline.evaluate(t)).toBeCloseTo(p, 9);
        }
        if (scheme === 'hermite') {
          // g's slopes are h·m in u, the key slopes in time units from dp/dt.
          const h = spline.keys[i + 1]!.t - spline.keys[i]!.t;
          expect(form.geometry[2]! / h).toBeCloseTo(spline.derivative(spline.keys[i]!.t, 'right'), 9);
          expect(form.geometry[3]! / h).toBeCloseTo(spline.derivative(spline.keys[i + 1]!.t, 'left'), 9);
        }
      }
    });
  }
});

describe("the keys' own modes pick each segment's form", () => {
  /*
   * Keys 0:0 (held), 2:2 (cubic, its out handle slope 1 with weight 1/2), 5:−4, 6:−4 in a
   * Catmull-Rom spline: segment 0 holds 0, the line 0 → 0; segment 1 is a Hermite whose time is a
   * cubic of u too (a1 = 2 + (1/2)·3 = 7/2, a2 = 5 − 3/3 = 4); segment 2 runs between keys 2 and 3,
   * neither with tangents of its own: the lecture's Catmull-Rom on p_1, p_2, p_3 and p_4 = p_3.
   */
  const spline = createSpline(
    [
      { t: 0, p: 0, interpolation: 'constant' },
      { t: 2, p: 2, out: { slope: 1, weight: 0.5 } },
      { t: 5, p: -4 },
      { t: 6, p: -4 },
    ],
    {},
  );

  it('held: linear on [p, p]; weighted: Hermite in p and in t; untouched keys: the lecture\'s Catmull-Rom', () => {
    const held = segmentMatrix(spline, 0);
    expect([held.scheme, ...held.geometry]).toEqual(['linear', 0, 0]);
    const weighted = segmentMatrix(spline, 1);
    expect(weighted.scheme).toBe('hermite');
    const [b0, b1, b2, b3] = spline.controls(1) as [number, number, number, number];
    expectClose(weighted.geometry, [b0, b3, 3 * (b1 - b0), 3 * (b3 - b2)]);
    // Time's Hermite form: t_1 = 2, t_2 = 5, and 3(a1 − t_1) = 3·(3/2), 3(t_2 − a2) = 3·1.
    expectClose(weighted.timeGeometry!, [2, 5, 4.5, 3]);
    const u = 0.3;
    const at = (g: readonly number[]) => applyMatrix(weighted.matrix, g).reduce((sum, c, j) => sum + c * u ** j, 0);
    expect(spline.evaluate(at(weighted.timeGeometry!))).toBeCloseTo(at(weighted.geometry), 9);
    const lecture = segmentMatrix(spline, 2);
    expect([lecture.scheme, ...lecture.geometry]).toEqual(['catmull-rom', 2, -4, -4, -4]);
    expectClose(applyMatrix(lecture.conversion, lecture.geometry), spline.controls(2));
  });
});
