import type { ExerciseProgress, ExerciseTrace, Field, FieldName, FieldProgress } from '../../model/exercise/index.ts';
import { isDone } from '../../model/exercise/index.ts';
import { button, el } from '../kit/dom';

/** What a card asks for, field by field, in words (symbols without the segment's number: that is step 1's answer). */
const FIELD_LABELS: Record<FieldName, string> = {
  segment: 'segment i =',
  region: 't lies',
  rule: 'the rule there is',
  u: 'u =',
  b0: 'b₀ =',
  b1: 'b₁ =',
  b2: 'b₂ =',
  b3: 'b₃ =',
  p: 'p =',
};
/** Linear's two control points are the lecture's p_i and p_{i+1}. */
const LINEAR_LABELS: Partial<Record<FieldName, string>> = { b0: 'b₀ = pᵢ =', b1: 'b₁ = pᵢ₊₁ =' };
const STEP_TITLES = ['Find the interval', 'Compute u', 'Get the control points', 'Interpolate'];
/** The hint button names the rung it shows next; the third shows the answer. */
const HINT_NAMES = ['Hint', 'Formula', 'Show me'];

/** What the feedback under a field says and marks. */
export interface Feedback {
  readonly verdict: FieldProgress['verdict'];
  /** Diagnosed mistake ids, space-separated in data-mistake. */
  readonly mistakes: readonly string[];
  readonly text: string;
}

export interface CardHandlers {
  /** Check these fields of a step with the text typed in them. */
  check(step: number, fields: readonly { name: FieldName; given: string }[]): void;
  hint(field: FieldName): void;
}

export interface ExerciseCards {
  readonly root: HTMLElement;
  /** Build the four cards for an exercise and its record so far (a new exercise, a start over, a reload). */
  build(trace: ExerciseTrace, record: ExerciseProgress, feedback: ReadonlyMap<FieldName, Feedback>, hints: ReadonlyMap<FieldName, readonly string[]>): void;
  /** After a check or a hint: one field's feedback and hints, and which steps are open. */
  update(field: FieldName, record: ExerciseProgress, feedback: Feedback | undefined, hints: readonly string[]): void;
  /** Open the steps up to answered + 1 and lock the rest; returns the first field still to answer, if any. */
  open(answered: number, record: ExerciseProgress): HTMLElement | null;
}

interface FieldNodes {
  readonly field: Field;
  readonly step: number;
  readonly input: HTMLInputElement | HTMLSelectElement;
  readonly hint: HTMLButtonElement;
  readonly hints: HTMLElement;
  readonly feedback: HTMLElement;
}

/**
 * The exercise's four cards: each asks its step's fields (inputs with data-answer), checks them
 * (data-check, or Enter in a field), and says how they went (data-feedback with data-verdict and
 * data-mistake). The cards only draw and report; the session grades, records and decides.
 */
