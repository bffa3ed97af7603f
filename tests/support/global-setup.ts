import { resolve } from 'node:path';
import type { TestProject } from 'vitest/node';
import { build } from 'vite';
import { startStaticServer } from './server.ts';

declare module 'vitest' {
  export interface ProvidedContext {
    baseURL: string;
  }
}

/** Build the site and the embed once, then serve dist/ (and tests/fixtures/) for every browser test. */
export default async function setup(project: TestProject): Promise<() => Promise<void>> {
  const root = resolve(import.meta.dirname, '../..');
  const onlyNode = process.env.SKIP_BROWSER === '1';
  if (!onlyNode) {
    await build({ root, logLevel: 'warn' });
    // dist/spline-lookup.js with its chunks in dist/spline-lookup/, then the one-file
    // dist/spline-lookup.single.js (npm run build does the same steps).
    await build({ root, configFile: resolve(root, 'vite.embed.config.ts'), logLevel: 'warn' });
    await build({ root, configFile: resolve(root, 'vite.embed.config.ts'), mode: 'single', logLevel: 'warn' });
  }
  const { server, url } = await startStaticServer([resolve(root, 'dist'), resolve(root, 'tests')]);
  project.provide('baseURL', url);
  return () => new Promise((ok) => server.close(() => ok()));
}
