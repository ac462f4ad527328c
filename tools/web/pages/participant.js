// klopfdog web, the participant's page: consent, then each step's instructions and the
// live dog, whose body the person presses and holds (mouse, finger or keys) and in front
// of which they show and move the pink ball. The server runs the study; this page only
// says what the person does and shows what the server sends.
'use strict';

(() => {
  const $ = (id) => document.getElementById(id);
  let link = null;
  let parts = {};

  // A part is held while anything holds it (a pointer, a key); the server hears only the
  // first press and the last release.
  const holders = {};

  function wire(part, on) {
    if (part === 'chest') return { t: 'chest', on };
    return { t: on ? 'press' : 'release', s: part };
  }

  function hold(part, holder) {
    const set = holders[part] || (holders[part] = new Set());
    if (set.has(holder)) return;
    set.add(holder);
    if (set.size === 1) link.send(wire(part, true));
  }

  function letGo(part, holder) {
    const set = holders[part];
    if (!set || !set.delete(holder)) return;
    if (set.size === 0) link.send(wire(part, false));
  }

  function letGoOfEverything() {
    for (const part of Object.keys(holders)) holders[part].clear();
    link.send({ t: 'release_all' });
  }

  // A pointer that went down on a part holds it until that pointer is up, cancelled, leaves
  // the part or loses its capture: whichever comes first lets go, the rest find nothing.
  function listenToPart(part, group) {
    const pointerOf = (event) => 'pointer' + event.pointerId;
    group.addEventListener('pointerdown', (event) => {
      event.preventDefault();
      try {
        group.setPointerCapture(event.pointerId);
      } catch (e) {
        // Without capture pointerleave still lets go.
      }
      hold(part, pointerOf(event));
    });
    for (const type of ['pointerup', 'pointercancel', 'pointerleave', 'lostpointercapture']) {
      group.addEventListener(type, (event) => letGo(part, pointerOf(event)));
    }
    group.addEventListener('contextmenu', (event) => event.preventDefault());
  }

  const kKeys = { h: 'head', 1: 'back_front', 2: 'back_middle', 3: 'back_rear', c: 'chin', x: 'chest' };

  function listenToKeys() {
    document.addEventListener('keydown', (event) => {
      if (event.ctrlKey || event.metaKey || event.altKey) return;
      const key = event.key.toLowerCase();
      if (key === ' ') {
        event.preventDefault();
        if (!event.repeat) letGoOfEverything();
      } else if (kKeys[key]) {
        event.preventDefault();
        hold(kKeys[key], 'key' + key);
      } else if (key === 'b' && !event.repeat) {
        ball.toggle();
      }
    });
    document.addEventListener('keyup', (event) => {
      const key = event.key.toLowerCase();
      if (kKeys[key]) letGo(kKeys[key], 'key' + key);
    });
    // A key let go of in another window or tab never sends its keyup here.
    const letGoOfKeys = () => {
      for (const [key, part] of Object.entries(kKeys)) letGo(part, 'key' + key);
    };
    window.addEventListener('blur', letGoOfKeys);
    document.addEventListener('visibilitychange', () => {
      if (document.hidden) letGoOfKeys();
    });
  }

  // The ball's field, seen from above with the dog's nose at the bottom: up is ahead
  // (0.15..0.8 m), left is the dog's left (0.3..-0.3 m).
  const ball = (() => {
    const kAhead = [0.15, 0.8];
    const kLeft = [-0.3, 0.3];
    const kEveryMs = 100;
    const position = { ahead: 0.4, left: 0 };
    let shown = false;
    let dragging = null;
    let sentAt = 0;
    let pending = null;
    let lastSent = 0;

    function draw() {
      const area = $('ball-area');
      const x = (kLeft[1] - position.left) / (kLeft[1] - kLeft[0]);
      const y = 1 - (position.ahead - kAhead[0]) / (kAhead[1] - kAhead[0]);
      $('ball').style.left = (x * area.clientWidth).toFixed(1) + 'px';
      $('ball').style.top = (y * area.clientHeight).toFixed(1) + 'px';
      $('ball').hidden = !shown;
      $('ball-toggle').textContent = shown ? 'Hide the ball' : 'Show the ball';
    }

    function send() {
      clearTimeout(pending);
      pending = null;
      sentAt = Date.now();
      lastSent = sentAt;
      link.send(shown ? { t: 'ball', on: true, ahead: position.ahead, left: position.left } : { t: 'ball', on: false });
    }

    // At most one message every 100 ms while dragging; the last position is always sent.
    function sendSoon() {
      const wait = kEveryMs - (Date.now() - sentAt);
      if (wait <= 0) send();
      else if (!pending) pending = setTimeout(send, wait);
    }

    function moveTo(event) {
      const box = $('ball-area').getBoundingClientRect();
      const x = Math.min(Math.max((event.clientX - box.left) / box.width, 0), 1);
      const y = Math.min(Math.max((event.clientY - box.top) / box.height, 0), 1);
      position.left = +(kLeft[1] - x * (kLeft[1] - kLeft[0])).toFixed(3);
      position.ahead = +(kAhead[0] + (1 - y) * (kAhead[1] - kAhead[0])).toFixed(3);
      shown = true;
      draw();
    }

    function listen() {
      const area = $('ball-area');
      area.addEventListener('pointerdown', (event) => {
        event.preventDefault();
        dragging = event.pointerId;
        try {
          area.setPointerCapture(event.pointerId);
        } catch (e) {
          // The drag then ends when the pointer leaves the field.
        }
        moveTo(event);
        send();
      });
      area.addEventListener('pointermove', (event) => {
        if (dragging !== event.pointerId) return;
        moveTo(event);
        sendSoon();
      });
      for (const type of ['pointerup', 'pointercancel', 'lostpointercapture']) {
        area.addEventListener(type, (event) => {
          if (dragging !== event.pointerId) return;
          dragging = null;
          send();
        });
      }
      $('ball-toggle').addEventListener('click', toggle);
      draw();
    }

    function toggle() {
      shown = !shown;
      draw();
      send();
    }

    // The server's word wins once nothing of ours is on its way (after a reconnect, say).
    function agree(held) {
      if (dragging !== null || Date.now() - lastSent < 1000 || !!held === shown) return;
      shown = !!held;
      draw();
    }

    return { listen, toggle, agree };
  })();

  function showButtons(buttons) {
    for (const name of ['begin', 'give_up', 'task']) $(name).hidden = !(buttons || []).includes(name);
  }

  function onState(state) {
    const consenting = state.step === 'consent';
    $('consent-page').hidden = !consenting;
    $('consent').disabled = !consenting;
    $('study-page').hidden = consenting;
    KD.text('title', state.title || '');
    KD.text('instruction', state.instruction || '');
    showButtons(state.buttons);
    KD.showState(state, parts);
    ball.agree(state.held && state.held.ball);
  }

  // The server lets go of everything a lost socket held; so does this page.
  function onLost() {
    for (const part of Object.keys(holders)) holders[part].clear();
  }

  function status(text, bad) {
    KD.text('status', text);
    $('status').classList.toggle('bad', !!bad);
  }

  function start() {
    parts = KD.drawDog($('dog'));
    for (const [part, group] of Object.entries(parts)) listenToPart(part, group);
    listenToKeys();
    ball.listen();
    $('consent').disabled = true;
    $('consent').addEventListener('click', () => link.send({ t: 'consent' }));
    for (const name of ['begin', 'give_up', 'task']) $(name).addEventListener('click', () => link.send({ t: name }));
    const views = { 1: KD.frameView($('camera')), 2: KD.frameView($('outside')) };
    link = KD.connect('/ws/participant', {}, {
      state: onState, frame: KD.frameRouter(views), lost: onLost, status,
    });
  }

  if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', start);
  else start();
})();
