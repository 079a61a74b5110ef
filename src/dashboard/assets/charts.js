// edlopt dashboard: interactive figures, drawn in the browser by
// the vendored uPlot (vendor/uplot, MIT) from the stored series: the result's
// trajectory and the iteration history. Hover reads values, drag zooms (x;
// with Shift both axes), the wheel zooms around the cursor, Alt+drag pans,
// double-click or "Reset" restores. Each figure exports PNG and CSV; those
// with a server-drawn twin link its SVG. uPlot is the vendored script's
// global (`window.uPlot`); everything here but `figure`, `download` and
// `joined` is pure (tests/js).

import { isNum } from './format.js';

const HEIGHT = 250;
// Background shades: the flight phases after the glide, and the
// constraint-only iterations. Band labels take `labelColor` (else LABEL.parachute).
export const SHADE = { parachute: 'rgba(255,127,14,0.08)', powered: 'rgba(44,160,44,0.12)', constraint: 'rgba(148,103,189,0.10)',
  presolve: 'rgba(31,119,180,0.10)', presolveAlt: 'rgba(23,190,207,0.12)' };
export const LABEL = { parachute: '#8a5300', powered: '#1e6b1e', presolve: '#1f4e79' };
const AXIS_FONT = '11px system-ui, "DejaVu Sans", sans-serif';

function el(tag, attrs, ...kids) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) {
    if (v === null || v === undefined || v === false) continue;
    if (k === 'class') e.className = v;
    else if (k.startsWith('on')) e.addEventListener(k.slice(2), v);
    else e.setAttribute(k, v === true ? '' : String(v));
  }
  for (const c of kids.flat()) if (c !== null && c !== undefined) e.append(c instanceof Node ? c : document.createTextNode(String(c)));
  return e;
}

/** Round a value for a read-out or CSV. */
export function num(v, digits = 4) {
  if (!isNum(v)) return '–';
  const a = Math.abs(v);
  if (a !== 0 && (a < 1e-3 || a >= 1e6)) return v.toExponential(3);
  return String(Number(v.toPrecision(digits + 2)));
}

/** Log-axis labels at the powers of ten only (the minor lines stay unlabelled). */
export function logValues(u, splits) {
  return splits.map((v) => {
    if (!isNum(v) || v <= 0) return '';
    const e = Math.log10(v);
    if (Math.abs(e - Math.round(e)) > 1e-9) return '';
    return e >= -2 && e <= 4 ? String(10 ** Math.round(e)) : `1e${Math.round(e)}`;
  });
}

/**
 * A linear y range hugging the data (5 % padding): uPlot's default pads a
 * nearly constant series out to zero, which hides a cost that moves by
 * grams on a 3 t vehicle.
 */
export function tightRange(u, min, max) {
  if (!isNum(min) || !isNum(max)) return [0, 1];
  const span = max - min;
  const size = Math.max(Math.abs(min), Math.abs(max));
  if (span > 1e-9 * Math.max(size, 1)) return [min - 0.05 * span, max + 0.05 * span];
  // A constant series (no wind: 0 all along): a range its ticks can tell
  // apart, not a nanometre that reads "0, 0, 0".
  const pad = size > 0 ? size * 1e-3 : 1;
  return [min - pad, max + pad];
}

/** A y axis as wide as its longest tick label, so labels never run into the title. */
export function axisSize(self, values, axisIdx, cycleNum) {
  const axis = self.axes[axisIdx];
  if (cycleNum > 1) return axis._size;
  const longest = (values || []).reduce((n, v) => Math.max(n, String(v || '').length), 0);
  return Math.max(36, Math.ceil(longest * 6.6) + 16);
}

/** Integer-only ticks for iteration axes (no half iterations on short runs). */
export function intSplits(u, axisIdx, min, max, incr) {
  const step = Math.max(1, Math.ceil(incr));
  const out = [];
  // `|| 0`: no -0 tick from a range that starts below zero.
  for (let v = Math.ceil(min / step) * step || 0; v <= max; v += step) out.push(v);
  return out;
}

/**
 * Lines drawn over the plot in data coordinates: horizontal bounds
 * ({y, label, color, scale, from, to}), vertical markers ({x, label, color}),
 * a box ({x0, x1, y0, y1, label}) and background bands ({x0, x1, fill, label}).
 */
