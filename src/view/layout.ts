import { isNarrow } from './kit/narrow';
import type { Size } from './redraw';
import type { StepsPanel } from './steps/panel';

/**
 * The plot's size in a column `columnWidth` px wide (0 before layout: 640) and a window
 * `windowHeight` px tall: a fixed height if the page gave one, else a phone's square-ish plot or
 * a wide one that leaves the toolbar and the t control on screen.
 */
export function plotSize(columnWidth: number, windowHeight: number, fixed: { height?: number; toolbar: boolean }): Size {
  const width = Math.max(240, Math.floor(columnWidth || 640));
  const fit = Math.max(240, windowHeight - (fixed.toolbar ? 300 : 170));
  const height = fixed.height ?? Math.round(isNarrow(width) ? Math.min(width * 0.9, 420) : Math.min(width * 0.62, 520, fit));
  return { width, height };
}

export interface LayoutOptions {
  readonly win: Window;
  readonly plotCol: HTMLElement;
  readonly plotWrap: HTMLElement;
  readonly steps: StepsPanel | null;
  readonly height?: number;
  readonly toolbar: boolean;
  /** The size last drawn at; null before the first drawing. */
  drawn(): Size | null;
  /** The plot's size changed (its column or the window): redraw everything. */
  resized(): void;
}

export interface Layout {
  /** The plot's size now: the width measure() read, once, else a layout read. */
  size(): Size;
  /** Read the plot column's width now (a layout read, no writes), for the next size(). */
  measure(): void;
  /** Fit the step cards beside the plot, once, in the next frame. */
  scheduleFit(): void;
  destroy(): void;
}

/** The figure's layout: the plot's size, the step cards' height, and the resizes that change them. */
export function createLayout(o: LayoutOptions): Layout {
  const { win, plotCol, plotWrap, steps } = o;
  let measuredWidth: number | null = null;

  function size(): Size {
    const read = measuredWidth ?? plotWrap.clientWidth;
    measuredWidth = null;
    return plotSize(read, win.innerHeight, o);
  }

  /** Beside the plot the cards get the plot column's height or the rest of the window, whichever is more. */
  function fitSteps(): void {
    if (!steps) return;
    const beside = steps.root.offsetLeft > plotCol.offsetLeft + 10;
    if (!beside) return steps.fit(null);
    const list = steps.root.querySelector<HTMLElement>('.sl-cards');
    if (!list) return;
    const head = list.offsetTop - steps.root.offsetTop;
    const top = list.getBoundingClientRect().top + win.scrollY;
    steps.fit(Math.max(plotCol.offsetHeight - head, win.innerHeight - top - 12, 240));
  }

  /** fitSteps reads layout: in the next frame, once, not right after the writes of a redraw. */
  let fitting = 0;
  function scheduleFit(): void {
    if (!fitting) {
      fitting = win.requestAnimationFrame(() => {
        fitting = 0;
        fitSteps();
      });
    }
  }

  const observer = new ResizeObserver(() => {
    const drawn = o.drawn();
    if (drawn && Math.floor(plotWrap.clientWidth) !== drawn.width) o.resized();
  });
  observer.observe(plotWrap);
  // The height follows the window's too; t changes never read the size, so a resize redraws.
  const onWindowResize = () => {
    const drawn = o.drawn();
    if (!drawn) return;
    const { width, height } = size();
    if (width !== drawn.width || height !== drawn.height) o.resized();
  };
  win.addEventListener('resize', onWindowResize);

  return {
    size,
    measure() {
      measuredWidth = plotWrap.clientWidth;
    },
    scheduleFit,
    destroy() {
      observer.disconnect();
      win.removeEventListener('resize', onWindowResize);
      win.cancelAnimationFrame(fitting);
    },
  };
}
