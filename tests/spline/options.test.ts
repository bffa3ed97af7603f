import { describe, expect, it } from 'vitest';
import { createSpline, OPTIONS, optionValues } from '../../src/spline/index.ts';
import { errorOf } from '../support/error-of.ts';

describe('the option table', () => {
  it('lists each option’s values in menu order, with the labels the toolbar shows', () => {
    expect(optionValues('interpolation')).toEqual(['linear', 'catmull-rom', 'natural', 'b-spline']);
    expect(optionValues('extrapolation')).toEqual(['clamp', 'extrapolate', 'loop', 'ping-pong', 'cycle-offset']);
    // Issue 14: the figure's menu lists every rule the math has.
    expect(optionValues('tangents')).toEqual(['uniform', 'time-scaled', 'cardinal', 'kochanek-bartels', 'monotone', 'auto-clamped', 'flat']);
    expect(OPTIONS.interpolation.labels).toEqual({ linear: 'Linear', 'catmull-rom': 'Catmull-Rom', natural: 'Natural (C2)', 'b-spline': 'B-spline' });
    expect(OPTIONS.extrapolation.labels).toEqual({ clamp: 'Clamp', extrapolate: 'Extrapolate', loop: 'Loop', 'ping-pong': 'Ping-pong', 'cycle-offset': 'Cycle with offset' });
    expect(OPTIONS.tangents.labels).toEqual({
      uniform: 'Lecture (uniform)',
      'time-scaled': 'Time-scaled',
      cardinal: 'Cardinal',
      'kochanek-bartels': 'Kochanek-Bartels',
      monotone: 'Monotone',
      'auto-clamped': 'Auto clamped',
      flat: 'Flat',
    });
  });

  it('takes the menu’s cardinal and kochanek-bartels only with their parameters', () => {
    // @ts-expect-error: a name the menu lists, not a rule createSpline takes
    expect(errorOf(() => createSpline({ values: [1, 2] }, { tangents: 'cardinal' })).message).toMatch(/^tangents must be .*got "cardinal"$/);
  });

  it('gives the math its defaults, and its messages list the default first', () => {
    expect(createSpline({ values: [1, 2] }).options).toEqual({
      interpolation: OPTIONS.interpolation.default,
      extrapolation: OPTIONS.extrapolation.default,
      tangents: OPTIONS.tangents.default,
    });
    // @ts-expect-error: testing a value outside the type
    expect(errorOf(() => createSpline({ values: [1] }, { interpolation: 'cubic' })).message).toBe("interpolation must be 'catmull-rom' or 'linear' or 'natural' or 'b-spline', got \"cubic\"");
    // @ts-expect-error: testing a value outside the type
    expect(errorOf(() => createSpline({ values: [1] }, { extrapolation: 'wrap' })).message).toBe("extrapolation must be 'clamp' or 'extrapolate' or 'loop' or 'ping-pong' or 'cycle-offset', got \"wrap\"");
    // @ts-expect-error: testing a value outside the type
    expect(errorOf(() => createSpline({ values: [1] }, { tangents: 7 })).message).toBe(
      "tangents must be 'uniform', 'time-scaled', 'monotone', 'auto-clamped', 'flat', { rule: 'cardinal', tension } or { rule: 'kochanek-bartels', tension, continuity, bias }, got 7",
    );
  });
});
