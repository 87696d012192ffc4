// The case files' rules one by one (docs/formats.md): which names are case and truth
// files, the name a case gets, the exported truth (each edge once, i < j, sorted), and
// every check of a JSON case file with the message it gives.
import { describe, expect, it } from 'vitest';
import {
  caseName,
  exportCaseJSON,
  exportTruthEdges,
  isCaseFile,
  isTruthFile,
  parseCaseJSON,
  parseCasePair,
  parseTruthFile,
} from '../../../web/src/io/caseFiles';
import { FileFormatError } from '../../../web/src/io/files';

function messageOf(run: () => unknown): string {
  try {
    run();
  } catch (error) {
    expect(error).toBeInstanceOf(FileFormatError);
    return (error as Error).message;
  }
  throw new Error('expected an error');
}

const caseText = (fields: Record<string, unknown>) =>
  JSON.stringify({ format: 'recurve-case', version: 1, ...fields });
const square = [
  [0, 0],
  [1, 0],
  [1, 1],
  [0, 1],
];

describe('case file names', () => {
  it('tell case and truth files by their extension, in any case', () => {
    expect(isCaseFile('a.json')).toBe(true);
    expect(isCaseFile('dir.v2/A.JSON')).toBe(true);
    expect(isCaseFile('a.json.xy')).toBe(false);
    expect(isCaseFile('json')).toBe(false);
    expect(isTruthFile('a.gt')).toBe(true);
    expect(isTruthFile('a.EDGES')).toBe(true);
    expect(isTruthFile('a.xy')).toBe(false);
    expect(isTruthFile('gt')).toBe(false);
  });

  it('name a case after its file, without folders and extension', () => {
    expect(caseName('data/spiral.xy')).toBe('spiral');
    expect(caseName('C:\\cases\\blob.v2.json')).toBe('blob.v2');
    expect(caseName('plain')).toBe('plain');
    // A leading dot starts a hidden file's name, not an extension.
    expect(caseName('dir/.hidden')).toBe('.hidden');
  });
});

describe('exported truth', () => {
  const truth = Uint32Array.of(3, 2, 0, 1, 2, 0, 1, 2, 0, 3);

  it('lists each edge as i < j, sorted, in the CLI edge format', () => {
    expect(exportTruthEdges(truth)).toBe(
      '# i j: ground-truth edges, 0-based indices into the .xy points (Recurve)\n' +
        '0 1\n0 2\n0 3\n1 2\n2 3\n',
    );
    // Read back as the CLI does, it is the same edges.
    expect([...parseTruthFile('t.gt', exportTruthEdges(truth), 4)]).toEqual([
      0, 1, 0, 2, 0, 3, 1, 2, 2, 3,
    ]);
  });

  it('in a case file is sorted the same way, and the file ends with a newline', () => {
    const text = exportCaseJSON({ name: 'sq', xy: Float64Array.of(0, 0, 1, 0, 1, 1, 0, 1), truth });
    expect(text.endsWith('}\n')).toBe(true);
    const json = JSON.parse(text) as { truth: number[][]; points: number[][]; name: string };
    expect(json.truth).toEqual([
      [0, 1],
      [0, 2],
      [0, 3],
      [1, 2],
      [2, 3],
    ]);
    expect(json.points).toEqual(square);
    expect(json.name).toBe('sq');
  });
});

describe('truth files', () => {
  it('skip a byte-order mark and take fields split by runs of spaces and commas', () => {
    expect([...parseTruthFile('t.gt', '\uFEFF0 1\n1 ,  2\n', 3)]).toEqual([0, 1, 1, 2]);
  });

  it('refuse a field that is not a whole number, even with digits in front', () => {
    for (const bad of ['0 1x', '0 1.5', '0x1 2', '+1 2']) {
      expect(messageOf(() => parseTruthFile('t.gt', bad, 5))).toBe(
        't.gt:1: expected an edge `i j` of two different non-negative integers',
      );
    }
  });

  it('accept the last point as an edge end but not one past it', () => {
    expect([...parseTruthFile('t.gt', '2 1\n', 3)]).toEqual([1, 2]);
    expect(messageOf(() => parseTruthFile('t.gt', '3 0\n', 3))).toBe(
      't.gt:1: edge 3 0 names point 3, but there are 3 points',
    );
  });

  it('are checked against the points of the file they come with', () => {
    const points = { name: 'pair/c.xy', text: '0 0\n1 0\n1 1\n' };
    expect(parseCasePair(points, { name: 'c.gt', text: '0 2\n' })).toEqual({
      name: 'c',
      xy: Float64Array.of(0, 0, 1, 0, 1, 1),
      truth: Uint32Array.of(0, 2),
    });
    expect(messageOf(() => parseCasePair(points, { name: 'c.gt', text: '0 3\n' }))).toBe(
      'c.gt:1: edge 0 3 names point 3, but there are 3 points',
    );
  });
});

