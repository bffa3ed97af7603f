import { defineConfig, type Plugin } from 'vite';

/**
 * In `npm start`, serve /spline-lookup.js from the source, so public/example-course-page.html
 * works in development as it does from dist/ (where the embed build writes the real file).
 */
function embedInDev(): Plugin {
  return {
    name: 'spline-lookup-embed-in-dev',
    apply: 'serve',
    configureServer(server) {
      server.middlewares.use((req, _res, next) => {
        if (req.url?.split('?')[0] === '/spline-lookup.js') req.url = '/src/embed/define.ts';
        next();
      });
    },
  };
}

/** The demo and the iframe page. public/ (the example course page) is copied as it is. */
export default defineConfig({
  base: './',
  plugins: [embedInDev()],
  build: {
    target: 'es2022',
    // Every browser the figure targets (es2022) but Safari < 17 knows <link rel="modulepreload">; the rest
    // fetch the shared chunk when the entry imports it. The polyfill would cost every visitor 0.4 KB.
    modulePreload: { polyfill: false },
    rollupOptions: {
      input: {
        index: 'index.html',
        embed: 'embed.html',
      },
    },
  },
  server: { port: 5173 },
  preview: { port: 4173 },
});
