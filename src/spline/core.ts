/*
 * The public API without the schemes beyond the lecture's and the matrix forms: what the figure
 * imports, so that its first load does not carry them; it registers schemes.ts (parts.ts) when a
 * state first needs it. Library users import index.ts, which registers everything at once.
 */
export type { Extrapolation, Interpolation, Key, Lookup, Region, Side, SplineOptions, Step, Tangents, UniformKeys } from './types.ts';
export type { CreateSplineOptions, Cycle, CycleWrap, Ends, ResolvedOptions, Scheme } from './types.ts';
export type { FigureOptions } from './options.ts';
export type { NaturalTrace } from './exact-lookup.ts';
export type { Spline } from './spline.ts';
export type { ExactLookup } from './exact-lookup.ts';
export type { ContinuityJoin } from './continuity.ts';
export { createSpline } from './spline.ts';
export { SplineError } from './errors.ts';
export { OPTIONS, optionValues } from './options.ts';
export { endsOf } from './ends.ts';
export type { OptionChoices, OptionName, OptionValue } from './options.ts';
export { Rational } from './rational.ts';
export { bernsteinWeights, bezier, bezierDerivative, controlTime, deCasteljau } from './bezier.ts';
export { exactBernsteinWeights } from './exact-lookup.ts';
export type { KeySlope } from './key-slope.ts';
export { holdContinuity } from './hold.ts';
export { keySlope } from './key-slope.ts';
export type { CardinalRule, KochanekBartelsRule, PlainTangentRule, ResolvedTangentRule, TangentRule, TangentRuleName } from './tangent-rules.ts';
export { SHAPE_RANGE } from './tangent-rules.ts';
export type { Handle, HandleMode, KeyFields, KeyInterpolation } from './key-modes.ts';
export type { KeyTangents, SideTangent } from './key-tangents.ts';
export type { SolveStep } from './solve-u.ts';
export { floats } from './arithmetic.ts';
export { rationals } from './rational.ts';
export type { Arithmetic } from './arithmetic.ts';
