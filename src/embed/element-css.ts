import figureCss from '../view/figure.css?inline';
import embedCss from './spline-lookup.css?inline';

let sheets: CSSStyleSheet[] | null = null;

/**
 * The element's CSS (the figure's and the element's own frame) as one pair of constructable sheets
 * shared by every element: CSP-safe (no <style>) and parsed once. Bundled as text here (the one-file
 * build, embed.html's module, the package); dist/spline-lookup.js has it as a file beside it instead
 * (element-css.file.ts, which vite.embed.config.ts puts in this module's place).
 */
export function elementSheets(): CSSStyleSheet[] {
  if (!sheets) {
    sheets = [figureCss, embedCss].map((css) => {
      const sheet = new CSSStyleSheet();
      sheet.replaceSync(css);
      return sheet;
    });
  }
  return sheets;
}

/** `then` once the CSS is in: here, at once. */
export const whenStyled = (then: () => void): void => then();
