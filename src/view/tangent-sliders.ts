import type { AppState } from '../model/state';
import { ruleShape } from '../model/tangents';
import type { Emit } from './action';
import { el } from './kit/dom';
import { loadFailure } from './kit/part';
import type { TangentSliders } from './tangent-control';

type Sliders = typeof import('./tangent-control');

let bundled: Sliders | null = null;
let source: (() => Promise<Sliders>) | null = null;

/**
 * Where the sliders come from, as the page says (see provideLateRows): a chunk (the demo), or the
 * module itself, bundled (the one-file embed), then they are made at once.
 */
export function provideTangentSliders(from: Sliders | (() => Promise<Sliders>)): void {
  if (typeof from === 'function') source = from;
  else bundled = from;
}

/**
 * The toolbar's tangent sliders (tangent-control.ts), loaded the first time a rule with parameters
 * (cardinal, Kochanek-Bartels) is chosen: most pages never show them. Until then an empty,
 * hidden stand-in holds their place in the toolbar; while they load it is shown, aria-busy.
 */
export function createTangentSliders(uid: string, emit: Emit, gesture: (active: boolean) => void): TangentSliders {
  if (bundled) return bundled.createTangentSliders(uid, emit, gesture);
  const stand = el('div', 'sl-tangent-sliders');
  stand.hidden = true;
  let real: TangentSliders | null = null;
  let latest: AppState | null = null;
  let loading = false;
  function render(state: AppState): void {
    latest = state;
    if (real) return real.render(state);
    stand.hidden = state.interpolation !== 'catmull-rom' || ruleShape(state.tangents) === null;
    if (stand.hidden || loading || !source) return;
    loading = true;
    stand.setAttribute('aria-busy', 'true');
    source().then(
      (m) => {
        real = m.createTangentSliders(uid, emit, gesture);
        stand.replaceWith(real.root);
        if (latest) real.render(latest);
      },
      (e: unknown) => {
        // Said where the sliders would be; the next change tries again.
        loading = false;
        stand.removeAttribute('aria-busy');
        stand.textContent = `The tangent sliders could not be loaded (${loadFailure(e)}).`;
      },
    );
  }
  return {
    get root() {
      return real?.root ?? stand;
    },
    render,
  };
}
