// Copies the browser builds of the npm dependencies into web/vendor/, so the
// server serves them from / and no page needs a network beyond it.
// Run after `npm ci` (the CMake target wecopt_web does both).
import { copyFileSync, mkdirSync, existsSync, readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const web = join(dirname(fileURLToPath(import.meta.url)), '..');
const vendor = join(web, 'vendor');
const files = [
  ['echarts/dist/echarts.esm.min.js', 'echarts.esm.min.js'],
  ['echarts/LICENSE', 'echarts.LICENSE.txt'],
];

mkdirSync(vendor, { recursive: true });
for (const [from, to] of files) {
  const source = join(web, 'node_modules', from);
  if (!existsSync(source)) {
    console.error(`vendor: ${source} is missing: run \`npm ci\` in web/ first`);
    process.exit(1);
  }
  copyFileSync(source, join(vendor, to));
}
const version = JSON.parse(readFileSync(join(web, 'node_modules/echarts/package.json'), 'utf8')).version;
console.log(`vendor: echarts ${version} copied to web/vendor/`);
