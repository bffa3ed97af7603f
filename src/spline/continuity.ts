/** How two segments meet at an interior key: the jump (right minus left) of p, dp/dt, d²p/dt². */
export interface ContinuityJoin {
  key: number;
  t: number;
  valueJump: number;
  slopeJump: number;
  curvatureJump: number;
  /** The highest order of continuity that holds here (up to rounding). */
  order: 'none' | 'C0' | 'C1' | 'C2';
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
    const valueJump = r0 - leftValue;
    const slopeJump = rightSlope - leftSlope;
    const curvatureJump = rightCurvature - leftCurvature;
    const scale = Math.max(Math.abs(r0), Math.abs(l0), Math.abs(r3));
    let order: ContinuityJoin['order'] = 'none';
    if (negligible(valueJump, scale)) {
      order = 'C0';
      if (negligible(slopeJump, Math.max(Math.abs(leftSlope), Math.abs(rightSlope)))) {
        order = 'C1';
        if (negligible(curvatureJump, Math.max(Math.abs(leftCurvature), Math.abs(rightCurvature)))) order = 'C2';
      }
    }
    joins.push({ key, t: time(key), valueJump, slopeJump, curvatureJump, order });
  }
  return joins;
}
