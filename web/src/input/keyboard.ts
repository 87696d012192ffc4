// Keyboard shortcuts: one table drives both the key handling and the help overlay.

/** A shortcut as the help overlay lists it. */
export interface ShortcutHelp {
  keys: string;
  action: string;
}

export interface Shortcut extends ShortcutHelp {
  /** Returns true when the event matches. */
  match(e: KeyboardEvent): boolean;
  run(): void;
}

const mod = (e: KeyboardEvent) => e.ctrlKey || e.metaKey;
export const key =
  (k: string, opts: { mod?: boolean; shift?: boolean } = {}) =>
  (e: KeyboardEvent) =>
    e.key.toLowerCase() === k.toLowerCase() &&
    mod(e) === (opts.mod ?? false) &&
    (opts.shift === undefined || e.shiftKey === opts.shift) &&
    !e.altKey;

/** Inputs whose keys are not text: a slider, a check box or a button keeps the focus
 * after a click, and the shortcuts must still work then. */
const keylessInputs = new Set(['range', 'checkbox', 'radio', 'button', 'submit', 'reset', 'color']);

/** Whether keys typed at `target` belong to it: text fields, and a select (letters pick
 * options). */
export function isTyping(target: EventTarget | null): boolean {
  if (!(target instanceof HTMLElement)) return false;
  if (target instanceof HTMLInputElement) return !keylessInputs.has(target.type);
  return target.tagName === 'SELECT' || target.tagName === 'TEXTAREA' || target.isContentEditable;
}

/** What Space activates when it has the focus: controls, links, menus, and anything made
 * focusable (a results table row). */
const spaceOwners =
  'button, a[href], input, select, textarea, summary, [contenteditable], [tabindex], [role="button"], [role="checkbox"], [role="menuitem"], [role="option"], [role="row"], [role="switch"], [role="tab"]';

/** Whether Space at `target` is the focused control's own key (it activates it) rather
 * than the pan: the canvas and the page itself (nothing focused) leave it to the pan. */
export function ownsSpace(target: EventTarget | null): boolean {
  if (!(target instanceof HTMLElement) || target instanceof HTMLCanvasElement) return false;
  if (target === document.body || target === document.documentElement) return false;
  return isTyping(target) || target.closest(spaceOwners) !== null;
}

/** Listens on window; typing in a form field is left alone (except Escape), and Space on a
 * focused control activates it instead of panning. */
export function installShortcuts(
  shortcuts: () => Shortcut[],
  space: (held: boolean) => void,
): void {
  window.addEventListener('keydown', (e) => {
    if (e.key === ' ') {
      if (ownsSpace(e.target)) return;
      space(true);
      e.preventDefault();
      return;
    }
    if (isTyping(e.target) && e.key !== 'Escape') return;
    for (const s of shortcuts()) {
      if (s.match(e)) {
        e.preventDefault();
        s.run();
        return;
      }
    }
  });
  window.addEventListener('keyup', (e) => {
    if (e.key === ' ') space(false);
  });
  window.addEventListener('blur', () => space(false));
}
