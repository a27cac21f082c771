// apfplan playground: the workspace on a canvas, re-planned by the wasm core on every change.
import { Apf, ApfError } from "./apfplan.js";

const $ = (id) => document.getElementById(id);
const canvas = $("canvas");
const ctx = canvas.getContext("2d");

const STATUS_COLOUR = {
  reached: "#3ddc84", local_minimum: "#ffb347", collision: "#ff5e57", unreachable: "#c792ea", max_steps: "#9aa5b1",
};
const ESCAPE_COLOUR = "#ffe66d";
const FIELD_NX = 200;

// Sliders: a path into the `planner:` section, a label, and how it scales.
const SLIDERS = [
  { path: ["step"], label: "step", scale: "log" },
  { path: ["attractive", "gain"], label: "attractive gain", scale: "log" },
  { path: ["repulsive", "gain"], label: "repulsive gain", scale: "log" },
  { path: ["repulsive", "influence"], label: "influence d₀", scale: "log" },
  { path: ["goal_factor", "scale"], label: "goal factor σ", scale: "log", when: (p) => p.goal_factor.kind !== "none" },
  { path: ["escape", "max_escapes"], label: "max escapes", scale: "int", when: (p) => p.escape.kind !== "none" },
  { path: ["escape", "offset"], label: "VT offset", scale: "log", when: (p) => hasEscape(p, "virtual-target") },
  { path: ["escape", "hold_steps"], label: "VT hold steps", scale: "int", when: (p) => hasEscape(p, "virtual-target") },
  { path: ["escape", "clearance"], label: "BF clearance", scale: "log", when: (p) => hasEscape(p, "boundary-following") },
];

const S = {
  apf: null, catalog: null,
  spec: null, desc: null, name: "scenario", source: null,
  preset: "paper", overrides: {}, base: null,
  plan: null, field: null, shapes: [], t: 0, playing: false, tEnd: 0,
  tool: "select", selected: null, drag: null, draft: [], hover: null,
  show: { heat: true, arrows: true, escapes: true },
  view: null, error: null, planMs: null,
  ddLimits: {}, headingArrows: 0,
};

// a unicycle's limits in `robot:` (kept aside while the picker says holonomic)
const DD_LIMITS = ["max_speed", "max_yaw_rate", "max_accel", "max_yaw_accel"];

function hasEscape(p, kind) {
  const k = p.escape.kind;
  return Array.isArray(k) ? k.includes(kind) : k === kind;
}
const get = (o, path) => path.reduce((a, k) => (a == null ? undefined : a[k]), o);
function set(o, path, v) {
  let n = o;
  for (const k of path.slice(0, -1)) n = n[k] ??= {};
  n[path.at(-1)] = v;
}
const clone = (o) => JSON.parse(JSON.stringify(o));
const fmt2 = (x) => (x === null || x === undefined || !Number.isFinite(x) ? "inf" : x.toFixed(2));
function fmtNum(x) {
  if (!Number.isFinite(x)) return String(x);
  const a = Math.abs(x);
  if (a !== 0 && (a >= 1e5 || a < 1e-2)) return x.toExponential(2).replace("e+", "e");
  return Number(x.toPrecision(4)).toString();
}

// --- loading ---------------------------------------------------------------------------

function showError(msg) {
  S.error = msg;
  const el = $("error");
  el.textContent = msg ? `apfplan: error: ${msg}` : "";
  el.classList.toggle("hidden", !msg);
}

/** Make `spec` (JSON in the file schema) the scene; false (and the error shown) when the core
 * refuses it, leaving the previous scene as it was. */
function applySpec(spec, { keepError = false } = {}) {
  try {
    S.desc = S.apf.loadScenario(JSON.stringify(spec));
    S.spec = S.desc.spec;
    if (!keepError) showError(null);
    return true;
  } catch (e) {
    if (!(e instanceof ApfError)) throw e;
    showError(e.message.replace(/^line \d+: /, "")); // (a line of the page's JSON, not of a file)
    if (S.desc) S.apf.loadScenario(JSON.stringify(S.spec));
    return false;
  }
}

