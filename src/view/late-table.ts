import type { AppState } from '../model/state';
import { latePart, useAfterPaint } from './kit/part';
import { el, titledSection } from './kit/dom';
import type { KeyTable, KeyTableHandlers } from './table';

type Table = typeof import('./table');

const table = latePart<Table>('key table', 'provideKeyTable');

/** Where the key table's code comes from (see provideLateRows): a chunk (the demo) or the module, bundled (the element). */
export const provideKeyTable = (from: Table | (() => Promise<Table>)) => table.provide(from);

/**
 * The key table (table.ts), out of the first load and out of the first render: it sits below the
 * plot, so its rows are built in a task after the first paint, its place aria-busy until then
 * (the README's signals: a figure is complete when nothing in it is aria-busy). Nothing can be
 * typed into it before it is there, so nothing typed is lost; a failed load says so in its place,
 * and the next change tries again.
 */
export function createLateTable(uid: string, editable: boolean, handlers: KeyTableHandlers): KeyTable {
  const stand = titledSection('sl-table', `${uid}-table-title`, 'Keys');
  const note = el('p', 'sl-table-note', 'The key table is on its way.');
  stand.append(note);
  stand.setAttribute('aria-busy', 'true');
  let real: KeyTable | null = null;
  let latest: AppState | null = null;
  let waiting = false;

  function build(m: Table): void {
    real = m.createKeyTable(uid, editable, handlers);
    if (latest) real.render(latest);
    stand.replaceWith(real.root);
  }

  /** Built after the first paint (a frame, then a task); a chunk's download starts at once. */
  function later(): void {
    if (waiting) return;
    waiting = true;
    useAfterPaint(table, stand, build, (why) => {
      waiting = false;
      note.textContent = `The key table could not be loaded (${why}); the next change tries again.`;
    });
  }

  function render(state: AppState): void {
    latest = state;
    if (real) return real.render(state);
    later();
  }

  return {
    get root() {
      return real?.root ?? stand;
    },
    render,
    renderRows: (state, indices) => (real ? real.renderRows(state, indices) : render(state)),
  };
}
