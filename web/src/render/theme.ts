// Colours for the canvas, for the light and the dark theme (the page follows the
// system through prefers-color-scheme; the canvas asks which one is active).
import type { Palette } from '../model/colours';

const light: Palette = {
  background: '#fbfbfd',
  grid: '#dde1e8',
  axis: '#6b7385',
  point: '#1f2430',
  pointSelected: '#e11d48',
  delaunay: 'rgba(100, 116, 139, 0.35)',
  voronoi: 'rgba(13, 148, 136, 0.7)',
  graph: 'rgba(147, 51, 234, 0.45)',
  proxy: 'rgba(217, 119, 6, 0.8)',
  truth: 'rgba(22, 163, 74, 0.55)',
  errorCorrect: '#2563eb',
  errorMissing: '#c026d3',
  errorExtra: '#e11d48',
  closed: ['#2563eb', '#0891b2', '#4f46e5', '#0d9488', '#1d4ed8', '#0e7490'],
  open: ['#ea580c', '#db2777', '#ca8a04', '#dc2626', '#c2410c', '#be185d'],
  openEnd: '#f97316',
  outlier: '#8b93a3',
  lasso: '#e11d48',
};

const dark: Palette = {
  background: '#12141a',
  grid: '#2a2e38',
  axis: '#8b93a3',
  point: '#e7e9ee',
  pointSelected: '#fb7185',
  delaunay: 'rgba(148, 163, 184, 0.3)',
  voronoi: 'rgba(45, 212, 191, 0.6)',
  graph: 'rgba(192, 132, 252, 0.5)',
  proxy: 'rgba(251, 191, 36, 0.85)',
  truth: 'rgba(74, 222, 128, 0.5)',
  errorCorrect: '#60a5fa',
  errorMissing: '#e879f9',
  errorExtra: '#fb7185',
  closed: ['#60a5fa', '#22d3ee', '#818cf8', '#2dd4bf', '#93c5fd', '#67e8f9'],
  open: ['#fb923c', '#f472b6', '#facc15', '#f87171', '#fdba74', '#f9a8d4'],
  openEnd: '#fdba74',
  outlier: '#8b93a3',
  lasso: '#fb7185',
};

export function isDark(): boolean {
  return typeof matchMedia === 'function' && matchMedia('(prefers-color-scheme: dark)').matches;
}

export function currentPalette(): Palette {
  return isDark() ? dark : light;
}

/** Calls `listener` when the system switches between light and dark. */
export function onThemeChange(listener: () => void): void {
  if (typeof matchMedia !== 'function') return;
  matchMedia('(prefers-color-scheme: dark)').addEventListener('change', listener);
}
