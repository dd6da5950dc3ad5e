// The new-study form: a device kind and a method, the parameters with their
// allowed ranges, a geometry preview drawn by the server, and the server's
// validation messages shown next to the fields they name.
import { ApiError, postJson, previewSvg, studyUrl } from './api.js';
import { DEVICE_FORMS, METHODS, gridDesigns, parameterFor, parseDesignLines, rangeText, splitCasePointer } from './device_forms.js';
import { el } from './format.js';

const $ = (id) => document.getElementById(id);
const deviceSelect = $('device-kind'), methodSelect = $('method-kind');
let form = DEVICE_FORMS[0];
let gridRows = [];  // [{select, input, error}]
let idempotency = { body: null, key: null };

for (const f of DEVICE_FORMS) deviceSelect.append(el('option', { value: f.kind }, f.label));
for (const m of METHODS) methodSelect.append(el('option', { value: m.kind }, m.label));

function renderParameters() {
  $('parameter-fields').replaceChildren(...form.parameters.map((p) => {
    const id = `param-${p.name}`;
    return el('div', { class: 'field', dataset: { parameter: p.name } },
      el('label', { for: id }, `${p.label} (${p.unit})`),
      el('input', { id, name: p.name, type: 'number', step: 'any', value: p.value, min: p.min, max: p.max,
        inputmode: 'decimal', 'aria-describedby': `${id}-range ${id}-error` }),
      el('p', { class: 'range', id: `${id}-range` }, `Allowed: ${rangeText(p)}`),
      el('p', { class: 'field-error', id: `${id}-error` }));
  }));
}

function addGridRow(parameterName = form.parameters[0].name, levels = '') {
  const i = gridRows.length;
  const select = el('select', { id: `grid-var-${i}`, 'aria-label': `Variable ${i + 1}` },
    form.parameters.map((p) => el('option', { value: p.name, selected: p.name === parameterName }, p.label)));
  const input = el('input', { id: `grid-levels-${i}`, value: levels, placeholder: 'e.g. 0.2, 0.25, 0.3',
    'aria-label': `Levels of variable ${i + 1}`, 'aria-describedby': `grid-levels-${i}-error` });
  const error = el('p', { class: 'field-error', id: `grid-levels-${i}-error` });
  const remove = el('button', { type: 'button', class: 'secondary small', onclick: () => {
    gridRows = gridRows.filter((r) => r.select !== select);
    row.remove();
    updateDesignCount();
  } }, 'Remove');
  const row = el('div', { class: 'grid-row' }, select, input, remove, error);
  gridRows.push({ select, input, error });
  $('grid-variables').querySelector('.grid-rows').append(row);
  input.addEventListener('input', updateDesignCount);
  select.addEventListener('change', updateDesignCount);
}

function renderMethod() {
  const method = methodSelect.value;
  $('design-variables').hidden = method === 'single';
  $('list-designs').hidden = method !== 'list';
  const grid = $('grid-variables');
  grid.hidden = method !== 'grid';
  if (!grid.querySelector('.grid-rows')) {
    grid.append(el('div', { class: 'grid-rows' }),
      el('button', { type: 'button', class: 'secondary small', id: 'add-variable',
        onclick: () => { addGridRow(); updateDesignCount(); } }, 'Add a variable'));
  }
  if (method === 'grid' && gridRows.length === 0) addGridRow();
  updateDesignCount();
}

function baseValues() {
  const values = {};
  for (const p of form.parameters) {
    const raw = $(`param-${p.name}`).value.trim();
    // A value that is not a number goes to the server as written, so its
    // message ("must be a number") is the one shown.
    values[p.name] = raw !== '' && Number.isFinite(Number(raw)) ? Number(raw) : raw;
  }
  return values;
}

// The designs the method asks for, and the problems found in its inputs.
function designs() {
  const method = methodSelect.value;
  if (method === 'single') return { designs: [null], problems: [] };
  if (method === 'list') {
    const { designs: d, problems } = parseDesignLines($('design-lines').value, form.parameters.map((p) => p.name));
    return { designs: d, problems: problems.map((message) => ({ target: $('design-lines-error'), message })) };
  }
  const problems = [];
  const variables = gridRows.map((r) => {
    const levels = r.input.value.split(',').map((s) => s.trim()).filter(Boolean).map(Number);
    if (!levels.length || levels.some((v) => !Number.isFinite(v)))
      problems.push({ target: r.error, message: 'Give one or more numbers, separated by commas' });
    return { name: r.select.value, levels };
  });
  const names = variables.map((v) => v.name);
  if (new Set(names).size !== names.length)
    problems.push({ target: gridRows.at(-1).error, message: 'Each parameter can be a variable once' });
  return { designs: problems.length ? [] : gridDesigns(variables), problems };
}

function updateDesignCount() {
  const { designs: d } = designs();
  $('design-count').textContent = methodSelect.value === 'single' ? '' : `${d.length} case${d.length === 1 ? '' : 's'}`;
}

