import { formatNumber, parseNumber } from '../model/number';
import type { Spline } from '../spline/core';
import type { Action, Emit } from './action';
import { MINUS } from './format';
import { button, el } from './kit/dom';
import { sliderStep } from './play';
import { xDomain } from './plot/frame';

export interface TimeControlHandlers {
  /** The slider and the typed t; typed text is answered with what is wrong with it, if anything. */
  emit: Emit;
  /** Play / Pause. */
  act(action: Action): void;
}

export interface TimeControl {
  readonly root: HTMLElement;
  render(t: number, spline: Spline, playing: boolean): void;
}

/** t as a slider (0.1 steps over the plotted range), a typed number, and Play/Pause. */
export function createTimeControl(uid: string, h: TimeControlHandlers): TimeControl {
  const root = el('div', 'sl-time');
  const play = button('', '', () => h.act('play'), 'sl-button sl-play');
  play.dataset.control = 'play';
  const label = el('label', 'sl-time-label', 't');
  label.htmlFor = `${uid}-t-range`;
  const range = el('input', 'sl-range');
  range.type = 'range';
  range.id = `${uid}-t-range`;
  range.step = '0.1';
  // On a range finer than 0.1 the slider's own step is the grid.
  range.addEventListener('input', () => h.emit({ kind: 'set-t', t: Number(range.value), place: range.step === '0.1' ? 'grid' : 'exact' }));
  const number = el('input', 'sl-cell sl-t-input');
  number.type = 'text';
  number.inputMode = 'decimal';
  number.dataset.control = 't';
  number.setAttribute('aria-label', 't, typed exactly');
  const message = el('span', 'sl-cell-error');
  message.id = `${uid}-t-err`;
  number.setAttribute('aria-describedby', message.id);
  let shownPlaying: boolean | null = null;
  const mark = (problem: string | null) => {
    number.setAttribute('aria-invalid', String(problem !== null));
    message.textContent = problem ?? '';
  };
  number.addEventListener('input', () => {
    // Unmarked before t is applied, so the redraw shows it; a number too far from the keys keeps
    // its text, marked, rather than being clamped quietly.
    mark(null);
    mark(h.emit({ kind: 'type-t', text: number.value }));
  });
  root.append(play, label, range, number, message);

  function render(t: number, spline: Spline, playing: boolean): void {
    const [lo, hi] = xDomain(spline, t);
    // Written only when they change: each write makes the slider re-check its value.
    const bounds = [String(sliderStep(spline, t)), String(lo), String(hi)] as const;
    if (range.step !== bounds[0]) range.step = bounds[0];
    if (range.min !== bounds[1]) range.min = bounds[1];
    if (range.max !== bounds[2]) range.max = bounds[2];
    range.value = String(t);
    range.setAttribute('aria-valuetext', `t = ${formatNumber(t)}`);
    const typed = parseNumber(number.value);
    const focused = (number.getRootNode() as Document | ShadowRoot).activeElement === number;
    // While the field has focus, its text stays as typed unless it no longer means t.
    // Text with a problem stays as typed, marked, until the user fixes it.
    const draft = number.getAttribute('aria-invalid') === 'true';
    if (!draft && (focused ? typed.ok && typed.value !== t : !(typed.ok && typed.value === t))) {
      number.value = formatNumber(t).replace('-', MINUS);
      mark(null);
    }
    if (playing !== shownPlaying) {
      shownPlaying = playing;
      play.textContent = playing ? '❚❚ Pause' : '▶ Play';
      play.setAttribute('aria-pressed', String(playing));
    }
  }

  return { root, render };
}
