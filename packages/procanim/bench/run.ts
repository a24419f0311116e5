/**
 * `npm run bench`: runs every `bench/*.bench.ts` suite of both packages (or those whose file name contains one of the command-line
 * arguments), prints one table and writes `bench-results.json` at the repository root.
 */
import { existsSync, readdirSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { Report, type Suite } from './harness.ts';

const here = dirname(fileURLToPath(import.meta.url));
// The library's suites, then the game's (the game's own hot paths, such as the light's visibility polygon).
const dirs = [here, resolve(here, '../../game/bench')];
const filters = process.argv.slice(2);
const files = dirs.flatMap((dir) =>
  (existsSync(dir) ? readdirSync(dir) : [])
    .filter((f) => f.endsWith('.bench.ts'))
    .filter((f) => filters.length === 0 || filters.some((x) => f.includes(x)))
    .sort()
    .map((f) => join(dir, f)),
);

const report = new Report();
for (const file of files) {
  const mod = (await import(pathToFileURL(file).href)) as { default: Suite };
  console.error(`running ${file.slice(resolve(here, '../../..').length + 1)}…`);
  await mod.default(report);
}
if (files.length === 0) console.log('No benchmark suites yet (bench/*.bench.ts).');
report.print();
const out = resolve(here, '../../../bench-results.json');
report.write(out);
console.log(`\nwrote ${report.entries.length} entries to bench-results.json`);