describe('JSON case files', () => {
  it('read the points, the truth as i < j and the name', () => {
    const c = parseCaseJSON(
      'c.json',
      caseText({ name: 'Square', points: square, truth: [[1, 0]] }),
    );
    expect(c).toEqual({
      name: 'Square',
      xy: Float64Array.of(0, 0, 1, 0, 1, 1, 0, 1),
      truth: Uint32Array.of(0, 1),
    });
  });

  it('name a case after the file when the name is missing, blank or not text, and cut a long one', () => {
    for (const name of [undefined, '   ', 7]) {
      expect(parseCaseJSON('dir/sq.json', caseText({ name, points: square, truth: [] })).name).toBe(
        'sq',
      );
    }
    const long = 'n'.repeat(300);
    expect(parseCaseJSON('c.json', caseText({ name: long, points: square, truth: [] })).name).toBe(
      'n'.repeat(200),
    );
    // A name is kept as written, spaces included.
    expect(
      parseCaseJSON('c.json', caseText({ name: ' a b ', points: square, truth: [] })).name,
    ).toBe(' a b ');
  });

  it('refuse another version, missing points or truth, each with its message', () => {
    expect(messageOf(() => parseCaseJSON('c.json', caseText({ version: 2 })))).toBe(
      'c.json: case file version 2 is not 1',
    );
    for (const points of [undefined, [], { 0: [0, 0] }]) {
      expect(messageOf(() => parseCaseJSON('c.json', caseText({ points, truth: [] })))).toBe(
        'c.json: "points" must be a non-empty array of [x, y]',
      );
    }
    for (const truth of [undefined, {}, 'none']) {
      expect(messageOf(() => parseCaseJSON('c.json', caseText({ points: square, truth })))).toBe(
        'c.json: "truth" must be an array of [i, j]',
      );
    }
    expect(messageOf(() => parseCaseJSON('c.json', 'null'))).toMatch(/not a Recurve case file/);
  });

  it('refuse a point or an edge that is not a pair', () => {
    for (const p of [[0], [0, 0, 0], { 0: 1, 1: 2, length: 2 }, '01']) {
      expect(
        messageOf(() => parseCaseJSON('c.json', caseText({ points: [[0, 0], p], truth: [] }))),
      ).toBe('c.json: points[1] must be [x, y], two numbers');
    }
    for (const e of [[0], [0, 1, 2], { 0: 0, 1: 1, length: 2 }, '01']) {
      expect(
        messageOf(() => parseCaseJSON('c.json', caseText({ points: square, truth: [e] }))),
      ).toBe('c.json: truth[0]: expected an edge `i j` of two different non-negative integers');
    }
  });

  it('take coordinates up to the core’s limit on either axis, and no further', () => {
    const at = parseCaseJSON(
      'c.json',
      caseText({
        points: [
          [1e150, -1e150],
          [-1e150, 1e150],
        ],
        truth: [],
      }),
    );
    expect([...at.xy]).toEqual([1e150, -1e150, -1e150, 1e150]);
    for (const p of [
      [2e150, 0],
      [0, -2e150],
    ]) {
      expect(
        messageOf(() => parseCaseJSON('c.json', caseText({ points: [[0, 0], p], truth: [] }))),
      ).toMatch(/^c\.json: points\[1\] \(.*\) lies beyond ±1e\+150/);
    }
  });

  it('take truth indices as whole numbers below 2^32 only', () => {
    for (const e of [
      [0, 1.5],
      [-1, 1],
      [0, 2 ** 32],
      [2, 2],
    ]) {
      expect(
        messageOf(() => parseCaseJSON('c.json', caseText({ points: square, truth: [e] }))),
      ).toBe('c.json: truth[0]: expected an edge `i j` of two different non-negative integers');
    }
    // 2^32 - 1 is an index, out of range for four points.
    expect(
      messageOf(() =>
        parseCaseJSON('c.json', caseText({ points: square, truth: [[0, 2 ** 32 - 1]] })),
      ),
    ).toBe('c.json: truth[0]: edge 0 4294967295 names point 4294967295, but there are 4 points');
  });
});
