import { describe, expect, it } from 'vitest';
import { keyDerivation } from '../../../src/model/key-derivation';
import { slopeLines, slopeNumbers } from '../../../src/view/why/slope-lines';
import { createSpline, type CreateSplineOptions, type Key } from '../../../src/spline';
import type { VChild, VNode } from '../../../src/view/vnode';

/*
 * The slope view's lines 4–7 under each rule, as text (a fraction written (a)/(b)), with the
 * numbers worked by hand; and the hooks it shows under the figure.
 */

const LECTURE: Key[] = [{ t: 0, p: 0 }, { t: 2, p: 2 }, { t: 5, p: -4 }];

function text(v: VNode | VChild): string {
  if (typeof v === 'string') return v;
  if ('text' in v) return v.text;
  const parts = v.children.map(text);
  if (v.tag === 'mfrac') return `(${parts[0]})/(${parts[1]})`;
  if (v.tag === 'msub') return `${parts[0]}_${parts[1]}`;
  return parts.join('');
}

function lines(keys: readonly Key[], i: number, options: CreateSplineOptions = {}) {
  const d = keyDerivation(createSpline(keys, { interpolation: 'catmull-rom', ...options }), i)!;
  const all = slopeLines(keys, d);
  // flat: the math without the spaces between its pieces, for comparing formulas.
  return { d, text: all.map((l) => l.rows.map(text).join(' ')), flat: all.map((l) => l.rows.map(text).join('').replace(/\s+/g, '')), numbers: slopeNumbers(d).map((n) => `${n.name}=${n.value.toString()}`) };
}

