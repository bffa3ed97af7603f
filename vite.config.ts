import { defineConfig } from 'vite';

export default defineConfig({
  base: './',
  build: {
    target: 'es2022',
    rollupOptions: {
      input: {
        index: 'index.html',
      },
    },
  },
  server: { port: 5173 },
  preview: { port: 4173 },
});
