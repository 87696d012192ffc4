// An overlay as a modal dialog: while it is open the rest of the page is inert (no focus,
// no clicks, hidden from assistive technology), focus moves into it, and when it closes
// focus returns to where it was.

export class Modal {
  private returnFocus: Element | null = null;
  private madeInert: HTMLElement[] = [];

  /** `focusFirst` gives the control to focus on opening (else the dialog itself). */
  constructor(
    readonly element: HTMLElement,
    private readonly focusFirst: () => HTMLElement | null = () => null,
  ) {
    element.setAttribute('aria-modal', 'true');
    element.tabIndex = -1;
  }

  get open(): boolean {
    return !this.element.hidden;
  }

  show(): void {
    if (this.open) return;
    this.returnFocus = document.activeElement;
    this.element.hidden = false;
    const parent = this.element.parentElement;
    this.madeInert = [];
    for (const sibling of parent ? [...parent.children] : []) {
      if (sibling === this.element || !(sibling instanceof HTMLElement) || sibling.inert) continue;
      sibling.inert = true;
      this.madeInert.push(sibling);
    }
    (this.focusFirst() ?? this.element).focus();
  }

  hide(): void {
    if (!this.open) return;
    this.element.hidden = true;
    for (const sibling of this.madeInert) sibling.inert = false;
    this.madeInert = [];
    const back = this.returnFocus;
    this.returnFocus = null;
    if (back instanceof HTMLElement && back.isConnected && back !== document.body) back.focus();
  }

  toggle(): void {
    if (this.open) this.hide();
    else this.show();
  }
}
