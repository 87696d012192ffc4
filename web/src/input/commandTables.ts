// What the page offers: the tools and the layers, each with the label the toolbar shows
// and the key its shortcut uses, and the actions the toolbar raises and commands.ts runs.
import type { Layers } from '../model/scene';
import type { ToolId } from './tools';

export type Action =
  | 'undo'
  | 'redo'
  | 'fit'
  | 'clear'
  | 'examples'
  | 'import'
  | 'type-points'
  | 'export-xy'
  | 'export-svg'
  | 'export-svg-legend'
  | 'export-json'
  | 'export-png'
  | 'export-case-json'
  | 'export-case-xy'
  | 'share'
  | 'help'
  | 'restore'
  | 'select-all'
  | 'delete-selection'
  | 'about'
  | 'compare'
  | 'results'
  | 'stages';

export const toolInfo: { id: ToolId; label: string; key: string; hint: string }[] = [
  { id: 'add', label: 'Add', key: 'A', hint: 'Click to add a point' },
  { id: 'stroke', label: 'Stroke', key: 'S', hint: 'Drag to lay points along a stroke' },
  { id: 'move', label: 'Move', key: 'M', hint: 'Drag a point to move it' },
  {
    id: 'select',
    label: 'Select',
    key: 'V',
    hint: 'Drag a box to select points (Alt: a lasso, Shift: add), drag the selection to move it, click a curve to inspect it',
  },
  { id: 'erase', label: 'Erase', key: 'E', hint: 'Click a point or drag a lasso to delete' },
  { id: 'pan', label: 'Pan', key: 'H', hint: 'Drag to pan the view' },
];

export const layerInfo: { id: keyof Layers; label: string; key: string }[] = [
  { id: 'points', label: 'Points', key: 'P' },
  { id: 'delaunay', label: 'Delaunay triangulation', key: 'D' },
  { id: 'voronoi', label: 'Voronoi diagram', key: 'Y' },
  { id: 'graph', label: 'Intermediate graph', key: 'G' },
  { id: 'proxy', label: 'Denoised proxy', key: 'N' },
  { id: 'result', label: 'Result curves', key: 'R' },
  { id: 'outliers', label: 'Stray points left out', key: 'O' },
  { id: 'truth', label: 'Ground truth', key: 'T' },
  { id: 'errors', label: 'Result against the truth: missing and extra edges', key: 'W' },
  { id: 'grid', label: 'Grid and axes', key: 'L' },
];
