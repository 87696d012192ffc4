// What the toolbar buttons and the keyboard shortcuts do. One table of shortcuts drives
// both the key handling and the help overlay; the page supplies the parts that are its
// own (tools, overlays, sharing, files) through CommandHost.
import type { Editor } from '../editor/editor';
import { layerInfo, toolInfo, type Action } from './commandTables';
import { key, type Shortcut } from './keyboard';
import type { ToolId } from './tools';

export interface CommandHost {
  readonly editor: Editor;
  setTool(tool: ToolId): void;
  /** Sets the stroke spacing (CSS pixels) and shows it. */
  setSpacing(px: number): void;
  toggleGallery(): void;
  toggleHelp(): void;
  /** Opens or closes "About this algorithm" for the algorithm on show. */
  toggleAbout(): void;
  /** Closes the help, the gallery and the share dialog. */
  closeOverlays(): void;
  share(): void;
  /** Import and the exports. */
  fileAction(action: Action): void;
  /** Compare mode on or off. */
  toggleCompare?(): void;
  /** The results table on or off. */
  toggleResults?(): void;
  /** Opens the dialog to type points in. */
  typePoints?(): void;
}

const minSpacing = 4;
const maxSpacing = 60;

/** Runs a toolbar action. */
export function runAction(host: CommandHost, action: Action): void {
  const editor = host.editor;
  switch (action) {
    case 'undo':
      editor.undo();
      break;
    case 'redo':
      editor.redo();
      break;
    case 'fit':
      editor.fit();
      break;
    case 'clear':
      editor.clear();
      break;
    case 'examples':
      host.toggleGallery();
      break;
    case 'help':
      host.toggleHelp();
      break;
    case 'share':
      host.share();
      break;
    case 'restore':
      void editor.loader.restoreOwnDrawing();
      break;
    case 'select-all':
      editor.pointer.selectAll();
      break;
    case 'delete-selection':
      editor.pointer.deleteSelection();
      break;
    case 'about':
      host.toggleAbout();
      break;
    case 'compare':
      host.toggleCompare?.();
      break;
    case 'results':
      host.toggleResults?.();
      break;
    case 'stages':
      editor.setStagesOn(!editor.stages.on);
      break;
    case 'type-points':
      host.typePoints?.();
      break;
    default:
      host.fileAction(action);
  }
}

/** Every keyboard shortcut, in the order the help lists them. */
export function shortcuts(host: CommandHost): Shortcut[] {
  const editor = host.editor;
  const spacing = (step: number) => () =>
    host.setSpacing(Math.min(maxSpacing, Math.max(minSpacing, editor.pointer.spacing + step)));
  const list: Shortcut[] = toolInfo.map((t) => ({
    keys: t.key,
    action: `${t.label} tool: ${t.hint.toLowerCase()}`,
    match: key(t.key),
    run: () => host.setTool(t.id),
  }));
  list.push(
    {
      keys: 'Ctrl+Z',
      action: 'Undo',
      match: key('z', { mod: true, shift: false }),
      run: () => editor.undo(),
    },
    {
      keys: 'Shift+Ctrl+Z',
      action: 'Redo',
      match: key('z', { mod: true, shift: true }),
      run: () => editor.redo(),
    },
    {
      keys: 'Ctrl+Y',
      action: 'Redo',
      match: key('y', { mod: true }),
      run: () => editor.redo(),
    },
    {
      keys: 'Ctrl+A',
      action: 'Select all points',
      match: key('a', { mod: true }),
      run: () => editor.pointer.selectAll(),
    },
    {
      keys: 'Delete',
      action: 'Delete the selected points',
      match: (e) => e.key === 'Delete' || e.key === 'Backspace',
      run: () => editor.pointer.deleteSelection(),
    },
    { keys: 'F', action: 'Fit the view to all points', match: key('f'), run: () => editor.fit() },
    {
      keys: '+',
      action: 'Zoom in',
      match: (e) => !e.ctrlKey && !e.metaKey && (e.key === '+' || e.key === '='),
      run: () => editor.zoomCentre(1.25),
    },
    {
      keys: '−',
      action: 'Zoom out',
      match: (e) => !e.ctrlKey && !e.metaKey && e.key === '-',
      run: () => editor.zoomCentre(0.8),
    },
    {
      keys: '[',
      action: 'Stroke spacing smaller',
      match: (e) => e.key === '[',
      run: spacing(-2),
    },
    { keys: ']', action: 'Stroke spacing larger', match: (e) => e.key === ']', run: spacing(2) },
  );
  for (const l of layerInfo) {
    list.push({
      keys: l.key,
      action: `Show or hide: ${l.label}`,
      match: key(l.key),
      run: () => editor.layerControl.set(l.id, !editor.layerControl.layers[l.id]),
    });
  }
  editor.choice.algorithms.slice(0, 9).forEach((a, i) => {
    list.push({
      keys: String(i + 1),
      action: `Algorithm: ${a.name}`,
      match: key(String(i + 1)),
      run: () => editor.choice.select(a.id),
    });
  });
  list.push(
    {
      keys: 'B',
      action: 'Show or hide the stage bar (step through the algorithm)',
      match: key('b'),
      run: () => editor.setStagesOn(!editor.stages.on),
    },
    {
      keys: ',',
      action: 'Previous stage',
      match: (e) => e.key === ',' && !e.ctrlKey && !e.metaKey,
      run: () => editor.stages.previous(),
    },
    {
      keys: '.',
      action: 'Next stage',
      match: (e) => e.key === '.' && !e.ctrlKey && !e.metaKey,
      run: () => editor.stages.next(),
    },
    { keys: 'X', action: 'Open the examples', match: key('x'), run: () => host.toggleGallery() },
    {
      keys: 'C',
      action: 'Compare two algorithms (on or off)',
      match: key('c'),
      run: () => host.toggleCompare?.(),
    },
    {
      keys: 'Ctrl+O',
      action: 'Import a point file',
      match: key('o', { mod: true }),
      run: () => host.fileAction('import'),
    },
    {
      keys: '?',
      action: 'Show or hide this help',
      match: (e) => e.key === '?',
      run: () => host.toggleHelp(),
    },
    {
      keys: 'Esc',
      action: 'Close overlays, clear the selection and the curve inspection',
      match: (e) => e.key === 'Escape',
      run: () => {
        host.closeOverlays();
        editor.pointer.clearSelection();
        editor.inspector.close();
      },
    },
  );
  return list;
}
