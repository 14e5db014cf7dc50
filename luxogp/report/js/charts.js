// Small SVG line charts for the report: no library, so the page stays one file.  Hovering a chart
// shows the value of every curve at the nearest x, in the chart's read-out line.
const SVG = 'http://www.w3.org/2000/svg';
const WIDTH = 460;
const HEIGHT = 260;
const MARGIN = { left: 58, right: 12, top: 26, bottom: 40 };

function el(name, attrs = {}, parent = null) {
  const node = document.createElementNS(SVG, name);
  for (const [key, value] of Object.entries(attrs)) node.setAttribute(key, value);
  if (parent) parent.appendChild(node);
  return node;
}

/** About `count` round tick values covering [low, high]. */
export function ticks(low, high, count = 5) {
  if (!(high > low)) return [low];
  const raw = (high - low) / count;
  const power = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 5, 10].map((m) => m * power).find((s) => s >= raw);
  const out = [];
  for (let v = Math.ceil(low / step) * step; v <= high + step * 1e-9; v += step) out.push(+v.toPrecision(12));
  return out;
}

function extent(values) {
  const finite = values.filter((v) => Number.isFinite(v));
  return finite.length ? [Math.min(...finite), Math.max(...finite)] : [0, 1];
}

/** A number as a read-out shows it: 4 significant digits, integers whole. */
export function readable(v) {
  if (!Number.isFinite(v)) return '–';
  return Number.isInteger(v) ? String(v) : String(+v.toPrecision(4));
}

function tickText(t) {
  return Math.abs(t) >= 10000 ? `${t / 1000}k` : String(t);
}

/** The finite points of a series, as [x, y] pairs. */
function points(s) {
  return s.x.map((v, j) => [v, s.values[j]]).filter(([px, py]) => Number.isFinite(px) && Number.isFinite(py));
}

/**
 * Draw `series` ([{name, x, values, color, dash}]) into `svg`, replacing what was there; each series
 * has its own x values (runs differ in length).  `labels` = {x, y, title, yMin}; `readout` (an
 * element) gets the values at the pointer's x while the pointer is over the chart.
 */
