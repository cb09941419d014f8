// `wvc-bench web`'s browser side: one headless Chromium (the tests' flags) opens the viewer
// link, waits for the connect frame, plays FRAMES frames as the page's Play does and writes
// the session's summary (the figures the Qt client's --stats has, the same definitions) to
// OUT.json. Usage: node WebBenchBrowser.mjs URL FRAMES OUT.json
import fs from 'node:fs';

import { launchBrowser } from '../tests/web/WebTestSupport.mjs';

const [url, framesText, out] = process.argv.slice(2);
const frames = Number(framesText);
if (!url || !(frames > 0) || !out) {
  console.error('usage: node WebBenchBrowser.mjs URL FRAMES OUT.json');
  process.exit(2);
}
const browser = await launchBrowser();
try {
  const page = await browser.newPage();
  await page.setViewport({ width: 480, height: 900, deviceScaleFactor: 1 });
  await page.goto(url);
  await page.waitForFunction(() => document.body.dataset.state === 'refused' ||
    (window.wvcViewer && window.wvcViewer.stats.shown >= 1), { timeout: 60000 });
  if (await page.evaluate(() => document.body.dataset.state === 'refused'))
    throw new Error(await page.$eval('#refusal', (e) => e.textContent));
  await page.evaluate((n) => window.wvcViewer.play(n), frames);
  await page.waitForFunction(() => window.wvcViewer.idle(), { timeout: 300000, polling: 500 });
  const summary = await page.evaluate(() => window.wvcViewer.summary());
  summary.userAgent = await browser.userAgent();
  fs.writeFileSync(out, `${JSON.stringify(summary)}\n`);
} finally {
  await browser.close();
}
