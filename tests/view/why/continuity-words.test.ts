import { describe, expect, it } from 'vitest';
import { cubicPanel, jumpReason } from '../../../src/view/why/continuity-words';
import { createSpline, type CreateSplineOptions, type Key } from '../../../src/spline';

/* The gallery's third panel, named and worded from the joins of the figure's cubic. */

const LECTURE: Key[] = [{ t: 0, p: 0 }, { t: 2, p: 2 }, { t: 5, p: -4 }];
const EVEN: Key[] = [{ t: 0, p: 0 }, { t: 1, p: 2 }, { t: 2, p: -1 }, { t: 3, p: 0 }];

function panelOf(keys: readonly Key[], options: CreateSplineOptions) {
  const spline = createSpline(keys, { interpolation: 'catmull-rom', ...options });
  const handles = keys.flatMap((k, i) => (k.handles && k.handles !== 'auto' ? [i] : []));
  return { spline, panel: cubicPanel(spline.options, spline.continuity(), handles) };
}

describe('the continuity gallery’s cubic panel', () => {
  it('natural on 0:0, 2:2, 5:−4: C2, p″ = −9/5 from both sides of key 1 (from the slopes 8/5, −1/5, −29/10)', () => {
    const { spline, panel } = panelOf(LECTURE, { interpolation: 'natural' });
    // Left: (2/h₀)(m₀ + 2m₁ − 3δ₀) = (2/2)(8/5 − 2/5 − 3) = −9/5; right: (2/h₁)(3δ₁ − 2m₁ − m₂) = (2/3)(−6 + 2/5 + 29/10) = −9/5.
    expect(spline.secondDerivative(2, 'left')).toBeCloseTo(-9 / 5, 12);
    expect(spline.secondDerivative(2, 'right')).toBeCloseTo(-9 / 5, 12);
    expect(panel).toMatchObject({ kind: 'natural', order: 'C2', title: 'C2: natural spline' });
    expect(panel.words).toContain('Δp″ = 0');
  });

  it('B-spline: C2, and says it does not pass through the keys', () => {
    const { panel } = panelOf([{ t: 0, p: 0 }, { t: 1, p: 3 }, { t: 3, p: 1 }, { t: 4, p: 4 }], { interpolation: 'b-spline' });
    expect(panel).toMatchObject({ kind: 'b-spline', order: 'C2', title: 'C2: B-spline, not through the keys' });
  });

  it('the lecture’s rule at uneven times is C1 in u only; time-scaled is C1 in t', () => {
    // Key 1: d = −2 per segment: −2/2 = −1 in t on the left, −2/3 on the right, a corner.
    expect(panelOf(LECTURE, {}).panel).toMatchObject({ order: 'C0', title: 'Catmull-Rom: C1 in u, not in t' });
    expect(panelOf(LECTURE, { tangents: 'time-scaled' }).panel).toMatchObject({ order: 'C1', title: 'C1: Catmull-Rom' });
  });

  it('broken handles at key 1 (in 1, out −1): C0 there, the words say why', () => {
    const keys: Key[] = [LECTURE[0]!, { t: 2, p: 2, handles: 'broken', in: { slope: 1 }, out: { slope: -1 } }, LECTURE[2]!];
    const { spline, panel } = panelOf(keys, { tangents: 'time-scaled' });
    expect(spline.continuity()[0]!.slopeJump).toBeCloseTo(-2, 12);
    expect(panel.title).toBe('C0 at key 1: Catmull-Rom');
    expect(panel.words).toContain('key 1 has broken handles');
  });

  it('aligned handles of unequal length: in weight 1/4 of 2 = 0.5 in time, out 1/3 of 3 = 1: C1 in t, G1 in the plane', () => {
    const keys: Key[] = [LECTURE[0]!, { t: 2, p: 2, handles: 'aligned', in: { slope: 1, weight: 0.25 }, out: { slope: 1 } }, LECTURE[2]!];
    expect(panelOf(keys, { tangents: 'time-scaled' }).panel.title).toBe('C1, G1 at key 1: Catmull-Rom');
    // In weight 1/2 of 2 = 1 in time, out 1/3 of 3 = 1: equal handles, C1 in the plane too.
    const equal: Key[] = [LECTURE[0]!, { t: 2, p: 2, handles: 'aligned', in: { slope: 1, weight: 0.5 }, out: { slope: 1 } }, LECTURE[2]!];
    expect(panelOf(equal, { tangents: 'time-scaled' }).panel.title).toBe('C1: Catmull-Rom');
  });

  it('Kochanek-Bartels with C = 0.5 makes corners: d⁻ = −4, d⁺ = 0 at key 1', () => {
    const { panel } = panelOf(LECTURE, { tangents: { rule: 'kochanek-bartels', tension: 0, continuity: 0.5, bias: 0 } });
    expect(panel.title).toBe('C0 at key 1: Kochanek-Bartels');
  });

  it('cycles: a closed loop’s seam is C1; a plain loop of 0:0, 2:2, 5:−4 jumps from −4 back to 0', () => {
    expect(panelOf(EVEN, { ends: 'closed', extrapolation: 'loop' }).panel.words).toContain('the seam at t = 3, one cycle into the next, is C1');
    expect(panelOf(LECTURE, { extrapolation: 'loop' }).panel.words).toContain('the seam at t = 5, one cycle into the next, is jumps in value');
  });
});

describe('the derivative plot’s reason for a jump', () => {
  const reason = (keys: readonly Key[], options: CreateSplineOptions, order: 1 | 2) => {
    const spline = createSpline(keys, { interpolation: 'catmull-rom', ...options });
    const joins = spline.continuity();
    const jumping = joins.filter((j) => Math.abs(order === 1 ? j.slopeJump : j.curvatureJump) > 1e-9);
    const handles = keys.flatMap((k, i) => (k.handles && k.handles !== 'auto' ? [i] : []));
    return jumpReason(spline.options, order, joins, jumping, handles);
  };
  it('natural: C2; monotone: C1 not C2; broken handles: the key’s own two slopes', () => {
    expect(reason(LECTURE, { interpolation: 'natural' }, 2)).toBe(' — C2: the curvature does not jump.');
    // Monotone on 0:0, 1:1, 2:3, 3:4: slopes 3/4, 3/2, 3/2, 3/4; at key 1 p″ is 2(3/4 + 3 − 3) = 3/2
    // from the left and 2(6 − 3 − 3/2) = 3 from the right: C1, not C2.
    expect(reason([{ t: 0, p: 0 }, { t: 1, p: 1 }, { t: 2, p: 3 }, { t: 3, p: 4 }], { tangents: 'monotone' }, 2)).toBe(' — Monotone is C1, not C2.');
    const keys: Key[] = [LECTURE[0]!, { t: 2, p: 2, handles: 'broken', in: { slope: 1 }, out: { slope: -1 } }, LECTURE[2]!];
    expect(reason(keys, { tangents: 'time-scaled' }, 1)).toBe(' — key 1: own handles with two slopes, a corner.');
    expect(reason(LECTURE, {}, 1)).toContain('Time-scaled tangents remove the jumps');
  });
  it('a loop that only jumps at its seam says so', () => {
    expect(reason(EVEN, { interpolation: 'natural', ends: 'not-a-knot', extrapolation: 'loop' }, 1)).toBe(' — at the seam, where one cycle meets the next.');
  });
});
