import { defineConfig } from 'vite';

// Library build: one ES module per entry point, peers left external, readable output.
export default defineConfig({
  build: {
    outDir: 'dist',
    emptyOutDir: true,
    minify: false,
    sourcemap: true,
    target: 'es2022',
    lib: {
      entry: { index: 'src/index.ts', planck: 'src/planck.ts', ai: 'src/ai.ts' },
      formats: ['es'],
    },
    rollupOptions: { external: ['planck'] },
  },
});
