import { describe, expect, it } from 'vitest';
import { linearScale, niceDomain, padDomain, valueExtent } from '../../../src/view/plot/scale';

describe('the plots’ linear scale (d3-scale’s arithmetic, worked by hand)', () => {
  it('maps and inverts: [0, 5] → [0, 500] puts t = 3 at 300 px; 300 px is t = 3', () => {
    const x = linearScale([0, 5], [0, 500]);
    expect(x(3)).toBe(300);
    expect(x.invert(300)).toBe(3);
    expect(x(-1)).toBe(-100); // no clamping: outside the keys is drawn too
    expect(x.domain()).toEqual([0, 5]);
    expect(x.range()).toEqual([0, 500]);
  });

  it('a p axis runs upwards: [−4, 2] → [300, 0] puts p = 0 at 100 px (4/6 of the way up)', () => {
    const y = linearScale([-4, 2], [300, 0]);
    expect(y(-4)).toBe(300);
    expect(y(2)).toBe(0);
    // t = 4/6 rounds: 300·(1 − 2/3) is 100.00000000000001 in floats, as in d3.
    expect(y(0)).toBeCloseTo(100, 12);
    expect(y.invert(150)).toBe(-1);
    expect(y.invert(0)).toBe(2);
  });

  it('a descending domain maps as the ascending one onto the reversed range', () => {
    const s = linearScale([10, 0], [0, 100]);
    expect(s(10)).toBe(0);
    expect(s(0)).toBe(100);
    expect(s(2.5)).toBe(75);
  });

  it('an empty domain maps everything to the middle of the range, as d3 does', () => {
    const s = linearScale([1, 1], [0, 200]);
    expect(s(1)).toBe(100);
    expect(s(7)).toBe(100);
  });

  it('ticks at round steps: [−0.37, 4.2] with 10 ticks: 4.57/10 ≈ 0.46 rounds to step 0.5 → 0, 0.5, …, 4', () => {
    const ticks = linearScale([-0.37, 4.2], [0, 1]).ticks(10);
    expect(ticks).toEqual([0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4]);
    expect(linearScale([0, 100], [0, 1]).ticks(5)).toEqual([0, 20, 40, 60, 80, 100]);
  });

  it('nice widens to the step: [−0.37, 4.2] → [−0.5, 4.5]; [0.13, 0.87] → [0.1, 0.9] (step 0.1), or [0, 1] with 5 ticks (step 0.2)', () => {
    expect(niceDomain([-0.37, 4.2])).toEqual([-0.5, 4.5]);
    expect(niceDomain([0.13, 0.87])).toEqual([0.1, 0.9]);
    expect(niceDomain([0.13, 0.87], 5)).toEqual([0, 1]);
    // Reversed stays reversed; an empty domain stays as it is.
    expect(niceDomain([4.2, -0.37])).toEqual([4.5, -0.5]);
    expect(niceDomain([3, 3])).toEqual([3, 3]);
  });

  it('copy() is the same map, and a new scale', () => {
    const x = linearScale([2, 5], [72, 1252]);
    const c = x.copy();
    expect(c).not.toBe(x);
    expect([c(2), c(5), c(3)]).toEqual([72, 1252, x(3)]);
  });
});

describe('room around what a plot draws', () => {
  it('pads [−4, 2] (length 6) by 0.15 on each side: 0.9 below and above', () => {
    const [lo, hi] = padDomain([-4, 2], 0.15);
    expect(lo).toBeCloseTo(-4.9, 12);
    expect(hi).toBeCloseTo(2.9, 12);
    // The same doubles as the inline arithmetic it replaced.
    expect(padDomain([-4, 2], 0.15)).toEqual([-4 - 0.15 * 6, 2 + 0.15 * 6]);
  });

  it('pads unevenly: 0.12 of [0, 10] is 1.2, times 1.5 below and 2.4 above', () => {
    const pad = (10 - 0) * 0.12;
    expect(padDomain([0, 10], 0.12, 1.5, 2.4)).toEqual([0 - pad * 1.5, 10 + pad * 2.4]);
    expect(padDomain([0, 10], 0.12, 1.5, 2.4)[0]).toBeCloseTo(-1.8, 12);
  });

  it('pads a single time as if it spanned 1: [3, 3] by 0.04 is [2.96, 3.04]', () => {
    expect(padDomain([3, 3], 0.04)).toEqual([3 - 0.04, 3 + 0.04]);
  });

  it('takes the least and greatest value; all the same, one either side', () => {
    expect(valueExtent([2, -4, 0])).toEqual([-4, 2]);
    expect(valueExtent([2, 2])).toEqual([1, 3]);
  });
});
