// The studies list: newest first, filtered by state, kept current by
// incremental polling of GET /studies?updated_after=<cursor>.
import { getJson, studyUrl } from './api.js';
import { Poller } from './poller.js';
import { countsOf, studyBestObjective, studyDevice, studyMethod } from './study_model.js';
import { dateTime, el, number, progressBar, showError, stateBadge } from './format.js';

const PAGE = 50;
const studies = new Map();  // id -> study
let filter = '';
let nextOffset = null;

const body = document.querySelector('#studies tbody');
const errorBox = document.getElementById('studies-error');
const status = document.getElementById('poll-status');

function row(s) {
  const { total, done } = countsOf(s);
  return el('tr', { dataset: { studyId: s.id, state: s.state } },
    el('th', { scope: 'row' }, el('a', { href: studyUrl(s.id) }, s.name)),
    el('td', {}, studyDevice(s) ?? '—'),
    el('td', {}, studyMethod(s) ?? '—'),
    el('td', {}, stateBadge(s.state)),
    el('td', { class: 'progress-cell' },
      progressBar(s.progress, `${s.name}: ${done} of ${total} cases done`),
      el('span', { class: 'counts' }, `${done} / ${total}`)),
    el('td', { class: 'num' }, number(studyBestObjective(s))),
    el('td', {}, el('time', { datetime: new Date(s.created_at * 1000).toISOString() }, dateTime(s.created_at))));
}

function render() {
  const shown = [...studies.values()]
    .filter((s) => !filter || s.state === filter)
    .sort((a, b) => b.id - a.id);
  body.replaceChildren(...shown.map(row));
  document.getElementById('studies-empty').hidden = shown.length > 0;
  document.getElementById('more').hidden = nextOffset === null;
}

const anythingActive = () => [...studies.values()].some((s) => s.state === 'queued' || s.state === 'running');

function merge(list) {
  for (const s of list) {
    if (s.state === 'deleted') studies.delete(s.id);
    else studies.set(s.id, s);
  }
}

async function loadFirstPage() {
  studies.clear();
  const page = await getJson('/studies', { limit: PAGE, state: filter });
  merge(page.studies);
  nextOffset = page.next_offset;
  render();
  return page.cursor;
}

const poller = new Poller({
  // Changes come unfiltered, so a study leaving the filtered state leaves the list.
  fetchChanges: (cursor) => getJson('/studies', { updated_after: cursor, limit: 1000 }),
  onChanges: (answer) => {
    // Older studies than the pages loaded so far stay behind "Show older".
    const oldest = nextOffset === null ? -Infinity : Math.min(...studies.keys());
    merge(answer.studies.filter((s) => studies.has(s.id) || s.id > oldest));
    if (answer.studies.length) render();
    status.textContent = `Updated ${new Date().toLocaleTimeString()}`;
    errorBox.replaceChildren();
  },
  isActive: anythingActive,
  onError: (e) => showError(errorBox, e),
});

async function start() {
  poller.stop();
  try {
    poller.start(await loadFirstPage());
  } catch (e) {
    showError(errorBox, e);
  }
}

const select = document.getElementById('state-filter');
filter = new URLSearchParams(location.search).get('state') ?? '';
select.value = filter;
select.addEventListener('change', () => {
  filter = select.value;
  const url = new URL(location.href);
  if (filter) url.searchParams.set('state', filter);
  else url.searchParams.delete('state');
  history.replaceState(null, '', url);
  start();
});
document.getElementById('filters').addEventListener('submit', (e) => e.preventDefault());
document.getElementById('more').addEventListener('click', async () => {
  try {
    const page = await getJson('/studies', { limit: PAGE, offset: nextOffset, state: filter });
    merge(page.studies);
    nextOffset = page.next_offset;
    render();
  } catch (e) {
    showError(errorBox, e);
  }
});

start();
