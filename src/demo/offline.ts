/// <reference types="vite/client" />
import { button, el } from '../view/kit/dom';

/**
 * Offline in a lecture hall (issue 12): the demo registers the service worker that vite.config.ts
 * builds with vite-plugin-pwa (Workbox's precache), scoped to the demo page alone. Its first install
 * precaches the demo and takes control, so the page works with the network gone from then on.
 * A new version installs beside the old one and waits: the page keeps running the old files, all of
 * them, and says a new version is ready; Reload lets the new worker take over, and every open demo
 * tab reloads into the new files at once. Ignored, the new version starts on the next visit after
 * the demo's tabs are closed. `npm start` (development mode) registers nothing.
 *
 * The file and the scope are vite.config.ts's (`filename` 'sw.js', `scope` './index.html'). This
 * is Workbox's window-side protocol (a SKIP_WAITING message, then reload on the controller change),
 * written out: workbox-window and Vite's preload helper would add 3 KB gzip to the page.
 */
const WORKER = './sw.js';
const SCOPE = './index.html';

export function registerOffline(win: Window = window): void {
  const workers = win.navigator.serviceWorker;
  // MODE, not DEV: a build run under Vitest (NODE_ENV=test) is a production build all the same.
  if (import.meta.env.MODE === 'development' || !workers) return;
  // The folder's address (…/spline/) is the same page, but outside the scope: name the page, so a
  // bookmark or a reload offline comes back to it.
  const { pathname, search, hash } = win.location;
  if (pathname.endsWith('/')) win.history.replaceState(win.history.state, '', `${pathname}index.html${search}${hash}`);
  // A new worker taking over from another that controlled this page is an update: reload into its files.
  // The first install's takeover (clientsClaim) of an uncontrolled page is none, and so is the event of a
  // takeover already seen here: WebKit sets the controller and fires its event in a later task, so a page
  // whose script ran in between reads the new worker as its controller, then gets the event for it.
  let current = workers.controller;
  workers.addEventListener('controllerchange', () => {
    const next = workers.controller;
    if (current && next && next !== current) win.location.reload();
    current = next;
  });
  const register = () =>
    workers
      .register(WORKER, { scope: SCOPE })
      .then((registration) => {
        const offer = () => {
          const waiting = registration.waiting;
          if (waiting && workers.controller) showUpdate(win.document, () => waiting.postMessage({ type: 'SKIP_WAITING' }));
        };
        offer();
        registration.addEventListener('updatefound', () => {
          const installing = registration.installing;
          installing?.addEventListener('statechange', () => {
            if (installing.state === 'installed') offer();
          });
        });
      })
      // No service worker (a browser or a private window that refuses one): the page works online as before.
      .catch(() => undefined);
  // After the page's own loading, so the precache downloads do not compete with it.
  if (win.document.readyState === 'complete') register();
  else win.addEventListener('load', register, { once: true });
}

/** The notice: non-blocking, announced politely, closable; Reload takes the new version. */
function showUpdate(doc: Document, reload: () => void): void {
  if (doc.querySelector('.demo-update')) return;
  const notice = el('div', 'demo-update');
  notice.setAttribute('role', 'status');
  const text = el('span', '', 'A new version of this page is ready.');
  const take = button('Reload', 'Load the new version (the figure keeps its state: it is in the address)', reload, '');
  take.dataset.control = 'update-reload';
  const later = button('Not now', 'Keep this version until the next visit', () => notice.remove(), '');
  later.dataset.control = 'update-later';
  notice.append(text, take, later);
  doc.body.append(notice);
}
