// The studio page of `luxogp run --interactive`: the gallery of the round that waits, every candidate
// playing in 3-D on the same goals, and the animator's picks sent back.  Text from the run goes in with
// textContent only; the picks carry the run's token (a header no other site's page can send).
import { MotionViewer } from './viewer.js';

const $ = (id) => document.getElementById(id);
const fmt = (v, digits = 2) => (Number.isFinite(v) ? v.toFixed(digits) : '–');
const MARKS = [['favourite', '★ favourite'], ['reject', '✕ reject'], ['keep', 'keep']];

function el(tag, attrs = {}, text = '') {
  const node = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) node.setAttribute(k, v);
  if (text) node.textContent = text;
  return node;
}

export class Studio {
  constructor(data) {
    this.data = data;
    this.round = null;  // the round drawn
    this.sent = new Set();  // rounds answered from this page
    this.viewers = [];
    this.marks = new Map();  // slot -> Set of marks
    $('send-picks').addEventListener('click', () => this.send(false));
    $('skip-round').addEventListener('click', () => this.send(true));
  }

  async poll() {
    let info;
    try {
      const response = await fetch(this.data.round_url, { cache: 'no-store' });
      if (!response.ok) return;
      info = await response.json();
    } catch (error) {
      this.status('the run is not answering (it may have ended)');
      return;
    }
    const status = info.status;
    document.body.dataset.status = status;
    if (status === 'waiting' && info.round && info.round.round !== this.round) {
      this.draw(info.round);
    }
    if (status === 'waiting' && info.round) {
      const left = Number.isFinite(info.seconds_left) ? ` · ${Math.ceil(info.seconds_left)} s left` : '';
      const done = this.sent.has(info.round.round) ? 'picks sent' : 'waiting for your picks';
      this.status(`round ${info.round.round}, after generation ${info.round.generation}: ${done}${left}`);
    } else if (status === 'evolving') {
      this.status(`evolving: round ${info.last_round ?? '–'} is behind; the next gallery comes when it is due`);
      this.enable(false);
    } else if (status === 'done') {
      this.status('the run has finished: its report has the best of run');
      this.enable(false);
    }
  }

  status(text) { $('studio-status').textContent = text; }

  enable(on) {
    for (const b of document.querySelectorAll('#gallery button, #send-picks, #skip-round')) b.disabled = !on;
  }

  draw(round) {
    for (const v of this.viewers) v.dispose();
    this.viewers = [];
    this.marks = new Map();
    this.round = round.round;
    const gallery = $('gallery');
    gallery.replaceChildren();
    gallery.dataset.round = String(round.round);
    for (const c of round.candidates) gallery.appendChild(this.card(c, round));
    $('picks-note').textContent = '';
    this.enable(true);
  }

  card(c, round) {
    const card = el('article', { class: 'candidate', 'data-slot': String(c.slot), 'data-digest': c.digest });
    const head = el('h3', {}, `candidate ${c.slot + 1}`);
    if (c.favourite_before) head.appendChild(el('span', { class: 'tag' }, '★ your favourite before'));
    card.appendChild(head);
    const stage = el('div', { class: 'stage' });
    card.appendChild(stage);
    const picker = el('select', { class: 'clip', 'aria-label': 'goal' });
    card.appendChild(picker);
    const facts = el('dl', { class: 'figures' });
    const rows = [['fitness', fmt(c.fitness, 3)], ['apex', `${fmt(100 * c.seen.apex_m, 1)} cm`],
      ['off the X at the end', `${fmt(100 * c.seen.end_error_m, 1)} cm`]];
    for (const name of round.features) {
      if (name !== 'apex' && name !== 'final_distance') rows.push([name, fmt(c.figures[name], 2)]);
    }
    for (const [k, v] of rows) { facts.appendChild(el('dt', {}, k)); facts.appendChild(el('dd', {}, v)); }
    card.appendChild(facts);
    const buttons = el('div', { class: 'marks' });
    this.marks.set(c.slot, new Set());
    for (const [mark, label] of MARKS) {
      const b = el('button', { type: 'button', class: `mark mark-${mark}`, 'aria-pressed': 'false',
        'data-mark': mark }, label);
      b.addEventListener('click', () => this.toggle(c.slot, mark, card));
      buttons.appendChild(b);
    }
    card.appendChild(buttons);
    this.load(stage, picker, c);
    return card;
  }

  async load(stage, picker, c) {
    const viewer = new MotionViewer(stage);
    this.viewers.push(viewer);
    const buffer = await (await fetch(`/${c.motion}`)).arrayBuffer();
    const clips = await viewer.load(buffer);
    picker.replaceChildren(...clips.map((name, i) => new Option(name, String(i))));
    picker.addEventListener('change', () => viewer.select(Number(picker.value)));
    stage.dataset.loaded = 'true';
  }

  toggle(slot, mark, card) {
    const marks = this.marks.get(slot);
    if (marks.has(mark)) marks.delete(mark); else marks.add(mark);
    if (mark === 'favourite' && marks.has('favourite')) marks.delete('reject');
    if (mark === 'reject' && marks.has('reject')) marks.delete('favourite');
    for (const b of card.querySelectorAll('button.mark')) {
      b.setAttribute('aria-pressed', String(marks.has(b.dataset.mark)));
    }
    card.classList.toggle('is-favourite', marks.has('favourite'));
    card.classList.toggle('is-reject', marks.has('reject'));
  }

  picks() {
    const of = (mark) => [...this.marks].filter(([, m]) => m.has(mark)).map(([slot]) => slot);
    return { favourites: of('favourite'), rejects: of('reject'), keep: of('keep') };
  }

  async send(none) {
    const picks = none ? { favourites: [], rejects: [], keep: [] } : this.picks();
    const body = JSON.stringify({ round: this.round, ...picks });
    this.enable(false);
    let reply;
    try {
      const response = await fetch(this.data.picks_url, {
        method: 'POST', body, cache: 'no-store', credentials: 'same-origin',
        headers: { 'Content-Type': 'application/json', [this.data.token_header]: this.data.token },
      });
      reply = await response.json();
    } catch (error) {
      reply = { ok: false, reason: 'the run did not answer' };
    }
    if (reply.ok) {
      this.sent.add(this.round);
      $('picks-note').textContent = none ? 'sent: no picks this round'
        : `sent: ${picks.favourites.length} favourite(s), ${picks.rejects.length} reject(s), `
          + `${picks.keep.length} kept`;
    } else {
      $('picks-note').textContent = `not taken: ${reply.reason}`;
      this.enable(true);
    }
  }
}

export async function startStudio(data) {
  const studio = new Studio(data);
  window.luxogp.studio = studio;
  await studio.poll();
  setInterval(() => studio.poll(), data.interval || 1000);
}
