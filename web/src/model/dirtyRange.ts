// Which slots of an array changed since a reader last looked; shared by the scene (the
// points) and LiveEdges (its slots), so neither module imports the other for it.

/** A range of indices [from, to) that changed, or everything. Writers mark, the one
 * reader takes (and so resets) it. */
export class DirtyRange {
  private lo = 0;
  private hi = 0;
  private whole = true;

  mark(from: number, to: number = from + 1): void {
    if (this.whole || to <= from) return;
    if (this.hi <= this.lo) {
      this.lo = from;
      this.hi = to;
    } else {
      this.lo = Math.min(this.lo, from);
      this.hi = Math.max(this.hi, to);
    }
  }

  markAll(): void {
    this.whole = true;
  }

  /** Whether anything changed since the last take(), without resetting. */
  pending(): boolean {
    return this.whole || this.hi > this.lo;
  }

  /** 'all', null (nothing changed) or the range; resets to nothing changed. */
  take(): 'all' | null | { from: number; to: number } {
    const out = this.whole ? 'all' : this.hi > this.lo ? { from: this.lo, to: this.hi } : null;
    this.whole = false;
    this.lo = this.hi = 0;
    return out;
  }
}
