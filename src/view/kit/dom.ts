/** An element with a class (and text, if given): the figure builds its DOM with these, never from HTML strings. */
export function el<K extends keyof HTMLElementTagNameMap>(tag: K, cls = '', text?: string): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  if (text !== undefined) e.textContent = text;
  return e;
}

/** A plain button (type="button", so it never submits a host page's form) with a tooltip, if given. */
export function button(text: string, title: string, on: () => void, cls = 'sl-button'): HTMLButtonElement {
  const b = el('button', cls, text);
  b.type = 'button';
  if (title) b.title = title;
  b.addEventListener('click', on);
  return b;
}

/** A <section> named by its <h2> heading (aria-labelledby), the heading already in it: the figure's panels. */
export function titledSection(cls: string, titleId: string, title: string): HTMLElement {
  const root = el('section', cls);
  root.setAttribute('aria-labelledby', titleId);
  const heading = el('h2', '', title);
  heading.id = titleId;
  root.append(heading);
  return root;
}
