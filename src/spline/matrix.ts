import { type Arithmetic, floats } from './arithmetic.ts';
import { deBoorIndices } from './b-spline.ts';
import { SplineError } from './errors.ts';
import type { Spline } from './spline.ts';
import type { Key } from './types.ts';

/*
 * Every scheme is "the same thing with a different matrix": a segment is
 *   p(u) = [1 u u² u³] · M · g,
 * with a characteristic matrix M (row k holds the coefficients of u^k) and a geometry vector g of
 * four numbers the scheme reads: Bezier its control points, Catmull-Rom and the B-spline four
 * neighbouring keys, Hermite the two end values and the two end slopes (per segment, in u). The
 * columns of [1 u u² u³]·M are the basis functions: their values at u weigh g. Linear is the 2×2
 * case [1 u]·M·[p_i, p_{i+1}].
 * Since Bezier points are what every scheme hands step 4, M = M_Bezier · C, where C turns the
 * geometry into Bezier points (b = C·g). For Catmull-Rom C holds the lecture's 1/6 rule; for the
 * B-spline the de Boor → Bezier rule (1, 4, 1)/6, (2, 1)/3, (1, 2)/3, (1, 4, 1)/6.
 */

export type MatrixScheme = 'linear' | 'bezier' | 'catmull-rom' | 'cardinal' | 'b-spline' | 'hermite';

/** Row-major: 16 numbers (4 for linear). */
export type Matrix = readonly number[];

/** Integer entries over one denominator, as the literature writes them. */
const over = <T>(A: Arithmetic<T>, denominator: number, entries: readonly number[]): T[] =>
  entries.map((x) => A.div(A.int(x), A.int(denominator)));

/**
 * M for a scheme, in any arithmetic (rationals show the fractions). Cardinal with tension c has
 * the tangent s·(p_{i+1} − p_{i−1}) per segment, s = (1 − c)/2; c = 0 is Catmull-Rom,
 * ½·[[0,2,0,0],[−1,0,1,0],[2,−5,4,−1],[−1,3,−3,1]].
 */
export function characteristicMatrixIn<T>(A: Arithmetic<T>, scheme: MatrixScheme, tension: T = A.int(0)): T[] {
  switch (scheme) {
    case 'linear':
      return over(A, 1, [1, 0, -1, 1]);
    case 'bezier':
      return over(A, 1, [1, 0, 0, 0, -3, 3, 0, 0, 3, -6, 3, 0, -1, 3, -3, 1]);
    case 'b-spline':
      return over(A, 6, [1, 4, 1, 0, -3, 0, 3, 0, 3, -6, 3, 0, -1, 3, -3, 1]);
    case 'hermite':
      return over(A, 1, [1, 0, 0, 0, 0, 0, 1, 0, -3, 3, -2, -1, 2, -2, 1, 1]);
    case 'catmull-rom':
    case 'cardinal': {
      const s = A.div(A.sub(A.int(1), scheme === 'cardinal' ? tension : A.int(0)), A.int(2));
      const [zero, one, two, three] = [0, 1, 2, 3].map((n) => A.int(n)) as [T, T, T, T];
      const neg = (x: T): T => A.sub(zero, x);
      return [
        zero, one, zero, zero,
        neg(s), zero, s, zero,
        A.mul(two, s), A.sub(s, three), A.sub(three, A.mul(two, s)), neg(s),
        neg(s), A.sub(two, s), A.sub(s, two), s,
      ];
    }
  }
}

