// The behaviour of a luxogp report page: the motion viewer, the curves, the list of runs (sorted,
// filtered, grouped by sweep, ticked to compare), and (when the page comes from `luxogp serve`)
// updates as running runs finish generations.  Text from a run goes in with textContent only.
import { lineChart } from './charts.js';
import { startStudio } from './studio.js';
import { MotionViewer, base64Buffer } from './viewer.js';

const data = JSON.parse(document.getElementById('luxogp-data').textContent);
const state = {
  data, viewer: null, clips: [], generations: [], generation: data.generation, polls: 0,
  xAxis: 'individuals', runs: [], selected: new Set(), logs: new Map(), sort: { key: null, dir: 1 },
};
window.luxogp = state;

const $ = (id) => document.getElementById(id);
const column = (log, name) => (log && log[name]) || [];
const fmt = (v, digits = 3) => (Number.isFinite(v) ? v.toFixed(digits) : '–');
const PALETTE = ['#1f6feb', '#cf222e', '#1a7f37', '#8250df', '#bc4c00', '#0a7ea4', '#bf3989', '#6e7781',
  '#9a6700', '#116329'];
const X_LABELS = { individuals: 'individuals examined', generation: 'generation', elapsed_s: 'wall time (s)' };

/** A wall time as people say it: 42 s, 3 min 05 s, 2 h 04 min. */
export function duration(seconds) {
  if (!Number.isFinite(seconds)) return '–';
  const s = Math.round(seconds);
  if (s < 60) return `${s} s`;
  if (s < 3600) return `${Math.floor(s / 60)} min ${String(s % 60).padStart(2, '0')} s`;
  return `${Math.floor(s / 3600)} h ${String(Math.floor((s % 3600) / 60)).padStart(2, '0')} min`;
}

// --------------------------------------------------------------------------- curves

/** What each chart draws: for one run, several columns; for runs compared, one column a run. */
const CHARTS = {
  fitness: { title: 'Fitness of each generation (lower is better)', y: 'fitness',
    one: [['best', 'best_fitness', ''], ['median', 'median_fitness', '2 3'], ['best at φ = 1', 'best_final_fitness', '5 3']],
    many: ['best_final_fitness', 'best at φ = 1'] },
  hits: { title: 'Hits of the best of each generation', y: 'hits', yMin: 0,
    one: [['hits of the best', 'best_hits', '']], many: ['best_hits', 'hits'] },
  diversity: { title: 'Diversity: distinct individuals', y: 'fraction distinct', yMin: 0,
    one: [['distinct', 'distinct', '']], many: ['distinct', 'distinct'] },
  size: { title: 'Mean tree size (bloat)', y: 'nodes', yMin: 0,
    one: [['mean size', 'mean_size', '']], many: ['mean_size', 'mean size'] },
};
const ONE_COLORS = ['#1f6feb', '#8b949e', '#cf222e'];

function draw(name, series) {
  const svg = $(`${name}-chart`);
  if (!svg) return;
  const chart = CHARTS[name];
  lineChart(svg, series, { title: chart.title, x: X_LABELS[state.xAxis], y: chart.y, yMin: chart.yMin },
    $(`${name}-readout`));
}

/** One run's curves. */
function drawCurves(log) {
  state.log = log;
  const x = column(log, state.xAxis);
  for (const [name, chart] of Object.entries(CHARTS)) {
    draw(name, chart.one.map(([label, key, dash], i) => ({
      name: label, x, values: column(log, key), color: name === 'hits' ? '#1a7f37' : ONE_COLORS[i], dash })));
  }
}

/** The ticked runs' curves, one colour a run. */
function drawCompared() {
  const runs = state.runs.filter((r) => state.selected.has(r.path) && state.logs.has(r.path));
  for (const [name, chart] of Object.entries(CHARTS)) {
    const [key] = chart.many;
    draw(name, runs.map((r) => {
      const log = state.logs.get(r.path).log;
      return { name: r.path, x: column(log, state.xAxis), values: column(log, key), color: colorOf(r.path) };
    }));
  }
  const count = $('compared');
  if (count) count.textContent = String(runs.length);
}

function redraw() {
  if (data.kind === 'run') drawCurves(state.log); else drawCompared();
}

