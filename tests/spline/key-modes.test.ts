import { describe, expect, it } from 'vitest';
import { type Key, createSpline } from '../../src/spline/index.ts';
import { checkedKeys } from '../../src/spline/keys.ts';
import { errorOf } from '../support/error-of.ts';
import { WORKED_KEYS } from '../support/lecture.ts';

const [K0, K1, K2] = WORKED_KEYS as [Key, Key, Key];

describe('per-key interpolation: the segment that starts at a key', () => {
  it("constant holds p₁ = 2 over [2, 5): step 3 has one control point, step 4 the weight 1, p(3) = 2", () => {
    const s = createSpline([K0, { ...K1, interpolation: 'constant' }, K2]);
    const l = s.lookup(3);
    expect(l).toMatchObject({ segment: 1, u: 1 / 3, controls: [2], weights: [1], p: 2, mode: 'constant' });
    expect(l.tangents).toBeUndefined();
    expect(s.lookupExact(3).controls.map(String)).toEqual(['2']);
    expect(s.lookupExact(3).mode).toBe('constant');
    expect(s.evaluate(4.999)).toBe(2);
    expect(s.evaluate(5)).toBe(-4);
    expect(s.derivative(4)).toBe(0);
    // Segment 0 keeps the lecture's cubic: b1 = 0 + (2 − 0)/6 = 1/3, b2 = 2 − (−4 − 0)/6 = 8/3.
    expect(s.lookupExact(1).controls.map(String)).toEqual(['0', '1/3', '8/3', '2']);
    expect(s.lookup(1).mode).toBe('cubic');
  });

  it('fields on one key near the end of a long list are found (the key table\'s pass notes them): constant holds p₉₉₈ = 5 over [998, 999)', () => {
    const keys: Key[] = Array.from({ length: 1000 }, (_, i) => ({ t: i, p: Math.sin(i) }));
    keys[998] = { t: 998, p: 5, interpolation: 'constant' };
    expect(checkedKeys(keys).ownFields).toBe(true);
    expect(checkedKeys(keys.slice(0, 998)).ownFields).toBe(false);
    expect(checkedKeys({ values: [1, 2, 3] }).ownFields).toBe(false);
    const s = createSpline(keys);
    expect(s.evaluate(998.5)).toBe(5);
    expect(s.lookup(998.5).mode).toBe('constant');
  });

  it('linear on one key of a Catmull-Rom spline gives the worked example’s answer there: p(3) = 2·(2/3) + (−4)·(1/3) = 0', () => {
    const s = createSpline([K0, { ...K1, interpolation: 'linear' }, K2]);
    expect(s.lookupExact(3).p.toString()).toBe('0');
    expect(s.lookup(3)).toMatchObject({ controls: [2, -4], mode: 'linear' });
  });

  it('cubic on one key of a linear spline: that segment uses the tangent rule, the rest stay straight', () => {
    const s = createSpline([{ ...K0, interpolation: 'cubic' }, K1, K2], { interpolation: 'linear' });
    expect(s.lookupExact(1).controls.map(String)).toEqual(['0', '1/3', '8/3', '2']);
    expect(s.lookup(3).mode).toBe('linear');
    expect(s.lookup(3).controls).toEqual([2, -4]);
  });

  it('a held last segment extrapolates flat, and the value jumps at the next key (continuity says none)', () => {
    const keys = [K0, { ...K1, interpolation: 'constant' as const }, K2, { t: 6, p: 1 }];
    const s = createSpline(keys, { extrapolation: 'extrapolate' });
    const [, join] = s.continuity();
    expect(join).toMatchObject({ key: 2, valueJump: -6, order: 'none', geometric: 'none' });
    const held = createSpline([K0, K1, { ...K2 }, { t: 6, p: 1 }].map((k, i) => (i === 2 ? { ...k, interpolation: 'constant' as const } : k)), {
      extrapolation: 'extrapolate',
    });
    expect(held.evaluate(7)).toBe(1);
  });
});

