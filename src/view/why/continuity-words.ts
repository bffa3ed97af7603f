import type { ContinuityJoin, ResolvedOptions } from '../../spline/core';
import { formatText } from '../format';

/*
 * The continuity gallery's third panel follows the figure's cubic (issues 14, 15): its scheme,
 * its tangent rule, its keys' own handles and its cycle's seam. What it is called and what it
 * says come from the joins the math module reports, so the words are true for the state:
 * C2 for a natural spline or a B-spline, C1 for the lecture's rule at even times, C0 where a
 * rule or a broken handle leaves a corner, G1 where the handles differ only in length.
 */

export interface CubicPanel {
  /** The panel's data-kind: the scheme ('catmull-rom' for every tangent rule). */
  readonly kind: 'catmull-rom' | 'natural' | 'b-spline';
  readonly title: string;
  readonly words: string;
  /** The lowest order over the joins inside the keys (seams left out); null with none. */
  readonly order: ContinuityJoin['order'] | null;
}

const RANK: Record<ContinuityJoin['order'], number> = { none: 0, C0: 1, C1: 2, C2: 3 };

const RULE_NAMES: Record<string, string> = {
  uniform: 'Catmull-Rom',
  'time-scaled': 'Catmull-Rom',
  cardinal: 'cardinal',
  'kochanek-bartels': 'Kochanek-Bartels',
  monotone: 'monotone',
  'auto-clamped': 'auto clamped',
  flat: 'flat',
};

const list = (keys: readonly number[]) => (keys.length === 1 ? `key ${keys[0]}` : `keys ${keys.join(', ')}`);

/** The seam in words: "The seam at t = 5, one cycle into the next, is C1." */
function seamWords(seams: readonly ContinuityJoin[]): string {
  return seams
    .map((s) => {
      const where = s.seam === 'start' ? `the seam at t = ${formatText(s.t)}, where ping-pong turns,` : `the seam at t = ${formatText(s.t)}, one cycle into the next,`;
      const how = s.order === 'none' ? 'jumps in value' : s.order === 'C0' ? 'C0: the value meets, the slope jumps' : `${s.order}`;
      return ` Outside the keys, ${where} is ${how}.`;
    })
    .join('');
}

/** The keys with their own handles where the join is C1 in t but only G1 in the plane: handles of unequal length. */
export function g1Keys(joins: readonly ContinuityJoin[], handles: readonly number[]): number[] {
  return joins.filter((j) => !j.seam && j.geometric === 'G1' && RANK[j.order] >= RANK.C1 && handles.includes(j.key)).map((j) => j.key);
}

