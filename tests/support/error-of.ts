import { expect } from 'vitest';
import { SplineError } from '../../src/spline/index.ts';

/** The SplineError f throws (failing the test if it throws something else, or nothing). */
export function errorOf(f: () => unknown): SplineError {
  try {
    f();
  } catch (e) {
    expect(e).toBeInstanceOf(SplineError);
    return e as SplineError;
  }
  throw new Error('expected a SplineError');
}
