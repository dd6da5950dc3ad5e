// Colour maps for particle fields: a perceptually ordered one for
// magnitudes and pressure (viridis stops) and a diverging one for
// vorticity, whose sign is the sense of rotation.

const VIRIDIS = [[68, 1, 84], [72, 40, 120], [62, 74, 137], [49, 104, 142], [38, 130, 142],
  [31, 158, 137], [53, 183, 121], [110, 206, 88], [181, 222, 43], [253, 231, 37]];
const DIVERGING = [[49, 54, 149], [69, 117, 180], [116, 173, 209], [171, 217, 233], [247, 247, 247],
  [253, 174, 97], [244, 109, 67], [215, 48, 39], [165, 0, 38]];

export function colourAt(stops, u) {
  const x = Math.min(1, Math.max(0, Number.isFinite(u) ? u : 0)) * (stops.length - 1);
  const i = Math.min(stops.length - 2, Math.floor(x)), w = x - i;
  return stops[i].map((c, k) => Math.round(c + w * (stops[i + 1][k] - c)));
}

// The range shown for a field: vorticity symmetric about zero.
export function rangeOf(values, symmetric) {
  let lo = Infinity, hi = -Infinity;
  for (const v of values) if (Number.isFinite(v)) { if (v < lo) lo = v; if (v > hi) hi = v; }
  if (!(hi >= lo)) return [0, 1];
  if (symmetric) { const m = Math.max(Math.abs(lo), Math.abs(hi)) || 1; return [-m, m]; }
  return hi > lo ? [lo, hi] : [lo - 1, hi + 1];
}

export const mapFor = (symmetric) => (symmetric ? DIVERGING : VIRIDIS);
