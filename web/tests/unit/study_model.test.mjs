// Reading study JSON with and without the optional study-engine fields.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import {
  bestCase, convergence, figureKey, grid2d, studyMethod, studyObjective, variableNames,
} from '../../js/study_model.js';
import { gridDesigns, parameterFor, parseDesignLines, splitCasePointer, DEVICE_FORMS } from '../../js/device_forms.js';
import { columnsFor, sortedCases, toCsv } from '../../js/results_table.js';

const c = (id, position, variables, results, state = 'succeeded') => ({ id, position, variables, results, state, name: `c${id}` });

test('a list study without the study-engine fields degrades to its own data', () => {
  const study = { kind: 'list', cases: [c(1, 0, { a: 1 }, {})] };
  assert.equal(studyMethod(study), 'list');
  assert.equal(studyObjective(study), null);
  assert.deepEqual(variableNames(study), ['a']);
});

test('a study-engine study is read from its spec (docs/optimizer.md)', () => {
  const study = { spec: { method: { kind: 'surrogate' }, objective: { figure: 'EEI', sense: 'minimise' },
    variables: [{ name: 'w' }, { name: 'y' }] } };
  assert.equal(studyMethod(study), 'surrogate');
  assert.deepEqual(studyObjective(study), { figure: 'EEI', sense: 'minimise' });
  assert.deepEqual(variableNames(study, []), ['w', 'y']);
  assert.equal(figureKey(['owc.EEI', 'owc.power'], 'EEI'), 'owc.EEI');
});

test('the best case and the best so far follow the sense', () => {
  const cases = [c(1, 0, {}, { f: 3 }), c(2, 1, {}, { f: 1 }), c(3, 2, {}, { f: 5 }), c(4, 3, {}, { f: 9 }, 'failed')];
  assert.equal(bestCase(cases, 'f', 'maximise').id, 3);
  assert.equal(bestCase(cases, 'f', 'minimise').id, 2);
  assert.deepEqual(convergence({}, cases, 'f', 'minimise').map((p) => p.best), [3, 1, 1]);
});

test('a 2 x 3 grid per sea state is found; a repeated point is not a grid', () => {
  const cases = [];
  let id = 0;
  for (const s of [0, 1]) for (const a of [1, 2]) for (const b of [10, 20, 30])
    cases.push({ ...c(++id, id, { a, b, sea_state: s }, { f: a * b }) });
  const g = grid2d(cases, ['a', 'b'], 'f');
  assert.deepEqual(g.xs, [1, 2]);
  assert.deepEqual(g.ys, [10, 20, 30]);
  assert.equal(g.groups.length, 2);
  assert.deepEqual(g.groups[1].cells.find(([i, j]) => i === 1 && j === 2).slice(0, 3), [1, 2, 60]);
  assert.equal(grid2d([...cases.slice(0, 6), c(99, 99, { a: 1, b: 10, sea_state: 0 }, {})], ['a', 'b'], 'f'), null);
});

test('grid designs are every combination, last variable fastest', () => {
  assert.deepEqual(gridDesigns([{ name: 'a', levels: [1, 2] }, { name: 'b', levels: [3, 4] }]),
    [{ a: 1, b: 3 }, { a: 1, b: 4 }, { a: 2, b: 3 }, { a: 2, b: 4 }]);
  const { designs, problems } = parseDesignLines('length=0.2, depth=0.05\n\nlength=x\nfoo=1', ['length', 'depth']);
  assert.equal(designs.length, 3);
  assert.equal(problems.length, 2);
});

test('server field pointers find their form field', () => {
  assert.deepEqual(splitCasePointer('/cases/3/case/tank/length'), { index: 3, pointer: '/tank/length' });
  assert.deepEqual(splitCasePointer('/cases/0/dx'), { index: 0, pointer: '/dx' });
  const tank = DEVICE_FORMS.find((f) => f.kind === 'tank');
  assert.equal(parameterFor(tank, '/tank/length').name, 'length');
  assert.equal(parameterFor(tank, '/fluid_regions/0/rectangle/max').name, 'depth');
  assert.equal(parameterFor(tank, '/gauges/0/x'), null);
});

test('the table sorts with blanks last and writes CSV with quoting', () => {
  const cases = [c(1, 0, { a: 2 }, { f: 1 }), c(2, 1, { a: null }, {}), c(3, 2, { a: 1 }, { f: 2 })];
  cases[1].name = 'with, comma';
  const columns = columnsFor(['a'], ['f']);
  const byA = columns.find((x) => x.id === 'var:a');
  assert.deepEqual(sortedCases(cases, byA, 'ascending').map((x) => x.id), [3, 1, 2]);
  assert.deepEqual(sortedCases(cases, byA, 'descending').map((x) => x.id), [1, 3, 2]);
  const csv = toCsv(columns, cases).split('\n');
  assert.equal(csv[0], '#,Case,a,f,State,Wall time');
  assert.equal(csv[2], '2,"with, comma",,,succeeded,');
});