function overlayPlugin(getSpec) {
  const drawText = (ctx, text, x, y, color, align = 'left') => {
    ctx.font = AXIS_FONT;
    ctx.fillStyle = color;
    ctx.textAlign = align;
    ctx.fillText(text, x, y);
  };
  return {
    hooks: {
      drawClear: [(u) => {
        const spec = getSpec();
        const { ctx } = u;
        const { left, top, width, height } = u.bbox;
        ctx.save();
        for (const b of spec.bands || []) {
          const x0 = Math.max(left, u.valToPos(b.x0, 'x', true));
          const x1 = Math.min(left + width, u.valToPos(b.x1, 'x', true));
          if (!(x1 > x0)) continue;
          ctx.fillStyle = b.fill;
          ctx.fillRect(x0, top, x1 - x0, height);
        }
        ctx.restore();
      }],
      draw: [(u) => {
        const spec = getSpec();
        const { ctx } = u;
        const { left, top, width, height } = u.bbox;
        const pr = devicePixelRatio || 1;
        ctx.save();
        ctx.beginPath();
        ctx.rect(left, top, width, height);
        ctx.clip();
        ctx.lineWidth = 1.5 * pr;
        for (const b of spec.bands || []) {
          if (!b.label) continue;
          const x0 = u.valToPos(b.x0, 'x', true);
          // `labelRow` 1: below the first row (the powered label beside the parachute's).
          const y = top + (13 + 14 * (b.labelRow || 0)) * pr;
          if (x0 >= left && x0 <= left + width) drawText(ctx, b.label, x0 + 4 * pr, y, b.labelColor || LABEL.parachute);
        }
        for (const l of spec.hlines || []) {
          const y = u.valToPos(l.y, l.scale || 'y', true);
          if (!(y >= top && y <= top + height)) continue;
          const xa = isNum(l.from) ? Math.max(left, u.valToPos(l.from, 'x', true)) : left;
          const xb = isNum(l.to) ? Math.min(left + width, u.valToPos(l.to, 'x', true)) : left + width;
          ctx.strokeStyle = l.color || '#c5221f';
          ctx.setLineDash([6 * pr, 4 * pr]);
          ctx.beginPath(); ctx.moveTo(xa, y); ctx.lineTo(xb, y); ctx.stroke();
          if (l.label) drawText(ctx, l.label, xb - 4 * pr, y - 4 * pr, l.color || '#c5221f', 'right');
        }
        for (const m of spec.vlines || []) {
          const x = u.valToPos(m.x, 'x', true);
          if (!(x >= left && x <= left + width)) continue;
          ctx.strokeStyle = m.color || '#555';
          ctx.setLineDash([3 * pr, 3 * pr]);
          ctx.beginPath(); ctx.moveTo(x, top); ctx.lineTo(x, top + height); ctx.stroke();
          if (m.label) drawText(ctx, m.label, x + 3 * pr, top + height - 6 * pr, m.color || '#555');
        }
        ctx.setLineDash([]);
        for (const b of spec.boxes || []) {
          const xa = u.valToPos(b.x0, 'x', true);
          const xb = u.valToPos(b.x1, 'x', true);
          const ya = u.valToPos(b.y0, 'y', true);
          const yb = u.valToPos(b.y1, 'y', true);
          ctx.strokeStyle = b.color || '#c5221f';
          // At full extent a 10 m box is under a pixel: draw at least a 9 px square.
          const cx = (xa + xb) / 2;
          const cy = (ya + yb) / 2;
          const w = Math.max(Math.abs(xb - xa), 9 * pr);
          const hgt = Math.max(Math.abs(yb - ya), 9 * pr);
          ctx.strokeRect(cx - w / 2, cy - hgt / 2, w, hgt);
          if (b.label) drawText(ctx, b.label, cx + w / 2 + 4 * pr, cy - 4 * pr, b.color || '#c5221f');
        }
        for (const p of spec.points || []) {
          const x = u.valToPos(p.x, 'x', true);
          const y = u.valToPos(p.y, 'y', true);
          ctx.fillStyle = p.color || '#000';
          ctx.beginPath(); ctx.arc(x, y, 3.5 * pr, 0, 2 * Math.PI); ctx.fill();
        }
        ctx.restore();
      }],
    },
  };
}

