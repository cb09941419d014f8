// The browser viewer in a real headless Chromium against the real wvc-server (the small
// phantom study): load, play 30 frames in order, tap a small view, drag with intermediate
// frames (mouse and touch), the overlay drawn, a wrong token refused, the phone and tablet
// layouts (screenshots), Chromium's own --screenshot with a virtual time budget, and the
// page over https with its channels over wss.

import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { execFile } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { promisify } from 'node:util';

import {
  chromiumPath, intermediateFrameCount, launchBrowser, readPng, smallStudy, startServer,
  stopServer,
} from './WebTestSupport.mjs';

const kCenterline = [0, 220, 255];
const scratch = path.join(process.env.WVC_TEST_TMP || '/tmp', 'web-viewer');
fs.rmSync(scratch, { recursive: true, force: true });
fs.mkdirSync(scratch, { recursive: true });

let server;
let browser;

async function openViewer(url, viewport = { width: 480, height: 900 }) {
  const page = await browser.newPage();
  await page.setViewport(viewport);
  page.on('pageerror', (e) => console.log(`page error: ${e.message}`));
  await page.goto(url);
  return page;
}

async function waitReady(page) {
  await page.waitForFunction(() => document.body.dataset.state === 'ready' &&
    window.wvcViewer.stats.shown >= 1, { timeout: 30000 });
}

async function waitIdle(page, timeout = 60000) {
  await page.waitForFunction(() => window.wvcViewer.idle() &&
    window.wvcViewer.stats.received === window.wvcViewer.stats.shown +
      window.wvcViewer.stats.dropped, { timeout, polling: 50 });
}

const shownFrames = (page) => page.evaluate(() => window.wvcViewer.stats.shownFrames);

/** CSS position of full-frame pixel (x, y) of the frame on screen. */
async function framePoint(page, x, y) {
  const r = await page.evaluate(() => {
    const b = document.getElementById('overlay').getBoundingClientRect();
    return { left: b.left, top: b.top, width: b.width, height: b.height };
  });
  return [r.left + (x / 480) * r.width, r.top + (y / 576) * r.height];
}

/** Pixels of the overlay canvas within 40 of `rgb` in each channel, fully opaque. */
async function overlayPixelsOf(page, rgb) {
  return page.evaluate((c) => {
    const canvas = document.getElementById('overlay');
    const data = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data;
    let n = 0;
    for (let i = 0; i < data.length; i += 4)
      if (data[i + 3] > 200 && Math.abs(data[i] - c[0]) < 40 && Math.abs(data[i + 1] - c[1]) < 40 &&
        Math.abs(data[i + 2] - c[2]) < 40) ++n;
    return n;
  }, rgb);
}

/** Checks the frames of each drag command the page sent: every pen position but p0 has its frames. */
async function checkDragFrames(page, firstSeq) {
  const { drags, frames } = await page.evaluate(() => ({ drags: window.wvcViewer.sentDrags,
    frames: window.wvcViewer.stats.shownFrames }));
  const seqs = Object.keys(drags).map(Number).filter((s) => s >= firstSeq);
  assert.ok(seqs.length >= 1, 'the drag sent no command');
  let total = 0;
  for (const seq of seqs) {
    const mine = frames.filter((f) => f.commandSeq === seq);
    assert.equal(mine.length, intermediateFrameCount(drags[seq]), `frames of drag command ${seq}`);
    for (const f of mine) assert.ok(f.flags & 8, 'a drag frame has its pen position');
    const last = drags[seq][drags[seq].length - 1];
    const end = mine[mine.length - 1];
    assert.deepEqual([Math.round(end.penX), Math.round(end.penY)], last);
    total += mine.length;
  }
  const lastSeq = Math.max(...seqs);
  const final = frames.filter((f) => f.commandSeq === lastSeq).pop();
  assert.ok(final.flags & 1, 'the pen-up frame is a still');
  return total;
}

