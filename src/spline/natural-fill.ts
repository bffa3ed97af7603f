import type { KeyAccess } from './catmull-rom.ts';
import { type KeyTable, timeOf } from './keys.ts';
import type { SegmentTable } from './segments.ts';
import type { Ends } from './types.ts';

/*
 * The natural spline's key slopes and coefficient table in floats, straight from the key arrays:
 * naturalSystem's rows, solveBanded's elimination and naturalControls' Bezier points with the same
 * float operations in the same order (natural.ts, tridiagonal.ts), so every slope and record is bit
 * for bit the generic path's. The generic path goes through the Arithmetic kernel, a call and a
 * boxed number per operation and an array per row: 60–80 ms for 10⁵ keys against about 3 here.
 * The exact lookup keeps the generic path (rationals), and with it the system it shows.
 */

/** solveTridiagonal in floats, in place of its arrays: x into `x`; c and d are scratch of the same length. */
function thomas(sub: Float64Array, diag: Float64Array, sup: Float64Array, rhs: Float64Array, x: Float64Array, c: Float64Array, d: Float64Array): void {
  const n = diag.length;
  let pivot = diag[0] as number;
  c[0] = (n > 1 ? (sup[0] as number) : 0) / pivot;
  d[0] = (rhs[0] as number) / pivot;
  for (let i = 1; i < n; i++) {
    const a = sub[i] as number;
    pivot = (diag[i] as number) - a * (c[i - 1] as number);
    c[i] = i < n - 1 ? (sup[i] as number) / pivot : 0;
    d[i] = ((rhs[i] as number) - a * (d[i - 1] as number)) / pivot;
  }
  x[n - 1] = d[n - 1] as number;
  for (let i = n - 2; i >= 0; i--) x[i] = (d[i] as number) - (c[i] as number) * (x[i + 1] as number);
}

/**
 * The slopes m_0 … m_n of a natural spline over at least two keys (naturalSystem, then
 * naturalSlopes). Open ends: each row is eliminated as it is made (solveTridiagonal's forward
 * sweep, row by row), so the system is never stored: the sweep's two arrays and the slopes, where
 * storing it took ten arrays of n (8 MB of fresh memory at 10⁵ keys, most of the build's time).
 */
export function naturalFloatSlopes(keys: KeyAccess<number>, ends: Ends): Float64Array {
  const n = keys.count - 1;
  if (ends === 'periodic' && n >= 2) return periodicSlopes(keys);
  const gap = (i: number): number => keys.t(i + 1) - keys.t(i);
  const rise = (i: number, h: number): number => (keys.p(i + 1) - keys.p(i)) / h;
  const c = new Float64Array(n + 1);
  const d = new Float64Array(n + 1);
  // Row k of the system, sub·m_{k−1} + diag·m_k + sup·m_{k+1} = rhs, into the sweep.
  const row = (k: number, sub: number, diag: number, sup: number, rhs: number): void => {
    if (k === 0) {
      c[0] = sup / diag;
      d[0] = rhs / diag;
      return;
    }
    const pivot = diag - sub * (c[k - 1] as number);
    c[k] = k < n ? sup / pivot : 0;
    d[k] = (rhs - sub * (d[k - 1] as number)) / pivot;
  };
  const h0 = gap(0);
  const d0 = rise(0, h0);
  if (n === 1) {
    // Two keys: the line, m_0 = m_1 = δ_0, as rows [1 | δ_0] twice.
    row(0, 0, 1, 0, d0);
    row(1, 0, 1, 0, d0);
  } else {
    const parabola = ends === 'not-a-knot' && n === 2;
    if (ends === 'natural') row(0, 0, 2, 1, 3 * d0);
    else if (parabola) row(0, 0, 1, 1, 2 * d0);
    else {
      const h1 = gap(1);
      const s = h0 + h1;
      row(0, 0, h1, s, ((h0 + 2 * s) * h1 * d0 + h0 * h0 * rise(1, h1)) / s);
    }
    // Inner rows, the gaps and slopes of the two segments either side of key i carried along.
    let hl = h0;
    let dl = d0;
    let hr = h0;
    let dr = d0;
    for (let i = 1; i < n; i++) {
      hr = gap(i);
      dr = rise(i, hr);
      row(i, hr, 2 * (hl + hr), hl, 3 * (hr * dl + hl * dr));
      if (i < n - 1) {
        hl = hr;
        dl = dr;
      }
    }
    // hl, dl are now segment n − 2's and hr, dr segment n − 1's.
    if (ends === 'natural') row(n, 1, 2, 0, 3 * dr);
    else if (parabola) row(n, 1, 1, 0, 2 * dr);
    else {
      const s = hl + hr;
      row(n, s, hl, 0, (hr * hr * dl + (2 * s + hr) * hl * dr) / s);
    }
  }
  const slopes = new Float64Array(n + 1);
  slopes[n] = d[n] as number;
  for (let i = n - 1; i >= 0; i--) slopes[i] = (d[i] as number) - (c[i] as number) * (slopes[i + 1] as number);
  return slopes;
}

