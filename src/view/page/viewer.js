// kerf view: draws the plan from the page's data block, then pans, zooms, explains and plays it.
// Plain script, no framework, no network. World points (x, y) mm are drawn at (x, -y) so that
// y is up; marks and text are drawn in screen pixels, scaled by the current mm per pixel.
(function () {
  "use strict";

  const SVGNS = "http://www.w3.org/2000/svg";
  const WHEEL_ZOOM_RATE = 0.0015; // per wheel delta unit: a notch (100) zooms by about 16 %
  const FIT_MARGIN_PX = 30; // room around the drawing for marks when fitted
  const SCALEBAR_TARGET_PX = 120; // the scale bar's length is a round number near this
  const ZOOM_SELECTION_MIN_MM = 20; // zooming to a tiny item still shows its surroundings
  const PIECE_ROWS = 200; // kerf is revealed in pieces of at most this many rows
  const ORDER_OFFSET_PX = 17; // order numbers sit this far off the curve, in the waste
  const STEP_S = 1; // arrow keys step the slider by this much (shift: ten times)
  const ERROR_BINS = 8; // colours of the cross-track scale
  const REVERSE_OFFSET_PX = 3; // reverse moves sit this far beside their kerf (the report: 2.6 pt)
  const REOFFSET_RATIO = 0.05; // reverse moves are placed again after a zoom by more than this
  const WORST_ZOOM_MM = 50; // a worst spot is shown with this much around it

  const data = JSON.parse(document.getElementById("kerf-data").textContent);
  const pal = data.palette;
  const svg = document.getElementById("map");
  const layers = {};
  for (const g of svg.querySelectorAll("g[id^=l-]")) layers[g.id.slice(2)] = g;
  for (const k of Object.keys(pal)) document.documentElement.style.setProperty("--" + k, pal[k]);

  const TYPE_NAMES = { O: "Outside", C: "Convex", I: "Interior", S: "Saw-tooth", L: "Link" };
  const marks = []; // {el, x, y, rot}: redrawn at a fixed pixel size on every zoom
  const view = { cx: 0, cy: 0, scale: 1 }; // centre in world mm (x, -y), px per mm
  const traj = data.traj;
  const run = data.run;
  const duration = traj && traj.t.length ? traj.t[traj.t.length - 1] : 0;
  let selected = null; // {kind, index, el, bbox}
  let time = duration;
  let playing = false;

  // ---------- formatting ----------
  function lengthText(mm) {
    return Math.abs(mm) >= 1000 ? (mm / 1000).toFixed(3) + " m" : mm.toFixed(1) + " mm";
  }
  function timeText(s) {
    if (s < 0) return "-";
    if (s < 60) return s.toFixed(1) + " s";
    const m = Math.floor(s / 60);
    return m + " min " + (s - 60 * m).toFixed(1).padStart(4, "0") + " s";
  }
  function pointText(p) {
    return "(" + p[0].toFixed(1) + ", " + p[1].toFixed(1) + ") mm";
  }

  // ---------- building the drawing ----------
  function el(name, attrs, parent) {
    const e = document.createElementNS(SVGNS, name);
    for (const k in attrs) e.setAttribute(k, attrs[k]);
    if (parent) parent.appendChild(e);
    return e;
  }
  function pathData(flat, closed, from, to) {
    const n = flat.length / 2;
    const a = from || 0, b = to === undefined ? n : to;
    if (b - a < 1) return "";
    const parts = ["M" + flat[2 * a] + " " + -flat[2 * a + 1]];
    for (let i = a + 1; i < b; i++) parts.push("L" + flat[2 * i] + " " + -flat[2 * i + 1]);
    if (closed) parts.push("Z");
    return parts.join("");
  }
  function bboxOf(flat, box) {
    box = box || { x0: Infinity, y0: Infinity, x1: -Infinity, y1: -Infinity };
    for (let i = 0; i + 1 < flat.length; i += 2) {
      box.x0 = Math.min(box.x0, flat[i]);
      box.x1 = Math.max(box.x1, flat[i]);
      box.y0 = Math.min(box.y0, flat[i + 1]);
      box.y1 = Math.max(box.y1, flat[i + 1]);
    }
    return box;
  }
  // A mark is drawn in pixels about its point; only its `turn` child turns with the heading.
  function addMark(g, x, y, rot, layer) {
    g.classList.add("mark");
    (layer || layers.marks).appendChild(g);
    const m = { el: g, turn: g.querySelector(".turn"), x: x, y: y, rot: rot || 0 };
    marks.push(m);
    return m;
  }
  function drawPlan() {
    for (const c of data.closure) el("path", { d: pathData(c, true), class: "closure" }, layers.closure);
    for (const l of data.loops) el("path", { d: pathData(l.pts, true), class: "target" }, layers.target);
    data.sections.forEach(function (s, i) {
      el("path", { d: pathData(s.pts, false), class: "section", stroke: pal[s.type], "data-kind": "section", "data-index": i,
                   "data-type": s.type }, layers.sections);
    });
    data.links.forEach(function (l, i) {
      const g = el("g", { class: "link", "data-kind": "link", "data-index": i }, layers.links);
      const d = pathData(l.pts, false);
      el("path", { d: d, class: "link-edge" }, g);
      el("path", { d: d, class: "link-core" }, g);
      el("path", { d: d, class: "hit" }, g);
    });
    data.unreachable.forEach(function (u, i) {
      el("path", { d: pathData(u.pts, false), class: "unreachable", "data-kind": "unreachable", "data-index": i }, layers.unreach);
      if (u.relief_cut.length) el("path", { d: pathData(u.relief_cut, false), class: "relief" }, layers.unreach);
      if (u.pilot_hole) pilotMark(u.pilot_hole, false);
    });
    for (const h of data.pilot_holes) pilotMark(h.at, true);
    drawOrderMarks();
    drawStart();
  }
  function pilotMark(at, used) {
    const g = el("g", {});
    el("circle", { r: 6, style: "fill:" + (used ? pal.P : "#fff") + ";stroke:" + pal.P + ";stroke-width:1.6" }, g);
    el("path", { d: "M-4 0H4M0 -4V4", style: "stroke:" + (used ? "#fff" : pal.P) + ";stroke-width:1.4" }, g);
    addMark(g, at[0], at[1]);
  }
  // The middle of a polyline and the direction there.
  function middleOf(flat) {
    const n = flat.length / 2;
    if (n < 2) return null;
    let total = 0;
    for (let i = 1; i < n; i++) total += Math.hypot(flat[2 * i] - flat[2 * i - 2], flat[2 * i + 1] - flat[2 * i - 1]);
    let s = 0;
    for (let i = 1; i < n; i++) {
      const dx = flat[2 * i] - flat[2 * i - 2], dy = flat[2 * i + 1] - flat[2 * i - 1], d = Math.hypot(dx, dy);
      if (s + d >= total / 2 && d > 0) {
        const u = (total / 2 - s) / d;
        return { x: flat[2 * i - 2] + u * dx, y: flat[2 * i - 1] + u * dy, dx: dx / d, dy: dy / d };
      }
      s += d;
    }
    return null;
  }
  function drawOrderMarks() {
    data.sections.forEach(function (s) {
      if (s.order < 0) return;
      const m = middleOf(s.pts);
      if (!m) return;
      const g = el("g", {});
      // The waste is on the right of the loop as the Outline orients it (outer CCW, holes CW).
      const ox = m.dy * ORDER_OFFSET_PX, oy = -m.dx * ORDER_OFFSET_PX;
      const inner = el("g", { transform: "translate(" + ox + " " + -oy + ")" }, g);
      el("circle", { r: 8, style: "fill:#fff;stroke:" + pal[s.type] + ";stroke-width:1.6" }, inner);
      const t = el("text", { style: "fill:#000" }, inner);
      t.textContent = String(s.order + 1);
      addMark(g, m.x, m.y);
    });
  }
  function drawStart() {
    if (!traj || !traj.t.length) return;
    const g = el("g", {});
    el("circle", { r: 7, style: "fill:#fff;stroke:#000;stroke-width:1.6" }, g);
    el("circle", { r: 3, style: "fill:#000" }, g);
    el("path", { d: "M7 0H22M17 -4L22 0L17 4", class: "turn", style: "stroke:#000;stroke-width:1.6" }, g);
    const t = el("text", { x: 0, y: 16, style: "fill:#000;font-weight:bold" }, g);
    t.textContent = "START";
    addMark(g, traj.x[0], traj.y[0], traj.th[0]);
  }

  // The trajectory, as pieces of runs of one kind, section, direction and cut.
  const pieces = [];
  function drawKerf() {
    if (!traj) return;
    const n = traj.t.length;
    const splits = function (a, i) {
      const turned = traj.dir[i] !== traj.dir[a] && traj.dir[i] !== 0 && traj.dir[a] !== 0;
      return traj.kind[i] !== traj.kind[a] || traj.sec[i] !== traj.sec[a] || traj.cut[i] !== traj.cut[a] || turned ||
        i - a >= PIECE_ROWS;
    };
    let a = 0;
    for (let i = 1; i < n; i++) {
      if (!splits(a, i)) continue;
      addPiece(a, i); // a piece ends on the next one's first row, so the kerf has no gaps
      a = i;
    }
    if (n > 0) addPiece(a, n - 1);
  }
  function addPiece(a, b) {
    let dir = 0;
    for (let k = a; k <= b && !dir; k++) dir = traj.dir[k];
    const kind = traj.kind[a];
    const p = el("path", { class: dir < 0 ? "kerf reverse" : "kerf", stroke: kind === "L" ? pal.Ledge : pal[kind] }, layers.kerf);
    pieces.push({ a: a, b: b, t0: traj.t[a], t1: traj.t[b], el: p, shown: -1, reverse: dir < 0 });
  }
  function flatRange(a, b, extra) {
    const flat = [];
    for (let i = a; i <= b; i++) flat.push(traj.x[i], traj.y[i]);
    if (extra) flat.push(extra.x, extra.y);
    return flat;
  }
  // A reverse move is drawn beside the kerf it retraces, on its left as the blade backs out,
  // as in the report, so both stay visible: each point moves along the left normal.
  function besideKerf(flat) {
    const n = flat.length / 2, off = REVERSE_OFFSET_PX / view.scale, out = new Array(flat.length);
    for (let i = 0; i < n; i++) {
      const a = Math.max(0, i - 1), b = Math.min(n - 1, i + 1);
      const dx = flat[2 * b] - flat[2 * a], dy = flat[2 * b + 1] - flat[2 * a + 1], d = Math.hypot(dx, dy);
      out[2 * i] = flat[2 * i] + (d > 0 ? -dy / d * off : 0);
      out[2 * i + 1] = flat[2 * i + 1] + (d > 0 ? dx / d * off : 0);
    }
    return out;
  }
  function pieceData(p, flat) { return pathData(p.reverse ? besideKerf(flat) : flat, false); }
  function showKerf(t) {
    for (const p of pieces) {
      if (t >= p.t1) {
        if (p.shown !== 2) { p.el.setAttribute("d", pieceData(p, flatRange(p.a, p.b))); p.shown = 2; }
      } else if (t < p.t0) {
        if (p.shown !== 0) { p.el.setAttribute("d", ""); p.shown = 0; }
      } else {
        const i = indexAt(t);
        p.el.setAttribute("d", pieceData(p, flatRange(p.a, Math.max(p.a, Math.min(i, p.b)), poseAt(t))));
        p.shown = 1;
      }
    }
  }
  // The offset is in pixels: after a zoom the reverse moves are placed again.
  let offsetScale = 0;
  function replaceReverses() {
    if (!traj || Math.abs(view.scale / offsetScale - 1) < REOFFSET_RATIO) return;
    offsetScale = view.scale;
    for (const p of pieces) if (p.reverse) p.shown = -1;
    showKerf(time);
  }

  // ---------- the trajectory at a time ----------
  function upperIndex(arr, t) { // last i with arr[i] <= t
    let lo = 0, hi = arr.length - 1;
    if (t <= arr[0]) return 0;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (arr[mid] <= t) lo = mid; else hi = mid - 1;
    }
    return lo;
  }
  function indexAt(t) { return upperIndex(traj.t, t); }
  function poseAt(t) {
    const i = indexAt(t), j = Math.min(i + 1, traj.t.length - 1);
    const span = traj.t[j] - traj.t[i];
    const u = span > 0 ? Math.min(1, Math.max(0, (t - traj.t[i]) / span)) : 0;
    const lerp = function (c) { return c[i] + u * (c[j] - c[i]); };
    return { x: lerp(traj.x), y: lerp(traj.y), th: lerp(traj.th), v: lerp(traj.v), i: i,
             kind: traj.kind[i], sec: traj.sec[i], dir: traj.dir[i] };
  }
  function stopAt(t) {
    for (const s of data.stops) if (t >= s.t0 && t < s.t1) return s;
    return null;
  }

  // ---------- the run overlay ----------
  let robotMark = null, refMark = null;
  function errorColour(k) { // green through yellow to red
    const u = k / (ERROR_BINS - 1);
    const r = Math.round(u < 0.5 ? 60 + 390 * u : 235), g = Math.round(u < 0.5 ? 170 + 40 * u : 190 - 300 * (u - 0.5));
    return "rgb(" + r + "," + Math.max(30, g) + ",40)";
  }
  function drawRun() {
    if (!run || !run.t.length) return;
    let worst = 0;
    for (const e of run.e) worst = Math.max(worst, Math.abs(e));
    const top = worst > 0 ? worst : 1;
    drawRunPath(top);
    drawRunScale(top);
    robotMark = bladeMark("#0a7", "robot");
    refMark = bladeMark("#555", "reference");
    robotMark.el.id = "robot";
    refMark.el.id = "reference";
    document.getElementById("show-run").addEventListener("change", function (e) {
      const show = e.target.checked ? "" : "none";
      for (const g of [layers.run, robotMark.el, refMark.el]) g.style.display = show;
    });
    listWorst();
  }
  // The logged path, one path per stretch in one colour bin of |cross-track|.
  function drawRunPath(top) {
    const bin = function (i) { return Math.min(ERROR_BINS - 1, Math.floor(Math.abs(run.e[i]) / top * ERROR_BINS)); };
    let a = 0;
    for (let i = 1; i <= run.t.length; i++) {
      if (i < run.t.length && bin(i) === bin(a)) continue;
      const b = Math.min(i, run.t.length - 1);
      const flat = [];
      for (let k = a; k <= b; k++) flat.push(run.x[k], run.y[k]);
      el("path", { d: pathData(flat, false), class: "runseg", stroke: errorColour(bin(a)) }, layers.run);
      a = i;
    }
  }
  function drawRunScale(top) {
    const box = document.getElementById("runscale");
    box.hidden = false;
    let ramp = "";
    for (let k = 0; k < ERROR_BINS; k++) ramp += '<span style="background:' + errorColour(k) + '"></span>';
    box.innerHTML = "<div>" + run.kind + ": |cross-track| mm</div><div class=ramp>" + ramp + "</div><div class=ends><span>0</span><span>" +
      (top / 2).toFixed(1) + "</span><span>" + top.toFixed(1) + "</span></div>" +
      '<label><input type="checkbox" id="show-run" checked> show the run</label>';
  }
  function listWorst() {
    const list = document.getElementById("worst");
    document.getElementById("worst-box").hidden = false;
    run.worst.forEach(function (w) {
      const li = document.createElement("li");
      li.textContent = (w.e >= 0 ? "+" : "") + w.e.toFixed(1) + " mm at t " + timeText(w.progress) + " " + pointText([w.x, w.y]);
      li.onclick = function () {
        setTime(w.progress);
        zoomTo({ x0: w.x - WORST_ZOOM_MM, x1: w.x + WORST_ZOOM_MM, y0: w.y - WORST_ZOOM_MM, y1: w.y + WORST_ZOOM_MM });
      };
      list.appendChild(li);
    });
  }
  // The logged pose at plan time t: between the rows tracking the plan times either side.
  function runPoseAt(t) {
    const i = upperIndex(run.p, t), j = Math.min(i + 1, run.p.length - 1);
    const span = run.p[j] - run.p[i];
    const u = span > 0 && t > run.p[i] ? Math.min(1, (t - run.p[i]) / span) : 0;
    const lerp = function (c) { return c[i] + u * (c[j] - c[i]); };
    const pose = { i: i, x: lerp(run.x), y: lerp(run.y), th: lerp(run.th), t: lerp(run.t), e: lerp(run.e) };
    if (run.has_ref) { pose.xr = lerp(run.xr); pose.yr = lerp(run.yr); pose.thr = lerp(run.thr); }
    return pose;
  }

  // ---------- the blade ----------
  function bladeMark(colour, label) {
    const g = el("g", {});
    const turn = el("g", { class: "turn" }, g);
    el("path", { d: "M18 0L-9 -9L-4 0L-9 9Z", style: "fill:" + colour + ";stroke:#fff;stroke-width:1.5" }, turn);
    el("circle", { r: 2.5, style: "fill:#fff;stroke:" + colour + ";stroke-width:1.2" }, turn);
    if (label) {
      const t = el("text", { x: 0, y: -15, style: "fill:" + colour + ";font-weight:bold" }, g);
      t.textContent = label;
    }
    return addMark(g, 0, 0, 0, layers.blade);
  }
  const blade = traj ? bladeMark("#c00000", null) : null;
  let stopRing = null; // shown round the blade while it stands still
  if (blade) {
    blade.el.id = "blade";
    stopRing = el("circle", { r: 16, class: "stop-ring" }, blade.el);
  }

  // ---------- pan and zoom ----------
  function size() { return { w: svg.clientWidth || 800, h: svg.clientHeight || 600 }; }
  function applyView() {
    const s = size();
    const w = s.w / view.scale, h = s.h / view.scale;
    svg.setAttribute("viewBox", [view.cx - w / 2, view.cy - h / 2, w, h].join(" "));
    const k = 1 / view.scale;
    for (const m of marks) placeMark(m, k);
    scaleBar();
    replaceReverses();
  }
  function placeMark(m, k) {
    m.el.setAttribute("transform", "translate(" + m.x + " " + -m.y + ") scale(" + k + ")");
    if (m.turn) m.turn.setAttribute("transform", "rotate(" + (-m.rot * 180 / Math.PI) + ")");
  }
  function scaleBar() {
    const target = SCALEBAR_TARGET_PX / view.scale;
    const p = Math.pow(10, Math.floor(Math.log10(target)));
    let len = p;
    for (const f of [1, 2, 5, 10]) if (f * p <= target) len = f * p;
    document.getElementById("scalebar-bar").style.width = len * view.scale + "px";
    document.getElementById("scalebar-label").textContent = len >= 1000 ? len / 1000 + " m" : len >= 1 ? len + " mm" : len.toPrecision(1) + " mm";
  }
  function zoomTo(box) {
    const s = size();
    const w = Math.max(box.x1 - box.x0, ZOOM_SELECTION_MIN_MM), h = Math.max(box.y1 - box.y0, ZOOM_SELECTION_MIN_MM);
    view.scale = Math.min((s.w - 2 * FIT_MARGIN_PX) / w, (s.h - 2 * FIT_MARGIN_PX) / h);
    if (!(view.scale > 0) || !isFinite(view.scale)) view.scale = 1;
    view.cx = (box.x0 + box.x1) / 2;
    view.cy = -(box.y0 + box.y1) / 2;
    applyView();
  }
  function everything() {
    let box;
    for (const l of data.loops) box = bboxOf(l.pts, box);
    for (const c of data.closure) box = bboxOf(c, box);
    if (traj) {
      const flat = [];
      for (let i = 0; i < traj.x.length; i++) flat.push(traj.x[i], traj.y[i]);
      box = bboxOf(flat, box);
    }
    for (const u of data.unreachable) { box = bboxOf(u.relief_cut, box); if (u.pilot_hole) box = bboxOf(u.pilot_hole, box); }
    if (!box || !isFinite(box.x0)) box = { x0: -50, y0: -50, x1: 50, y1: 50 };
    return box;
  }
  const fullBox = everything();
  function fit() { zoomTo(fullBox); }
  function zoomAt(px, py, factor) {
    const s = size();
    const wx = view.cx + (px - s.w / 2) / view.scale, wy = view.cy + (py - s.h / 2) / view.scale;
    view.scale *= factor;
    view.cx = wx - (px - s.w / 2) / view.scale;
    view.cy = wy - (py - s.h / 2) / view.scale;
    applyView();
  }
  function local(e) {
    const r = svg.getBoundingClientRect();
    return { x: e.clientX - r.left, y: e.clientY - r.top };
  }
  svg.addEventListener("wheel", function (e) {
    e.preventDefault();
    const p = local(e);
    zoomAt(p.x, p.y, Math.exp(-e.deltaY * WHEEL_ZOOM_RATE));
  }, { passive: false });
  const pointers = new Map();
  let gesture = null, moved = false;
  svg.addEventListener("pointerdown", function (e) {
    pointers.set(e.pointerId, local(e));
    svg.setPointerCapture(e.pointerId);
    gesture = null;
    moved = false;
  });
  // One pointer pans; two pinch: zoom about their midpoint and follow it.
  function onPointerMove(e) {
    if (!pointers.has(e.pointerId)) return;
    const before = Array.from(pointers.values());
    pointers.set(e.pointerId, local(e));
    const after = Array.from(pointers.values());
    if (after.length === 1) {
      const dx = after[0].x - before[0].x, dy = after[0].y - before[0].y;
      if (Math.abs(dx) + Math.abs(dy) > 0) moved = true;
      svg.classList.add("dragging");
      view.cx -= dx / view.scale;
      view.cy -= dy / view.scale;
      applyView();
    } else if (after.length === 2) {
      moved = true;
      const d0 = Math.hypot(before[0].x - before[1].x, before[0].y - before[1].y);
      const d1 = Math.hypot(after[0].x - after[1].x, after[0].y - after[1].y);
      const m0 = { x: (before[0].x + before[1].x) / 2, y: (before[0].y + before[1].y) / 2 };
      const m1 = { x: (after[0].x + after[1].x) / 2, y: (after[0].y + after[1].y) / 2 };
      view.cx -= (m1.x - m0.x) / view.scale;
      view.cy -= (m1.y - m0.y) / view.scale;
      if (d0 > 0 && d1 > 0) zoomAt(m1.x, m1.y, d1 / d0); else applyView();
    }
  }
  svg.addEventListener("pointermove", onPointerMove);
  function pointerEnd(e) {
    pointers.delete(e.pointerId);
    if (!pointers.size) svg.classList.remove("dragging");
  }
  svg.addEventListener("pointerup", pointerEnd);
  svg.addEventListener("pointercancel", pointerEnd);
  window.addEventListener("resize", applyView);

  // ---------- explaining what is under the pointer ----------
  function describe(kind, i) {
    if (kind === "section") {
      const s = data.sections[i];
      const order = s.order >= 0 ? "cut " + (s.order + 1) + " of " + data.sections.filter(function (q) { return q.order >= 0; }).length : "never cut";
      const dir = s.direction > 0 ? "along the loop" : s.direction < 0 ? "against the loop" : "not followed";
      return { title: "Section " + s.id + ": " + TYPE_NAMES[s.type] + " (" + s.type + ")",
               lines: ["length " + lengthText(s.length), "loop " + s.loop, "order: " + order, "direction: " + dir,
                       "time " + timeText(s.time)] };
    }
    if (kind === "link") {
      const l = data.links[i];
      return { title: "Link " + l.id + ": " + l.kind,
               lines: ["length " + lengthText(l.length), "from section " + l.from + " to section " + l.to,
                       l.t0 >= 0 ? "time " + timeText(l.t0) + " to " + timeText(l.t1) + " (" + timeText(l.t1 - l.t0) + ")" : "not on the trajectory"] };
    }
    const u = data.unreachable[i];
    const remedy = [];
    if (u.pilot_hole) remedy.push("drill a pilot hole at " + pointText(u.pilot_hole));
    if (u.relief_cut.length >= 4) remedy.push("relief cut from " + pointText(u.relief_cut.slice(0, 2)) + " to " + pointText(u.relief_cut.slice(-2)));
    return { title: "Unreachable stretch " + (i + 1) + ": not cut",
             lines: ["length " + lengthText(u.length), "loop " + u.loop, "why: " + (u.reason || "not given"),
                     "remedy: " + (remedy.length ? remedy.join("; ") : "see the reason")] };
  }
  function showInfo(kind, i) {
    const body = document.getElementById("info-body");
    body.classList.remove("muted");
    const d = describe(kind, i);
    body.textContent = "";
    const b = document.createElement("b");
    b.textContent = d.title;
    body.appendChild(b);
    body.appendChild(document.createTextNode("\n" + d.lines.join("\n")));
  }
  function itemAt(target) {
    const e = target.closest ? target.closest("[data-kind]") : null;
    return e ? { kind: e.getAttribute("data-kind"), index: Number(e.getAttribute("data-index")), el: e } : null;
  }
  svg.addEventListener("mouseover", function (e) {
    const it = itemAt(e.target);
    if (it) showInfo(it.kind, it.index);
  });
  svg.addEventListener("mouseout", function (e) {
    if (itemAt(e.target) && selected) showInfo(selected.kind, selected.index);
  });
  svg.addEventListener("click", function (e) {
    if (moved) return;
    const it = itemAt(e.target);
    select(it);
  });
  function itemBox(kind, i) {
    const item = kind === "section" ? data.sections[i] : kind === "link" ? data.links[i] : data.unreachable[i];
    return bboxOf(item.pts);
  }
  // The selection is a wide halo under its item (a CSS filter would be re-rendered at every
  // zoom step, which is slow when zoomed in on it).
  function select(it) {
    layers.highlight.textContent = "";
    for (const li of document.querySelectorAll("ol.items li.selected")) li.classList.remove("selected");
    selected = it;
    document.getElementById("zoom-sel").disabled = !it;
    if (!it) return;
    const item = it.kind === "section" ? data.sections[it.index] : it.kind === "link" ? data.links[it.index] : data.unreachable[it.index];
    el("path", { d: pathData(item.pts, false), class: "highlight" }, layers.highlight);
    const li = document.querySelector('ol.items li[data-kind="' + it.kind + '"][data-index="' + it.index + '"]');
    if (li) li.classList.add("selected");
    showInfo(it.kind, it.index);
  }
  function elementOf(kind, i) {
    return svg.querySelector('[data-kind="' + kind + '"][data-index="' + i + '"]');
  }
  function fillList(id, kind, items, label, order) {
    const ol = document.getElementById(id);
    const shown = items.map(function (item, i) { return i; });
    if (order) shown.sort(function (a, b) { return order(items[a]) - order(items[b]) || a - b; });
    shown.forEach(function (i) {
      const item = items[i];
      const li = document.createElement("li");
      li.setAttribute("data-kind", kind);
      li.setAttribute("data-index", i);
      li.innerHTML = label(item, i);
      li.onclick = function () {
        select({ kind: kind, index: i, el: elementOf(kind, i) });
        const b = itemBox(kind, i);
        if (isFinite(b.x0)) zoomTo(b);
      };
      ol.appendChild(li);
    });
    if (!items.length) ol.parentNode.hidden = kind !== "section";
  }
  function swatch(colour) { return '<span class="swatch" style="background:' + colour + '"></span>'; }
  function fillSide() {
    fillList("list-sections", "section", data.sections, function (s) {
      return swatch(pal[s.type]) + (s.order >= 0 ? "#" + (s.order + 1) + " " : "not cut: ") + TYPE_NAMES[s.type] + " " + s.id + ", " + lengthText(s.length);
    }, function (s) { return s.order >= 0 ? s.order : Infinity; }); // in cutting order, the uncut last
    fillList("list-links", "link", data.links, function (l) { return swatch(pal.L) + "link " + l.id + " " + l.kind + ", " + lengthText(l.length); });
    fillList("list-unreach", "unreachable", data.unreachable, function (u, i) { return swatch(pal.U) + "stretch " + (i + 1) + ", " + lengthText(u.length); });
    const legend = [["O", "Outside: follows the curve"], ["C", "Convex: straight cuts, turns in waste"],
      ["I", "Interior: in from the closure, reverse out"], ["S", "Saw-tooth: branch in, reverse out"],
      ["L", "Dubins link through waste"], ["R", "reverse move (dashed)"], ["U", "unreachable, not cut"],
      ["P", "pilot hole (filled: drilled)"], ["X", "relief cut (dashed)"], ["K", "closure curve (dashed)"], ["T", "target curve"]];
    document.getElementById("legend").innerHTML = legend.map(function (e) { return "<div>" + swatch(pal[e[0]]) + e[1] + "</div>"; }).join("");
    const warn = document.getElementById("warnings");
    for (const w of data.warnings) { const li = document.createElement("li"); li.textContent = w; warn.appendChild(li); }
    if (!data.warnings.length) document.getElementById("warn-box").hidden = true;
    const s = data.summary;
    document.getElementById("title").textContent = s.source || "plan";
    document.getElementById("summary").textContent = "Rmin " + s.rmin + " mm, feed " + s.feed + " mm/s" + (s.kerf ? ", kerf " + s.kerf + " mm" : "") +
      "; " + data.sections.length + " sections; cut " + lengthText(s.cutting) + ", reversed " + lengthText(s.reversing) + ", links " + lengthText(s.link) +
      "; " + timeText(s.duration) + "; " + (s.complete ? "complete" : data.unreachable.length + " unreachable stretches") +
      (s.rows ? "; trajectory " + s.rows + " rows (" + s.rows_shown + " drawn)" : "");
  }

  // ---------- time ----------
  const slider = document.getElementById("slider");
  const speed = document.getElementById("speed");
  function setTime(t) {
    time = Math.min(Math.max(0, t), duration);
    slider.value = String(time);
    svg.classList.toggle("scrubbing", time < duration);
    if (!traj) return;
    showKerf(time);
    const p = poseAt(time);
    blade.x = p.x; blade.y = p.y; blade.rot = p.th;
    placeMark(blade, 1 / view.scale);
    let text = bladeText(p);
    if (run && run.t.length) text += "\n" + placeRun(p);
    document.getElementById("readout").textContent = text;
    document.getElementById("clock").textContent = timeText(time) + " / " + timeText(duration);
  }
  // t, speed, section and state (with the stop or dwell under way) of the blade at pose p.
  function bladeText(p) {
    const stop = stopAt(time);
    let state = p.dir > 0 ? "cutting forward" : p.dir < 0 ? "reversing" : "stopped";
    if (p.kind === "L" && p.dir !== 0) state = "linking";
    if (stop) state = (stop.reversal ? "dwell before reversing" : "stopped") + " (" + timeText(stop.t1 - stop.t0) + ")";
    stopRing.classList.toggle("on", !!stop);
    stopRing.classList.toggle("dwell", !!stop && stop.reversal);
    const sec = p.sec >= 0 ? "section " + p.sec + " " + TYPE_NAMES[p.kind] : "link (section -1)";
    return "t " + time.toFixed(2) + " s\nspeed " + Math.abs(p.v).toFixed(1) + " mm/s\n" + sec + "\n" + state;
  }
  // The robot and its reference at the logged row tracking the slider's time.
  function placeRun(p) {
    const r = runPoseAt(time);
    robotMark.x = r.x; robotMark.y = r.y; robotMark.rot = r.th;
    if (run.has_ref) { refMark.x = r.xr; refMark.y = r.yr; refMark.rot = r.thr; }
    else { refMark.x = p.x; refMark.y = p.y; refMark.rot = p.th; }
    placeMark(robotMark, 1 / view.scale);
    placeMark(refMark, 1 / view.scale);
    return "run t " + r.t.toFixed(2) + " s, " + run.statuses[run.st[r.i]] + "\ncross-track " + r.e.toFixed(2) + " mm";
  }
  let lastFrame = 0;
  function frame(now) {
    if (!playing) return;
    const dt = lastFrame ? (now - lastFrame) / 1000 : 0;
    lastFrame = now;
    setTime(time + dt * Number(speed.value));
    if (time >= duration) { togglePlay(false); return; }
    requestAnimationFrame(frame);
  }
  function togglePlay(on) {
    playing = on === undefined ? !playing : on;
    document.getElementById("play").innerHTML = playing ? "&#10074;&#10074;" : "&#9654;";
    if (playing) {
      if (time >= duration) setTime(0);
      lastFrame = 0;
      requestAnimationFrame(frame);
    }
  }
  slider.max = String(duration);
  slider.step = String(Math.max(duration / 10000, 0.001));
  slider.addEventListener("input", function () { setTime(Number(slider.value)); });
  document.getElementById("play").onclick = function () { togglePlay(); };
  document.getElementById("fit").onclick = fit;
  document.getElementById("zoom-sel").onclick = function () { if (selected) zoomTo(itemBox(selected.kind, selected.index)); };
  document.addEventListener("keydown", function (e) {
    if (e.target && e.target.tagName === "SELECT") return;
    if (e.key === " ") { e.preventDefault(); togglePlay(); }
    else if (e.key === "ArrowRight" || e.key === "ArrowUp") { e.preventDefault(); setTime(time + STEP_S * (e.shiftKey ? 10 : 1)); }
    else if (e.key === "ArrowLeft" || e.key === "ArrowDown") { e.preventDefault(); setTime(time - STEP_S * (e.shiftKey ? 10 : 1)); }
    else if (e.key === "f" || e.key === "F") fit();
  });
  if (!traj) document.getElementById("player").hidden = true;

  // ---------- start ----------
  drawPlan();
  drawKerf();
  drawRun();
  fillSide();
  fit();
  setTime(duration);

  // For tests and scripts: where a world point is on the screen, and the blade's pose.
  window.kerfView = {
    ready: true,
    readyMs: performance.now(), // since navigation started: the time to interactive
    duration: duration,
    setTime: setTime,
    fit: fit,
    toScreen: function (x, y) {
      const r = svg.getBoundingClientRect(), s = size();
      return { x: r.left + s.w / 2 + (x - view.cx) * view.scale, y: r.top + s.h / 2 + (-y - view.cy) * view.scale };
    },
    blade: function () { return blade ? { x: blade.x, y: blade.y, theta: blade.rot } : null; },
    time: function () { return time; }
  };
})();
