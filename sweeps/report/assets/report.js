// snakesweep report page (written by `snakesweep report`, sweeps/report/report.hpp). Draws the
// phase diagram from data/summary.js and, when a cell is clicked, loads data/run_<id>.js
// and draws that run: parameters, label with evidence, omega(t), spectra, ground trace.
// Plain JavaScript and SVG: no library, no server, no network.
"use strict";
(function () {
  const SVGNS = "http://www.w3.org/2000/svg";
  // The labels' colours and meanings come with the data: the program's one label table
  // (S.label_table, `snakesweep keys --labels --json`), filled in when the summary arrives.
  const LABEL_COLOURS = {}, LABEL_MEANINGS = {};
  const STATUS_COLOURS = { ok: "#4477aa" };
  const SERIES_COLOURS = ["#0072b2", "#e69f00", "#009e73", "#cc79a7"];
  const VIRIDIS = ["#440154", "#414487", "#2a788e", "#22a884", "#7ad151", "#fde725"];
  // Summary columns that are results of a run, not its parameters.
  const RESULTS = new Set(["run_id", "status", "mean_omega", "mean_abs_omega", "mean_speed", "mean_v_forward",
    "v_slope", "displacement", "stat_window", "stat_from", "stopped_at", "stop_reason", "wall_time", "label", "lyapunov", "k01", "dominant_freq",
    "spectral_entropy", "lr_sync", "swing_freq", "swing_phase", "model_lyapunov", "model_cross", "chaos_evidence"]);
  const EVIDENCE = ["status", "label", "chaos_evidence", "lyapunov", "model_lyapunov", "model_cross", "k01",
    "dominant_freq", "spectral_entropy", "lr_sync", "swing_freq", "swing_phase", "mean_abs_omega", "mean_omega",
    "mean_speed", "mean_v_forward", "v_slope", "displacement", "stat_window", "stat_from", "stopped_at", "stop_reason",
    "wall_time"];

  let S = null;                 // the summary (data/summary.js)
  const loaded = {};            // runs loaded so far, by id
  const waiting = {};           // callbacks of runs being loaded
  let selected = null;          // id of the run shown
  const state = { x: null, y: null, colour: null, slice: {} };

  window.snakesweepSummary = function (s) {
    S = s;
    for (const l of s.label_table || []) {
      LABEL_COLOURS[l.name] = l.colour;
      LABEL_MEANINGS[l.name] = l.meaning;
      if (l.name === "diverged" || l.name === "error") STATUS_COLOURS[l.name] = l.colour;
    }
  };
  window.snakesweepRun = function (r) {
    loaded[r.id] = r;
    (waiting[r.id] || []).forEach((f) => f(r));
    delete waiting[r.id];
  };

  // ---- small helpers ----------------------------------------------------------------
  function el(tag, attrs, ...children) {
    const e = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs || {})) e.setAttribute(k, v);
    for (const c of children) e.append(c);
    return e;
  }
  function sv(tag, attrs, parent) {
    const e = document.createElementNS(SVGNS, tag);
    for (const [k, v] of Object.entries(attrs || {})) e.setAttribute(k, v);
    if (parent) parent.appendChild(e);
    return e;
  }
  function text(parent, x, y, s, attrs) {
    const t = sv("text", Object.assign({ x: x, y: y }, attrs || {}), parent);
    t.textContent = s;
    return t;
  }
  function fmt(v) {
    if (v === null || v === undefined) return "n/a";
    if (typeof v !== "number") return String(v);
    if (Number.isInteger(v)) return String(v);
    const a = Math.abs(v);
    return a !== 0 && (a < 1e-3 || a >= 1e5) ? v.toExponential(3) : String(Number(v.toPrecision(4)));
  }
  function pad(id) { return String(id).padStart(6, "0"); }
  function column(name) { return S.columns.findIndex((c) => c.name === name); }
  function units(name) {
    const i = column(name);
    const u = i >= 0 ? S.columns[i].units : "";
    return u === "1" ? "" : u;  // "1": dimensionless, shown without units
  }
  function withUnits(name) { const u = units(name); return u ? name + " [" + u + "]" : name; }
  function value(row, name) { const i = column(name); return i >= 0 ? row[i] : undefined; }
  function rowOf(id) { return S.rows.find((r) => pad(value(r, "run_id")) === id); }
  function distinct(values) {
    const set = Array.from(new Set(values.filter((v) => v !== null && v !== undefined)));
    return set.sort((a, b) => (typeof a === "number" && typeof b === "number" ? a - b : String(a).localeCompare(String(b))));
  }
  // Label (or status) names in physical order, the others after them: the order of the
  // legend and of an ensemble cell's bands, as in scripts/plot_phase_diagram.py.
  function ordered(names, colours) {
    const known = Object.keys(colours).filter((n) => names.includes(n));
    return known.concat(names.filter((n) => !(n in colours)).sort());
  }
  function ensembleOf(id) { return (S.ensembles || []).find((c) => c.runs.includes(Number(id))); }
  function percent(v) { return (100 * v).toFixed(0) + " %"; }
  function viridis(f) {
    const x = Math.min(1, Math.max(0, f)) * (VIRIDIS.length - 1), i = Math.min(VIRIDIS.length - 2, Math.floor(x));
    const mix = (a, b, t) => Math.round(a + (b - a) * t);
    const c0 = VIRIDIS[i], c1 = VIRIDIS[i + 1], t = x - i;
    const ch = (c, k) => parseInt(c.substr(1 + 2 * k, 2), 16);
    return "rgb(" + [0, 1, 2].map((k) => mix(ch(c0, k), ch(c1, k), t)).join(",") + ")";
  }

  // The parameters that vary: the config's swept ones, else every parameter column with
  // more than one value.
  // In an ensemble (seed swept) seed is no axis: its runs make up each cell.
  function isEnsemble() { return Array.isArray(S.ensembles) && S.ensembles.length > 0; }
  function sweptAxes() {
    const named = (S.swept || []).filter((n) => n && column(n) >= 0 && !(n === "seed" && isEnsemble()));
    if (named.length || isEnsemble()) return named;
    return S.columns.filter((c) => c.type === "num" && !RESULTS.has(c.name) &&
      distinct(S.rows.map((r) => value(r, c.name))).length > 1).map((c) => c.name);
  }

  // ---- the diagram ------------------------------------------------------------------
  function colourModes() {
    const modes = [];
    if (S.labelled) modes.push("label");
    modes.push("status");
    for (const c of S.columns)
      if (c.type === "num" && RESULTS.has(c.name) && c.name !== "run_id") modes.push(c.name);
    return modes;
  }

  function buildControls(axes) {
    const box = document.getElementById("controls");
    box.textContent = "";
    const select = (label, options, current, onChange, id) => {
      const s = el("select", { id: id });
      for (const o of options) {
        const opt = el("option", { value: o === null ? "" : String(o) }, o === null ? "(none)" : String(o));
        if (o === current || (o !== null && String(o) === String(current))) opt.selected = true;
        s.append(opt);
      }
      s.addEventListener("change", () => onChange(s.value));
      box.append(el("label", {}, label, s));
    };
    if (axes.length) {
      select("x", axes, state.x, (v) => { state.x = v; refresh(); }, "axis-x");
      select("y", [null].concat(axes), state.y, (v) => { state.y = v || null; refresh(); }, "axis-y");
    }
    for (const a of axes) {
      if (a === state.x || a === state.y) continue;
      const vals = distinct(S.rows.map((r) => value(r, a)));
      if (!(a in state.slice)) state.slice[a] = vals[0];
      select(a + " =", vals, state.slice[a], (v) => { state.slice[a] = Number(v); drawDiagram(axes); }, "slice-" + a);
    }
    select("colour", colourModes(), state.colour, (v) => { state.colour = v; drawDiagram(axes); }, "colour-by");
  }

  function refresh() {
    const axes = sweptAxes();
    if (state.y === state.x) state.y = null;
    buildControls(axes);
    drawDiagram(axes);
  }

  function cellColour(row, range) {
    const m = state.colour;
    if (m === "label") return LABEL_COLOURS[value(row, "label")] || "#999999";
    if (m === "status") return STATUS_COLOURS[value(row, "status")] || "#999999";
    const v = value(row, m);
    if (typeof v !== "number") return "#dddddd";
    return viridis(range[1] > range[0] ? (v - range[0]) / (range[1] - range[0]) : 0.5);
  }

  function cellTitle(r) {
    return (state.x ? state.x + " = " + fmt(value(r, state.x)) + (units(state.x) ? " " + units(state.x) : "") : "") +
      (state.y ? ", " + state.y + " = " + fmt(value(r, state.y)) + (units(state.y) ? " " + units(state.y) : "") : "");
  }

  // An ensemble's cell: a band per label (or status) as wide as its share, in physical order
  // (a number to colour by: the members' mean); a click lists the members.
  function drawEnsembleCell(svg, members, x0, y0, cw, ch, range) {
    const m = state.colour, ids = members.map((r) => pad(value(r, "run_id")));
    let counts = {};
    if (m === "label" || m === "status") {
      for (const r of members) counts[value(r, m)] = (counts[value(r, m)] || 0) + 1;
      const colours = m === "label" ? LABEL_COLOURS : STATUS_COLOURS;
      let x = x0;
      for (const name of ordered(Object.keys(counts), colours)) {
        const w = cw * counts[name] / members.length;
        sv("rect", { x: x, y: y0, width: w, height: ch, fill: colours[name] || "#999999", class: "band" }, svg);
        x += w;
      }
    } else {
      const v = members.map((r) => value(r, m)).filter((v) => typeof v === "number");
      const mean = v.length ? v.reduce((a, b) => a + b, 0) / v.length : null;
      sv("rect", { x: x0, y: y0, width: cw, height: ch, class: "band",
        fill: mean === null ? "#dddddd" : viridis(range[1] > range[0] ? (mean - range[0]) / (range[1] - range[0]) : 0.5) }, svg);
    }
    const cell = sv("rect", { x: x0, y: y0, width: cw, height: ch, fill: "transparent",
      class: "cell ensemble" + (ids.includes(selected) ? " selected" : ""), "data-runs": ids.join(",") }, svg);
    const title = sv("title", {}, cell);
    title.textContent = cellTitle(members[0]) + ": " + members.length + " runs" +
      (Object.keys(counts).length ? ": " + Object.entries(counts).map(([k, n]) => k + " " + n).join(", ") : "");
    cell.addEventListener("click", () => showCell(members));
  }

  function drawDiagram(axes) {
    const host = document.getElementById("diagram");
    host.textContent = "";
    const rows = S.rows.filter((r) => axes.every((a) => a === state.x || a === state.y ||
      !(a in state.slice) || value(r, a) === state.slice[a]));
    const xs = state.x ? distinct(rows.map((r) => value(r, state.x))) : [null];
    const ys = state.y ? distinct(rows.map((r) => value(r, state.y))) : [null];
    // One run per cell (an ensemble: its members); without axes the runs lie side by side in id order.
    const key = (r) => (state.x ? [xs.indexOf(value(r, state.x)), state.y ? ys.indexOf(value(r, state.y)) : 0]
      : [rows.indexOf(r), 0]);
    const nx = state.x ? xs.length : rows.length, ny = ys.length;
    const cw = Math.max(18, Math.min(80, 640 / Math.max(1, nx))), ch = Math.max(18, Math.min(80, 440 / ny));
    const left = state.y ? 78 : 16, bottom = 54, top = 10;
    const svg = sv("svg", { width: Math.max(240, left + nx * cw + 16), height: top + ny * ch + bottom, id: "diagram-svg",
      class: "diagram" });
    const numeric = rows.map((r) => value(r, state.colour)).filter((v) => typeof v === "number");
    const range = numeric.length ? [Math.min(...numeric), Math.max(...numeric)] : [0, 1];
    const cells = new Map();
    for (const r of rows) {
      const k = key(r).join(",");
      if (!cells.has(k)) cells.set(k, []);
      cells.get(k).push(r);
    }
    for (const [k, members] of cells) {
      const [ix, iy] = k.split(",").map(Number), x0 = left + ix * cw, y0 = top + (ny - 1 - iy) * ch;
      if (members.length > 1) { drawEnsembleCell(svg, members, x0, y0, cw, ch, range); continue; }
      const r = members[0], id = pad(value(r, "run_id"));
      const rect = sv("rect", { x: x0, y: y0, width: cw, height: ch,
        fill: cellColour(r, range), class: "cell" + (id === selected ? " selected" : ""), "data-run": id }, svg);
      if (!S.run_files[id]) rect.setAttribute("fill-opacity", "0.35");
      const title = sv("title", {}, rect);
      title.textContent = "run " + id + (state.x ? ": " + cellTitle(r) : "") + ", " +
        (S.labelled ? value(r, "label") : value(r, "status"));
      rect.addEventListener("click", () => showRun(id));
    }
    const every = (n) => Math.max(1, Math.ceil(n / 12));
    if (state.x) {
      xs.forEach((v, i) => {
        if (i % every(xs.length) === 0) text(svg, left + (i + 0.5) * cw, top + ny * ch + 17, fmt(v), { "text-anchor": "middle" });
      });
      text(svg, left + nx * cw / 2, top + ny * ch + 42, withUnits(state.x), { "text-anchor": "middle", class: "axis-name" });
    } else {
      text(svg, left, top + ny * ch + 17, "runs in id order");
    }
    if (state.y) {
      ys.forEach((v, i) => {
        if (i % every(ys.length) === 0) text(svg, left - 6, top + (ny - 1 - i + 0.5) * ch + 5, fmt(v), { "text-anchor": "end" });
      });
      const t = text(svg, 16, top + ny * ch / 2, withUnits(state.y), { "text-anchor": "middle", class: "axis-name" });
      t.setAttribute("transform", "rotate(-90 16 " + (top + ny * ch / 2) + ")");
    }
    host.append(svg);
    drawLegend(rows, range);
  }

  function drawLegend(rows, range) {
    const box = document.getElementById("legend");
    box.textContent = "";
    const m = state.colour;
    if (m === "label" || m === "status") {
      const colours = m === "label" ? LABEL_COLOURS : STATUS_COLOURS;
      const counts = {};
      for (const r of rows) counts[value(r, m)] = (counts[value(r, m)] || 0) + 1;
      for (const name of ordered(Object.keys(counts), colours)) {
        const meaning = m === "label" && LABEL_MEANINGS[name] ? { title: LABEL_MEANINGS[name] } : {};
        box.append(el("span", Object.assign({ class: "entry" }, meaning),
          el("span", { class: "swatch", style: "background:" + (colours[name] || "#999999") }),
          name + " (" + counts[name] + ")"), " ");
      }
      return;
    }
    const svg = sv("svg", { width: 320, height: 34 });
    for (let i = 0; i < 60; ++i) sv("rect", { x: 10 + i * 4, y: 2, width: 4, height: 12, fill: viridis(i / 59) }, svg);
    text(svg, 10, 28, fmt(range[0]));
    text(svg, 250, 28, fmt(range[1]), { "text-anchor": "end" });
    text(svg, 258, 12, units(m) || "");
    box.append(svg);
  }

  function drawRunTable(axes) {
    const shown = ["run_id"].concat(axes, ["status"], S.labelled ? ["label"] : []);
    const table = el("table", {});
    table.append(el("tr", {}, ...shown.map((n) => el("th", {}, n))));
    for (const r of S.rows) {
      const id = pad(value(r, "run_id"));
      const tr = el("tr", { class: "run-row", "data-run": id }, ...shown.map((n) => el("td", {}, n === "run_id" ? id : fmt(value(r, n)))));
      tr.addEventListener("click", () => showRun(id));
      table.append(tr);
    }
    document.getElementById("run-table").append(table);
  }

  // ---- charts -----------------------------------------------------------------------
  function niceTicks(lo, hi, n) {
    if (!(hi > lo)) { lo -= 1; hi += 1; }
    const raw = (hi - lo) / n, mag = Math.pow(10, Math.floor(Math.log10(raw))), r = raw / mag;
    const step = mag * (r >= 7.5 ? 10 : r >= 3.5 ? 5 : r >= 1.5 ? 2 : 1);
    const ticks = [];
    for (let v = Math.ceil(lo / step) * step; v <= hi + step * 1e-9; v += step) ticks.push(Math.abs(v) < step * 1e-9 ? 0 : v);
    return ticks;
  }

  // A line chart. series: [{x: [...], y: [...], colour, name}]; options: xlabel, ylabel,
  // logy, equal (same scale on both axes), width, height, bands ([x0, x1] shaded),
  // extra(svg, sx, sy) to draw more in data coordinates, bounds ([x0, x1, y0, y1] to include).
  function chart(series, o) {
    const W = o.width || 560, H = o.height || 220, L = 56, R = 10, T = 18, B = 36;
    const fy = o.logy ? (v) => (v > 0 ? Math.log10(v) : NaN) : (v) => v;
    let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
    const grow = (x, y) => {
      if (Number.isFinite(x)) { x0 = Math.min(x0, x); x1 = Math.max(x1, x); }
      if (Number.isFinite(y)) { y0 = Math.min(y0, y); y1 = Math.max(y1, y); }
    };
    for (const s of series) s.x.forEach((x, i) => grow(x, fy(s.y[i])));
    if (o.bounds) { grow(o.bounds[0], o.bounds[2]); grow(o.bounds[1], o.bounds[3]); }
    if (!Number.isFinite(x0)) { x0 = 0; x1 = 1; y0 = 0; y1 = 1; }
    if (x1 === x0) { x0 -= 0.5; x1 += 0.5; }
    if (y1 === y0) { y0 -= 0.5; y1 += 0.5; }
    if (o.equal) {  // one scale for both axes, the tighter one, centred
      const k = Math.min((W - L - R) / (x1 - x0), (H - T - B) / (y1 - y0));
      const cx = (x0 + x1) / 2, cy = (y0 + y1) / 2, hx = (W - L - R) / k / 2, hy = (H - T - B) / k / 2;
      x0 = cx - hx; x1 = cx + hx; y0 = cy - hy; y1 = cy + hy;
    } else {
      const pad = (y1 - y0) * 0.04;
      y0 -= pad; y1 += pad;
    }
    const sx = (x) => L + (x - x0) / (x1 - x0) * (W - L - R);
    const sy = (y) => T + (y1 - y) / (y1 - y0) * (H - T - B);
    const svg = sv("svg", { width: W, height: H, class: "chart" });
    if (o.id) svg.setAttribute("id", o.id);
    sv("rect", { x: L, y: T, width: W - L - R, height: H - T - B, fill: "#fff", stroke: "#999" }, svg);
    for (const [a, b] of o.bands || []) {
      const xa = Math.max(sx(a), L), xb = Math.min(sx(b), W - R);
      if (xb > xa) sv("rect", { x: xa, y: T, width: xb - xa, height: H - T - B, fill: "#eeeeee" }, svg);
    }
    for (const v of niceTicks(x0, x1, 6)) {
      sv("line", { x1: sx(v), x2: sx(v), y1: H - B, y2: H - B + 4, stroke: "#666" }, svg);
      text(svg, sx(v), H - B + 15, fmt(v), { "text-anchor": "middle" });
    }
    const yt = o.logy ? niceTicks(y0, y1, 5).filter((v) => Number.isInteger(v)) : niceTicks(y0, y1, 5);
    for (const v of yt) {
      sv("line", { x1: L - 4, x2: L, y1: sy(v), y2: sy(v), stroke: "#666" }, svg);
      text(svg, L - 6, sy(v) + 4, o.logy ? "1e" + v : fmt(v), { "text-anchor": "end" });
    }
    text(svg, L + (W - L - R) / 2, H - 4, o.xlabel || "", { "text-anchor": "middle" });
    const yl = text(svg, 12, T + (H - T - B) / 2, o.ylabel || "", { "text-anchor": "middle" });
    yl.setAttribute("transform", "rotate(-90 12 " + (T + (H - T - B) / 2) + ")");
    const clip = "clip" + Math.random().toString(36).slice(2);
    const cp = sv("clipPath", { id: clip }, sv("defs", {}, svg));
    sv("rect", { x: L, y: T, width: W - L - R, height: H - T - B }, cp);
    const plot = sv("g", { "clip-path": "url(#" + clip + ")" }, svg);
    if (o.extra) o.extra(plot, sx, sy, svg, T);
    let lx = L + 8;
    series.forEach((s, k) => {
      const colour = s.colour || SERIES_COLOURS[k % SERIES_COLOURS.length];
      let pts = "";
      const flush = () => {
        if (pts) sv("polyline", { points: pts, fill: "none", stroke: colour, "stroke-width": s.width || 1.2, class: "series" }, plot);
        pts = "";
      };
      s.x.forEach((x, i) => {
        const y = fy(s.y[i]);
        if (Number.isFinite(x) && Number.isFinite(y)) pts += sx(x).toFixed(1) + "," + sy(y).toFixed(1) + " ";
        else flush();
      });
      flush();
      if (s.name) {
        sv("rect", { x: lx, y: 4, width: 10, height: 3, fill: colour }, svg);
        text(svg, lx + 14, 10, s.name);
        lx += 14 + 6.5 * s.name.length + 14;  // the text's width is not known before the page lays it out
      }
    });
    return svg;
  }

  // ---- one run ----------------------------------------------------------------------
  function perCar(r, field, cars) {  // every car's value of a car field (r.tables.cars, the program's table)
    const rows = (r.tables && r.tables.cars) || [];
    if (rows.length === cars) return rows.map((c) => Number(c[field]));
    return new Array(cars).fill(Number(r.attrs[field]));
  }
  function objects(r, key) {  // walls / boxes: one object per row, by field name (r.tables)
    return (r.tables && r.tables[key]) || [];
  }
  function rectangle(x, y, angle, length, width) {
    const c = Math.cos(angle), s = Math.sin(angle);
    return [[-1, -1], [1, -1], [1, 1], [-1, 1]].map(([u, v]) => [x + c * u * length / 2 - s * v * width / 2,
      y + s * u * length / 2 + c * v * width / 2]);
  }
  function polygon(g, pts, sx, sy, attrs) {
    return sv("polygon", Object.assign({ points: pts.map(([x, y]) => sx(x).toFixed(1) + "," + sy(y).toFixed(1)).join(" ") }, attrs), g);
  }

  function traceChart(r) {
    const tr = r.trace, a = r.attrs, cars = tr.cars;
    const bodyR = perCar(r, "body_radius", cars), wheelR = perCar(r, "wheel_radius", cars), wheelW = perCar(r, "wheel_width", cars);
    const walls = objects(r, "walls"), boxes = objects(r, "boxes");
    const xsAll = [], ysAll = [];
    for (const s of tr.snapshots) for (let c = 0; c < cars; ++c) { xsAll.push(s.pose[3 * c]); ysAll.push(s.pose[3 * c + 1]); }
    for (const w of walls) for (const [x, y] of rectangle(w.x, w.y, w.angle, w.length, w.thickness)) { xsAll.push(x); ysAll.push(y); }
    for (const b of boxes) { xsAll.push(b.x); ysAll.push(b.y); }
    const m = Math.max(...bodyR) * 2;
    const bounds = [Math.min(...xsAll) - m, Math.max(...xsAll) + m, Math.min(...ysAll) - m, Math.max(...ysAll) + m];
    const series = [{ x: tr.head[0], y: tr.head[1], name: "head", colour: "#0072b2" }];
    if (cars > 1) series.push({ x: tr.tail[0], y: tr.tail[1], name: "last car", colour: "#e69f00" });
    return chart(series, {
      id: "trace-chart", width: 560, height: 420, equal: true, xlabel: "x [m]", ylabel: "y [m]", bounds: bounds,
      extra: (g, sx, sy, page, top) => {
        const k = sx(1) - sx(0);
        for (const w of walls) polygon(g, rectangle(w.x, w.y, w.angle, w.length, w.thickness), sx, sy, { fill: "#555555" });
        boxes.forEach((b, i) => {
          polygon(g, rectangle(b.x, b.y, b.angle, b.size_x, b.size_y), sx, sy, { fill: "none", stroke: "#d55e00", "stroke-dasharray": "4 3" });
          if (tr.box_pose) {
            const bx = tr.box_pose[3 * i], by = tr.box_pose[3 * i + 1], byaw = tr.box_pose[3 * i + 2], n = bx.length - 1;
            sv("polyline", { points: bx.map((x, j) => sx(x).toFixed(1) + "," + sy(by[j]).toFixed(1)).join(" "), fill: "none", stroke: "#d55e00", "stroke-width": 0.8 }, g);
            polygon(g, rectangle(bx[n], by[n], byaw[n], b.size_x, b.size_y), sx, sy, { fill: "#d55e00", "fill-opacity": 0.7 });
          }
        });
        tr.snapshots.forEach((s, n) => {
          const shade = Math.round(190 - 150 * n / Math.max(1, tr.snapshots.length - 1));
          const colour = "rgb(" + shade + "," + shade + "," + shade + ")";
          for (let c = 0; c < cars; ++c) {
            const x = s.pose[3 * c], y = s.pose[3 * c + 1], yaw = s.pose[3 * c + 2];
            sv("circle", { cx: sx(x), cy: sy(y), r: Math.max(1, bodyR[c] * k), fill: colour, "fill-opacity": 0.8, class: "car" }, g);
            const lateral = bodyR[c] + wheelW[c] / 2;
            for (const side of [1, -1])
              polygon(g, rectangle(x - side * lateral * Math.sin(yaw), y + side * lateral * Math.cos(yaw), yaw, 2 * wheelR[c], wheelW[c]), sx, sy, { fill: "#000" });
          }
          // the time beside the head, on the unclipped layer and kept below the top edge
          text(page, sx(s.pose[0]) + 6, Math.max(top + 12, sy(s.pose[1]) - 6), fmt(s.t) + " s");
        });
        const slope = Number(a.slope || 0);
        if (slope !== 0) {
          const x = sx(bounds[0]) + 10, y = sy(bounds[2]) - 10;
          sv("line", { x1: x, y1: y, x2: x + 40, y2: y, stroke: "#000", "stroke-width": 2 }, g);
          text(g, x + 44, y + 4, "uphill (" + fmt(100 * slope) + " %)");
        }
      },
    });
  }

  function drawRun(r) {
    const panel = document.getElementById("run-panel");
    if (r.id !== selected) return;  // another run was clicked meanwhile
    panel.textContent = "";
    const row = rowOf(r.id);
    const label = row ? value(row, "label") : undefined;
    const status = row ? value(row, "status") : r.attrs.status;
    const h = el("h2", { id: "run-title" }, "Run " + r.id);
    const tag = label || status;
    if (tag) h.append(el("span", { class: "badge", id: "run-label", style: "background:" + (LABEL_COLOURS[tag] || STATUS_COLOURS[tag] || "#999") }, tag));
    panel.append(h);
    const axes = sweptAxes();
    if (axes.length) panel.append(el("p", {}, axes.map((n) => n + " = " + fmt(r.attrs[n])).join(", ")));
    if (r.attrs.message) panel.append(el("p", { class: "error" }, String(r.attrs.message)));

    panel.append(el("h3", {}, "Label and evidence"));
    const ev = el("table", { id: "evidence" });
    for (const n of EVIDENCE) {
      const v = row ? value(row, n) : undefined;
      if (v === undefined || v === "" || (n.startsWith("model_") && v === null)) continue;
      ev.append(el("tr", {}, el("th", {}, n), el("td", {}, fmt(v) + (units(n) && typeof v === "number" ? " " + units(n) : ""))));
    }
    panel.append(ev);

    const charts = el("div", { class: "charts" });
    panel.append(charts);
    if (!r.samples) {
      charts.append(el("p", { class: "hint" }, "This run has no recorded samples."));
    } else {
      const transient = Number(r.attrs.transient || 0);
      charts.append(chart(r.omega.values.map((y, i) => ({ x: r.t, y: y, name: "omega " + r.omega.wheels[i] })), {
        id: "omega-chart", xlabel: "t [s] (grey: transient)", ylabel: "omega [rad/s]", bands: [[r.t[0], transient]] }));
      const spectra = [];
      r.spectrum.values.forEach((s, i) => { if (s) spectra.push({ x: s.f, y: s.p, name: r.spectrum.wheels[i] }); });
      if (spectra.length)
        charts.append(chart(spectra, { id: "spectrum-chart", logy: true, xlabel: "f [Hz] (Welch, t >= " + fmt(r.spectrum.from) + " s)", ylabel: "power [(rad/s)^2/Hz]" }));
      if (r.trace) charts.append(traceChart(r));
      else charts.append(el("p", { class: "hint" }, "No ground trace: the run has no pose dataset (an older snakesweep)."));
    }

    const params = el("table", { id: "parameters" });
    for (const k of Object.keys(r.attrs).sort()) {
      if (k.startsWith("units.")) continue;
      const u = r.attrs["units." + k];
      params.append(el("tr", {}, el("th", {}, k), el("td", {}, fmt(r.attrs[k]) + (u ? " " + u : ""))));
    }
    panel.append(el("details", { open: "" }, el("summary", {}, "Parameters and attributes"), params));
  }

  // The members of an ensemble's cell: each label's share with its Wilson 95 % interval (from
  // the file's ensembles, computed by snakesweep), and the runs, each a link to the run.
  function showCell(members) {
    const ids = members.map((r) => pad(value(r, "run_id")));
    for (const c of document.querySelectorAll(".cell, .run-row"))
      c.classList.toggle("selected", c.getAttribute("data-runs") === ids.join(","));
    const panel = document.getElementById("run-panel");
    panel.textContent = "";
    panel.append(el("h2", { id: "cell-title" }, "Cell " + cellTitle(members[0]).replace(/^, /, "") + " (" + members.length + " runs)"));
    const e = ensembleOf(ids[0]);
    if (e) {
      const shares = el("table", { id: "cell-shares" });
      shares.append(el("tr", {}, el("th", {}, S.labelled ? "label" : "status"), el("th", {}, "runs"), el("th", {}, "share"),
        el("th", {}, "95 % interval (Wilson)")));
      const counts = e.labels || e.statuses || {};
      for (const name of ordered(Object.keys(counts), S.labelled ? LABEL_COLOURS : STATUS_COLOURS)) {
        if (!counts[name]) continue;
        const sh = e.shares[name];
        shares.append(el("tr", {}, el("td", {}, name), el("td", {}, String(counts[name])), el("td", {}, percent(sh.share)),
          el("td", {}, percent(sh.low) + " - " + percent(sh.high))));
      }
      panel.append(shares);
    }
    panel.append(el("h3", {}, "Members (click one to see it)"));
    const shown = ["run_id", "seed", "status"].concat(S.labelled ? ["label"] : [], ["mean_abs_omega"]);
    const table = el("table", { id: "cell-members" });
    table.append(el("tr", {}, ...shown.map((n) => el("th", {}, withUnits(n)))));
    for (const r of members) {
      const id = pad(value(r, "run_id"));
      const tr = el("tr", { class: "run-row member", "data-run": id }, ...shown.map((n) => el("td", {}, n === "run_id" ? id : fmt(value(r, n)))));
      tr.addEventListener("click", () => showRun(id));
      table.append(tr);
    }
    panel.append(table);
  }

  function showRun(id) {
    selected = id;
    for (const c of document.querySelectorAll(".cell, .run-row"))
      c.classList.toggle("selected", c.getAttribute("data-run") === id || (c.getAttribute("data-runs") || "").split(",").includes(id));
    if (location.hash !== "#run=" + id) history.replaceState(null, "", "#run=" + id);
    const panel = document.getElementById("run-panel");
    if (!S.run_files[id]) {
      panel.textContent = "";
      const why = rowOf(id) ? "The file has no data of this run (only its summary row)." : "There is no run " + Number(id) + " in this file.";
      panel.append(el("h2", { id: "run-title" }, "Run " + id), el("p", { class: "error", id: "run-missing" }, why));
      return;
    }
    if (loaded[id]) { drawRun(loaded[id]); return; }
    panel.textContent = "";
    panel.append(el("h2", { id: "run-title" }, "Run " + id), el("p", { class: "hint" }, "loading ..."));
    (waiting[id] = waiting[id] || []).push(drawRun);
    const script = el("script", { src: "data/run_" + id + ".js" });
    script.addEventListener("error", () => {
      panel.append(el("p", { class: "error" }, "Cannot load data/run_" + id + ".js."));
    });
    document.body.append(script);
  }

  function init() {
    if (!S) {
      document.getElementById("diagram").append(el("p", { class: "error" }, "data/summary.js is missing or broken."));
      return;
    }
    const root = S.root;
    document.getElementById("file-name").textContent = S.file;
    document.getElementById("meta").textContent = [
      root.config_name ? "config " + root.config_name : "", root.program + " " + root.program_version,
      "created " + root.created, S.finished + " runs" + (S.run_count ? " of " + S.run_count : "") +
        (S.complete ? ", complete" : S.run_count ? ", not complete" : ""),
      Number(root.adaptive_levels || 0) > 0 ? "adaptive (" + root.adaptive_levels + " levels)" : "",
    ].filter(Boolean).join(" | ");
    const counts = (o) => Object.entries(o).map(([k, v]) => k + " " + v).join(", ") || "none";
    document.getElementById("counts").textContent = "status: " + counts(S.statuses) +
      (S.labelled ? "; labels: " + counts(S.labels) : "; not labelled (snakesweep classify)");
    document.getElementById("config-text").textContent = String(root.config || "");
    const axes = sweptAxes();
    state.x = axes.length ? axes[axes.length - 1] : null;
    state.y = axes.length > 1 ? axes[0] : null;
    state.colour = S.labelled ? "label" : "status";
    refresh();
    drawRunTable(axes);
    const m = /^#run=(\d{1,15})$/.exec(location.hash);  // #run=6 and #run=000006 alike
    if (m) showRun(pad(Number(m[1])));
    else if (S.rows.length === 1) showRun(pad(value(S.rows[0], "run_id")));
  }

  window.addEventListener("load", init);
})();