/** Load YAML/JSON text (a file or a bundled scene); errors name the file and line like the CLI. */
function loadText(text, source, { preset = null, overrides = {}, t = 0 } = {}) {
  let d;
  try {
    d = S.apf.loadScenario(text);
  } catch (e) {
    if (!(e instanceof ApfError)) throw e;
    const m = /^line (\d+): (.*)$/s.exec(e.message);
    showError(m ? `${source}:${m[1]}: ${m[2]}` : `${source}: ${e.message}`);
    if (S.spec) S.apf.loadScenario(JSON.stringify(S.spec));
    return false;
  }
  showError(null);
  S.desc = d;
  S.spec = d.spec;
  S.source = source;
  S.name = d.spec.name || source.replace(/^.*\//, "").replace(/\.(ya?ml|json)$/i, "") || "scenario";
  S.preset = preset || d.spec.planner?.preset || S.catalog.default_preset;
  S.overrides = clone(overrides || {});
  S.selected = null;
  S.t = t;
  S.playing = false;
  $("preset").value = S.preset;
  $("kinematics").value = S.loadedKinematics = d.spec.robot.kinematics || "holonomic";
  S.ddLimits = {};
  $("scene").value = S.catalog.scenes.includes(S.name) ? S.name : "";
  $("scene-desc").textContent = d.spec.description || "";
  rebuildSliders();
  refreshTools();
  S.field = null;
  update({ plan: true, field: true });
  return true;
}

/** A bundled scene; one on a map first fetches its map files from the folder it names (maps/). */
async function loadScene(name) {
  const { text, dir } = S.apf.sceneInfo(name);
  if (dir) {
    try {
      await S.apf.loadScenarioFetching(text, new URL(dir, document.baseURI));
    } catch (e) {
      if (!(e instanceof ApfError)) throw e;
      const m = /^line (\d+): (.*)$/s.exec(e.message);
      showError(m ? `${name}:${m[1]}: ${m[2]}` : `${name}: ${e.message}`);
      if (S.spec) S.apf.loadScenario(JSON.stringify(S.spec));
      return false;
    }
  }
  return loadText(text, name);
}

// --- planning and the field --------------------------------------------------------------

function overridesOrNull() {
  return Object.keys(S.overrides).length ? S.overrides : null;
}

function replan() {
  S.plan = S.apf.plan(S.preset, overridesOrNull());
  S.tEnd = S.plan.steps * S.plan.time_step;
  S.planMs = null;
  setTimeUi();
  scheduleTiming();
}

function refield() {
  const [lo, hi] = S.desc.bounds;
  const ny = Math.max(8, Math.min(400, Math.round((FIELD_NX * (hi[1] - lo[1])) / (hi[0] - lo[0]))));
  S.field = S.apf.field(FIELD_NX, ny, S.t, S.preset, overridesOrNull());
  S.heat = heatImage(S.field);
}

let timingHandle = 0;
function scheduleTiming() {
  // The plan's compute time, measured after the frame (repeated when short: the browser's
  // clock is coarse), for the status line.
  clearTimeout(timingHandle);
  timingHandle = setTimeout(() => {
    try {
      let s = S.apf.timePlan(S.preset, overridesOrNull(), 1);
      if (s < 2e-3) s = S.apf.timePlan(S.preset, overridesOrNull(), Math.min(200, Math.max(20, Math.ceil(4e-3 / Math.max(s, 2e-5)))));
      S.planMs = s * 1e3;
      renderStatus();
    } catch (e) {
      /* the scene changed meanwhile */
    }
  }, 60);
}

/** Re-plan / re-evaluate what changed, then draw (synchronously: one frame). */
function update({ plan = false, field = false, shapes = true } = {}) {
  if (plan) replan();
  if (field || !S.field) refield();
  if (shapes) S.shapes = S.apf.shapes(S.t);
  draw();
  renderStatus();
}

// --- the heat map ---------------------------------------------------------------------------

const LUT = (() => {
  // viridis-like anchors, dark to bright
  const a = [[13, 8, 35], [40, 40, 110], [34, 92, 141], [30, 140, 140], [53, 183, 121], [143, 215, 68], [250, 231, 35]];
  const lut = new Uint8ClampedArray(256 * 3);
  for (let i = 0; i < 256; i++) {
    const f = (i / 255) * (a.length - 1), k = Math.min(a.length - 2, Math.floor(f)), r = f - k;
    for (let c = 0; c < 3; c++) lut[3 * i + c] = a[k][c] * (1 - r) + a[k + 1][c] * r;
  }
  return lut;
})();

const LUT32 = (() => {
  const out = new Uint32Array(256), b = new Uint8Array(out.buffer);
  for (let i = 0; i < 256; i++) b.set([LUT[3 * i], LUT[3 * i + 1], LUT[3 * i + 2], 255], 4 * i);
  return out;
})();

function heatImage(f) {
  // Colour by rank (histogram equalisation over a sample): the quadratic attraction spans
  // orders of magnitude more than the repulsion's halos, which a linear or log scale hides.
  const { nx, ny, data } = f;
  const n = nx * ny;
  const sample = new Float64Array(Math.ceil(n / 5));
  let m = 0;
  for (let i = 0; i < n; i += 5) if (Number.isFinite(data[3 * i])) sample[m++] = data[3 * i];
  const sorted = sample.subarray(0, m).sort();
  // 255 thresholds: the colour of u is the number of thresholds below it (8 comparisons).
  const thr = new Float64Array(256).fill(Infinity);
  for (let q = 1; q < 256; q++) thr[q - 1] = m ? sorted[Math.min(m - 1, Math.floor((q * m) / 256))] : Infinity;
  const img = new ImageData(nx, ny);
  const px = new Uint32Array(img.data.buffer);
  for (let j = 0; j < ny; j++) {
    const row = (ny - 1 - j) * nx, src = j * nx; // row 0 of the grid is the bottom
    for (let i = 0; i < nx; i++) {
      const u = data[3 * (src + i)];
      let q = 255;
      if (u === u) {
        let a = 0;
        for (let s = 128; s >= 1; s >>= 1) if (thr[a + s - 1] < u) a += s;
        q = a;
      }
      px[row + i] = LUT32[q];
    }
  }
  const c = new OffscreenCanvas(nx, ny);
  c.getContext("2d").putImageData(img, 0, 0);
  return c;
}

// --- view ----------------------------------------------------------------------------------

function layout() {
  const r = canvas.getBoundingClientRect();
  const dpr = window.devicePixelRatio || 1;
  if (canvas.width !== Math.round(r.width * dpr) || canvas.height !== Math.round(r.height * dpr)) {
    canvas.width = Math.round(r.width * dpr);
    canvas.height = Math.round(r.height * dpr);
  }
  const [lo, hi] = S.desc.bounds;
  const m = 24, W = r.width, H = r.height;
  const s = Math.min((W - 2 * m) / (hi[0] - lo[0]), (H - 2 * m) / (hi[1] - lo[1]));
  const ox = (W - s * (hi[0] - lo[0])) / 2, oy = (H - s * (hi[1] - lo[1])) / 2;
  S.view = { s, ox, oy, lo, hi, dpr, W, H };
}
const X = (x) => S.view.ox + (x - S.view.lo[0]) * S.view.s;
const Y = (y) => S.view.oy + (S.view.hi[1] - y) * S.view.s;
function toWorld(px, py) {
  const v = S.view;
  return [v.lo[0] + (px - v.ox) / v.s, v.hi[1] - (py - v.oy) / v.s];
}

function shapePath(sh) {
  ctx.beginPath();
  if (sh.kind === "circle") ctx.arc(X(sh.center[0]), Y(sh.center[1]), sh.radius * S.view.s, 0, 2 * Math.PI);
  else sh.vertices.forEach(([x, y], i) => (i ? ctx.lineTo(X(x), Y(y)) : ctx.moveTo(X(x), Y(y))));
  ctx.closePath();
}

function polyline(pts, from = 0, to = pts.length - 1) {
  ctx.beginPath();
  for (let i = from; i <= to; i++) (i === from ? ctx.moveTo : ctx.lineTo).call(ctx, X(pts[i][0]), Y(pts[i][1]));
}

function cross(x, y, r, colour, width = 2) {
  ctx.strokeStyle = colour;
  ctx.lineWidth = width;
  ctx.beginPath();
  ctx.moveTo(X(x) - r, Y(y) - r); ctx.lineTo(X(x) + r, Y(y) + r);
  ctx.moveTo(X(x) + r, Y(y) - r); ctx.lineTo(X(x) - r, Y(y) + r);
  ctx.stroke();
}

function plus(x, y, r, colour) {
  ctx.strokeStyle = "#10151b"; ctx.lineWidth = 5;
  for (const [c, w] of [["#10151b", 5], [colour, 2.5]]) {
    ctx.strokeStyle = c; ctx.lineWidth = w;
    ctx.beginPath();
    ctx.moveTo(X(x) - r, Y(y)); ctx.lineTo(X(x) + r, Y(y));
    ctx.moveTo(X(x), Y(y) - r); ctx.lineTo(X(x), Y(y) + r);
    ctx.stroke();
  }
}

function robotAt(t) {
  const p = S.plan?.path;
  if (!p || !p.length) return null;
  const dt = S.plan.time_step || 1, f = t / dt, k = Math.floor(f);
  if (k >= p.length - 1) return p.at(-1);
  const r = f - k;
  return [p[k][0] * (1 - r) + p[k + 1][0] * r, p[k][1] * (1 - r) + p[k + 1][1] * r];
}

/** The heading (rad) of a unicycle's path at time t (the step's own), or null. */
function headingAt(t) {
  const h = S.plan?.headings;
  if (!h || !h.length) return null;
  const k = Math.floor(t / (S.plan.time_step || 1));
  return h[Math.max(0, Math.min(h.length - 1, k))];
}

/** An arrow of `len` px from (x, y) along heading h (rad, counter-clockwise from +x). */
function headingArrow(x, y, h, len, colour) {
  const px = X(x), py = Y(y), c = Math.cos(h), s = -Math.sin(h); // canvas y points down
  const tx = px + c * len, ty = py + s * len, a = 0.45 * len;
  ctx.strokeStyle = colour; ctx.lineWidth = 1.8;
  ctx.beginPath();
  ctx.moveTo(px, py); ctx.lineTo(tx, ty);
  ctx.moveTo(tx - a * (c * 0.87 - s * 0.5), ty - a * (s * 0.87 + c * 0.5));
  ctx.lineTo(tx, ty);
  ctx.lineTo(tx - a * (c * 0.87 + s * 0.5), ty - a * (s * 0.87 - c * 0.5));
  ctx.stroke();
}

/** A unicycle's headings along its path: arrows at about 20 evenly spaced points and the end. */
function drawHeadings(path, hs) {
  const n = Math.min(path.length, hs.length), every = Math.max(1, Math.round(n / 20));
  let count = 0;
  for (let k = 0; k < n; k += every) { headingArrow(path[k][0], path[k][1], hs[k], 13, "#f4f7fa"); count++; }
  if ((n - 1) % every) { headingArrow(path[n - 1][0], path[n - 1][1], hs[n - 1], 13, "#f4f7fa"); count++; }
  return count;
}

function draw() {
  layout();
  const v = S.view, [lo, hi] = [v.lo, v.hi];
  ctx.setTransform(v.dpr, 0, 0, v.dpr, 0, 0);
  ctx.fillStyle = "#0b0f14";
  ctx.fillRect(0, 0, v.W, v.H);
  const ww = (hi[0] - lo[0]) * v.s, wh = (hi[1] - lo[1]) * v.s;

  // potential
  if (S.show.heat && S.heat) {
    ctx.imageSmoothingEnabled = true;
    ctx.drawImage(S.heat, X(lo[0]), Y(hi[1]), ww, wh);
  } else {
    ctx.fillStyle = "#1a212a";
    ctx.fillRect(X(lo[0]), Y(hi[1]), ww, wh);
  }

  // force arrows on a coarse lattice of the field's grid
  if (S.show.arrows && S.field) {
    ctx.save();
    ctx.beginPath(); ctx.rect(X(lo[0]), Y(hi[1]), ww, wh); ctx.clip();
    drawArrows(S.field);
    ctx.restore();
  }

  // the map, if any
  if (S.desc.map) drawMap(S.desc.map);

  // obstacles (in their poses at t)
  const moving = new Set(S.desc.moving);
  S.shapes.forEach((sh, i) => {
    if (sh.absent) return; // a recorded trajectory outside its samples
    shapePath(sh);
    ctx.fillStyle = moving.has(i) ? "rgba(255,120,90,0.78)" : "rgba(26,30,38,0.88)";
    ctx.fill();
    ctx.strokeStyle = i === S.selected ? "#4fb3ff" : i === S.hover ? "#9fd4ff" : moving.has(i) ? "#ffb199" : "#c4ccd6";
    ctx.lineWidth = i === S.selected ? 2.5 : 1.2;
    ctx.stroke();
  });

  // workspace
  ctx.strokeStyle = S.desc.walls ? "#c4ccd6" : "#55606d";
  ctx.lineWidth = S.desc.walls ? 2 : 1;
  ctx.setLineDash(S.desc.walls ? [] : [4, 4]);
  ctx.strokeRect(X(lo[0]), Y(hi[1]), ww, wh);
  ctx.setLineDash([]);

  const p = S.plan;
  if (p) {
    if (p.guide?.length) {
      ctx.setLineDash([3, 4]); ctx.strokeStyle = "rgba(255,255,255,0.45)"; ctx.lineWidth = 1;
      polyline(p.guide); ctx.stroke(); ctx.setLineDash([]);
    }
    const colour = STATUS_COLOUR[p.status] || "#fff";
    ctx.lineJoin = "round"; ctx.lineCap = "round";
    ctx.strokeStyle = "rgba(0,0,0,0.55)"; ctx.lineWidth = 5;
    polyline(p.path); ctx.stroke();
    ctx.strokeStyle = colour; ctx.lineWidth = 2.5;
    polyline(p.path); ctx.stroke();
    S.headingArrows = p.headings?.length ? drawHeadings(p.path, p.headings) : 0;
    if (S.show.escapes) {
      for (const e of p.escapes) {
        const end = Math.min(p.path.length - 1, e.released_step ?? p.path.length - 1);
        if (end > e.step && !p.smoothed) {
          ctx.setLineDash([6, 4]); ctx.strokeStyle = ESCAPE_COLOUR; ctx.lineWidth = 2.5;
          polyline(p.path, Math.min(e.step, end), end); ctx.stroke(); ctx.setLineDash([]);
        }
        cross(e.stall_point[0], e.stall_point[1], 5, "#ff5e57", 2.5);
        if (e.kind === "virtual-target") plus(e.target[0], e.target[1], 7, ESCAPE_COLOUR);
        else { ctx.fillStyle = ESCAPE_COLOUR; ctx.beginPath(); ctx.arc(X(e.target[0]), Y(e.target[1]), 3, 0, 7); ctx.fill(); }
      }
      if (p.status === "local_minimum" || p.status === "max_steps") cross(...p.path.at(-1), 6, "#ff5e57", 3);
    }
    if (p.collision) {
      ctx.strokeStyle = "#ff5e57"; ctx.lineWidth = 2.5;
      ctx.beginPath(); ctx.arc(X(p.collision.point[0]), Y(p.collision.point[1]), 8, 0, 7); ctx.stroke();
    }
  }

  // start, goal, robot
  const r = S.desc.radius * v.s;
  const [sx, sy] = S.desc.start, [gx, gy] = S.desc.goal;
  disc(sx, sy, Math.max(r, 6), "#3ddc84", S.selected === "start");
  disc(gx, gy, Math.max(r, 6), "#ff6b9a", S.selected === "goal", true);
  if (S.t > 0 || S.playing) {
    const q = robotAt(S.t);
    if (q) {
      disc(q[0], q[1], Math.max(r, 5), "#ffffff", false);
      const h = headingAt(S.t);
      if (h !== null) headingArrow(q[0], q[1], h, Math.max(r, 5) + 12, "#4fb3ff");
    }
  }

  // the polygon being drawn
  if (S.draft.length) {
    ctx.strokeStyle = "#4fb3ff"; ctx.lineWidth = 1.5; ctx.setLineDash([4, 3]);
    polyline(S.hover_pt ? [...S.draft, S.hover_pt] : S.draft); ctx.stroke(); ctx.setLineDash([]);
    ctx.fillStyle = "#4fb3ff";
    for (const [x, y] of S.draft) { ctx.beginPath(); ctx.arc(X(x), Y(y), 3, 0, 7); ctx.fill(); }
  }
  renderLegend();
}

function disc(x, y, r, colour, selected, ring = false) {
  ctx.beginPath();
  ctx.arc(X(x), Y(y), r, 0, 2 * Math.PI);
  ctx.fillStyle = ring ? "rgba(255,107,154,0.25)" : colour;
  ctx.fill();
  ctx.strokeStyle = selected ? "#4fb3ff" : ring ? colour : "#0b0f14";
  ctx.lineWidth = selected ? 3 : 2;
  ctx.stroke();
  if (ring) { ctx.fillStyle = colour; ctx.beginPath(); ctx.arc(X(x), Y(y), 2.5, 0, 7); ctx.fill(); }
}

function drawArrows(f) {
  const { nx, ny, data } = f;
  const step = Math.max(1, Math.round(nx / 28));
  const [lo, hi] = S.view.lo ? [S.view.lo, S.view.hi] : [];
  const dx = (hi[0] - lo[0]) / nx, dy = (hi[1] - lo[1]) / ny;
  const len = step * dx * S.view.s * 0.42;
  ctx.strokeStyle = "rgba(255,255,255,0.42)";
  ctx.lineWidth = 1;
  ctx.beginPath();
  for (let j = Math.floor(step / 2); j < ny; j += step) {
    for (let i = Math.floor(step / 2); i < nx; i += step) {
      const k = 3 * (j * nx + i), fx = data[k + 1], fy = data[k + 2], m = Math.hypot(fx, fy);
      if (!(m > 0) || !Number.isFinite(m)) continue;
      const cx = X(lo[0] + (i + 0.5) * dx), cy = Y(lo[1] + (j + 0.5) * dy);
      const ux = fx / m, uy = -fy / m; // screen y is down
      const x0 = cx - ux * len, y0 = cy - uy * len, x1 = cx + ux * len, y1 = cy + uy * len;
      ctx.moveTo(x0, y0); ctx.lineTo(x1, y1);
      ctx.moveTo(x1, y1); ctx.lineTo(x1 - ux * 4 - uy * 2.5, y1 - uy * 4 + ux * 2.5);
      ctx.moveTo(x1, y1); ctx.lineTo(x1 - ux * 4 + uy * 2.5, y1 - uy * 4 - ux * 2.5);
    }
  }
  ctx.stroke();
}

let mapCanvas = null, mapKey = null;
function drawMap(m) {
  if (mapKey !== m.cells) {
    const img = new ImageData(m.width, m.height);
    for (let j = 0; j < m.height; j++)
      for (let i = 0; i < m.width; i++)
        if (m.cells[j * m.width + i] === "1") {
          const o = 4 * ((m.height - 1 - j) * m.width + i);
          img.data.set([26, 30, 38, 235], o);
        }
    mapCanvas = new OffscreenCanvas(m.width, m.height);
    mapCanvas.getContext("2d").putImageData(img, 0, 0);
    mapKey = m.cells;
  }
  const w = m.width * m.resolution, h = m.height * m.resolution;
  ctx.save();
  ctx.translate(X(m.origin[0]), Y(m.origin[1]));
  ctx.rotate(-m.yaw);
  ctx.imageSmoothingEnabled = false;
  ctx.drawImage(mapCanvas, 0, -h * S.view.s, w * S.view.s, h * S.view.s);
  ctx.restore();
}

function renderLegend() {
  const p = S.plan;
  const c = p ? STATUS_COLOUR[p.status] : "#fff";
  $("legend").innerHTML =
    `<div><i style="background:${c}"></i>path: ${p ? p.status : "—"}</div>` +
    (p && p.escapes.length ? `<div><i style="background:${ESCAPE_COLOUR}"></i>escape (${p.escapes.length}) ✚ virtual target</div>` : "") +
    (p && p.headings?.length ? `<div><b>→</b> heading (diff-drive)</div>` : "") +
    `<div><b style="color:#ff5e57">✕</b> stall point</div>` +
    `<div><b style="color:#3ddc84">●</b> start <b style="color:#ff6b9a">◎</b> goal</div>`;
}

// --- status line: what `apfplan plan` prints ---------------------------------------------------

function cliCommand() {
  const flat = [];
  const walk = (o, pre) => {
    for (const [k, v] of Object.entries(o)) {
      if (v && typeof v === "object" && !Array.isArray(v)) walk(v, `${pre}${k}.`);
      else flat.push(`--set planner.${pre}${k}=${Array.isArray(v) ? `[${v.join(",")}]` : v}`);
    }
  };
  walk(S.overrides, "");
  // the kinematics picked here, when it is not the loaded file's
  const k = S.spec.robot.kinematics || "holonomic";
  if (k !== S.loadedKinematics) flat.unshift(`--set robot.kinematics=${k}`);
  return ["apfplan plan", S.source || S.name, "--planner", S.preset, ...flat].join(" ");
}

function renderStatus() {
  const p = S.plan, el = $("status");
  if (!p) return;
  const ms = S.planMs == null ? "…" : S.planMs.toFixed(3);
  const esc = (s) => s.replace(/[&<>]/g, (c) => ({ "&": "&amp;", "<": "&lt;", ">": "&gt;" })[c]);
  let html =
    `<b>${esc(S.name)}</b> with <b>${esc(p.planner)}</b>: <span class="${p.reached ? "reached" : "failed"}">${p.status}</span>\n` +
    `  steps ${p.steps}, path length ${fmt2(p.path_length)}, min clearance ${fmt2(p.min_clearance)}, ` +
    `distance to goal ${fmt2(p.final_goal_distance)}, escapes ${p.escapes.length}, ${ms} ms`;
  if (p.collision) {
    const who = p.collision.obstacle;
    const what = who === "map" ? "the map" : who === "workspace" ? "the workspace bounds" : `obstacle ${who}`;
    html += `\n  collided with ${what} at step ${p.collision.step} (t = ${p.collision.time.toFixed(3)} s)`;
  }
  html += `\n<span style="color:#8a96a3">$ ${esc(cliCommand())}</span>`;
  el.innerHTML = html;
  el.dataset.status = p.status;
  el.dataset.steps = p.steps;
}

// --- sliders --------------------------------------------------------------------------------

function rebuildSliders() {
  S.base = S.apf.params(S.preset, null).params;
  $("preset-desc").textContent = S.catalog.presets.find((p) => p.name === S.preset)?.summary || "";
  const box = $("sliders");
  box.innerHTML = "";
  for (const d of SLIDERS) {
    if (d.when && !d.when(S.base)) continue;
    const v0 = get(S.base, d.path);
    if (typeof v0 !== "number") continue;
    const lab = document.createElement("label");
    lab.className = "slider";
    const id = "sl-" + d.path.join("-");
    lab.innerHTML = `<span title="planner.${d.path.join(".")}">${d.label}</span><input type="range" id="${id}"><output></output>`;
    const input = lab.querySelector("input"), out = lab.querySelector("output");
    let toV, fromV;
    if (d.scale === "int") {
      input.min = 0; input.max = Math.max(10, 3 * v0); input.step = 1;
      toV = (x) => Math.round(+x); fromV = (v) => v;
    } else if (v0 > 0) {
      // log scale, a decade each way of the preset's value
      input.min = -1; input.max = 1; input.step = 0.005;
      toV = (x) => Number((v0 * 10 ** +x).toPrecision(4)); fromV = (v) => Math.log10(v / v0);
    } else {
      input.min = 0; input.max = 1; input.step = 0.01;
      toV = (x) => +x; fromV = (v) => v;
    }
    const cur = get(S.overrides, d.path);
    input.value = fromV(cur ?? v0);
    out.textContent = fmtNum(cur ?? v0);
    lab.classList.toggle("changed", cur !== undefined);
    input.addEventListener("input", () => {
      const v = toV(input.value);
      set(S.overrides, d.path, v);
      out.textContent = fmtNum(v);
      lab.classList.add("changed");
      schedule({ plan: true, field: true });
    });
    box.appendChild(lab);
  }
}

// --- editing -------------------------------------------------------------------------------

let pending = null;
function schedule(what) {
  // Coalesce input events: at most one re-plan and redraw per animation frame.
  pending = pending ? { plan: pending.plan || what.plan, field: pending.field || what.field } : { ...what };
  requestAnimationFrame(() => {
    if (!pending) return;
    const w = pending;
    pending = null;
    update(w);
  });
}

function editSpec(fn, { field = true, ...opts } = {}) {
  const spec = clone(S.spec);
  fn(spec);
  if (applySpec(spec, opts)) {
    // (the field does not depend on the start: dragging it only re-plans)
    schedule({ plan: true, field });
    return true;
  }
  draw();
  return false;
}

function centroid(vs) {
  const n = vs.length;
  return [vs.reduce((a, v) => a + v[0], 0) / n, vs.reduce((a, v) => a + v[1], 0) / n];
}

function translateObstacle(o, dx, dy) {
  const mv = ([x, y]) => [+(x + dx).toFixed(3), +(y + dy).toFixed(3)];
  if (o.center) o.center = mv(o.center);
  if (o.vertices) o.vertices = o.vertices.map(mv);
  const m = o.motion;
  if (m?.points) m.points = m.points.map(mv);
  if (m?.center) m.center = mv(m.center);
}

function rotateObstacle(o, deg, base = null) {
  if (o.shape === "rectangle") o.angle = ((((base?.angle ?? o.angle ?? 0) + deg + 180) % 360) + 360) % 360 - 180;
  else if (o.vertices) {
    const vs = base?.vertices ?? o.vertices, [cx, cy] = centroid(vs), a = (deg * Math.PI) / 180, c = Math.cos(a), s = Math.sin(a);
    o.vertices = vs.map(([x, y]) => [cx + c * (x - cx) - s * (y - cy), cy + s * (x - cx) + c * (y - cy)].map((q) => +q.toFixed(3)));
  }
}

function scaleObstacle(o, k, base) {
  if (o.shape === "circle") o.radius = +(base.radius * k).toFixed(3);
  else if (o.shape === "rectangle") o.size = base.size.map((q) => +(q * k).toFixed(3));
  else if (o.vertices) {
    const [cx, cy] = centroid(base.vertices);
    o.vertices = base.vertices.map(([x, y]) => [+(cx + k * (x - cx)).toFixed(3), +(cy + k * (y - cy)).toFixed(3)]);
  }
}

function pointInShape(sh, [x, y], tol) {
  if (sh.kind === "circle") return Math.hypot(x - sh.center[0], y - sh.center[1]) <= sh.radius + tol;
  let inside = false;
  const v = sh.vertices;
  for (let i = 0, j = v.length - 1; i < v.length; j = i++) {
    if ((v[i][1] > y) !== (v[j][1] > y) && x < ((v[j][0] - v[i][0]) * (y - v[i][1])) / (v[j][1] - v[i][1]) + v[i][0]) inside = !inside;
  }
  return inside;
}

function hit(pw) {
  const tol = 8 / S.view.s;
  const r = Math.max(S.desc.radius, 7 / S.view.s);
  if (Math.hypot(pw[0] - S.desc.goal[0], pw[1] - S.desc.goal[1]) <= r + tol / 2) return "goal";
  if (Math.hypot(pw[0] - S.desc.start[0], pw[1] - S.desc.start[1]) <= r + tol / 2) return "start";
  for (let i = S.shapes.length - 1; i >= 0; i--) if (!S.shapes[i].absent && pointInShape(S.shapes[i], pw, tol / 2)) return i;
  return null;
}

function select(what) {
  S.selected = what;
  const box = $("selection");
  if (typeof what !== "number") { box.classList.add("hidden"); return; }
  const o = S.spec.obstacles[what];
  box.classList.remove("hidden");
  $("sel-name").textContent = `obstacle ${what}: ${o.name || o.shape}${o.motion ? ` (${o.motion.kind})` : ""}`;
  S.selBase = clone(o);
  $("rotate").value = 0; $("rotate-out").textContent = "0°";
  $("rotate").disabled = o.shape === "circle";
  $("size").value = 1; $("size-out").textContent = "×1.00";
}

function addObstacle(kind, p, vertices = null) {
  const [x, y] = p || [0, 0];
  const [lo, hi] = S.desc.bounds;
  const d = 0.04 * Math.hypot(hi[0] - lo[0], hi[1] - lo[1]);
  const r3 = (q) => +q.toFixed(3);
  let o;
  if (kind === "circle") o = { shape: "circle", center: [r3(x), r3(y)], radius: r3(d / 2) };
  else if (kind === "rectangle") o = { shape: "rectangle", center: [r3(x), r3(y)], size: [r3(d * 1.4), r3(d * 0.8)], angle: 0 };
  else o = { shape: vertices.length === 3 ? "triangle" : "polygon", vertices: vertices.map((v) => v.map(r3)) };
  if (editSpec((s) => s.obstacles.push(o))) {
    select(S.spec.obstacles.length - 1);
    setTool("select");
  }
}

function deleteSelected() {
  if (typeof S.selected !== "number") return;
  const i = S.selected;
  if (editSpec((s) => s.obstacles.splice(i, 1))) select(null);
}

function setTool(t) {
  S.tool = t;
  S.draft = [];
  for (const b of $("tools").querySelectorAll("button")) b.classList.toggle("on", b.dataset.tool === t);
  canvas.style.cursor = t === "select" ? "default" : "crosshair";
  draw();
}

function refreshTools() {
  $("radius").max = Math.max(1, +(0.06 * Math.hypot(...S.desc.bounds[1].map((h, i) => h - S.desc.bounds[0][i]))).toPrecision(2));
  $("radius").step = $("radius").max / 120;
  $("radius").value = S.desc.radius;
  $("radius-out").textContent = fmtNum(S.desc.radius);
  $("time-section").classList.toggle("hidden", S.desc.moving.length === 0);
  select(null);
}

function canvasPoint(ev) {
  const r = canvas.getBoundingClientRect();
  return toWorld(ev.clientX - r.left, ev.clientY - r.top);
}

canvas.addEventListener("pointerdown", (ev) => {
  if (!S.desc) return;
  const p = canvasPoint(ev);
  if (S.tool === "circle" || S.tool === "rectangle") return addObstacle(S.tool, p);
  if (S.tool === "polygon") {
    S.draft.push(p);
    return draw();
  }
  const h = hit(p);
  select(h);
  if (h !== null) {
    S.drag = { what: h, last: p };
    canvas.setPointerCapture(ev.pointerId);
  }
  draw();
});

canvas.addEventListener("pointermove", (ev) => {
  if (!S.desc) return;
  const p = canvasPoint(ev);
  if (S.tool === "polygon") { S.hover_pt = p; return draw(); }
  if (!S.drag) {
    const h = hit(p);
    if (h !== S.hover) { S.hover = h; canvas.style.cursor = h === null ? "default" : "grab"; draw(); }
    return;
  }
  const d = S.drag, dx = p[0] - d.last[0], dy = p[1] - d.last[1];
  const ok = editSpec((s) => {
    if (d.what === "start" || d.what === "goal") s.robot[d.what] = s.robot[d.what].map((q, i) => +(q + [dx, dy][i]).toFixed(3));
    else translateObstacle(s.obstacles[d.what], dx, dy);
  }, { field: d.what !== "start" });
  if (ok) d.last = p;
});

const endDrag = () => {
  if (S.drag && typeof S.drag.what === "number") select(S.drag.what); // the moved shape is the new base
  S.drag = null;
};
canvas.addEventListener("pointerup", endDrag);
canvas.addEventListener("pointercancel", endDrag);
canvas.addEventListener("dblclick", () => {
  if (S.tool === "polygon") closeDraft();
});

function closeDraft() {
  // a double-click also added its point twice: drop repeats
  const vs = S.draft.filter((v, i, a) => i === 0 || Math.hypot(v[0] - a[i - 1][0], v[1] - a[i - 1][1]) > 1e-9);
  if (vs.length >= 3) addObstacle("polygon", null, vs);
  S.draft = [];
  draw();
}

canvas.addEventListener("wheel", (ev) => {
  if (typeof S.selected !== "number" || S.spec.obstacles[S.selected].shape === "circle") return;
  ev.preventDefault();
  const i = S.selected;
  editSpec((s) => rotateObstacle(s.obstacles[i], ev.deltaY > 0 ? -5 : 5));
  select(i);
}, { passive: false });

document.addEventListener("keydown", (ev) => {
  if (ev.target instanceof HTMLInputElement || ev.target instanceof HTMLSelectElement) return;
  if (ev.target instanceof HTMLButtonElement && (ev.key === " " || ev.key === "Enter")) return; // the button's own click
  const k = ev.key;
  if (k === "Delete" || k === "Backspace") deleteSelected();
  else if (k === "Enter" && S.tool === "polygon") closeDraft();
  else if (k === "Escape") { setTool("select"); select(null); draw(); }
  else if ((k === "[" || k === "]") && typeof S.selected === "number") {
    const i = S.selected;
    editSpec((s) => rotateObstacle(s.obstacles[i], k === "]" ? -5 : 5));
    select(i);
  } else if (k === " ") { ev.preventDefault(); togglePlay(); }
  else if ("vcrp".includes(k.toLowerCase()) && k.length === 1) setTool({ v: "select", c: "circle", r: "rectangle", p: "polygon" }[k.toLowerCase()]);
});

// --- time --------------------------------------------------------------------------------

let lastTick = null;
function togglePlay() {
  if (!S.desc.moving.length && !S.plan) return;
  S.playing = !S.playing;
  $("play").textContent = S.playing ? "❚❚" : "▶";
  lastTick = null;
  if (S.playing) requestAnimationFrame(tick);
}

function tick(now) {
  if (!S.playing) return;
  if (lastTick !== null) {
    S.t += (now - lastTick) / 1000;
    if (S.t > Math.max(S.tEnd, 1)) S.t = 0;
    setTimeUi();
    update({ field: true });
  }
  lastTick = now;
  requestAnimationFrame(tick);
}

function setTimeUi() {
  $("time").max = Math.max(S.tEnd, 1).toFixed(2);
  $("time").step = 0.01;
  $("time").value = S.t;
  $("time-out").textContent = `${S.t.toFixed(1)} s`;
}

// --- files, links, pictures ----------------------------------------------------------------

function download(name, blob) {
  const a = document.createElement("a");
  a.href = URL.createObjectURL(blob);
  a.download = name;
  document.body.appendChild(a);
  a.click();
  setTimeout(() => { URL.revokeObjectURL(a.href); a.remove(); }, 1000);
}

/** The edited scene with the chosen preset and slider values written into `planner:`. */
function specForSave() {
  const spec = clone(S.spec);
  const planner = spec.planner || {};
  planner.preset = S.preset;
  const merge = (a, b) => { for (const [k, v] of Object.entries(b)) a[k] = v && typeof v === "object" && !Array.isArray(v) ? merge(a[k] || {}, v) : v; return a; };
  spec.planner = merge(planner, clone(S.overrides));
  return spec;
}

function saveYaml() {
  const yaml = S.apf.toYaml(specForSave());
  download(`${S.name}.yaml`, new Blob([yaml], { type: "text/yaml" }));
  return yaml;
}

function b64url(s) {
  const bytes = new TextEncoder().encode(s);
  let bin = "";
  for (const b of bytes) bin += String.fromCharCode(b);
  return btoa(bin).replace(/\+/g, "-").replace(/\//g, "_").replace(/=+$/, "");
}
function unb64url(s) {
  const bin = atob(s.replace(/-/g, "+").replace(/_/g, "/"));
  return new TextDecoder().decode(Uint8Array.from(bin, (c) => c.charCodeAt(0)));
}

function shareLink() {
  const state = { v: 1, name: S.name, spec: S.spec, preset: S.preset, overrides: S.overrides, t: S.t };
  const url = `${location.origin}${location.pathname}#s=${b64url(JSON.stringify(state))}`;
  history.replaceState(null, "", url);
  navigator.clipboard?.writeText(url).catch(() => {});
  return url;
}

function fromHash() {
  const m = /^#s=(.+)$/.exec(location.hash);
  if (!m) return false;
  let st;
  try {
    st = JSON.parse(unb64url(m[1]));
  } catch (e) {
    showError(`share link: cannot read the scene (${e.message})`);
    return false;
  }
  return loadText(JSON.stringify(st.spec), st.name || "shared", { preset: st.preset, overrides: st.overrides, t: st.t || 0 });
}

function exportPng() {
  canvas.toBlob((b) => download(`${S.name}-${S.preset}.png`, b), "image/png");
}

// --- start ---------------------------------------------------------------------------------

async function main() {
  S.apf = await Apf.load();
  S.catalog = S.apf.catalog();
  const custom = new Option("— your scene —", "");
  custom.disabled = true;
  $("scene").add(custom);
  for (const n of S.catalog.scenes) $("scene").add(new Option(n, n));
  for (const p of S.catalog.presets) $("preset").add(new Option(p.name, p.name));

  $("scene").addEventListener("change", () => loadScene($("scene").value));
  $("preset").addEventListener("change", () => {
    S.preset = $("preset").value;
    S.overrides = {};
    rebuildSliders();
    update({ plan: true, field: true });
  });
  $("reset").addEventListener("click", () => {
    S.overrides = {};
    rebuildSliders();
    update({ plan: true, field: true });
  });
  $("file").addEventListener("change", async (ev) => {
    const f = ev.target.files[0];
    if (f) loadText(await f.text(), f.name);
    ev.target.value = "";
  });
  $("save").addEventListener("click", saveYaml);
  $("share").addEventListener("click", () => {
    shareLink();
    $("share").textContent = "Link copied";
    setTimeout(() => ($("share").textContent = "Share link"), 1200);
  });
  $("png").addEventListener("click", exportPng);
  for (const b of $("tools").querySelectorAll("button")) b.addEventListener("click", () => setTool(b.dataset.tool));
  $("delete").addEventListener("click", deleteSelected);
  // rotate and resize the selection from its state when selected (both sliders at once)
  const transform = () => {
    const i = S.selected, deg = +$("rotate").value, k = +$("size").value;
    $("rotate-out").textContent = `${deg}°`;
    $("size-out").textContent = `×${k.toFixed(2)}`;
    editSpec((s) => {
      const o = clone(S.selBase);
      scaleObstacle(o, k, S.selBase);
      rotateObstacle(o, deg, clone(o));
      s.obstacles[i] = o;
    });
  };
  $("rotate").addEventListener("input", transform);
  $("size").addEventListener("input", transform);
  $("radius").addEventListener("input", () => {
    const r = +(+$("radius").value).toPrecision(4);
    $("radius-out").textContent = fmtNum(r);
    editSpec((s) => { s.robot.radius = r; });
  });
  $("kinematics").addEventListener("change", () => {
    const k = $("kinematics").value;
    const ok = editSpec((s) => {
      const r = s.robot;
      if (k === "holonomic") {
        // the limits apply only to a unicycle: kept aside, back when it is picked again
        S.ddLimits = Object.fromEntries(DD_LIMITS.filter((n) => n in r).map((n) => [n, r[n]]));
        for (const n of DD_LIMITS) delete r[n];
        delete r.kinematics;
      } else {
        r.kinematics = k;
        Object.assign(r, S.ddLimits);
      }
    }, { field: false });
    if (!ok) $("kinematics").value = S.spec.robot.kinematics || "holonomic";
  });
  for (const [id, key] of [["show-heat", "heat"], ["show-arrows", "arrows"], ["show-escapes", "escapes"]]) {
    $(id).addEventListener("change", () => { S.show[key] = $(id).checked; draw(); });
  }
  $("play").addEventListener("click", togglePlay);
  $("time").addEventListener("input", () => {
    S.t = +$("time").value;
    $("time-out").textContent = `${S.t.toFixed(1)} s`;
    schedule({ field: true });
  });
  window.addEventListener("resize", () => S.desc && draw());
  window.addEventListener("hashchange", fromHash);

  if (!fromHash()) {
    const err = S.error; // a share link that cannot be read: say so over the default scene
    await loadScene(S.catalog.scenes.includes("paper-fig3") ? "paper-fig3" : S.catalog.scenes[0]);
    if (err) showError(err);
  }
  setTimeUi();
  document.body.dataset.ready = "1";
}

// For the browser tests and the console.
window.apfPlayground = {
  state: S,
  heatImage, draw,
  loadScene, loadText, shareLink, saveYaml, specForSave, update,
  setPreset(name) { $("preset").value = name; $("preset").dispatchEvent(new Event("change")); },
  toScreen: (x, y) => { const r = canvas.getBoundingClientRect(); return [r.left + X(x), r.top + Y(y)]; },
  /** Median ms of n re-plans + field + redraws (no other work in between). */
  bench(n = 30) {
    const ts = [];
    for (let i = 0; i < n; i++) {
      const t0 = performance.now();
      update({ plan: true, field: true });
      ts.push(performance.now() - t0);
    }
    ts.sort((a, b) => a - b);
    return { median: ts[n >> 1], min: ts[0], max: ts[n - 1] };
  },
};

main().catch((e) => {
  showError(e.message);
  document.body.dataset.ready = "error";
  console.error(e);
});
