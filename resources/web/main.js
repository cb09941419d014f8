// The browser viewer: reads the link's fragment (#token=T, optionally &codec=png,
// &quality=Q, &series=N, &pipelined=1), connects to the server that served the page and
// wires the controls. window.wvcViewer is the session, for tests and benches.

import { Codec, FrameFlag, SizeMode } from './protocol.js';
import { ViewerSession } from './session.js';
import { FrameView } from './view.js';
import { ConnectFrameWait } from './wait.js';

const $ = (id) => document.getElementById(id);
const params = new URLSearchParams(location.hash.slice(1));
const socketUrl = `${location.protocol === 'https:' ? 'wss' : 'ws'}://${location.host}/socket`;
// Below this many device pixels across, half frames show all there is to see.
const kHalfEnoughPx = 300;

function refuse(title, text) {
  $('refusal-title').textContent = title;
  $('refusal-text').textContent = text;
  $('refusal').hidden = false;
  $('status').textContent = title;
  document.body.dataset.state = 'refused';
}

function start() {
  const token = params.get('token') || '';
  if (!token) return refuse('No access token', 'This link has no #token=…; open the link the ' +
    'server printed (web viewer at …).');
  let session = null;
  let firstFrameShown = () => {};
  const waiting = new ConnectFrameWait();
  const view = new FrameView($('stage'), $('image'), $('overlay'), {
    tap: (v) => session && session.setMainView(v),
    drag: (zoom, pen, penUp) => session && session.drag(zoom, pen, penUp),
  });
  const sizeChoice = () => {
    const choice = $('size').value;
    if (choice !== 'auto') return SizeMode[choice];
    return view.deviceWidth() <= kHalfEnoughPx ? SizeMode.half : SizeMode.auto;
  };
  let sizeSent = null;
  const updateSize = () => {
    const mode = sizeChoice();
    if (session && session.ready && mode !== sizeSent) {
      session.setFrameSize(mode);
      sizeSent = mode;
    }
  };
  const codec = Codec[params.get('codec') || 'jpeg'] ?? Codec.jpeg;
  session = new ViewerSession({
    url: socketUrl, token, codec, quality: Number(params.get('quality') || 75),
    seriesLength: Number(params.get('series') || $('series').value),
    sizeMode: sizeChoice(), pipelined: params.get('pipelined') === '1',
  }, view, {
    ready: (welcome) => {
      sizeSent = sizeChoice();
      $('series').value = session.seriesLength;
      document.body.dataset.state = 'ready';
      document.title = `wvc viewer — ${welcome.studyName}`;
    },
    frame: (frame) => {
      firstFrameShown();
      document.body.dataset.frames = String(session.stats.shown);
      if (frame.flags & FrameFlag.endOfPath) $('status').dataset.end = '1';
    },
    done: (done) => { $('direction').textContent = done.direction > 0 ? 'Forward' : 'Backward'; },
    playing: (on) => { $('play').textContent = on ? 'Pause' : 'Play'; },
    reading: (r) => {
      $('missed').disabled = false;
      $('coverage').textContent = `coverage ${(100 * r.seen).toFixed(1)} % (forward ` +
        `${(100 * r.forward).toFixed(1)} %, backward ${(100 * r.backward).toFixed(1)} %)`;
    },
    serverError: (text) => { $('status').textContent = `server: ${text}`; },
    refused: (text, reason) => {
      waiting.abort();
      refuse('Refused by the server', `${text} (${reason}). Ask for a new link at the ` +
        'workstation.');
    },
    lost: (text) => {
      waiting.abort();
      refuse('Disconnected', text);
    },
  });
  window.wvcViewer = session;
  $('play').onclick = () => (session.playing ? session.pause() : session.play());
  $('direction').onclick = () => session.setDirection(-session.direction);
  $('flip').onclick = () => session.flip();
  $('missed').onclick = () => session.nextMissed();
  $('bookmark').onclick = () => session.bookmark('');
  $('series').onchange = () => session.setSeriesLength(Number($('series').value) || 5);
  $('size').onchange = updateSize;
  window.addEventListener('resize', updateSize);
  const showFigures = () => {
    if (session.connection.ended) return;
    const f = session.figures();
    $('status').textContent = `${f.fps} fps · ${f.kBPerFrame.toFixed(1)} kB/frame · wait ` +
      `${f.waitMs === null ? '—' : `${Math.round(f.waitMs)} ms`}`;
  };
  // No timer runs before the connect frame is on screen: a headless screenshot with a
  // virtual time budget then waits for the frame instead of spending its budget on timers.
  let figuresTimer = null;
  firstFrameShown = () => {
    waiting.abort();
    if (figuresTimer) return;
    session.connection.startKeepAlive();
    showFigures();
    figuresTimer = setInterval(showFigures, 500);
  };
}

start();