function setupAxis() {
  const pick = $('x-axis');
  if (!pick) return;
  pick.value = state.xAxis;
  pick.addEventListener('change', () => { state.xAxis = pick.value; redraw(); });
}

// --------------------------------------------------------------------------- a run's header

function showProgress(info) {
  if ($('generation')) $('generation').textContent = info.generation ?? '–';
  if ($('best-fitness')) $('best-fitness').textContent = fmt(info.best_of_run);
  if ($('run-state')) {
    $('run-state').textContent = info.state;
    $('run-state').className = `state state-${info.state}`;
  }
  const pace = info.pace || {};
  if ($('elapsed')) $('elapsed').textContent = duration(pace.elapsed_s);
  if ($('sims-per-s')) $('sims-per-s').textContent = Number.isFinite(pace.sims_per_s) ? String(+pace.sims_per_s.toPrecision(3)) : '–';
  if ($('eta')) {
    $('eta').textContent = duration(pace.eta_s);
    $('eta-box').hidden = !(info.state === 'running' && Number.isFinite(pace.eta_s));
  }
}

// --------------------------------------------------------------------------- the viewer

async function bytesOf(motion) {
  return motion.base64 ? base64Buffer(motion.base64) : (await fetch(motion.url)).arrayBuffer();
}

function clockText(v) {
  const speed = v.speed === 1 ? '' : ` · ${v.speed}×`;
  const lift = ` · lowest point ${(v.clearance * 100).toFixed(1)} cm up`;
  return `frame ${v.frameNumber} / ${v.frames - 1} at ${+v.fps.toFixed(3)} fps · ${v.time.toFixed(2)} / `
    + `${v.duration.toFixed(2)} s${speed}${lift}`;
}

async function startViewer(motion) {
  const stage = document.querySelector('#viewer .stage');
  if (!stage || !motion || state.viewer) return;
  const buffer = await bytesOf(motion);
  const scrubber = $('scrubber');
  const clock = $('clock');
  const play = $('play');
  let dragging = false;
  const viewer = new MotionViewer(stage, {
    onFrame: (v) => {
      if (!dragging && v.duration > 0) scrubber.value = String(Math.round((v.time / v.duration) * 1000));
      clock.textContent = clockText(v);
    },
    onEnd: () => { play.textContent = 'Play'; },
  });
  state.viewer = viewer;
  state.clips = await viewer.load(buffer);
  const picker = $('clip');
  picker.replaceChildren(...state.clips.map((name, i) => new Option(name, String(i))));
  picker.addEventListener('change', () => {
    if (picker.value === 'generations') {  // the slider's generation again
      viewer.selectGeneration(Number($('generation-slider').value));
      showGeneration(Number($('generation-slider').value));
      return;
    }
    viewer.select(Number(picker.value));
    showGeneration(null);
  });
  const setPlaying = (playing) => {
    viewer.setPlaying(playing);
    play.textContent = viewer.playing ? 'Pause' : 'Play';
  };
  play.addEventListener('click', () => setPlaying(!viewer.playing));
  const step = (n) => { viewer.step(n); play.textContent = 'Play'; };
  $('step-back').addEventListener('click', () => step(-1));
  $('step-forward').addEventListener('click', () => step(1));
  $('speed').addEventListener('change', () => viewer.setSpeed(Number($('speed').value)));
  $('loop').addEventListener('change', () => viewer.setLoop($('loop').checked));
  $('follow').addEventListener('change', () => viewer.setFollow($('follow').checked));
  $('reset-camera').addEventListener('click', () => viewer.resetCamera());
  scrubber.addEventListener('pointerdown', () => { dragging = true; });
  scrubber.addEventListener('pointerup', () => { dragging = false; });
  scrubber.addEventListener('input', () => viewer.seek((Number(scrubber.value) / 1000) * viewer.duration));
  document.addEventListener('keydown', (event) => {  // an animator's keys, unless typing in a field
    if (event.target.closest && event.target.closest('input, select, textarea, button')) return;
    if (event.key === ' ') { event.preventDefault(); setPlaying(!viewer.playing); }
    else if (event.key === 'ArrowLeft') { event.preventDefault(); step(-1); }
    else if (event.key === 'ArrowRight') { event.preventDefault(); step(1); }
  });
  document.querySelector('#viewer .waiting')?.remove();
  for (const row of document.querySelectorAll('#viewer .controls:not(#evolution)')) row.hidden = false;
  if (data.generations) await startGenerations(data.generations);
}

