import type { PlotModel } from '../model';
import { lookupNumbers } from '../model';
import type { StepBuilder, StepContent } from './content';
import { findStep } from './find-interval';
import { lateCards, loadLateCards, waitingCard } from './late';
import { h, patch, type VNode } from '../vnode';
import type { Emit } from '../action';

/** Step `step`'s builder from late-cards.ts, or its waiting card until that is here. */
const late = (step: number, name: 'parameterStep' | 'controlsStep' | 'interpolateStep'): StepBuilder => (model, n) => lateCards()?.[name](model, n) ?? waitingCard(step);

const STEPS: { title: string; build: StepBuilder }[] = [
  { title: 'Find the interval', build: findStep },
  { title: 'Compute u', build: late(2, 'parameterStep') },
  { title: 'Get the control points', build: late(3, 'controlsStep') },
  { title: 'Interpolate', build: late(4, 'interpolateStep') },
];

export interface StepsPanel {
  readonly root: HTMLElement;
  /** Cap the cards' height (they scroll inside) and keep the current card in view; null: no cap. */
  fit(maxHeight: number | null): void;
  /** Refill the cards; returns the narration of the current step. Until complete(), only the current step's card is filled. */
  update(model: PlotModel): string;
  /** Fill the other cards too, from the latest model, and from now on every card at every update. */
  complete(): void;
}


function button(text: string, label: string, onClick: () => void): HTMLButtonElement {
  const b = document.createElement('button');
  b.type = 'button';
  b.className = 'sl-button';
  b.textContent = text;
  b.setAttribute('aria-label', label);
  b.addEventListener('click', onClick);
  return b;
}

/**
 * The four-step panel: one card per step of the lookup, the current one marked aria-current="step".
 * Previous / Next and a card's heading emit the step they ask for. `speak` gets the current step's
 * words when a load the cards waited for has filled them (a redraw's are returned by update).
 */
