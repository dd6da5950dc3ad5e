// The forms of the new-study page, one per device kind: each parameter with
// its unit, default and the range the solver accepts, the JSON pointer of
// the case field it sets (so the server's field errors land next to it),
// and how a set of values becomes a case.
//
// Ranges are the solver's (solver/src/case.cpp, parse_case and the
// FieldReader calls it makes); the server checks them again on submit and
// its message, not this table, is what the form shows on a bad value.

const core = [
  { name: 'dx', label: 'Particle spacing dx', unit: 'm', min: 1e-4, max: 10, value: 0.01, pointer: '/dx' },
  { name: 'end_time', label: 'End time', unit: 's', min: 1e-6, max: 1e5, value: 1.0, pointer: '/end_time' },
  { name: 'output_interval', label: 'Snapshot interval', unit: 's', min: 1e-6, max: 1e5, value: 0.05,
    pointer: '/output_interval', note: 'at most the end time' },
  { name: 'sample_interval', label: 'Gauge sample interval', unit: 's', min: 1e-6, max: 1e5, value: 0.005,
    pointer: '/sample_interval' },
];

// A rectangular tank of still water with a free-surface gauge at mid-length
// and a pressure gauge on the floor: the core case every device builds on.
const tank = {
  kind: 'tank',
  label: 'Water tank (still water)',
  parameters: [
    { name: 'length', label: 'Tank length', unit: 'm', min: 1e-3, max: 1e5, value: 1.0, pointer: '/tank/length' },
    { name: 'height', label: 'Tank height', unit: 'm', min: 1e-3, max: 1e5, value: 0.6, pointer: '/tank/height' },
    { name: 'depth', label: 'Water depth', unit: 'm', min: 1e-3, max: 1e5, value: 0.4,
      pointer: '/fluid_regions/0', note: 'below the tank height' },
    ...core,
  ],
  build(name, p) {
    return {
      name,
      dx: p.dx,
      end_time: p.end_time,
      output_interval: p.output_interval,
      sample_interval: p.sample_interval,
      tank: { length: p.length, height: p.height },
      fluid_regions: [{ rectangle: { min: [0, 0], max: [p.length, p.depth] } }],
      gauges: [
        { name: 'surface_mid', kind: 'elevation', x: p.length / 2 },
        { name: 'floor_mid', kind: 'point', x: p.length / 2, z: p.dx / 2 },
      ],
    };
  },
};

// A dam break: a water column released at one end of a dry tank.
const damBreak = {
  kind: 'dam_break',
  label: 'Dam break',
  parameters: [
    { name: 'length', label: 'Tank length', unit: 'm', min: 1e-3, max: 1e5, value: 4.0, pointer: '/tank/length' },
    { name: 'height', label: 'Tank height', unit: 'm', min: 1e-3, max: 1e5, value: 3.0, pointer: '/tank/height' },
    { name: 'column_width', label: 'Column width', unit: 'm', min: 1e-3, max: 1e5, value: 1.0,
      pointer: '/fluid_regions/0', note: 'less than the tank length' },
    { name: 'column_height', label: 'Column height', unit: 'm', min: 1e-3, max: 1e5, value: 2.0,
      pointer: '/fluid_regions/0' },
    ...core.map((f) => (f.name === 'dx' ? { ...f, value: 0.02 } : f)),
  ],
  build(name, p) {
    return {
      name,
      dx: p.dx,
      end_time: p.end_time,
      output_interval: p.output_interval,
      sample_interval: p.sample_interval,
      tank: { length: p.length, height: p.height },
      fluid_regions: [{ rectangle: { min: [0, 0], max: [p.column_width, p.column_height] } }],
      gauges: [
        { name: 'toe_far_wall', kind: 'point', x: p.length - p.dx / 2, z: 0.1 * p.column_height },
        { name: 'column', kind: 'elevation', x: 0.1 * p.column_width },
      ],
    };
  },
};

export const DEVICE_FORMS = [tank, damBreak];

export const METHODS = [
  { kind: 'single', label: 'One case' },
  { kind: 'grid', label: 'Grid: every combination of the levels given' },
  { kind: 'list', label: 'List: the designs given, one per line' },
];

export function rangeText(p) {
  return `${p.min} to ${p.max} ${p.unit}${p.note ? `, ${p.note}` : ''}`;
}

// Every combination of the variables' levels, last variable fastest (the
// order of the optimizer's grid method, docs/optimizer.md).
export function gridDesigns(variables) {
  let designs = [{}];
  for (const { name, levels } of variables) {
    const next = [];
    for (const d of designs) for (const v of levels) next.push({ ...d, [name]: v });
    designs = next;
  }
  return designs;
}

// "length=0.2, depth=0.05" per line -> [{length: 0.2, depth: 0.05}, ...].
// Returns {designs, problems}; a problem names its line.
export function parseDesignLines(text, known) {
  const designs = [], problems = [];
  text.split('\n').forEach((line, i) => {
    if (!line.trim()) return;
    const d = {};
    for (const part of line.split(',')) {
      const m = part.trim().match(/^([A-Za-z_][A-Za-z0-9_]*)\s*=\s*(\S+)$/);
      if (!m) { problems.push(`line ${i + 1}: "${part.trim()}" is not name=value`); continue; }
      const v = Number(m[2]);
      if (!known.includes(m[1])) problems.push(`line ${i + 1}: ${m[1]} is not a parameter (${known.join(', ')})`);
      else if (!Number.isFinite(v)) problems.push(`line ${i + 1}: ${m[1]} must be a number`);
      else d[m[1]] = v;
    }
    designs.push(d);
  });
  return { designs, problems };
}

// "/cases/3/case/tank/length" -> {index: 3, pointer: "/tank/length"}.
export function splitCasePointer(field) {
  const m = String(field ?? '').match(/^\/cases\/(\d+)(?:\/case)?(\/.*)?$/);
  if (!m) return { index: null, pointer: field ?? '' };
  return { index: Number(m[1]), pointer: m[2] ?? '' };
}

// The parameter whose pointer is the longest prefix of a case field pointer.
export function parameterFor(form, pointer) {
  let best = null;
  for (const p of form.parameters)
    if ((pointer === p.pointer || pointer.startsWith(`${p.pointer}/`)) && (!best || p.pointer.length > best.pointer.length))
      best = p;
  return best;
}
