/*
 * Label placement with collision avoidance, pure (no DOM): labels in priority order, each with
 * candidate positions in order of preference; each label takes its first candidate whose box
 * stays inside the plot and covers no label placed before it and no marker. Greedy, O(labels²
 * + labels·markers): the plot has at most ~20 labels, so a t move stays cheap.
 */

export interface Box {
  x0: number;
  y0: number;
  x1: number;
  y1: number;
}

export type Anchor = 'start' | 'middle' | 'end';

/** A text position as SVG writes it: x with its text-anchor, y the baseline. */
export interface Spot {
  x: number;
  y: number;
  anchor: Anchor;
  /** Far from the point it names: drawn with a leader line to it. */
  leader?: boolean;
}

export interface LabelSpec {
  /** Estimated text width and font size, px. */
  width: number;
  size: number;
  spots: readonly Spot[];
  /** May be left out when no spot is clear (it repeats what another label says). */
  optional?: boolean;
  /** The point it names: when no spot is clear, the plot is searched for the clear spot nearest it. */
  near?: readonly [number, number];
}

/*
 * The glyph cell of a line of text around its baseline, as browsers lay it out for the plot's
 * fonts (DejaVu Sans: ascent 0.93 em, descent 0.24 em), so the box covers what is painted.
 */
const ASCENT = 0.93;
const DESCENT = 0.24;

export function textBox({ x, y, anchor }: Spot, width: number, size: number): Box {
  const x0 = anchor === 'start' ? x : anchor === 'end' ? x - width : x - width / 2;
  return { x0, y0: y - ASCENT * size, x1: x0 + width, y1: y + DESCENT * size };
}

/** Overlap of two boxes, or 0; touching edges do not count. */
export function overlap(a: Box, b: Box): number {
  const w = Math.min(a.x1, b.x1) - Math.max(a.x0, b.x0);
  const h = Math.min(a.y1, b.y1) - Math.max(a.y0, b.y0);
  return w > 0 && h > 0 ? w * h : 0;
}

const inside = (b: Box, bounds: Box) => b.x0 >= bounds.x0 && b.x1 <= bounds.x1 && b.y0 >= bounds.y0 && b.y1 <= bounds.y1;

/**
 * The chosen spot of each label (null: an optional label with no clear spot). When no spot is
 * clear, a required label takes the one that covers the least, so it is never lost.
 */
export function placeLabels(labels: readonly LabelSpec[], markers: readonly Box[], bounds: Box, gap = 2): (Spot | null)[] {
  const placed: Box[] = [];
  return labels.map(({ width, size, spots, optional, near }) => {
    let best: { spot: Spot; box: Box; cost: number } | null = null;
    for (const spot of spots) {
      const box = textBox(spot, width, size);
      const padded = { x0: box.x0 - gap, y0: box.y0 - gap, x1: box.x1 + gap, y1: box.y1 + gap };
      let cost = inside(box, bounds) ? 0 : 1e9;
      for (const b of placed) cost += overlap(padded, b);
      for (const m of markers) cost += overlap(padded, m);
      if (cost === 0) {
        best = { spot, box, cost };
        break;
      }
      if (!best || cost < best.cost) best = { spot, box, cost };
    }
    if (best && best.cost > 0 && near) {
      const found = scan(near, width, size, bounds, (box) => {
        const padded = { x0: box.x0 - gap, y0: box.y0 - gap, x1: box.x1 + gap, y1: box.y1 + gap };
        return !placed.some((b) => overlap(padded, b) > 0) && !markers.some((m) => overlap(padded, m) > 0);
      });
      if (found) best = { spot: found, box: textBox(found, width, size), cost: 0 };
    }
    if (!best || (best.cost > 0 && optional)) return null;
    placed.push(best.box);
    return best.spot;
  });
}

/**
 * The clear spot nearest a point on a grid over the plot (a label's last resort, drawn with a
 * leader line): rare, and at ~30 × 30 spots still far below a millisecond.
 */
function scan([px, py]: readonly [number, number], width: number, size: number, bounds: Box, clear: (b: Box) => boolean): Spot | null {
  const spots: Spot[] = [];
  for (let y = bounds.y0 + ASCENT * size; y <= bounds.y1 - DESCENT * size; y += size / 2) {
    for (let x = bounds.x0; x + width <= bounds.x1; x += 12) spots.push({ x, y, anchor: 'start', leader: true });
  }
  const d = (s: Spot) => (s.x + width / 2 - px) ** 2 + (s.y - size * 0.35 - py) ** 2;
  spots.sort((a, b) => d(a) - d(b));
  return spots.find((s) => clear(textBox(s, width, size))) ?? null;
}

/** A box of half-size r around a point: a marker (dot, circle, square) as an obstacle. */
export const around = (x: number, y: number, r: number): Box => ({ x0: x - r, y0: y - r, x1: x + r, y1: y + r });

/**
 * Spots around a point whose marker has radius r, nearest first: right, above, below, left and
 * the diagonals, then the same on rings further out (with a leader line) where the near ring is taken.
 */
export function spotsAround(x: number, y: number, r: number, size: number, first: readonly Spot[] = []): Spot[] {
  const out: Spot[] = [...first];
  const mid = y + 0.35 * size;
  for (let ring = 0; ring < 5; ring++) {
    const d = r + 4 + 1.6 * size * ring;
    const leader = ring > 0;
    const dy = d * 0.72;
    out.push(
      { x: x + d, y: mid, anchor: 'start', leader },
      { x, y: y - d - DESCENT * size, anchor: 'middle', leader },
      { x, y: y + d + ASCENT * size, anchor: 'middle', leader },
      { x: x - d, y: mid, anchor: 'end', leader },
      { x: x + dy, y: y - dy - DESCENT * size, anchor: 'start', leader },
      { x: x - dy, y: y - dy - DESCENT * size, anchor: 'end', leader },
      { x: x + dy, y: y + dy + ASCENT * size, anchor: 'start', leader },
      { x: x - dy, y: y + dy + ASCENT * size, anchor: 'end', leader },
    );
  }
  return out;
}

/*
 * Width of a text in the plot's fonts, estimated from its characters (no layout read on a t
 * move): em widths near DejaVu Sans Bold's, the widest of the fonts the plot names, so the
 * estimate errs wide on the others.
 */
const NARROW = new Set([' ', '.', ',', ':', ';', '/', '|', '(', ')', '[', ']', '⟨', '⟩', '\'', '’', 'i', 'l', 'j', 'f', 'r', 't']);
const WIDE = new Set(['m', 'w', 'M', 'W', '=', '−', '+', '×', '□']);

export function textWidth(text: string, size: number, bold = true): number {
  let em = 0;
  for (const ch of text) {
    if (ch >= '₀' && ch <= '₉') em += 0.45;
    else if (NARROW.has(ch)) em += 0.46;
    else if (WIDE.has(ch)) em += 1.0;
    else em += bold ? 0.72 : 0.66;
  }
  return em * size;
}
