import { describe, expect, it } from 'vitest';
import {
  checkFileSize,
  decodeText,
  exportXY,
  FileFormatError,
  maxFileBytes,
  parsePointFile,
} from '../../../web/src/io/files';
import { exportCurvesJSON as exportJSON } from '../../../web/src/io/curveFiles';
import { pointFileError as errorOf } from '../helpers/pointFileErrors';

// The part of exportJSON's document these tests read.
interface CurveDocument {
  algorithm: string;
  points: [number, number][];
  polylines: { closed: boolean; indices: number[]; points: [number, number][] }[];
}

const pts = (text: string, name = 'a.xy') => Array.from(parsePointFile(name, text).xy);

describe('point file import', () => {
  it("refuses a point past the core's coordinate limit, naming the file, line and point", () => {
    const e = errorOf('big.xy', '0 0\n1e151 0\n2 2\n');
    expect(e.line).toBe(2);
    expect(e.message).toMatch(/^big\.xy:2: point 1 \(1e\+151, 0\) lies beyond ±1e\+150/);
    expect(errorOf('big.csv', 'x,y\n0,-1e200\n').message).toMatch(/^big\.csv:2: point 0/);
    expect(errorOf('big.node', '2 2 0 0\n0 1 1\n1 1 1e160\n').message).toMatch(/:3: point 1/);
    // The limit itself is accepted.
    expect(pts('0 0\n1e150 -1e150\n')).toEqual([0, 0, 1e150, -1e150]);
  });

  it('reads x y lines with whitespace or commas, comments and blank lines', () => {
    expect(pts('# header\n1 2\n\n3.5,\t-4e2\n  5   6  \n')).toEqual([1, 2, 3.5, -400, 5, 6]);
    expect(parsePointFile('a.txt', '1 2\n').format).toBe('xy');
  });

  it('accepts a BOM and CRLF or CR line endings', () => {
    expect(pts('\ufeff1 2\r\n3 4\r5 6')).toEqual([1, 2, 3, 4, 5, 6]);
  });

  it('reads CSV with a header, using the x and y columns', () => {
    const r = parsePointFile('p.csv', 'id,y,x\n0,2,1\n1,4,3\n');
    expect(r.format).toBe('csv');
    expect(Array.from(r.xy)).toEqual([1, 2, 3, 4]);
  });

  it('reads CSV without a header', () => {
    expect(pts('1,2\n3,4\n', 'p.csv')).toEqual([1, 2, 3, 4]);
  });

  it('reads .p2d with and without a count line', () => {
    expect(pts('2\n1 2\n3 4\n', 'c.p2d')).toEqual([1, 2, 3, 4]);
    expect(pts('1 2\n3 4\n', 'c.p2d')).toEqual([1, 2, 3, 4]);
    expect(errorOf('c.p2d', '3\n1 2\n3 4\n').message).toMatch(
      /announces 3 points but the file has 2/,
    );
  });

  it('reads the N 2 0 0 header format with index x y lines, whatever the extension', () => {
    const r = parsePointFile('shape.txt', '# a comment\n3 2 0 0\n1 0.5 0.25\n2 1 1\n3 -1 2\n');
    expect(r.format).toBe('indexed');
    expect(Array.from(r.xy)).toEqual([0.5, 0.25, 1, 1, -1, 2]);
  });

  it('reads the header format with attributes and boundary markers', () => {
    expect(pts('2 2 1 1\n0 1 2 9 0\n1 3 4 9 1\n', 'b.node')).toEqual([1, 2, 3, 4]);
  });

  it('names the file and line of a bad number', () => {
    const e = errorOf('data.xy', '1 2\n3 4\n5 abc\n');
    expect(e.message).toBe('data.xy:3: y “abc” is not a number');
    expect(e.line).toBe(3);
  });

  it('refuses non-finite values, three columns, and a short indexed file', () => {
    expect(errorOf('a.xy', '1 2\nNaN 3\n').line).toBe(2);
    expect(errorOf('a.xy', '1 1e999\n').message).toMatch(/a.xy:1: .*out of range/);
    expect(errorOf('a.xy', '1 2 3\n').message).toMatch(/a.xy:1: expected two numbers/);
    expect(errorOf('n.txt', '3 2 0 0\n1 0 0\n2 1 1\n').message).toMatch(
      /announces 3 points but the file has 2/,
    );
  });

  it('refuses a binary file and an empty file', () => {
    expect(errorOf('img.png', '\u0089PNG\r\n\u001a\n\u0000\u0000').message).toMatch(
      /img.png: this is a binary file/,
    );
    expect(errorOf('empty.xy', '# nothing\n\n').message).toMatch(
      /empty.xy: the file holds no points/,
    );
  });

  it('keeps markup in an error as plain text content', () => {
    expect(errorOf('x.xy', '1 <b>bold</b>\n').message).toBe(
      'x.xy:1: y “<b>bold</b>” is not a number',
    );
    // Markup where the numbers should start is named as markup (svgPoints.ts).
    expect(errorOf('x.xy', '<b>bold</b> 2\n').message).toBe(
      'x.xy:1: this is <b> markup, not SVG (an SVG file starts with <svg>) nor a point list',
    );
  });
});

