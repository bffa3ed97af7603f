import type { Arithmetic } from './arithmetic.ts';
import type { KeyAccess } from './catmull-rom.ts';
import { type Tridiagonal, solveBanded } from './tridiagonal.ts';
import type { Ends } from './types.ts';

/*
 * The natural (C2 interpolating) cubic spline, in the slopes m_i = p′(t_i). With h_i = t_{i+1} − t_i
 * and δ_i = (p_{i+1} − p_i)/h_i, a cubic Hermite segment is C1 by construction; asking p″ to agree
 * at every inner key i gives one equation per key:
 *   h_i·m_{i−1} + 2(h_{i−1} + h_i)·m_i + h_{i−1}·m_{i+1} = 3(h_i·δ_{i−1} + h_{i−1}·δ_i).
 * Two more close the system, as SciPy's CubicSpline(t, p, bc_type) closes it:
 *   'natural'     p″ = 0 at both ends:  2m_0 + m_1 = 3δ_0,  m_{n−1} + 2m_n = 3δ_{n−1};
 *   'not-a-knot'  p‴ also agrees at t_1 and t_{n−1} (so the first two segments are one cubic):
 *                 h_1·m_0 + (h_0 + h_1)·m_1 = ((h_0 + 2d)·h_1·δ_0 + h_0²·δ_1)/d, d = h_0 + h_1, and its mirror;
 *                 with three keys, the parabola through them (m_0 + m_1 = 2δ_0, m_1 + m_2 = 2δ_1);
 *   'periodic'    p_n = p_0 and m_n = m_0: the inner equation at key 0 too, its neighbours wrapped,
 *                 a cyclic system in m_0 … m_{n−1}.
 * With two keys every end condition gives the line (SciPy's too). The segment's Bezier points follow
 * from the slopes: b1 = p_i + h_i·m_i/3, b2 = p_{i+1} − h_i·m_{i+1}/3.
 */

/** The system for the key slopes; with periodic ends its unknowns are m_0 … m_{n−1} (m_n = m_0). */
export function naturalSystem<T>(A: Arithmetic<T>, keys: KeyAccess<T>, ends: Ends): Tridiagonal<T> {
  const n = keys.count - 1;
  const zero = A.int(0);
  const one = A.int(1);
  const two = A.int(2);
  const three = A.int(3);
  const h: T[] = [];
  const delta: T[] = [];
  for (let i = 0; i < n; i++) {
    h.push(A.sub(keys.t(i + 1), keys.t(i)));
    delta.push(A.div(A.sub(keys.p(i + 1), keys.p(i)), h[i] as T));
  }
  const sub: T[] = [];
  const diag: T[] = [];
  const sup: T[] = [];
  const rhs: T[] = [];
  const row = (a: T, b: T, c: T, d: T): void => {
    sub.push(a);
    diag.push(b);
    sup.push(c);
    rhs.push(d);
  };
  const inner = (hl: T, hr: T, dl: T, dr: T): void =>
    row(hr, A.mul(two, A.add(hl, hr)), hl, A.mul(three, A.add(A.mul(hr, dl), A.mul(hl, dr))));
  const h0 = h[0] as T;
  const d0 = delta[0] as T;
  if (n === 1) {
    // Two keys: the line, m_0 = m_1 = δ_0.
    row(zero, one, zero, d0);
    row(zero, one, zero, d0);
    return { sub, diag, sup, rhs };
  }
  if (ends === 'periodic') {
    const hn = h[n - 1] as T;
    if (n === 2) {
      // Two unknowns: the wrapped neighbours of each are the other one, so the corners fold in.
      const h1 = h[1] as T;
      const d1 = delta[1] as T;
      const s = A.add(h0, h1);
      const r = A.mul(three, A.add(A.mul(h0, d1), A.mul(h1, d0)));
      row(zero, A.mul(two, s), s, r);
      row(s, A.mul(two, s), zero, r);
      return { sub, diag, sup, rhs };
    }
    inner(hn, h0, delta[n - 1] as T, d0);
    for (let i = 1; i < n; i++) inner(h[i - 1] as T, h[i] as T, delta[i - 1] as T, delta[i] as T);
    return { sub, diag, sup, rhs, corners: { top: h0, bottom: h[n - 2] as T } };
  }
  const parabola = ends === 'not-a-knot' && n === 2;
  if (ends === 'natural') row(zero, two, one, A.mul(three, d0));
  else if (parabola) row(zero, one, one, A.mul(two, d0));
  else {
    const h1 = h[1] as T;
    const d = A.add(h0, h1);
    row(zero, h1, d, A.div(A.add(A.mul(A.mul(A.add(h0, A.mul(two, d)), h1), d0), A.mul(A.mul(h0, h0), delta[1] as T)), d));
  }
  for (let i = 1; i < n; i++) inner(h[i - 1] as T, h[i] as T, delta[i - 1] as T, delta[i] as T);
  const hl = h[n - 2] as T;
  const hr = h[n - 1] as T;
  const dl = delta[n - 2] as T;
  const dr = delta[n - 1] as T;
  if (ends === 'natural') row(one, two, zero, A.mul(three, dr));
  else if (parabola) row(one, one, zero, A.mul(two, dr));
  else {
    const d = A.add(hl, hr);
    row(d, hl, zero, A.div(A.add(A.mul(A.mul(hr, hr), dl), A.mul(A.mul(A.add(A.mul(two, d), hr), hl), dr)), d));
  }
  return { sub, diag, sup, rhs };
}

/** The slopes m_0 … m_n (dp/dt at each key), from one O(n) solve. */
export function naturalSlopes<T>(A: Arithmetic<T>, system: Tridiagonal<T>, keyCount: number): T[] {
  const slopes = solveBanded(A, system);
  if (slopes.length < keyCount) slopes.push(slopes[0] as T);
  return slopes;
}

/** Step 3 of segment i from the key slopes: Hermite to Bezier, a third of the segment along each slope. */
export function naturalControls<T>(A: Arithmetic<T>, keys: KeyAccess<T>, slopes: ArrayLike<T>, i: number): [T, T, T, T] {
  const third = A.div(A.sub(keys.t(i + 1), keys.t(i)), A.int(3));
  const b0 = keys.p(i);
  const b3 = keys.p(i + 1);
  return [b0, A.add(b0, A.mul(third, slopes[i] as T)), A.sub(b3, A.mul(third, slopes[i + 1] as T)), b3];
}
