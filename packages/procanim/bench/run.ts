/**
 * `npm run bench`: runs every `bench/*.bench.ts` suite (or those whose file name contains one of the command-line
 * arguments), prints one table and writes `bench-results.json` at the repository root.
 */
import { readdirSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { Report, type Suite } from './harness.ts';

const here = dirname(fileURLToPath(import.meta.url));
const filters = process.argv.slice(2);
const files = readdirSync(here)
  .filter((f) => f.endsWith('.bench.ts'))
  .filter((f) => filters.length === 0 || filters.some((x) => f.includes(x)))
  .sort();

const report = new Report();
for (const file of files) {
  const mod = (await import(pathToFileURL(join(here, file)).href)) as { default: Suite };
  console.error(`running ${file}…`);
  await mod.default(report);
}
if (files.length === 0) console.log('No benchmark suites yet (bench/*.bench.ts).');
report.print();
const out = resolve(here, '../../../bench-results.json');
report.write(out);
console.log(`\nwrote ${report.entries.length} entries to bench-results.json`);
