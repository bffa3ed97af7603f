import { SplineLookupElement } from './spline-lookup-element';
import './define';
import { fitToViewport } from './fit-viewport';

/**
 * embed.html?keys=0:0,4:8&t=1: one <spline-lookup> whose attributes are the URL parameters of
 * the same names, so the iframe page and the element accept exactly the same input.
 * `editable` is a URL flag: present means on, unless it is 0, false, no or off.
 */
const OFF = new Set(['0', 'false', 'no', 'off']);

export function elementFromParams(params: URLSearchParams, doc: Document = document): SplineLookupElement {
  const element = doc.createElement('spline-lookup');
  for (const name of SplineLookupElement.observedAttributes) {
    const value = params.get(name);
    if (value === null) continue;
    if (name === 'editable') {
      if (!OFF.has(value.trim().toLowerCase())) element.setAttribute('editable', '');
    } else {
      element.setAttribute(name, value);
    }
  }
  return element;
}

const main = document.querySelector('main') ?? document.body;
const element = elementFromParams(new URLSearchParams(location.search));
main.append(element);
fitToViewport(element);
