// Particles of one snapshot on a 2-D canvas, fluid coloured by a field and
// walls in grey, with the colour bar beside it.
import { colourAt, mapFor, rangeOf } from './colormap.js';
import { el, number } from './format.js';

export const FIELDS = [
  { id: 'speed', label: 'velocity |u|', unit: 'm/s', needs: ['u', 'w'] },
  { id: 'u', label: 'horizontal velocity u', unit: 'm/s', needs: ['u'] },
  { id: 'w', label: 'vertical velocity w', unit: 'm/s', needs: ['w'] },
  { id: 'p', label: 'pressure p', unit: 'Pa', needs: ['p'] },
  { id: 'vorticity', label: 'vorticity', unit: '1/s', needs: ['vorticity'], symmetric: true },
];

const FLUID = 0, WALL = 1, BODY = 2;

export function fieldValues(snapshot, field) {
  const f = snapshot.fields;
  if (field.id === 'speed') return f.u.map((u, i) => Math.hypot(u, f.w[i]));
  return f[field.id];
}

export class ParticleView {
  constructor(canvas, legend) {
    this.canvas = canvas;
    this.legend = legend;
    this.bounds = null;  // kept across snapshots so the picture does not jump
    new ResizeObserver(() => this.last && this.draw(...this.last)).observe(canvas);
  }

  fit(snapshot) {
    const { x, z } = snapshot.fields;
    let x0 = Infinity, x1 = -Infinity, z0 = Infinity, z1 = -Infinity;
    for (let i = 0; i < x.length; i++) {
      if (x[i] < x0) x0 = x[i]; if (x[i] > x1) x1 = x[i];
      if (z[i] < z0) z0 = z[i]; if (z[i] > z1) z1 = z[i];
    }
    this.bounds = { x0, x1, z0, z1 };
  }

  draw(snapshot, field, dx) {
    this.last = [snapshot, field, dx];
    if (!this.bounds) this.fit(snapshot);
    const { x0, x1, z0, z1 } = this.bounds;
    const ratio = window.devicePixelRatio || 1;
    const cssWidth = this.canvas.clientWidth || 600;
    const pad = 6;
    // Fit the width, but no taller than most of the window, so a deep tank
    // stays whole on screen; the picture is centred when height decides.
    const maxHeight = Math.max(240, 0.7 * window.innerHeight);
    const scale = Math.min((cssWidth - 2 * pad) / Math.max(x1 - x0, 1e-9), (maxHeight - 2 * pad) / Math.max(z1 - z0, 1e-9));
    const cssHeight = Math.max((z1 - z0) * scale + 2 * pad, 80);
    const left = (cssWidth - (x1 - x0) * scale) / 2;
    this.canvas.width = Math.round(cssWidth * ratio);
    this.canvas.height = Math.round(cssHeight * ratio);
    this.canvas.style.height = `${cssHeight}px`;
    const g = this.canvas.getContext('2d');
    g.setTransform(ratio, 0, 0, ratio, 0, 0);
    g.fillStyle = '#ffffff';
    g.fillRect(0, 0, cssWidth, cssHeight);
    const { x, z, kind } = snapshot.fields;
    const values = fieldValues(snapshot, field);
    const fluidValues = values.filter((_, i) => kind[i] === FLUID);
    const [lo, hi] = rangeOf(fluidValues, field.symmetric);
    const stops = mapFor(field.symmetric);
    const size = Math.max(1, dx * scale);
    for (let i = 0; i < x.length; i++) {
      const k = kind[i];
      if (k !== FLUID && k !== WALL && k !== BODY) continue;  // lost particles are not drawn
      if (k === FLUID) {
        const [r, gg, b] = colourAt(stops, (values[i] - lo) / (hi - lo));
        g.fillStyle = `rgb(${r},${gg},${b})`;
      } else {
        g.fillStyle = k === WALL ? '#8a8f98' : '#5c4033';
      }
      g.fillRect(left + (x[i] - x0) * scale - size / 2, pad + (z1 - z[i]) * scale - size / 2, size, size);
    }
    this.drawLegend(field, lo, hi, stops);
    this.canvas.dataset.drawn = String(x.length);
    this.canvas.setAttribute('aria-label',
      `${x.length} particles at t = ${number(snapshot.time)} s, fluid coloured by ${field.label} from ${number(lo)} to ${number(hi)} ${field.unit}`);
  }

  drawLegend(field, lo, hi, stops) {
    const bar = el('canvas', { width: 200, height: 12, class: 'colour-bar', 'aria-hidden': 'true' });
    const g = bar.getContext('2d');
    for (let i = 0; i < 200; i++) {
      const [r, gg, b] = colourAt(stops, i / 199);
      g.fillStyle = `rgb(${r},${gg},${b})`;
      g.fillRect(i, 0, 1, 12);
    }
    this.legend.replaceChildren(el('span', {}, `${number(lo)}`), bar, el('span', {}, `${number(hi)} ${field.unit}`),
      el('span', { class: 'muted' }, ` ${field.label}; walls grey`));
  }
}