/** Periodic ends, three keys or more: the cyclic system in m_0 … m_{n−1} stored and solved twice (solveBanded), m_n = m_0. */
function periodicSlopes(keys: KeyAccess<number>): Float64Array {
  const n = keys.count - 1;
  const h = new Float64Array(n);
  const delta = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    const hi = keys.t(i + 1) - keys.t(i);
    h[i] = hi;
    delta[i] = (keys.p(i + 1) - keys.p(i)) / hi;
  }
  const h0 = h[0] as number;
  const d0 = delta[0] as number;
  const sub = new Float64Array(n);
  const diag = new Float64Array(n);
  const sup = new Float64Array(n);
  const rhs = new Float64Array(n);
  const c = new Float64Array(n);
  const d = new Float64Array(n);
  const x = new Float64Array(n);
  if (n === 2) {
    // Two unknowns: the wrapped neighbours of each are the other one, so the corners fold in.
    const h1 = h[1] as number;
    const s = h0 + h1;
    const r = 3 * (h0 * (delta[1] as number) + h1 * d0);
    diag[0] = 2 * s;
    sup[0] = s;
    rhs[0] = r;
    sub[1] = s;
    diag[1] = 2 * s;
    rhs[1] = r;
    thomas(sub, diag, sup, rhs, x, c, d);
  } else {
    const inner = (k: number, hl: number, hr: number, dl: number, dr: number): void => {
      sub[k] = hr;
      diag[k] = 2 * (hl + hr);
      sup[k] = hl;
      rhs[k] = 3 * (hr * dl + hl * dr);
    };
    inner(0, h[n - 1] as number, h0, delta[n - 1] as number, d0);
    for (let i = 1; i < n; i++) inner(i, h[i - 1] as number, h[i] as number, delta[i - 1] as number, delta[i] as number);
    cyclicSolve(sub, diag, sup, rhs, h0, h[n - 2] as number, x, c, d);
  }
  const slopes = new Float64Array(n + 1);
  slopes.set(x);
  slopes[n] = x[0] as number;
  return slopes;
}

/** solveBanded's Sherman–Morrison for the cyclic system (n ≥ 3), corners top and bottom. */
function cyclicSolve(
  sub: Float64Array,
  diag: Float64Array,
  sup: Float64Array,
  rhs: Float64Array,
  top: number,
  bottom: number,
  x: Float64Array,
  c: Float64Array,
  d: Float64Array,
): void {
  const n = diag.length;
  const gamma = 0 - (diag[0] as number);
  const inner = diag.slice();
  inner[0] = (diag[0] as number) - gamma;
  inner[n - 1] = (diag[n - 1] as number) - (top * bottom) / gamma;
  const y = new Float64Array(n);
  thomas(sub, inner, sup, rhs, y, c, d);
  const w = new Float64Array(n);
  w[0] = gamma;
  w[n - 1] = bottom;
  const z = new Float64Array(n);
  thomas(sub, inner, sup, w, z, c, d);
  const dot = (v: Float64Array): number => (v[0] as number) + (top * (v[n - 1] as number)) / gamma;
  const factor = dot(y) / (1 + dot(z));
  for (let i = 0; i < n; i++) x[i] = (y[i] as number) - factor * (z[i] as number);
}

/** Segments first..last of a natural spline over at least two keys, in place, from its slopes. */
export function fillNaturalSegments(into: SegmentTable, table: KeyTable, slopes: Float64Array, first: number, last: number): void {
  const { data: c, stride, offset } = into;
  const { values: p, times } = table;
  for (let i = first; i <= last; i++) {
    const r = stride * i;
    if (times) c[r] = times[i] as number;
    const j = r + offset;
    const third = (timeOf(table, i + 1) - timeOf(table, i)) / 3;
    const b0 = p[i] as number;
    const b3 = p[i + 1] as number;
    const b1 = b0 + third * (slopes[i] as number);
    const b2 = b3 - third * (slopes[i + 1] as number);
    c[j] = b0;
    c[j + 1] = 3 * (b1 - b0);
    c[j + 2] = 3 * (b0 - 2 * b1 + b2);
    c[j + 3] = b3 - b0 + 3 * (b1 - b2);
  }
}
