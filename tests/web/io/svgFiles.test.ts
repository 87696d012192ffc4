// SVG both ways: the core's one writer as the app calls it (through the engine) and as the
// CLI runs it, byte for byte the same, and the app's import reading the points back bit
// for bit; plain SVG drawings; and markup refused by name rather than misread as numbers.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import type { Engine } from '../../../web/src/core/engine';
import { packPolylines } from '../../../web/src/core/pack';
import { RecurveError } from '../../../web/src/core/errors';
import { FileFormatError, parsePointFile } from '../../../web/src/io/files';
import { loadEngine } from '../helpers/wasmModule';

const root = fileURLToPath(new URL('../../..', import.meta.url));
const cli = process.env.RECURVE_CLI ?? join(root, 'build/native/recurve');

let engine: Engine;
beforeAll(async () => {
  engine = await loadEngine();
});

/** The FileFormatError message `run` throws, or null. */
function refusal(run: () => unknown): string | null {
  try {
    run();
  } catch (error) {
    expect(error).toBeInstanceOf(FileFormatError);
    return (error as Error).message;
  }
  return null;
}

const read = (name: string, text: string) => parsePointFile(name, text);

describe('the SVG export', () => {
  // Coordinates that take every digit, tiny and huge ones, a signed zero and a duplicate.
  const xy = Float64Array.of(
    0.1,
    0.2,
    1 / 3,
    -0,
    123456.789,
    2 / 3,
    1e-9,
    7e5,
    Math.PI,
    -Math.E,
    0.1,
    0.2,
  );

  it('reads back in the app as the same points, bit for bit and in order', () => {
    const curves = [{ indices: Uint32Array.of(0, 1, 2, 4), closed: false }];
    const svg = engine.curvesSvg(xy, packPolylines(curves), null);
    const back = read('recurve-curves.svg', svg);
    expect(back.format).toBe('svg');
    expect(Array.from(back.xy, (v) => (Object.is(v, -0) ? '-0' : String(v)))).toEqual(
      Array.from(xy, (v) => (Object.is(v, -0) ? '-0' : String(v))),
    );
    // The curves are not read as points a second time.
    expect(back.note).toBe('the centres of its circles; not read: 1 <polyline>');
  });

  it('is the same file from the app (wasm) and from the CLI', () => {
    const dir = mkdtempSync(join(tmpdir(), 'recurve-svg-'));
    const file = join(dir, 'points.xy');
    const lines: string[] = [];
    for (let i = 0; i < xy.length; i += 2) lines.push(`${xy[i]} ${xy[i + 1]}`);
    writeFileSync(file, lines.join('\n') + '\n');
    const fromCli = execFileSync(
      cli,
      [
        'reconstruct',
        '--algorithm',
        'cncur',
        '--delta',
        '1.5',
        '--format',
        'svg',
        '--legend',
        file,
      ],
      { encoding: 'utf8' },
    );
    const points = read('points.xy', lines.join('\n')).xy;
    const result = engine.reconstruct(points, { algorithm: 'cncur', params: { delta: 1.5 } });
    const fromApp = engine.curvesSvg(points, packPolylines(result.polylines), {
      algorithm: 'cncur',
      params: { delta: 1.5 },
      score: null,
      visible: true,
    });
    expect(fromApp).toBe(fromCli);
    expect(fromApp).toContain('>Parameters: delta = 1.5</text>');
  });

  it('draws the score it is given in the legend, escaped', () => {
    const result = engine.reconstruct(xy, { algorithm: 'auto' });
    const score = engine.evaluate(xy, result.edges, result.edges);
    const svg = engine.curvesSvg(xy, packPolylines(result.polylines), {
      algorithm: 'auto',
      params: { 'a<b': 2 },
      score,
      visible: true,
    });
    expect(svg).toContain(
      '>Score against the truth: exact, F1 1.000, Hausdorff 0.00 % of the diagonal, topology right</text>',
    );
    expect(svg).toContain('a&lt;b = 2');
  });

  it('refuses a polyline that names no point, through the engine', () => {
    const lines = packPolylines([{ indices: Uint32Array.of(0, 9), closed: false }]);
    expect(() => engine.curvesSvg(xy, lines, null)).toThrow(RecurveError);
    expect(() => engine.curvesSvg(xy, lines, null)).toThrow(
      'polyline 0 names a point past the last one',
    );
  });
});

