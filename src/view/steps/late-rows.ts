/**
 * The step rows of the rules and schemes beyond the lecture's linear and Catmull-Rom: loaded the
 * first time a state needs one (late.ts), so the worked example's first load does without them.
 */
export { cycleStep } from './cycle-wrap';
export { solveRows } from './solve-rows';
export { tangentRuleStep } from './tangent-rows';
export { naturalStep } from './natural-rows';
export { bSplineStep } from './b-spline-rows';
