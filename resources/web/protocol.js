// The wvc protocol (docs/PROTOCOL.md) in the browser: the 12-byte header, the messages a
// viewer sends and those it receives. Each WebSocket message from the server holds whole
// protocol messages; StreamParser also takes them split or joined.

export const MessageType = {
  Hello: 1, Welcome: 2, Refusal: 3, CommandHello: 4, CommandWelcome: 5, Command: 6,
  Frame: 7, CommandDone: 8, ErrorReport: 9, KeepAlive: 10, ReadingStatus: 11,
};
export const CommandKind = {
  Play: 1, Pause: 2, Step: 3, Direction: 4, Flip: 5, MainView: 6, RotateDrag: 7, ZoomDrag: 8,
  FrameSize: 9, SeriesLength: 10, Codec: 11, Refresh: 12, Goodbye: 13, NextMissed: 14,
  Bookmark: 15,
};
export const Codec = { raw: 0, zlib: 1, png: 2, jpeg: 3 };
export const SizeMode = { full: 0, half: 1, auto: 2 };
export const FrameFlag = { still: 1, lastOfCommand: 2, endOfPath: 4, hasPen: 8 };
export const FeatureReading = 1;
export const RefusalReasons = {
  1: 'bad token', 2: 'version mismatch', 3: 'bad hello', 4: 'unknown client',
  5: 'protocol violation', 6: 'timeout', 7: 'flood', 8: 'server full', 9: 'shutting down',
};
const kHeader = 12;
const kMaxPayload = 4 * 1024 * 1024 + 4096;
const encoder = new TextEncoder();
const decoder = new TextDecoder();

/** Little-endian writer of one message payload. */
class Writer {
  constructor() { this.bytes = []; }
  u8(v) { this.bytes.push(v & 0xff); }
  i8(v) { this.u8(v < 0 ? v + 256 : v); }
  u16(v) { this.u8(v); this.u8(v >>> 8); }
  i16(v) { this.u16(v < 0 ? v + 65536 : v); }
  u32(v) { this.u16(v & 0xffff); this.u16(v >>> 16); }
  i32(v) { this.u32(v >>> 0); }
  raw(array) { for (const b of array) this.u8(b); }
  string(text) { const b = encoder.encode(text); this.u16(b.length); this.raw(b); }
}

function message(type, writer) {
  const payload = writer.bytes;
  const out = new Uint8Array(kHeader + payload.length);
  const view = new DataView(out.buffer);
  out.set([0x57, 0x56, 0x43, 0x50]);
  view.setUint16(4, 1, true);
  view.setUint16(6, type, true);
  view.setUint32(8, payload.length, true);
  out.set(payload, kHeader);
  return out;
}

export function encodeHello(h) {
  const w = new Writer();
  w.u16(1);
  w.string(h.token);
  w.u8(h.sizeMode); w.u8(h.codec); w.u8(h.quality); w.u8(h.mainView); w.u16(h.seriesLength);
  w.string(h.clientName);
  w.u8(h.features);
  return message(MessageType.Hello, w);
}

export function encodeCommandHello(clientId, secret) {
  const w = new Writer();
  w.u32(clientId);
  w.raw(secret);
  return message(MessageType.CommandHello, w);
}

export function encodeKeepAlive() { return message(MessageType.KeepAlive, new Writer()); }

/** A Command: {kind, seq, ...fields of its kind} (docs/PROTOCOL.md, Command). */
export function encodeCommand(c) {
  const w = new Writer();
  w.u8(c.kind);
  w.u32(c.seq);
  switch (c.kind) {
    case CommandKind.Play: w.i8(c.direction || 0); w.u16(c.seriesLength || 0); break;
    case CommandKind.Pause: w.u32(c.frameIndex); break;
    case CommandKind.Step: w.i32(c.cameraIndex); break;
    case CommandKind.Direction: w.i8(c.direction); break;
    case CommandKind.MainView: w.u8(c.mainView); break;
    case CommandKind.RotateDrag:
    case CommandKind.ZoomDrag:
      w.u8(c.penUp ? 1 : 0);
      w.u16(c.pen.length);
      for (const [x, y] of c.pen) { w.i16(x); w.i16(y); }
      break;
    case CommandKind.FrameSize: w.u8(c.sizeMode); break;
    case CommandKind.SeriesLength: w.u16(c.seriesLength); break;
    case CommandKind.Codec: w.u8(c.codec); w.u8(c.quality); break;
    case CommandKind.Bookmark: w.u32(c.frameIndex); w.string(c.note || ''); break;
    default: break;
  }
  return message(MessageType.Command, w);
}