describe('SVG import', () => {
  it('reads circles as points, y turned up as the picture shows it', () => {
    const svg = [
      '<?xml version="1.0"?>',
      '<!-- a comment with <circle cx="9" cy="9"/> in it -->',
      '<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 10 10">',
      '<circle cx="1" cy="2" r="1"/>',
      "<circle cx='3.5px' cy='-4e1'/>",
      '<polyline points="0,0 5,5"/>',
      '<rect width="10" height="10"/>',
      '</svg>',
    ].join('\n');
    const parsed = read('dots.svg', svg);
    expect(Array.from(parsed.xy)).toEqual([1, -2, 3.5, 40]);
    expect(parsed.note).toBe('the centres of its circles; not read: 1 <rect>, 1 <polyline>');
  });

  it('reads the vertices of paths, polylines, polygons and lines when there are no circles', () => {
    const svg = `<svg xmlns="http://www.w3.org/2000/svg">
      <path d="M 0 0 L 10 0 H 20 V -10 Z m 1,1 l 2 0 2 2 h1 v1 z M5 5 6 6"/>
      <polyline points="1,1 2,2"/>
      <polygon points="3 3, 4 4"/>
      <line x1="7" y1="8" x2="9" y2="10"/>
    </svg>`;
    const parsed = read('strokes.svg', svg);
    // y is negated: SVG's y points down, the app's up.
    expect(Array.from(parsed.xy)).toEqual([
      0, -0, 10, -0, 20, -0, 20, 10, 1, -1, 3, -1, 5, -3, 6, -3, 6, -4, 5, -5, 6, -6, 1, -1, 2, -2,
      3, -3, 4, -4, 7, -8, 9, -10,
    ]);
    expect(parsed.note).toBe('the vertices of its lines');
  });

  it('applies transforms of the element and its groups', () => {
    const svg = `<svg xmlns="http://www.w3.org/2000/svg">
      <g transform="translate(10 20)"><g transform="scale(2)">
        <circle cx="1" cy="1"/>
        <circle cx="1" cy="1" transform="rotate(90)"/>
      </g></g>
      <defs><circle cx="100" cy="100"/></defs>
    </svg>`;
    const xy = Array.from(read('moved.svg', svg).xy, (v) => Math.round(v * 1e9) / 1e9);
    expect(xy).toEqual([12, -22, 8, -22]);
  });

  it('refuses curves and units by name and line', () => {
    const curve = '<svg>\n<path d="M0 0 L1 1"/>\n<path d="M0 0 C 1 1 2 2 3 3"/>\n</svg>';
    expect(refusal(() => read('curve.svg', curve))).toBe(
      'curve.svg:3: path command “C” (a curve or arc) is not read: only straight segments, M, L, H, V and Z, absolute or relative',
    );
    expect(refusal(() => read('units.svg', '<svg>\n<circle cx="2cm" cy="1"/></svg>'))).toBe(
      'units.svg:2: <circle> cx="2cm": only plain numbers or px are read, not other units',
    );
    expect(refusal(() => read('odd.svg', '<svg><polygon points="1 2 3"/></svg>'))).toBe(
      'odd.svg:1: <polygon> points: an odd count of numbers (3)',
    );
    expect(refusal(() => read('skew.svg', '<svg><g transform="spin(3)"></g></svg>'))).toMatch(
      /^skew\.svg:1: transform spin\(\) is not one of/,
    );
  });

  it('names the format of markup that is not a point list, whatever the file is called', () => {
    // An SVG saved as .xy once failed with "line 1: expected two numbers, found 8 values".
    const svg =
      '<svg xmlns="http://www.w3.org/2000/svg" width="10" height="10" viewBox="0 0 10 10">\n</svg>';
    expect(refusal(() => read('drawing.xy', svg))).toBe(
      'drawing.xy: holds no <circle>, <ellipse>, <path>, <polyline>, <polygon> or <line> to take points from',
    );
    expect(refusal(() => read('page.txt', '<!DOCTYPE html>\n<html><body></body></html>'))).toBe(
      'page.txt:2: this is <html> markup, not SVG (an SVG file starts with <svg>) nor a point list',
    );
    expect(refusal(() => read('cut.svg', '<svg>\n<g>\n<circle cx="1" cy="1"/>'))).toBe(
      'cut.svg: the file ends inside <g>',
    );
    expect(refusal(() => read('tangled.svg', '<svg><g></svg>'))).toBe(
      'tangled.svg:1: </svg> closes <g>',
    );
    expect(refusal(() => read('plain.svg', '1 2\n3 4\n'))).toBe(
      'plain.svg: not SVG: it holds no <svg> element',
    );
  });

  it('keeps the limits of every import: a coordinate past the core’s range names its line', () => {
    const svg = '<svg>\n<circle cx="1" cy="1"/>\n<circle cx="1e200" cy="0"/>\n</svg>';
    expect(refusal(() => read('far.svg', svg))).toMatch(
      /^far\.svg:3: point 1 \(1e\+200, 0\) lies beyond ±1e\+150/,
    );
  });
});
