// Shared by the browser tests and `wvc-bench web`: the real wvc-server with a web port, a
// headless Chromium driven by puppeteer-core, and a small PNG reader for screenshots.

import { spawn } from 'node:child_process';
import { createRequire } from 'node:module';
import fs from 'node:fs';
import path from 'node:path';
import readline from 'node:readline';
import zlib from 'node:zlib';

/** puppeteer-core from the folder scripts/web-test-deps.sh installed it into. */
export function loadPuppeteer() {
  const folder = process.env.WVC_WEB_NODE;
  if (!folder) throw new Error('WVC_WEB_NODE (the folder holding node_modules/puppeteer-core) is not set');
  return createRequire(path.join(folder, 'package.json'))('puppeteer-core');
}

export function chromiumPath() { return process.env.WVC_CHROMIUM || '/usr/bin/chromium'; }

/**
 * Flags for a headless Chromium that paces by frames, not by a display's vsync, and costs the
 * server's renderer little CPU on a small machine: software raster without a GPU process, and
 * one process in all (--single-process: no hop between renderer, network service and
 * compositor per frame; it took 40 % less CPU per frame here than the default processes).
 */
export const chromiumFlags = [
  '--no-sandbox', '--disable-dev-shm-usage', '--disable-gpu', '--disable-gpu-vsync',
  '--disable-frame-rate-limit', '--single-process',
  '--disable-background-timer-throttling', '--disable-renderer-backgrounding',
  '--disable-backgrounding-occluded-windows', '--renderer-process-limit=1', '--no-first-run',
  '--disable-extensions', '--disable-component-update', '--disable-default-apps',
  '--disable-features=Translate,MediaRouter,OptimizationHints',
];

/** A Chromium with chromiumFlags (and WVC_CHROMIUM_EXTRA's, space-separated, for trying others). */
export async function launchBrowser(options = {}) {
  const puppeteer = loadPuppeteer();
  const extra = (process.env.WVC_CHROMIUM_EXTRA || '').split(' ').filter(Boolean);
  return puppeteer.launch({ executablePath: chromiumPath(), headless: true,
    args: [...chromiumFlags, ...extra], ...options,
    protocolTimeout: 60000 });
}

/** Starts `wvc-server STUDY --web-port 0 ...`; resolves {process, port, webUrl, token, log()}. */
export function startServer(study, extraArgs = []) {
  const program = path.join(process.env.WVC_BIN_DIR, 'wvc-server');
  const child = spawn(program, [study, '--port', '0', '--web-port', '0', ...extraArgs],
    { stdio: ['ignore', 'pipe', 'pipe'] });
  let log = '';
  child.stderr.on('data', (d) => { log += d; });
  const lines = readline.createInterface({ input: child.stdout });
  return new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`no ready lines within 60 s:\n${log}`)), 60000);
    const got = [];
    lines.on('line', (line) => {
      got.push(line);
      if (got.length < 2) return;
      clearTimeout(timer);
      const ready = /^listening on (\S+):(\d+) token (\S+)$/.exec(got[0]);
      const web = /^web viewer at (https?):\/\/(\S+):(\d+)\/#token=(\S+)$/.exec(got[1]);
      if (!ready || !web) return reject(new Error(`unexpected lines: ${got.join(' | ')}`));
      resolve({ process: child, address: ready[1], port: Number(ready[2]), token: ready[3],
        webUrl: got[1].slice('web viewer at '.length), webPort: Number(web[3]),
        log: () => log, lines: got });
    });
    child.on('exit', (code) => reject(new Error(`wvc-server exited ${code}:\n${log}`)));
  });
}

export async function stopServer(server) {
  if (!server || server.process.exitCode !== null) return;
  const exited = new Promise((r) => server.process.once('exit', r));
  server.process.kill('SIGTERM');
  const timer = setTimeout(() => server.process.kill('SIGKILL'), 10000);
  await exited;
  clearTimeout(timer);
}

/** The prepared small phantom study of the ctest fixture small_study. */
export function smallStudy() {
  const dir = path.join(path.dirname(process.env.WVC_BIN_DIR), 'test-data', 'small-study');
  if (!fs.existsSync(path.join(dir, 'study.json'))) throw new Error(`no study in ${dir}`);
  return dir;
}

/** Decodes an 8-bit RGB or RGBA, non-interlaced PNG: {width, height, channels, pixels}. */
export function readPng(file) {
  const bytes = fs.readFileSync(file);
  let at = 8;
  let width = 0, height = 0, colorType = 0;
  const idat = [];
  while (at < bytes.length) {
    const length = bytes.readUInt32BE(at);
    const type = bytes.toString('ascii', at + 4, at + 8);
    const data = bytes.subarray(at + 8, at + 8 + length);
    if (type === 'IHDR') {
      width = data.readUInt32BE(0); height = data.readUInt32BE(4);
      if (data[8] !== 8 || data[12] !== 0) throw new Error('only 8-bit non-interlaced PNGs');
      colorType = data[9];
    } else if (type === 'IDAT') idat.push(data);
    at += 12 + length;
  }
  const channels = colorType === 6 ? 4 : colorType === 2 ? 3 : 0;
  if (!channels) throw new Error(`PNG colour type ${colorType}`);
  const raw = zlib.inflateSync(Buffer.concat(idat));
  const stride = width * channels;
  const pixels = Buffer.alloc(height * stride);
  for (let y = 0; y < height; ++y) {
    const filter = raw[y * (stride + 1)];
    const line = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    for (let x = 0; x < stride; ++x) {
      const a = x >= channels ? pixels[y * stride + x - channels] : 0;
      const b = y > 0 ? pixels[(y - 1) * stride + x] : 0;
      const c = x >= channels && y > 0 ? pixels[(y - 1) * stride + x - channels] : 0;
      let v = line[x];
      if (filter === 1) v += a;
      else if (filter === 2) v += b;
      else if (filter === 3) v += (a + b) >> 1;
      else if (filter === 4) {
        const p = a + b - c;
        const pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
        v += pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      }
      pixels[y * stride + x] = v & 0xff;
    }
  }
  return { width, height, channels, pixels };
}

/** The frames of intermediate-frame drags (docs/PROTOCOL.md, Eq. 1-2) for pen p0..pm. */
export function intermediateFrameCount(pen) {
  let n = 0;
  for (let i = 1; i < pen.length; ++i) {
    const d = Math.max(Math.abs(pen[i][0] - pen[i - 1][0]), Math.abs(pen[i][1] - pen[i - 1][1]));
    n += Math.max(1, d > 0 ? Math.floor(Math.log2(d)) : 1);
  }
  return n;
}
