import { formatNumber, parseNumber } from '../model/number';
import { snap } from '../model/state';
import { tProblem } from '../model/rules';
import type { Key, Spline } from '../spline';
import { MINUS } from './format';
import { xDomain } from './plot/frame';

export interface TimeControlHandlers {
  setT(t: number): void;
  play(): void;
}

export interface TimeControl {
  readonly root: HTMLElement;
  render(t: number, spline: Spline, playing: boolean): void;
}

/** t as a slider (0.1 steps over the plotted range), a typed number, and Play/Pause. */
export function createTimeControl(uid: string, h: TimeControlHandlers): TimeControl {
  const root = document.createElement('div');
  root.className = 'sl-time';
  const play = document.createElement('button');
  play.type = 'button';
  play.className = 'sl-button sl-play';
  play.dataset.control = 'play';
  play.addEventListener('click', () => h.play());
  const label = document.createElement('label');
  label.className = 'sl-time-label';
  label.htmlFor = `${uid}-t-range`;
  label.textContent = 't';
  const range = document.createElement('input');
  range.type = 'range';
  range.id = `${uid}-t-range`;
  range.className = 'sl-range';
  range.step = '0.1';
  range.addEventListener('input', () => h.setT(range.step === '0.1' ? snap(Number(range.value), 0.1) : Number(range.value)));
  const number = document.createElement('input');
  number.type = 'text';
  number.inputMode = 'decimal';
  number.className = 'sl-cell sl-t-input';
  number.dataset.control = 't';
  number.setAttribute('aria-label', 't, typed exactly');
  const message = document.createElement('span');
  message.className = 'sl-cell-error';
  message.id = `${uid}-t-err`;
  number.setAttribute('aria-describedby', message.id);
  let keys: readonly Key[] = [];
  let shownPlaying: boolean | null = null;
  number.addEventListener('input', () => {
    const r = parseNumber(number.value);
    // A number too far from the keys keeps its text, marked, rather than being clamped quietly.
    const problem = r.ok ? tProblem(r.value, keys) : r.message;
    number.setAttribute('aria-invalid', String(problem !== null));
    message.textContent = problem === null ? '' : `t: ${problem}`;
    if (r.ok && problem === null) h.setT(r.value);
  });
  root.append(play, label, range, number, message);

  function render(t: number, spline: Spline, playing: boolean): void {
    keys = spline.keys;
    const [lo, hi] = xDomain(spline, t);
    const step = Number(((hi - lo) / 200).toPrecision(1));
    // Written only when they change: each write makes the slider re-check its value.
    const bounds = [String(Math.min(0.1, step)), String(lo), String(hi)] as const;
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
      number.setAttribute('aria-invalid', 'false');
      message.textContent = '';
    }
    if (playing !== shownPlaying) {
      shownPlaying = playing;
      play.textContent = playing ? '❚❚ Pause' : '▶ Play';
      play.setAttribute('aria-pressed', String(playing));
    }
  }

  return { root, render };
}