describe('export', () => {
  const xy = Float64Array.of(0, 0, 1, 0, 0.1 + 0.2, 1);
  const result = {
    edges: Uint32Array.of(0, 1, 0, 2, 1, 2),
    polylines: [{ indices: Uint32Array.of(0, 1, 2), closed: true }],
    stats: { points: 3, duplicatesMerged: 0, edges: 3, curves: 1, milliseconds: 0.1 },
    warnings: [],
  };

  it('writes .xy that reads back to the same doubles', () => {
    expect(Array.from(parsePointFile('back.xy', exportXY(xy)).xy)).toEqual(Array.from(xy));
  });

  it('writes JSON polylines with indices and coordinates', () => {
    const doc = JSON.parse(
      exportJSON(xy, result, { algorithm: 'cncur', params: { delta: 1.8 } }),
    ) as CurveDocument;
    expect(doc.algorithm).toBe('cncur');
    expect(doc.polylines[0]).toEqual({
      closed: true,
      indices: [0, 1, 2],
      points: [
        [0, 0],
        [1, 0],
        [0.1 + 0.2, 1],
      ],
    });
    expect(doc.points).toHaveLength(3);
  });
});

describe('point file import: hostile and untidy files', () => {
  it('refuses a file over the size cap before reading it, naming the sizes', () => {
    expect(() => checkFileSize('ok.xy', maxFileBytes)).not.toThrow();
    let caught: unknown;
    try {
      checkFileSize('huge.xy', 50 * 1024 * 1024);
    } catch (error) {
      caught = error;
    }
    expect(caught).toBeInstanceOf(FileFormatError);
    expect((caught as FileFormatError).message).toBe(
      'huge.xy: 50.0 MB is over the 32.0 MB import limit',
    );
    expect((caught as FileFormatError).line).toBeNull();
  });

  it('counts lines the same across mixed \\r\\n, \\r and \\n endings', () => {
    const text = '1 2\r\n3 4\r5 6\n7 8\r\n\r9 x\n11 12\n';
    // Lines: 1 "1 2", 2 "3 4", 3 "5 6", 4 "7 8", 5 "", 6 "9 x".
    const e = errorOf('mixed.xy', text);
    expect(e.line).toBe(6);
    expect(e.message).toBe('mixed.xy:6: y “x” is not a number');
    expect(pts('1 2\r\n3 4\r5 6\n7 8\r\n\r\n9 10')).toEqual([1, 2, 3, 4, 5, 6, 7, 8, 9, 10]);
  });

  it('numbers lines of CSV and indexed files from the top, comments and blanks included', () => {
    expect(errorOf('p.csv', 'x,y\r\n# note\r\n\r\n1,2\r\n3,\r\n').message).toBe(
      'p.csv:5: y “” is not a number',
    );
    expect(errorOf('n.node', '# c\n2 2 0 0\r1 0 0\r2 1\r').line).toBe(4);
  });

  it('skips a header line in .xy, .txt and .p2d files, with or without a BOM', () => {
    expect(pts('x y\n1 2\n3 4\n')).toEqual([1, 2, 3, 4]);
    expect(pts('\ufeffX\tY\r\n1\t2\r\n', 'points.txt')).toEqual([1, 2]);
    expect(pts('# exported\nx,y\n1,2\n')).toEqual([1, 2]);
    expect(pts('x y\n2\n1 2\n3 4\n', 'c.p2d')).toEqual([1, 2, 3, 4]);
  });

  it('reads a CSV header after a BOM, and a BOM-only file holds no points', () => {
    expect(pts('\ufeff"x";"y"\r\n1;2\r\n', 'p.csv')).toEqual([1, 2]);
    expect(errorOf('bom.xy', '\ufeff').message).toBe('bom.xy: the file holds no points');
  });

  it('does not take values for a header: a bad first line is an error on line 1', () => {
    expect(errorOf('a.xy', '1 abc\n3 4\n').line).toBe(1);
    expect(errorOf('a.xy', 'NaN nan\n3 4\n').line).toBe(1);
    expect(errorOf('p.csv', '1,oops\n3,4\n').message).toBe('p.csv:1: y “oops” is not a number');
    // A second header-like line is data, and wrong.
    expect(errorOf('a.xy', 'x y\nx y\n').line).toBe(2);
  });
});