export function lineChart(svg, series, labels = {}, readout = null) {
  while (svg.firstChild) svg.removeChild(svg.firstChild);
  const m = MARGIN;
  svg.setAttribute('viewBox', `0 0 ${WIDTH} ${HEIGHT}`);
  svg.setAttribute('role', 'img');
  const drawn = series.map((s) => ({ ...s, points: points(s) }));
  const [x0, x1] = extent(drawn.flatMap((s) => s.points.map(([px]) => px)));
  let [y0, y1] = extent(drawn.flatMap((s) => s.points.map(([, py]) => py)));
  if (labels.yMin !== undefined) y0 = Math.min(y0, labels.yMin);
  if (y0 === y1) y1 = y0 + 1;
  const sx = (v) => m.left + ((v - x0) / (x1 - x0 || 1)) * (WIDTH - m.left - m.right);
  const sy = (v) => HEIGHT - m.bottom - ((v - y0) / (y1 - y0)) * (HEIGHT - m.top - m.bottom);
  el('text', { x: m.left, y: 16, class: 'chart-title' }, svg).textContent = labels.title || '';
  const axes = el('g', { class: 'axes' }, svg);
  for (const t of ticks(y0, y1)) {
    el('line', { x1: m.left, x2: WIDTH - m.right, y1: sy(t), y2: sy(t), class: 'grid' }, axes);
    el('text', { x: m.left - 6, y: sy(t) + 4, 'text-anchor': 'end' }, axes).textContent = String(t);
  }
  for (const t of ticks(x0, x1, 4)) {
    el('text', { x: sx(t), y: HEIGHT - m.bottom + 16, 'text-anchor': 'middle' }, axes).textContent = tickText(t);
  }
  el('text', { x: (m.left + WIDTH - m.right) / 2, y: HEIGHT - 6, 'text-anchor': 'middle' }, axes).textContent =
    labels.x || '';
  el('text', { x: 14, y: (m.top + HEIGHT - m.bottom) / 2, 'text-anchor': 'middle',
    transform: `rotate(-90 14 ${(m.top + HEIGHT - m.bottom) / 2})` }, axes).textContent = labels.y || '';
  const legend = el('g', { class: 'legend' }, svg);
  if (drawn.length) {  // a pale card behind the names, so that curves under it do not hide them
    el('rect', { x: WIDTH - m.right - 156, y: m.top - 6, width: 152, height: drawn.length * 15 + 6, rx: 3,
      class: 'legend-card' }, legend);
  }
  drawn.forEach((s, i) => {
    const d = s.points.map(([px, py], j) => `${j ? 'L' : 'M'}${sx(px).toFixed(1)},${sy(py).toFixed(1)}`).join('');
    el('path', { d, fill: 'none', stroke: s.color, 'stroke-width': 2, 'stroke-dasharray': s.dash || '',
      class: 'series', 'data-name': s.name }, svg);
    if (s.points.length === 1) {  // one generation so far: a dot, not an invisible line
      const [px, py] = s.points[0];
      el('circle', { cx: sx(px), cy: sy(py), r: 2.5, fill: s.color }, svg);
    }
    const lx = WIDTH - m.right - 150;
    const ly = m.top + 4 + i * 15;
    el('line', { x1: lx, x2: lx + 18, y1: ly, y2: ly, stroke: s.color, 'stroke-width': 2,
      'stroke-dasharray': s.dash || '' }, legend);
    el('text', { x: lx + 24, y: ly + 4 }, legend).textContent = s.name;
  });
  svg.appendChild(legend);  // over the curves
  const guide = el('g', { class: 'hover', visibility: 'hidden' }, svg);
  const line = el('line', { y1: m.top, y2: HEIGHT - m.bottom, class: 'guide' }, guide);
  const dots = drawn.map((s) => el('circle', { r: 3.5, fill: s.color, stroke: '#fff', 'stroke-width': 1 }, guide));
  const hit = el('rect', { x: m.left, y: m.top, width: WIDTH - m.left - m.right, height: HEIGHT - m.top - m.bottom,
    fill: 'transparent', class: 'hit' }, svg);

  /** The read-out at data x `xv`: each series' nearest point. */
  const show = (xv) => {
    const parts = [];
    drawn.forEach((s, i) => {
      if (!s.points.length) { dots[i].setAttribute('visibility', 'hidden'); return; }
      const [px, py] = s.points.reduce((a, b) => (Math.abs(b[0] - xv) < Math.abs(a[0] - xv) ? b : a));
      dots[i].setAttribute('visibility', 'visible');
      dots[i].setAttribute('cx', sx(px));
      dots[i].setAttribute('cy', sy(py));
      parts.push({ name: s.name, x: px, y: py });
    });
    if (!parts.length) return;
    line.setAttribute('x1', sx(parts[0].x));
    line.setAttribute('x2', sx(parts[0].x));
    guide.setAttribute('visibility', 'visible');
    if (readout) {
      const same = parts.every((p) => p.x === parts[0].x);
      readout.textContent = (same ? `${labels.x || 'x'} ${readable(parts[0].x)}: ` : '')
        + parts.map((p) => `${p.name} ${readable(p.y)}${same ? '' : ` (at ${readable(p.x)})`}`).join(' · ');
    }
  };
  hit.addEventListener('pointermove', (event) => {
    const box = svg.getBoundingClientRect();
    const vx = ((event.clientX - box.left) / (box.width || 1)) * WIDTH;
    show(x0 + ((vx - m.left) / (WIDTH - m.left - m.right)) * (x1 - x0));
  });
  hit.addEventListener('pointerleave', () => {
    guide.setAttribute('visibility', 'hidden');
    if (readout) readout.textContent = '\u00a0';
  });
  return svg;
}