describe('handles: explicit slopes in p per unit time', () => {
  it("aligned (out slope 1 at key 1): b2 of segment 0 = 2 − 1·(2/3) = 4/3, b1 of segment 1 = 2 + 1·(3/3) = 3; the key is C1", () => {
    const s = createSpline([K0, { ...K1, out: { slope: 1 } }, K2]);
    expect(s.lookupExact(1).controls.map(String)).toEqual(['0', '1/3', '4/3', '2']);
    expect(s.lookupExact(3).controls.map(String)).toEqual(['2', '3', '-3', '-4']);
    expect(s.derivative(2, 'left')).toBeCloseTo(1, 14);
    expect(s.derivative(2, 'right')).toBeCloseTo(1, 14);
    const [join] = s.continuity();
    // Handles (Δt, Δp) = (2/3, 2/3) before the key and (1, 1) after it: one line, unequal lengths.
    expect(join).toMatchObject({ order: 'C1', geometric: 'G1' });
    expect(s.lookup(3).tangents?.[0]).toMatchObject({ source: 'handles', handles: 'aligned' });
    expect(s.lookup(3).tangents?.[0].out).toMatchObject({ slope: 1, d: 3, weight: null });
  });

  it('aligned handles of equal length, keys at equal times: C1 as Bezier curves too', () => {
    const s = createSpline([{ t: 0, p: 0 }, { t: 1, p: 1, handles: 'aligned', in: { slope: 0 } }, { t: 2, p: 0 }]);
    // Symmetric about key 1, so d²p/dt² = 6(1 − 2 + 1/6) = −5 on both sides: C2 in t as well.
    expect(s.continuity()[0]).toMatchObject({ order: 'C2', geometric: 'C1' });
  });

  it('broken: in slope 1, out slope −2, a corner: dp/dt jumps by −3', () => {
    const s = createSpline([K0, { ...K1, handles: 'broken', in: { slope: 1 }, out: { slope: -2 } }, K2]);
    expect(s.lookupExact(1).controls[2]!.toString()).toBe('4/3');
    expect(s.lookupExact(3).controls[1]!.toString()).toBe('0');
    const [join] = s.continuity();
    expect(join!.slopeJump).toBeCloseTo(-3, 13);
    expect(join).toMatchObject({ order: 'C0', geometric: 'G0' });
  });

  it('broken with one side given: the other side is the rule’s (lecture: d⁻₁ = −2, b2 = 2 + 2/3 = 8/3)', () => {
    const s = createSpline([K0, { ...K1, handles: 'broken', out: { slope: 1 } }, K2]);
    expect(s.lookupExact(1).controls[2]!.toString()).toBe('8/3');
    expect(s.lookupExact(3).controls[1]!.toString()).toBe('3');
  });

  it('the lecture’s rule at uneven times is a corner in t (G0); time-scaled is C1 in t with unequal handles (G1)', () => {
    expect(createSpline(WORKED_KEYS).continuity()[0]).toMatchObject({ order: 'C0', geometric: 'G0' });
    expect(createSpline(WORKED_KEYS, { tangents: 'time-scaled' }).continuity()[0]).toMatchObject({ order: 'C1', geometric: 'G1' });
    expect(createSpline({ values: [0, 6, 12, 0] }).continuity()[0]).toMatchObject({ order: 'C1', geometric: 'C1' });
  });

  it('spline.keys gives back the fields as written; withKey takes the new key’s fields', () => {
    const s = createSpline([K0, { ...K1, out: { slope: 1, weight: 1 / 3 } }, K2]);
    // A weight of 1/3 is the default: kept out.
    expect(s.keys[1]).toEqual({ t: 2, p: 2, out: { slope: 1 } });
    const moved = s.withKey(1, { t: 2, p: 2 });
    expect(moved.keys[1]).toEqual({ t: 2, p: 2 });
    expect(moved.controls(1)).toEqual(createSpline(WORKED_KEYS).controls(1));
    const held = s.withKey(1, { t: 2.5, p: 2, interpolation: 'constant' });
    expect(held.controls(1)).toEqual([2]);
    expect(held.evaluate(4)).toBe(2);
  });
});

describe('bad keys are refused, naming the key', () => {
  const refuse = (key: Key) => errorOf(() => createSpline([K0, key, K2]));

  it('an unknown interpolation or handle mode', () => {
    // @ts-expect-error: not a mode
    expect(refuse({ ...K1, interpolation: 'bezier' }).message).toBe("key 1: interpolation must be 'constant', 'linear' or 'cubic', got \"bezier\"");
    // @ts-expect-error: not a mode
    expect(refuse({ ...K1, handles: 'free' }).message).toBe("key 1: handles must be 'auto', 'aligned' or 'broken', got \"free\"");
  });

  it('slopes that contradict the handle mode', () => {
    expect(refuse({ ...K1, handles: 'auto', out: { slope: 1 } }).message).toBe(
      "key 1: handles 'auto' take their slopes from the rule; for in/out slopes say handles: 'aligned' or 'broken'",
    );
    expect(refuse({ ...K1, in: { slope: 1 }, out: { slope: 2 } }).message).toBe(
      "key 1: aligned handles share one slope, got in 1 and out 2 (handles: 'broken' allows a corner)",
    );
    expect(refuse({ ...K1, handles: 'broken' }).message).toBe("key 1: handles 'broken' need an in or an out slope");
    expect(refuse({ ...K1, tcb: [0, 0, 0], out: { slope: 1 } }).message).toBe(
      "key 1: tcb shapes the rule's tangents, but handles 'aligned' give the slopes: drop one",
    );
    // @ts-expect-error: a slope that is not a number
    expect(refuse({ ...K1, out: { slope: '1' } }).message).toBe('key 1: out slope must be a finite number (dp/dt), got "1"');
  });

  it('uniform keys carry no modes', () => {
    expect(errorOf(() => createSpline({ values: [0, 1, 2] }).withKey(1, { t: 1, p: 1, interpolation: 'constant' })).message).toBe(
      'key 1: keys at uniform times carry no interpolation, tcb or handles; give explicit { t, p } keys',
    );
  });
});
