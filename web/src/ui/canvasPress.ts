// What a press on the drawing does before the tools see it. An open menu closes and the
// press goes no further: it was meant to dismiss the menu, not to add a point. Otherwise
// the control that has the focus (a slider, the algorithm selector) lets go of it, since
// the tools' pointerdown keeps the focus from moving and the shortcuts would stay with
// that control.

/** `closeMenus` closes any open menu and says whether one was open. */
export function installCanvasPress(canvas: HTMLElement, closeMenus: () => boolean): void {
  window.addEventListener(
    'pointerdown',
    (e) => {
      if (e.target !== canvas) return;
      if (closeMenus()) {
        e.stopPropagation();
        e.preventDefault();
        return;
      }
      const active = document.activeElement;
      if (active instanceof HTMLElement && active !== document.body) active.blur();
    },
    { capture: true },
  );
}
