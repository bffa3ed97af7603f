import { describe, expect, it } from 'vitest';
import { applyIntent, type Intent } from '../../src/model/intent';
import { buildScene } from '../../src/model/scene';
import { DEFAULT_STATE, setSlope, type AppState } from '../../src/model/state';
import { makeFrame, type Frame } from '../../src/view/plot/frame';
import { planRedraw, type Redraw, type Size } from '../../src/view/redraw';

/** The lecture's worked example, <0,0>, <2,2>, <5,−4>, linear, t = 3, drawn at 640 × 400: x from −0.9 to 5.9, p from −6 to 4. */
const WORKED = DEFAULT_STATE;
const SIZE: Size = { width: 640, height: 400, scale: 1 };

const after = (state: AppState, intent: Intent) => applyIntent(state, intent).state;
const domains = (f: Frame) => ({ x: f.x.domain().map((v) => Number(v.toPrecision(12))), y: f.y.domain() });

/**
 * The plan for a change from `prev` (drawn at SIZE) to `next`, and how often the plot's size
 * (a layout read) was asked for.
 */
function plan(prev: AppState, next: AppState, o: { dragging?: boolean; force?: boolean; size?: Size; first?: boolean } = {}) {
  const before = buildScene(prev);
  const frame = o.first ? null : makeFrame(SIZE.width, SIZE.height, before.spline, prev.t);
  let reads = 0;
  const redraw: Redraw = planRedraw({
    prev,
    next,
    frame,
    scene: buildScene(next, before),
    size: () => (reads++, o.size ?? SIZE),
    dragging: o.dragging ?? false,
    force: o.force ?? false,
  });
  return { redraw, reads, frame };
}

describe('planRedraw: t, the step and the slope view redraw only the lookup', () => {
  it('t = 3 → 4 (inside the frame) redraws the lookup in the same frame, without reading the size', () => {
    const { redraw, reads, frame } = plan(WORKED, after(WORKED, { kind: 'set-t', t: 4, place: 'grid' }));
    expect(redraw).toEqual({ kind: 'lookup', frame, whyViews: 'lookup' });
    expect(redraw.frame).toBe(frame);
    expect(reads).toBe(0);
  });

  it('the next step redraws the lookup', () => {
    const { redraw, reads } = plan(WORKED, after(WORKED, { kind: 'step', by: 1 }));
    expect(redraw.kind).toBe('lookup');
    expect(reads).toBe(0);
  });

  it('another slope key redraws the why-views whole, the rest as the lookup', () => {
    const { redraw } = plan(WORKED, setSlope(WORKED, 2, 7));
    expect(redraw).toMatchObject({ kind: 'lookup', whyViews: 'all' });
  });

  it('t = 7, past the frame’s 5.9, redraws all in a frame that reaches 7 + 0.05·(7 + 0.9) = 7.395', () => {
    const { redraw, reads, frame } = plan(WORKED, after(WORKED, { kind: 'set-t', t: 7, place: 'grid' }));
    expect(redraw.kind).toBe('all');
    expect(redraw.frame).not.toBe(frame);
    expect(domains(redraw.frame).x).toEqual([-0.9, 7.395]);
    // The size changes only with the layout, and a resize forces a redraw: t never reads it.
    expect([redraw.frame.width, redraw.frame.height, reads]).toEqual([640, 400, 0]);
  });
});

