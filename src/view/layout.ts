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
  return { width, height, scale: 1 };
}

/**
 * How much bigger Present mode draws everything: 1 at the 1100 × 620 the figure is laid out for,
 * growing with the smaller of the window's two ratios to it (1.16 at 1280 × 720, 1.74 at
 * 1920 × 1080), so the plot's text reads from the back of a hall as the cards' does.
 */
export function presentScale(windowWidth: number, windowHeight: number): number {
  return Math.round(Math.min(2.5, Math.max(1, Math.min(windowWidth / 1100, windowHeight / 620))) * 100) / 100;
}

/** Present mode: the plot fills its column and the window's height left above the t control, in units `scale` px wide. */
export function presentSize(columnWidth: number, heightLeft: number, scale: number): Size {
  const width = Math.max(240, Math.floor(columnWidth || 640));
  // On a phone the steps come under the plot: a square plot leaves them a start on screen.
  const height = Math.max(240, Math.floor(isNarrow(width) ? Math.min(heightLeft, width) : heightLeft));
  return { width: width / scale, height: height / scale, scale };
}

export interface LayoutOptions {
  readonly win: Window;
  /** The figure's root: Present mode's scale is set on it, for its CSS. */
  readonly root: HTMLElement;
  readonly plotCol: HTMLElement;
  readonly plotWrap: HTMLElement;
  /** What sits under the plot in its column (the t control): Present mode leaves it room. */
  readonly belowPlot: HTMLElement;
  readonly steps: StepsPanel | null;
  /** Present mode is on: everything bigger, the plot filling the window. */
  presenting(): boolean;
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
    if (o.presenting()) {
      measuredWidth = null;
      return presentedSize();
    }
    const read = measuredWidth ?? plotWrap.clientWidth;
    measuredWidth = null;
    return plotSize(read, win.innerHeight, o);
  }

  /** The scale is written first (it sizes the cards' and the t control's text), then the room left is read. */
  function presentedSize(): Size {
    const scale = presentScale(win.innerWidth, win.innerHeight);
    o.root.style.setProperty('--sl-present-scale', String(scale));
    const top = plotWrap.getBoundingClientRect().top + win.scrollY;
    const under = o.belowPlot.offsetHeight + 8;
    const bottom = 12;
    return presentSize(plotWrap.clientWidth, win.innerHeight - top - under - bottom, scale);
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

  // The redraw waits for the next frame: drawn in the observer's callback, the plot can resize
  // what is observed within the same frame, which engines report to the page as a loop error.
  let resizing = 0;
  const observer = new ResizeObserver(() => {
    resizing ||= win.requestAnimationFrame(() => {
      resizing = 0;
      const drawn = o.drawn();
      if (drawn && Math.abs(plotWrap.clientWidth - drawn.width * drawn.scale) >= 1) o.resized();
    });
  });
  observer.observe(plotWrap);
  // The height follows the window's too; t changes never read the size, so a resize redraws.
  const onWindowResize = () => {
    const drawn = o.drawn();
    if (!drawn) return;
    const { width, height, scale } = size();
    if (width !== drawn.width || height !== drawn.height || scale !== drawn.scale) o.resized();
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
      win.cancelAnimationFrame(resizing);
    },
  };
}
