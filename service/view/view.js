// roadtest's browser view (docs/view.md). Plain JavaScript and SVG, no
// library: the server (service/view_server.cc) serves this file with the
// page. Live: Server-Sent Events from /events. Replay: /replay.json.
// Positions are metres east (x) and north (y) of the scenario's origin,
// headings degrees true, times seconds of the scenario.
'use strict';
(function () {
  const token = new URLSearchParams(location.search).get('token');
  const query = token ? '?token=' + encodeURIComponent(token) : '';
  const $ = (id) => document.getElementById(id);
  const SVGNS = 'http://www.w3.org/2000/svg';
  const W = 1000, H = 800, PAD = 30;
  const SEVERITY = { green: 1, yellow: 2, red: 3 };
  const RINGS = [['detect', 'R_detect'], ['pref', 'R_pref'], ['min', 'R_min'],
    ['nm', 'R_nm'], ['col', 'R_col']];

  const S = {
    mode: null, scenarios: new Map(), current: null, verdicts: null, progress: null,
    t: 0, playing: false, speed: 10, utcStart: null, selected: null, dirty: true,
    ended: false, follow: true,
  };

  function scenarioOf(id) {
    if (!S.scenarios.has(id)) {
      S.scenarios.set(id, {
        id, index: S.scenarios.size, count: 1, vut: '', rings: null, thresholds: null,
        intended: {}, names: {}, kinds: {}, tracks: {}, encounters: [], alerts: [], frame: null,
        t0: 0, t1: 0, status: 'running', timeLimit: 0,
      });
    }
    return S.scenarios.get(id);
  }

  function fmt(v, d) { return v === null || v === undefined ? '-' : Number(v).toFixed(d); }
  function el(tag, attrs, parent) {
    const e = document.createElementNS(SVGNS, tag);
    for (const k in attrs) e.setAttribute(k, attrs[k]);
    if (parent) parent.appendChild(e);
    return e;
  }
  function html(tag, text, cls) {
    const e = document.createElement(tag);
    if (text !== undefined) e.textContent = text;
    if (cls) e.className = cls;
    return e;
  }
  // The vessel's id, its name, and its Rule 18 kind when not power-driven.
  function name(sc, id) {
    const n = sc.names[id] ? id + ' (' + sc.names[id] + ')' : id;
    return sc.kinds && sc.kinds[id] ? n + ' [' + sc.kinds[id] + ']' : n;
  }
  function utc(t) {
    if (!S.utcStart) return '';
    // To the second, as AIS reports are.
    const d = new Date(Date.parse(S.utcStart) + Math.round(t) * 1000);
    return isNaN(d) ? '' : ' (' + d.toISOString().replace('.000', '') + ')';
  }

  // ---------------------------------------------------------------- state at t

  // The vessel's state at time t from its track (linear between samples).
  function stateAt(track, t) {
    if (!track || track.length === 0 || t < track[0][0]) return null;
    if (t >= track[track.length - 1][0]) {
      const p = track[track.length - 1];
      return t - p[0] > 60 && S.mode === 'replay' ? null : p;
    }
    let lo = 0, hi = track.length - 1;
    while (hi - lo > 1) { const m = (lo + hi) >> 1; if (track[m][0] <= t) lo = m; else hi = m; }
    const a = track[lo], b = track[hi], f = (t - a[0]) / Math.max(b[0] - a[0], 1e-9);
    let dh = b[3] - a[3];
    if (dh > 180) dh -= 360; if (dh < -180) dh += 360;
    return [t, a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2]), (a[3] + f * dh + 360) % 360,
      a[4] + f * (b[4] - a[4])];
  }

  // Live: the scenario being run shows its latest frame; one that ended
  // shows its end (from its trail). Replay: the tracks at S.t.
  function liveFrame(sc) { return S.mode === 'live' && sc.frame && sc.status === 'running' ? sc.frame : null; }
  function timeNow(sc) {
    if (S.mode !== 'live') return S.t;
    const f = liveFrame(sc);
    return f ? f.t : sc.t1;
  }
  // Every vessel's [t, x, y, heading, speed] now.
  function vesselsNow(sc) {
    const out = {}, f = liveFrame(sc);
    if (f) {
      for (const v of f.vessels) out[v.id] = [f.t, v.x, v.y, v.hdg, v.sog];
      return out;
    }
    const t = timeNow(sc);
    for (const id in sc.tracks) { const s = stateAt(sc.tracks[id], t); if (s) out[id] = s; }
    return out;
  }

  // The alert colour of the pair (vut, contact) at t: the worst range band
  // raised so far, blue once a score below its threshold was raised.
  function alertColour(sc, contact, t) {
    let worst = null, blue = false;
    for (const a of sc.alerts) {
      if (a.t > t + 1e-9) continue;
      const pair = (a.vessel === sc.vut && a.contact === contact) ||
        (a.vessel === contact && a.contact === sc.vut);
      if (!pair) continue;
      if (a.colour === 'blue') blue = true;
      else if (SEVERITY[a.colour] && (!worst || SEVERITY[a.colour] > SEVERITY[worst])) worst = a.colour;
    }
    return worst || (blue ? 'blue' : null);
  }

  // Predicted CPA on straight courses from the two states: [tcpa, rcpa, own xy, other xy].
  function predictedCpa(a, b) {
    const va = [a[4] * Math.sin(a[3] * Math.PI / 180), a[4] * Math.cos(a[3] * Math.PI / 180)];
    const vb = [b[4] * Math.sin(b[3] * Math.PI / 180), b[4] * Math.cos(b[3] * Math.PI / 180)];
    const p = [b[1] - a[1], b[2] - a[2]], v = [vb[0] - va[0], vb[1] - va[1]];
    const vv = v[0] * v[0] + v[1] * v[1];
    const tc = vv > 1e-9 ? -(p[0] * v[0] + p[1] * v[1]) / vv : 0;
    if (!(tc > 0)) return null;
    const oa = [a[1] + va[0] * tc, a[2] + va[1] * tc], ob = [b[1] + vb[0] * tc, b[2] + vb[1] * tc];
    return [tc, Math.hypot(ob[0] - oa[0], ob[1] - oa[1]), oa, ob];
  }

  // ------------------------------------------------------------------ drawing

  function bounds(sc, now) {
    let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
    const grow = (x, y) => { x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, y); y1 = Math.max(y1, y); };
    for (const id in sc.tracks) for (const p of sc.tracks[id]) grow(p[1], p[2]);
    for (const id in now) grow(now[id][1], now[id][2]);
    if (!isFinite(x0)) { x0 = -1000; x1 = 1000; y0 = -1000; y1 = 1000; }
    const r = sc.rings ? sc.rings.min : 500;
    const cx = (x0 + x1) / 2, cy = (y0 + y1) / 2;
    const span = Math.max(x1 - x0, (y1 - y0) * W / H, 2 * r) * 1.08;
    const scale = (W - 2 * PAD) / span;
    return { scale, X: (x) => W / 2 + (x - cx) * scale, Y: (y) => H / 2 - (y - cy) * scale };
  }

  function drawMap(sc) {
    const svg = $('map');
    svg.setAttribute('viewBox', '0 0 ' + W + ' ' + H);
    svg.dataset.scenario = sc.id;
    while (svg.firstChild) svg.removeChild(svg.firstChild);
    const t = timeNow(sc), now = vesselsNow(sc), g = bounds(sc, now);
    const vut = now[sc.vut];
    // Trails up to now.
    for (const id in sc.tracks) {
      const pts = [];
      for (const p of sc.tracks[id]) { if (p[0] > t + 1e-9) break; pts.push(g.X(p[1]).toFixed(1) + ',' + g.Y(p[2]).toFixed(1)); }
      if (now[id]) pts.push(g.X(now[id][1]).toFixed(1) + ',' + g.Y(now[id][2]).toFixed(1));
      if (pts.length > 1) el('polyline', { class: 'trail ' + (id === sc.vut ? 'vut' : 'contact'), points: pts.join(' '), 'data-id': id }, svg);
    }
    // Range rings around the vessel under test.
    if (vut && sc.rings) {
      for (const [key, label] of RINGS) {
        const r = sc.rings[key] * g.scale;
        el('circle', { class: 'ring ring-' + key, cx: g.X(vut[1]).toFixed(1), cy: g.Y(vut[2]).toFixed(1), r: r.toFixed(1), 'data-r-m': sc.rings[key] }, svg)
          .appendChild(document.createElementNS(SVGNS, 'title')).textContent = label + ' ' + sc.rings[key] + ' m';
      }
    }
    // Predicted CPA lines and vessels.
    for (const id in now) {
      const s = now[id];
      const isVut = id === sc.vut;
      const colour = isVut ? null : alertColour(sc, id, t);
      if (vut && !isVut) {
        const c = predictedCpa(vut, s);
        if (c && c[0] < 3600) {
          el('line', { class: 'cpa-line', x1: g.X(c[2][0]).toFixed(1), y1: g.Y(c[2][1]).toFixed(1), x2: g.X(c[3][0]).toFixed(1), y2: g.Y(c[3][1]).toFixed(1), 'data-contact': id }, svg)
            .appendChild(document.createElementNS(SVGNS, 'title')).textContent = 'predicted CPA with ' + id + ': ' + fmt(c[1], 0) + ' m in ' + fmt(c[0], 0) + ' s';
        }
      }
      const x = g.X(s[1]), y = g.Y(s[2]), k = isVut ? 11 : 9;
      const poly = el('polygon', {
        class: 'vessel ' + (isVut ? 'vut' : 'contact') + (colour ? ' alert-' + colour : ''),
        points: '0,' + (-k) + ' ' + (k * 0.6) + ',' + k + ' 0,' + (k * 0.5) + ' ' + (-k * 0.6) + ',' + k,
        transform: 'translate(' + x.toFixed(1) + ',' + y.toFixed(1) + ') rotate(' + s[3].toFixed(1) + ')',
        'data-id': id,
      }, svg);
      poly.appendChild(document.createElementNS(SVGNS, 'title')).textContent = name(sc, id) + ': ' + fmt(s[3], 0) + ' deg, ' + fmt(s[4], 1) + ' m/s';
      el('text', { class: 'label', x: (x + 12).toFixed(1), y: (y - 10).toFixed(1) }, svg).textContent = name(sc, id);
    }
    // Scale bar.
    const span = (W - 2 * PAD) / g.scale, p10 = Math.pow(10, Math.floor(Math.log10(span / 5)));
    const bar = [5, 2, 1].map((m) => m * p10).find((m) => m <= span / 5) || p10;
    el('line', { class: 'scale', x1: PAD, y1: H - PAD, x2: PAD + bar * g.scale, y2: H - PAD }, svg);
    el('text', { class: 'label', x: PAD, y: H - PAD - 6 }, svg).textContent = bar >= 1000 ? bar / 1000 + ' km' : bar + ' m';
    el('text', { class: 'label', x: W - PAD - 10, y: PAD }, svg).textContent = 'N';
  }

  function explanation(e) {
    const box = $('explanation');
    box.textContent = '';
    if (!e) { box.textContent = 'No result yet: the evaluator scores an encounter when it closes.'; return; }
    box.appendChild(html('strong', e.vessel + ' toward ' + e.contact + ': ' + e.rule));
    const facts = html('div', 'detected ' + fmt(e.t_detect, 1) + ' s at ' + fmt(e.r_detect, 0) +
      ' m; rule entry ' + fmt(e.t_rule_entry, 1) + ' s; CPA ' + fmt(e.r_cpa, 1) + ' m at ' +
      fmt(e.t_cpa, 1) + ' s; safety ' + fmt(e.safety, 1) + ' %; compliance ' + fmt(e.compliance, 1) + ' %');
    box.appendChild(facts);
    const ul = html('ul');
    if (e.safety_detail && e.safety_detail.why) ul.appendChild(html('li', 'safety: ' + e.safety_detail.why));
    for (const p of e.penalties || []) ul.appendChild(html('li', p.id + ': ' + p.why));
    for (const n of e.notes || []) ul.appendChild(html('li', 'note: ' + n));
    box.appendChild(ul);
  }

  function drawEncounters(sc) {
    const body = $('encounters').tBodies[0];
    body.textContent = '';
    const t = timeNow(sc), now = vesselsNow(sc), vut = now[sc.vut];
    const contacts = new Set();
    for (const id in (S.mode === 'live' ? now : {})) if (id !== sc.vut) contacts.add(id);
    for (const e of sc.encounters) if (e.vessel === sc.vut) contacts.add(e.contact);
    for (const c of contacts) {
      const es = sc.encounters.filter((e) => e.vessel === sc.vut && e.contact === c);
      const rows = es.length ? es : [null];
      for (const e of rows) {
        const tr = html('tr');
        tr.dataset.contact = c;
        const colour = alertColour(sc, c, t);
        const range = vut && now[c] ? Math.hypot(now[c][1] - vut[1], now[c][2] - vut[2]) : null;
        const shown = e && (S.mode === 'live' || e.t_cpa <= t);
        for (const v of [name(sc, c), sc.intended[c] || '-', e ? e.rule : '-', fmt(range, 0) + ' m',
          e ? fmt(e.r_cpa, 0) + ' m' : '-', shown ? fmt(e.safety, 1) : '-', shown ? fmt(e.compliance, 1) : '-']) tr.appendChild(html('td', v));
        const ac = html('td', '', 'alert-cell');
        if (colour) ac.appendChild(html('span', colour, 'alert-' + colour));
        tr.appendChild(ac);
        if (colour) tr.classList.add('row-alert-' + colour);
        const key = c + '#' + (e ? e.meeting : 0);
        if (S.selected === key) { tr.classList.add('selected'); explanation(e); }
        tr.addEventListener('click', () => { S.selected = key; S.dirty = true; });
        body.appendChild(tr);
      }
    }
  }

  function drawVerdicts() {
    const box = $('verdicts');
    if (!S.verdicts) return;
    box.textContent = '';
    const tab = html('table');
    tab.id = 'verdict-table';
    const head = html('tr');
    for (const h of ['category', 'verdict', 'reasons']) head.appendChild(html('th', h));
    tab.appendChild(head);
    for (const c of S.verdicts.categories || []) {
      const tr = html('tr');
      tr.appendChild(html('td', c.category + ' ' + c.title));
      tr.appendChild(html('td', c.verdict, 'verdict-' + c.verdict.replace(' ', '-')));
      tr.appendChild(html('td', (c.reasons || []).join('; ')));
      tab.appendChild(tr);
    }
    box.appendChild(html('div', 'overall: ' + S.verdicts.overall, 'verdict-' + S.verdicts.overall.replace(' ', '-')));
    box.appendChild(tab);
    document.body.dataset.verdict = S.verdicts.overall;
  }

  function drawBar(sc) {
    const sel = $('scenario-select');
    if (sel.options.length !== S.scenarios.size) {
      sel.textContent = '';
      for (const s of S.scenarios.values()) { const o = html('option', (s.index + 1) + '/' + s.count + ' ' + s.id); o.value = s.id; sel.appendChild(o); }
    }
    sel.value = sc.id;
    const t = timeNow(sc);
    $('time').dataset.t = t.toFixed(1);
    $('time').textContent = 't = ' + t.toFixed(1) + ' s' + utc(t);
    $('scenario-info').textContent = sc.status === 'running' ? '' : sc.status;
    if (S.mode === 'live' && S.progress) {
      const p = S.progress;
      $('scenario-progress').value = p.scenario_fraction;
      $('suite-progress').textContent = 'scenario ' + (p.index + 1) + ' of ' + p.count;
      $('eta').textContent = S.ended ? 'done' : p.eta_s === null ? '' : 'ETA at most ' + fmt(p.eta_s, 0) + ' s';
    }
    if (S.mode === 'replay') {
      const tl = $('timeline');
      tl.min = sc.t0; tl.max = sc.t1; tl.value = S.t;
      $('play').textContent = S.playing ? 'pause' : 'play';
    }
  }

  function render() {
    if (!S.dirty) return;
    S.dirty = false;
    const sc = S.current && S.scenarios.get(S.current);
    drawVerdicts();
    if (!sc) return;
    drawBar(sc);
    drawMap(sc);
    drawEncounters(sc);
  }
  setInterval(render, 100);

  // --------------------------------------------------------------------- live

  function onEvent(type, d) {
    if (type === 'scenario') {
      const sc = scenarioOf(d.id);
      Object.assign(sc, { index: d.index, count: d.count, vut: d.vut, rings: d.rings, thresholds: d.thresholds, intended: d.intended, timeLimit: d.time_limit });
      Object.assign(sc.names, d.names);
      if (S.follow) S.current = d.id;
    } else if (type === 'trail') {
      const sc = scenarioOf(d.scenario);
      for (const id in d.points) {
        const tr = sc.tracks[id] || (sc.tracks[id] = []);
        for (const p of d.points[id]) { tr.push(p); sc.t1 = Math.max(sc.t1, p[0]); }
      }
    } else if (type === 'frame') {
      const sc = scenarioOf(d.scenario);
      sc.frame = d;
      for (const v of d.vessels) if (v.kind) sc.kinds[v.id] = v.kind;
      sc.t1 = Math.max(sc.t1, d.t);
      S.progress = d.progress;
    } else if (type === 'alert') {
      scenarioOf(d.scenario).alerts.push(d);
    } else if (type === 'encounter') {
      const sc = scenarioOf(d.scenario);
      sc.encounters = sc.encounters.filter((e) => !(e.vessel === d.vessel && e.contact === d.contact && e.meeting === d.meeting));
      sc.encounters.push(d);
    } else if (type === 'scenario_end') {
      const sc = scenarioOf(d.id);
      sc.status = d.outcome + (d.reason ? ' - ' + d.reason : '');
    } else if (type === 'verdict') {
      S.verdicts = d;
      S.ended = true;
      $('status').textContent = 'finished: ' + d.overall;
      document.body.dataset.state = 'ended';
    }
    S.dirty = true;
  }

  function live() {
    $('live-progress').hidden = false;
    const es = new EventSource('events' + query);
    for (const type of ['scenario', 'trail', 'frame', 'alert', 'encounter', 'scenario_end', 'verdict']) {
      es.addEventListener(type, (m) => onEvent(type, JSON.parse(m.data)));
    }
    es.onopen = () => { if (!S.ended) { $('status').textContent = 'live'; document.body.dataset.state = 'live'; } };
    es.onerror = () => {
      if (S.ended) { es.close(); $('status').textContent = 'finished: ' + S.verdicts.overall + ' (server closed)'; }
      else $('status').textContent = 'connection lost; retrying';
    };
  }

  // ------------------------------------------------------------------- replay

  function selectScenario(id, t) {
    const sc = S.scenarios.get(id);
    if (!sc) return;
    S.current = id;
    S.t = t === undefined ? sc.t0 : Math.min(Math.max(t, sc.t0), sc.t1);
    S.selected = null;
    document.body.dataset.replay = S.t >= sc.t1 ? 'ended' : 'ready';
    S.dirty = true;
  }

  function replay(doc) {
    $('replay-controls').hidden = false;
    S.utcStart = doc.utc_start;
    S.verdicts = doc.verdicts;
    const jump = $('jump');
    jump.appendChild(html('option', 'jump to a CPA...'));
    for (const d of doc.scenarios) {
      const sc = scenarioOf(d.id);
      Object.assign(sc, d);
      sc.alerts = [];
      for (const e of d.encounters) {
        for (const a of e.alerts || []) sc.alerts.push(Object.assign({ vessel: e.vessel, contact: e.contact }, a));
        if (e.vessel !== d.vut) continue;
        const o = html('option', d.id + ': ' + e.contact + ' (' + e.rule + ') CPA ' + fmt(e.r_cpa, 0) + ' m at ' + fmt(e.t_cpa, 0) + ' s');
        o.value = JSON.stringify([d.id, e.t_cpa, e.contact + '#' + e.meeting]);
        jump.appendChild(o);
      }
    }
    jump.addEventListener('change', () => {
      if (!jump.value || jump.selectedIndex === 0) return;
      const [id, t, key] = JSON.parse(jump.value);
      S.playing = false;
      selectScenario(id, t);
      S.selected = key;
      jump.selectedIndex = 0;
    });
    $('play').addEventListener('click', () => {
      const sc = S.scenarios.get(S.current);
      if (sc && S.t >= sc.t1) S.t = sc.t0;
      S.playing = !S.playing;
      document.body.dataset.replay = S.playing ? 'playing' : 'paused';
      S.dirty = true;
    });
    $('speed').addEventListener('change', () => { S.speed = Number($('speed').value); });
    $('timeline').addEventListener('input', () => { S.playing = false; S.t = Number($('timeline').value); S.dirty = true; });
    let last = performance.now();
    setInterval(() => {
      const now = performance.now(), dt = (now - last) / 1000;
      last = now;
      const sc = S.scenarios.get(S.current);
      if (!S.playing || !sc) return;
      S.t = Math.min(S.t + dt * S.speed, sc.t1);
      S.dirty = true;
      if (S.t >= sc.t1) {
        // Drawn at the end first, so that whoever sees 'ended' sees the end.
        S.playing = false;
        render();
        document.body.dataset.replay = 'ended';
      }
    }, 50);
    $('status').textContent = 'replay';
    document.body.dataset.state = 'replay';
    if (doc.scenarios.length) selectScenario(doc.scenarios[0].id);
  }

  $('scenario-select').addEventListener('change', () => {
    S.follow = false;
    if (S.mode === 'replay') selectScenario($('scenario-select').value);
    else { S.current = $('scenario-select').value; S.dirty = true; }
  });

  fetch('config.json' + query).then((r) => r.json()).then((cfg) => {
    S.mode = cfg.mode;
    $('title').textContent = cfg.title;
    document.title = cfg.title + ' - roadtest view';
    if (cfg.mode === 'replay') return fetch('replay.json' + query).then((r) => r.json()).then(replay);
    live();
  }).catch((e) => { $('status').textContent = 'cannot load: ' + e; });
}());
