// The cursor readout's numbers: as many decimals as tell neighbouring pixels apart at the
// current zoom, and no more, so the digits shown are the digits that mean something.

/** Beyond this toFixed switches to exponents by itself, and past 20 decimals fixed
 * notation is a row of zeros: there the readout gives significant digits instead. */
const fixedLimit = 1e21;
const maxDecimals = 20;

/** The place of the last digit that one pixel's step (`pixelSize` world units) needs:
 * the smallest d with 10^-d at most a pixel; negative for pixels of ten units or more. */
function pixelPlace(pixelSize: number): number {
  if (!(pixelSize > 0) || !Number.isFinite(pixelSize)) return 0;
  // The small tolerance keeps an exact power of ten (0.01 per pixel) at its own digits
  // where the logarithm rounds a hair above it.
  return Math.ceil(-Math.log10(pixelSize) - 1e-9);
}

/** Decimals that make one pixel's step visible, never negative (whole numbers at coarse
 * zoom). */
export function decimalsFor(pixelSize: number): number {
  return Math.max(0, pixelPlace(pixelSize));
}

/** One coordinate at the precision of a pixel `pixelSize` world units wide. */
export function formatCoordinate(value: number, pixelSize: number): string {
  if (!Number.isFinite(value)) return String(value);
  const decimals = decimalsFor(pixelSize);
  let text: string;
  if (Math.abs(value) < fixedLimit && decimals <= maxDecimals) {
    text = value.toFixed(decimals);
  } else {
    // Digits before the point down to the pixel's place, as significant digits.
    const magnitude = value === 0 ? 0 : Math.floor(Math.log10(Math.abs(value))) + 1;
    const digits = Math.min(100, Math.max(1, magnitude + pixelPlace(pixelSize)));
    text = value.toPrecision(digits);
  }
  // A value that rounds to zero reads 0, not -0.00.
  return /^-[0.]*(e.*)?$/.test(text) ? text.slice(1) : text;
}

/** The readout for a world point: "x, y". */
export function formatPoint(x: number, y: number, pixelSize: number): string {
  return `${formatCoordinate(x, pixelSize)}, ${formatCoordinate(y, pixelSize)}`;
}
