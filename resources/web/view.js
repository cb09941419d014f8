// The frame on screen: the composed image on a bitmaprenderer canvas (the decoded bitmap is
// handed over, no copy, scaled by CSS), the overlay vectors on a second canvas at the device
// pixel ratio, and the gestures: tap a small view, drag (touch and mouse) to look around,
// pinch or wheel to zoom. Positions go to the server in full-frame pixels (480 x 576).

import { drawOverlays } from './overlay.js';

const kFullWidth = 480;
const kFullHeight = 576;
const kSmallSide = 96;
const kTapSlopPx = 8;
const kDragFlushMs = 100;

/** The view under full-frame pixel (x, y) for a frame whose main view is `main` (FrameLayout). */
export function viewAt(x, y, main) {
  if (x < 0 || y < 0 || x >= kFullWidth || y >= kFullHeight) return null;
  if (y < kFullWidth) return main;
  const small = [0, 1, 2, 3, 4, 5].filter((v) => v !== main);
  return small[Math.min(4, Math.floor(x / kSmallSide))];
}

export class FrameView {
  /** actions: {tap(view), drag(zoom, pen, penUp)}. */
  constructor(stage, imageCanvas, overlayCanvas, actions) {
    this.stage = stage;
    this.image = imageCanvas;
    this.overlay = overlayCanvas;
    this.actions = actions;
    this.renderer = imageCanvas.getContext('bitmaprenderer');
    this.mainView = 0;
    this.overlays = null;
    this.frameWidth = kFullWidth;
    this.pointers = new Map();
    this.listen();
    new ResizeObserver(() => this.layout()).observe(stage);
    this.layout();
  }

  /** Fits the 480:576 frame into the stage; the overlay canvas gets device pixels. */
  layout() {
    const box = this.stage.getBoundingClientRect();
    const scale = Math.min(box.width / kFullWidth, box.height / kFullHeight);
    const w = Math.max(1, Math.floor(kFullWidth * scale));
    const h = Math.max(1, Math.floor(kFullHeight * scale));
    for (const c of [this.image, this.overlay]) {
      c.style.width = `${w}px`;
      c.style.height = `${h}px`;
    }
    const dpr = window.devicePixelRatio || 1;
    const ow = Math.round(w * dpr);
    const oh = Math.round(h * dpr);
    if (this.overlay.width !== ow || this.overlay.height !== oh) {
      this.overlay.width = ow;
      this.overlay.height = oh;
      if (this.overlays) drawOverlays(this.overlay, this.overlays, this.frameWidth);
    }
    this.cssWidth = w;
  }

  /** Device pixels across the frame as shown (for choosing the frame size). */
  deviceWidth() { return this.overlay.width; }

  show(frame, bitmap, overlays) {
    if (this.image.width !== bitmap.width) this.image.width = bitmap.width;
    if (this.image.height !== bitmap.height) this.image.height = bitmap.height;
    this.renderer.transferFromImageBitmap(bitmap);
    this.mainView = frame.mainView;
    this.frameWidth = frame.width;
    this.overlays = overlays;
    drawOverlays(this.overlay, overlays, frame.width);
  }

  /** Full-frame pixel of a pointer event. */
  toFrame(event) {
    const r = this.overlay.getBoundingClientRect();
    return [(event.clientX - r.left) / r.width * kFullWidth,
      (event.clientY - r.top) / r.height * kFullHeight];
  }

  listen() {
    const el = this.overlay;
    el.addEventListener('pointerdown', (e) => this.down(e));
    el.addEventListener('pointermove', (e) => this.move(e));
    el.addEventListener('pointerup', (e) => this.up(e));
    el.addEventListener('pointercancel', (e) => this.up(e));
    el.addEventListener('contextmenu', (e) => e.preventDefault());
    el.addEventListener('wheel', (e) => {
      e.preventDefault();
      const steps = Math.max(-3, Math.min(3, Math.round(-e.deltaY / 100) || Math.sign(-e.deltaY)));
      this.actions.drag(true, [[240, 240], [240, 240 - steps * 40]], true);
    }, { passive: false });
  }

  down(e) {
    this.overlay.setPointerCapture(e.pointerId);
    this.pointers.set(e.pointerId, this.toFrame(e));
    if (this.pointers.size === 1) {
      this.gesture = { start: [e.clientX, e.clientY], moved: false, zoom: e.button === 2 ||
        e.shiftKey, points: [this.toFrame(e)], pinch: null };
      this.flushTimer = setInterval(() => this.flush(false), kDragFlushMs);
    } else if (this.pointers.size === 2 && this.gesture) {
      // Pinch: the change in finger distance becomes a vertical zoom drag from the centre.
      this.flush(false);
      this.gesture.pinch = { startDistance: this.distance(), points: [[240, 240]] };
      this.gesture.moved = true;
    }
  }

  distance() {
    const [a, b] = [...this.pointers.values()];
    return Math.hypot(a[0] - b[0], a[1] - b[1]);
  }

  move(e) {
    if (!this.gesture || !this.pointers.has(e.pointerId)) return;
    this.pointers.set(e.pointerId, this.toFrame(e));
    const g = this.gesture;
    if (g.pinch) {
      if (this.pointers.size < 2) return;
      const grow = this.distance() - g.pinch.startDistance;
      g.pinch.points.push([240, 240 - grow]);
      return;
    }
    if (Math.hypot(e.clientX - g.start[0], e.clientY - g.start[1]) > kTapSlopPx) g.moved = true;
    if (g.moved) g.points.push(this.toFrame(e));
  }

  up(e) {
    if (!this.pointers.has(e.pointerId)) return;
    const last = this.toFrame(e);
    this.pointers.delete(e.pointerId);
    const g = this.gesture;
    if (!g || this.pointers.size > 0) return;
    clearInterval(this.flushTimer);
    this.gesture = null;
    if (!g.moved) {
      const view = viewAt(last[0], last[1], this.mainView);
      if (view !== null && view !== this.mainView) this.actions.tap(view);
      return;
    }
    if (!g.pinch) g.points.push(last);
    this.send(g, true);
  }

  flush(penUp) { if (this.gesture && this.gesture.moved) this.send(this.gesture, penUp); }

  /** Sends the positions gathered so far; the next batch starts where this one ended. */
  send(g, penUp) {
    const points = g.pinch ? g.pinch.points : g.points;
    if (points.length >= 2) {
      this.actions.drag(g.pinch ? true : g.zoom, points, penUp);
      points.splice(0, points.length - 1);
    }
  }
}