/** Wheel zoom around the cursor and Alt+drag pan, on the x scale. */
function wheelPanPlugin() {
  return {
    hooks: {
      ready: [(u) => {
        const over = u.over;
        over.addEventListener('wheel', (e) => {
          e.preventDefault();
          const { left } = u.cursor;
          const xv = u.posToVal(left, 'x');
          const { min, max } = u.scales.x;
          const f = e.deltaY < 0 ? 0.8 : 1.25;
          u.setScale('x', { min: xv - (xv - min) * f, max: xv + (max - xv) * f });
        }, { passive: false });
        over.addEventListener('mousedown', (e) => {
          if (!e.altKey) return;
          e.stopPropagation();
          e.preventDefault();
          const x0 = e.clientX;
          const { min, max } = u.scales.x;
          const perPx = (max - min) / u.bbox.width * (devicePixelRatio || 1);
          const move = (ev) => {
            const dx = (ev.clientX - x0) * perPx;
            u.setScale('x', { min: min - dx, max: max - dx });
          };
          const up = () => { document.removeEventListener('mousemove', move); document.removeEventListener('mouseup', up); };
          document.addEventListener('mousemove', move);
          document.addEventListener('mouseup', up);
        }, true);
      }],
    },
  };
}

/** CSV of a figure's data (x, then every series), rows where x is set. */
export function toCsv(spec) {
  const head = [spec.xLabel, ...spec.series.map((s) => s.label)].map((t) => `"${String(t).replace(/"/g, '""')}"`).join(',');
  const rows = [head];
  const xs = spec.data[0];
  for (let i = 0; i < xs.length; i += 1) {
    rows.push([xs[i], ...spec.series.map((_, k) => spec.data[k + 1][i])].map((v) => (isNum(v) ? String(v) : '')).join(','));
  }
  return `${rows.join('\n')}\n`;
}

export function download(name, blob) {
  const a = el('a', { href: URL.createObjectURL(blob), download: name });
  document.body.append(a);
  a.click();
  setTimeout(() => { URL.revokeObjectURL(a.href); a.remove(); }, 1000);
}

/** The plot as a PNG: title, the canvas, and the legend's labels. */
function toPngCanvas(u, spec) {
  const src = u.ctx.canvas;
  const pr = devicePixelRatio || 1;
  const pad = 10 * pr;
  const titleH = 22 * pr;
  const legendH = 20 * pr * Math.ceil(spec.series.length / 3);
  const out = document.createElement('canvas');
  out.width = src.width + 2 * pad;
  out.height = src.height + titleH + legendH + 2 * pad;
  const ctx = out.getContext('2d');
  ctx.fillStyle = '#fff';
  ctx.fillRect(0, 0, out.width, out.height);
  ctx.fillStyle = '#1d232c';
  ctx.font = `600 ${13 * pr}px system-ui, "DejaVu Sans", sans-serif`;
  ctx.fillText(spec.title, pad, pad + 14 * pr);
  ctx.drawImage(src, pad, pad + titleH);
  ctx.font = `${12 * pr}px system-ui, "DejaVu Sans", sans-serif`;
  const colW = (out.width - 2 * pad) / 3;
  spec.series.forEach((s, i) => {
    const x = pad + (i % 3) * colW;
    const y = pad + titleH + src.height + 14 * pr + Math.floor(i / 3) * 20 * pr;
    ctx.fillStyle = s.color;
    ctx.fillRect(x, y - 6 * pr, 16 * pr, 3 * pr);
    ctx.fillStyle = '#1d232c';
    ctx.fillText(s.label, x + 22 * pr, y);
  });
  return out;
}

/**
 * A figure card. spec: {id, title, xLabel, yLabel, y2Label?, data: [xs, ys...],
 * series: [{label, color, dash?, scale?, width?, points?}], logY?, logX?, yRange?, intX?,
 * bands? ({x0, x1, fill, label, labelColor?, labelRow?}), hlines?, vlines?, boxes?,
 * points?, svgUrl?, fileBase, wide?, note?}.
 * Returns {card, update(data, extra)}.
 */
