// Pasted text goes through the point-file parser: the same rules and the same
// line-numbered messages, and a bad paste adds nothing.
import { describe, expect, it } from 'vitest';
import { pastePoints, typedText, type PasteHost } from '../../../web/src/input/paste';

function host(refuse: string | null = null) {
  const seen = { added: [] as number[][], messages: [] as [string, string][] };
  const h: PasteHost = {
    addPoints: (xy) => {
      if (refuse) throw new Error(refuse);
      seen.added.push([...xy]);
    },
    showMessage: (text, kind) => seen.messages.push([text, kind]),
  };
  return { h, seen };
}

describe('pasting points', () => {
  it('reads x y lines as a point file does, in one addition', () => {
    const { h, seen } = host();
    expect(pastePoints(h, '# a comment\n\n1 2\n3,4\r\n-5\t6e1\n')).toBe(true);
    expect(seen.added).toEqual([[1, 2, 3, 4, -5, 60]]);
    expect(seen.messages).toEqual([['Pasted 3 points', 'note']]);
  });

  it('names the bad line and adds nothing', () => {
    const { h, seen } = host();
    expect(pastePoints(h, '1 2\n3 4 5\n')).toBe(false);
    expect(seen.added).toEqual([]);
    expect(seen.messages).toEqual([
      ['pasted text:2: expected two numbers “x y”, found 3 values', 'error'],
    ]);
  });

  it('says when the text holds no points', () => {
    const { h, seen } = host();
    expect(pastePoints(h, '# only a comment\n\n')).toBe(false);
    expect(seen.messages).toEqual([['pasted text: the text holds no points', 'error']]);
  });

  it('passes on why the drawing cannot take the points', () => {
    const { h, seen } = host('too many');
    expect(pastePoints(h, '1 2\n')).toBe(false);
    expect(seen.messages).toEqual([['too many', 'error']]);
  });
});

describe('typing points', () => {
  it('reads them as a paste, and names typed points in its messages', () => {
    const { h, seen } = host();
    expect(pastePoints(h, '1 2\n3 4\n', typedText)).toBe(true);
    expect(seen.added).toEqual([[1, 2, 3, 4]]);
    expect(pastePoints(h, '1 2\nx 4\n', typedText)).toBe(false);
    expect(seen.messages).toEqual([
      ['Added 2 points', 'note'],
      ['typed points:2: x “x” is not a number', 'error'],
    ]);
  });
});
