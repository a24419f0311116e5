import { defineConfig } from 'vite';

// Serves and builds the game. The `procanim-source` condition makes `import 'procanim'` resolve to the
// library's TypeScript source, so the game needs no prior library build while developing.
export default defineConfig({
  root: 'packages/game',
  publicDir: '../../public',
  resolve: { conditions: ['procanim-source'] },
  worker: { format: 'es' },
  build: { outDir: '../../dist', emptyOutDir: true, target: 'es2022', sourcemap: true },
  server: { port: 5173 },
  preview: { port: 4173, strictPort: true },
});
