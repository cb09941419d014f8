// One viewer session: commands, play series (the paper's client, or pipelined), pause with
// rollback, frames decoded in order and shown as soon as they are ready, and the figures of
// the status line. The same behaviour as remote/client's RemoteSession.

import { ViewerConnection } from './connection.js';
import { decodable, decodeImage } from './frames.js';
import { decodeOverlays } from './overlay.js';
import {
  Codec, CommandKind, FeatureReading, FrameFlag, MessageType, SizeMode,
} from './protocol.js';

const kMaxPen = 64;

export class ViewerSession {
  /** options: {url, token, codec, quality, seriesLength, sizeMode, pipelined}; view: show(). */
  constructor(options, view, events) {
    this.options = options;
    this.view = view;
    this.events = events;
    this.seq = 0;
    this.playing = false;
    this.plays = new Map();
    this.dropBeforeSeq = 0;
    this.direction = 1;
    this.seriesLength = options.seriesLength;
    this.lastDone = null;
    this.onScreen = null;
    this.chain = Promise.resolve();
    this.sentDrags = {};
    this.unanswered = new Set(); // commands without their CommandDone yet
    this.stats = { received: 0, shown: 0, dropped: 0, bytes: 0, shownFrames: [], seriesWaitMs: [],
      seriesArrivalMs: [],
      readyAt: 0, lastShownAt: 0 };
    this.connection = new ViewerConnection(options.url, {
      token: options.token, sizeMode: options.sizeMode, codec: options.codec,
      quality: options.quality, mainView: 0, seriesLength: this.seriesLength,
      clientName: `web viewer (${navigator.platform || 'browser'})`.slice(0, 64),
      features: FeatureReading,
    }, {
      welcome: (w) => { this.welcome = w; },
      ready: () => this.onReady(),
      message: (type, body) => this.onMessage(type, body),
      refused: (text, reason) => this.events.refused(text, reason),
      lost: (text) => this.events.lost(text),
    });
  }

  onReady() {
    this.ready = true;
    this.stats.readyAt = performance.now();
    this.send({ kind: CommandKind.Refresh }); // the connect frame
    this.events.ready(this.welcome);
  }

  send(command) {
    command.seq = ++this.seq;
    if (!this.connection.send(command)) return 0;
    if (command.kind !== CommandKind.Goodbye) this.unanswered.add(command.seq);
    return command.seq;
  }

  onMessage(type, body) {
    if (type === MessageType.Frame) return this.onFrame(body);
    if (type === MessageType.CommandDone) return this.onDone(body);
    if (type === MessageType.ErrorReport) return this.events.serverError(body.text);
    if (type === MessageType.ReadingStatus) return this.events.reading(body);
  }

  onFrame(frame) {
    frame.arrivedAt = performance.now();
    ++this.stats.received;
    this.stats.bytes += frame.image.length + frame.vector.length;
    if (frame.commandSeq < this.dropBeforeSeq) { ++this.stats.dropped; return; }
    if (!decodable(frame.codec)) {
      // A server set to a codec the browser cannot decode: ask for JPEG instead.
      if (!this.codecAsked) this.send({ kind: CommandKind.Codec, codec: Codec.jpeg, quality: 75 });
      this.codecAsked = true;
      ++this.stats.dropped;
      return;
    }
    const play = this.plays.get(frame.commandSeq);
    if (play && play.received++ === 0) this.maybeContinuePlaying();
    // Decoding starts now, in parallel; showing keeps the order of arrival.
    const decoded = Promise.all([decodeImage(frame), decodeOverlays(frame.vector)]);
    this.chain = this.chain.then(() => decoded).then(
      ([bitmap, overlays]) => this.show(frame, bitmap, overlays),
      (e) => {
        ++this.stats.dropped;
        this.events.serverError(`frame ${frame.frameIndex}: ${e.message}`);
      });
  }

  show(frame, bitmap, overlays) {
    if (frame.commandSeq < this.dropBeforeSeq) {
      ++this.stats.dropped;
      bitmap.close();
      return;
    }
    this.view.show(frame, bitmap, overlays);
    const now = performance.now();
    this.onScreen = frame;
    ++this.stats.shown;
    this.stats.lastShownAt = now;
    this.stats.shownFrames.push({ frameIndex: frame.frameIndex, commandSeq: frame.commandSeq,
      mainView: frame.mainView, flags: frame.flags, cameraIndex: frame.cameraIndex,
      penX: frame.penX, penY: frame.penY, width: frame.width,
      bytes: frame.image.length + frame.vector.length, arrivedAt: frame.arrivedAt, at: now,
      serverMs: frame.renderMs + frame.composeMs + frame.encodeMs });
    if (this.stats.shownFrames.length > 4096) this.stats.shownFrames.shift();
    const play = this.plays.get(frame.commandSeq);
    if (play) {
      ++play.shown;
      if (!play.waitRecorded) {
        play.waitRecorded = true;
        this.stats.seriesWaitMs.push(now - play.sentAt);
        this.stats.seriesArrivalMs.push(frame.arrivedAt - play.sentAt);
      }
    }
    this.events.frame(frame);
    this.maybeContinuePlaying();
  }

