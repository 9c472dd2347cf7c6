// tmp: default tips of the corpus's loaded robots with the page's urdf.js (new rule) vs the recorded ones
import fs from 'node:fs';
import { startHarness } from './lib/harness.mjs';
const { base, browser, finish } = await startHarness();
const rows = JSON.parse(fs.readFileSync('/tmp/farcheck/results.json', 'utf8')).results.filter((r) => r.status === 'loaded' && r.leaves > 1);
const page = await browser.newPage();
await page.goto(base + 'index.html');
await page.waitForSelector('body[data-ready=true]');
const out = [];
for (const r of rows) {
  const text = fs.readFileSync('/tmp/urdfcheck/' + r.path, 'utf8');
  const got = await page.evaluate(async (text) => {
    const { urdfOutline, defaultTip } = await import('./js/urdf.js');
    const o = urdfOutline(text);
    if (!o) return null;
    const t = defaultTip(o);
    const n = o.links.find((l) => l.name === t.name)?.movable;
    return { ...t, movable: n };
  }, text);
  if (!got || got.name !== r.tip) out.push(`${r.path.split('/').slice(-2).join('/')}: ${r.tip} (${r.dof}) -> ${got?.name} (${got?.movable}, ${got?.rule})`);
}
console.log(`${rows.length} trees, ${out.length} changed`);
console.log(out.join('\n'));
await finish();