/** The cubic panel's title and words for these joins of a spline with these options; `handles` are the keys with their own handles. */
export function cubicPanel(options: ResolvedOptions, joins: readonly ContinuityJoin[], handles: readonly number[] = []): CubicPanel {
  const inner = joins.filter((j) => !j.seam);
  const seams = seamWords(joins.filter((j) => j.seam));
  const order = inner.length === 0 ? null : inner.reduce<ContinuityJoin['order']>((m, j) => (RANK[j.order] < RANK[m] ? j.order : m), 'C2');
  const at = (o: ContinuityJoin['order']) => inner.filter((j) => j.order === o).map((j) => j.key);
  if (options.interpolation === 'natural') {
    return {
      kind: 'natural',
      order,
      title: `${order === null || order === 'C2' ? 'C2' : order}: natural spline`,
      words: 'Positions, slopes and second derivatives meet (Δp″ = 0): step 3 solves one system for every key’s slope, so moving one key moves every segment.' + seams,
    };
  }
  if (options.interpolation === 'b-spline') {
    return {
      kind: 'b-spline',
      order,
      title: `${order === null || order === 'C2' ? 'C2' : order}: B-spline, not through the keys`,
      words: 'C2 at every join of its segments, which lie between the keys: the keys are de Boor points that pull the curve, and it passes through none but the end keys.' + seams,
    };
  }
  const rule = typeof options.tangents === 'string' ? options.tangents : options.tangents.rule;
  const name = RULE_NAMES[rule] ?? rule;
  // Uneven times alone make handles at thirds unequal in length (G1 in the plane, C1 in t): worth a
  // word only where a key's own handles set their lengths.
  const g1 = g1Keys(inner, handles);
  const corners = at('C0');
  if (order === null || RANK[order] >= RANK.C1) {
    return {
      kind: 'catmull-rom',
      order,
      title: g1.length > 0 ? `C1, G1 at ${list(g1)}: ${name}` : `C1: ${name}`,
      words:
        (g1.length > 0
          ? `Positions and slopes meet; at ${list(g1)} the handles on the two sides differ in length (G1: the tangent line goes on, the Bezier derivative vectors differ); the second derivative still jumps.`
          : `Positions and slopes meet${rule === 'time-scaled' ? ' (time-scaled tangents)' : ''}; the second derivative still jumps.`) + seams,
    };
  }
  if (rule === 'uniform' && handles.length === 0 && corners.length > 0) {
    return {
      kind: 'catmull-rom',
      order,
      title: 'Catmull-Rom: C1 in u, not in t',
      words: 'The lecture’s tangents are slopes per segment; with uneven key times the slopes in t differ at the keys. Time-scaled tangents make it C1 in t.' + seams,
    };
  }
  const broken = corners.filter((k) => handles.includes(k));
  const why = broken.length > 0
    ? `${list(broken)} ${broken.length === 1 ? 'has' : 'have'} broken handles: a corner, the slopes on the two sides differ`
    : rule === 'kochanek-bartels'
      ? 'the continuity parameter C ≠ 0 (or uneven times) gives the two sides different slopes: a corner'
      : 'the slopes on the two sides differ: a corner';
  return {
    kind: 'catmull-rom',
    order,
    title: order === 'none' ? `No continuity at ${list(at('none'))}: ${name}` : `C0 at ${list(corners)}: ${name}`,
    words: `Positions meet; at ${list(corners)} ${why}.` + seams,
  };
}

const capital = (s: string) => s.charAt(0).toUpperCase() + s.slice(1);

/**
 * Why the derivative plot's dp/dt (order 1) or d²p/dt² (order 2) jumps, after "… jumps by x at t":
 * true for the figure's scheme, rule and keys. `jumping` are the joins where it jumps.
 */
export function jumpReason(options: ResolvedOptions, order: 1 | 2, joins: readonly ContinuityJoin[], jumping: readonly ContinuityJoin[], handles: readonly number[] = []): string {
  if (options.interpolation === 'linear') return order === 1 ? ' — linear is C0, not C1: a corner at each key.' : '.';
  if (jumping.length > 0 && jumping.every((j) => j.seam)) return ' — at the seam, where one cycle meets the next.';
  const rule = typeof options.tangents === 'string' ? options.tangents : options.tangents.rule;
  const cubic = options.interpolation === 'catmull-rom';
  if (order === 1) {
    const broken = jumping.filter((j) => handles.includes(j.key)).map((j) => j.key);
    if (cubic && broken.length > 0) return ` — ${list(broken)}: own handles with two slopes, a corner.`;
    if (cubic && rule === 'uniform') return ' — the lecture’s tangents are slopes per segment; on uneven key times they differ in t. Time-scaled tangents remove the jumps.';
    if (cubic && rule === 'kochanek-bartels') return ' — Kochanek-Bartels with continuity C ≠ 0, or on uneven key times, gives a key two slopes: a corner.';
    return '.';
  }
  const inner = joins.filter((j) => !j.seam);
  if (inner.every((j) => j.order === 'C2')) return ' — C2: the curvature does not jump.';
  if (inner.every((j) => j.order === 'C1' || j.order === 'C2')) return ` — ${capital(cubic ? (RULE_NAMES[rule] ?? rule) : options.interpolation)} is C1, not C2.`;
  return ' — and here even dp/dt jumps: on these key times the curve is not C1 in t.';
}
