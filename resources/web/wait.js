// Keeps the page busy with immediate tasks (a MessageChannel ping-pong, no timer) from the
// start until the connect frame is on screen, at most kMaxSpins turns. A headless Chromium
// screenshot with a virtual time budget fast-forwards its clock whenever the page is idle
// and no fetch is pending; a WebSocket message is no fetch. Busy, the clock stands still
// while the frame is on its way, and the screenshot shows it.

const kMaxSpins = 2000000;

export class ConnectFrameWait {
  constructor() {
    this.channel = new MessageChannel();
    this.spins = 0;
    this.done = false;
    this.channel.port1.onmessage = () => this.spin();
    this.spin();
  }

  spin() {
    if (this.done || ++this.spins > kMaxSpins) return this.abort();
    this.channel.port2.postMessage(0);
  }

  /** The frame is on screen, or it will not come: the page may idle again. */
  abort() {
    this.done = true;
    this.channel.port1.onmessage = null;
  }
}
