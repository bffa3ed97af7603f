import type { InPage } from './index.ts';

/**
 * In the page: record what it reports as going wrong, in window.enginesProblems.
 *
 * Always: errors reported to window that are not exceptions (a ResizeObserver loop, say), which
 * no automation protocol passes on. With `everything` (for WebKitWebDriver, whose classic
 * WebDriver has no console log and runs no script before the page's own), also what Chromium and
 * Firefox report through their protocols: console errors, uncaught exceptions and rejections,
 * CSP violations. There it is installed after each load, so it sees what happens from then on.
 */
export const watchProblems: InPage<{ everything: boolean }, null> = ({ everything }) => {
  const w = window as unknown as { enginesProblems?: string[] };
  if (w.enginesProblems) return null;
  const problems: string[] = (w.enginesProblems = []);
  addEventListener('error', (e) => {
    if (everything || !e.error) problems.push(`error: ${e.message}`);
  });
  if (!everything) return null;
  addEventListener('unhandledrejection', (e) => problems.push(`unhandled rejection: ${String(e.reason)}`));
  document.addEventListener('securitypolicyviolation', (e) => problems.push(`CSP violation: ${e.violatedDirective} ${e.blockedURI}`));
  const error = console.error.bind(console);
  console.error = (...args: unknown[]) => {
    problems.push(`console: ${args.map(String).join(' ')}`);
    error(...args);
  };
  return null;
};

/** In the page: what watchProblems recorded. */
export const watchedProblems: InPage<null, string[]> = () => [...((window as unknown as { enginesProblems?: string[] }).enginesProblems ?? [])];
