// The two channels of the protocol over two WebSockets to the page's own server: the
// rendering channel (Hello -> Welcome, then frames) and the command channel
// (CommandHello -> CommandWelcome, then commands), exactly as the TCP client does.

import {
  MessageType, RefusalReasons, StreamParser, encodeCommand, encodeCommandHello, encodeHello,
  encodeKeepAlive,
} from './protocol.js';

const kKeepAliveMs = 15000;

/** Opens both channels; calls handlers.{welcome, ready, message, refused, lost}. */
export class ViewerConnection {
  constructor(url, hello, handlers) {
    this.url = url;
    this.hello = hello;
    this.handlers = handlers;
    this.ended = false;
    this.render = this.open((m) => this.onRenderMessage(m));
    this.render.onopen = () => this.render.send(encodeHello(hello));
  }

  /** Keep-alives every 15 s from now on (started once the first frame is shown: a page with
   * no timer pending lets a virtual-time screenshot wait for that frame). */
  startKeepAlive() {
    if (!this.keepAlive && !this.ended)
      this.keepAlive = setInterval(() => this.sendBoth(encodeKeepAlive()), kKeepAliveMs);
  }

  open(onMessage) {
    const socket = new WebSocket(this.url);
    socket.binaryType = 'arraybuffer';
    const parser = new StreamParser();
    socket.onmessage = (event) => {
      if (this.ended) return;
      let messages;
      try {
        messages = parser.feed(new Uint8Array(event.data));
      } catch (e) {
        this.end('lost', `the server sent something unreadable: ${e.message}`);
        return;
      }
      for (const m of messages) if (!this.ended) onMessage(m);
    };
    socket.onclose = () => this.end('lost', 'the connection to the server was lost');
    return socket;
  }

  onRenderMessage({ type, body }) {
    if (type === MessageType.Refusal) return this.refused(body);
    if (type === MessageType.Welcome) {
      this.clientId = body.clientId;
      this.handlers.welcome(body);
      this.command = this.open((m) => this.onCommandMessage(m));
      this.command.onopen = () => this.command.send(encodeCommandHello(body.clientId, body.secret));
      return;
    }
    if (type !== MessageType.KeepAlive) this.handlers.message(type, body);
  }

  onCommandMessage({ type, body }) {
    if (type === MessageType.Refusal) return this.refused(body);
    if (type === MessageType.CommandWelcome) this.handlers.ready();
  }

  refused(refusal) {
    const reason = RefusalReasons[refusal.reason] || `reason ${refusal.reason}`;
    this.end('refused', refusal.text, reason);
  }

  sendBoth(bytes) {
    for (const s of [this.render, this.command])
      if (s && s.readyState === WebSocket.OPEN) s.send(bytes);
  }

  /** Sends a Command on the command channel; false when it is not open. */
  send(command) {
    if (this.ended || !this.command || this.command.readyState !== WebSocket.OPEN) return false;
    this.command.send(encodeCommand(command));
    return true;
  }

  end(how, text, reason) {
    if (this.ended) return;
    this.ended = true;
    clearInterval(this.keepAlive);
    for (const s of [this.render, this.command]) if (s) s.close();
    if (how === 'refused') this.handlers.refused(text, reason);
    else if (how === 'lost') this.handlers.lost(text);
  }

  close() { this.end('closed'); }
}
