import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import type { Frame, Page } from 'playwright-core';

/** axe-core's source, to be run in a page through the automation protocol (so the page's CSP does not apply to it). */
export const AXE_SOURCE = readFileSync(createRequire(import.meta.url).resolve('axe-core/axe.min.js'), 'utf8');

export interface SeriousViolation {
  id: string;
  impact: string | null;
  targets: unknown[];
}

/**
 * In the page, once AXE_SOURCE ran there: axe-core over the whole page, shadow roots included,
 * the serious and critical findings, each with its first three nodes.
 */
export async function axeSerious(): Promise<SeriousViolation[]> {
  interface Violation {
    id: string;
    impact: string | null;
    nodes: { target: unknown[] }[];
  }
  const axe = (window as unknown as { axe: { run(o: object): Promise<{ violations: Violation[] }> } }).axe;
  const r = await axe.run({ resultTypes: ['violations'] });
  return r.violations
    .filter((v) => v.impact === 'serious' || v.impact === 'critical')
    .map((v) => ({ id: v.id, impact: v.impact, targets: v.nodes.slice(0, 3).map((n) => n.target) }));
}

/** The serious and critical axe-core findings of a Chromium page (see axeSerious). */
export async function seriousViolations(page: Page | Frame): Promise<SeriousViolation[]> {
  await page.evaluate(AXE_SOURCE);
  return page.evaluate(axeSerious);
}
