import type { Arithmetic } from './arithmetic.ts';

/*
 * A tridiagonal system: row i reads sub[i]·x_{i−1} + diag[i]·x_i + sup[i]·x_{i+1} = rhs[i]
 * (sub[0] and sup[n−1] unused). Cyclic systems add corners: `top` at row 0, column n−1, and
 * `bottom` at row n−1, column 0.
 */
export interface Tridiagonal<T> {
  readonly sub: readonly T[];
  readonly diag: readonly T[];
  readonly sup: readonly T[];
  readonly rhs: readonly T[];
  readonly corners?: { readonly top: T; readonly bottom: T };
}

/**
 * The Thomas algorithm: Gaussian elimination down the band, then back substitution, O(n). Stable
 * without pivoting for the diagonally dominant systems splines make; exact in rationals.
 */
export function solveTridiagonal<T>(A: Arithmetic<T>, sub: readonly T[], diag: readonly T[], sup: readonly T[], rhs: readonly T[]): T[] {
  const n = diag.length;
  const c: T[] = new Array<T>(n);
  const d: T[] = new Array<T>(n);
  let pivot = diag[0] as T;
  c[0] = A.div(sup[0] ?? A.int(0), pivot);
  d[0] = A.div(rhs[0] as T, pivot);
  for (let i = 1; i < n; i++) {
    const a = sub[i] as T;
    pivot = A.sub(diag[i] as T, A.mul(a, c[i - 1] as T));
    c[i] = i < n - 1 ? A.div(sup[i] as T, pivot) : A.int(0);
    d[i] = A.div(A.sub(rhs[i] as T, A.mul(a, d[i - 1] as T)), pivot);
  }
  const x: T[] = new Array<T>(n);
  x[n - 1] = d[n - 1] as T;
  for (let i = n - 2; i >= 0; i--) x[i] = A.sub(d[i] as T, A.mul(c[i] as T, x[i + 1] as T));
  return x;
}

/**
 * A system with or without corners. The cyclic one (n ≥ 3) by Sherman–Morrison: with γ = −diag[0],
 * the matrix is T + w·vᵀ for w = (γ, 0, …, 0, bottom), v = (1, 0, …, 0, top/γ), where T is
 * tridiagonal with diag[0] − γ and diag[n−1] − top·bottom/γ. Solve T·y = rhs and T·z = w; then
 * x = y − z·(v·y)/(1 + v·z). Two Thomas passes: still O(n).
 */
export function solveBanded<T>(A: Arithmetic<T>, system: Tridiagonal<T>): T[] {
  const { sub, diag, sup, rhs, corners } = system;
  if (!corners) return solveTridiagonal(A, sub, diag, sup, rhs);
  const n = diag.length;
  const { top, bottom } = corners;
  const gamma = A.sub(A.int(0), diag[0] as T);
  const inner = diag.slice();
  inner[0] = A.sub(diag[0] as T, gamma);
  inner[n - 1] = A.sub(diag[n - 1] as T, A.div(A.mul(top, bottom), gamma));
  const y = solveTridiagonal(A, sub, inner, sup, rhs);
  const w: T[] = diag.map(() => A.int(0));
  w[0] = gamma;
  w[n - 1] = bottom;
  const z = solveTridiagonal(A, sub, inner, sup, w);
  const dot = (x: readonly T[]): T => A.add(x[0] as T, A.div(A.mul(top, x[n - 1] as T), gamma));
  const factor = A.div(dot(y), A.add(A.int(1), dot(z)));
  return y.map((yi, i) => A.sub(yi, A.mul(factor, z[i] as T)));
}

/** The system as a dense matrix, row by row, for showing it (corners included). */
export function denseMatrix<T>(A: Arithmetic<T>, system: Tridiagonal<T>): T[][] {
  const n = system.diag.length;
  const rows: T[][] = [];
  for (let i = 0; i < n; i++) {
    const row: T[] = new Array<T>(n).fill(A.int(0));
    if (i > 0) row[i - 1] = system.sub[i] as T;
    row[i] = system.diag[i] as T;
    if (i < n - 1) row[i + 1] = system.sup[i] as T;
    rows.push(row);
  }
  if (system.corners && n >= 3) {
    (rows[0] as T[])[n - 1] = system.corners.top;
    (rows[n - 1] as T[])[0] = system.corners.bottom;
  }
  return rows;
}
