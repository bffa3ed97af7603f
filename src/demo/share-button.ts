import { el } from '../view/kit/dom';

/** The button that opens the Share dialog (share.ts), on the page from the start: the dialog's code comes at the first click. */
export function shareButton(): HTMLButtonElement {
  const button = el('button', 'sl-share-open', 'Share / embed');
  button.type = 'button';
  button.setAttribute('aria-haspopup', 'dialog');
  return button;
}
