export type { Extrapolation, Interpolation, Key, Lookup, Region, Side, SplineOptions, Tangents, UniformKeys } from './types.ts';
export type { Spline } from './spline.ts';
export type { ExactLookup } from './exact-lookup.ts';
export type { ContinuityJoin } from './continuity.ts';
export { createSpline } from './spline.ts';
export { SplineError } from './errors.ts';
export { Rational } from './rational.ts';
export { bernsteinWeights, bezier, bezierDerivative, deCasteljau } from './bezier.ts';
export { exactBernsteinWeights } from './exact-lookup.ts';