describe('point file import: each rule, each message', () => {
  it('takes the format from the extension, even for a file named only by it', () => {
    // Columns named y then x: only the CSV reader follows the names.
    expect(parsePointFile('.csv', 'y,x\n2,1\n')).toEqual({
      xy: Float64Array.of(1, 2),
      format: 'csv',
    });
    expect(parsePointFile('c.p2d', '1\n1 2\n').format).toBe('p2d');
    expect(parsePointFile('noextension', '1 2\n').format).toBe('xy');
  });

  it('counts a blank line between two line feeds as a line', () => {
    expect(errorOf('a.xy', '1 2\n\n3 x\n').line).toBe(3);
    expect(errorOf('a.xy', '1 2\r\n\r\n3 x\r\n').line).toBe(3);
  });

  it('reads every point of a file longer than its first buffer', () => {
    const xy = Float64Array.from({ length: 2 * 1500 }, (_, i) => i);
    expect(Array.from(parsePointFile('long.xy', exportXY(xy)).xy)).toEqual(Array.from(xy));
  });

  it('tells a binary file from a text file with a few control bytes', () => {
    const binary = 'this is a binary file, not a text point list';
    expect(errorOf('nul.xy', '1 2\n\0').message).toBe(`nul.xy: ${binary}`);
    // One control byte in twenty is still text; more is binary. U+FFFD (what a decoder
    // makes of bytes that are not UTF-8) counts as one.
    const comment = (n: number, byte: string) => `#${byte.repeat(n)}${'c'.repeat(35 - n)}\n1 2`;
    expect(comment(2, '\x01')).toHaveLength(40);
    expect(pts(comment(2, '\x01'))).toEqual([1, 2]);
    expect(errorOf('c.xy', comment(3, '\x01')).message).toBe(`c.xy: ${binary}`);
    expect(errorOf('c.xy', comment(3, '\ufffd')).message).toBe(`c.xy: ${binary}`);
    expect(pts(`#${'\t'.repeat(30)}\n1 2\r\n`)).toEqual([1, 2]);
  });

  it('names what is wrong in an indexed (N 2 0 0) file', () => {
    expect(parsePointFile('n.node', '2 2 0 0\n0 1 1\n1 2 2\n').format).toBe('indexed');
    expect(errorOf('n.node', '1 2 0 0\n0 1 1\n1 2 2\n').message).toBe(
      'n.node:3: more than the 1 points the header announces',
    );
    expect(errorOf('n.node', '2 2 0 0\n0 1 1\n').message).toBe(
      'n.node:2: the header announces 2 points but the file has 1',
    );
    expect(errorOf('n.node', '1 2 0 0\n0 1\n').message).toBe(
      'n.node:2: expected 3 values (index x y…), found 2',
    );
    expect(errorOf('n.node', '1 2 1 1\n0 1 1\n').message).toBe(
      'n.node:2: expected 5 values (index x y…), found 3',
    );
    expect(errorOf('n.node', '1 2 0 0\nq 1 1\n').message).toBe(
      'n.node:2: the index “q” is not a number',
    );
    expect(errorOf('n.node', '1 2 0 0\n0 p 1\n').message).toBe('n.node:2: x “p” is not a number');
    expect(errorOf('n.node', '1 2 0 0\n0 1 r\n').message).toBe('n.node:2: y “r” is not a number');
    // A first line that is not four whole numbers is not an indexed header.
    expect(errorOf('n.xy', '1 2 0 0.5\n').message).toBe(
      'n.xy:1: expected two numbers “x y”, found 4 values',
    );
  });

  it('names what is wrong in a CSV file', () => {
    expect(pts('"x","y"\n"12","34"\n', 'q.csv')).toEqual([12, 34]);
    expect(errorOf('p.csv', 'id,y,x\n0,2\n').message).toBe('p.csv:2: expected at least 3 columns');
    // A header without both x and y keeps the first two columns.
    expect(pts('x,z\n1,2\n', 'p.csv')).toEqual([1, 2]);
    // A line of empty cells is no header: it is an error on line 1.
    expect(errorOf('p.csv', ',\n1,2\n').message).toBe('p.csv:1: x “” is not a number');
  });

  it('names what is wrong in a .p2d count line', () => {
    expect(errorOf('c.p2d', '3\n1 2\n').message).toBe(
      'c.p2d:2: the first line announces 3 points but the file has 1',
    );
    expect(errorOf('c.p2d', '2x\n1 2\n').message).toBe(
      'c.p2d:1: the point count “2x” is not a number',
    );
    // Elsewhere a lone number is not a count.
    expect(errorOf('c.xy', '3\n1 2\n').message).toBe(
      'c.xy:1: expected two numbers “x y”, found 1 values',
    );
  });

  it('cuts a long bad value short in its message', () => {
    const long = 'z'.repeat(50);
    expect(errorOf('a.xy', `${long} 1\n`).message).toBe(
      `a.xy:1: x “${'z'.repeat(30)}” is not a number`,
    );
  });

  it('calls its errors FileFormatError', () => {
    expect(errorOf('a.xy', 'x\n').name).toBe('FileFormatError');
  });
});

