import { describe, it, expect } from 'vitest';
import { History } from '../../src/model/history';

describe('History', () => {
  it('undoes and redoes in order', () => {
    const h = new History(1);
    expect(h.canUndo).toBe(false);
    h.push(2);
    h.push(3);
    expect(h.current).toBe(3);
    expect(h.undo()).toBe(2);
    expect(h.undo()).toBe(1);
    expect(h.canUndo).toBe(false);
    expect(h.undo()).toBe(1);
    expect(h.redo()).toBe(2);
    expect(h.redo()).toBe(3);
    expect(h.canRedo).toBe(false);
    expect(h.redo()).toBe(3);
  });

  it('drops the redo branch on push after undo', () => {
    const h = new History('a');
    h.push('b');
    h.push('c');
    h.undo();
    h.push('d');
    expect(h.canRedo).toBe(false);
    expect(h.undo()).toBe('b');
    expect(h.redo()).toBe('d');
  });

  it('ignores a push equal to the current value, using the given equality', () => {
    const h = new History({ n: 1 }, { equals: (a, b) => a.n === b.n });
    h.push({ n: 1 });
    expect(h.canUndo).toBe(false);
    h.push({ n: 2 });
    expect(h.canUndo).toBe(true);
  });

  it('keeps at most capacity entries, dropping the oldest', () => {
    const h = new History(0, { capacity: 3 });
    for (let i = 1; i <= 5; i++) h.push(i);
    expect(h.undo()).toBe(4);
    expect(h.undo()).toBe(3);
    expect(h.canUndo).toBe(false);
  });

  it('replace changes the current entry without an undo step', () => {
    const h = new History(0);
    h.push(1);
    h.replace(5);
    expect(h.current).toBe(5);
    expect(h.undo()).toBe(0);
    expect(h.redo()).toBe(5);
  });
});