/** The slider over the kept generations' best motions (`generations.glb`). */
async function startGenerations(source) {
  const viewer = state.viewer;
  state.generations = await viewer.loadGenerations(await bytesOf(source));
  if (!state.generations.length) return;
  const slider = $('generation-slider');
  slider.max = String(state.generations.length - 1);
  slider.value = String(state.generations.length - 1);
  const goal = viewer.generationCase;
  const where = Number.isFinite(goal) ? ` at ${goal.toFixed(3)} m` : '';
  $('clip').appendChild(new Option(`each generation's best${where}`, 'generations'));
  slider.addEventListener('input', () => {
    viewer.selectGeneration(Number(slider.value));
    $('clip').value = 'generations';
    showGeneration(Number(slider.value));
  });
  $('evolution').hidden = false;
  showGeneration(null);
}

function showGeneration(index) {
  const label = $('generation-label');
  if (!label || !state.generations.length) return;
  if (index === null) {
    const goal = state.viewer.generationCase;
    const where = Number.isFinite(goal) ? ` at the ${goal.toFixed(3)} m goal`
      : Array.isArray(goal) ? ` on the case (${goal.map((v) => +v.toPrecision(4)).join(', ')})` : '';
    label.textContent = `move to watch the best of each generation${where} (${state.generations.length} kept)`;
    return;
  }
  const name = state.generations[index];
  const number = Number(name.replace(/^generation /, ''));
  const row = column(state.log, 'generation').indexOf(number);
  const best = row >= 0 ? column(state.log, 'best_final_fitness')[row] : undefined;
  label.textContent = `${name}${Number.isFinite(best) ? ` · best at φ = 1 ${fmt(best)}` : ''} · ${index + 1} of `
    + `${state.generations.length} kept`;
}

async function poll() {
  try {
    const response = await fetch(data.live, { cache: 'no-store' });
    if (!response.ok) return;
    const info = await response.json();
    state.polls += 1;
    showProgress(info);
    if (info.generation !== state.generation) {
      state.generation = info.generation;
      drawCurves(info.log);
    }
    if (info.motion && !state.viewer) await startViewer(info.motion);
    if (info.state !== 'running') {
      clearInterval(state.timer);
      if (info.state === 'finished' && $('reload-note')) $('reload-note').hidden = false;
    }
  } catch (error) {
    console.warn('luxogp: could not update the page:', error);
  }
}

// --------------------------------------------------------------------------- a list of runs

/** A path of the runs folder as a URL path: each segment percent-encoded. */
export function encodePath(path) {
  return path.split('/').map(encodeURIComponent).join('/');
}

/** A listed run's link: built from its path on the runs page (the server's root), as given on a sweep's. */
function hrefOf(run) {
  if (data.kind !== 'index') return run.href;
  return run.path === '.' ? '/' : `/${encodePath(run.path)}/`;
}

function colorOf(path) {
  const i = state.runs.findIndex((r) => r.path === path);
  return PALETTE[(i < 0 ? 0 : i) % PALETTE.length];
}

/** The sweep a listed run belongs to ('' for none): its path's first segments. */
function sweepOf(run) {
  const parts = run.path.split('/');
  const depth = run.sweep_depth;
  return Number.isInteger(depth) && depth > 0 && depth < parts.length ? parts.slice(0, -depth).join('/') : '';
}

/** The link to a listed run's sweep's page. */
function sweepHref(run) {
  return `/${encodePath(sweepOf(run))}/`;
}

function settingsText(run) {
  const s = run.settings || {};
  const size = s.population != null ? `${s.population} × ${s.generations ?? '?'}` : null;
  return [s.task, s.backend, size, s.selection, s.seed != null ? `seed ${s.seed}` : null]
    .filter((v) => v != null && v !== '').join(' · ');
}