export function createExerciseCards(uid: string, handlers: CardHandlers): ExerciseCards {
  const root = el('ol', 'sl-cards sl-ex-cards');
  root.setAttribute('aria-label', 'The four steps, to answer in turn');
  let nodes = new Map<FieldName, FieldNodes>();
  let cards: { li: HTMLLIElement; check: HTMLButtonElement; lock: HTMLElement; fields: FieldNodes[] }[] = [];

  function fieldRow(field: Field, step: number, linear: boolean): { row: HTMLElement; nodes: FieldNodes } {
    const id = `${uid}-ex-${field.name}`;
    const row = el('div', 'sl-ex-field');
    const label = el('label', 'sl-ex-label', (linear ? LINEAR_LABELS[field.name] : undefined) ?? FIELD_LABELS[field.name]);
    label.htmlFor = id;
    let input: HTMLInputElement | HTMLSelectElement;
    if (field.kind === 'choice') {
      const select = el('select', 'sl-cell sl-ex-input');
      select.append(new Option('choose…', ''), ...field.choices.map((c) => new Option(c, c)));
      input = select;
    } else {
      const text = el('input', 'sl-cell sl-ex-input');
      text.type = 'text';
      text.autocomplete = 'off';
      text.spellcheck = false;
      text.placeholder = field.name === 'segment' ? 'e.g. 0' : 'e.g. −4/3';
      text.maxLength = 100;
      input = text;
    }
    input.id = id;
    input.dataset.answer = field.name;
    const feedback = el('p', 'sl-ex-feedback');
    feedback.id = `${id}-feedback`;
    feedback.dataset.feedback = field.name;
    const hints = el('div', 'sl-ex-hints');
    input.setAttribute('aria-describedby', `${feedback.id} ${id}-hints`);
    hints.id = `${id}-hints`;
    const hint = button('Hint', '', () => handlers.hint(field.name), 'sl-button sl-ex-hint');
    hint.dataset.hint = field.name;
    input.addEventListener('keydown', (e) => {
      if ((e as KeyboardEvent).key !== 'Enter') return;
      e.preventDefault();
      handlers.check(step, [{ name: field.name, given: input.value }]);
    });
    row.append(label, input, hint, feedback);
    return { row, nodes: { field, step, input, hint, hints, feedback } };
  }

  function paintField(n: FieldNodes, record: FieldProgress | undefined, feedback: Feedback | undefined, hints: readonly string[]): void {
    const done = isDone(record);
    if (n.input instanceof HTMLInputElement) n.input.readOnly = done;
    else n.input.disabled = done;
    n.input.setAttribute('aria-invalid', String(feedback !== undefined && !done && feedback.verdict !== 'close'));
    const rung = record?.hints ?? 0;
    n.hint.hidden = done;
    n.hint.textContent = HINT_NAMES[Math.min(rung, 2)]!;
    n.hint.setAttribute('aria-label', `${HINT_NAMES[Math.min(rung, 2)]} for ${FIELD_LABELS[n.field.name].replace(/ =$/, '')}`);
    n.hints.replaceChildren(...hints.map((h) => el('p', 'sl-ex-hint-text', h)));
    if (feedback) {
      n.feedback.dataset.verdict = feedback.verdict;
      if (feedback.mistakes.length > 0) n.feedback.dataset.mistake = feedback.mistakes.join(' ');
      else delete n.feedback.dataset.mistake;
      n.feedback.textContent = feedback.text;
    } else {
      delete n.feedback.dataset.verdict;
      delete n.feedback.dataset.mistake;
      n.feedback.textContent = '';
    }
  }

  function build(trace: ExerciseTrace, record: ExerciseProgress, feedback: ReadonlyMap<FieldName, Feedback>, hints: ReadonlyMap<FieldName, readonly string[]>): void {
    nodes = new Map();
    const linear = trace.lookup.controls.length === 2;
    cards = trace.steps.map(({ step, fields }) => {
      const li = el('li', 'sl-card sl-ex-card');
      li.dataset.step = String(step);
      const head = el('h3', 'sl-card-head');
      const num = el('span', 'sl-card-num', String(step));
      num.setAttribute('aria-hidden', 'true');
      head.append(num, el('span', 'sl-visually-hidden', `Step ${step}: `), el('span', '', STEP_TITLES[step - 1]!));
      const lock = el('p', 'sl-ex-lock', `Opens once step ${step - 1} is right or shown.`);
      li.append(head, lock);
      const list: FieldNodes[] = [];
      for (const field of fields) {
        const { row, nodes: n } = fieldRow(field, step, linear);
        li.append(row, n.hints);
        nodes.set(field.name, n);
        list.push(n);
        const r = record[field.name];
        if (r) n.input.value = r.verdict === 'revealed' && field.kind === 'choice' ? String(field.expected) : r.given;
        paintField(n, r, feedback.get(field.name), hints.get(field.name) ?? []);
      }
      const check = button('Check', '', () => handlers.check(step, list.filter((n) => !isDone(record[n.field.name])).map((n) => ({ name: n.field.name, given: n.input.value }))), 'sl-button sl-ex-check');
      check.dataset.check = String(step);
      check.setAttribute('aria-label', `Check step ${step}`);
      li.append(check);
      return { li, check, lock, fields: list };
    });
    root.replaceChildren(...cards.map((c) => c.li));
  }

  function open(answered: number, record: ExerciseProgress): HTMLElement | null {
    let first: HTMLElement | null = null;
    cards.forEach((card, k) => {
      const step = k + 1;
      const locked = step > answered + 1;
      const current = step === answered + 1;
      card.li.classList.toggle('is-locked', locked);
      card.lock.hidden = !locked;
      if (current) card.li.setAttribute('aria-current', 'step');
      else card.li.removeAttribute('aria-current');
      const pending = card.fields.filter((n) => !isDone(record[n.field.name]));
      card.check.hidden = locked || pending.length === 0;
      for (const n of card.fields) {
        const done = isDone(record[n.field.name]);
        n.input.disabled = locked || (done && n.input instanceof HTMLSelectElement);
        n.hint.hidden = locked || done;
        if (!locked && !done && !first) first = n.input;
      }
    });
    return first;
  }

  return {
    root,
    build,
    open,
    update(field, record, feedback, hints) {
      const n = nodes.get(field);
      if (n) paintField(n, record[field], feedback, hints);
    },
  };
}