  onDone(done) {
    this.unanswered.delete(done.seq);
    this.lastDone = done;
    this.direction = done.direction;
    const play = this.plays.get(done.seq);
    if (play) {
      play.done = true;
      play.sent = done.framesSent;
      this.playRequested -= play.requested - play.sent;
      if (done.status !== 0) this.playing = false;
    }
    this.events.done(done);
    this.maybeContinuePlaying();
  }

  /** Plays `maxFrames` frames (-1: until paused or the end of the path). */
  play(maxFrames = -1) {
    if (!this.ready || this.playing) return;
    this.playing = true;
    this.playBudget = maxFrames;
    this.playRequested = 0;
    this.requestSeries();
    this.events.playing(true);
  }

  requestSeries() {
    let n = this.seriesLength;
    if (this.playBudget >= 0) n = Math.min(n, this.playBudget - this.playRequested);
    if (n <= 0 || (this.lastDone && this.lastDone.atEnd)) {
      this.playing = false;
      this.events.playing(false);
      return;
    }
    const sentAt = performance.now();
    const seq = this.send({ kind: CommandKind.Play, direction: 0, seriesLength: n });
    if (!seq) return;
    this.playRequested += n;
    this.plays.set(seq, { requested: n, sent: n, received: 0, shown: 0, done: false, sentAt,
      waitRecorded: false });
  }

  maybeContinuePlaying() {
    for (const [seq, p] of this.plays) if (p.done && p.shown >= p.sent) this.plays.delete(seq);
    if (!this.playing) return;
    const first = this.plays.values().next().value;
    const pipelinedReady = this.options.pipelined && this.plays.size === 1 &&
      (first.done || first.received > 0);
    if (this.plays.size === 0 || pipelinedReady) this.requestSeries();
  }

  pause() {
    const wasPlaying = this.playing;
    this.playing = false;
    this.plays.clear();
    if (this.onScreen) {
      const seq = this.send({ kind: CommandKind.Pause, frameIndex: this.onScreen.frameIndex });
      if (seq) this.dropBeforeSeq = seq; // frames of earlier commands still coming are stale
    }
    if (wasPlaying) this.events.playing(false);
  }

  setDirection(direction) {
    this.direction = direction < 0 ? -1 : 1;
    this.send({ kind: CommandKind.Direction, direction: this.direction });
    if (this.lastDone) this.lastDone.atEnd = false; // the other way may have room
  }

  flip() { this.send({ kind: CommandKind.Flip }); }
  setMainView(view) { this.send({ kind: CommandKind.MainView, mainView: view }); }
  nextMissed() { this.send({ kind: CommandKind.NextMissed }); }
  setFrameSize(mode) { this.send({ kind: CommandKind.FrameSize, sizeMode: mode }); }

  setSeriesLength(length) {
    this.seriesLength = Math.max(1, Math.min(64, Math.round(length)));
    this.send({ kind: CommandKind.SeriesLength, seriesLength: this.seriesLength });
  }

  bookmark(note) {
    if (!this.onScreen) return;
    this.send({ kind: CommandKind.Bookmark, frameIndex: this.onScreen.frameIndex, note });
  }

  /** A drag in full-frame pixels (2..64 positions), rotating or zooming. */
  drag(zoom, pen, penUp) {
    const positions = pen.slice(-kMaxPen).map(([x, y]) => [Math.round(x), Math.round(y)]);
    if (positions.length < 2) return 0;
    const seq = this.send({ kind: zoom ? CommandKind.ZoomDrag : CommandKind.RotateDrag,
      pen: positions, penUp });
    if (seq) this.sentDrags[seq] = positions;
    return seq;
  }

  /** Frames per second, kB per frame and the last series' wait, over the last second. */
  figures() {
    const now = performance.now();
    const recent = this.stats.shownFrames.filter((f) => now - f.at <= 1000);
    const last = this.stats.shownFrames.slice(-10);
    const bytes = last.reduce((sum, f) => sum + f.bytes, 0);
    const waits = this.stats.seriesWaitMs;
    return { fps: recent.length, kBPerFrame: last.length ? bytes / last.length / 1024 : 0,
      waitMs: waits.length ? waits[waits.length - 1] : null };
  }

  /** What a bench compares with the Qt client's --stats (the same definitions). */
  summary() {
    const s = this.stats;
    const elapsedS = (s.lastShownAt - s.readyAt) / 1000;
    const waits = [...s.seriesWaitMs].sort((a, b) => a - b);
    return { framesShown: s.shown, framesReceived: s.received, elapsedS,
      fps: elapsedS > 0 ? s.shown / elapsedS : 0, seriesWaitMs: s.seriesWaitMs,
      medianWaitMs: waits.length ? waits[Math.floor(waits.length / 2)] : null,
      frameIndices: s.shownFrames.map((f) => f.frameIndex) };
  }

  /** No play running, every command answered, every frame that came shown (or dropped). */
  idle() {
    const s = this.stats;
    return !this.playing && this.plays.size === 0 && this.unanswered.size === 0 &&
      s.received === s.shown + s.dropped;
  }
}

export { SizeMode };
