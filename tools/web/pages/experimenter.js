// klopfdog web, the experimenter's page: the sessions live (refreshed every second), an
// invite link made for a new participant, and per session: revoke, end, watch, export,
// delete. Every request carries the experimenter's token (KD.url).
'use strict';

(() => {
  const $ = (id) => document.getElementById(id);

  function status(text, bad) {
    KD.text('status', text);
    $('status').classList.toggle('bad', !!bad);
  }

  async function post(path, extra) {
    const response = await fetch(KD.url(path, extra), { method: 'POST' });
    if (!response.ok) throw new Error(path + ': ' + response.status + ' ' + (await response.text()));
    return response.json();
  }

  function cell(row, text) {
    const td = document.createElement('td');
    td.textContent = text;
    row.appendChild(td);
    return td;
  }

  function button(parent, name, label, act) {
    const element = document.createElement('button');
    element.className = name;
    element.type = 'button';
    element.textContent = label;
    element.addEventListener('click', act);
    parent.appendChild(element);
  }

  function anchor(parent, name, label, href) {
    const element = document.createElement('a');
    element.className = name;
    element.textContent = label;
    element.href = href;
    parent.appendChild(element);
  }

  // Each action is answered by the next refresh of the table.
  function act(path, invite, ask) {
    return async () => {
      if (ask && !window.confirm(ask)) return;
      try {
        await post(path, { invite });
        await refresh();
      } catch (e) {
        status(e.message, true);
      }
    };
  }

  function actions(row, session) {
    const td = cell(row, '');
    td.className = 'actions';
    const invite = session.invite;
    anchor(td, 'watch', 'watch', KD.url('/watch', { session: invite }));
    anchor(td, 'export', 'export', KD.url('/api/export', { invite }));
    button(td, 'end', 'end', act('/api/end', invite));
    button(td, 'revoke', 'revoke', act('/api/revoke', invite));
    button(td, 'delete', 'delete', act('/api/delete', invite,
      'Delete this participant\'s log and invite? This cannot be undone.'));
  }

  // The columns a refresh rewrites; the buttons of a row stay the same elements.
  function fields(session) {
    return [session.label || '', session.invite.slice(0, 8) + '…', session.state, session.step || '',
      (session.time_s || 0).toFixed(1) + ' s', session.dog || '', session.connected ? 'yes' : 'no'];
  }

  function sessionRow(session) {
    const row = document.createElement('tr');
    row.dataset.invite = session.invite;
    for (const text of fields(session)) cell(row, text);
    row.cells[1].title = session.invite;
    actions(row, session);
    return row;
  }

  const rows = new Map();

  function show(list) {
    const seen = new Set();
    for (const session of list) {
      seen.add(session.invite);
      let row = rows.get(session.invite);
      if (!row) rows.set(session.invite, (row = sessionRow(session)));
      fields(session).forEach((text, i) => {
        if (row.cells[i].textContent !== text) row.cells[i].textContent = text;
      });
      row.dataset.state = session.state;
      $('sessions').appendChild(row);
    }
    for (const [invite, row] of rows) {
      if (seen.has(invite)) continue;
      row.remove();
      rows.delete(invite);
    }
  }

  async function refresh() {
    const response = await fetch(KD.url('/api/sessions'));
    if (!response.ok) throw new Error('/api/sessions: ' + response.status);
    const list = (await response.json()).sessions || [];
    show(list);
    status(list.length + (list.length === 1 ? ' session' : ' sessions') + ', ' + new Date().toLocaleTimeString(), false);
  }

  // The table every second; a failed refresh says so and the next one tries again.
  function poll() {
    refresh().catch((e) => status(e.message, true)).finally(() => setTimeout(poll, 1000));
  }

  async function invite(event) {
    event.preventDefault();
    try {
      const answer = await post('/api/invite', { label: $('new-label').value.trim() });
      // The link as this page was reached: behind a TLS proxy that is https and the
      // proxy's name, which the server itself does not see.
      const link = location.origin + '/participant?k=' + encodeURIComponent(answer.invite);
      $('invite-link').textContent = link;
      $('invite-link').href = link;
      $('invite-link').hidden = false;
      $('new-label').value = '';
      await refresh();
    } catch (e) {
      status(e.message, true);
    }
  }

  // A dog's name is letters, digits, _ and - (the server refuses anything else too).
  function watchDog(event) {
    event.preventDefault();
    const name = $('watch-dog-name').value.trim();
    if (!/^[A-Za-z0-9_-]{1,30}$/.test(name)) {
      status('a dog\'s name is letters, digits, _ or - (at most 30)', true);
      return;
    }
    window.open(KD.url('/watch', { dog: name }), '_blank', 'noopener');
  }

  function start() {
    $('invite-form').addEventListener('submit', invite);
    $('watch-form').addEventListener('submit', watchDog);
    $('report').href = KD.url('/api/report');
    $('logs').href = KD.url('/api/logs');
    poll();
  }

  if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', start);
  else start();
})();
