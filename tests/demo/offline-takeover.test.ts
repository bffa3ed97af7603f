import { describe, expect, it } from 'vitest';
import { registerOffline } from '../../src/demo/offline';

/**
 * The page's side of a worker taking over (src/demo/offline.ts), in a window whose service worker
 * container is a plain event target: which controller changes reload the page.
 */
function page(initial: object | null) {
  const container = Object.assign(new EventTarget(), {
    controller: initial,
    register: () => new Promise<never>(() => undefined),
  });
  let reloads = 0;
  const win = {
    navigator: { serviceWorker: container },
    location: { pathname: '/index.html', search: '', hash: '', reload: () => reloads++ },
    history: { state: null, replaceState: () => undefined },
    document: { readyState: 'complete' },
    addEventListener: () => undefined,
  } as unknown as Window;
  registerOffline(win);
  const takeOver = (worker: object) => {
    container.controller = worker;
    container.dispatchEvent(new Event('controllerchange'));
  };
  return { container, takeOver, reloads: () => reloads };
}

describe('a worker taking over the demo page', () => {
  it('the first install’s takeover of an uncontrolled page does not reload it', () => {
    const p = page(null);
    p.takeOver({ name: 'first' });
    expect(p.reloads()).toBe(0);
  });

  it('nor does the event of a takeover the page already saw (WebKit sets the controller before it fires the event)', () => {
    const first = { name: 'first' };
    const p = page(first);
    p.takeOver(first);
    expect(p.reloads()).toBe(0);
  });

  it('a new worker taking over from the one in control is an update: one reload', () => {
    const p = page({ name: 'first' });
    p.takeOver({ name: 'second' });
    expect(p.reloads()).toBe(1);
  });

  it('after a first install, the next version’s takeover reloads', () => {
    const p = page(null);
    p.takeOver({ name: 'first' });
    p.takeOver({ name: 'second' });
    expect(p.reloads()).toBe(1);
  });
});
