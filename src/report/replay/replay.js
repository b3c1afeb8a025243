// emonav replay: draws one episode from the JSON embedded in this page. Plain DOM and SVG, no library,
// no network. window.emonavReplay exposes the page's state (for tests and the curious).
(function () {
  'use strict';

  const SVG_NS = 'http://www.w3.org/2000/svg';
  const MAP_WIDTH = 760, MAP_MAX_HEIGHT = 620, MAP_MARGIN = {left: 36, right: 10, top: 10, bottom: 26};
  const TL = {width: 760, left: 46, right: 104, siiTop: 10, siiHeight: 120, lane: 13, distHeight: 110, bottom: 30};
  const LANES = ['zone_entry', 'contact', 'collision'];
  const LANE_NAMES = {zone_entry: 'zone entries', contact: 'contacts', collision: 'collisions'};

  // ------------------------------------------------------------------ helpers
  function el(tag, attrs, parent) {
    const node = document.createElementNS(SVG_NS, tag);
    for (const key in attrs) node.setAttribute(key, attrs[key]);
    if (parent) parent.appendChild(node);
    return node;
  }
  function html(tag, text, parent, cls) {
    const node = document.createElement(tag);
    if (text !== undefined && text !== null) node.textContent = text;
    if (cls) node.className = cls;
    if (parent) parent.appendChild(node);
    return node;
  }
  function fmt(v, digits) { return Number.isFinite(v) ? v.toFixed(digits) : '-'; }
  function niceStep(span, target) {
    const raw = span / Math.max(1, target), p = Math.pow(10, Math.floor(Math.log10(raw)));
    for (const m of [1, 2, 5, 10]) if (m * p >= raw) return m * p;
    return 10 * p;
  }
  function fail(message) {
    const p = html('p', 'This replay cannot be shown: ' + message, null, 'error');
    document.body.insertBefore(p, document.body.firstChild);
    throw new Error('emonav replay: ' + message);
  }

  // ------------------------------------------------------------------ data
  const data = JSON.parse(document.getElementById('replay-data').textContent);
  const n = data.t.length;
  const C = data.colours;

  function checkLength(array, what) {
    if (!Array.isArray(array) || array.length !== n) fail(what + ' holds ' + (array ? array.length : 'no') + ' values, expected ' + n);
  }
  function checkTicks() {
    if (n === 0) fail('the episode has no ticks');
    checkLength(data.robot.x, 'robot.x'); checkLength(data.robot.y, 'robot.y'); checkLength(data.robot.yaw, 'robot.yaw');
    checkLength(data.sii, 'sii'); checkLength(data.nearest, 'nearest'); checkLength(data.collisions, 'collisions');
    checkLength(data.global_plans.tick_path, 'global_plans.tick_path');
    checkLength(data.local_trajectories.tick_path, 'local_trajectories.tick_path');
    if (data.tracks.length !== 0) checkLength(data.tracks, 'tracks');
    data.people.forEach(function (p, i) {
      for (const f of ['x', 'y', 'vx', 'vy', 'planned']) checkLength(p[f], 'people[' + i + '].' + f);
    });
    for (let k = 0; k < n; ++k)
      if (!Number.isFinite(data.t[k]) || !Number.isFinite(data.robot.x[k]) || !Number.isFinite(data.robot.y[k]))
        fail('tick ' + k + ' is not finite');
    return n;
  }
  const ticksLoaded = checkTicks();

  const hasPlans = data.global_plans.paths.length > 0;
  const hasLocal = data.local_trajectories.paths.length > 0;
  const hasTracks = data.tracks.some(function (list) { return list.length > 0; });
  const hasPredicted = hasTracks && data.tracks.some(function (list) {
    return list.some(function (tr) { return tr[3].length > 0; });
  });
  const anyPlanned = hasTracks || data.people.some(function (p) { return p.planned.some(function (r) { return r > 0; }); });
  const walkers = data.people.map(function (p) {
    let moved = 0;
    for (let k = 1; k < n; ++k) moved += Math.hypot(p.x[k] - p.x[k - 1], p.y[k] - p.y[k - 1]);
    return moved > 0.05;
  });

  // ------------------------------------------------------------------ map frame (metres -> px, y up)
  const pad = 0.3;
  const wx0 = data.bounds[0] - pad, wy0 = data.bounds[1] - pad, wx1 = data.bounds[2] + pad, wy1 = data.bounds[3] + pad;
  const plotW = MAP_WIDTH - MAP_MARGIN.left - MAP_MARGIN.right;
  const scale = Math.min(plotW / (wx1 - wx0), (MAP_MAX_HEIGHT - MAP_MARGIN.top - MAP_MARGIN.bottom) / (wy1 - wy0));
  const plotH = (wy1 - wy0) * scale;
  const mapH = plotH + MAP_MARGIN.top + MAP_MARGIN.bottom;
  function px(x) { return MAP_MARGIN.left + (x - wx0) * scale; }
  function py(y) { return MAP_MARGIN.top + (wy1 - y) * scale; }
  function pts(xs, ys, from, to) {
    const out = [];
    for (let k = from; k <= to; ++k) out.push(px(xs[k]).toFixed(1) + ',' + py(ys[k]).toFixed(1));
    return out.join(' ');
  }
  function flatPts(flat, stride) {
    const out = [];
    for (let i = 0; i + 1 < flat.length; i += stride) out.push(px(flat[i]).toFixed(1) + ',' + py(flat[i + 1]).toFixed(1));
    return out.join(' ');
  }

  const map = document.getElementById('map');
  map.setAttribute('viewBox', '0 0 ' + MAP_WIDTH + ' ' + mapH.toFixed(1));
  map.setAttribute('width', MAP_WIDTH);
  map.setAttribute('height', mapH.toFixed(0));

  function defineArrows(svg) {
    const defs = el('defs', {}, svg);
    for (const name of ['happy', 'neutral', 'angry', 'unknown']) {
      const m = el('marker', {id: 'arrow-' + name, viewBox: '0 0 10 10', refX: 8, refY: 5, markerWidth: 6, markerHeight: 6,
                              orient: 'auto-start-reverse'}, defs);
      el('path', {d: 'M0,0 L10,5 L0,10 z', fill: C[name]}, m);
    }
  }

  function drawStatic() {
    defineArrows(map);
    const g = el('g', {id: 'static'}, map);
    el('rect', {x: px(data.bounds[0]), y: py(data.bounds[3]), width: (data.bounds[2] - data.bounds[0]) * scale,
                height: (data.bounds[3] - data.bounds[1]) * scale, fill: '#fbfbfb', stroke: '#bbbbbb'}, g);
    // Metre grid and ticks in the margins (never over the data).
    const step = niceStep(Math.max(wx1 - wx0, wy1 - wy0), 10);
    const axis = el('g', {id: 'axes', 'font-size': 10, fill: '#555555'}, map);
    for (let x = Math.ceil(wx0 / step) * step; x <= wx1 + 1e-9; x += step) {
      el('line', {x1: px(x), x2: px(x), y1: MAP_MARGIN.top, y2: MAP_MARGIN.top + plotH, stroke: '#eeeeee'}, g);
      const t = el('text', {x: px(x), y: mapH - 10, 'text-anchor': 'middle'}, axis);
      t.textContent = fmt(x, step < 1 ? 1 : 0);
    }
    for (let y = Math.ceil(wy0 / step) * step; y <= wy1 + 1e-9; y += step) {
      el('line', {x1: MAP_MARGIN.left, x2: MAP_MARGIN.left + plotW, y1: py(y), y2: py(y), stroke: '#eeeeee'}, g);
      const t = el('text', {x: MAP_MARGIN.left - 5, y: py(y) + 3.5, 'text-anchor': 'end'}, axis);
      t.textContent = fmt(y, step < 1 ? 1 : 0);
    }
    const unit = el('text', {x: MAP_WIDTH - MAP_MARGIN.right, y: mapH - 10, 'text-anchor': 'end'}, axis);
    unit.textContent = 'm';
    for (const o of data.outlines) el('polygon', {points: flatPts(o, 2), fill: '#4d4d4d', stroke: '#333333', 'stroke-width': 0.5}, g);
    data.people.forEach(function (p, i) {
      if (!walkers[i]) return;
      el('polyline', {points: pts(p.x, p.y, 0, n - 1), fill: 'none', stroke: C[p.emotion], 'stroke-width': 1,
                      'stroke-dasharray': '2,3', opacity: 0.6}, g);
    });
    el('rect', {x: px(data.robot.x[0]) - 5, y: py(data.robot.y[0]) - 5, width: 10, height: 10, fill: C.start}, g);
    if (data.goal) {
      const gx = px(data.goal[0]), gy = py(data.goal[1]);
      const mark = el('g', {id: 'goal-mark'}, map);  // moved above the zones by createDynamic
      el('circle', {cx: gx, cy: gy, r: Math.max(2, data.goal_tolerance * scale), fill: 'none', stroke: C.goal,
                    'stroke-width': 1, 'stroke-dasharray': '2,2'}, mark);
      el('path', {d: 'M' + (gx - 6) + ',' + (gy - 6) + 'L' + (gx + 6) + ',' + (gy + 6) + 'M' + (gx - 6) + ',' + (gy + 6) +
                     'L' + (gx + 6) + ',' + (gy - 6), stroke: C.goal, 'stroke-width': 2.5}, mark);
    }
  }

  // ------------------------------------------------------------------ dynamic map elements
  const dyn = {};
  function createDynamic() {
    const zones = el('g', {id: 'zones'}, map);
    const goalMark = document.getElementById('goal-mark');
    if (goalMark) map.appendChild(goalMark);  // the goal stays visible inside a zone
    const plans = el('g', {id: 'plans'}, map);
    const trails = el('g', {id: 'trails'}, map);
    const bodies = el('g', {id: 'people'}, map);
    dyn.trueZones = data.people.map(function (p) {
      return el('circle', {r: p.true_radius * scale, fill: C[p.emotion], 'fill-opacity': 0.16, stroke: C[p.emotion],
                           'stroke-width': 1.5}, zones);
    });
    dyn.plannedZones = [];
    dyn.globalPlan = el('polyline', {fill: 'none', stroke: C.global_plan, 'stroke-width': 2, 'stroke-dasharray': '7,4'}, plans);
    dyn.localTrajectory = el('polyline', {fill: 'none', stroke: C.local_trajectory, 'stroke-width': 3}, plans);
    dyn.predicted = [];
    dyn.trackMarks = [];
    dyn.predictedGroup = el('g', {id: 'predicted'}, plans);
    dyn.robotTrail = el('polyline', {fill: 'none', stroke: C.robot, 'stroke-width': 1.5}, trails);
    dyn.personTrails = data.people.map(function (p, i) {
      return walkers[i] ? el('polyline', {fill: 'none', stroke: C[p.emotion], 'stroke-width': 1.5}, trails) : null;
    });
    dyn.people = data.people.map(function (p) {
      const g = el('g', {}, bodies);
      el('circle', {cx: 0, cy: 0, r: Math.max(3, p.body_radius * scale), fill: C[p.emotion], stroke: '#ffffff',
                    'stroke-width': 1}, g);
      const arrow = el('line', {x1: 0, y1: 0, x2: 0, y2: 0, stroke: C[p.emotion], 'stroke-width': 2,
                                'marker-end': 'url(#arrow-' + p.emotion + ')'}, bodies);
      return {g: g, arrow: arrow};
    });
    const robot = el('g', {id: 'robot'}, map);
    el('circle', {cx: 0, cy: 0, r: data.robot_radius * scale, fill: '#ffffff', 'fill-opacity': 0.85, stroke: C.robot,
                  'stroke-width': 2}, robot);
    el('line', {x1: 0, y1: 0, x2: data.robot_radius * scale, y2: 0, stroke: C.robot, 'stroke-width': 2.5}, robot);
    el('path', {d: 'M' + (data.robot_radius * scale) + ',-4 L' + (data.robot_radius * scale + 6) + ',0 L' +
                   (data.robot_radius * scale) + ',4 z', fill: C.robot}, robot);
    dyn.robot = robot;
    const labels = el('g', {id: 'labels', 'font-size': 11}, map);
    dyn.labels = [];
    function addLabel(text, colour) {
      const t = el('text', {x: 0, y: 0, fill: colour, class: 'label-halo'}, labels);
      t.textContent = text;
      return {node: t, width: t.getComputedTextLength ? t.getComputedTextLength() || text.length * 6.2 : text.length * 6.2,
              height: 12};
    }
    data.people.forEach(function (p) { dyn.labels.push(addLabel('#' + p.id + ' ' + p.emotion + ', ' + p.age, C[p.emotion])); });
    dyn.labels.push(addLabel('robot', C.robot));
  }

  function plannedZone(i) {
    while (dyn.plannedZones.length <= i)
      dyn.plannedZones.push(el('circle', {fill: 'none', stroke: C.planned_zone, 'stroke-width': 1.5, 'stroke-dasharray': '6,4'},
                               document.getElementById('zones')));
    return dyn.plannedZones[i];
  }
  function predictedLine(i) {
    while (dyn.predicted.length <= i) {
      dyn.predicted.push(el('polyline', {fill: 'none', stroke: C.predicted, 'stroke-width': 1.5, 'stroke-dasharray': '1,3',
                                         'stroke-linecap': 'round'}, dyn.predictedGroup));
      dyn.trackMarks.push(el('path', {d: 'M0,-5 L5,0 L0,5 L-5,0 z', fill: 'none', stroke: C.predicted, 'stroke-width': 1.5},
                             dyn.predictedGroup));
    }
    return i;
  }

  // Greedy label placement: 8 directions around each anchor at two distances; the first box that overlaps
  // no body, no placed label and stays inside the plot wins, else the one with the least overlap.
  function placeLabels(anchors) {
    const blocked = anchors.map(function (a) { return {x0: a.x - a.r, y0: a.y - a.r, x1: a.x + a.r, y1: a.y + a.r}; });
    const dirs = [[1, -1], [1, 1], [-1, -1], [-1, 1], [0, -1], [0, 1], [1, 0], [-1, 0]];
    function overlap(b) {
      let area = 0;
      for (const o of blocked) {
        const w = Math.min(b.x1, o.x1) - Math.max(b.x0, o.x0), h = Math.min(b.y1, o.y1) - Math.max(b.y0, o.y0);
        if (w > 0 && h > 0) area += w * h;
      }
      const outside = (b.x0 < MAP_MARGIN.left || b.x1 > MAP_MARGIN.left + plotW || b.y0 < MAP_MARGIN.top ||
                       b.y1 > MAP_MARGIN.top + plotH) ? 1e6 : 0;
      return area + outside;
    }
    anchors.forEach(function (a) {
      const lab = a.label;
      let best = null, bestCost = Infinity;
      for (const dist of [a.r + 3, a.r + 16]) {
        for (const d of dirs) {
          const cx = a.x + d[0] * dist, cy = a.y + d[1] * dist;
          const x0 = d[0] > 0 ? cx : d[0] < 0 ? cx - lab.width : cx - lab.width / 2;
          const y0 = d[1] > 0 ? cy : d[1] < 0 ? cy - lab.height : cy - lab.height / 2;
          const b = {x0: x0, y0: y0, x1: x0 + lab.width, y1: y0 + lab.height};
          const cost = overlap(b);
          if (cost < bestCost) { best = b; bestCost = cost; }
          if (cost === 0) break;
        }
        if (bestCost === 0) break;
      }
      blocked.push(best);
      lab.node.setAttribute('x', best.x0.toFixed(1));
      lab.node.setAttribute('y', (best.y1 - 2).toFixed(1));
      lab.box = best;
    });
  }

  // ------------------------------------------------------------------ timeline
  const tl = document.getElementById('timeline');
  const tlPlotW = TL.width - TL.left - TL.right;
  const stripTop = TL.siiTop + TL.siiHeight + 4;
  const distTop = stripTop + LANES.length * TL.lane + 4;
  const tlH = distTop + TL.distHeight + TL.bottom;
  const t0 = data.t[0], t1 = Math.max(data.t[n - 1], t0 + 1e-6);
  function tx(t) { return TL.left + (t - t0) / (t1 - t0) * tlPlotW; }
  function siiY(v) { return TL.siiTop + (1 - Math.min(1, Math.max(0, v))) * TL.siiHeight; }
  let distMax = 1;
  for (const d of data.nearest) if (d !== null && Number.isFinite(d)) distMax = Math.max(distMax, d);
  for (const p of data.people) distMax = Math.max(distMax, p.true_radius);
  distMax = Math.ceil(distMax / niceStep(distMax, 4)) * niceStep(distMax, 4);
  function distY(d) { return distTop + (1 - Math.min(1, Math.max(0, d / distMax))) * TL.distHeight; }

  function tickAt(t) {
    let lo = 0, hi = n - 1;
    while (lo < hi) { const mid = (lo + hi + 1) >> 1; if (data.t[mid] <= t) lo = mid; else hi = mid - 1; }
    return lo;
  }

  const events = data.events.map(function (e) {
    const person = e.person >= 0 ? data.people[e.person] : null;
    let text;
    if (e.kind === 'zone_entry') text = 'entered the true zone of #' + person.id + ' (' + person.emotion + ', ' + fmt(person.true_radius, 2) + ' m)';
    else if (e.kind === 'contact') text = 'touched #' + person.id + ' (' + person.emotion + ')';
    else text = 'collision (physics contact onset)';
    return {tick: e.tick, kind: e.kind, person: person, text: text};
  });

  function drawTimeline() {
    tl.setAttribute('viewBox', '0 0 ' + TL.width + ' ' + tlH);
    tl.setAttribute('width', TL.width);
    tl.setAttribute('height', tlH);
    const g = el('g', {'font-size': 10, fill: '#333333'}, tl);
    // Frames and ticks.
    el('rect', {x: TL.left, y: TL.siiTop, width: tlPlotW, height: TL.siiHeight, fill: 'none', stroke: '#999999'}, g);
    el('rect', {x: TL.left, y: distTop, width: tlPlotW, height: TL.distHeight, fill: 'none', stroke: '#999999'}, g);
    for (const v of [0, 0.5, 1]) {
      const t = el('text', {x: TL.left - 5, y: siiY(v) + 3.5, 'text-anchor': 'end'}, g);
      t.textContent = fmt(v, 1);
    }
    const ds = niceStep(distMax, 3);
    for (let d = 0; d <= distMax + 1e-9; d += ds) {
      const t = el('text', {x: TL.left - 5, y: distY(d) + 3.5, 'text-anchor': 'end'}, g);
      t.textContent = fmt(d, ds < 1 ? 1 : 0);
    }
    const ts = niceStep(t1 - t0, 10);
    for (let t = Math.ceil(t0 / ts) * ts; t <= t1 + 1e-9; t += ts) {
      el('line', {x1: tx(t), x2: tx(t), y1: distTop + TL.distHeight, y2: distTop + TL.distHeight + 4, stroke: '#999999'}, g);
      const lab = el('text', {x: tx(t), y: distTop + TL.distHeight + 15, 'text-anchor': 'middle'}, g);
      lab.textContent = fmt(t, ts < 1 ? 1 : 0);
    }
    const xl = el('text', {x: TL.left + tlPlotW / 2, y: tlH - 3, 'text-anchor': 'middle'}, g);
    xl.textContent = 'time [s]';
    const yl1 = el('text', {x: 4, y: TL.siiTop + 10}, g);
    yl1.textContent = 'SII';
    const yl2 = el('text', {x: 4, y: distTop + 10}, g);
    yl2.textContent = 'm';
    // Thresholds, labelled in the right margin.
    const thr = [[data.thresholds.comfort, C.comfort, '6,4', 'comfort ' + fmt(data.thresholds.comfort, 2)],
                 [data.thresholds.safety, C.safety, '8,3,2,3', 'safety ' + fmt(data.thresholds.safety, 2)]];
    for (const th of thr) {
      el('line', {x1: TL.left, x2: TL.left + tlPlotW, y1: siiY(th[0]), y2: siiY(th[0]), stroke: th[1], 'stroke-width': 1.5,
                  'stroke-dasharray': th[2]}, g);
      const lab = el('text', {x: TL.left + tlPlotW + 4, y: siiY(th[0]) + 3.5, fill: th[1]}, g);
      lab.textContent = th[3];
    }
    el('polyline', {points: data.t.map(function (t, k) { return tx(t).toFixed(1) + ',' + siiY(data.sii[k]).toFixed(1); }).join(' '),
                    fill: 'none', stroke: C.robot, 'stroke-width': 1.5}, g);
    const sl = el('text', {x: TL.left + tlPlotW + 4, y: TL.siiTop + TL.siiHeight - 2, fill: C.robot}, g);
    sl.textContent = 'SII (true zones)';
    // Distance to the nearest person (gaps where nobody is there) and that person's zone edge.
    let segment = [], edge = [];
    const segments = [], edges = [];
    for (let k = 0; k < n; ++k) {
      const d = data.nearest[k];
      if (d === null) { if (segment.length) { segments.push(segment); edges.push(edge); } segment = []; edge = []; continue; }
      segment.push(tx(data.t[k]).toFixed(1) + ',' + distY(d).toFixed(1));
      edge.push(tx(data.t[k]).toFixed(1) + ',' + distY(nearestZone(k)).toFixed(1));
    }
    if (segment.length) { segments.push(segment); edges.push(edge); }
    for (const e of edges) el('polyline', {points: e.join(' '), fill: 'none', stroke: C.grey, 'stroke-width': 1.2, 'stroke-dasharray': '4,3'}, g);
    for (const s of segments) el('polyline', {points: s.join(' '), fill: 'none', stroke: C.robot, 'stroke-width': 1.5}, g);
    const dl = el('text', {x: TL.left + tlPlotW + 4, y: distTop + 10, fill: C.robot}, g);
    dl.textContent = data.people.length ? 'nearest person' : 'nobody here';
    if (data.people.length) {
      const edgeLabel = el('text', {x: TL.left + tlPlotW + 4, y: distTop + 23, fill: C.grey}, g);
      edgeLabel.textContent = 'their zone edge';
    }
    // Events in one lane per kind between the two panels, nudged apart so that marks never overlap;
    // click one to jump to it.
    const strip = el('g', {id: 'event-marks'}, tl);
    const lastX = {};
    LANES.forEach(function (kind, lane) {
      const y = stripTop + (lane + 0.5) * TL.lane;
      el('line', {x1: TL.left, x2: TL.left + tlPlotW, y1: y, y2: y, stroke: '#eeeeee'}, strip);
      const lab = el('text', {x: TL.left + tlPlotW + 4, y: y + 3.5, fill: '#333333', 'font-size': 9.5}, strip);
      lab.textContent = LANE_NAMES[kind];
      lastX[kind] = -Infinity;
    });
    events.forEach(function (e, i) {
      const lane = LANES.indexOf(e.kind);
      const ey = stripTop + (lane + 0.5) * TL.lane;
      const x = Math.max(tx(data.t[e.tick]), lastX[e.kind] + 11);
      lastX[e.kind] = x;
      let mark;
      if (e.kind === 'zone_entry')
        mark = el('path', {d: 'M' + x + ',' + (ey - 5.5) + ' l5,5.5 l-5,5.5 l-5,-5.5 z', fill: C[e.person.emotion], stroke: '#000000', 'stroke-width': 0.8}, strip);
      else if (e.kind === 'contact')
        mark = el('path', {d: 'M' + x + ',' + (ey - 5.5) + ' l5.5,10 l-11,0 z', fill: C.safety, stroke: '#000000', 'stroke-width': 0.8}, strip);
      else
        mark = el('path', {d: 'M' + (x - 4.5) + ',' + (ey - 4.5) + ' l9,9 m0,-9 l-9,9', stroke: '#000000', 'stroke-width': 2.2}, strip);
      mark.setAttribute('class', 'event-mark');
      mark.setAttribute('data-event', i);
      const title = el('title', {}, mark);
      title.textContent = 't = ' + fmt(data.t[e.tick], 1) + ' s: ' + e.text;
      mark.addEventListener('pointerdown', function (ev) { ev.stopPropagation(); });
      mark.addEventListener('click', function (ev) { ev.stopPropagation(); pause(); seek(e.tick); });
    });
    dyn.cursor = el('line', {y1: TL.siiTop, y2: distTop + TL.distHeight, stroke: '#000000', 'stroke-width': 1}, tl);
    dyn.siiDot = el('circle', {r: 3.5, fill: C.robot}, tl);
    dyn.distDot = el('circle', {r: 3.5, fill: C.robot}, tl);
    let dragging = false;
    function seekFromPointer(ev) {
      const box = tl.getBoundingClientRect();
      const x = (ev.clientX - box.left) / box.width * TL.width;
      seek(tickAt(t0 + (x - TL.left) / tlPlotW * (t1 - t0)));
    }
    tl.addEventListener('pointerdown', function (ev) { dragging = true; pause(); seekFromPointer(ev); });
    tl.addEventListener('pointermove', function (ev) { if (dragging) seekFromPointer(ev); });
    window.addEventListener('pointerup', function () { dragging = false; });
  }

  function nearestZone(k) {
    let best = Infinity, zone = 0;
    data.people.forEach(function (p) {
      const d = Math.hypot(p.x[k] - data.robot.x[k], p.y[k] - data.robot.y[k]);
      if (d < best) { best = d; zone = p.true_radius; }
    });
    return zone;
  }

  // ------------------------------------------------------------------ side panel
  const table = document.querySelector('#people-table tbody');
  const rows = data.people.map(function (p) {
    const tr = html('tr', null, table);
    const who = html('td', null, tr);
    const sw = html('span', null, who, 'swatch');
    sw.style.background = C[p.emotion];
    who.appendChild(document.createTextNode('#' + p.id));
    html('td', p.emotion + ', ' + p.age, tr);
    html('td', fmt(p.true_radius, 2) + ' m', tr, 'num');
    return {planned: html('td', '', tr, 'num'), speed: html('td', '', tr, 'num'), distance: html('td', '', tr, 'num')};
  });
  if (data.people.length === 0) html('td', 'nobody in this episode', html('tr', null, table)).colSpan = 6;

  function legendItem(parent, draw, text) {
    const item = html('div', null, parent, 'item');
    const svg = el('svg', {width: 28, height: 16, viewBox: '0 0 28 16'}, null);
    draw(svg);
    item.appendChild(svg);
    html('span', text, item);
  }
  function drawLegend() {
    const box = document.getElementById('legend');
    legendItem(box, function (s) {
      el('circle', {cx: 14, cy: 8, r: 6, fill: '#ffffff', stroke: C.robot, 'stroke-width': 2}, s);
      el('line', {x1: 14, y1: 8, x2: 20, y2: 8, stroke: C.robot, 'stroke-width': 2}, s);
    }, 'robot footprint and heading');
    legendItem(box, function (s) { el('line', {x1: 2, y1: 8, x2: 26, y2: 8, stroke: C.robot, 'stroke-width': 1.5}, s); }, 'robot path so far');
    const present = {};
    data.people.forEach(function (p) { present[p.emotion] = true; });
    for (const e of ['happy', 'neutral', 'angry', 'unknown']) {
      if (!present[e]) continue;
      legendItem(box, function (s) {
        el('circle', {cx: 14, cy: 8, r: 7, fill: C[e], 'fill-opacity': 0.16, stroke: C[e], 'stroke-width': 1.5}, s);
        el('circle', {cx: 14, cy: 8, r: 3, fill: C[e]}, s);
      }, e + ': person and true zone');
    }
    if (anyPlanned)
      legendItem(box, function (s) { el('circle', {cx: 14, cy: 8, r: 7, fill: 'none', stroke: C.planned_zone, 'stroke-width': 1.5, 'stroke-dasharray': '4,3'}, s); },
                 'zone the robot planned with');
    if (walkers.some(function (w) { return w; }))
      legendItem(box, function (s) { el('line', {x1: 2, y1: 8, x2: 26, y2: 8, stroke: '#666666', 'stroke-width': 1, 'stroke-dasharray': '2,3'}, s); },
                 'walker path (whole episode)');
    if (hasPlans)
      legendItem(box, function (s) { el('line', {x1: 2, y1: 8, x2: 26, y2: 8, stroke: C.global_plan, 'stroke-width': 2, 'stroke-dasharray': '7,4'}, s); }, 'global plan');
    if (hasLocal)
      legendItem(box, function (s) { el('line', {x1: 2, y1: 8, x2: 26, y2: 8, stroke: C.local_trajectory, 'stroke-width': 3}, s); }, 'chosen local trajectory');
    if (hasTracks)
      legendItem(box, function (s) { el('path', {d: 'M14,3 L19,8 L14,13 L9,8 z', fill: 'none', stroke: C.predicted, 'stroke-width': 1.5}, s); },
                 'person as perceived (estimated position)');
    if (hasPredicted)
      legendItem(box, function (s) { el('line', {x1: 2, y1: 8, x2: 26, y2: 8, stroke: C.predicted, 'stroke-width': 1.5, 'stroke-dasharray': '1,3', 'stroke-linecap': 'round'}, s); },
                 'predicted path of a perceived person');
    legendItem(box, function (s) { el('rect', {x: 9, y: 3, width: 10, height: 10, fill: C.start}, s); }, 'start');
    if (data.goal)
      legendItem(box, function (s) { el('path', {d: 'M8,2 L20,14 M8,14 L20,2', stroke: C.goal, 'stroke-width': 2.5}, s); }, 'goal');
    // Without the navigator's diagnostics: say so; with them, name what the episode had none of (no local
    // trajectory with the carrot follower, no predicted path when nobody perceived walked).
    if (!hasPlans && !hasLocal && !hasTracks) {
      html('div', "not recorded in this episode: the navigator's global plan, local trajectory and predicted paths", box, 'item');
      return;
    }
    const none = [];
    if (!hasPlans) none.push('global plan');
    if (!hasLocal) none.push('local trajectory');
    if (!hasTracks) none.push('perceived people');
    else if (!hasPredicted) none.push('predicted paths (no perceived person walked)');
    if (none.length) html('div', 'none in this episode: ' + none.join(', '), box, 'item');
  }

  function drawEvents() {
    const list = document.getElementById('events');
    if (events.length === 0) { html('li', 'no zone entries, contacts or collisions', list, 'none'); return; }
    events.forEach(function (e) {
      const li = html('li', null, list);
      const b = html('button', 't = ' + fmt(data.t[e.tick], 1) + ' s: ' + e.text, li);
      b.type = 'button';
      b.addEventListener('click', function () { pause(); seek(e.tick); });
    });
  }

  // ------------------------------------------------------------------ rendering one tick
  let current = 0;
  const slider = document.getElementById('slider');
  const clock = document.getElementById('clock');
  const state = document.getElementById('replay-state');
  const robotTrailPts = data.t.map(function (t, k) { return px(data.robot.x[k]).toFixed(1) + ',' + py(data.robot.y[k]).toFixed(1); });
  const personTrailPts = data.people.map(function (p) {
    return p.x.map(function (x, k) { return px(x).toFixed(1) + ',' + py(p.y[k]).toFixed(1); });
  });

  function render(k) {
    current = k;
    const rx = px(data.robot.x[k]), ry = py(data.robot.y[k]);
    dyn.robot.setAttribute('transform', 'translate(' + rx.toFixed(2) + ',' + ry.toFixed(2) + ') rotate(' +
                           (-data.robot.yaw[k] * 180 / Math.PI).toFixed(2) + ')');
    dyn.robotTrail.setAttribute('points', robotTrailPts.slice(0, k + 1).join(' '));
    const anchors = [];
    const tracks = hasTracks ? data.tracks[k] : [];
    data.people.forEach(function (p, i) {
      const x = px(p.x[k]), y = py(p.y[k]);
      dyn.trueZones[i].setAttribute('cx', x.toFixed(2));
      dyn.trueZones[i].setAttribute('cy', y.toFixed(2));
      dyn.people[i].g.setAttribute('transform', 'translate(' + x.toFixed(2) + ',' + y.toFixed(2) + ')');
      const v = Math.hypot(p.vx[k], p.vy[k]);
      const a = dyn.people[i].arrow;
      a.setAttribute('visibility', v > 0.05 ? 'visible' : 'hidden');
      a.setAttribute('x1', x.toFixed(2)); a.setAttribute('y1', y.toFixed(2));
      a.setAttribute('x2', (x + p.vx[k] * scale).toFixed(2)); a.setAttribute('y2', (y - p.vy[k] * scale).toFixed(2));
      if (dyn.personTrails[i]) dyn.personTrails[i].setAttribute('points', personTrailPts[i].slice(0, k + 1).join(' '));
      anchors.push({x: x, y: y, r: Math.max(4, p.body_radius * scale), label: dyn.labels[i]});
      const row = rows[i];
      row.planned.textContent = p.planned[k] > 0 ? fmt(p.planned[k], 2) + ' m' : 'not perceived';
      row.speed.textContent = fmt(v, 2) + ' m/s';
      row.distance.textContent = fmt(Math.hypot(p.x[k] - data.robot.x[k], p.y[k] - data.robot.y[k]), 2) + ' m';
    });
    // Planned zones: around the perceived people when the navigator recorded them, else around each true person.
    let used = 0;
    if (hasTracks) {
      tracks.forEach(function (tr) {
        if (tr[2] <= 0) return;
        const c = plannedZone(used++);
        c.setAttribute('cx', px(tr[0]).toFixed(2)); c.setAttribute('cy', py(tr[1]).toFixed(2));
        c.setAttribute('r', (tr[2] * scale).toFixed(2)); c.setAttribute('visibility', 'visible');
      });
    } else {
      data.people.forEach(function (p) {
        if (p.planned[k] <= 0) return;
        const c = plannedZone(used++);
        c.setAttribute('cx', px(p.x[k]).toFixed(2)); c.setAttribute('cy', py(p.y[k]).toFixed(2));
        c.setAttribute('r', (p.planned[k] * scale).toFixed(2)); c.setAttribute('visibility', 'visible');
      });
    }
    for (let j = used; j < dyn.plannedZones.length; ++j) dyn.plannedZones[j].setAttribute('visibility', 'hidden');
    tracks.forEach(function (tr, j) {
      predictedLine(j);
      dyn.predicted[j].setAttribute('points', px(tr[0]).toFixed(1) + ',' + py(tr[1]).toFixed(1) + ' ' + flatPts(tr[3], 2));
      dyn.predicted[j].setAttribute('visibility', 'visible');
      dyn.trackMarks[j].setAttribute('transform', 'translate(' + px(tr[0]).toFixed(2) + ',' + py(tr[1]).toFixed(2) + ')');
      dyn.trackMarks[j].setAttribute('visibility', 'visible');
    });
    for (let j = tracks.length; j < dyn.predicted.length; ++j) {
      dyn.predicted[j].setAttribute('visibility', 'hidden');
      dyn.trackMarks[j].setAttribute('visibility', 'hidden');
    }
    const gp = data.global_plans.tick_path[k], lt = data.local_trajectories.tick_path[k];
    dyn.globalPlan.setAttribute('points', gp >= 0 ? flatPts(data.global_plans.paths[gp], 2) : '');
    dyn.localTrajectory.setAttribute('points', lt >= 0 ? flatPts(data.local_trajectories.paths[lt], 3) : '');
    anchors.push({x: rx, y: ry, r: Math.max(4, data.robot_radius * scale), label: dyn.labels[data.people.length]});
    placeLabels(anchors);

    const x = tx(data.t[k]);
    dyn.cursor.setAttribute('x1', x.toFixed(2)); dyn.cursor.setAttribute('x2', x.toFixed(2));
    dyn.siiDot.setAttribute('cx', x.toFixed(2)); dyn.siiDot.setAttribute('cy', siiY(data.sii[k]).toFixed(2));
    const d = data.nearest[k];
    dyn.distDot.setAttribute('visibility', d === null ? 'hidden' : 'visible');
    dyn.distDot.setAttribute('cx', x.toFixed(2)); dyn.distDot.setAttribute('cy', distY(d === null ? 0 : d).toFixed(2));
    slider.value = String(k);
    clock.textContent = 't = ' + fmt(data.t[k], 1) + ' s, SII ' + fmt(data.sii[k], 3) +
                        (d === null ? '' : ', nearest ' + fmt(d, 2) + ' m');
    state.dataset.tick = String(k);
    state.dataset.robotX = String(data.robot.x[k]);
    state.dataset.robotY = String(data.robot.y[k]);
  }

  function seek(k) { render(Math.max(0, Math.min(n - 1, Math.round(k)))); }

  // ------------------------------------------------------------------ playback
  const playButton = document.getElementById('play');
  const speed = document.getElementById('speed');
  let playing = false, simTime = 0, lastFrame = 0;
  function frame(now) {
    if (!playing) return;
    simTime += (now - lastFrame) / 1000 * Number(speed.value);
    lastFrame = now;
    const k = tickAt(simTime);
    if (k !== current) render(k);
    if (k >= n - 1) { pause(); return; }
    requestAnimationFrame(frame);
  }
  function play() {
    if (current >= n - 1) render(0);
    playing = true;
    simTime = data.t[current];
    lastFrame = performance.now();
    playButton.textContent = 'Pause';
    playButton.setAttribute('aria-label', 'Pause');
    state.dataset.playing = 'true';
    requestAnimationFrame(frame);
  }
  function pause() {
    playing = false;
    playButton.textContent = 'Play';
    playButton.setAttribute('aria-label', 'Play');
    state.dataset.playing = 'false';
  }
  playButton.addEventListener('click', function () { if (playing) pause(); else play(); });
  slider.addEventListener('input', function () { pause(); seek(Number(slider.value)); });
  document.addEventListener('keydown', function (ev) {
    if (ev.target && (ev.target.tagName === 'SELECT' || ev.target.tagName === 'INPUT')) return;
    if (ev.key === ' ') { ev.preventDefault(); if (playing) pause(); else play(); }
    else if (ev.key === 'ArrowRight') { pause(); seek(current + 1); }
    else if (ev.key === 'ArrowLeft') { pause(); seek(current - 1); }
  });

  // ------------------------------------------------------------------ self-test (for tests; harmless otherwise)
  function robotPixel() {
    const m = /translate\(([-\d.]+),([-\d.]+)\)/.exec(dyn.robot.getAttribute('transform'));
    return m ? [Number(m[1]), Number(m[2])] : null;
  }
  // Renders every tick through seek() and checks that the robot is drawn where the data says it is.
  function selfTest() {
    const keep = current;
    let rendered = 0, misplaced = 0, labelOverlaps = 0;
    for (let k = 0; k < n; ++k) {
      seek(k);
      ++rendered;
      const p = robotPixel();
      if (!p || Math.abs(p[0] - px(data.robot.x[k])) > 0.01 || Math.abs(p[1] - py(data.robot.y[k])) > 0.01) ++misplaced;
      const boxes = dyn.labels.map(function (l) { return l.box; });
      for (let i = 0; i < boxes.length; ++i)
        for (let j = 0; j < i; ++j)
          if (Math.min(boxes[i].x1, boxes[j].x1) > Math.max(boxes[i].x0, boxes[j].x0) &&
              Math.min(boxes[i].y1, boxes[j].y1) > Math.max(boxes[i].y0, boxes[j].y0)) ++labelOverlaps;
    }
    seek(keep);
    return {ticks: n, rendered: rendered, misplaced: misplaced, label_overlaps: labelOverlaps};
  }

  // ------------------------------------------------------------------ start
  document.getElementById('summary').textContent = data.summary;
  slider.max = String(n - 1);
  drawStatic();
  createDynamic();
  drawTimeline();
  drawLegend();
  drawEvents();
  render(0);
  state.dataset.ticksLoaded = String(ticksLoaded);
  state.dataset.events = String(events.length);
  state.dataset.ready = 'true';
  window.emonavReplay = {tickCount: n, seek: seek, currentTick: function () { return current; }, robotPixel: robotPixel,
                         mapPixel: function (x, y) { return [px(x), py(y)]; }, play: play, pause: pause, selfTest: selfTest};
})();