describe('export: the exact files written', () => {
  const xy = Float64Array.of(0, 0, 2, 0, 1, 1, 5, 0.5);
  const result = {
    edges: Uint32Array.of(0, 1, 1, 2, 0, 2),
    polylines: [
      { indices: Uint32Array.of(0, 1, 2), closed: true },
      { indices: Uint32Array.of(2, 3), closed: false },
    ],
    stats: { points: 4, duplicatesMerged: 0, edges: 4, curves: 2, milliseconds: 0.5 },
    warnings: [],
  };

  it('writes .xy with its header line', () => {
    expect(exportXY(xy)).toBe('# x y (Recurve)\n0 0\n2 0\n1 1\n5 0.5\n');
  });

  it('writes the curves as JSON, and no curves without a result', () => {
    expect(
      JSON.parse(exportJSON(xy, result, { algorithm: 'cncur', params: { delta: 2 } })),
    ).toEqual({
      format: 'recurve-curves',
      version: 1,
      algorithm: 'cncur',
      params: { delta: 2 },
      points: [
        [0, 0],
        [2, 0],
        [1, 1],
        [5, 0.5],
      ],
      edges: [
        [0, 1],
        [1, 2],
        [0, 2],
      ],
      polylines: [
        {
          closed: true,
          indices: [0, 1, 2],
          points: [
            [0, 0],
            [2, 0],
            [1, 1],
          ],
        },
        {
          closed: false,
          indices: [2, 3],
          points: [
            [1, 1],
            [5, 0.5],
          ],
        },
      ],
      outliers: [],
      stats: result.stats,
      warnings: [],
    });
    const none = JSON.parse(exportJSON(xy, null, { algorithm: 'auto', params: {} })) as {
      edges: unknown[];
      polylines: unknown[];
      stats: unknown;
    };
    expect(none.edges).toEqual([]);
    expect(none.polylines).toEqual([]);
    expect(none.stats).toBeNull();
  });
});

describe('point file text', () => {
  it('is UTF-16 only after a whole byte-order mark, else UTF-8', () => {
    const utf16le = Uint8Array.of(0xff, 0xfe, 0x31, 0, 0x20, 0, 0x32, 0);
    expect(decodeText(utf16le)).toBe('1 2');
    expect(decodeText(Uint8Array.of(0xfe, 0xff, 0, 0x31, 0, 0x20, 0, 0x32))).toBe('1 2');
    // Half a mark is a byte UTF-8 cannot read, not a switch of encoding.
    for (const bytes of [
      [0xff, 0x31, 0x20, 0x32],
      [0x31, 0xfe, 0x20, 0x32],
      [0xfe, 0x31, 0x20, 0x32],
      [0x31, 0xff, 0x20, 0x32],
    ]) {
      const text = decodeText(Uint8Array.from(bytes));
      expect(text.replace('\ufffd', ''), bytes.join(' ')).toBe('1 2');
    }
  });

  it('drops a byte-order mark left in the text', () => {
    expect(pts('\uFEFF1 2\n')).toEqual([1, 2]);
    expect(pts('\uFEFFx,y\n1,2\n', 'a.csv')).toEqual([1, 2]);
  });

  it('is binary with a single NUL anywhere in its first 4 KiB', () => {
    expect(errorOf('nul.xy', '1 2\n'.repeat(200) + '\0').message).toBe(
      'nul.xy: this is a binary file, not a text point list',
    );
  });

  it('is judged text or binary by its first 4 KiB: damage past them is named by its line', () => {
    const e = errorOf('tail.xy', '1 2\n'.repeat(1100) + '\x01'.repeat(400));
    expect(e.line).toBe(1101);
  });
});

describe('indexed (N 2 0 0) files', () => {
  it('take attribute columns and a marker column after x and y', () => {
    expect(pts('2 2 1 1\n0 1 2 9 0\n1 3 4 9 1\n', 'a.node')).toEqual([1, 2, 3, 4]);
    expect(errorOf('a.node', '1 2 1 0\n0 1 2\n').message).toBe(
      'a.node:2: expected 4 values (index x y…), found 3',
    );
  });

  it('skip comments and blank lines among the points', () => {
    expect(pts('2 2 0 0\n# first\n0 1 2\n\n1 3 4\n', 'a.node')).toEqual([1, 2, 3, 4]);
  });
});