export function createStepsPanel(uid: string, emit: Emit, speak: (words: string) => void): StepsPanel {
  const root = document.createElement('section');
  root.className = 'sl-steps';
  root.setAttribute('aria-labelledby', `${uid}-steps-title`);
  const head = document.createElement('div');
  head.className = 'sl-steps-head';
  const title = document.createElement('h2');
  title.id = `${uid}-steps-title`;
  title.textContent = 'The four steps';
  const prev = button('◀ Previous', 'Previous step', () => emit({ kind: 'step', by: -1 }));
  const next = button('Next ▶', 'Next step', () => emit({ kind: 'step', by: 1 }));
  const nav = document.createElement('div');
  nav.className = 'sl-steps-nav';
  nav.append(prev, next);
  head.append(title, nav);
  const list = document.createElement('ol');
  list.className = 'sl-cards';
  // Focusable: the list may scroll, and focus here makes ←/→ step through it.
  list.tabIndex = 0;
  list.setAttribute('aria-label', 'The four steps; ← and → change the step');
  const cards = STEPS.map((s, k) => {
    const li = document.createElement('li');
    li.className = 'sl-card';
    li.dataset.step = String(k + 1);
    const h = document.createElement('h3');
    h.className = 'sl-card-head';
    const num = document.createElement('span');
    num.className = 'sl-card-num';
    num.textContent = String(k + 1);
    num.setAttribute('aria-hidden', 'true');
    const name = document.createElement('span');
    name.textContent = s.title;
    const hidden = document.createElement('span');
    hidden.className = 'sl-visually-hidden';
    hidden.textContent = `Step ${k + 1}: `;
    h.append(num, hidden, name);
    // Clicking a card's heading shows that step.
    h.addEventListener('click', () => emit({ kind: 'goto-step', step: k + 1 }));
    const formula = document.createElement('div');
    formula.className = 'sl-formula';
    const result = document.createElement('p');
    result.className = 'sl-card-result';
    li.append(h, formula, result);
    list.append(li);
    return { li, formula, result };
  });
  root.append(head, list);

  /** What each card's formula and result were last drawn from: the next fill writes only the differences. */
  const drawn = cards.map(() => ({ formula: null as VNode[] | null, result: null as VNode[] | null }));

  function fill(k: number, content: StepContent): void {
    const card = cards[k]!;
    const rows = content.rows.map((row) =>
      h(null, 'div', { class: 'sl-formula-row' }, row.map((item) => (typeof item === 'string' ? h(null, 'span', { class: 'sl-words' }, [item]) : item))),
    );
    drawn[k]!.formula = patch(card.formula, drawn[k]!.formula, rows);
    drawn[k]!.result = patch(card.result, drawn[k]!.result, content.result);
  }

  /**
   * Step 3 (the control points) depends on the spline and the segment, not on t: while t moves
   * inside one segment its card is kept as it is rather than rebuilt (it is the biggest card).
   */
  let kept: { spline: PlotModel['spline']; segment: number; region: string; content: StepContent } | null = null;

  /**
   * The first drawing fills the current step's card alone (the first view needs it; the others come
   * a task later, see figure.ts): the rest keep their reserved height (figure.css) and the list is
   * aria-busy until complete().
   */
  let completed = false;
  /**
   * A card whose rows or builder are not loaded yet (late.ts) shows what it can; the list is aria-busy
   * (tests and screen readers wait) until they are here and the cards drawn again from the latest model.
   */
  let latest: PlotModel | null = null;
  const loading = new Set<() => Promise<unknown>>();
  let retry = true;
  const showBusy = () => {
    if (loading.size > 0 || !completed) list.setAttribute('aria-busy', 'true');
    else list.removeAttribute('aria-busy');
  };
  showBusy();
  // The other steps' builders: their download starts with the first drawing, for complete() to find them in.
  loadLateCards().catch(() => undefined);
  function awaitLoad(load: () => Promise<unknown>): void {
    if (loading.has(load)) return;
    loading.add(load);
    showBusy();
    load()
      .then(() => {
        loading.delete(load);
        showBusy();
        if (latest) speak(update(latest));
      })
      .catch(() => {
        loading.delete(load);
        showBusy();
        // The cards say why (waitingStep); the next change, not this redraw, tries again.
        retry = false;
        if (latest) update(latest);
        retry = true;
      });
  }

  function update(model: PlotModel): string {
    latest = model;
    const numbers = lookupNumbers(model);
    const step = model.state.step;
    const { spline, lookup } = model;
    let spoken = '';
    STEPS.forEach((s, k) => {
      const card = cards[k]!;
      if (!completed && k + 1 !== step) {
        card.li.removeAttribute('aria-current');
        return;
      }
      let content: StepContent;
      if (k === 2 && kept && kept.spline === spline && kept.segment === lookup.segment && kept.region === lookup.region) content = kept.content;
      else {
        content = s.build(model, numbers);
        fill(k, content);
        if (content.waiting && retry) awaitLoad(content.waiting);
        if (k === 2) kept = content.waiting ? null : { spline, segment: lookup.segment, region: lookup.region, content };
      }
      if (k + 1 === step) {
        card.li.setAttribute('aria-current', 'step');
        spoken = content.spoken;
      } else card.li.removeAttribute('aria-current');
    });
    // aria-disabled, not disabled: a disabled button would drop the keyboard focus.
    prev.setAttribute('aria-disabled', String(step <= 1));
    next.setAttribute('aria-disabled', String(step >= 4));
    return spoken;
  }

  /**
   * Scroll the current card into the list, the view starting at a card's top (a card cut across its
   * heading reads as a different card): the earliest card from which the current one is whole.
   */
  function reveal(): void {
    const li = list.querySelector<HTMLElement>('[aria-current="step"]');
    if (!li || list.scrollHeight <= list.clientHeight) return;
    const top = (card: HTMLElement) => card.offsetTop - cards[0]!.li.offsetTop;
    const bottom = top(li) + li.offsetHeight;
    if (top(li) >= list.scrollTop && bottom <= list.scrollTop + list.clientHeight) return;
    const first = cards.map((card) => card.li).find((card) => top(card) <= top(li) && bottom - top(card) <= list.clientHeight) ?? li;
    list.scrollTop = top(first);
  }

  /**
   * reveal() reads layout; right after update() wrote the cards that would force a synchronous
   * layout on every t change. So it runs once, in the next animation frame, and only when the
   * current step or the cap changed (a t change keeps the same card current).
   */
  let revealing = 0;
  let revealedStep = 0;
  function scheduleReveal(): void {
    if (revealing) return;
    const win = root.ownerDocument.defaultView ?? window;
    revealing = win.requestAnimationFrame(() => {
      revealing = 0;
      reveal();
    });
  }

  function fit(maxHeight: number | null): void {
    if (maxHeight === null) list.style.removeProperty('max-height');
    else list.style.setProperty('max-height', `${Math.round(maxHeight)}px`);
    scheduleReveal();
  }

  return {
    root,
    update(model) {
      const s = update(model);
      if (model.state.step !== revealedStep) {
        revealedStep = model.state.step;
        scheduleReveal();
      }
      return s;
    },
    complete() {
      if (completed) return;
      completed = true;
      showBusy();
      if (latest) update(latest);
    },
    fit,
  };
}
