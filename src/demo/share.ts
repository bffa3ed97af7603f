import { exerciseOf, exerciseScopeProblem, formatTestCase } from '../model/exercise';
import { serializeState } from '../model/parse';
import { keyCount, type AppState } from '../model/state';
import { el } from '../view/kit/dom';
import { shareButton } from './share-button';

export interface EmbedSnippets {
  /** The demo at this state. */
  pageUrl: string;
  /** <script type="module"> + <spline-lookup …>: for pages that allow scripts. */
  elementSnippet: string;
  /** <iframe src="embed.html?…">: for pages (LMSs) that allow only iframes. */
  iframeSnippet: string;
}

/** Text for an HTML attribute value in double quotes. The snippets are text for people to paste. */
function attr(value: string): string {
  return value.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;').replace(/>/g, '&gt;');
}

/**
 * The three ways to pass on the current figure. Every URL is absolute, resolved against the
 * demo's own address, so the snippets work when pasted into a page on another site; the
 * element's attributes are the URL's parameters, with the same names and syntax.
 */
export function embedSnippets(state: AppState, pageUrl: string): EmbedSnippets {
  const query = serializeState(state);
  const page = new URL(pageUrl);
  page.search = `?${query}`;
  page.hash = '';
  const script = new URL('spline-lookup.js', page);
  script.search = '';
  const frame = new URL('embed.html', page);
  frame.search = `?${query}`;
  const attributes = [...new URLSearchParams(query)].map(([name, value]) => `${name}="${attr(value)}"`).join(' ');
  const elementSnippet =
    `<script type="module" src="${attr(script.href)}"></script>\n` + `<spline-lookup ${attributes}></spline-lookup>`;
  const iframeSnippet =
    // No style attribute: a strict CSP on the course page would block it (and report it).
    `<iframe src="${attr(frame.href)}" title="Spline lookup figure" width="640" height="560" loading="lazy"></iframe>`;
  return { pageUrl: page.href, elementSnippet, iframeSnippet };
}

/** Past this many keys a test case is a wall of numbers nobody reads: the dialog says so instead. */
export const TEST_CASE_KEYS = 50;

/**
 * The state on screen as a Vitest it() block with exact expectations, for a student's own
 * evaluate(keys, t, options) and lookup(keys, t, options) (the same cases as the CLI's test file).
 */
export function testCaseText(state: AppState): string {
  if (keyCount(state) > TEST_CASE_KEYS) return `// A test case is offered for up to ${TEST_CASE_KEYS} keys; this state has ${keyCount(state)}.`;
  const scope = exerciseScopeProblem(state);
  if (scope) return `// No test case for this state: test cases, like the exercises, cover linear and Catmull-Rom with the lecture's or time-scaled tangents, clamped or extrapolated (${scope.split('; ')[1]}).`;
  return formatTestCase(exerciseOf(state), { lookup: true });
}

/** Copy text; without the async clipboard (insecure context, old browser) select it for Ctrl+C. */
async function copy(text: string, field: HTMLTextAreaElement | HTMLInputElement, status: HTMLElement): Promise<void> {
  try {
    if (!navigator.clipboard) throw new Error('no clipboard');
    await navigator.clipboard.writeText(text);
    status.textContent = 'Copied.';
  } catch {
    field.focus();
    field.select();
    status.textContent = 'Selected: press Ctrl+C (⌘C) to copy.';
  }
}

let counter = 0;

function row(label: string, multiline: boolean, status: HTMLElement) {
  const id = `sl-share-${++counter}`;
  const wrap = el('div', 'sl-share-row');
  const name = el('label', 'sl-share-label', label);
  name.htmlFor = id;
  const field = multiline ? el('textarea', 'sl-share-field') : el('input', 'sl-share-field');
  field.id = id;
  field.readOnly = true;
  field.spellcheck = false;
  if (field instanceof HTMLTextAreaElement) field.rows = 3;
  const button = el('button', 'sl-share-copy', 'Copy');
  button.type = 'button';
  button.setAttribute('aria-label', `Copy ${label.toLowerCase()}`);
  button.addEventListener('click', () => void copy(field.value, field, status));
  wrap.append(name, field, button);
  return { wrap, field };
}

export interface ShareDialog {
  readonly button: HTMLButtonElement;
  readonly dialog: HTMLDialogElement;
  open(): void;
  destroy(): void;
}

/**
 * A "Share / embed" button (`button`, or a new one) in `container`, opening a modal dialog with
 * the page URL and both snippets for the state at the moment it opens. Built with createElement
 * and textContent only: the state never passes through an HTML parser.
 */
export function mountShareDialog(
  container: HTMLElement,
  getState: () => AppState,
  pageUrl: () => string = () => location.href,
  button: HTMLButtonElement = shareButton(),
): ShareDialog {
  const dialog = el('dialog', 'sl-share');
  const title = el('h2', 'sl-share-title', 'Share or embed this figure');
  title.id = `sl-share-title-${++counter}`;
  dialog.setAttribute('aria-labelledby', title.id);
  const status = el('p', 'sl-share-status');
  status.setAttribute('role', 'status');
  const link = row('Link to this state', false, status);
  const element = row('Element (script + tag)', true, status);
  const frame = row('Iframe (for pages that allow only iframes)', true, status);
  const test = row('Test case (Vitest, for your own spline code)', true, status);
  const close = el('button', 'sl-share-close', 'Close');
  close.type = 'button';
  close.addEventListener('click', () => dialog.close());
  const note = el('p', 'sl-share-note', 'The element needs spline-lookup.js and its folder spline-lookup/ from this site (or copies on yours, or spline-lookup.single.js alone); both ways work offline and under a strict Content-Security-Policy.');
  dialog.append(title, link.wrap, element.wrap, frame.wrap, test.wrap, note, status, close);

  const open = () => {
    const s = embedSnippets(getState(), pageUrl());
    link.field.value = s.pageUrl;
    element.field.value = s.elementSnippet;
    frame.field.value = s.iframeSnippet;
    test.field.value = testCaseText(getState());
    status.textContent = '';
    if (!dialog.open) dialog.showModal();
  };
  button.addEventListener('click', open);
  container.append(button, dialog);
  return {
    button,
    dialog,
    open,
    destroy: () => {
      button.remove();
      dialog.remove();
    },
  };
}
