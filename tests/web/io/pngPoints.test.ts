// The PNG export carries the drawing's points, so that it reads back in: a tEXt chunk with
// a valid CRC before IEND, the picture's own chunks untouched; a PNG without it, or with
// it damaged, is refused saying so.
import { crc32 } from 'node:zlib';
import { describe, expect, it } from 'vitest';
import { exportXY, FileFormatError, parsePointBytes } from '../../../web/src/io/files';
import { withPoints } from '../../../web/src/io/pngPoints';

function chunk(type: string, data: Uint8Array): Uint8Array {
  const body = new Uint8Array([...new TextEncoder().encode(type), ...data]);
  const out = new Uint8Array(body.length + 8);
  const view = new DataView(out.buffer);
  view.setUint32(0, data.length);
  out.set(body, 4);
  view.setUint32(body.length + 4, crc32(body));
  return out;
}

/** A 1x1 PNG's chunk layout (the pixels do not matter here). */
const picture = new Uint8Array([
  0x89,
  0x50,
  0x4e,
  0x47,
  0x0d,
  0x0a,
  0x1a,
  0x0a,
  ...chunk('IHDR', Uint8Array.of(0, 0, 0, 1, 0, 0, 0, 1, 8, 6, 0, 0, 0)),
  ...chunk('IDAT', Uint8Array.of(1, 2, 3)),
  ...chunk('IEND', new Uint8Array(0)),
]);

/** The chunks of a PNG as [type, data, crc matches]. */
function chunks(png: Uint8Array): [string, string, boolean][] {
  const view = new DataView(png.buffer, png.byteOffset);
  const out: [string, string, boolean][] = [];
  for (let at = 8; at < png.length;) {
    const length = view.getUint32(at);
    const body = png.subarray(at + 4, at + 8 + length);
    const type = new TextDecoder().decode(body.subarray(0, 4));
    out.push([
      type,
      new TextDecoder().decode(body.subarray(4)),
      view.getUint32(at + 8 + length) === crc32(body),
    ]);
    at += 12 + length;
  }
  return out;
}

function refusal(run: () => unknown): string {
  try {
    run();
  } catch (error) {
    expect(error).toBeInstanceOf(FileFormatError);
    return (error as Error).message;
  }
  return 'no error';
}

describe('points in the PNG export', () => {
  const xy = Float64Array.of(0.1, 0.2, 1 / 3, -7e-9, 123456.789, Math.PI);

  it('ride in a tEXt chunk before IEND, and read back bit for bit', () => {
    const png = withPoints(picture, exportXY(xy));
    const listed = chunks(png);
    expect(listed.map(([type, , valid]) => [type, valid])).toEqual([
      ['IHDR', true],
      ['IDAT', true],
      ['tEXt', true],
      ['IEND', true],
    ]);
    expect(listed[2][1]).toBe(`Recurve points\0${exportXY(xy)}`);
    // The picture's own bytes are all there, in order.
    const inserted = png.length - picture.length;
    expect(Array.from(png.subarray(0, picture.length - 12))).toEqual(
      Array.from(picture.subarray(0, picture.length - 12)),
    );
    expect(Array.from(png.subarray(picture.length - 12 + inserted))).toEqual(
      Array.from(picture.subarray(picture.length - 12)),
    );
    const back = parsePointBytes('recurve.png', png);
    expect(Array.from(back.xy)).toEqual(Array.from(xy));
    expect(back.note).toBe('the points the PNG carries');
  });

  it('are missing from another PNG, which is refused by what it is', () => {
    expect(refusal(() => parsePointBytes('photo.png', picture))).toBe(
      "photo.png: this is a PNG picture without points in it (the app's PNG export carries them, up to 100,000): import an .xy, SVG or JSON file instead",
    );
  });

  it('are refused when damaged', () => {
    const png = withPoints(picture, exportXY(xy));
    const at = png.indexOf('3'.charCodeAt(0), picture.length - 12);
    png[at] = '4'.charCodeAt(0);
    expect(refusal(() => parsePointBytes('bent.png', png))).toBe(
      'bent.png: the points in this PNG are damaged (CRC mismatch)',
    );
  });
});
