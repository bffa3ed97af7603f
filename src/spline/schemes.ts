import { createBSpline } from './b-spline-spline.ts';
import { continuityReport } from './continuity.ts';
import { cycleSeams, cycledDerivative, cycledLookup, exactCycle, floatCycle } from './cycle-lookup.ts';
import { handleTimes, timeDerivatives } from './handles.ts';
import { keyModes, replaceMode } from './key-mode-check.ts';
import { kochanekBartelsTangents } from './kochanek-bartels.ts';
import { applyMatrix, segmentMatrix } from './matrix.ts';
import { fillNaturalSegments } from './natural-fill.ts';
import { naturalRule } from './natural-rule.ts';
import type { Schemes } from './parts.ts';
import { ruleTangents } from './rule-tangents.ts';
import { solveU, solveUValue } from './solve-u.ts';
import type { Spline } from './spline.ts';
import { denseMatrix } from './tridiagonal.ts';

/** A B-spline segment's time Bezier points: C·g on the de Boor times (matrix.ts). */
function bSplineTimes(spline: Spline, segment: number): number[] {
  const m = segmentMatrix(spline, segment);
  return applyMatrix(m.conversion, m.timeGeometry!);
}

/** The schemes beyond the lecture's (parts.ts), for registerSchemes: the figure loads this module as a chunk of its own. */
export const SCHEMES: Schemes = {
  createBSpline,
  bSplineTimes,
  naturalRule,
  fillNaturalSegments,
  denseMatrix,
  ruleTangents,
  kochanekBartelsTangents,
  keyModes,
  replaceMode,
  handleTimes,
  timeDerivatives,
  solveU,
  solveUValue,
  floatCycle,
  exactCycle,
  cycleSeams,
  cycledLookup,
  cycledDerivative,
  continuityReport,
};