export function figure(spec) {
  const plotBox = el('div', { class: 'chart', 'data-figure': spec.id, 'data-state': 'ok' });
  const reset = el('button', { type: 'button', class: 'fig-btn', title: 'show everything again (or double-click the plot)' }, 'Reset');
  const png = el('button', { type: 'button', class: 'fig-btn', 'data-export': 'png', title: 'download this figure as PNG' }, 'PNG');
  const csv = el('button', { type: 'button', class: 'fig-btn', 'data-export': 'csv', title: 'download the plotted data as CSV' }, 'CSV');
  const svg = spec.svgUrl ? el('a', { class: 'fig-btn', href: spec.svgUrl, target: '_blank', rel: 'noopener', 'data-export': 'svg', title: 'the server-drawn SVG (a permalink)' }, 'SVG') : null;
  const note = el('div', { class: 'fig-note small muted' }, spec.note || '');
  const card = el('section', { class: `fig${spec.wide ? ' wide' : ''}`, 'data-chart': spec.id },
    el('div', { class: 'fig-head' }, el('h2', null, spec.title), el('span', { class: 'fig-tools' }, reset, png, csv, svg)),
    note, plotBox);
  let u = null;
  let current = spec;

  const opts = () => {
    // A bound near the data is brought into view; a far one (|α| ≤ 90°
    // on a 20° history) would squash the data and stays off-range.
    const withBounds = (key) => (u, min, max) => {
      let lo = min;
      let hi = max;
      const span = isNum(min) && isNum(max) ? Math.max(max - min, Math.abs(max) * 0.05) : 0;
      for (const l of current.hlines || []) {
        if ((l.scale || 'y') !== key || !isNum(l.y) || !(l.y >= min - span && l.y <= max + span)) continue;
        lo = Math.min(lo, l.y);
        hi = Math.max(hi, l.y);
      }
      return tightRange(u, lo, hi);
    };
    // `yRange` [lo, hi]: a quantity with fixed limits (the throttle's 0 to 1).
    const yRange = spec.yRange ? () => spec.yRange : withBounds('y');
    const scales = { x: spec.logX ? { time: false, distr: 3 } : { time: false }, y: spec.logY ? { distr: 3 } : { range: yRange } };
    if (spec.y2Label) scales.y2 = spec.logY2 ? { distr: 3 } : { range: withBounds('y2') };
    const axes = [
      { label: spec.xLabel, labelSize: 18, font: AXIS_FONT, labelFont: AXIS_FONT, size: 34, splits: spec.intX ? intSplits : undefined, values: spec.logX ? logValues : undefined },
      { label: spec.yLabel, labelSize: 18, font: AXIS_FONT, labelFont: AXIS_FONT, size: axisSize, values: spec.logY ? logValues : undefined },
    ];
    if (spec.y2Label) axes.push({ scale: 'y2', side: 1, label: spec.y2Label, labelSize: 18, font: AXIS_FONT, labelFont: AXIS_FONT, size: axisSize, grid: { show: false }, values: spec.logY2 ? logValues : undefined });
    return {
      width: Math.max(200, plotBox.clientWidth || 600),
      height: spec.height || HEIGHT,
      scales,
      axes,
      cursor: { drag: { x: true, y: false, setScale: true }, focus: { prox: 24 } },
      focus: { alpha: 0.35 },
      legend: { live: true },
      series: [
        { label: spec.xLabel, value: (self, v) => num(v) },
        ...spec.series.map((s) => ({
          label: s.label,
          stroke: s.color,
          width: s.width || 1.6,
          dash: s.dash,
          scale: s.scale || 'y',
          spanGaps: true,
          // uPlot's default: grid nodes appear as points once zoomed in far
          // enough to tell them apart (single-node spikes become visible).
          points: s.points ? { show: true, size: 7 } : { size: 5 },
          value: (self, v) => num(v),
        })),
      ],
      plugins: [overlayPlugin(() => current), wheelPanPlugin()],
      // The x range shown, on the node: what a zoom changed, readable by a test.
      hooks: { setScale: [(self, key) => { if (key === 'x') { plotBox.dataset.xMin = String(self.scales.x.min); plotBox.dataset.xMax = String(self.scales.x.max); } }] },
    };
  };

  function build() {
    if (u) u.destroy();
    plotBox.replaceChildren();
    u = new window.uPlot(opts(), current.data, plotBox);
    plotBox.dataset.xMin = String(u.scales.x.min);
    plotBox.dataset.xMax = String(u.scales.x.max);
    describe();
  }
  // What is drawn, for a reader of the DOM (the browser test): point and
  // series counts, series colours, and the marks drawn over the data.
  function describe() {
    plotBox.dataset.points = String(current.data[0].length);
    plotBox.dataset.series = String(current.series.length);
    plotBox.dataset.colors = JSON.stringify(current.series.map((x) => x.color));
    const n = (k) => (current[k] || []).length;
    plotBox.dataset.marks = JSON.stringify({ hlines: n('hlines'), vlines: n('vlines'), boxes: n('boxes'), bands: n('bands') });
  }
  // Shift+drag zooms both axes.
  plotBox.addEventListener('mousedown', (e) => { if (u) u.cursor.drag.y = e.shiftKey; }, true);
  reset.addEventListener('click', () => {
    if (!u) return;
    const xs = current.data[0];
    u.setScale('x', { min: xs[0], max: xs[xs.length - 1] });
    build();
  });
  png.addEventListener('click', () => {
    if (!u) return;
    toPngCanvas(u, current).toBlob((b) => download(`${current.fileBase}.png`, b), 'image/png');
  });
  csv.addEventListener('click', () => download(`${current.fileBase}.csv`, new Blob([toCsv(current)], { type: 'text/csv' })));

  const ro = new ResizeObserver(() => {
    const w = plotBox.clientWidth;
    if (!w) return;
    if (!u) { if (current.data[0].length) build(); return; }
    if (Math.abs(w - u.width) > 2) u.setSize({ width: w, height: spec.height || HEIGHT });
  });
  ro.observe(plotBox);

  function update(data, extra = {}) {
    const keepZoom = u && !extra.rebuild && data.length === current.data.length;
    current = { ...current, ...extra, data };
    spec = current;
    if (keepZoom) u.setData(data);
    else if (plotBox.clientWidth) build();
    describe();
  }
  if (!current.data[0].length) plotBox.dataset.state = 'empty';
  requestAnimationFrame(() => { if (!u && plotBox.clientWidth && current.data[0].length) build(); });
  return { card, update, get plot() { return u; } };
}

