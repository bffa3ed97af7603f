import { select, type Selection } from 'd3-selection';
import { Rational, type ContinuityJoin, type Spline } from '../../spline/core';
import { formatDecimal, formatText } from '../format';
import { SVG_NS } from '../plot/layer';

/** One "why" view: a DOM root, redrawn whole from the model, or only what depends on t. */
export interface WhyView<M> {
  readonly root: HTMLElement;
  render(model: M): void;
  renderLookup(model: M): void;
}

export type Svg = Selection<SVGSVGElement, unknown, null, undefined>;

let svgs = 0;

/** An SVG figure with a title for screen readers; `plot` is its data-plot hook. */
export function makeSvg(parent: HTMLElement, plot: string, title: string): { svg: Svg; desc: Selection<SVGDescElement, unknown, null, undefined> } {
  const id = `sl-why-svg${++svgs}`;
  const el = document.createElementNS(SVG_NS, 'svg');
  parent.append(el);
  const svg = select(el)
    .attr('class', `sl-why-svg sl-why-${plot}`)
    .attr('data-plot', plot)
    .attr('role', 'img')
    .attr('xmlns', SVG_NS)
    .attr('aria-labelledby', `${id}-title ${id}-desc`);
  svg.append('title').attr('id', `${id}-title`).text(title);
  const desc = svg.append('desc').attr('id', `${id}-desc`);
  return { svg, desc };
}

/** A jump counts as none when it is rounding noise relative to the numbers around it. */
export function negligible(x: number, scale = 1): boolean {
  return Math.abs(x) <= 1e-9 * Math.max(1, Math.abs(scale));
}

const EXACT_KEYS = 64;

export interface ExactJumps {
  value: Rational;
  slope: Rational;
  curvature: Rational;
}

/**
 * The jumps at key i, right minus left, in exact fractions from the exact control points of the
 * segments either side (keys read as the decimals they print as). With b the n + 1 control points
 * of a segment of length h: p′ = n(b₁ − b₀)/h at its start, n(bₙ − bₙ₋₁)/h at its end, and
 * p″ = n(n − 1)(b₂ − 2b₁ + b₀)/h² at its start, n(n − 1)(bₙ − 2bₙ₋₁ + bₙ₋₂)/h² at its end.
 * Null at an end key, or when the keys have no exact form.
 */
export function exactJumps(spline: Spline, join: ContinuityJoin): ExactJumps | null {
  const keys = spline.keys;
  const i = join.key;
  // Lecture-sized key sets only: a thousand joins' exact lookups would cost more than a frame.
  if (i <= 0 || i >= keys.length - 1 || keys.length > EXACT_KEYS) return null;
  try {
    const middle = (s: number) => (keys[s]!.t + keys[s + 1]!.t) / 2;
    const left = spline.lookupExact(middle(i - 1));
    const right = spline.lookupExact(middle(i));
    if (left.segment !== i - 1 || right.segment !== i) return null;
    const end = (b: readonly Rational[], h: Rational) => {
      const n = b.length - 1;
      const N = Rational.of(BigInt(n));
      const slope = b[n]!.sub(b[n - 1]!).mul(N).div(h);
      const curvature = n < 2 ? Rational.of(0n) : b[n]!.sub(b[n - 1]!.mul(Rational.of(2n))).add(b[n - 2]!).mul(N).mul(Rational.of(BigInt(n - 1))).div(h.mul(h));
      return { p: b[n]!, slope, curvature };
    };
    const start = (b: readonly Rational[], h: Rational) => end([...b].reverse(), h.neg());
    const a = end(left.controls, left.t1.sub(left.t0));
    const z = start(right.controls, right.t1.sub(right.t0));
    return { value: z.p.sub(a.p), slope: z.slope.sub(a.slope), curvature: z.curvature.sub(a.curvature) };
  } catch {
    return null;
  }
}

/** A jump for the eye: exact when known, else 3 significant digits, "≈" when rounded, 0 for rounding noise. */
export function jumpText(x: number, scale = 1, exact: Rational | null = null): string {
  if (exact) return formatText(exact);
  if (negligible(x, scale)) return '0';
  const short = Number(x.toPrecision(3));
  return (short === x ? '' : '≈ ') + formatDecimal(short);
}

/** The hook value for a jump: the number itself, or 0 when it is rounding noise. */
export const jumpValue = (x: number, scale = 1): string => String(negligible(x, scale) ? 0 : x);

/** Rounded to 0.01 px, so paths stay short. */
export const r2 = (v: number): number => Math.round(v * 100) / 100;