function paceText(run) {
  const p = run.pace || {};
  const parts = [];
  if (run.state === 'running' && Number.isFinite(p.eta_s)) parts.push(`${duration(p.eta_s)} left`);
  if (Number.isFinite(p.sims_per_s)) parts.push(`${+p.sims_per_s.toPrecision(3)} sims/s`);
  if (Number.isFinite(p.elapsed_s)) parts.push(`${duration(p.elapsed_s)} ${run.state === 'running' ? 'so far' : 'in all'}`);
  return parts.join(' · ') || '–';
}

const SORT_KEYS = {
  path: (r) => r.path, state: (r) => r.state, generation: (r) => r.generation ?? -1,
  best_of_run: (r) => (Number.isFinite(r.best_of_run) ? r.best_of_run : Infinity), settings: settingsText,
  pace: (r) => r.pace?.sims_per_s ?? -1, updated: (r) => r.updated || '',
};

function shown() {
  const text = ($('filter')?.value || '').trim().toLowerCase();
  const only = $('state-filter')?.value || '';
  const words = text.split(/\s+/).filter(Boolean);
  const runs = state.runs.filter((r) => (!only || r.state === only) && words.every((w) =>
    `${r.path} ${r.name || ''} ${r.state} ${settingsText(r)}`.toLowerCase().includes(w)));
  const { key, dir } = state.sort;
  if (key) {
    const value = SORT_KEYS[key];
    runs.sort((a, b) => {
      const va = value(a);
      const vb = value(b);
      return (va < vb ? -1 : va > vb ? 1 : 0) * dir;
    });
  }
  return runs;
}

function cell(row, content, className = '') {
  const td = row.insertCell();
  if (className) td.className = className;
  if (content instanceof Node) td.appendChild(content); else td.textContent = content;
  return td;
}

function link(href, text, className = '') {
  const a = document.createElement('a');
  a.href = href;
  a.textContent = text;
  if (className) a.className = className;
  return a;
}

function runRow(body, run) {
  const row = body.insertRow();
  row.dataset.state = run.state;
  row.dataset.path = run.path;
  const box = document.createElement('label');
  box.className = 'pick';
  const tick = document.createElement('input');
  tick.type = 'checkbox';
  tick.checked = state.selected.has(run.path);
  tick.setAttribute('aria-label', `compare ${run.path}`);
  tick.addEventListener('change', () => select(run.path, tick.checked));
  const swatch = document.createElement('span');
  swatch.className = 'swatch';
  swatch.style.background = colorOf(run.path);
  box.append(tick, swatch);
  cell(row, box);
  const thumb = document.createElement(run.thumbnail ? 'img' : 'span');
  thumb.className = 'thumb';
  if (run.thumbnail) {  // on the runs page, the preview's URL from the run's path; on a sweep's, as given
    thumb.src = data.kind === 'index' ? `${hrefOf(run)}preview.gif` : run.thumbnail;
    thumb.alt = '';
  }
  cell(row, thumb);
  const name = cell(row, link(hrefOf(run), run.path, 'run-link'));
  if (run.motion) {
    name.append(' ');
    name.appendChild(link(`${hrefOf(run)}#viewer`, '▶ motion', 'motion-link'));
  }
  const badge = document.createElement('span');
  badge.className = `state state-${run.state}`;
  badge.textContent = run.state;
  const stateCell = cell(row, badge);
  if (run.reason) stateCell.title = run.reason;
  cell(row, `${run.generation ?? '–'}${run.last_generation != null ? ` / ${run.last_generation}` : ''}`, 'num');
  cell(row, fmt(run.best_of_run), 'num');
  cell(row, settingsText(run), 'settings');
  cell(row, paceText(run), 'pace');
  cell(row, run.updated || '');
}

