// The browser's amplitude spectrum against tones whose amplitude and
// frequency are known exactly.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { amplitudeSpectrum, fftInPlace, peakFrequency } from '../../js/spectrum.js';

test('FFT of a unit impulse is flat (DFT definition)', () => {
  const re = new Float64Array(8), im = new Float64Array(8);
  re[0] = 1;
  fftInPlace(re, im);
  for (let k = 0; k < 8; k++) {
    assert.ok(Math.abs(re[k] - 1) < 1e-12);
    assert.ok(Math.abs(im[k]) < 1e-12);
  }
});

test('a tone on a bin reads its amplitude and frequency', () => {
  // 1024 samples over 1023 dt with dt = 0.01 s: bin spacing 1/(1024 dt),
  // and the tone sits on bin 50, so there is no leakage (tolerance 1e-9).
  const n = 1024, dt = 0.01, f = 50 / (n * dt), a = 0.37;
  const time = Array.from({ length: n }, (_, i) => i * dt);
  const values = time.map((t) => 2 + a * Math.cos(2 * Math.PI * f * t));
  const s = amplitudeSpectrum(time, values);
  assert.equal(s.n, n);
  assert.ok(Math.abs(peakFrequency(s) - f) < 1e-9);
  assert.ok(Math.abs(s.amplitude[50] - a) < 1e-9, `amplitude ${s.amplitude[50]}`);
  assert.ok(s.amplitude[0] < 1e-9, 'the mean is removed');
});

test('dry (NaN) samples are left out and the record resampled', () => {
  const dt = 0.01, f = 2;
  const time = [], values = [];
  for (let i = 0; i < 600; i++) {
    time.push(i * dt);
    values.push(i % 7 === 3 ? NaN : Math.sin(2 * Math.PI * f * i * dt));
  }
  const s = amplitudeSpectrum(time, values);
  assert.equal(s.n, 512);
  // Resolution 1/(512 dt') with dt' = 5.99/511 s: the peak is within one bin.
  assert.ok(Math.abs(peakFrequency(s) - f) <= 1 / (s.n * s.dt), `peak ${peakFrequency(s)}`);
});

test('too short a record has no spectrum', () => {
  assert.equal(amplitudeSpectrum([0, 1, 2], [1, 2, 3]), null);
});
