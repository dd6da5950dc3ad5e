// The amplitude spectrum of a gauge record, computed in the browser.
// The record is resampled linearly onto N = 2^k equal steps spanning it
// (N the largest power of two not above the sample count, so no
// information is invented), its mean removed, and transformed with a
// radix-2 FFT. A tone a cos(2 pi f t) on a bin reads amplitude a at f.

export function fftInPlace(re, im) {
  const n = re.length;
  for (let i = 1, j = 0; i < n; i++) {
    let bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) {
      [re[i], re[j]] = [re[j], re[i]];
      [im[i], im[j]] = [im[j], im[i]];
    }
  }
  for (let len = 2; len <= n; len <<= 1) {
    const angle = (-2 * Math.PI) / len;
    const wr = Math.cos(angle), wi = Math.sin(angle);
    for (let start = 0; start < n; start += len) {
      let cr = 1, ci = 0;
      for (let k = 0; k < len / 2; k++) {
        const a = start + k, b = a + len / 2;
        const tr = re[b] * cr - im[b] * ci, ti = re[b] * ci + im[b] * cr;
        re[b] = re[a] - tr; im[b] = im[a] - ti;
        re[a] += tr; im[a] += ti;
        [cr, ci] = [cr * wr - ci * wi, cr * wi + ci * wr];
      }
    }
  }
}

// Non-finite samples (a dry point gauge) are left out before resampling.
export function amplitudeSpectrum(time, values) {
  const t = [], v = [];
  for (let i = 0; i < time.length; i++)
    if (Number.isFinite(time[i]) && Number.isFinite(values[i])) { t.push(time[i]); v.push(values[i]); }
  if (t.length < 4 || !(t.at(-1) > t[0])) return null;
  const n = 2 ** Math.floor(Math.log2(t.length));
  const dt = (t.at(-1) - t[0]) / (n - 1);
  const re = new Float64Array(n), im = new Float64Array(n);
  for (let i = 0, j = 0; i < n; i++) {
    const ti = t[0] + i * dt;
    while (j < t.length - 2 && t[j + 1] < ti) j++;
    const w = (ti - t[j]) / (t[j + 1] - t[j]);
    re[i] = v[j] + Math.min(1, Math.max(0, w)) * (v[j + 1] - v[j]);
  }
  const mean = re.reduce((s, x) => s + x, 0) / n;
  for (let i = 0; i < n; i++) re[i] -= mean;
  fftInPlace(re, im);
  const half = n / 2;
  const frequency = new Array(half + 1), amplitude = new Array(half + 1);
  for (let k = 0; k <= half; k++) {
    frequency[k] = k / (n * dt);
    const scale = k === 0 || k === half ? 1 / n : 2 / n;
    amplitude[k] = Math.hypot(re[k], im[k]) * scale;
  }
  return { frequency, amplitude, dt, n };
}

// The frequency of the largest amplitude above zero.
export function peakFrequency({ frequency, amplitude }) {
  let best = 1;
  for (let k = 2; k < amplitude.length; k++) if (amplitude[k] > amplitude[best]) best = k;
  return frequency[best];
}