function drawRuns() {
  const body = $('runs-body');
  if (!body) return;
  const runs = shown();
  body.replaceChildren();
  const groups = new Map();
  for (const run of runs) {
    const sweep = sweepOf(run);
    if (!groups.has(sweep)) groups.set(sweep, []);
    groups.get(sweep).push(run);
  }
  const order = [...groups.keys()].sort((a, b) => (a === '' ? -1 : b === '' ? 1 : a < b ? -1 : 1));
  for (const sweep of order) {
    const members = groups.get(sweep);
    if (sweep) {
      const head = body.insertRow();
      head.className = 'group';
      head.dataset.sweep = sweep;
      const td = head.insertCell();
      td.colSpan = 9;
      td.append('sweep ');
      td.appendChild(link(sweepHref(members[0]), sweep, 'sweep-link'));
      const all = state.runs.filter((r) => sweepOf(r) === sweep);
      td.append(` · ${all.length} runs, ${all.filter((r) => r.state === 'finished').length} finished`
        + `, ${all.filter((r) => r.state === 'running').length} running`);
    }
    for (const run of members) runRow(body, run);
  }
  const count = $('runs-count');
  if (count) {
    count.textContent = `${runs.length} of ${state.runs.length} runs shown; `;
    const compared = document.createElement('b');
    compared.id = 'compared';
    count.append(compared, ' ticked drawn below');
  }
  for (const th of document.querySelectorAll('#runs th[data-sort]')) {
    const on = th.dataset.sort === state.sort.key;
    th.setAttribute('aria-sort', on ? (state.sort.dir > 0 ? 'ascending' : 'descending') : 'none');
  }
}

async function fetchLog(run) {
  const known = state.logs.get(run.path);
  if (known && known.generation === run.generation) return;
  if (run.log) { state.logs.set(run.path, { generation: run.generation, log: run.log }); return; }
  if (!run.state_url) return;
  const response = await fetch(run.state_url, { cache: 'no-store' });
  if (response.ok) state.logs.set(run.path, { generation: run.generation, log: (await response.json()).log });
}

async function select(path, on) {
  if (on) state.selected.add(path); else state.selected.delete(path);
  await refreshCompared();
}

async function refreshCompared() {
  const runs = state.runs.filter((r) => state.selected.has(r.path));
  try {
    await Promise.all(runs.map(fetchLog));
  } catch (error) {
    console.warn('luxogp: could not read a run\'s log:', error);
  }
  drawCompared();
}

function setRuns(runs) {
  const text = JSON.stringify(runs);
  if (text === state.runsShown) return false;  // unchanged: keep the rows (and their images)
  state.runsShown = text;
  const first = !state.runs.length;
  state.runs = runs;
  const known = new Set(runs.map((r) => r.path));
  for (const path of [...state.selected]) if (!known.has(path)) state.selected.delete(path);
  if (first) for (const r of runs.slice(0, 5)) state.selected.add(r.path);  // the first few, to start with
  drawRuns();
  return true;
}

function setupList() {
  $('filter')?.addEventListener('input', drawRuns);
  $('state-filter')?.addEventListener('change', drawRuns);
  for (const th of document.querySelectorAll('#runs th[data-sort]')) {
    th.addEventListener('click', () => {
      const key = th.dataset.sort;
      state.sort = { key, dir: state.sort.key === key ? -state.sort.dir : 1 };
      drawRuns();
    });
  }
  $('select-all')?.addEventListener('click', () => {
    for (const r of shown()) state.selected.add(r.path);
    drawRuns();
    refreshCompared();
  });
  $('select-none')?.addEventListener('click', () => {
    state.selected.clear();
    drawRuns();
    refreshCompared();
  });
}

async function pollRuns() {
  try {
    const response = await fetch(data.live, { cache: 'no-store' });
    if (response.ok) {
      if (setRuns((await response.json()).runs)) await refreshCompared();
      state.polls += 1;
    }
  } catch (error) {
    console.warn('luxogp: could not update the list:', error);
  }
}

async function main() {
  setupAxis();
  if (data.kind === 'run') {
    drawCurves(data.log);
    await startViewer(data.motion);
    if (data.live && data.state === 'running') state.timer = setInterval(poll, data.interval || 2000);
  } else if (data.kind === 'studio') {
    await startStudio(data);
  } else if (data.kind === 'index' || data.kind === 'sweep') {
    setupList();
    setRuns(data.runs || []);
    await refreshCompared();
    if (data.live) state.timer = setInterval(pollRuns, data.interval || 2000);
  }
  state.ready = true;
  document.body.dataset.ready = 'true';
}

main().catch((error) => {
  console.error('luxogp report:', error);
  const box = $('page-error');
  if (box) { box.hidden = false; box.textContent = `The page could not be drawn: ${error.message}`; }
});
