/**
 * The cards of steps 2–4: the first view fills the current step's card alone (panel.ts), and the
 * worked example's is step 1's, so these load beside the first drawing and fill their cards a
 * moment after it (late.ts). An address on another step waits for them before its first drawing.
 * With them, the plot's layers of those steps, Catmull-Rom's handles and a B-spline's control
 * polygon (plot.ts draws them when they are in): the worked example's first view is linear, at step 1.
 */
export { parameterStep } from './compute-u';
export { controlsStep } from './control-points';
export { interpolateStep } from './interpolate';
export { controlsLayer, resultLayer, rulerLayer } from '../plot/late-step-layers';
export { currentTangent, tangents } from '../plot/tangent-layers';
export { deBoorLayer } from '../plot/de-boor';
