import { registerSchemes } from './parts.ts';
import { SCHEMES } from './schemes.ts';
import { createSpline as createCoreSpline } from './spline.ts';

// The public API (frozen by tests/spline/api.test.ts), with every scheme and rule there at once: the
// figure imports core.ts and loads them when a state first asks.
registerSchemes(SCHEMES);

export * from './core.ts';
/** A keyframe spline through the given keys (spline.ts), every scheme and rule registered. Its own binding, so no bundler skips this file's registration. */
export const createSpline: typeof createCoreSpline = createCoreSpline;
export { applyMatrix, basisFunctions, bezierConversion, bezierConversionIn, characteristicMatrix, characteristicMatrixIn, multiply, segmentMatrix } from './matrix.ts';
export type { Matrix, MatrixScheme, SegmentMatrix } from './matrix.ts';
