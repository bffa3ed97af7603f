import type { Spline } from '../spline/core';
import type { Player } from './play';
import { xDomain } from './plot/frame';

const DURATION_MS = 6000;
const JUMP_MS = 900;

/**
 * Play sweeps t from a bit before the first key to a bit after the last, so clamp and
 * extrapolate show. With prefers-reduced-motion t jumps in coarse steps (key times and the
 * ends), with no continuous animation.
 */
export function createPlayer(win: Window, setT: (t: number) => void, changed: () => void): Player {
  let frame = 0;
  let timer = 0;
  let playing = false;

  function stop(): void {
    if (frame) win.cancelAnimationFrame(frame);
    if (timer) win.clearTimeout(timer);
    frame = 0;
    timer = 0;
    if (playing) {
      playing = false;
      changed();
    }
  }

  function smooth(lo: number, hi: number, from: number): void {
    const startAt = win.performance.now() - ((from - lo) / (hi - lo)) * DURATION_MS;
    const tick = (now: number) => {
      const k = Math.min(1, (now - startAt) / DURATION_MS);
      setT(Number((lo + k * (hi - lo)).toPrecision(12)));
      if (k < 1) frame = win.requestAnimationFrame(tick);
      else stop();
    };
    frame = win.requestAnimationFrame(tick);
  }

  function jumps(spline: Spline, lo: number, hi: number, from: number): void {
    const stops = [lo, ...spline.keys.slice(0, 50).map((k) => k.t), hi].filter((t) => t > from + 1e-12);
    const next = () => {
      const t = stops.shift();
      if (t === undefined) return stop();
      setT(t);
      timer = win.setTimeout(next, JUMP_MS);
    };
    next();
  }

  return {
    get playing() {
      return playing;
    },
    stop,
    toggle(spline, t) {
      if (playing) return stop();
      const [lo, hi] = xDomain(spline, spline.start);
      const span = hi - lo;
      const a = lo + span * 0.02;
      const b = hi - span * 0.02;
      const from = t >= b - 1e-9 || t < a ? a : t;
      playing = true;
      changed();
      if (win.matchMedia('(prefers-reduced-motion: reduce)').matches) jumps(spline, a, b, from - 1e-9);
      else smooth(a, b, from);
    },
  };
}
