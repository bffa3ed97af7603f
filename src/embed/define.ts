import { loadPartsFor, SplineLookupElement } from './spline-lookup-element.ts';
import { whenStyled } from './element-css.ts';

/**
 * Importing this module registers <spline-lookup> (once; a second copy of the script is a
 * no-op rather than an error): at once, or, in dist/spline-lookup.js, whose CSS is a file beside it,
 * once that has loaded (element-css.file.ts); a page script waits with customElements.whenDefined.
 * To use another tag name, import the class (the package's 'spline-lookup/embed') and call
 * SplineLookupElement.define('my-tag') instead.
 */
whenStyled(() => SplineLookupElement.define());
// The page's figures are in it (a module script runs once the page is parsed): what their first drawing needs loads beside the CSS.
loadPartsFor(document.querySelectorAll('spline-lookup'));

declare global {
  interface HTMLElementTagNameMap {
    'spline-lookup': SplineLookupElement;
  }
  interface HTMLElementEventMap {
    'spline-change': CustomEvent<import('./spline-lookup-element.ts').SplineChangeDetail>;
    'spline-error': CustomEvent<import('./spline-lookup-element.ts').SplineErrorDetail>;
    'spline-answer': CustomEvent<import('./spline-lookup-element.ts').SplineAnswerDetail>;
    'spline-exercise-complete': CustomEvent<import('./spline-lookup-element.ts').SplineExerciseCompleteDetail>;
  }
}

export default SplineLookupElement;
export * from './spline-lookup-element.ts';
