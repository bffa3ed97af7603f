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

/** `coefficients(i)` gives segment i's power-form coefficients c0..c3 (see segments.ts). */
export function continuityReport(
  coefficients: (segment: number) => ArrayLike<number>,
  duration: (segment: number) => number,
  time: (key: number) => number,
  keyCount: number,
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
    const leftSlope = (l1 + 2 * l2 + 3 * l3) / hl;
    const leftCurvature = (2 * l2 + 6 * l3) / (hl * hl);
    const rightSlope = r1 / hr;
    const rightCurvature = (2 * r2) / (hr * hr);
    const scale = Math.max(Math.abs(r0), Math.abs(l0), Math.abs(r3));
    const left = { value: leftValue, slope: leftSlope, curvature: leftCurvature };
    joins.push(joinOf(key, time(key), left, { value: r0, slope: rightSlope, curvature: rightCurvature }, scale));
  }
  return joins;
}

/** The jumps right minus left, and the order that holds up to rounding (values judged against `valueScale`). */
export function joinOf(key: number, t: number, left: JoinSide, right: JoinSide, valueScale: number): ContinuityJoin {
  const valueJump = right.value - left.value;
  const slopeJump = right.slope - left.slope;
  const curvatureJump = right.curvature - left.curvature;
  let order: ContinuityJoin['order'] = 'none';
  if (negligible(valueJump, valueScale)) {
    order = 'C0';
    if (negligible(slopeJump, Math.max(Math.abs(left.slope), Math.abs(right.slope)))) {
      order = 'C1';
      if (negligible(curvatureJump, Math.max(Math.abs(left.curvature), Math.abs(right.curvature)))) order = 'C2';
    }
  }
  return { key, t, valueJump, slopeJump, curvatureJump, order };
}
