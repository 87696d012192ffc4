// The points inside the app's PNG export: a tEXt chunk, keyword "Recurve points", holding
// the drawing's .xy text (exportXY), so that the picture reads back in as the drawing.
// PNG viewers skip the chunk; the picture is the canvas as shown.
import { FileFormatError } from './fileFormatError';

const keyword = 'Recurve points';
const signature = [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a];

/** Most points a PNG export carries (about 4 MB of text); a larger drawing's PNG is the
 * picture alone. */
export const pngPointLimit = 100_000;

export function isPng(bytes: Uint8Array): boolean {
  return signature.every((b, k) => bytes[k] === b);
}

let crcTable: Uint32Array | null = null;

/** The CRC-32 that PNG chunks carry (ISO 3309, as zlib computes it). */
function crc32(bytes: Uint8Array): number {
  if (!crcTable) {
    crcTable = new Uint32Array(256);
    for (let n = 0; n < 256; ++n) {
      let c = n;
      for (let k = 0; k < 8; ++k) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
      crcTable[n] = c >>> 0;
    }
  }
  let c = 0xffffffff;
  for (const b of bytes) c = crcTable[(c ^ b) & 0xff] ^ (c >>> 8);
  return (c ^ 0xffffffff) >>> 0;
}

interface Chunk {
  type: string;
  /** Offset of the chunk's length field, and of its data. */
  start: number;
  data: Uint8Array;
}

function* chunks(png: Uint8Array): Generator<Chunk> {
  const view = new DataView(png.buffer, png.byteOffset, png.byteLength);
  for (let at = signature.length; at + 12 <= png.length;) {
    const length = view.getUint32(at);
    const type = String.fromCharCode(...png.subarray(at + 4, at + 8));
    if (at + 12 + length > png.length) return;
    yield { type, start: at, data: png.subarray(at + 8, at + 8 + length) };
    at += 12 + length;
  }
}

/** `png` with the points' text in a chunk before its end. */
export function withPoints(png: Uint8Array, xyText: string): Uint8Array<ArrayBuffer> {
  const end = [...chunks(png)].find((c) => c.type === 'IEND');
  if (!isPng(png) || !end) throw new Error('not a PNG image');
  // tEXt holds Latin-1; the .xy text is ASCII.
  const body = new TextEncoder().encode(`tEXt${keyword}\0${xyText}`);
  const chunk = new Uint8Array(body.length + 8);
  const view = new DataView(chunk.buffer);
  view.setUint32(0, body.length - 4);
  chunk.set(body, 4);
  view.setUint32(body.length + 4, crc32(body));
  const out = new Uint8Array(png.length + chunk.length);
  out.set(png.subarray(0, end.start));
  out.set(chunk, end.start);
  out.set(png.subarray(end.start), end.start + chunk.length);
  return out;
}

/** The points' text a PNG export carries; for a picture without it, a FileFormatError
 * that says what the file is and what to import instead. */
export function pointsText(file: string, png: Uint8Array): string {
  const prefix = new TextEncoder().encode(`${keyword}\0`);
  for (const c of chunks(png)) {
    if (c.type !== 'tEXt' || !prefix.every((b, k) => c.data[k] === b)) continue;
    const crc = new DataView(png.buffer, png.byteOffset).getUint32(c.start + 8 + c.data.length);
    if (crc !== crc32(png.subarray(c.start + 4, c.start + 8 + c.data.length))) {
      throw new FileFormatError(file, null, 'the points in this PNG are damaged (CRC mismatch)');
    }
    return new TextDecoder('latin1').decode(c.data.subarray(prefix.length));
  }
  throw new FileFormatError(
    file,
    null,
    `this is a PNG picture without points in it (the app's PNG export carries them, up to ${pngPointLimit.toLocaleString('en-US')}): import an .xy, SVG or JSON file instead`,
  );
}
