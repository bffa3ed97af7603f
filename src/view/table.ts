import { formatNumber, parseNumber } from '../app/number';
import { editKey, keyAt, keyCount, type AppState } from '../app/state';
import { formatDecimal, MINUS } from './format';

export interface KeyTableHandlers {
  /** A valid edit: the new state (one undo entry). */
  change(state: AppState): void;
  add(): void;
  remove(index: number): void;
  /** Some cell holds text that is not a valid key (the plot keeps the last good spline). */
  invalid(messages: string[]): void;
}

export interface KeyTable {
  readonly root: HTMLElement;
  render(state: AppState): void;
  /** Only the rows of the keys at `indices` (same key count): a drag touches one row, not all. */
  renderRows(state: AppState, indices: readonly number[]): void;
}

type Field = 't' | 'p';

/**
 * Past this many keys the table shows the first ROW_LIMIT rows and a "Show all" button: 10,000
 * rows of text fields take long to build and lay out, and nobody types them one by one.
 */
export const ROW_LIMIT = 100;

const sameKey = (a: { t: number; p: number }, b: { t: number; p: number }) => a.t === b.t && a.p === b.p;

/** A draft's message names its key: "key 3: …" becomes "key 4: …" when the row moves. */
const renumber = (message: string, from: number, to: number) => message.replace(`key ${from}`, `key ${to}`);


/**
 * The keys as a table of text fields, typed exactly. A bad entry keeps the user's text, is
 * marked aria-invalid with a message naming the key, and changes nothing else until fixed.
 */
