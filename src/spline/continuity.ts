import { schemes } from './parts.ts';

/** How two segments meet at an interior key: the jump (right minus left) of p, dp/dt, d²p/dt². */
export interface ContinuityJoin {
  key: number;
  t: number;
  valueJump: number;
  slopeJump: number;
  curvatureJump: number;
  /** The highest order of continuity that holds here (up to rounding). */
  order: 'none' | 'C0' | 'C1' | 'C2';
  /**
   * The two segments as Bezier curves in the (t, p) plane, each in its own u: 'C1' when the
   * derivative vectors (dt/du, dp/du) at the key are equal; 'G1' when they point the same way
   * but differ in length — the tangent line goes on through the key (dp/dt matches, so `order`
   * is C1 or more), yet the handles on its two sides are unequal, as aligned handles of different
   * lengths, or keys at uneven times with handles at thirds; 'G0' a corner (broken handles, or
   * the lecture's uniform rule at uneven times); 'none' where the value jumps.
   */
  geometric?: 'none' | 'G0' | 'G1' | 'C1';
  /**
   * Set on a cycle's seam (issue 15): 'end' is the join at t_n of one repetition into the next;
   * 'start' the join at t_0, where ping-pong turns from backwards to forwards.
   */
  seam?: 'start' | 'end';
}

/** One side of a join: p, dp/dt and d²p/dt² as the curve arrives or leaves. */
export interface JoinSide {
  readonly value: number;
  readonly slope: number;
  readonly curvature: number;
}

function negligible(jump: number, scale: number): boolean {
  return Math.abs(jump) <= 1e-9 * Math.max(1, scale);
}

/**
 * `coefficients(i)` gives segment i's power-form coefficients c0..c3 (see segments.ts);
 * `timeControls(i)`, where given and not null, its time's Bezier control points (weighted handles).
 */
export function continuityReport(
  coefficients: (segment: number) => ArrayLike<number>,
  duration: (segment: number) => number,
  time: (key: number) => number,
  keyCount: number,
  timeControls?: (segment: number) => ArrayLike<number> | null,
): ContinuityJoin[] {
  const joins: ContinuityJoin[] = [];
  for (let key = 1; key < keyCount - 1; key++) {
    const l = coefficients(key - 1);
    const r = coefficients(key);
    const hl = duration(key - 1);
    const hr = duration(key);
    const [l0, l1, l2, l3] = [l[0] as number, l[1] as number, l[2] as number, l[3] as number];
    const [r0, r1, r2, r3] = [r[0] as number, r[1] as number, r[2] as number, r[3] as number];
    const leftValue = l0 + l1 + l2 + l3;
    // dp/du and d²p/du² at the key, each side in its own u; time's, linear (t' = h) unless weighted.
    const [lp1, lp2, rp1, rp2] = [l1 + 2 * l2 + 3 * l3, 2 * l2 + 6 * l3, r1, 2 * r2];
    const tl = timeControls?.(key - 1) ?? null;
    const tr = timeControls?.(key) ?? null;
    // Weighted handles' time is a cubic of u (handles.ts, among the schemes, as every key's own field is).
    const [lt1, lt2] = tl ? schemes().timeDerivatives(tl, 1) : [hl, 0];
    const [rt1, rt2] = tr ? schemes().timeDerivatives(tr, 0) : [hr, 0];
    const left: JoinSide = {
      value: leftValue,
      slope: tl ? lp1 / lt1 : lp1 / hl,
      curvature: tl ? (lp2 * lt1 - lp1 * lt2) / (lt1 * lt1 * lt1) : lp2 / (hl * hl),
    };
    const right: JoinSide = {
      value: r0,
      slope: tr ? rp1 / rt1 : rp1 / hr,
      curvature: tr ? (rp2 * rt1 - rp1 * rt2) / (rt1 * rt1 * rt1) : rp2 / (hr * hr),
    };
    const scale = Math.max(Math.abs(r0), Math.abs(l0), Math.abs(r3));
    const join = joinOf(key, time(key), left, right, scale);
    let geometric: ContinuityJoin['geometric'] = 'none';
    if (join.order !== 'none') geometric = 'G0';
    if (join.order === 'C1' || join.order === 'C2') {
      const sameVector = negligible(rt1 - lt1, Math.max(lt1, rt1)) && negligible(rp1 - lp1, Math.max(Math.abs(lp1), Math.abs(rp1)));
      geometric = sameVector ? 'C1' : 'G1';
    }
    joins.push({ ...join, geometric });
  }
  return joins;
}

/**
 * The jumps right minus left, and the order that holds up to rounding (values judged against
 * `valueScale`; curvatures against the larger side's, or `curvatureScale` where the curvature is
 * a difference of larger terms).
 */
export function joinOf(key: number, t: number, left: JoinSide, right: JoinSide, valueScale: number, curvatureScale = 0): ContinuityJoin {
  const valueJump = right.value - left.value;
  const slopeJump = right.slope - left.slope;
  const curvatureJump = right.curvature - left.curvature;
  let order: ContinuityJoin['order'] = 'none';
  if (negligible(valueJump, valueScale)) {
    order = 'C0';
    if (negligible(slopeJump, Math.max(Math.abs(left.slope), Math.abs(right.slope)))) {
      order = 'C1';
      if (negligible(curvatureJump, Math.max(Math.abs(left.curvature), Math.abs(right.curvature), curvatureScale))) order = 'C2';
    }
  }
  return { key, t, valueJump, slopeJump, curvatureJump, order };
}
