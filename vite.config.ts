import { defineConfig } from 'vite';

// base './': the built site works from any sub-folder of any static host.
export default defineConfig({
  base: './',
  build: {
    outDir: 'dist',
    target: 'es2022',
    assetsInlineLimit: 0,
    modulePreload: { polyfill: false },
    rollupOptions: {
      output: {
        // each panel's code is its own chunk, named after the panel (tests check what loads)
        chunkFileNames: (chunk) => {
          const m = /\/src\/panels\/([\w-]+)\/index\.ts$/.exec(chunk.facadeModuleId ?? '');
          return m ? `assets/panel-${m[1]}-[hash].js` : 'assets/[name]-[hash].js';
        },
      },
    },
  },
  server: { host: '127.0.0.1', port: 5173 },
  preview: { host: '127.0.0.1', port: 4173 },
});
