import { formatNumber, parseNumber } from '../app/number';
import { editKey, keysOf, type AppState } from '../app/state';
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
}

type Field = 't' | 'p';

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
  root.append(title, note, table);
  if (editable) root.append(add);

  /** Text the user typed that is not (yet) a valid key, per "row:field". */
  const drafts = new Map<string, { text: string; message: string }>();
  let current: AppState | null = null;
  let rowCount = -1;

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

  function cell(row: HTMLTableRowElement, i: number, field: Field, readOnly: boolean): void {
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
  }

  function build(count: number, uniform: boolean): void {
    body.replaceChildren();
    for (let i = 0; i < count; i++) {
      const row = body.insertRow();
      const th = document.createElement('th');
      th.scope = 'row';
      th.textContent = String(i);
      row.append(th);
      cell(row, i, 't', uniform);
      cell(row, i, 'p', false);
      const td = row.insertCell();
      if (editable) {
        const rm = document.createElement('button');
        rm.type = 'button';
        rm.className = 'sl-button sl-remove';
        rm.textContent = '×';
        rm.setAttribute('aria-label', `Remove key ${i}`);
        rm.addEventListener('click', () => handlers.remove(i));
        td.append(rm);
      }
    }
  }

  function render(state: AppState): void {
    current = state;
    const keys = keysOf(state);
    const uniform = state.keys.kind === 'uniform';
    if (keys.length !== rowCount || body.dataset.uniform !== String(uniform)) {
      if (rowCount !== -1) drafts.clear();
      rowCount = keys.length;
      body.dataset.uniform = String(uniform);
      build(keys.length, uniform);
      report();
    }
    note.textContent = uniform && state.keys.kind === 'uniform'
      ? `Uniform times: tᵢ = ${formatDecimal(state.keys.t0)} + i·${formatDecimal(state.keys.dt)} (not stored).`
      : 'Type times and values exactly; −4 and -4 both work.';
    body.querySelectorAll<HTMLInputElement>('input.sl-cell').forEach((input) => {
      const i = Number(input.dataset.key);
      const field = input.dataset.field as Field;
      const draft = drafts.get(`${i}:${field}`);
      if (draft) return; // never overwrite what the user typed
      const value = keys[i]![field];
      const typed = parseNumber(input.value);
      // Leave "2." or "2.50" alone while it still means the state's number.
      if (!(typed.ok && typed.value === value)) input.value = formatNumber(value).replace('-', MINUS);
      mark(input, null);
    });
    body.querySelectorAll<HTMLButtonElement>('button.sl-remove').forEach((b) => (b.disabled = keys.length <= 1));
  }

  return { root, render };
}