/** Little-endian reader over one payload; throws on a short payload. */
class Reader {
  constructor(bytes) {
    this.bytes = bytes;
    this.view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    this.at = 0;
  }
  need(n) { if (this.at + n > this.bytes.length) throw new Error('truncated payload'); }
  u8() { this.need(1); return this.view.getUint8(this.at++); }
  i8() { this.need(1); return this.view.getInt8(this.at++); }
  u16() { this.need(2); const v = this.view.getUint16(this.at, true); this.at += 2; return v; }
  u32() { this.need(4); const v = this.view.getUint32(this.at, true); this.at += 4; return v; }
  i32() { this.need(4); const v = this.view.getInt32(this.at, true); this.at += 4; return v; }
  f32() { this.need(4); const v = this.view.getFloat32(this.at, true); this.at += 4; return v; }
  take(n) { this.need(n); const b = this.bytes.subarray(this.at, this.at + n); this.at += n; return b; }
  string() { return decoder.decode(this.take(this.u16())); }
}

function decodeFrame(r) {
  const f = {
    frameIndex: r.u32(), stateId: r.u32(), commandSeq: r.u32(), seriesId: r.u32(),
    seriesPos: r.u16(), seriesCount: r.u16(), flags: r.u8(), mainView: r.u8(),
    frameSize: r.u8(), codec: r.u8(), quality: r.u8(), width: r.u16(), height: r.u16(),
    cameraIndex: r.i32(), direction: r.i8(), flipped: r.u8() !== 0, penX: r.f32(),
    penY: r.f32(), renderMs: r.f32(), composeMs: r.f32(), encodeMs: r.f32(),
  };
  f.image = r.take(r.u32());
  f.vector = r.take(r.u32());
  return f;
}

function decodeDone(r) {
  return {
    seq: r.u32(), kind: r.u8(), status: r.u8(), framesSent: r.u32(), lastFrameIndex: r.u32(),
    cameraIndex: r.i32(), direction: r.i8(), flipped: r.u8() !== 0, atEnd: r.u8() !== 0,
    mainView: r.u8(), sizeMode: r.u8(), codec: r.u8(), quality: r.u8(), seriesLength: r.u16(),
  };
}

function decodePayload(type, r) {
  switch (type) {
    case MessageType.Welcome: {
      const w = { clientId: r.u32(), secret: r.take(16).slice(), cameraCount: r.u32(),
        cameraIndex: r.i32(), studyName: r.string() };
      w.dims = [r.i32(), r.i32(), r.i32()];
      w.spacingMm = [r.f32(), r.f32(), r.f32()];
      w.centerlineLengthMm = r.f32();
      w.serverName = r.string();
      return w;
    }
    case MessageType.Refusal: return { reason: r.u16(), text: r.string() };
    case MessageType.CommandWelcome: return { clientId: r.u32() };
    case MessageType.Frame: return decodeFrame(r);
    case MessageType.CommandDone: return decodeDone(r);
    case MessageType.ErrorReport: return { code: r.u16(), seq: r.u32(), text: r.string() };
    case MessageType.KeepAlive: return {};
    case MessageType.ReadingStatus: return { seen: r.f32(), forward: r.f32(), backward: r.f32() };
    default: throw new Error(`unexpected message type ${type}`);
  }
}

/** Splits the server's byte stream into messages: feed(bytes) returns [{type, body}]. */
export class StreamParser {
  constructor() { this.pending = null; }

  feed(chunk) {
    let bytes = chunk;
    if (this.pending) {
      bytes = new Uint8Array(this.pending.length + chunk.length);
      bytes.set(this.pending);
      bytes.set(chunk, this.pending.length);
      this.pending = null;
    }
    const out = [];
    let at = 0;
    while (bytes.length - at >= kHeader) {
      const view = new DataView(bytes.buffer, bytes.byteOffset + at, kHeader);
      if (view.getUint32(0, false) !== 0x57564350 || view.getUint16(4, true) !== 1)
        throw new Error('not a wvc message (bad magic or version)');
      const type = view.getUint16(6, true);
      const length = view.getUint32(8, true);
      if (length > kMaxPayload) throw new Error(`message of ${length} bytes`);
      if (bytes.length - at - kHeader < length) break;
      const payload = bytes.subarray(at + kHeader, at + kHeader + length);
      const reader = new Reader(payload);
      const body = decodePayload(type, reader);
      if (reader.at !== payload.length) throw new Error('trailing bytes in a message');
      out.push({ type, body });
      at += kHeader + length;
    }
    if (at < bytes.length) this.pending = bytes.slice(at);
    return out;
  }
}
