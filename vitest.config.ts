import { defineConfig } from 'vitest/config';

export default defineConfig({
  resolve: { conditions: ['procanim-source'] },
  test: {
    include: ['packages/*/src/**/*.test.ts', 'packages/*/test/**/*.test.ts'],
    environment: 'node',
  },
});