describe('browser viewer', () => {
  before(async () => {
    server = await startServer(smallStudy());
    browser = await launchBrowser();
  });
  after(async () => {
    if (browser) await browser.close();
    await stopServer(server);
  });

  test('prints the link, serves the page and shows the connect frame', async () => {
    assert.match(server.lines[1], /^web viewer at http:\/\/127\.0\.0\.1:\d+\/#token=[0-9a-f]{32}$/);
    const page = await openViewer(server.webUrl);
    await waitReady(page);
    const frames = await shownFrames(page);
    assert.equal(frames[0].frameIndex, 1);
    assert.equal(frames[0].mainView, 0);
    await page.close();
  });

  test('plays 30 frames in order and draws the overlay crisp', async () => {
    const page = await openViewer(server.webUrl);
    await waitReady(page);
    await page.evaluate(() => window.wvcViewer.play(30));
    await waitIdle(page);
    const frames = await shownFrames(page);
    const played = frames.filter((f) => f.commandSeq > frames[0].commandSeq);
    assert.equal(played.length, 30);
    for (let i = 1; i < frames.length; ++i)
      assert.equal(frames[i].frameIndex, frames[i - 1].frameIndex + 1, 'frames in order, none lost');
    for (let i = 1; i < played.length; ++i)
      assert.ok(played[i].cameraIndex > played[i - 1].cameraIndex, 'forward along the path');
    const dpr = await page.evaluate(() => window.devicePixelRatio);
    const size = await page.evaluate(() => {
      const c = document.getElementById('overlay');
      return { width: c.width, css: c.getBoundingClientRect().width };
    });
    assert.equal(size.width, Math.round(size.css * dpr), 'overlay at the device pixel ratio');
    assert.ok(await overlayPixelsOf(page, kCenterline) > 50, 'centerline pixels in the overlay');
    await page.close();
  });

  test('tapping a small view makes it the main view', async () => {
    const page = await openViewer(server.webUrl);
    await waitReady(page);
    // With the endoscopic view main, the small row is cross, axial, coronal, sagittal, overview.
    const [x, y] = await framePoint(page, 2 * 96 + 48, 480 + 48);
    await page.mouse.click(x, y);
    await page.waitForFunction(() => window.wvcViewer.stats.shownFrames.some((f) => f.mainView === 3),
      { timeout: 30000 });
    const [bx, by] = await framePoint(page, 48, 480 + 48); // the endoscopic view is first now
    await page.mouse.click(bx, by);
    await page.waitForFunction(() => window.wvcViewer.onScreen.mainView === 0, { timeout: 30000 });
    await page.close();
  });

  test('a mouse drag sends its pen positions and shows the intermediate frames', async () => {
    const page = await openViewer(server.webUrl);
    await waitReady(page);
    const firstSeq = await page.evaluate(() => window.wvcViewer.seq + 1);
    const path_ = [[85, 415], [110, 280], [247, 130], [383, 115]]; // the paper's Fig. 7
    const start = await framePoint(page, ...path_[0]);
    await page.mouse.move(...start);
    await page.mouse.down();
    for (const p of path_.slice(1)) {
      const [x, y] = await framePoint(page, ...p);
      await page.mouse.move(x, y, { steps: 4 });
    }
    await page.mouse.up();
    await waitIdle(page);
    assert.ok(await checkDragFrames(page, firstSeq) >= 21, 'at least the frames of Fig. 7');
    await page.close();
  });

  test('a touch drag and a wheel zoom work as the mouse does', async () => {
    const page = await openViewer(server.webUrl, { width: 390, height: 844, deviceScaleFactor: 3,
      isMobile: true, hasTouch: true });
    await waitReady(page);
    const firstSeq = await page.evaluate(() => window.wvcViewer.seq + 1);
    const [x0, y0] = await framePoint(page, 120, 240);
    const [x1, y1] = await framePoint(page, 360, 200);
    await page.touchscreen.touchStart(x0, y0);
    await page.touchscreen.touchMove((x0 + x1) / 2, (y0 + y1) / 2);
    await page.touchscreen.touchMove(x1, y1);
    await page.touchscreen.touchEnd();
    await waitIdle(page);
    assert.ok(await checkDragFrames(page, firstSeq) >= 2);
    const zoomSeq = await page.evaluate(() => window.wvcViewer.seq + 1);
    const [cx, cy] = await framePoint(page, 240, 240);
    await page.mouse.move(cx, cy);
    await page.mouse.wheel({ deltaY: -100 });
    await page.waitForFunction((s) => window.wvcViewer.stats.shownFrames.some(
      (f) => f.commandSeq === s && (f.flags & 1)), { timeout: 30000 }, zoomSeq);
    await page.close();
  });

  test('a wrong token is refused clearly', async () => {
    const page = await openViewer(server.webUrl.replace(/#token=.*/, '#token=not-the-token'));
    await page.waitForFunction(() => document.body.dataset.state === 'refused', { timeout: 30000 });
    const text = await page.$eval('#refusal', (e) => (e.hidden ? '' : e.textContent));
    assert.match(text, /Refused by the server/);
    assert.match(text, /wrong access token \(bad token\)/);
    await page.close();
  });

  test('phone and tablet layouts, portrait and landscape', async () => {
    const images = process.env.WVC_SCREENSHOT_DIR || scratch;
    const sizes = [
      ['phone', { width: 390, height: 844, deviceScaleFactor: 3, isMobile: true, hasTouch: true }],
      ['tablet', { width: 820, height: 1180, deviceScaleFactor: 2, isMobile: true, hasTouch: true }],
    ];
    for (const [name, portrait] of sizes) {
      const page = await openViewer(server.webUrl, portrait);
      await waitReady(page);
      await page.evaluate(() => window.wvcViewer.play(5));
      await waitIdle(page);
      await page.evaluate(() => window.wvcViewer.send({ kind: 12 })); // a full-size still
      await waitIdle(page);
      const box = (id) => page.$eval(id, (e) => {
        const r = e.getBoundingClientRect();
        return { left: r.left, right: r.right, top: r.top, bottom: r.bottom };
      });
      let frame = await box('#overlay');
      let panel = await box('#panel');
      assert.ok(panel.top >= frame.bottom - 1, `${name} portrait: controls below the frame`);
      assert.ok(frame.right <= portrait.width + 1 && frame.bottom <= portrait.height + 1);
      assert.ok(frame.right - frame.left > 0.8 * portrait.width, `${name}: the frame fills the width`);
      await page.screenshot({ path: path.join(images, `web-viewer-${name}.png`) });
      await page.setViewport({ ...portrait, width: portrait.height, height: portrait.width });
      await page.waitForFunction(() => matchMedia('(orientation: landscape)').matches);
      frame = await box('#overlay');
      panel = await box('#panel');
      assert.ok(panel.left >= frame.right - 1, `${name} landscape: controls beside the frame`);
      assert.ok(frame.bottom <= portrait.width + 1, `${name} landscape: the frame fits the height`);
      await page.close();
    }
  });

  test('chromium --headless --screenshot shows the connect frame within 8 s', async () => {
    const shot = path.join(scratch, 'cli-screenshot.png');
    await promisify(execFile)(chromiumPath(), ['--headless', '--no-sandbox', '--disable-gpu',
      `--screenshot=${shot}`, '--window-size=480,900', '--virtual-time-budget=8000',
      `--user-data-dir=${path.join(scratch, 'cli-profile')}`, server.webUrl], { timeout: 60000 });
    const png = readPng(shot);
    let cyan = 0;
    let lit = 0;
    for (let i = 0; i < png.pixels.length; i += png.channels) {
      const [r, g, b] = [png.pixels[i], png.pixels[i + 1], png.pixels[i + 2]];
      if (Math.abs(r - kCenterline[0]) < 40 && Math.abs(g - kCenterline[1]) < 40 &&
        Math.abs(b - kCenterline[2]) < 40) ++cyan;
      if (r + g + b > 120) ++lit;
    }
    assert.ok(cyan > 50, `the centerline overlay in the screenshot (${cyan} pixels)`);
    assert.ok(lit > 0.2 * png.width * png.height, 'the rendered frame fills the screenshot');
  });
});

describe('browser viewer over TLS', () => {
  let tlsServer;
  let tlsBrowser;
  before(async () => {
    const dir = path.join(scratch, 'tls');
    fs.mkdirSync(dir, { recursive: true });
    const [cert, key] = [path.join(dir, 'cert.pem'), path.join(dir, 'key.pem')];
    await promisify(execFile)('openssl', ['req', '-x509', '-newkey', 'rsa:2048', '-nodes',
      '-days', '1', '-subj', '/CN=127.0.0.1', '-addext', 'subjectAltName=IP:127.0.0.1',
      '-keyout', key, '-out', cert]);
    tlsServer = await startServer(smallStudy(), ['--tls-cert', cert, '--tls-key', key]);
    tlsBrowser = await launchBrowser({ acceptInsecureCerts: true }); // the test's own certificate
  });
  after(async () => {
    if (tlsBrowser) await tlsBrowser.close();
    await stopServer(tlsServer);
  });

  test('the page comes over https and its channels over wss', async () => {
    assert.match(tlsServer.lines[1], /^web viewer at https:\/\/127\.0\.0\.1:\d+\/#token=/);
    const page = await tlsBrowser.newPage();
    await page.goto(tlsServer.webUrl);
    await waitReady(page);
    assert.equal(await page.evaluate(() => location.protocol), 'https:');
    assert.match(await page.evaluate(() => window.wvcViewer.connection.render.url), /^wss:\/\//);
    await page.evaluate(() => window.wvcViewer.play(5));
    await waitIdle(page);
    assert.equal((await shownFrames(page)).length, 6);
    await page.close();
  });
});
