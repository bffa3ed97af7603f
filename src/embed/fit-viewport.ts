import type { SplineLookupElement } from './spline-lookup-element';
import fitCss from './fit-viewport.css?inline';

/**
 * An iframe has one height, given by the course page (560 px in the share snippet). The figure
 * there is fitted to it: only the current step card is shown (the step buttons reach the others;
 * the cards share one cell, so the tallest sets the height and a step change moves nothing), and
 * the plot is made as short as it must be for the plot and that card to end inside the viewport.
 * A `height` in the URL is the page's own choice and is kept.
 */
const MIN_PLOT = 160;
/** Room for the card's numbers to grow while t moves (a longer fraction), so a drag never scrolls. */
const SLACK = 8;

export function fitToViewport(element: SplineLookupElement, win: Window = window): () => void {
  // A sheet adopted into the shadow root, not a class or attribute: the element's attributes stay
  // exactly the URL's parameters.
  const root = element.shadowRoot;
  if (root) {
    const sheet = new CSSStyleSheet();
    sheet.replaceSync(fitCss);
    root.adoptedStyleSheets = [...root.adoptedStyleSheets, sheet];
  }
  const given = element.hasAttribute('height');
  if (given) return () => {};

  function fit(): void {
    const root = element.shadowRoot;
    const plot = root?.querySelector<SVGSVGElement>('svg.sl-plot');
    const last = root?.querySelector<HTMLElement>('.sl-steps') ?? root?.querySelector<HTMLElement>('.sl-plot-col');
    if (!plot || !last) return;
    const bottom = last.getBoundingClientRect().bottom + win.scrollY;
    const over = bottom + SLACK - win.innerHeight;
    if (over <= 0) return;
    const height = Math.max(MIN_PLOT, Math.floor(plot.getBoundingClientRect().height - over));
    if (String(height) !== element.getAttribute('height')) element.setAttribute('height', String(height));
  }

  // Not in the observer's callback: a height written there resizes the observed element within
  // the same frame, which every engine reports to the page as a ResizeObserver loop error.
  let fitting = 0;
  const observer = new ResizeObserver(() => {
    fitting ||= win.requestAnimationFrame(() => {
      fitting = 0;
      fit();
    });
  });
  observer.observe(element);
  // A taller or wider window may have room for the natural plot again: start from it and refit.
  const onResize = () => {
    element.removeAttribute('height');
  };
  win.addEventListener('resize', onResize);
  return () => {
    observer.disconnect();
    win.cancelAnimationFrame(fitting);
    win.removeEventListener('resize', onResize);
  };
}
