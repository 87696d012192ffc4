// The link codec's byte layer on its own: what a writer writes a reader reads back, base64url
// agrees with Node's own encoder, and the inflate cap stops a deflate bomb.
import { describe, expect, it } from 'vitest';
import {
  ByteReader,
  ByteWriter,
  deflateRaw,
  fromBase64Url,
  inflateRaw,
  toBase64Url,
} from '../../../web/src/io/bytes';

class ReadError extends Error {}
const fail = (message: string): never => {
  throw new ReadError(message);
};

describe('ByteWriter and ByteReader', () => {
  it('read back bytes, doubles, varints and signed values in order, past the first buffer', () => {
    const w = new ByteWriter();
    const unsigned = [0, 1, 127, 128, 300, 16_383, 16_384, 2 ** 31, 2 ** 35 + 7];
    const signed = [0, -1, 1, -64, 64, -65, 1_000_000, -1_000_000];
    const doubles = [0, -0.5, Math.PI, 1e300, -Number.MIN_VALUE];
    // More than the writer's first 256 bytes, so it grows while keeping what it holds.
    for (let k = 0; k < 40; ++k) {
      w.byte(k * 7);
      for (const v of unsigned) w.varint(v);
      for (const v of signed) w.signed(v);
      for (const v of doubles) w.float64(v);
    }
    const bytes = w.bytes();
    expect(bytes.length).toBe(w.length);
    expect(bytes.length).toBeGreaterThan(1000);

    const r = new ByteReader(bytes, fail);
    for (let k = 0; k < 40; ++k) {
      expect(r.byte()).toBe((k * 7) & 0xff);
      for (const v of unsigned) expect(r.varint(8)).toBe(v);
      for (const v of signed) expect(r.signed()).toBe(v);
      for (const v of doubles) expect(Object.is(r.float64(), v)).toBe(true);
    }
    expect(r.remaining).toBe(0);
  });

  it('write LEB128: seven bits a byte, low first, the high bit marking more', () => {
    const w = new ByteWriter();
    w.varint(127);
    w.varint(128);
    w.varint(300);
    w.signed(-1);
    w.signed(1);
    w.byte(0x1ff);
    expect([...w.bytes()]).toEqual([0x7f, 0x80, 0x01, 0xac, 0x02, 0x01, 0x02, 0xff]);
  });

  it('grow by more than double when one write needs it', () => {
    const w = new ByteWriter();
    for (let k = 0; k < 255; ++k) w.byte(1);
    // 255 + 8 bytes needs a buffer past 256 at once.
    w.float64(2.5);
    w.varint(2 ** 50);
    const r = new ByteReader(w.bytes(), fail);
    for (let k = 0; k < 255; ++k) r.byte();
    expect(r.float64()).toBe(2.5);
    expect(r.varint(8)).toBe(2 ** 50);
  });

  it('refuse data that ends early and numbers longer than allowed', () => {
    expect(() => new ByteReader(new Uint8Array(0), fail).byte()).toThrow('data ends early');
    expect(() => new ByteReader(new Uint8Array(7), fail).float64()).toThrow('data ends early');
    // A varint whose last byte still says "more".
    expect(() => new ByteReader(Uint8Array.from([0x80]), fail).varint()).toThrow('data ends early');
    const six = Uint8Array.from([0x81, 0x81, 0x81, 0x81, 0x81, 0x01]);
    expect(() => new ByteReader(six, fail).varint()).toThrow('a number in the data is too long');
    expect(new ByteReader(six, fail).varint(6)).toBe(
      1 + 128 + 128 ** 2 + 128 ** 3 + 128 ** 4 + 128 ** 5,
    );
    // Exactly five bytes is still allowed by default.
    expect(new ByteReader(Uint8Array.from([0x80, 0x80, 0x80, 0x80, 0x01]), fail).varint()).toBe(
      128 ** 4,
    );
  });

  it('read a double from a view into a larger buffer at its own offset', () => {
    const w = new ByteWriter();
    w.byte(9);
    w.float64(-7.25);
    const backing = new Uint8Array(32);
    backing.set(w.bytes(), 5);
    const r = new ByteReader(backing.subarray(5, 5 + w.length), fail);
    expect(r.byte()).toBe(9);
    expect(r.float64()).toBe(-7.25);
    expect(r.remaining).toBe(0);
  });
});

describe('base64url', () => {
  it('encodes as Node does (no padding) for every length remainder, and decodes back', () => {
    for (let n = 0; n < 40; ++n) {
      const bytes = Uint8Array.from({ length: n }, (_, k) => (k * 97 + n * 31) & 0xff);
      const text = toBase64Url(bytes);
      expect(text).toBe(Buffer.from(bytes).toString('base64url'));
      expect([...fromBase64Url(text)!]).toEqual([...bytes]);
    }
    // Every byte value, so every character of the alphabet is used both ways.
    const all = Uint8Array.from({ length: 256 }, (_, k) => k);
    const text = toBase64Url(all);
    expect(new Set(text).size).toBe(64);
    expect([...fromBase64Url(text)!]).toEqual([...all]);
  });

  it('refuses characters outside the alphabet and impossible lengths', () => {
    expect(fromBase64Url('AAAA')).toEqual(new Uint8Array(3));
    expect(fromBase64Url('')).toEqual(new Uint8Array(0));
    for (const bad of ['AAA=', 'AA+A', 'AA/A', 'AAé', 'A A', 'A', 'AAAAA', '\u0080AA']) {
      expect(fromBase64Url(bad), bad).toBeNull();
    }
  });
});

describe('deflate-raw', () => {
  it('round-trips, and inflates up to the cap but not past it', async () => {
    const data = Uint8Array.from({ length: 5000 }, (_, k) => (k % 13) * 11);
    const packed = await deflateRaw(data);
    expect(packed.length).toBeLessThan(data.length);
    expect([...(await inflateRaw(packed, data.length))!]).toEqual([...data]);
    expect(await inflateRaw(packed, data.length - 1)).toBeNull();
  });

  it('stops a deflate bomb at the cap', async () => {
    const bomb = await deflateRaw(new Uint8Array(4_000_000));
    expect(bomb.length).toBeLessThan(10_000);
    expect(await inflateRaw(bomb, 1_000_000)).toBeNull();
  });

  it('throws on data that is not deflate', async () => {
    await expect(inflateRaw(Uint8Array.from([0xff, 0xff, 0xff]), 100)).rejects.toThrow();
  });
});
