// The overlay vectors of a frame (remote/codecs OverlayCodec: version 1, varints, zlib):
// decoded here and drawn crisp on their own canvas at the device pixel ratio.

import { inflate } from './inflate.js';

/** LEB128 and zigzag reader (values kept exact as Numbers up to 2^53). */
class VarintReader {
  constructor(bytes) { this.bytes = bytes; this.at = 0; }
  u8() {
    if (this.at >= this.bytes.length) throw new Error('overlay: truncated');
    return this.bytes[this.at++];
  }
  varint() {
    let value = 0;
    let scale = 1;
    for (let i = 0; i < 10; ++i) {
      const b = this.u8();
      value += (b & 0x7f) * scale;
      if ((b & 0x80) === 0) return value;
      scale *= 128;
    }
    throw new Error('overlay: varint too long');
  }
  svarint() { const n = this.varint(); return n % 2 === 0 ? n / 2 : -(n + 1) / 2; }
  color() { return [this.u8(), this.u8(), this.u8(), this.u8()]; }
  clip() { return { x: this.svarint(), y: this.svarint(), w: this.svarint(), h: this.svarint() }; }
}

const kMaxItems = 65536;

/** The overlay list of a frame's vector bytes: {polylines: [...], markers: [...]}. */
export async function decodeOverlays(bytes) {
  if (!bytes || bytes.length === 0) return { polylines: [], markers: [] };
  const r = new VarintReader(await inflate(bytes));
  if (r.u8() !== 1) throw new Error('overlay: unknown format version');
  const polylines = [];
  const lineCount = r.varint();
  if (lineCount > kMaxItems) throw new Error('overlay: too many polylines');
  for (let i = 0; i < lineCount; ++i) {
    const line = { color: r.color(), width: r.varint() / 8, clip: r.clip(), points: [] };
    const n = r.varint();
    if (n > r.bytes.length) throw new Error('overlay: too many points');
    let x = 0;
    let y = 0;
    for (let k = 0; k < n; ++k) {
      x += r.svarint();
      y += r.svarint();
      line.points.push(x / 8, y / 8);
    }
    polylines.push(line);
  }
  const markers = [];
  const markerCount = r.varint();
  if (markerCount > kMaxItems) throw new Error('overlay: too many markers');
  for (let i = 0; i < markerCount; ++i) {
    const shape = r.u8();
    markers.push({ shape, color: r.color(), clip: r.clip(), x: r.svarint() / 8,
      y: r.svarint() / 8, size: r.varint() / 8 });
  }
  return { polylines, markers };
}

function css([r, g, b, a]) { return `rgba(${r},${g},${b},${a / 255})`; }

function clipTo(ctx, clip, scale) {
  ctx.beginPath();
  ctx.rect(clip.x * scale, clip.y * scale, clip.w * scale, clip.h * scale);
  ctx.clip();
}

function drawPolyline(ctx, line, scale) {
  const p = line.points;
  if (p.length < 4) return;
  ctx.save();
  clipTo(ctx, line.clip, scale);
  ctx.strokeStyle = css(line.color);
  ctx.lineWidth = Math.max(1, line.width * scale);
  ctx.lineCap = 'round';
  ctx.lineJoin = 'round';
  ctx.beginPath();
  ctx.moveTo(p[0] * scale, p[1] * scale);
  for (let i = 2; i < p.length; i += 2) ctx.lineTo(p[i] * scale, p[i + 1] * scale);
  ctx.stroke();
  ctx.restore();
}

function drawMarker(ctx, m, scale) {
  const x = m.x * scale;
  const y = m.y * scale;
  const s = m.size * scale;
  ctx.save();
  clipTo(ctx, m.clip, scale);
  ctx.strokeStyle = css(m.color);
  ctx.fillStyle = css(m.color);
  ctx.lineWidth = Math.max(1, 1.5 * scale);
  ctx.beginPath();
  if (m.shape === 0) {
    ctx.moveTo(x - s, y); ctx.lineTo(x + s, y);
    ctx.moveTo(x, y - s); ctx.lineTo(x, y + s);
    ctx.stroke();
  } else {
    ctx.arc(x, y, s, 0, 2 * Math.PI);
    if (m.shape === 2) ctx.fill(); else ctx.stroke();
  }
  ctx.restore();
}

/** Draws `overlays` (in the pixels of a frame `frameWidth` wide) over the whole canvas. */
export function drawOverlays(canvas, overlays, frameWidth) {
  const ctx = canvas.getContext('2d');
  ctx.clearRect(0, 0, canvas.width, canvas.height);
  const scale = canvas.width / frameWidth;
  for (const line of overlays.polylines) drawPolyline(ctx, line, scale);
  for (const marker of overlays.markers) drawMarker(ctx, marker, scale);
}
