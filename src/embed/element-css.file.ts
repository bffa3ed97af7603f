import '../view/figure.css';
import './spline-lookup.css';
import { loadFailure } from '../view/kit/part.ts';

/**
 * element-css.ts for dist/spline-lookup.js: the element's CSS is a file in the folder beside the
 * script (spline-lookup/spline-lookup-[hash].css; vite.embed.config.ts's cssBeside writes its name
 * here), not 5 KB of text inside it. It is fetched relative to the script, wherever a page loads
 * that from (under a CSP, connect-src must allow the script's origin, as default-src 'self' does),
 * and parsed once, in a task of its own, into one sheet every shadow root adopts. define.ts defines
 * the element once it is in (whenStyled), so no figure is ever drawn unstyled and none moves when
 * the styles come: a page's `spline-lookup:not(:defined)` placeholder holds its place until then.
 * Not a top-level await: the bundler would cut the entry into a dozen chunks to keep its order.
 * Without the file (a copy without the folder, offline), the figures are drawn unstyled and work,
 * and the console says why.
 */
const FILE = '__SPLINE_LOOKUP_CSS__';
const href = new URL(FILE, import.meta.url).href;
const sheet = new CSSStyleSheet();

const loaded = fetch(href)
  .then(async (response) => {
    if (!response.ok) throw new Error(`HTTP ${response.status}`);
    sheet.replaceSync(await response.text());
  })
  .catch((e: unknown) => console.warn(`<spline-lookup>: its styles (${href}) could not be loaded (${loadFailure(e)}); the figures work, unstyled`));

export const elementSheets = (): CSSStyleSheet[] => [sheet];

/** `then` once the CSS is in, or could not be loaded. */
export const whenStyled = (then: () => void): void => void loaded.then(then);
