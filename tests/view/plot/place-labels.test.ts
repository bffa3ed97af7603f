import { describe, expect, it } from 'vitest';
import { overlap, placeLabels, spotsAround, textBox, textWidth } from '../../../src/view/plot/place-labels';

const bounds = { x0: 0, y0: 0, x1: 400, y1: 300 };

describe('label placement (greedy, in priority order, against placed labels and markers)', () => {
  it('a text box from its baseline and anchor: 100 px wide at 20 px, from 18.6 above the baseline to 4.8 below', () => {
    expect(textBox({ x: 50, y: 100, anchor: 'start' }, 100, 20)).toEqual({ x0: 50, y0: 81.4, x1: 150, y1: 104.8 });
    expect(textBox({ x: 50, y: 100, anchor: 'end' }, 100, 20).x0).toBe(-50);
    expect(textBox({ x: 50, y: 100, anchor: 'middle' }, 100, 20).x0).toBe(0);
  });

  it('overlap is the shared area; boxes that only touch share none', () => {
    expect(overlap({ x0: 0, y0: 0, x1: 10, y1: 10 }, { x0: 5, y0: 8, x1: 20, y1: 20 })).toBe(10);
    expect(overlap({ x0: 0, y0: 0, x1: 10, y1: 10 }, { x0: 10, y0: 0, x1: 20, y1: 10 })).toBe(0);
  });

  it('the first label keeps its first spot; a later one that would cover it takes its next clear spot', () => {
    const a = { x: 100, y: 100, anchor: 'start' as const };
    const b = { x: 100, y: 140, anchor: 'start' as const };
    // Both 80 × (18.6 + 4.8) at 20 px: the second's first spot is the first's own.
    const placed = placeLabels([{ width: 80, size: 20, spots: [a] }, { width: 80, size: 20, spots: [a, b] }], [], bounds);
    expect(placed).toEqual([a, b]);
  });

  it('a marker under a spot sends the label on; a spot outside the plot is not taken', () => {
    const under = { x: 10, y: 30, anchor: 'start' as const };
    const off = { x: 380, y: 30, anchor: 'start' as const }; // 380 + 60 > 400
    const free = { x: 200, y: 30, anchor: 'start' as const };
    const dot = { x0: 20, y0: 15, x1: 36, y1: 31 };
    expect(placeLabels([{ width: 60, size: 20, spots: [under, off, free] }], [dot], bounds)).toEqual([free]);
  });

  it('with no clear spot an optional label is left out, a required one takes the spot covering least', () => {
    const s1 = { x: 0, y: 20, anchor: 'start' as const };
    const s2 = { x: 50, y: 20, anchor: 'start' as const };
    const wall = { x0: 0, y0: 0, x1: 100, y1: 30 };
    const small = { x0: 95, y0: 0, x1: 140, y1: 30 };
    expect(placeLabels([{ width: 100, size: 20, spots: [s1, s2], optional: true }], [wall], bounds)).toEqual([null]);
    // With the 2 px gap s1 covers the wall 100 px wide; s2 covers it 52 and the small box 45 px wide: 97 < 100, s2.
    expect(placeLabels([{ width: 100, size: 20, spots: [s1, s2] }], [wall, small], bounds)).toEqual([s2]);
  });

  it('with no clear spot among its own, a label naming a point takes the clear grid spot nearest it, with a leader', () => {
    const blocked = { x: 0, y: 20, anchor: 'start' as const };
    const wall = { x0: 0, y0: 0, x1: 400, y1: 150 };
    const [spot] = placeLabels([{ width: 40, size: 20, spots: [blocked], near: [20, 100] }], [wall], bounds);
    // The first grid row whose box (18.6 above the baseline, 2 px gap) clears y = 150: baseline ≥ 170.6.
    expect(spot!.leader).toBe(true);
    expect(spot!.y - 18.6 - 2).toBeGreaterThanOrEqual(150);
    expect(spot!.y - 18.6 - 2).toBeLessThan(160);
  });

  it('spots around a point: right of its marker first, then above, below, left; further rings get leaders', () => {
    const spots = spotsAround(100, 100, 8, 20);
    expect(spots.slice(0, 4).map((s) => [s.x, s.anchor])).toEqual([[112, 'start'], [100, 'middle'], [100, 'middle'], [88, 'end']]);
    expect(spots[0]!.leader).toBe(false);
    expect(spots[8]!.x).toBe(100 + 12 + 32);
    expect(spots[8]!.leader).toBe(true);
  });

  it('text widths err wide: "b₁" at 19 px is 0.72 + 0.45 em, "p(3) = 10/27" has four narrow and two wide characters', () => {
    expect(textWidth('b₁', 19)).toBeCloseTo(19 * 1.17, 10);
    // p 0.72, ( 0.46, 3 0.72, ) 0.46, space 0.46, = 1.0, space 0.46, 1 0.72, 0 0.72, / 0.46, 2 0.72, 7 0.72
    expect(textWidth('p(3) = 10/27', 21)).toBeCloseTo(21 * 7.62, 10);
  });
});