/** C with M = M_Bezier · C, in any arithmetic: the Bezier points from the geometry, b = C·g (linear: the identity). */
export function bezierConversionIn<T>(A: Arithmetic<T>, scheme: MatrixScheme, tension: T = A.int(0)): T[] {
  switch (scheme) {
    case 'linear':
      return over(A, 1, [1, 0, 0, 1]);
    case 'bezier':
      return over(A, 1, [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
    case 'b-spline':
      return over(A, 6, [1, 4, 1, 0, 0, 4, 2, 0, 0, 2, 4, 0, 0, 1, 4, 1]);
    case 'hermite':
      return over(A, 3, [3, 0, 0, 0, 3, 0, 1, 0, 0, 3, 0, -1, 0, 3, 0, 0]);
    case 'catmull-rom':
    case 'cardinal': {
      const k = A.div(A.sub(A.int(1), scheme === 'cardinal' ? tension : A.int(0)), A.int(6));
      const [zero, one] = [A.int(0), A.int(1)];
      const neg = A.sub(zero, k);
      return [zero, one, zero, zero, neg, one, k, zero, zero, k, one, neg, zero, zero, one, zero];
    }
  }
}

/** M in floats (see characteristicMatrixIn). */
export function characteristicMatrix(scheme: MatrixScheme, tension = 0): Matrix {
  return characteristicMatrixIn(floats, scheme, tension);
}

/** C in floats (see bezierConversionIn). */
export function bezierConversion(scheme: MatrixScheme, tension = 0): Matrix {
  return bezierConversionIn(floats, scheme, tension);
}

function size(m: Matrix): number {
  return m.length === 4 ? 2 : 4;
}

/** The product of two square matrices of one size, row-major. */
export function multiply(a: Matrix, b: Matrix): number[] {
  const n = size(a);
  const out: number[] = [];
  for (let r = 0; r < n; r++) {
    for (let c = 0; c < n; c++) {
      let sum = 0;
      for (let k = 0; k < n; k++) sum += (a[r * n + k] as number) * (b[k * n + c] as number);
      out.push(sum);
    }
  }
  return out;
}

/** M·g: the segment's power coefficients c_0 … c_3 (c_0, c_1 for linear), p(u) = Σ c_k u^k. */
export function applyMatrix(m: Matrix, g: readonly number[]): number[] {
  const n = size(m);
  const out: number[] = [];
  for (let r = 0; r < n; r++) {
    let sum = 0;
    for (let k = 0; k < n; k++) sum += (m[r * n + k] as number) * (g[k] as number);
    out.push(sum);
  }
  return out;
}

/** The basis functions at u, [1 u u² u³]·M: the weight of each entry of g. */
export function basisFunctions(m: Matrix, u: number): number[] {
  const n = size(m);
  const powers = [1, u, u * u, u * u * u];
  const out: number[] = [];
  for (let c = 0; c < n; c++) {
    let sum = 0;
    for (let r = 0; r < n; r++) sum += (powers[r] as number) * (m[r * n + c] as number);
    out.push(sum);
  }
  return out;
}

/** A spline's segment in matrix form. */
export interface SegmentMatrix {
  readonly scheme: MatrixScheme;
  readonly matrix: Matrix;
  readonly geometry: readonly number[];
  /** B-spline: the de Boor times, so that M·timeGeometry is t(u)'s power form. */
  readonly timeGeometry?: readonly number[];
  /** C with M = M_Bezier·C; C·geometry = the segment's control points. */
  readonly conversion: Matrix;
}

/**
 * Segment i of a spline as p(u) = [1 u u² u³]·M·g. Catmull-Rom with the lecture's tangents reads
 * its neighbours p_{i−1} … p_{i+2} (held at the end keys, or wrapped when closed); time-scaled
 * Catmull-Rom and natural splines are Hermite segments, g = [p_i, p_{i+1}, h·m_i, h·m_{i+1}] with
 * the key slopes m in time units and h the segment's duration; a B-spline reads its de Boor points.
 */
export function segmentMatrix(spline: Spline, segment: number): SegmentMatrix {
  const controls = spline.controls(segment);
  const { interpolation, tangents, ends } = spline.options;
  const keys = spline.keys;
  const last = keys.length - 1;
  const form = (scheme: MatrixScheme, geometry: readonly number[], timeGeometry?: readonly number[]): SegmentMatrix => ({
    scheme,
    matrix: characteristicMatrix(scheme),
    geometry,
    conversion: bezierConversion(scheme),
    ...(timeGeometry ? { timeGeometry } : {}),
  });
  if (keys.length === 1) return controls.length === 2 ? form('linear', controls) : form('bezier', controls);
  // A key's own mode decides its segment's degree: a held segment is the line between equal values.
  if (controls.length === 1) return form('linear', [controls[0] as number, controls[0] as number]);
  if (controls.length === 2) return form('linear', controls);
  if (interpolation === 'b-spline') {
    const indices = deBoorIndices(segment, keys.length);
    return form('b-spline', indices.map((k) => (keys[k] as { p: number }).p), indices.map((k) => (keys[k] as { t: number }).t));
  }
  // The lecture's uniform rule, unless key i or i + 1 gives its own tangents (tcb, handles).
  const ownTangents = (k: number): boolean => {
    const key = keys[k] as Key;
    return key.tcb !== undefined || key.in !== undefined || key.out !== undefined;
  };
  if (interpolation === 'catmull-rom' && tangents === 'uniform' && !ownTangents(segment) && !ownTangents(segment + 1)) {
    const closed = ends === 'closed';
    const at = (j: number): number => {
      const k = closed ? (j < 0 ? j + last : j > last ? j - last : j) : Math.min(Math.max(j, 0), last);
      return (keys[k] as { p: number }).p;
    };
    return form('catmull-rom', [at(segment - 1), at(segment), at(segment + 1), at(segment + 2)]);
  }
  if (interpolation === 'catmull-rom' || interpolation === 'natural' || interpolation === 'linear') {
    // Any other tangent rule, a key's own tangents, natural: Hermite on the segment's own slopes.
    const hermite = (b: readonly number[]): number[] => {
      const [b0, b1, b2, b3] = b as [number, number, number, number];
      return [b0, b3, 3 * (b1 - b0), 3 * (b3 - b2)];
    };
    // A weighted handle makes time a cubic of u too: its Hermite form beside the value's.
    const times = spline.lookup(((keys[segment] as Key).t + (keys[segment + 1] as Key).t) / 2).timeControls;
    return form('hermite', hermite(controls), times ? hermite(times) : undefined);
  }
  throw new SplineError(`no matrix form for interpolation ${String(interpolation)}`);
}
