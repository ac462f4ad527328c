// klopfdog web: what the participant's and the watch page share: the page's token, the
// socket with its reconnection, the two live views fed from binary frames, the dog's body
// drawn as a side view, and the readout of a state message (the protocol: docs/web.md).
'use strict';

const KD = (() => {
  const params = new URLSearchParams(location.search);
  const token = params.get('k') || '';

  // Every request and socket carries the page's own token: the server checks each one.
  function url(path, extra) {
    const query = new URLSearchParams({ k: token });
    for (const [key, value] of Object.entries(extra || {})) query.set(key, value);
    return path + '?' + query.toString();
  }

  function socketUrl(path, extra) {
    const scheme = location.protocol === 'https:' ? 'wss://' : 'ws://';
    return scheme + location.host + url(path, extra);
  }

  // A view shows the latest JPEG of its kind; the previous object URL is revoked so a
  // long session does not keep every frame it was shown.
  function frameView(img) {
    let current = null;
    return (bytes) => {
      const next = URL.createObjectURL(new Blob([bytes], { type: 'image/jpeg' }));
      img.src = next;
      if (current) URL.revokeObjectURL(current);
      current = next;
    };
  }

  // Frames: byte 0 says which view (1 the nose camera, 2 the third-person view), JPEG follows.
  function frameRouter(views) {
    return (buffer) => {
      const bytes = new Uint8Array(buffer);
      if (bytes.length < 2) return;
      const show = views[bytes[0]];
      if (show) show(bytes.subarray(1));
    };
  }

  const kRetryMs = 2000;
  const kRetryForMs = 60000;

  // One socket at a time, opened again every 2 s for a minute after it drops (the server
  // keeps the session that long). A socket the server refused with an error is not retried.
  function connect(path, extra, handlers) {
    let socket = null;
    let lostAt = 0;
    let refused = false;
    function status(text, bad) {
      if (handlers.status) handlers.status(text, bad);
    }
    function open() {
      socket = new WebSocket(socketUrl(path, extra));
      socket.binaryType = 'arraybuffer';
      socket.onopen = () => {
        lostAt = 0;
        status('connected', false);
        if (handlers.open) handlers.open();
      };
      socket.onmessage = (event) => receive(event.data);
      socket.onclose = closed;
    }
    function receive(data) {
      if (typeof data !== 'string') {
        if (handlers.frame) handlers.frame(data);
        return;
      }
      let message;
      try {
        message = JSON.parse(data);
      } catch (e) {
        return;
      }
      if (message.t === 'state' && handlers.state) handlers.state(message);
      if (message.t === 'error') {
        refused = true;
        status(message.reason || 'the server closed the connection', true);
      }
    }
    function closed() {
      if (handlers.lost) handlers.lost();
      if (refused) return;
      const now = Date.now();
      if (!lostAt) lostAt = now;
      if (now - lostAt > kRetryForMs) {
        status('connection lost: reload the page to try again', true);
        return;
      }
      status('reconnecting…', true);
      setTimeout(open, kRetryMs);
    }
    open();
    return {
      send(message) {
        if (socket && socket.readyState === WebSocket.OPEN) socket.send(JSON.stringify(message));
      },
    };
  }

  const kSvg = 'http://www.w3.org/2000/svg';

  function shape(parent, tag, attributes) {
    const element = document.createElementNS(kSvg, tag);
    for (const [key, value] of Object.entries(attributes)) element.setAttribute(key, value);
    parent.appendChild(element);
    return element;
  }

  // The touchable parts, facing right: name on the wire, label, and the drawn shape.
  const kParts = [
    { name: 'back_rear', label: 'rear', tag: 'rect', at: { x: 108, y: 84, width: 48, height: 20, rx: 8 } },
    { name: 'back_middle', label: 'middle', tag: 'rect', at: { x: 166, y: 80, width: 48, height: 20, rx: 8 } },
    { name: 'back_front', label: 'front', tag: 'rect', at: { x: 224, y: 84, width: 48, height: 20, rx: 8 } },
    { name: 'head', label: 'head', tag: 'circle', at: { cx: 318, cy: 72, r: 34 } },
    { name: 'chin', label: 'chin', tag: 'ellipse', at: { cx: 334, cy: 118, rx: 26, ry: 11 } },
    { name: 'chest', label: 'chest', tag: 'ellipse', at: { cx: 292, cy: 158, rx: 20, ry: 30 } },
  ];
  const kLabelAt = {
    back_rear: [132, 76], back_middle: [190, 72], back_front: [248, 76],
    head: [374, 46], chin: [334, 143], chest: [292, 200],
  };

  function drawBody(svg) {
    shape(svg, 'path', { class: 'body', d: 'M70 110 Q50 80 38 72', fill: 'none' });
    for (const x of [95, 130, 245, 275]) shape(svg, 'rect', { class: 'body', x, y: 150, width: 20, height: 80, rx: 7 });
    shape(svg, 'ellipse', { class: 'body', cx: 190, cy: 135, rx: 125, ry: 45 });
    shape(svg, 'path', { class: 'body', d: 'M292 42 L300 12 L312 40 Z' });
  }

  // The dog's side view with one group per part (id "touch-NAME"); returns name -> group.
  function drawDog(svg) {
    svg.setAttribute('viewBox', '0 0 400 260');
    drawBody(svg);
    const parts = {};
    for (const part of kParts) {
      const group = shape(svg, 'g', { id: 'touch-' + part.name, class: 'part', 'data-part': part.name });
      shape(group, part.tag, part.at);
      const [x, y] = kLabelAt[part.name];
      const label = shape(svg, 'text', { class: 'label', x, y, 'text-anchor': 'middle' });
      label.textContent = part.label;
      parts[part.name] = group;
    }
    shape(svg, 'circle', { cx: 330, cy: 64, r: 4, fill: '#222', 'pointer-events': 'none' });
    shape(svg, 'circle', { cx: 350, cy: 84, r: 5, fill: '#333', 'pointer-events': 'none' });
    return parts;
  }

  // The parts the server says are held are drawn held, whatever this page believes.
  function showHeld(parts, held) {
    for (const [name, group] of Object.entries(parts)) group.classList.toggle('held', !!(held && held[name]));
  }

  function heldText(held) {
    const names = Object.keys(held || {}).filter((name) => held[name]);
    return names.length ? names.join(', ').replace(/_/g, ' ') : 'nothing';
  }

  function text(id, value) {
    const element = document.getElementById(id);
    if (element && element.textContent !== value) element.textContent = value;
  }

  // The readout both pages show from a state message.
  function showState(state, parts) {
    showHeld(parts, state.held);
    const inTrials = ['finding', 'training', 'task'].includes(state.step) && state.trials;
    const counter = inTrials ? ' — trial ' + state.trial + ' of ' + state.trials : '';
    text('step', (state.step || '') + counter);
    text('action', (state.action || '?') + ' (' + (state.posture || '?') + ')');
    text('held', heldText(state.held));
    text('message', state.message || '');
    text('time', (state.time_s || 0).toFixed(1) + ' s');
    text('dog-name', state.dog || '');
  }

  return { token, url, socketUrl, frameView, frameRouter, connect, drawDog, showState, text };
})();
