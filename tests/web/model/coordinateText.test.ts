// The cursor readout's precision: neighbouring pixels read differently, and no digit
// finer than a pixel is shown.
import { describe, expect, it } from 'vitest';
import { decimalsFor, formatCoordinate, formatPoint } from '../../../web/src/model/coordinateText';

describe('cursor coordinates', () => {
  it('gives the fewest decimals whose step is at most a pixel', () => {
    expect(decimalsFor(0.013)).toBe(2);
    expect(decimalsFor(0.01)).toBe(2);
    expect(decimalsFor(0.0099)).toBe(3);
    expect(decimalsFor(0.1)).toBe(1);
    expect(decimalsFor(1)).toBe(0);
    expect(decimalsFor(250)).toBe(0);
    expect(decimalsFor(1e-9)).toBe(9);
  });

  it('tells neighbouring pixels apart at every zoom', () => {
    for (const pixel of [3e-7, 0.0042, 0.017, 0.5, 2, 40]) {
      for (const x of [-12.345678, 0.1, 987.654321]) {
        expect(formatCoordinate(x, pixel)).not.toBe(formatCoordinate(x + 1.01 * pixel, pixel));
      }
    }
  });

  it('shows whole numbers when a pixel is a unit or more', () => {
    expect(formatCoordinate(1234.56, 3)).toBe('1235');
    expect(formatCoordinate(2.5, 0.5)).toBe('2.5');
  });

  it('reads a value that rounds to zero as 0, without a sign', () => {
    expect(formatCoordinate(-0.0001, 0.01)).toBe('0.00');
    expect(formatCoordinate(-0.4, 1)).toBe('0');
  });

  it('switches to significant digits where fixed notation cannot show the pixel', () => {
    // Far out: exponent form, the digits down to the pixel.
    expect(formatCoordinate(1.234567e30, 1e25)).toBe('1.23457e+30');
    // Deep zoom near zero: past 20 decimals.
    expect(formatCoordinate(1.2345e-30, 1e-32)).toBe('1.23e-30');
  });

  it('formats a point as x, y', () => {
    expect(formatPoint(1.23456, -7.5, 0.01)).toBe('1.23, -7.50');
  });
});
