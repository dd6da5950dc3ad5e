// The new-study form's logic without the DOM: a study body (the schema of
// docs/optimizer.md) from what the form holds, and which form field a
// server error's JSON pointer belongs to.

export const METHODS = [
  { kind: 'grid', label: 'Grid: every combination of the levels' },
  { kind: 'list', label: 'List: the designs given' },
  { kind: 'nlopt', label: 'Optimiser (NLopt, derivative-free)' },
  { kind: 'surrogate', label: 'Bayesian optimisation (Gaussian process)' },
];

// The algorithms parse_study accepts without a local algorithm or
// constraints (docs/optimizer.md).
export const NLOPT_ALGORITHMS = ['LN_BOBYQA', 'LN_COBYLA', 'LN_SBPLX', 'LN_NELDERMEAD', 'LN_PRAXIS',
  'LN_NEWUOA_BOUND', 'GN_DIRECT', 'GN_DIRECT_L', 'GN_DIRECT_L_RAND', 'GN_CRS2_LM', 'GN_ISRES', 'GN_ESCH'];

// Ranges of the study schema itself (docs/optimizer.md, "Study JSON").
export const STUDY_RANGES = {
  H: { min: 1e-6, max: 100, unit: 'm' },
  T: { min: 1e-3, max: 100, unit: 's' },
  dx: { min: 1e-4, max: 0.5, unit: 'of the depth' },
  nlopt_evaluations: { min: 1, max: 100000, unit: '' },
  surrogate_evaluations: { min: 2, max: 10000, unit: '' },
  batch: { min: 1, max: 64, unit: '' },
};

export const rangeText = (r) => `${r.min} to ${r.max}${r.unit ? ` ${r.unit}` : ''}`;

// "0.1, 0.2" -> [0.1, 0.2]; anything not a number stays as written, so
// the server names it.
export function numberList(text) {
  return String(text).split(',').map((s) => s.trim()).filter(Boolean).map((s) => (Number.isFinite(Number(s)) ? Number(s) : s));
}

export const numberOrText = (s) => {
  const t = String(s ?? '').trim();
  return t !== '' && Number.isFinite(Number(t)) ? Number(t) : t;
};

// "depth=0.1, length=0.2" per line -> [{depth: 0.1, length: 0.2}, ...].
export function designLines(text) {
  return String(text).split('\n').filter((l) => l.trim()).map((line) => {
    const d = {};
    for (const part of line.split(',')) {
      const [k, v] = part.split('=').map((s) => s.trim());
      if (k) d[k] = numberOrText(v ?? '');
    }
    return d;
  });
}

// form: {name, description, device, method, variables: [{name, role, value,
// min, max, step, levels}], fixedJson, H, T, figure, sense, dx, algorithm,
// maxEvaluations, initialPoints, batch, designs}. Returns {body, problems}:
// problems are the form's own (unparsable JSON), keyed like errors.
export function studyBody(form) {
  const problems = [];
  let fixed = {};
  try {
    fixed = form.fixedJson.trim() ? JSON.parse(form.fixedJson) : {};
    if (typeof fixed !== 'object' || Array.isArray(fixed) || fixed === null) throw new Error('not an object');
  } catch (e) {
    problems.push({ key: 'fixed', message: `Other fixed parameters must be a JSON object (${e.message})` });
    fixed = {};
  }
  const variables = [];
  for (const v of form.variables) {
    if (v.role === 'fixed') {
      if (String(v.value).trim() !== '') fixed[v.name] = numberOrText(v.value);
      continue;
    }
    const out = { name: v.name };
    if (String(v.levels ?? '').trim()) out.levels = numberList(v.levels);
    else {
      out.min = numberOrText(v.min);
      out.max = numberOrText(v.max);
      if (String(v.step ?? '').trim()) out.step = numberOrText(v.step);
    }
    variables.push(out);
  }
  const method = { kind: form.method };
  if (form.method === 'list') method.points = designLines(form.designs);
  if (form.method === 'nlopt') {
    method.algorithm = form.algorithm;
    method.max_evaluations = numberOrText(form.maxEvaluations);
  }
  if (form.method === 'surrogate') {
    method.max_evaluations = numberOrText(form.maxEvaluations);
    if (String(form.initialPoints ?? '').trim()) method.initial_points = numberOrText(form.initialPoints);
    method.batch = numberOrText(form.batch);
  }
  const body = {
    name: form.name,
    device: form.device,
    fixed,
    sea_states: [{ kind: 'regular', H: numberOrText(form.H), T: numberOrText(form.T) }],
    variables,
    objective: { figure: form.figure, sense: form.sense },
    resolution: { dx: numberOrText(form.dx) },
    method,
  };
  if (form.description?.trim()) body.description = form.description.trim();
  return { body, problems };
}

// The form field a server error belongs to: 'name', 'device',
// 'var:<name>', 'fixed', 'sea', 'objective', 'resolution', 'method',
// 'variables', or null. `deviceVariables` names the device's knobs, whose
// fixed values sit in their own rows.
export function fieldFor(pointer, body, deviceVariables = []) {
  const [top, index] = String(pointer ?? '').split('/').slice(1);
  switch (top) {
    case 'name': case 'description': return 'name';
    case 'device': return 'device';
    case 'variables': {
      const v = body?.variables?.[Number(index)];
      return v ? `var:${v.name}` : 'variables';
    }
    case 'fixed': return deviceVariables.includes(index) ? `var:${index}` : 'fixed';
    case 'sea_states': return 'sea';
    case 'objective': return 'objective';
    case 'resolution': return 'resolution';
    case 'method': return 'method';
    case 'constraints': return 'variables';
    default: return null;
  }
}