function studyBody() {
  const name = $('study-name').value.trim();
  const base = baseValues();
  const { designs: list, problems } = designs();
  const cases = list.map((d) => {
    if (!d) return form.build(name || 'case', base);
    const label = Object.entries(d).map(([k, v]) => `${k}=${v}`).join(' ');
    return { case: form.build(`${name || 'case'} ${label}`, { ...base, ...d }), variables: d };
  });
  // The service takes list studies (name, description, cases); the device
  // kind and method only shape the cases.
  const body = { name, cases };
  const description = $('study-description').value.trim();
  if (description) body.description = description;
  return { body, problems };
}

function clearErrors() {
  $('form-errors').replaceChildren();
  for (const e of document.querySelectorAll('.field-error')) e.textContent = '';
  for (const i of document.querySelectorAll('[aria-invalid]')) i.removeAttribute('aria-invalid');
}

function showFieldError(target, message) {
  target.textContent = target.textContent ? `${target.textContent} ${message}` : message;
  const input = document.querySelector(`[aria-describedby~="${target.id}"]`);
  input?.setAttribute('aria-invalid', 'true');
}

// Puts each server error next to its field; the rest go above the form.
function showServerErrors(error, cases) {
  const general = [];
  for (const { field, message } of error.errors) {
    if (field === '/name') { showFieldError($('study-name-error'), message); continue; }
    const { index, pointer } = splitCasePointer(field);
    const variables = index === null ? null : cases[index]?.variables;
    const where = index !== null && cases.length > 1 ? `Case ${index + 1}${variables ? ` (${Object.entries(variables).map(([k, v]) => `${k}=${v}`).join(', ')})` : ''}: ` : '';
    const p = parameterFor(form, pointer.startsWith('/variables') ? '' : pointer);
    const row = p && gridRows.find((r) => r.select.value === p.name);
    if (row && !$('grid-variables').hidden) showFieldError(row.error, where + message);
    else if (p) showFieldError($(`param-${p.name}-error`), where + message);
    else general.push(`${field || 'study'}: ${message}`);
  }
  const box = $('form-errors');
  box.replaceChildren(el('div', {}, el('p', { class: 'error' }, error.message), general.length ? el('ul', {}, general.map((g) => el('li', {}, g))) : null));
  document.querySelector('[aria-invalid="true"]')?.focus();
}

async function submit(event) {
  event.preventDefault();
  clearErrors();
  const { body, problems } = studyBody();
  if (problems.length) {
    for (const p of problems) showFieldError(p.target, p.message);
    return;
  }
  // A retried submission of the same body reuses its key, so it cannot make a second study.
  const text = JSON.stringify(body);
  if (idempotency.body !== text) idempotency = { body: text, key: crypto.randomUUID() };
  $('submit').disabled = true;
  try {
    const study = await postJson('/studies', body, { 'Idempotency-Key': idempotency.key });
    location.href = studyUrl(study.id);
  } catch (e) {
    if (e instanceof ApiError) showServerErrors(e, body.cases);
    else $('form-errors').replaceChildren(el('p', { class: 'error' }, `Could not reach the server: ${e.message}`));
  } finally {
    $('submit').disabled = false;
  }
}

let previewUrl = null, previewTimer = null, previewSeq = 0;
async function preview() {
  const { body } = studyBody();
  const first = body.cases[0];
  if (!first) return;
  const seq = ++previewSeq;
  const box = $('preview');
  box.setAttribute('aria-busy', 'true');
  try {
    const svg = await previewSvg(first.case ?? first);
    if (seq !== previewSeq) return;
    if (previewUrl) URL.revokeObjectURL(previewUrl);
    previewUrl = URL.createObjectURL(new Blob([svg], { type: 'image/svg+xml' }));
    const title = svg.match(/<title>([^<]*)<\/title>/)?.[1] ?? 'geometry';
    box.replaceChildren(el('img', { src: previewUrl, alt: `Preview of ${title.replace(/&[a-z]+;/g, ' ')}`, id: 'preview-image' }));
  } catch (e) {
    if (seq !== previewSeq) return;
    const messages = e instanceof ApiError && e.errors.length
      ? e.errors.map((x) => `${x.field}: ${x.message}`) : [e.message];
    box.replaceChildren(el('p', { class: 'error' }, 'No preview: the first case has errors.'),
      el('ul', {}, messages.map((m) => el('li', {}, m))));
  } finally {
    box.removeAttribute('aria-busy');
  }
}
const schedulePreview = () => { clearTimeout(previewTimer); previewTimer = setTimeout(preview, 500); };

deviceSelect.addEventListener('change', () => {
  form = DEVICE_FORMS.find((f) => f.kind === deviceSelect.value);
  gridRows = [];
  $('grid-variables').replaceChildren();
  renderParameters();
  renderMethod();
  schedulePreview();
});
methodSelect.addEventListener('change', () => { renderMethod(); schedulePreview(); });
$('study-form').addEventListener('input', schedulePreview);
$('study-form').addEventListener('submit', submit);
$('preview-button').addEventListener('click', preview);

renderParameters();
renderMethod();
preview();
