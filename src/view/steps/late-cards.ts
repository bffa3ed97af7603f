/**
 * The cards of steps 2–4: the first view fills the current step's card alone (panel.ts), and the
 * worked example's is step 1's, so these load beside the first drawing and fill their cards a
 * moment after it (late.ts). An address on another step waits for them before its first drawing.
 */
export { parameterStep } from './compute-u';
export { controlsStep } from './control-points';
export { interpolateStep } from './interpolate';
