import { defineConfig } from 'vitest/config';

export default defineConfig({
  // Tests import 'procanim' as users do; the condition resolves it to the library's source (client and SSR
  // resolution both, since Vitest resolves Node-environment tests through the SSR path).
  resolve: { conditions: ['procanim-source'] },
  ssr: { resolve: { conditions: ['procanim-source'] } },
  test: {
    include: ['packages/*/src/**/*.test.ts', 'packages/*/test/**/*.test.ts'],
    environment: 'node',
  },
});
