/**
 * Undo/redo over immutable values. Pushing after an undo drops the redo branch;
 * pushing a value equal to the current one does nothing; the oldest entries go beyond capacity.
 */
export class History<T> {
  private entries: T[];
  private index = 0;
  private readonly capacity: number;
  private readonly equals: (a: T, b: T) => boolean;

  constructor(initial: T, options: { capacity?: number; equals?: (a: T, b: T) => boolean } = {}) {
    this.entries = [initial];
    this.capacity = Math.max(1, Math.floor(options.capacity ?? 200));
    this.equals = options.equals ?? Object.is;
  }

  get current(): T {
    return this.entries[this.index]!;
  }
  get canUndo(): boolean {
    return this.index > 0;
  }
  get canRedo(): boolean {
    return this.index < this.entries.length - 1;
  }

  push(value: T): void {
    if (this.equals(value, this.current)) return;
    this.entries = this.entries.slice(0, this.index + 1);
    this.entries.push(value);
    if (this.entries.length > this.capacity) this.entries.splice(0, this.entries.length - this.capacity);
    this.index = this.entries.length - 1;
  }

  /** Change the current entry without a new undo step (e.g. while a key is being dragged). */
  replace(value: T): void {
    this.entries = this.entries.slice(0, this.index + 1);
    this.entries[this.index] = value;
  }

  undo(): T {
    if (this.canUndo) this.index--;
    return this.current;
  }
  redo(): T {
    if (this.canRedo) this.index++;
    return this.current;
  }
}