export function createKeyTable(uid: string, editable: boolean, handlers: KeyTableHandlers): KeyTable {
  const root = document.createElement('section');
  root.className = 'sl-table';
  root.setAttribute('aria-labelledby', `${uid}-table-title`);
  const title = document.createElement('h2');
  title.id = `${uid}-table-title`;
  title.textContent = 'Keys';
  const note = document.createElement('p');
  note.className = 'sl-table-note';
  const table = document.createElement('table');
  const head = table.createTHead().insertRow();
  for (const h of ['key i', 'time tᵢ', 'value pᵢ', '']) {
    const th = document.createElement('th');
    th.scope = 'col';
    th.textContent = h;
    head.append(th);
  }
  const body = table.createTBody();
  const add = document.createElement('button');
  add.type = 'button';
  add.className = 'sl-button';
  add.textContent = '+ Add key';
  add.addEventListener('click', () => handlers.add());
  const more = document.createElement('p');
  more.className = 'sl-table-more';
  const moreText = document.createElement('span');
  const moreButton = document.createElement('button');
  moreButton.type = 'button';
  moreButton.className = 'sl-button';
  moreButton.dataset.control = 'table-all';
  moreButton.addEventListener('click', () => {
    showAll = !showAll;
    if (current) render(current);
  });
  more.append(moreText, ' ', moreButton);
  root.append(title, note, table, more);
  if (editable) root.append(add);

  /** Text the user typed that is not (yet) a valid key, per "row:field". */
  const drafts = new Map<string, { text: string; message: string }>();
  let current: AppState | null = null;
  let rowCount = -1;
  /** How many keys the table was last built for. */
  let builtFor = -1;
  let showAll = false;
  /** The text fields of the rows shown, by row. */
  let cells: { t: HTMLInputElement; p: HTMLInputElement }[] = [];
  let removes: HTMLButtonElement[] = [];

  function report(): void {
    handlers.invalid([...drafts.values()].map((d) => d.message));
  }

  function onInput(input: HTMLInputElement, i: number, field: Field): void {
    if (!current) return;
    const { state, error } = editKey(current, i, field, input.value);
    const id = `${i}:${field}`;
    if (error) drafts.set(id, { text: input.value, message: error });
    else drafts.delete(id);
    mark(input, error);
    report();
    if (!error) handlers.change(state);
  }

  function mark(input: HTMLInputElement, error: string | null): void {
    const msg = input.parentElement?.querySelector<HTMLElement>('.sl-cell-error');
    input.setAttribute('aria-invalid', error ? 'true' : 'false');
    if (msg) msg.textContent = error ?? '';
  }

  function cell(row: HTMLTableRowElement, i: number, field: Field, readOnly: boolean): HTMLInputElement {
    const td = row.insertCell();
    const input = document.createElement('input');
    input.type = 'text';
    input.inputMode = 'decimal';
    input.autocomplete = 'off';
    input.spellcheck = false;
    input.className = 'sl-cell';
    input.dataset.key = String(i);
    input.dataset.field = field;
    input.readOnly = readOnly || !editable;
    const msgId = `${uid}-k${i}${field}-err`;
    input.setAttribute('aria-describedby', msgId);
    input.setAttribute('aria-label', `key ${i} ${field === 't' ? 'time' : 'value'}`);
    input.addEventListener('input', () => onInput(input, i, field));
    const msg = document.createElement('span');
    msg.className = 'sl-cell-error';
    msg.id = msgId;
    td.append(input, msg);
    return input;
  }

  function build(count: number, uniform: boolean): void {
    body.replaceChildren();
    cells = [];
    removes = [];
    for (let i = 0; i < count; i++) {
      const row = body.insertRow();
      const th = document.createElement('th');
      th.scope = 'row';
      th.textContent = String(i);
      row.append(th);
      cells.push({ t: cell(row, i, 't', uniform), p: cell(row, i, 'p', false) });
      const td = row.insertCell();
      if (editable) {
        const rm = document.createElement('button');
        rm.type = 'button';
        rm.className = 'sl-button sl-remove';
        rm.textContent = '×';
        rm.setAttribute('aria-label', `Remove key ${i}`);
        rm.addEventListener('click', () => handlers.remove(i));
        td.append(rm);
        removes.push(rm);
      }
    }
  }

  /** Show the state's value in one field, unless the user's text there is a draft or means the same number. */
  function fill(input: HTMLInputElement, i: number, field: Field, value: number): void {
    const draft = drafts.get(`${i}:${field}`);
    if (draft) {
      // Never overwrite what the user typed (rows rebuilt by "Show all" get it back).
      if (input.value !== draft.text) {
        input.value = draft.text;
        mark(input, draft.message);
      }
      return;
    }
    const typed = parseNumber(input.value);
    // Leave "2." or "2.50" alone while it still means the state's number.
    if (!(typed.ok && typed.value === value)) input.value = formatNumber(value).replace('-', MINUS);
    if (input.getAttribute('aria-invalid') !== 'false') mark(input, null);
  }

  /**
   * A key was added or removed: the first row whose key differs is where. Drafts above it stay,
   * a draft on a removed key goes with it, and drafts below it move by one row.
   */
  function moveDrafts(before: AppState, after: AppState): void {
    const shift = keyCount(after) - keyCount(before);
    const limit = Math.min(keyCount(before), keyCount(after));
    let at = 0;
    while (at < limit && sameKey(keyAt(before, at), keyAt(after, at))) at++;
    const moved = new Map<string, { text: string; message: string }>();
    for (const [id, draft] of drafts) {
      const [row, field] = id.split(':') as [string, Field];
      const i = Number(row);
      if (i < at) moved.set(id, draft);
      else if (shift > 0 || i > at) moved.set(`${i + shift}:${field}`, { ...draft, message: renumber(draft.message, i, i + shift) });
    }
    drafts.clear();
    for (const [id, draft] of moved) drafts.set(id, draft);
  }

  function render(state: AppState): void {
    const previous = current;
    current = state;
    const count = keyCount(state);
    const uniform = state.keys.kind === 'uniform';
    const shown = showAll ? count : Math.min(count, ROW_LIMIT);
    if (count !== builtFor || shown !== rowCount || body.dataset.uniform !== String(uniform)) {
      // Row indices shift when keys come or go: move the drafts with their keys.
      if (previous && builtFor !== -1 && count !== builtFor) moveDrafts(previous, state);
      builtFor = count;
      rowCount = shown;
      body.dataset.uniform = String(uniform);
      build(shown, uniform);
      report();
    }
    note.textContent = uniform && state.keys.kind === 'uniform'
      ? `Uniform times: tᵢ = ${formatDecimal(state.keys.t0)} + i·${formatDecimal(state.keys.dt)} (not stored).`
      : 'Type times and values exactly; −4 and -4 both work.';
    more.hidden = count <= ROW_LIMIT;
    moreText.textContent = shown < count ? `Showing keys 0 to ${shown - 1} of ${count}.` : `Showing all ${count} keys.`;
    moreButton.textContent = shown < count ? `Show all ${count} keys` : `Show the first ${ROW_LIMIT}`;
    for (let i = 0; i < shown; i++) {
      const key = keyAt(state, i);
      fill(cells[i]!.t, i, 't', key.t);
      fill(cells[i]!.p, i, 'p', key.p);
    }
    for (const b of removes) b.disabled = count <= 1;
  }

  function renderRows(state: AppState, indices: readonly number[]): void {
    if (keyCount(state) !== builtFor || (state.keys.kind === 'uniform') !== (body.dataset.uniform === 'true')) return render(state);
    current = state;
    for (const i of indices) {
      const row = cells[i];
      if (!row) continue; // not shown
      const key = keyAt(state, i);
      fill(row.t, i, 't', key.t);
      fill(row.p, i, 'p', key.p);
    }
  }

  return { root, render, renderRows };
}