// ---------- data shaping ----------
/** The stored trajectory columns the figures draw (besides t_s). */
export const SERIES = ['x_m', 'y_m', 'vx_mps', 'vy_mps', 'theta_deg', 'alpha_deg', 'gamma_deg', 'q_pa', 'mach', 'wind_mps',
  'heat_rate_w_m2', 'load_g', 'mass_kg', 'throttle', 'thrust_direction_deg', 'phase'];
/** Series of a trajectory in ascending time (stored landing first, t <= 0). */
export function ascending(tr) {
  const n = (tr && tr.t_s) ? tr.t_s.length : 0;
  const idx = [];
  for (let i = n - 1; i >= 0; i -= 1) idx.push(i);
  // A series a result stored before it existed lacks (or has empty, like
  // the heat rate, load and mass of old results) comes out as nulls.
  const pick = (k) => idx.map((i) => (tr[k] && tr[k][i] !== undefined ? tr[k][i] : null));
  const out = { t: pick('t_s') };
  for (const k of SERIES) out[k] = pick(k);
  out.xkm = out.x_m.map((v) => (isNum(v) ? v / 1000 : null));
  out.ykm = out.y_m.map((v) => (isNum(v) ? v / 1000 : null));
  out.airspeed = out.vx_mps.map((vx, i) => {
    const vy = out.vy_mps[i];
    const w = out.wind_mps[i];
    return isNum(vx) && isNum(vy) && isNum(w) ? Math.hypot(vx - w, vy) : null;
  });
  out.speed = out.vx_mps.map((vx, i) => (isNum(vx) && isNum(out.vy_mps[i]) ? Math.hypot(vx, out.vy_mps[i]) : null));
  // Parachute deployment and ignition: the first node of the phase in ascending time.
  const start = (phase) => {
    const k = out.phase.indexOf(phase);
    return k >= 0 ? { t: out.t[k], x: out.xkm[k] } : null;
  };
  out.deploy = start('parachute');
  out.ignite = start('powered');
  return out;
}

/** The nodes of one phase of an `ascending` trajectory (the powered phase's figures). */
export function phaseOnly(tr, phase) {
  const idx = tr.phase.map((p, i) => (p === phase ? i : -1)).filter((i) => i >= 0);
  const out = { t: idx.map((i) => tr.t[i]) };
  for (const k of SERIES) out[k] = idx.map((i) => tr[k][i]);
  return out;
}

/** Align several (x, y) series on one ascending x (uPlot.join). */
export function joined(pairs) {
  const tables = pairs.map(([xs, ...ys]) => {
    const order = xs.map((_, i) => i).filter((i) => isNum(xs[i])).sort((a, b) => xs[a] - xs[b]);
    return [order.map((i) => xs[i]), ...ys.map((y) => order.map((i) => (isNum(y[i]) ? y[i] : null)))];
  });
  return window.uPlot.join(tables);
}

export const positive = (arr) => arr.map((v) => (isNum(v) && v > 0 ? v : null));
