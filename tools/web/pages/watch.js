// klopfdog web, the watch page: one session's dog live, read-only (the same state and
// frames its participant gets), with the last 60 s of its stimuli, activities, weights
// and actions plotted as they come.
'use strict';

(() => {
  const $ = (id) => document.getElementById(id);
  const kWindowS = 60;
  const kColours = ['#2f6db5', '#e0663a', '#1d9a5b', '#9b4dca', '#c9a227', '#d6336c', '#17a2b8', '#6d675b'];
  let parts = {};
  let history = [];
  let inputs = [];
  let actions = [];

  function colour(i) {
    return kColours[i % kColours.length];
  }

  // The samples of the last minute of the dog's clock; a clock that went back is a new run.
  function remember(state) {
    const last = history[history.length - 1];
    if (last && state.time_s < last.t) history = [];
    history.push({
      t: state.time_s || 0, stimuli: state.stimuli || {}, activity: state.activity || [],
      weights: state.weights || [], action: state.action || '',
    });
    const since = history[history.length - 1].t - kWindowS;
    while (history.length && history[0].t < since) history.shift();
  }

  function legend(id, names) {
    const element = $(id);
    if (element.dataset.names === names.join()) return;
    element.dataset.names = names.join();
    element.replaceChildren(...names.map((name, i) => {
      const span = document.createElement('span');
      span.style.setProperty('--swatch', colour(i));
      span.textContent = name;
      return span;
    }));
  }

  function canvasOf(id) {
    const canvas = $(id);
    const g = canvas.getContext('2d');
    g.clearRect(0, 0, canvas.width, canvas.height);
    const now = history.length ? history[history.length - 1].t : 0;
    const x = (t) => ((t - (now - kWindowS)) / kWindowS) * canvas.width;
    return { canvas, g, x };
  }

  // One line per series; the y range spans what the window holds.
  function lines(id, series) {
    const { canvas, g, x } = canvasOf(id);
    let low = Infinity;
    let high = -Infinity;
    for (const s of series) for (const sample of history) {
      const v = s.value(sample);
      if (Number.isFinite(v)) [low, high] = [Math.min(low, v), Math.max(high, v)];
    }
    if (!Number.isFinite(low)) return;
    if (high - low < 1e-6) [low, high] = [low - 0.5, high + 0.5];
    const y = (v) => canvas.height - 6 - ((v - low) / (high - low)) * (canvas.height - 12);
    series.forEach((s, i) => {
      g.strokeStyle = colour(i);
      g.lineWidth = 1.5;
      g.beginPath();
      history.forEach((sample, n) => (n ? g.lineTo : g.moveTo).call(g, x(sample.t), y(s.value(sample))));
      g.stroke();
    });
    g.fillStyle = '#555';
    g.font = '10px sans-serif';
    g.fillText(high.toFixed(2), 2, 10);
    g.fillText(low.toFixed(2), 2, canvas.height - 2);
  }

  // One lane per name, filled where it is on (a stimulus above 0, the action taken).
  function lanes(id, names, on) {
    const { canvas, g, x } = canvasOf(id);
    const height = canvas.height / Math.max(names.length, 1);
    names.forEach((name, i) => {
      g.fillStyle = colour(i);
      for (let n = 1; n < history.length; ++n) {
        if (!on(history[n], name)) continue;
        g.fillRect(x(history[n - 1].t), i * height + 2, x(history[n].t) - x(history[n - 1].t) + 0.5, height - 4);
      }
    });
  }

  function chooseInputs(names) {
    if (names.join() === inputs.join()) return;
    inputs = names.slice();
    $('weight-input').replaceChildren(...inputs.map((name, i) => new Option(name, String(i))));
  }

  function plot() {
    const last = history[history.length - 1];
    if (!last) return;
    const stimuli = Object.keys(last.stimuli);
    legend('legend-stimuli', stimuli);
    lanes('plot-stimuli', stimuli, (sample, name) => sample.stimuli[name] > 0);
    legend('legend-activity', actions);
    lines('plot-activity', actions.map((name, a) => ({ value: (sample) => sample.activity[a] })));
    const input = Number($('weight-input').value || 0);
    legend('legend-weights', actions);
    lines('plot-weights', actions.map((name, a) => ({ value: (sample) => (sample.weights[a] || [])[input] })));
    const taken = ['stop'].concat(actions.filter((name) => name !== 'stop'));
    legend('legend-actions', taken);
    lanes('plot-actions', taken, (sample, name) => sample.action === name);
  }

  let drawn = false;

  function onState(state) {
    KD.text('title', state.title || '');
    KD.showState(state, parts);
    actions = state.actions || actions;
    chooseInputs(state.inputs || inputs);
    remember(state);
    // Drawn once a frame of the browser, however fast states come.
    if (!drawn) {
      drawn = true;
      requestAnimationFrame(() => {
        drawn = false;
        plot();
      });
    }
  }

  function status(text, bad) {
    KD.text('status', text);
    $('status').classList.toggle('bad', !!bad);
  }

  function start() {
    parts = KD.drawDog($('dog'));
    // A web session by its invite, or any dog on the LCM channels by its name (that one
    // has only its camera's pictures, no view from outside).
    const params = new URLSearchParams(location.search);
    const session = params.get('session');
    const which = session ? { session } : { dog: params.get('dog') || '' };
    $('outside-view').hidden = !session;
    const views = { 1: KD.frameView($('camera')), 2: KD.frameView($('outside')) };
    KD.connect('/ws/watch', which, { state: onState, frame: KD.frameRouter(views), status });
  }

  if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', start);
  else start();
})();
