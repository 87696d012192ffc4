// Pasting points: text with `x y` lines, read by the point-file parser, so a paste
// follows the rules of an .xy file and a bad line gets the same line-numbered message.
// The `paste` event carries the text itself, so no clipboard permission is asked for.
// Points typed into the "Type points" dialog are read the same way.
import { FileFormatError, parsePointFile } from '../io/files';
import { isTyping } from './keyboard';

/** Where point text came from: its name in messages (where a file's name would stand),
 * and the verb of the note that says how many points were added. */
export interface PointTextSource {
  name: string;
  verb: string;
}

export const pastedText: PointTextSource = { name: 'pasted text', verb: 'Pasted' };
export const typedText: PointTextSource = { name: 'typed points', verb: 'Added' };

export interface PasteHost {
  /** Adds the points as one undo step; throws an Error saying why it cannot. */
  addPoints(xy: Float64Array): void;
  showMessage(text: string, kind: 'error' | 'note'): void;
}

/** Reads `text` and adds its points; bad text shows why and changes nothing. */
export function pastePoints(
  host: PasteHost,
  text: string,
  source: PointTextSource = pastedText,
): boolean {
  let xy: Float64Array;
  try {
    xy = parsePointFile(source.name, text).xy;
    host.addPoints(xy);
  } catch (e) {
    if (!(e instanceof Error)) throw e;
    // The parser speaks of files; what was pasted or typed is text.
    const message =
      e instanceof FileFormatError ? e.message.replace('the file', 'the text') : e.message;
    host.showMessage(message, 'error');
    return false;
  }
  const n = xy.length / 2;
  host.showMessage(
    `${source.verb} ${n.toLocaleString('en-US')} point${n === 1 ? '' : 's'}`,
    'note',
  );
  return true;
}

/** Pastes into the drawing while `enabled()` and the focus is not in a text field. */
export function installPaste(host: PasteHost, enabled: () => boolean): void {
  document.addEventListener('paste', (e) => {
    if (isTyping(e.target) || !enabled()) return;
    const text = e.clipboardData?.getData('text/plain') ?? '';
    if (text === '') return;
    e.preventDefault();
    pastePoints(host, text);
  });
}