describe('planRedraw: keys moved in place', () => {
  it('nudging key 1 up by 0.1 (p = 2.1; p still in −6..4) redraws key 1 only, in the same frame', () => {
    const { redraw, reads, frame } = plan(WORKED, after(WORKED, { kind: 'nudge-key', index: 1, dt: 0, dp: 0.1 }));
    expect(redraw).toEqual({ kind: 'keys', frame, moved: [1] });
    expect(redraw.frame).toBe(frame);
    expect(reads).toBe(0);
  });

  it('nudging key 1 up by 1 (p = 3) refits the scales to p from −6 to 6 and redraws all', () => {
    const { redraw, reads } = plan(WORKED, after(WORKED, { kind: 'nudge-key', index: 1, dt: 0, dp: 1 }));
    expect(redraw.kind).toBe('all');
    expect(domains(redraw.frame).y).toEqual([-6, 6]);
    expect(reads).toBe(0);
  });

  it('typing p₂ = −10 refits the scales to p from −14 to 6 and redraws all', () => {
    const { redraw } = plan(WORKED, after(WORKED, { kind: 'edit-key', index: 2, field: 'p', text: '-10' }));
    expect(redraw.kind).toBe('all');
    expect(domains(redraw.frame).y).toEqual([-14, 6]);
  });

  it('dragging key 1 to p = −10 keeps the scales (t and the keys stay in −0.9..5.9) and redraws key 1', () => {
    const next = after(WORKED, { kind: 'move-key', index: 1, t: 2, p: -10, place: 'grid' });
    const { redraw, frame } = plan(WORKED, next, { dragging: true });
    expect(redraw).toEqual({ kind: 'keys', frame, moved: [1] });
  });

  it('dragging key 2 to t = 8, past 5.9, redraws all in a new frame from −1.44 to 9.44', () => {
    const next = after(WORKED, { kind: 'move-key', index: 2, t: 8, p: -4, place: 'grid' });
    const { redraw, frame } = plan(WORKED, next, { dragging: true });
    expect(redraw.kind).toBe('all');
    expect(redraw.frame).not.toBe(frame);
    expect(domains(redraw.frame).x).toEqual([-1.44, 9.44]);
  });
});

describe('planRedraw: everything', () => {
  it('a key added redraws all in a fresh frame', () => {
    const { redraw, reads, frame } = plan(WORKED, after(WORKED, { kind: 'add-key' }));
    expect(redraw.kind).toBe('all');
    expect(redraw.frame).not.toBe(frame);
    expect(reads).toBe(1);
  });

  it('a key removed redraws all', () => {
    expect(plan(WORKED, after(WORKED, { kind: 'remove-key', index: 1 })).redraw.kind).toBe('all');
  });

  it('another interpolation redraws all', () => {
    expect(plan(WORKED, after(WORKED, { kind: 'interpolation', value: 'catmull-rom' })).redraw.kind).toBe('all');
  });

  it('a view turned on redraws all, though the spline is the same', () => {
    expect(plan(WORKED, after(WORKED, { kind: 'toggle-view', view: 'derivative' })).redraw.kind).toBe('all');
  });

  it('a resize to 800 × 500 redraws all at that size', () => {
    const { redraw, reads } = plan(WORKED, WORKED, { force: true, size: { width: 800, height: 500, scale: 1 } });
    expect(redraw.kind).toBe('all');
    expect([redraw.frame.width, redraw.frame.height]).toEqual([800, 500]);
    expect(reads).toBe(1);
  });

  it('Present mode at the same plot units but 1.5 screen px per unit redraws all, at that scale', () => {
    const { redraw } = plan(WORKED, WORKED, { force: true, size: { ...SIZE, scale: 1.5 } });
    expect(redraw.kind).toBe('all');
    expect([redraw.frame.width, redraw.frame.height, redraw.frame.scale]).toEqual([640, 400, 1.5]);
  });

  it('a forced redraw at the same size (the end of a drag) makes the frame afresh', () => {
    const { redraw, frame } = plan(WORKED, WORKED, { force: true });
    expect(redraw.kind).toBe('all');
    expect(redraw.frame).not.toBe(frame);
    expect(domains(redraw.frame)).toEqual(domains(frame!));
  });

  it('a forced redraw at the same size during a key drag keeps the frame the drag is drawn in', () => {
    const { redraw, frame } = plan(WORKED, WORKED, { force: true, dragging: true });
    expect(redraw).toEqual({ kind: 'all', frame });
    expect(redraw.frame).toBe(frame);
  });

  it('the first drawing reads the size once and makes the frame', () => {
    const { redraw, reads } = plan(WORKED, WORKED, { first: true });
    expect(redraw.kind).toBe('all');
    expect(domains(redraw.frame)).toEqual({ x: [-0.9, 5.9], y: [-6, 4] });
    expect(reads).toBe(1);
  });
});
