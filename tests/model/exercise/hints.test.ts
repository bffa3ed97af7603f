import { describe, expect, it } from 'vitest';
import { exerciseTrace, hintLadder, MISTAKE_IDS, MISTAKE_WORDS, type Exercise } from '../../../src/model/exercise/index.ts';
import { WORKED_KEYS } from '../../support/lecture.ts';

const worked = (interpolation: 'linear' | 'catmull-rom', t = 3, extrapolation: 'clamp' | 'extrapolate' = 'clamp'): Exercise => ({
  keys: WORKED_KEYS,
  t,
  options: { interpolation, extrapolation, tangents: 'uniform' },
});

describe('hint ladders on the worked example', () => {
  it('step 2: the formula with the numbers, then u = 1/3', () => {
    expect(hintLadder(exerciseTrace(worked('linear')), 'u')).toMatchObject({
      formula: 'u = (t − t₁)/(t₂ − t₁) = (3 − 2)/(5 − 2)',
      reveal: 'u = 1/3',
    });
  });
  it('step 4, linear: 2·(1 − 1/3) + (−4)·(1/3), then p = 0', () => {
    expect(hintLadder(exerciseTrace(worked('linear')), 'p')).toMatchObject({
      formula: 'p = b₀(1 − u) + b₁·u = 2·(1 − 1/3) + (−4)·(1/3)',
      reveal: 'p = 0',
    });
  });
  it('step 3, Catmull-Rom: b1 = 2 + (−4 − 0)/6; b2 names the end key standing in for p₃', () => {
    const trace = exerciseTrace(worked('catmull-rom'));
    expect(hintLadder(trace, 'b1')).toMatchObject({ formula: 'b₁ = p₁ + (p₂ − p₀)/6 = 2 + ((−4) − 0)/6', reveal: 'b₁ = 4/3' });
    expect(hintLadder(trace, 'b2')).toMatchObject({
      formula: 'b₂ = p₂ − (p₃ − p₁)/6 = (−4) − ((−4) − 2)/6 (p₃ is missing: the end key p₂ stands in)',
      reveal: 'b₂ = −3',
    });
  });
  it('outside the keys: u held, and extrapolation along the end slope (linear, t = 6: slope −2, p = −6)', () => {
    const trace = exerciseTrace(worked('linear', 6, 'extrapolate'));
    expect(hintLadder(trace, 'u').formula).toBe('u is held at 1 (after the last key)');
    expect(hintLadder(trace, 'p')).toMatchObject({ formula: 'p = p_end + slope·(t − t_end), slope = −2: p = (−4) + (−2)·(6 − 5)', reveal: 'p = −6' });
  });
  it('no rung but the reveal states the answer of its field (u = 1/3 appears only in the reveal)', () => {
    const { first, formula } = hintLadder(exerciseTrace(worked('linear')), 'u');
    expect(`${first} ${formula}`).not.toContain('1/3');
  });
  it('every mistake has a sentence', () => {
    for (const id of MISTAKE_IDS) expect(MISTAKE_WORDS[id]).toMatch(/^[A-Z].*\.$/);
  });
});
