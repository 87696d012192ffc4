// Which slots of an array changed since a reader last looked; shared by the scene (the
// points) and LiveEdges (its slots), so neither module imports the other for it.

/** What take() hands out: everything ('all'), nothing (null) or the range [from, to). */
export type ChangedRange = 'all' | null | { from: number; to: number };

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

  /** Marks what another range's take() gave (for a reader that holds changes back). */
  add(change: ChangedRange): void {
    if (change === 'all') this.markAll();
    else if (change) this.mark(change.from, change.to);
  }

  /** 'all', null (nothing changed) or the range; resets to nothing changed. */
  take(): ChangedRange {
    const out = this.whole ? 'all' : this.hi > this.lo ? { from: this.lo, to: this.hi } : null;
    this.whole = false;
    this.lo = this.hi = 0;
    return out;
  }
}
