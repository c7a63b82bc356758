// Opens an otg report (index.html) in headless Chromium and checks that it renders: the page
// loads, every image (the tree SVGs) loads with a non-zero size, the console shows no error and
// no request fails. Usage: node check_report.mjs REPORT_DIR CHROMIUM [PLAYWRIGHT_CORE_DIR]
import { createRequire } from 'node:module';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const [dir, chromium, moduleDir] = process.argv.slice(2);
if (!dir || !chromium) {
  console.error('usage: node check_report.mjs REPORT_DIR CHROMIUM [PLAYWRIGHT_CORE_DIR]');
  process.exit(2);
}
const require = createRequire(path.resolve(moduleDir || process.cwd(), 'noop.js'));
const { chromium: launcher } = require('playwright-core');

const browser = await launcher.launch({
  executablePath: chromium,
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
         '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});
const problems = [];
try {
  const page = await browser.newPage();
  page.on('console', (m) => { if (m.type() === 'error') problems.push('console error: ' + m.text()); });
  page.on('pageerror', (e) => problems.push('page error: ' + e.message));
  page.on('requestfailed', (r) => problems.push('request failed: ' + r.url()));
  const url = pathToFileURL(path.resolve(dir, 'index.html')).href;
  const response = await page.goto(url, { waitUntil: 'load' });
  if (!response || !response.ok()) problems.push('cannot open ' + url);
  const images = await page.$$eval('img', (imgs) => imgs.map((i) => ({
    src: i.getAttribute('src'), ok: i.complete && i.naturalWidth > 0 && i.naturalHeight > 0 })));
  if (images.length === 0) problems.push('the report shows no tree drawing');
  for (const i of images) if (!i.ok) problems.push('image did not load: ' + i.src);
  const title = await page.title();
  if (!title.startsWith('otg verification')) problems.push('unexpected title: ' + title);
  console.log(`report ${url}: ${images.length} images, title "${title}"`);
} finally {
  await browser.close();
}
for (const p of problems) console.error(p);
process.exit(problems.length ? 1 : 0);
