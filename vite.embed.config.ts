import { defineConfig } from 'vite';

/**
 * The embeddable figure, built after the site (vite.config.ts):
 * - default mode: dist/spline-lookup.js, ONE self-contained ES module (d3 and CSS inside) that
 *   registers <spline-lookup>; a course page needs only this file.
 * - `--mode package`: lib/embed/spline-lookup-element.js (the class) and lib/embed/define.js
 *   (registers it, importing the class file), for package.json "exports" "./embed" and
 *   "./embed/define". d3 is bundled here too, so the package has no runtime dependencies.
 */
export default defineConfig(({ mode }) => {
  const pkg = mode === 'package';
  return {
    publicDir: false,
    build: {
      target: 'es2022',
      outDir: pkg ? 'lib/embed' : 'dist',
      // dist/ holds the site built just before; lib/embed holds the .d.ts files tsc wrote.
      emptyOutDir: false,
      copyPublicDir: false,
      minify: true,
      sourcemap: false,
      lib: {
        entry: pkg
          ? { 'spline-lookup-element': 'src/embed/spline-lookup-element.ts', define: 'src/embed/define.ts' }
          : { 'spline-lookup': 'src/embed/define.ts' },
        formats: ['es'],
        fileName: (_format, name) => `${name}.js`,
      },
      rollupOptions: {
        output: {
          chunkFileNames: '[name]-[hash].js',
          // Library mode minifies ES output without whitespace removal, to keep the pure annotations a
          // bundler tree-shakes by. dist/spline-lookup.js goes to browsers as it is: minify it fully.
          ...(pkg ? {} : { minify: true, comments: false }),
        },
      },
    },
  };
});
