import { describe, expect, it } from 'vitest';
import * as api from '../../src/spline/index.ts';

describe('the public surface of src/spline', () => {
  it('exports exactly these names', () => {
    expect(Object.keys(api).sort()).toEqual([
      'OPTIONS',
      'Rational',
      'SHAPE_RANGE',
      'SplineError',
      'applyMatrix',
      'basisFunctions',
      'bernsteinWeights',
      'bezier',
      'bezierConversion',
      'bezierConversionIn',
      'bezierDerivative',
      'characteristicMatrix',
      'characteristicMatrixIn',
      'controlTime',
      'createSpline',
      'deCasteljau',
      'endsOf',
      'exactBernsteinWeights',
      'floats',
      'holdContinuity',
      'keySlope',
      'multiply',
      'optionValues',
      'rationals',
      'segmentMatrix',
    ]);
  });

  it('defaults to Catmull-Rom, clamp and the lecture\'s uniform tangents', () => {
    expect(api.createSpline({ values: [1, 2] }).options).toEqual({
      interpolation: 'catmull-rom',
      extrapolation: 'clamp',
      tangents: 'uniform',
    });
  });
});
