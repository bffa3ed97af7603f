import { defineConfig } from 'vitest/config';

export default defineConfig({
  test: {
    // Browser tests each drive a Chromium; two workers is what a 2-core machine takes.
    maxWorkers: 2,
    projects: [
      {
        test: {
          name: 'unit',
          include: ['tests/**/*.test.ts'],
          exclude: ['tests/**/*.browser.test.ts'],
          environment: 'node',
          setupFiles: ['tests/support/register-schemes.ts', 'tests/support/register-key-intents.ts', 'tests/support/register-key-fields.ts', 'tests/support/provide-edits.ts'],
          // The fuzz tests run 10,000 cases; beside browser tests on two cores that can take a while.
          testTimeout: 60_000,
        },
      },
      {
        test: {
          name: 'browser',
          include: ['tests/**/*.browser.test.ts'],
          environment: 'node',
          // The tests' own Node side checks the page against the math (soak, a11y, journeys): with
          // every scheme, as the unit tests have it, or a state the page reached by chance (a key
          // given its own tangent by a handle drag) throws SchemesNotLoaded here, not in the page.
          setupFiles: ['tests/support/register-schemes.ts', 'tests/support/register-key-intents.ts', 'tests/support/register-key-fields.ts'],
          // Builds the site once and serves dist/ under the strict CSP.
          globalSetup: ['tests/support/global-setup.ts'],
          testTimeout: 60_000,
          hookTimeout: 180_000,
        },
      },
    ],
  },
});
