import { handleModeOf } from '../model/key-edits';
// The mode, handle and slopes cells' intents: applied by key-intents.ts, which comes with the table.
import '../model/key-intents';
import { formatNumber, parseNumber } from '../model/number';
import { keyAt, keyCount, type AppState } from '../model/state';
import type { Intent } from '../model/intent';
import type { HandleMode, Key, KeyInterpolation } from '../spline/core';
import type { Emit } from './action';
import { formatDecimal, MINUS } from './format';
import { button, el, titledSection } from './kit/dom';
import { afterPaint } from './kit/part';

export interface KeyTableHandlers {
  /** Cell edits (answered with what is wrong with the text, if anything), adding and removing keys. */
  emit: Emit;
  /** The messages of the cells whose text is not a valid key (the plot keeps the last good spline). */
  problems(messages: string[]): void;
}

export interface KeyTable {
  readonly root: HTMLElement;
  render(state: AppState): void;
  /** Only the rows of the keys at `indices` (same key count): a drag touches one row, not all. */
  renderRows(state: AppState, indices: readonly number[]): void;
}

/** A key's time, value, or its handles' slopes ("in; out", see slopesText). */
type Field = 't' | 'p' | 'slopes';

/**
 * Past this many keys the table shows the first ROW_LIMIT rows and a "Show all" button: 10,000
 * rows of text fields take long to build and lay out, and nobody types them one by one.
 */
export const ROW_LIMIT = 100;
/** Rows built at the first drawing: more than a screen shows; the rest come a frame later. */
const FIRST_ROWS = 24;

const sameKey = (a: { t: number; p: number }, b: { t: number; p: number }) => a.t === b.t && a.p === b.p;

type ModeField = 'mode' | 'handles';

/** The mode columns: the segment that starts at the key ('' the spline's own), and its handles. */
const KEY_MODE_COLUMNS: readonly [ModeField, readonly [string, string][]][] = [
  ['mode', [['', 'spline’s'], ['constant', 'constant'], ['linear', 'linear'], ['cubic', 'cubic']]],
  ['handles', [['auto', 'auto'], ['aligned', 'aligned'], ['broken', 'broken']]],
];

function modeIntent(index: number, field: ModeField, value: string): Intent {
  return field === 'mode'
    ? { kind: 'key-interpolation', index, mode: value === '' ? null : (value as KeyInterpolation) }
    : { kind: 'key-handles', index, mode: value as HandleMode };
}

/** An aligned or broken key's slopes as "in; out", a weight after @ where it is not a third; '' for an auto key (the rule's). */
function slopesText(key: Key): string {
  if (handleModeOf(key) === 'auto') return '';
  const side = (h: { slope: number; weight?: number } | undefined) => (h ? formatNumber(h.slope) + (h.weight === undefined ? '' : `@${formatNumber(h.weight)}`) : '?');
  // A broken key may leave a side to the rule; an aligned key's one slope is both sides'.
  const [a, b] = [key.in ?? (key.handles === 'broken' ? undefined : key.out), key.out ?? (key.handles === 'broken' ? undefined : key.in)];
  return `${side(a)}; ${side(b)}`.replace(/-/g, MINUS);
}

/** The row's two selects show the key's mode and handles. */
function fillModes(row: HTMLTableRowElement, key: Key): void {
  const [mode, handles] = row.querySelectorAll<HTMLSelectElement>('select');
  const values = [key.interpolation ?? '', handleModeOf(key)];
  [mode, handles].forEach((select, k) => {
    if (select && select.value !== values[k]) select.value = values[k]!;
  });
}

/**
 * The handles' slopes dp/dt ("in; out", each with an optional @weight), under the handles menu
 * (a column of its own would not fit a phone): typed on an auto key, the key becomes aligned.
 */
