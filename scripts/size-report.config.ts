import { gzipSync } from 'node:zlib';
import { defineConfig, mergeConfig, type Plugin } from 'vite';
import site from '../vite.config.ts';

/**
 * What each chunk of the site is made of (issue 12): every module's rendered size and its gzip
 * alone (the chunk's own gzip is smaller, the modules compressing together), largest first.
 *   npx vite build -c scripts/size-report.config.ts --outDir /tmp/size-report
 * (another outDir, so dist/ stays as the tests built it). MODULES=app prints that chunk alone.
 */
function moduleSizes(): Plugin {
  return {
    name: 'spline-lookup-module-sizes',
    apply: 'build',
    generateBundle(_options, bundle) {
      const only = process.env.MODULES;
      const root = `${process.cwd()}/`;
      for (const chunk of Object.values(bundle)) {
        if (chunk.type !== 'chunk' || (only && !chunk.fileName.includes(only))) continue;
        const rows = Object.entries(chunk.modules)
          .map(([id, m]) => ({ id: id.replace(root, ''), length: m.renderedLength, gzip: m.code ? gzipSync(m.code, { level: 9 }).length : 0 }))
          .filter((r) => r.length > 0)
          .sort((a, b) => b.gzip - a.gzip);
        console.log(`\n${chunk.fileName}: ${(gzipSync(chunk.code, { level: 9 }).length / 1024).toFixed(1)} KB gzip`);
        for (const r of rows) console.log(`  ${(r.gzip / 1024).toFixed(2).padStart(6)} KB  ${String(r.length).padStart(6)} B  ${r.id}`);
      }
    },
  };
}

export default mergeConfig(site, defineConfig({ plugins: [moduleSizes()] }));
