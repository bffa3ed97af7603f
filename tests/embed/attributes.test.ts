import { describe, expect, it } from 'vitest';
import { DEFAULT_STATE, type AppState } from '../../src/model/state';
import { attributesFor, readLayout, readState } from '../../src/embed/attributes';

const get = (attrs: Record<string, string>) => (name: string) => attrs[name] ?? null;
const PANELS = ['steps', 'table', 'toolbar'] as const;

describe('readState: attributes to state', () => {
  it('reads the worked example', () => {
    const { state, errors } = readState(get({ keys: '0:0,4:8', t: '1' }), null);
    expect(errors).toEqual([]);
    expect(state.keys).toEqual({ kind: 'explicit', keys: [{ t: 0, p: 0 }, { t: 4, p: 8 }] });
    expect(state.t).toBe(1);
  });

  it('keeps the last good keys and interpolation when those attributes are bad, and applies the good ones', () => {
    const last: AppState = { ...DEFAULT_STATE, keys: { kind: 'explicit', keys: [{ t: 0, p: 0 }, { t: 4, p: 8 }] }, interpolation: 'catmull-rom', t: 1 };
    const { state, errors } = readState(get({ keys: '2:,5', interpolation: 'cubic', t: '2', step: '3' }), last);
    expect(errors.map((e) => e.param)).toEqual(['keys', 'interpolation']);
    expect(errors[0]!.message).toMatch(/^keys: /);
    expect(state.keys).toBe(last.keys);
    expect(state.interpolation).toBe('catmull-rom');
    expect(state.t).toBe(2);
    expect(state.step).toBe(3);
  });

  it('falls back to the defaults per attribute when there is no last good figure yet', () => {
    const { state, errors } = readState(get({ keys: '2:,5' }), null);
    expect(errors.map((e) => e.param)).toEqual(['keys']);
    expect(state.keys).toEqual(DEFAULT_STATE.keys);
  });
});

describe('readLayout', () => {
  it('defaults to the steps panel; editable adds the key table', () => {
    expect(readLayout(get({}), PANELS, ['steps']).layout).toEqual({ panels: ['steps'], editable: false, height: undefined, lazy: false });
    expect(readLayout(get({ editable: '' }), PANELS, ['steps']).layout.panels).toEqual(['steps', 'table']);
  });

  it('reads controls in display order, "none" for the plot alone, and reports unknown panels and bad heights', () => {
    expect(readLayout(get({ controls: 'toolbar, steps' }), PANELS, ['steps']).layout.panels).toEqual(['steps', 'toolbar']);
    expect(readLayout(get({ controls: 'none', editable: '' }), PANELS, ['steps']).layout.panels).toEqual([]);
    const r = readLayout(get({ controls: 'steps,chart', height: '50' }), PANELS, ['steps']);
    expect(r.layout.panels).toEqual(['steps']);
    expect(r.errors.map((e) => e.param)).toEqual(['controls', 'height']);
    expect(r.errors[0]!.message).toMatch(/"chart"/);
    expect(readLayout(get({ height: '320px' }), PANELS, []).layout.height).toBe(320);
  });

  it('reads loading as an image does, lazy or eager in any case, and names a value that is neither (drawn at once)', () => {
    expect(readLayout(get({ loading: 'lazy' }), PANELS, []).layout.lazy).toBe(true);
    expect(readLayout(get({ loading: 'LAZY' }), PANELS, []).layout.lazy).toBe(true);
    expect(readLayout(get({ loading: 'eager' }), PANELS, []).layout).toMatchObject({ lazy: false });
    expect(readLayout(get({ loading: 'eager' }), PANELS, []).errors).toEqual([]);
    const r = readLayout(get({ loading: 'Lazy ' }), PANELS, []);
    expect(r.layout.lazy).toBe(false);
    expect(r.errors).toEqual([{ param: 'loading', message: 'loading: "Lazy " is not eager or lazy' }]);
  });
});

describe('attributesFor: a user change written back', () => {
  it('writes the keys always, other attributes when present or not the default, and removes the other key form', () => {
    const state: AppState = { ...DEFAULT_STATE, t: 4 };
    const out = attributesFor(state, (n) => n === 'values' || n === 'step');
    expect(Object.fromEntries(out)).toEqual({
      keys: '0:0,2:2,5:-4', values: null, t0: null, dt: null, tangents: null, tension: null, tcb: null, ends: null, t: '4', step: '1', views: null, compare: null, 'slope-key': null, 'slope-line': null,
    });
  });

  it('writes a tangent rule with its parameters, and removes the parameter a rule has not', () => {
    const tcb: AppState = { ...DEFAULT_STATE, interpolation: 'catmull-rom', tangents: { rule: 'kochanek-bartels', tension: 0.5, continuity: 0, bias: -0.5 } };
    const out = Object.fromEntries(attributesFor(tcb, (n) => n === 'tension'));
    expect([out.tangents, out.tension, out.tcb]).toEqual(['kochanek-bartels', null, '0.5,0,-0.5']);
  });

  it('writes the slope view’s key and line when they are not the defaults (key 1, line 7)', () => {
    const state: AppState = { ...DEFAULT_STATE, views: ['slope'], slope: { key: 2, line: 3 } };
    const out = attributesFor(state, () => false);
    expect([out.get('views'), out.get('slope-key'), out.get('slope-line')]).toEqual(['slope', '2', '3']);
  });
});