function slopesField(): DocumentFragment {
  const input = el('input', 'sl-cell sl-slopes');
  input.type = 'text';
  input.autocomplete = 'off';
  input.spellcheck = false;
  input.placeholder = 'rule’s slopes';
  input.dataset.field = 'slopes';
  const part = document.createDocumentFragment();
  part.append(input, el('span', 'sl-cell-error'));
  return part;
}

/** A draft's message names its key: "key 3: …" becomes "key 4: …" when the row moves. */
const renumber = (message: string, from: number, to: number) => message.replace(`key ${from}`, `key ${to}`);


/**
 * The keys as a table of text fields, typed exactly. A bad entry keeps the user's text, is
 * marked aria-invalid with a message naming the key, and changes nothing else until fixed.
 */
export function createKeyTable(uid: string, editable: boolean, handlers: KeyTableHandlers): KeyTable {
  const root = titledSection('sl-table', `${uid}-table-title`, 'Keys');
  const note = el('p', 'sl-table-note');
  const table = el('table');
  const head = table.createTHead().insertRow();
  for (const h of ['key i', 'time tᵢ', 'value pᵢ', 'segment from i', 'handles, slopes in; out', '']) {
    const th = el('th', '', h);
    th.scope = 'col';
    head.append(th);
  }
  const body = table.createTBody();
  const add = button('+ Add key', '', () => handlers.emit({ kind: 'add-key' }));
  const more = el('p', 'sl-table-more');
  const moreText = el('span');
  const moreButton = button('', '', () => {
    showAll = !showAll;
    if (current) render(current);
  });
  moreButton.dataset.control = 'table-all';
  more.append(moreText, ' ', moreButton);
  // Focusable, so a keyboard can scroll the columns a phone cannot show (axe: scrollable-region-focusable).
  const scroll = el('div', 'sl-table-scroll');
  scroll.tabIndex = 0;
  scroll.setAttribute('role', 'group');
  scroll.setAttribute('aria-label', 'Keys table (scrolls sideways on a narrow screen)');
  scroll.append(table);
  root.append(note, scroll, more);
  if (editable) root.append(add);

  /** Text the user typed that is not (yet) a valid key, per "row:field". */
  const drafts = new Map<string, { text: string; message: string }>();
  let current: AppState | null = null;
  let rowCount = -1;
  /** How many keys the table was last built for. */
  let builtFor = -1;
  let showAll = false;
  let firstDraw = true;
  /** The text fields of the rows shown, by row. */
  let cells: { t: HTMLInputElement; p: HTMLInputElement; slopes: HTMLInputElement }[] = [];
  let removes: HTMLButtonElement[] = [];

  function report(): void {
    handlers.problems([...drafts.values()].map((d) => d.message));
  }

  function onInput(input: HTMLInputElement, i: number, field: Field): void {
    if (!current) return;
    const id = `${i}:${field}`;
    // The cell's old draft goes first: the redraw a good edit makes must not put the old text back.
    drafts.delete(id);
    const error = handlers.emit(field === 'slopes' ? { kind: 'type-handles', index: i, text: input.value } : { kind: 'edit-key', index: i, field, text: input.value });
    if (error) drafts.set(id, { text: input.value, message: error });
    mark(input, error);
    report();
  }

  function mark(input: HTMLInputElement, error: string | null): void {
    // The message right after the field (the handles cell holds the select's, then the slopes').
    const msg = input.nextElementSibling as HTMLElement | null;
    input.setAttribute('aria-invalid', error ? 'true' : 'false');
    if (msg) msg.textContent = error ?? '';
  }

  /**
   * One row as a template, cloned per key (a clone is ~3× cheaper than building the row), with
   * the listeners on the table body rather than on every field: a first render of 100 keys
   * makes 100 clones and no listeners.
   */
  const template = el('tr');
  {
    const th = el('th');
    th.scope = 'row';
    template.append(th);
    for (const field of ['t', 'p'] as const) {
      const input = el('input', 'sl-cell');
      input.type = 'text';
      input.inputMode = 'decimal';
      input.autocomplete = 'off';
      input.spellcheck = false;
      input.dataset.field = field;
      const td = el('td');
      td.append(input, el('span', 'sl-cell-error'));
      template.append(td);
    }
    for (const [field, options] of KEY_MODE_COLUMNS) {
      const select = el('select', 'sl-select sl-key-mode');
      select.dataset.field = field;
      for (const [value, label] of options) {
        const o = el('option', '', label);
        o.value = value;
        select.append(o);
      }
      const td = el('td');
      td.append(select, el('span', 'sl-cell-error'));
      if (field === 'handles') td.append(slopesField());
      template.append(td);
    }
    const td = el('td');
    if (editable) {
      // No listener of its own: the body's click listener serves every row's button.
      const rm = el('button', 'sl-button sl-remove', '×');
      rm.type = 'button';
      td.append(rm);
    }
    template.append(td);
  }
  body.addEventListener('input', (e) => {
    const input = e.target as HTMLInputElement;
    if (input.classList?.contains('sl-cell')) onInput(input, Number(input.dataset.key), input.dataset.field as Field);
  });
  body.addEventListener('change', (e) => {
    const select = e.target as HTMLSelectElement;
    if (!select.classList?.contains('sl-key-mode') || !current) return;
    const i = Number(select.dataset.key);
    const error = handlers.emit(modeIntent(i, select.dataset.field as ModeField, select.value));
    // A refused mode shows the state's again, with the math's reason under it and in the alert.
    const msg = select.nextSibling as HTMLElement;
    select.setAttribute('aria-invalid', String(error !== null));
    msg.textContent = error ?? '';
    if (error) {
      fillModes(select.closest('tr')!, keyAt(current, i));
      handlers.problems([...[...drafts.values()].map((d) => d.message), error]);
    } else report();
  });
  body.addEventListener('focusout', (e) => {
    const input = e.target as HTMLInputElement;
    const i = Number(input.dataset?.key);
    if (input.classList?.contains('sl-slopes') && current && i < keyCount(current) && !drafts.has(`${i}:slopes`)) input.value = slopesText(keyAt(current, i));
  });
  body.addEventListener('click', (e) => {
    const rm = (e.target as Element).closest?.<HTMLButtonElement>('button.sl-remove');
    if (rm && !rm.disabled) handlers.emit({ kind: 'remove-key', index: Number(rm.dataset.key) });
  });

  /** Rows from..count − 1 (from 0: the body is emptied first; else they are appended). */
  function build(count: number, uniform: boolean, from = 0): void {
    if (from === 0) {
      body.replaceChildren();
      cells = [];
      removes = [];
    }
    const rows = document.createDocumentFragment();
    for (let i = from; i < count; i++) {
      const row = template.cloneNode(true) as HTMLTableRowElement;
      (row.firstChild as HTMLElement).textContent = String(i);
      const fields = row.querySelectorAll<HTMLInputElement>('input');
      for (const input of fields) {
        const field = input.dataset.field as Field;
        const msgId = `${uid}-k${i}${field}-err`;
        input.dataset.key = String(i);
        input.readOnly = (field === 't' && uniform) || !editable || (field === 'slopes' && uniform);
        if (field === 'slopes' && uniform) input.title = 'Keys at uniform times carry no handles: give explicit t:p keys';
        if (field === 't' && uniform) input.title = 'Set by the uniform times t₀ + i·Δt: not typed, not stored';
        input.setAttribute('aria-describedby', msgId);
        input.setAttribute('aria-label', field === 'slopes' ? `key ${i} handle slopes, in; out (dp/dt, @weight)` : `key ${i} ${field === 't' ? 'time' : 'value'}`);
        (input.nextSibling as HTMLElement).id = msgId;
      }
      cells.push({ t: fields[0]!, p: fields[1]!, slopes: fields[2]! });
      for (const select of row.querySelectorAll<HTMLSelectElement>('select')) {
        const msgId = `${uid}-k${i}${select.dataset.field}-err`;
        select.dataset.key = String(i);
        select.disabled = !editable;
        select.setAttribute('aria-label', `key ${i} ${select.dataset.field === 'mode' ? `segment ${i}’s interpolation` : 'handles'}`);
        select.setAttribute('aria-describedby', msgId);
        (select.nextSibling as HTMLElement).id = msgId;
      }
      const rm = row.querySelector<HTMLButtonElement>('button.sl-remove');
      if (rm) {
        rm.dataset.key = String(i);
        rm.setAttribute('aria-label', `Remove key ${i}`);
        removes.push(rm);
      }
      rows.append(row);
    }
    body.append(rows);
  }

  /** Show the state's value in one field, unless the user's text there is a draft or means the same number. */
  function fill(input: HTMLInputElement, i: number, field: Field, value: number | string): void {
    const draft = drafts.get(`${i}:${field}`);
    if (draft) {
      // Never overwrite what the user typed (rows rebuilt by "Show all" get it back).
      if (input.value !== draft.text) {
        input.value = draft.text;
        mark(input, draft.message);
      }
      return;
    }
    if (typeof value === 'string') {
      // Slopes being typed stay as typed ("1.5" on an auto key means "1.5; 1.5"): the field is filled when left.
      if (input.value !== value && input.ownerDocument.activeElement !== input) input.value = value;
    } else {
      const typed = parseNumber(input.value);
      // Leave "2." or "2.50" alone while it still means the state's number.
      if (!(typed.ok && typed.value === value)) input.value = formatNumber(value).replace('-', MINUS);
    }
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
    const limit = showAll ? count : Math.min(count, ROW_LIMIT);
    // The first drawing of a long table builds the rows a screen can show; the rest follow once
    // the figure is on screen (the table sits below the plot), so they do not delay its first frame.
    const shown = firstDraw && limit > FIRST_ROWS ? FIRST_ROWS : limit;
    if (firstDraw && shown < limit) {
      const win = root.ownerDocument.defaultView ?? window;
      afterPaint(win, () => current && render(current));
    }
    firstDraw = false;
    // Busy until those rows are there: a reader of the table (a screen reader, a test) waits for them.
    if (shown < limit) root.setAttribute('aria-busy', 'true');
    else root.removeAttribute('aria-busy');
    if (count === builtFor && shown > rowCount && body.dataset.uniform === String(uniform)) {
      build(shown, uniform, rowCount);
      rowCount = shown;
    } else if (count !== builtFor || shown !== rowCount || body.dataset.uniform !== String(uniform)) {
      // Row indices shift when keys come or go: move the drafts with their keys.
      if (previous && builtFor !== -1 && count !== builtFor) moveDrafts(previous, state);
      builtFor = count;
      rowCount = shown;
      body.dataset.uniform = String(uniform);
      build(shown, uniform);
      report();
    }
    note.textContent = uniform && state.keys.kind === 'uniform'
      ? `Uniform times: tᵢ = ${formatDecimal(state.keys.start)} + i·${formatDecimal(state.keys.dt)} (not stored, so the time column is read-only).`
      : 'Type times and values exactly; −4 and -4 both work.';
    more.hidden = count <= ROW_LIMIT;
    moreText.textContent = shown < count ? `Showing keys 0 to ${shown - 1} of ${count}.` : `Showing all ${count} keys.`;
    moreButton.textContent = shown < count ? `Show all ${count} keys` : `Show the first ${ROW_LIMIT}`;
    for (let i = 0; i < shown; i++) {
      const key = keyAt(state, i);
      fill(cells[i]!.t, i, 't', key.t);
      fill(cells[i]!.p, i, 'p', key.p);
      fill(cells[i]!.slopes, i, 'slopes', slopesText(key));
      fillModes(cells[i]!.t.closest('tr')!, key);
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
      fill(row.slopes, i, 'slopes', slopesText(key));
      fillModes(row.t.closest('tr')!, key);
    }
  }

  return { root, render, renderRows };
}