describe('slopeLines', () => {
  it('a closed loop’s seam: key 0 and key 4 are one point, each holding one side of the handle pair', () => {
    const loop: Key[] = [{ t: 0, p: 0 }, { t: 2, p: 2 }, { t: 5, p: -4 }, { t: 7, p: 1 }, { t: 9, p: 0 }];
    // Key 0: the neighbour across the seam is key 3 (p = 1); tangent (p1 − p3)/2 = 1/2; b1 = 0 + 1/6.
    const first = lines(loop, 0, { ends: 'closed' });
    expect(first.numbers).toEqual(['secant-left=-1', 'secant-right=2', 'tangent=1/2', 'b1=1/6']);
    expect(first.text[6]).toBe('key 0 opens the loop: segment 3 arrives at the same point as key 4, so its b2 is found at key 4');
    // Key 4: the neighbour after is key 1; b2 of segment 3 = 0 − 1/6.
    const last = lines(loop, 4, { ends: 'closed' });
    expect(last.numbers).toEqual(['secant-left=-1', 'secant-right=2', 'tangent=1/2', 'b2=-1/6']);
    expect(last.text[5]).toBe('key 4 closes the loop: segment 0 leaves the same point from key 0, so its b1 is found at key 0');
    // An open end keeps its own words.
    expect(lines(LECTURE, 0).text[6]).toBe('key 0 is the first: no segment ends here, so there is no b2');
  });

  it('seven lines for every rule; the lecture’s lines 4–7 at key 1 as the notes write them', () => {
    const { text: t, flat: f, numbers } = lines(LECTURE, 1);
    expect(t).toHaveLength(7);
    expect(f[3]).toContain('f_0′=p_1−p_0=2−0=2');
    expect(f[4]).toContain('((p_2−p_0))/(2)=((−4−0))/(2)=−2');
    expect(f[5]).toContain('b_1=p_1+(p_2−p_0)/(6)=2+(−4−0)/(6)=(4)/(3)');
    expect(f[6]).toContain('b_2=p_1−(p_2−p_0)/(6)=2−(−4−0)/(6)=(8)/(3)');
    expect(t[3]).toContain('the change over the segment on each side of key 1');
    expect(numbers).toEqual(['secant-left=2', 'secant-right=-6', 'tangent=-2', 'b2=8/3', 'b1=4/3']);
  });

  it('Kochanek-Bartels T = 0.5, C = 0, B = 0: both weights (1 − 0.5)/2 = 1/4, d = (2 − 6)/4 = −1 each side', () => {
    const { text: t, flat: f, numbers } = lines(LECTURE, 1, { tangents: { rule: 'kochanek-bartels', tension: 0.5, continuity: 0, bias: 0 } });
    expect(t).toHaveLength(7);
    expect(t[3]).toContain('T = 0.5, C = 0, B = 0');
    expect(f[4]).toContain('=0.25·(2−0)+0.25·(−4−2)=−1');
    expect(f[5]).toContain('b_1=p_1+(d_1⁺)/(3)=2+(−1)/(3)=(5)/(3)');
    expect(numbers).toEqual(['secant-left=2', 'secant-right=-6', 'tangent=-1', 'b2=7/3', 'b1=5/3']);
  });

  it('Kochanek-Bartels C = 0.5 gives two tangents, so the hooks are d⁻ = −4 and d⁺ = 0', () => {
    const { numbers } = lines(LECTURE, 1, { tangents: { rule: 'kochanek-bartels', tension: 0, continuity: 0.5, bias: 0 } });
    expect(numbers).toEqual(['secant-left=2', 'secant-right=-6', 'tangent-in=-4', 'tangent-out=0', 'b2=10/3', 'b1=2']);
  });

  it('natural: the slope is global, solved −1/5 at key 1, b1 = 2 + (−1/5)·(5 − 2)/3 = 9/5', () => {
    const { text: t, flat: f, numbers } = lines(LECTURE, 1, { interpolation: 'natural' });
    expect(t[3]).toContain('The slope is global');
    expect(t[3]).toContain('step 3’s card shows the system');
    // −1/5 is a finite decimal, so the page writes it −0.2.
    expect(f[4]).toContain('m_1=−0.2');
    expect(f[5]).toContain('b_1=p_1+m_1·((t_2−t_1))/(3)=2+(−0.2)·((5−2))/(3)=1.8');
    expect(numbers).toEqual(['slope-left=1', 'slope-right=-2', 'slope=-1/5', 'b2=32/15', 'b1=9/5']);
  });

  it('B-spline: no tangent rule; the point nearest key 1 of 0:0, 1:3, 3:1, 4:4 is (7/6, 13/6), not the key (1, 3)', () => {
    const keys: Key[] = [{ t: 0, p: 0 }, { t: 1, p: 3 }, { t: 3, p: 1 }, { t: 4, p: 4 }];
    const { text: t, flat: f, numbers } = lines(keys, 1, { interpolation: 'b-spline' });
    expect(f[3]).toContain('(P_0+4P_1+P_2)/(6)=((7)/(6),(13)/(6))');
    expect(t[3]).toContain('it does not pass through p1 = 3');
    expect(f[4]).toContain('=(1)/(3)');
    expect(numbers).toEqual(['point-t=7/6', 'point-p=13/6', 'slope=1/3', 'b2=2', 'b1=7/3']);
  });

  it('broken handles at key 1: the slope comes from the handle, m⁻ = 1, m⁺ = −1, a corner', () => {
    const keys: Key[] = [LECTURE[0]!, { t: 2, p: 2, handles: 'broken', in: { slope: 1 }, out: { slope: -1 } }, LECTURE[2]!];
    const { text: t, flat: f, numbers } = lines(keys, 1);
    expect(t[4]).toContain("the slope comes from key 1's own broken handles");
    expect(t[4]).toContain('a corner');
    // b1 = 2 + (−1)·(5 − 2)/3 = 1.
    expect(f[5]).toContain('b_1=p_1+m_1⁺·((t_2−t_1))/(3)=2+(−1)·((5−2))/(3)=1');
    expect(numbers).toEqual(['slope-left=1', 'slope-right=-2', 'slope-in=1', 'slope-out=-1', 'b2=4/3', 'b1=1']);
  });

  it('monotone at the lecture’s key 1, a peak: slope 0; auto clamped likewise', () => {
    expect(lines(LECTURE, 1, { tangents: 'monotone' }).text[4]).toContain('key 1 is an extremum, so its slope is 0');
    expect(lines(LECTURE, 1, { tangents: 'auto-clamped' }).numbers).toContain('slope=0');
  });
});
